"""Which periodic runs a config asks for, as the file names of the periodic rules.

One run per (state, solid fraction, seed, shear rate) under rate control and per (state,
solid fraction, seed, shear stress) under stress control; a state may set its own
``shear_rates_1_per_s`` / ``shear_stresses_pa`` (else the section's lists apply), its own
``n_particles`` (its own packings: :func:`packing_file`), ``strain`` and ``mpi_tasks`` (else
``packing.n_particles``, ``periodic.strain`` and ``periodic.mpi_tasks``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

RUNS = "results/micro/periodic/runs"
#: the periodic stage's own packings (another phi, seed or particle number than the lead's)
PACKINGS = "results/micro/periodic/packings"
#: a rate-controlled run's folder and a stress-controlled run's folder
RATE_RUN = RUNS + "/{state}/phi{phi}_seed{seed}/gd{rate}"
STRESS_RUN = RUNS + "/{state}/phi{phi}_seed{seed}/tau{stress}"
#: an oscillatory run's folder (frequency in Hz, strain amplitude)
OSCILLATORY_RUN = (
    "results/micro/periodic/oscillatory_runs/{state}/phi{phi}_seed{seed}/f{frequency}_g{amplitude}"
)


def label(value: float) -> str:
    """Canonical text of a rate or stress in paths and wildcards (``%g``)."""
    return f"{float(value):g}"


def phi_labels(config: Mapping[str, Any]) -> list[str]:
    """The solid fractions run, as wildcard text (four decimals)."""
    return [f"{p:.4f}" for p in config["periodic"]["solid_fractions"]]


def seed_labels(config: Mapping[str, Any]) -> list[str]:
    """The packing seeds run, as wildcard text."""
    return [str(s) for s in config["periodic"]["seeds"]]


def state_list(config: Mapping[str, Any], state: str, key: str) -> list[float]:
    """``key`` (shear_rates_1_per_s or shear_stresses_pa) of ``state``, or the section's."""
    per = config["periodic"]
    return list((per["states"][state] or {}).get(key, per[key]))


def state_value(config: Mapping[str, Any], state: str, key: str) -> Any:
    """``key`` (n_particles, strain or mpi_tasks) of ``state``, or the default it falls back to
    (``packing.n_particles``, ``periodic.strain``, ``periodic.mpi_tasks``)."""
    section = "packing" if key == "n_particles" else "periodic"
    own = config["periodic"]["states"][state] or {}
    return own.get(key, config[section][key])


def rate_runs(
    config: Mapping[str, Any],
    state: str | None = None,
    phi: str | None = None,
    seed: str | None = None,
) -> list[str]:
    """Folders of the rate-controlled runs (optionally of one state, phi and seed)."""
    return _runs(config, "shear_rates_1_per_s", RATE_RUN, "rate", state, phi, seed)


def initial_rate_runs(
    config: Mapping[str, Any], state: str, phi: str, seed: str, stress: str
) -> list[str]:
    """Folders of the runs whose rows set the initial rate of the stress run (state, phi, seed,
    stress): the state's rate-controlled runs of that phi and seed, and with
    ``stress_control.initial_rate_from`` = lower_stress also its run at the next lower imposed
    stress (a stress ramp: each run starts near the rate its neighbour measured)."""
    runs = rate_runs(config, state, phi, seed)
    if config["periodic"]["stress_control"]["initial_rate_from"] == "lower_stress":
        lower = [s for s in state_list(config, state, "shear_stresses_pa") if s < float(stress)]
        if lower:
            runs.append(
                STRESS_RUN.format(state=state, phi=phi, seed=seed, stress=label(max(lower)))
            )
    return runs


def stress_runs(config: Mapping[str, Any], state: str | None = None) -> list[str]:
    """Folders of the stress-controlled runs (optionally of one state)."""
    return _runs(config, "shear_stresses_pa", STRESS_RUN, "stress", state, None, None)


def convergence_states(config: Mapping[str, Any]) -> list[str]:
    """The periodic states of the convergence matrix: the production state and every state of
    a factor's series (convergence.factors), in order; [] when it has no series."""
    conv = config["convergence"]
    if not conv["factors"]:
        return []
    names = [conv["production_state"], *(s for ss in conv["factors"].values() for s in ss)]
    return list(dict.fromkeys(names))


def oscillatory_law_available(config: Mapping[str, Any]) -> bool:
    """The oscillatory stage runs the fit's state at the fit's solid fraction (the plate's
    oscillatory film law, results/fit/oscillatory_law.json, is that state's at that phi)."""
    osc, fit = config["oscillatory"], config["fit"]
    phis = config["periodic"]["solid_fractions"]
    return bool(
        osc["enabled"]
        and fit["state"] in osc["states"]
        and any(math.isclose(p, fit["solid_fraction"], abs_tol=1e-6) for p in phis)
    )


def oscillatory_particles(config: Mapping[str, Any], state: str) -> int:
    """Spheres of the oscillatory runs of ``state``: ``oscillatory.n_particles``, else the
    state's own number (:func:`state_value`)."""
    own = config["oscillatory"]["n_particles"]
    return int(own) if own is not None else int(state_value(config, state, "n_particles"))


def oscillatory_runs(config: Mapping[str, Any]) -> list[str]:
    """Folders of the oscillatory runs: every oscillatory state, solid fraction, seed, frequency
    and strain amplitude."""
    osc = config["oscillatory"]
    return [
        OSCILLATORY_RUN.format(state=s, phi=p, seed=d, frequency=label(f), amplitude=label(g))
        for s in osc["states"]
        for p in phi_labels(config)
        for d in seed_labels(config)
        for f in osc["frequencies_hz"]
        for g in osc["strain_amplitudes"]
    ]


def _runs(config, key, pattern, name, state, phi, seed) -> list[str]:
    states = [state] if state is not None else list(config["periodic"]["states"])
    phis = [phi] if phi is not None else phi_labels(config)
    seeds = [seed] if seed is not None else seed_labels(config)
    return [
        pattern.format(state=s, phi=p, seed=d, **{name: label(v)})
        for s in states
        for p in phis
        for d in seeds
        for v in state_list(config, s, key)
    ]


def packing_file(
    config: Mapping[str, Any],
    phi: str,
    seed: str,
    lead: str,
    state: str | None = None,
    n_particles: int | None = None,
) -> str:
    """The packing of (phi, seed) and ``n_particles`` spheres (None: the particle number of
    ``state``; no state: packing.n_particles): the lead packing ``lead`` for the default phi,
    seed and number, the periodic stage's own for another phi or seed, and one per number under
    ``packings/n{N}/`` for another number."""
    if n_particles is not None:
        n = n_particles
    elif state is None:
        n = config["packing"]["n_particles"]
    else:
        n = state_value(config, state, "n_particles")
    if n != config["packing"]["n_particles"]:
        return f"{PACKINGS}/n{n}/phi{phi}_seed{seed}.data"
    same_phi = abs(float(phi) - config["suspension"]["solid_fraction"]) < 5e-5
    if same_phi and int(seed) == config["packing"]["seed"]:
        return lead
    return f"{PACKINGS}/phi{phi}_seed{seed}.data"
