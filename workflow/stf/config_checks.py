"""Constraints between configuration keys that the JSON schema cannot express.

``constraint_errors(config)`` takes the resolved configuration (stf.config.resolve_config)
and returns one line per violation, in the validator's format, naming every key involved:
``periodic.transient_strain = 5.0 is invalid: must be <= periodic.strain -
periodic.min_steady_strain = 1.3``. Checked before any job, so a run cannot fail late on
a combination of values the configuration already rules out.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from typing import Any

from stf import units
from stf.geometry.couette import interaction_range
from stf.geometry.periodic_plan import state_list

#: slack of the strain-window comparison (sums of decimal strains)
_STRAIN_SLACK = 1e-9

Config = Mapping[str, Any]


def constraint_errors(config: Config) -> list[str]:
    """Every violated constraint of the resolved ``config``, one line each."""
    return [
        *_strain_windows(config),
        *_cone_plate_strains(config),
        *_state_names(config),
        *_state_runs(config),
        *_particle_rate(config),
        *_lubrication_gaps(config),
        *_core_range(config),
        *_repulsion_bound(config),
        *_oscillation(config),
        *_film_law(config),
        *_convergence(config),
        *_couette(config),
    ]


def _g(x: float) -> str:
    return f"{x:g}"


def _window(section: str, values: Config, strain_key: str, strain: float) -> Iterator[str]:
    """The transient plus the smallest steady window fit into the run's strain (the
    steady-state analysis needs both: stf.analysis.steady_window)."""
    transient, steady = values["transient_strain"], values["min_steady_strain"]
    if transient + steady > strain + _STRAIN_SLACK:
        yield (
            f"{section}.transient_strain = {transient!r} is invalid: must be <= "
            f"{section}.{strain_key} - {section}.min_steady_strain = {_g(strain - steady)}"
        )


def _strain_windows(config: Config) -> Iterator[str]:
    per, cone, xc = config["periodic"], config["cone_plate"], config["crosscheck"]
    yield from _window("periodic", per, "strain", per["strain"])
    for state, own in per["states"].items():
        if "strain" in (own or {}):
            yield from _window("periodic", per, f"states.{state}.strain", own["strain"])
    for i, strain in enumerate(cone["strains"]):
        yield from _window("cone_plate", cone, f"strains[{i}]", strain)
    if not cone["strains"] or cone["shear_stresses_pa"]:  # the stress runs always use strain
        yield from _window("cone_plate", cone, "strain", cone["strain"])
    yield from _window("crosscheck", xc, "strain", xc["strain"])
    yield from _window("crosscheck", xc, "production_strain", xc["production_strain"])


def _cone_plate_strains(config: Config) -> Iterator[str]:
    cone = config["cone_plate"]
    strains, rates = cone["strains"], cone["shear_rates_1_per_s"]
    if strains and len(strains) != len(rates):
        yield (
            f"cone_plate.strains = {strains!r} is invalid: must be [] or one strain per "
            f"cone_plate.shear_rates_1_per_s ({len(rates)} rates)"
        )


def _one_of(key: str, value: Any, names: list[str], what: str) -> Iterator[str]:
    if value not in names:
        yield f"{key} = {value!r} is invalid: must be one of {what} ({', '.join(names)})"


def _state_names(config: Config) -> Iterator[str]:
    """Every key naming a periodic or cross-check state names one that exists."""
    states = list(config["periodic"]["states"])
    fit = config["fit"]
    for key, value in (
        ("fit.state", fit["state"]),
        ("cone_plate.state", config["cone_plate"]["state"]),
        ("couette.state", config["couette"]["state"]),
        ("figures.state", config["figures"]["state"]),
    ):
        yield from _one_of(key, value, states, "periodic.states")
    if fit["geometry"] == "cone_plate" and fit["state"] != config["cone_plate"]["state"]:
        yield (
            f"fit.state = {fit['state']!r} is invalid: must be cone_plate.state = "
            f"{config['cone_plate']['state']!r} (fit.geometry = 'cone_plate': the cone-plate "
            "table holds that state only)"
        )
    frictionless = fit["stress_law"]["frictionless_state"]
    others = [s for s in states if s != fit["state"]]
    if frictionless is not None and frictionless not in others:
        yield (
            f"fit.stress_law.frictionless_state = {frictionless!r} is invalid: must be null or "
            f"one of periodic.states other than fit.state = {fit['state']!r} ({', '.join(others)})"
        )
    xc = config["crosscheck"]
    matched = list(xc["states"])
    for name, production in xc["production_states"].items():
        key = f"crosscheck.production_states.{name}"
        if name not in matched:
            yield f"{key} is invalid: must name one of crosscheck.states ({', '.join(matched)})"
        yield from _one_of(key, production, states, "periodic.states")


def _state_key(config: Config, state: str, key: str, section: str = "periodic") -> str:
    """The config key a periodic state's ``key`` comes from: the state's own, or the one of
    ``section`` (periodic for the run lists, interactions or numerics for the force field)."""
    own = config["periodic"]["states"][state] or {}
    return f"periodic.states.{state}.{key}" if key in own else f"{section}.{key}"


def _state_runs(config: Config) -> Iterator[str]:
    """The fitted state has rows (a rate or a stress); the figures' state has a rate run."""
    states = config["periodic"]["states"]
    fit, fig_state = config["fit"], config["figures"]["state"]
    rate, stress = "shear_rates_1_per_s", "shear_stresses_pa"
    state = fit["state"]
    if fit["geometry"] == "periodic" and state in states:
        if not state_list(config, state, rate) and not state_list(config, state, stress):
            yield (
                f"{_state_key(config, state, rate)} = [] and {_state_key(config, state, stress)} "
                f"= [] are invalid: the fitted state {state!r} (fit.state) needs at least one "
                "rate or stress"
            )
    if fig_state in states and not state_list(config, fig_state, rate):
        yield (
            f"{_state_key(config, fig_state, rate)} = [] is invalid: must hold at least one rate: "
            f"the particle and time-series figures show the rate-controlled runs of state "
            f"{fig_state!r} (figures.state)"
        )


