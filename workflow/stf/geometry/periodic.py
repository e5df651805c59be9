"""The periodic Lees-Edwards cell's run plan: config -> the spec of one run.

* :func:`run_spec` merges the config sections (suspension, interactions, numerics, periodic)
  and a named *state* (a set of overrides, e.g. ``frictionless: {friction_coefficient: 0}``)
  into one JSON-able dict for one shear rate; :func:`stress_run_spec` does the same for one
  imposed shear stress and :func:`with_estimated_rate` sets its initial rate;
* :data:`INTERACTION_KEYS`, :data:`NUMERICS_KEYS`, :data:`STATE_RUN_KEYS`: what a state may set.

The cone-plate and cross-check specs start from :func:`run_spec`; the run itself is
:func:`stf.run.periodic_shear.run_periodic_shear`.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping
from typing import Any

import pandas as pd

from stf.run.initial_rate import estimate_rate

#: keys of the interactions section a state may override
INTERACTION_KEYS = (
    "contact_model",
    "friction_coefficient",
    "youngs_modulus_pa",
    "poisson_ratio",
    "restitution_coefficient",
    "tangential_damping_ratio",
    "linear_tangential_stiffness_ratio",
    "repulsion",
    "repulsion_form",
    "debye_length_m",
    "surface_potential_v",
    "solvent_relative_permittivity",
    "repulsion_force_n",
    "repulsion_length_a",
    "repulsion_cutoff_lengths",
    "lubrication",
    "tangential_lubrication",
    "lubrication_form",
    "lubrication_min_gap_a",
    "lubrication_max_gap_a",
    "drag",
)
#: what a state may set for itself besides the force field: its run lists, its particle number
#: and ranks (read by the rules: its packing, its threads) and its strain (:func:`run_spec`)
STATE_RUN_KEYS = ("shear_rates_1_per_s", "shear_stresses_pa", "n_particles", "mpi_tasks", "strain")
#: keys of the numerics section a state may override
NUMERICS_KEYS = (
    "stokes_number",
    "target_max_overlap",
    "max_overlap_bound",
    "contact_force_floor",
    "contact_force_per_rate",
    "timestep_fraction_contact",
    "timestep_fraction_lubrication",
    "timestep_fraction_drag",
    "neighbor_skin_a",
)


def rate_label(rate: float) -> str:
    """Canonical text of a shear rate in paths and wildcards (``%g``)."""
    return f"{float(rate):g}"


# ---- configuration -> run spec ---------------------------------------------------------
def run_spec(
    config: Mapping[str, Any],
    state: str,
    shear_rate_1_per_s: float,
    *,
    phi: float | None = None,
    seed: int | None = None,
) -> dict[str, Any]:
    """Everything one periodic run depends on, as a plain dict (Snakemake ``params:``).

    ``state`` names an entry of ``config['periodic']['states']``; its keys override the
    interactions and numerics sections, and its ``strain`` that of the periodic section.
    """
    per = config["periodic"]
    states = per["states"]
    if state not in states:
        raise ValueError(f"unknown periodic state {state!r}; configured: {sorted(states)}")
    overrides = dict(states[state] or {})
    inter = copy.deepcopy(dict(config["interactions"]))
    numer = copy.deepcopy(dict(config["numerics"]))
    for key, value in overrides.items():
        if key in STATE_RUN_KEYS:
            continue
        if key in INTERACTION_KEYS:
            inter[key] = value
        elif key in NUMERICS_KEYS:
            numer[key] = value
        else:
            raise ValueError(f"state {state!r}: key {key!r} overrides nothing")
    sus = copy.deepcopy(dict(config["suspension"]))
    if phi is not None:
        sus["solid_fraction"] = float(phi)
    return {
        "state": state,
        "control": "rate",
        "shear_rate_1_per_s": float(shear_rate_1_per_s),
        "seed": int(seed if seed is not None else config["packing"]["seed"]),
        "suspension": sus,
        "interactions": inter,
        "numerics": numer,
        "cone_plate": {
            k: v for k, v in (config.get("cone_plate") or {}).items() if k.startswith("rheometer_")
        },
        "run": {
            "strain": float(overrides.get("strain", per["strain"])),
            **{
                k: per[k]
                for k in (
                    "transient_strain",
                    "min_steady_strain",
                    "samples_per_strain",
                    "dump_interval_strain",
                )
            },
        },
    }


def stress_run_spec(
    config: Mapping[str, Any],
    state: str,
    shear_stress_pa: float,
    *,
    phi: float | None = None,
    seed: int | None = None,
) -> dict[str, Any]:
    """One stress-controlled run imposing ``shear_stress_pa`` (total shear stress, Pa).

    Its initial rate (which sets the numerics: mass, stiffness, time step) comes from
    :func:`with_estimated_rate`; the row reports the measured rate.
    """
    if not shear_stress_pa > 0:
        raise ValueError(f"periodic.shear_stresses_pa: {shear_stress_pa} must be > 0 Pa")
    spec = run_spec(config, state, float("nan"), phi=phi, seed=seed)
    spec["control"] = "stress"
    spec["imposed_shear_stress_pa"] = float(shear_stress_pa)
    spec["stress_control"] = copy.deepcopy(dict(config["periodic"]["stress_control"]))
    return spec


def oscillatory_run_spec(
    config: Mapping[str, Any],
    state: str,
    frequency_hz: float,
    strain_amplitude: float,
    **where: Any,
) -> dict[str, Any]:
    """One oscillatory run, gamma(t) = ``strain_amplitude`` sin(2 pi ``frequency_hz`` t)
    (section ``oscillatory``; ``shear_rate_1_per_s`` holds the peak rate gamma0 omega);
    ``where``: ``phi`` and ``seed`` as for :func:`run_spec`."""
    if not (frequency_hz > 0 and strain_amplitude > 0):
        raise ValueError(
            f"oscillatory: frequency {frequency_hz} Hz and strain amplitude {strain_amplitude} "
            "must be > 0"
        )
    osc = config["oscillatory"]
    peak_rate = 2.0 * math.pi * float(frequency_hz) * float(strain_amplitude)
    spec = run_spec(config, state, peak_rate, **where)
    spec["control"] = "oscillatory"
    spec["frequency_hz"] = float(frequency_hz)
    spec["strain_amplitude"] = float(strain_amplitude)
    spec["run"] = {
        k: osc[k]
        for k in ("cycles", "transient_cycles", "samples_per_cycle", "contact_frames_per_cycle")
    }
    return spec


def with_estimated_rate(spec: Mapping[str, Any], rate_rows: pd.DataFrame) -> dict[str, Any]:
    """The stress run's spec with its initial ``shear_rate_1_per_s``: gd(sigma) of the
    rate-controlled runs of the same state, phi and seed
    (``stf.run.initial_rate.estimate_rate``), or sigma / (eta_f x
    ``stress_control.relative_viscosity_guess``) if there are none."""
    out = copy.deepcopy(dict(spec))
    tau = out["imposed_shear_stress_pa"]
    if len(rate_rows):
        out["shear_rate_1_per_s"] = estimate_rate(tau, rate_rows)
    else:
        eta = out["suspension"]["fluid_viscosity_pa_s"]
        guess = out["stress_control"]["relative_viscosity_guess"]
        out["shear_rate_1_per_s"] = tau / (eta * guess)
    return out