def _particle_rate(config: Config) -> Iterator[str]:
    fig = config["figures"]
    rate, state = fig["particles_shear_rate_1_per_s"], fig["state"]
    if rate is None or state not in config["periodic"]["states"]:
        return  # no rate at all, or no such state: reported above
    rates = state_list(config, state, "shear_rates_1_per_s")
    if not any(math.isclose(rate, r, rel_tol=1e-9) for r in rates):
        yield (
            f"figures.particles_shear_rate_1_per_s = {rate!r} is invalid: must be one of the rates "
            f"of state {state!r} ({_state_key(config, state, 'shear_rates_1_per_s')}: "
            f"{', '.join(_g(r) for r in rates)})"
        )


def _lubrication_gaps(config: Config) -> Iterator[str]:
    """h_min < h_max of every periodic state whose lubrication is on (pair lubricate/stf
    refuses h_min >= h_max)."""
    inter = config["interactions"]
    found: dict[str, list[str]] = {}  # line -> the states it holds for
    for state, own in config["periodic"]["states"].items():
        own = own or {}
        on, h_min, h_max = (
            own.get(k, inter[k])
            for k in ("lubrication", "lubrication_min_gap_a", "lubrication_max_gap_a")
        )
        if on and h_min >= h_max:
            lo = _state_key(config, state, "lubrication_min_gap_a", "interactions")
            hi = _state_key(config, state, "lubrication_max_gap_a", "interactions")
            line = f"{lo} = {h_min!r} is invalid: must be < {hi} = {h_max!r}"
            found.setdefault(line, []).append(state)
    for line, states in found.items():
        yield f"{line} (states {', '.join(states)})"


def _core_range(config: Config) -> Iterator[str]:
    lo, hi = config["cone_plate"]["profile_core_range"]
    if lo >= hi:
        yield (
            f"cone_plate.profile_core_range = {[lo, hi]!r} is invalid: must be [lo, hi] with "
            "lo < hi"
        )


def _repulsion_bound(config: Config) -> Iterator[str]:
    """Contacts can form in the workflow: in every state, the repulsion's largest force at
    contact (stf.units.ReducedUnits.contact_repulsion_n: the large-large pair at h = 0) must not
    exceed 4 pi a_L^2 sigma_max, the stress sigma_max acting on the whole surface of the large
    sphere (radius a_L; a generous bound on one pair's force, a few times the mean contact force
    ~ 4 pi a^2 sigma / (phi Z)). sigma_max is the largest stress the config drives anywhere: of
    every state's imposed stresses, the cone plate's, and eta_f gd eta_r,guess at every rate
    (eta_r,guess = periodic.stress_control.relative_viscosity_guess, the workflow's estimate).
    A state that only runs below the onset is not refused: contacts form at the config's
    largest stress, with the same repulsion."""
    inter, sus, per = config["interactions"], config["suspension"], config["periodic"]
    a_large = 0.5 * float(sus["particle_diameter_m"]) * float(sus["radius_ratio"])
    eta_guess = float(sus["fluid_viscosity_pa_s"]) * float(
        per["stress_control"]["relative_viscosity_guess"]
    )
    drives = [
        (s, "cone_plate.shear_stresses_pa") for s in config["cone_plate"]["shear_stresses_pa"]
    ]
    for state in per["states"]:
        drives += [
            (s, _state_key(config, state, "shear_stresses_pa"))
            for s in state_list(config, state, "shear_stresses_pa")
        ]
        drives += [
            (eta_guess * r, _state_key(config, state, "shear_rates_1_per_s"))
            for r in state_list(config, state, "shear_rates_1_per_s")
        ]
    if not drives:
        return
    sigma, where = max(drives)
    push = 4.0 * math.pi * a_large**2 * sigma
    found: dict[str, list[str]] = {}
    for state, own in per["states"].items():
        merged = {**inter, **{k: v for k, v in (own or {}).items() if k in inter}}
        if not merged["repulsion"]:
            continue
        u = units.ReducedUnits.from_config({**config, "interactions": merged})
        at_contact = u.contact_repulsion_n(float(sus["radius_ratio"]))
        if at_contact <= push:
            continue
        key = "surface_potential_v" if u.repulsion_form == "double_layer" else "repulsion_force_n"
        value = float(merged[key])
        # the contact force goes as psi0^2 (double layer) or F0 (yukawa/colloid)
        ratio = push / at_contact
        bound = value * (math.sqrt(ratio) if key == "surface_potential_v" else ratio)
        line = (
            f"{_state_key(config, state, key, 'interactions')} = {value:g} is invalid: must be "
            f"<= {bound:.3g} so that contacts can form: above it the repulsion at contact "
            f"({at_contact:.3g} N, large-large pair) exceeds 4 pi a_L^2 sigma_max = {push:.3g} N, "
            f"sigma_max = {sigma:.3g} Pa the largest imposed or estimated stress ({where})"
        )
        found.setdefault(line, []).append(state)
    for line, states in found.items():
        yield f"{line} (states {', '.join(states)})"


def _oscillation(config: Config) -> Iterator[str]:
    """More cycles than the discarded transient, at most one pair frame per sample, and every
    oscillatory state one of periodic.states."""
    osc = config["oscillatory"]
    if osc["cycles"] <= osc["transient_cycles"]:
        yield (
            f"oscillatory.cycles = {osc['cycles']!r} is invalid: must be > "
            f"oscillatory.transient_cycles = {osc['transient_cycles']!r}"
        )
    if osc["contact_frames_per_cycle"] > osc["samples_per_cycle"]:
        yield (
            f"oscillatory.contact_frames_per_cycle = {osc['contact_frames_per_cycle']!r} is "
            f"invalid: must be <= oscillatory.samples_per_cycle = {osc['samples_per_cycle']!r}"
        )
    states = list(config["periodic"]["states"])
    for i, state in enumerate(osc["states"]):
        yield from _one_of(f"oscillatory.states[{i}]", state, states, "periodic.states")


def _film_law(config: Config) -> Iterator[str]:
    """The plate's oscillatory film law (results/fit/oscillatory_law.json) is the oscillatory
    table's at fit.state and fit.solid_fraction: fit.film_law = oscillatory needs the stage to
    run both, and rmm.frequencies_hz inside the oscillatory frequencies (the law is not
    extrapolated in frequency). Without it, a stage of other states simply makes no law."""
    osc, fit = config["oscillatory"], config["fit"]
    if fit["film_law"] != "oscillatory":
        return
    if not osc["enabled"]:
        yield (
            "fit.film_law = 'oscillatory' is invalid: needs oscillatory.enabled = true (the "
            "film law results/fit/oscillatory_law.json comes from the oscillatory table)"
        )
        return
    if fit["state"] not in osc["states"]:
        yield (
            f"oscillatory.states = {osc['states']!r} is invalid: must include fit.state = "
            f"{fit['state']!r} (the plate's oscillatory film law is that state's)"
        )
    phis = config["periodic"]["solid_fractions"]
    if not any(math.isclose(p, fit["solid_fraction"], abs_tol=1e-6) for p in phis):
        yield (
            f"fit.solid_fraction = {fit['solid_fraction']!r} is invalid: must be one of "
            f"periodic.solid_fractions ({', '.join(_g(p) for p in phis)}) with "
            "oscillatory.enabled (the plate's oscillatory film law is at that phi)"
        )
    lo, hi = min(osc["frequencies_hz"]), max(osc["frequencies_hz"])
    outside = [
        f for f in config["rmm"]["frequencies_hz"] if not lo * (1 - 1e-9) <= f <= hi * (1 + 1e-9)
    ]
    if outside:
        yield (
            f"rmm.frequencies_hz = {outside[0]:g} is invalid: with fit.film_law = 'oscillatory' "
            f"each must lie in [{_g(lo)}, {_g(hi)}] Hz, the range of oscillatory.frequencies_hz "
            "(the oscillatory law is not extrapolated in frequency)"
        )


#: what each convergence factor varies: the state keys that set it (their section's default
#: when the state does not set them)
CONVERGENCE_FACTOR_KEYS = {
    "stokes": (("numerics", "stokes_number"),),
    "stiffness": (
        ("numerics", "contact_force_per_rate"),
        ("numerics", "contact_force_floor"),
        ("numerics", "target_max_overlap"),
        ("interactions", "contact_model"),
    ),
    "size": (("packing", "n_particles"),),
    "strain": (("periodic", "strain"),),
}


def factor_setting(config: Config, state: str, factor: str) -> tuple[Any, ...]:
    """The values of ``state`` that set convergence ``factor`` (CONVERGENCE_FACTOR_KEYS)."""
    own = config["periodic"]["states"][state] or {}
    return tuple(
        own.get(key, config[section][key]) for section, key in CONVERGENCE_FACTOR_KEYS[factor]
    )


def _convergence(config: Config) -> Iterator[str]:
    """Every convergence series names >= 2 periodic states that differ in its factor, the first
    at the production state's setting of it, and the production state is one of periodic.states
    (a matrix that varies nothing is refused)."""
    conv = config["convergence"]
    factors = conv["factors"]
    if not factors:
        return
    states = list(config["periodic"]["states"])
    yield from _one_of(
        "convergence.production_state", conv["production_state"], states, "periodic.states"
    )
    for factor, series in factors.items():
        key = f"convergence.factors.{factor}"
        missing = [s for s in series if s not in states]
        if missing:
            yield (
                f"{key} = {series!r} is invalid: {', '.join(missing)} must be one of "
                f"periodic.states ({', '.join(states)})"
            )
            continue
        settings = {factor_setting(config, s, factor) for s in series}
        keys = ", ".join(k for _, k in CONVERGENCE_FACTOR_KEYS[factor])
        if len(series) < 2 or len(settings) < 2:
            yield (
                f"{key} = {series!r} is invalid: must name >= 2 states that differ in {keys} "
                f"(these give {len(settings)} value{'s' if len(settings) != 1 else ''}: the "
                "series varies nothing to extrapolate in)"
            )
            continue
        production = conv["production_state"]
        if production in states and factor_setting(config, series[0], factor) != factor_setting(
            config, production, factor
        ):
            yield (
                f"{key} = {series!r} is invalid: its first state must have the production "
                f"state's {keys} (that of {production!r}: the extrapolation's shift is measured "
                "from the series' first state)"
            )


def _couette(config: Config) -> Iterator[str]:
    """The Couette runs' steady window fits into their strain, and the walls are thicker than
    the interaction range of the state they run (a suspension sphere must not feel the empty
    space behind a wall)."""
    cw = config["couette"]
    yield from _window("couette", cw, "strain", cw["strain"])
    state = cw["state"]
    if state not in config["periodic"]["states"]:
        return  # reported by _state_names
    own = config["periodic"]["states"][state] or {}
    inter = {**config["interactions"], **own}
    u = units.ReducedUnits.from_config({**config, "interactions": inter})
    reach = interaction_range(
        config["suspension"]["radius_ratio"],
        inter["lubrication_max_gap_a"] if inter["lubrication"] else 0.0,
        inter["repulsion_cutoff_lengths"] * u.repulsion_length_a if inter["repulsion"] else 0.0,
    )
    thickness = cw["wall_thickness_diameters"]
    if 2.0 * thickness < reach:
        yield (
            f"couette.wall_thickness_diameters = {thickness!r} is invalid: must be >= the "
            f"interaction range {_g(reach / 2.0)} diameters (state {state!r})"
        )
