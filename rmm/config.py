"""The plate configuration (the ``rmm:`` section of config.yaml, or a PLATE.yaml file).

``validate_plate_config(section)`` checks and normalises a section (cheap, no file access:
the workflow calls it at parse time, when results/fit/law.json may not exist yet) and
raises ValueError naming the field, e.g. ``rmm.layers[0].poisson_ratio``.
``build_model(cfg)`` turns a normalised section into solver objects; it loads law files
and reports a missing one by its field name.

Keys (SI units; defaults are the original study's plate):

- ``layers``: list, bottom to top, of {thickness_m, youngs_modulus_pa, poisson_ratio,
  density_kg_m3, loss_factor}; ``layer_count``: repeat a single listed layer.
- ``interfaces``: one entry for all or one per interface: {type: bonded}, {type: slip},
  {type: viscous, c_eq_pa_s_per_m}, {type: stf, film_thickness_m, law} where law is a
  path to a law JSON (rheology.law) or an inline law dict.
- ``load``: {type: line|strip, amplitude_n_per_m (total force per unit length), face:
  bottom|top, width_m (strip)}.
- ``frequencies_hz``: list, or {start, stop, count, spacing: log|linear}.
- ``observation_half_width_m``: half-width X of the plate section over which dissipation
  and slip-rate statistics are taken.
- ``numerics``: contour, batching, solver (``compiled`` or ``recursion`` O(N), ``dense`` reference)
  and the memory bound of a run (bytes); ``stf_iteration``: equivalent-linear iteration
  (film viscosity statistic, optional threshold strain); ``blast``: Friedlander pulse and
  synthesis window; ``workflow``: case parameters used only by the Snakemake rules (ignored
  by the CLI), including ``design_map`` (rmm.design) and ``uncertainty`` (law covariance
  sampling).
- an stf interface may carry ``film_density_kg_m3`` (number, ``suspension`` resolved from
  the config's suspension section by ``validate_plate_config(..., suspension=...)``, or
  null): the film's inertia (rmm.film.couette_impedance).
"""

from __future__ import annotations

import copy
import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

STUDY_QUADRATIC_LAW = {
    "model": "quadratic",
    "parameters": {"c0": 1.992, "c1": -0.0015, "c2": 4.0e-5},
}

DEFAULT_LAYER = {
    "thickness_m": 0.02,
    "youngs_modulus_pa": 200.0e9,
    "poisson_ratio": 0.30,
    "density_kg_m3": 7850.0,
    "loss_factor": 0.0,
}

DEFAULTS: dict[str, Any] = {
    "layers": [DEFAULT_LAYER],
    "layer_count": 5,
    "interfaces": [{"type": "stf", "film_thickness_m": 1.0e-3, "law": "results/fit/law.json"}],
    "load": {"type": "line", "amplitude_n_per_m": 1.0, "face": "bottom"},
    "frequencies_hz": {"start": 100.0, "stop": 20000.0, "count": 40, "spacing": "log"},
    "observation_half_width_m": 0.5,
    "numerics": {
        "dip_nodes": 320,
        "tail_nodes": 320,
        "delta_per_thickness": 0.2,
        "k1_factor": 1.5,
        "k2_factor": 20.0,
        "x_points": 201,
        "chunk_systems": 4096,
        "dip_node_factor": 0.65,
        "max_dip_growth": 2.0,
        "solver": "compiled",
        "memory_limit_bytes": 2.0e9,
    },
    "stf_iteration": {
        "effective_rate": "energy_equivalent",
        "relaxation": 1.0,
        "tolerance": 1.0e-4,
        "max_iterations": 40,
        "initial_rate_1_per_s": 1.0e-3,
        "threshold_strain": None,
    },
    "blast": {
        "peak_pressure_pa": 1.0e7,
        "positive_duration_s": 1.0e-3,
        "decay": 1.0,
        "width_m": 0.5,
        "window_s": 0.02,
        "time_samples": 128,
        "shift_factor": 3.0,
        "energy_window_fraction": 0.5,
    },
    "workflow": {
        "thickening_amplitude_n_per_m": "auto",
        "thickening_rate_factor": 3.0,
        "comparison_law": STUDY_QUADRATIC_LAW,
        "dispersion": {"frequencies_hz": {"start": 200.0, "stop": 20000.0, "count": 25}},
        "design_map": {
            "materials": ["steel", "polyurea"],
            "film_thickness_m": [1.0e-6, 3.0e-5, 1.0e-3],
            "frequencies_hz": [1000.0],
            "load_amplitude_n_per_m": 1.0e6,
            "c_sweep_count": 9,
            "blast_time_samples": 32,
            "blast_window_s": 0.01,
            "contour_nodes": 128,
            "max_iterations": 12,
        },
        "uncertainty": {
            "method": "linearised",
            "samples": 8,
            "seed": 20261217,
            "cases": ["stf_thick"],
        },
    },
}
DESIGN_MAP_MATERIALS = ("steel", "aluminium", "pmma", "polyurea")

_LAYER_KEYS = {
    "thickness_m": ("pos",),
    "youngs_modulus_pa": ("pos",),
    "poisson_ratio": ("open", -1.0, 0.5),
    "density_kg_m3": ("pos",),
    "loss_factor": ("half", 0.0, 1.0),
}
_NUMERICS = {
    "dip_nodes": ("int", 8, 100000),
    "tail_nodes": ("int", 8, 100000),
    "delta_per_thickness": ("open", 0.0, 5.0),
    "k1_factor": ("open", 1.0, 100.0),
    "k2_factor": ("open", 0.0, 200.0),
    "x_points": ("int", 3, 100000),
    "chunk_systems": ("int", 1, 10000000),
    "dip_node_factor": ("half", 0.0, 100.0),
    "max_dip_growth": ("lclosed", 0.0, 20.0),
    "solver": ("enum", "compiled", "recursion", "dense"),
    "memory_limit_bytes": ("lclosed", 0.0, 1.0e13),
}
_STF = {
    "effective_rate": ("enum", "energy_equivalent", "dissipation_weighted", "max", "rms"),
    "relaxation": ("lclosed", 0.0, 1.0),
    "tolerance": ("open", 0.0, 1.0),
    "max_iterations": ("int", 1, 10000),
    "initial_rate_1_per_s": ("pos",),
}
_BLAST = {
    "peak_pressure_pa": ("pos",),
    "positive_duration_s": ("pos",),
    "decay": ("half", 0.0, math.inf),
    "width_m": ("pos",),
    "window_s": ("pos",),
    "time_samples": ("even", 16, 1 << 20),
    "shift_factor": ("open", 0.0, 50.0),
    "energy_window_fraction": ("lclosed", 0.0, 1.0),
}


def _fail(path: str, value: Any, what: str) -> None:
    raise ValueError(f"{path} = {value!r} is invalid: {what}")


def _number(path: str, value: Any, rule: tuple) -> float | int | str:
    kind = rule[0]
    if kind == "enum":
        if value not in rule[1:]:
            _fail(path, value, "must be one of " + ", ".join(repr(v) for v in rule[1:]))
        return value
    if isinstance(value, str):
        # PyYAML reads 200.0e9 (no exponent sign) as a string: accept numeric strings
        try:
            value = float(value)
        except ValueError:
            _fail(path, value, "must be a number")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(path, value, "must be a number")
    if not math.isfinite(float(value)):
        _fail(path, value, "must be finite")
    if kind in ("int", "even"):
        if float(value) != int(value):
            _fail(path, value, "must be an integer")
        v = int(value)
        if not rule[1] <= v <= rule[2]:
            _fail(path, value, f"must be an integer in [{rule[1]}, {rule[2]}]")
        if kind == "even" and v % 2:
            _fail(path, value, "must be an even integer")
        return v
    v = float(value)
    if kind == "pos" and not v > 0:
        _fail(path, value, "must be > 0")
    if kind == "open" and not rule[1] < v < rule[2]:
        _fail(path, value, f"must be in ({rule[1]:g}, {rule[2]:g})")
    if kind == "half" and not rule[1] <= v < rule[2]:
        _fail(path, value, f"must be in [{rule[1]:g}, {rule[2]:g})")
    if kind == "lclosed" and not rule[1] < v <= rule[2]:
        _fail(path, value, f"must be in ({rule[1]:g}, {rule[2]:g}]")
    return v


def _mapping(path: str, value: Any, rules: Mapping[str, tuple], defaults: Mapping) -> dict:
    if not isinstance(value, Mapping):
        _fail(path, value, "must be a mapping")
    unknown = sorted(set(value) - set(rules))
    if unknown:
        raise ValueError(
            f"{path}: unknown key(s) {', '.join(map(repr, unknown))}; allowed: {', '.join(rules)}"
        )
    out = {}
    for key, rule in rules.items():
        v = value.get(key, defaults.get(key))
        if v is None:
            raise ValueError(f"{path}.{key} is required")
        out[key] = _number(f"{path}.{key}", v, rule)
    return out


def _law(path: str, law: Any) -> str | dict:
    if isinstance(law, str):
        if not law.strip():
            _fail(path, law, "must be a law JSON path or an inline law mapping")
        return law
    if isinstance(law, Mapping):
        if not isinstance(law.get("model"), str):
            raise ValueError(f"{path}.model is required (a law model name, e.g. 'quadratic')")
        if not isinstance(law.get("parameters"), Mapping):
            raise ValueError(f"{path}.parameters is required (a mapping name -> value)")
        for name, v in law["parameters"].items():
            _number(f"{path}.parameters.{name}", v, ("open", -math.inf, math.inf))
        return copy.deepcopy(dict(law))
    _fail(path, law, "must be a law JSON path or an inline law mapping")
    raise AssertionError


def _interface(path: str, d: Any) -> dict:
    if not isinstance(d, Mapping):
        _fail(path, d, "must be a mapping with a 'type'")
    kind = d.get("type")
    allowed = {
        "bonded": {"type"},
        "slip": {"type"},
        "viscous": {"type", "c_eq_pa_s_per_m"},
        "stf": {"type", "film_thickness_m", "law", "film_density_kg_m3"},
    }
    if kind not in allowed:
        _fail(f"{path}.type", kind, "must be one of 'bonded', 'slip', 'viscous', 'stf'")
    unknown = sorted(set(d) - allowed[kind])
    if unknown:
        raise ValueError(
            f"{path}: unknown key(s) {', '.join(map(repr, unknown))} for type {kind!r}; "
            f"allowed: {', '.join(sorted(allowed[kind]))}"
        )
    out: dict[str, Any] = {"type": kind}
    if kind == "viscous":
        if "c_eq_pa_s_per_m" not in d:
            raise ValueError(f"{path}.c_eq_pa_s_per_m is required for a viscous interface")
        out["c_eq_pa_s_per_m"] = _number(
            f"{path}.c_eq_pa_s_per_m", d["c_eq_pa_s_per_m"], ("half", 0.0, math.inf)
        )
    if kind == "stf":
        for key in ("film_thickness_m", "law"):
            if key not in d:
                raise ValueError(f"{path}.{key} is required for an stf interface")
        out["film_thickness_m"] = _number(
            f"{path}.film_thickness_m", d["film_thickness_m"], ("pos",)
        )
        out["law"] = _law(f"{path}.law", d["law"])
        rho = d.get("film_density_kg_m3")
        if rho is not None and rho != "suspension":
            rho = _number(f"{path}.film_density_kg_m3", rho, ("pos",))
        out["film_density_kg_m3"] = rho
    return out


def _film_density(path: str, rho: Any, suspension: Mapping[str, Any] | None) -> float | None:
    """``suspension``: phi rho_p + (1 - phi) rho_f of the config's suspension section (left
    as is without that section, e.g. in a PLATE.yaml for the CLI; build_model refuses it)."""
    if rho != "suspension" or suspension is None:
        return rho  # unresolved 'suspension' is refused by build_model
    from rmm.film import suspension_density

    keys = ("solid_fraction", "particle_density_kg_m3", "fluid_density_kg_m3")
    missing = [k for k in keys if not isinstance(suspension.get(k), (int, float))]
    if missing:
        raise ValueError(
            f"{path} = 'suspension' needs suspension.{missing[0]} (a number) in the config"
        )
    return suspension_density(*(float(suspension[k]) for k in keys))


def _frequencies(path: str, v: Any) -> list[float]:
    if isinstance(v, Mapping):
        rules = {
            "start": ("pos",),
            "stop": ("pos",),
            "count": ("int", 1, 100000),
            "spacing": ("enum", "log", "linear"),
        }
        m = _mapping(path, v, rules, {"spacing": "log"})
        if m["stop"] < m["start"]:
            _fail(f"{path}.stop", m["stop"], f"must be >= start ({m['start']:g})")
        fn = np.geomspace if m["spacing"] == "log" else np.linspace
        return [float(x) for x in fn(m["start"], m["stop"], m["count"])]
    if isinstance(v, (list, tuple)) and v:
        out = []
        for i, x in enumerate(v):
            out.append(float(_number(f"{path}[{i}]", x, ("pos",))))
        return out
    _fail(path, v, "must be a non-empty list of frequencies > 0 or {start, stop, count, spacing}")
    raise AssertionError


TOP_KEYS = (
    "layers",
    "layer_count",
    "interfaces",
    "load",
    "frequencies_hz",
    "observation_half_width_m",
    "numerics",
    "stf_iteration",
    "blast",
    "workflow",
)


def validate_plate_config(
    section: Mapping[str, Any] | None,
    prefix: str = "rmm",
    suspension: Mapping[str, Any] | None = None,
) -> dict:
    """Check and normalise a plate section; raises ValueError naming the offending field.

    The result has ``layers`` expanded to N entries, ``interfaces`` to N-1 entries,
    ``frequencies_hz`` as a list, and every default filled. No file is opened.
    ``suspension`` (the config's suspension section) resolves a film density given as
    ``suspension``.
    """
    section = {} if section is None else section
    if not isinstance(section, Mapping):
        _fail(prefix, section, "must be a mapping")
    unknown = sorted(set(section) - set(TOP_KEYS))
    if unknown:
        raise ValueError(
            f"{prefix}: unknown key(s) {', '.join(map(repr, unknown))}; "
            f"allowed: {', '.join(TOP_KEYS)}"
        )
    out: dict[str, Any] = {}
    layers = section.get("layers", DEFAULTS["layers"])
    if not isinstance(layers, (list, tuple)) or not layers:
        _fail(f"{prefix}.layers", layers, "must be a non-empty list of layers")
    checked = [
        _mapping(f"{prefix}.layers[{i}]", lay, _LAYER_KEYS, {"loss_factor": 0.0})
        for i, lay in enumerate(layers)
    ]
    if "layer_count" in section or ("layers" not in section):
        count = section.get("layer_count", DEFAULTS["layer_count"])
        count = _number(f"{prefix}.layer_count", count, ("int", 1, 200))
        if len(checked) == 1:
            checked = checked * count
        elif count != len(checked):
            _fail(
                f"{prefix}.layer_count",
                count,
                f"must equal the number of listed layers ({len(checked)}) or list one layer",
            )
    out["layers"] = checked
    n = len(checked)
    out["layer_count"] = n
    ifs = section.get("interfaces", DEFAULTS["interfaces"])
    if not isinstance(ifs, (list, tuple)) or (n > 1 and not ifs):
        _fail(f"{prefix}.interfaces", ifs, "must be a list with one entry or one per interface")
    ifs_checked = [_interface(f"{prefix}.interfaces[{i}]", d) for i, d in enumerate(ifs)]
    for i, d in enumerate(ifs_checked):
        if d["type"] == "stf":
            d["film_density_kg_m3"] = _film_density(
                f"{prefix}.interfaces[{i}].film_density_kg_m3", d["film_density_kg_m3"], suspension
            )
    if n == 1:
        ifs_checked = []
    elif len(ifs_checked) == 1:
        ifs_checked = [copy.deepcopy(ifs_checked[0]) for _ in range(n - 1)]
    elif len(ifs_checked) != n - 1:
        _fail(
            f"{prefix}.interfaces",
            f"<{len(ifs_checked)} entries>",
            f"{n} layers need one entry or {n - 1} entries",
        )
    out["interfaces"] = ifs_checked
    load = section.get("load", DEFAULTS["load"])
    if not isinstance(load, Mapping):
        _fail(f"{prefix}.load", load, "must be a mapping")
    lrules = {
        "type": ("enum", "line", "strip"),
        "amplitude_n_per_m": ("pos",),
        "face": ("enum", "bottom", "top"),
    }
    ltype = load.get("type", "line")
    if ltype == "strip":
        lrules["width_m"] = ("pos",)
    out["load"] = _mapping(f"{prefix}.load", load, lrules, {**DEFAULTS["load"], "type": ltype})
    if out["load"]["type"] == "line" and out["load"]["face"] == "top":
        _fail(
            f"{prefix}.load.face",
            "top",
            "a line load on the top face makes u_z(top, x=0) log-divergent; use type: strip",
        )
    out["frequencies_hz"] = _frequencies(
        f"{prefix}.frequencies_hz", section.get("frequencies_hz", DEFAULTS["frequencies_hz"])
    )
    out["observation_half_width_m"] = _number(
        f"{prefix}.observation_half_width_m",
        section.get("observation_half_width_m", DEFAULTS["observation_half_width_m"]),
        ("pos",),
    )
    for key, rules in (("numerics", _NUMERICS), ("blast", _BLAST)):
        out[key] = _mapping(f"{prefix}.{key}", section.get(key, {}), rules, DEFAULTS[key])
    out["stf_iteration"] = _stf_iteration(
        f"{prefix}.stf_iteration", section.get("stf_iteration", {})
    )
    wf = section.get("workflow", {})
    if not isinstance(wf, Mapping):
        _fail(f"{prefix}.workflow", wf, "must be a mapping")
    wkeys = (
        "thickening_amplitude_n_per_m",
        "thickening_rate_factor",
        "comparison_law",
        "dispersion",
        "design_map",
        "uncertainty",
    )
    unknown = sorted(set(wf) - set(wkeys))
    if unknown:
        raise ValueError(
            f"{prefix}.workflow: unknown key(s) {', '.join(map(repr, unknown))}; "
            f"allowed: {', '.join(wkeys)}"
        )
    wd = DEFAULTS["workflow"]
    out["workflow"] = {
        "thickening_amplitude_n_per_m": (
            "auto"
            if wf.get("thickening_amplitude_n_per_m", wd["thickening_amplitude_n_per_m"]) == "auto"
            else _number(
                f"{prefix}.workflow.thickening_amplitude_n_per_m",
                wf.get("thickening_amplitude_n_per_m"),
                ("pos",),
            )
        ),
        "thickening_rate_factor": _number(
            f"{prefix}.workflow.thickening_rate_factor",
            wf.get("thickening_rate_factor", wd["thickening_rate_factor"]),
            ("open", 1.0, 1.0e6),
        ),
        "comparison_law": _law(
            f"{prefix}.workflow.comparison_law", wf.get("comparison_law", wd["comparison_law"])
        ),
    }
    disp = wf.get("dispersion", wd["dispersion"])
    if not isinstance(disp, Mapping) or set(disp) - {"frequencies_hz"}:
        _fail(f"{prefix}.workflow.dispersion", disp, "must be {frequencies_hz: ...}")
    out["workflow"]["dispersion"] = {
        "frequencies_hz": _frequencies(
            f"{prefix}.workflow.dispersion.frequencies_hz",
            disp.get("frequencies_hz", wd["dispersion"]["frequencies_hz"]),
        )
    }
    out["workflow"]["design_map"] = _design_map(
        f"{prefix}.workflow.design_map", wf.get("design_map", {})
    )
    out["workflow"]["uncertainty"] = _uncertainty(
        f"{prefix}.workflow.uncertainty", wf.get("uncertainty", {})
    )
    return out


def _stf_iteration(path: str, d: Any) -> dict:
    """The stf_iteration mapping; threshold_strain may be null (off)."""
    if not isinstance(d, Mapping):
        _fail(path, d, "must be a mapping")
    rest = {k: v for k, v in d.items() if k != "threshold_strain"}
    out = _mapping(path, rest, _STF, DEFAULTS["stf_iteration"])
    thr = d.get("threshold_strain")
    out["threshold_strain"] = (
        None if thr is None else _number(f"{path}.threshold_strain", thr, ("pos",))
    )
    return out


def _positive_list(path: str, v: Any) -> list[float]:
    if not isinstance(v, (list, tuple)) or not v:
        _fail(path, v, "must be a non-empty list of numbers > 0")
    return [float(_number(f"{path}[{i}]", x, ("pos",))) for i, x in enumerate(v)]


def _design_map(path: str, d: Any) -> dict:
    """Grid of the design-map stage (materials from DESIGN_MAP_MATERIALS)."""
    dd = DEFAULTS["workflow"]["design_map"]
    if not isinstance(d, Mapping):
        _fail(path, d, "must be a mapping")
    unknown = sorted(set(d) - set(dd))
    if unknown:
        raise ValueError(
            f"{path}: unknown key(s) {', '.join(map(repr, unknown))}; allowed: {', '.join(dd)}"
        )
    mats = d.get("materials", dd["materials"])
    if not isinstance(mats, (list, tuple)) or not mats:
        _fail(f"{path}.materials", mats, "must be a non-empty list")
    for i, m in enumerate(mats):
        if m not in DESIGN_MAP_MATERIALS:
            _fail(f"{path}.materials[{i}]", m, "must be one of " + ", ".join(DESIGN_MAP_MATERIALS))
    out: dict[str, Any] = {"materials": list(mats)}
    for key in ("film_thickness_m", "frequencies_hz"):
        out[key] = _positive_list(f"{path}.{key}", d.get(key, dd[key]))
    out["load_amplitude_n_per_m"] = float(
        _number(
            f"{path}.load_amplitude_n_per_m",
            d.get("load_amplitude_n_per_m", dd["load_amplitude_n_per_m"]),
            ("pos",),
        )
    )
    out["c_sweep_count"] = _number(
        f"{path}.c_sweep_count", d.get("c_sweep_count", dd["c_sweep_count"]), ("int", 3, 1000)
    )
    out["blast_time_samples"] = _number(
        f"{path}.blast_time_samples",
        d.get("blast_time_samples", dd["blast_time_samples"]),
        ("even", 16, 1 << 16),
    )
    out["blast_window_s"] = float(
        _number(f"{path}.blast_window_s", d.get("blast_window_s", dd["blast_window_s"]), ("pos",))
    )
    out["contour_nodes"] = _number(
        f"{path}.contour_nodes", d.get("contour_nodes", dd["contour_nodes"]), ("int", 8, 100000)
    )
    out["max_iterations"] = _number(
        f"{path}.max_iterations", d.get("max_iterations", dd["max_iterations"]), ("int", 1, 10000)
    )
    return out


def _uncertainty(path: str, d: Any) -> dict:
    """Propagation of the law's parameter covariance (rmm.uncertainty): method linearised
    (one run per parameter), sampling (``samples`` draws; 0 = off) or off."""
    du = DEFAULTS["workflow"]["uncertainty"]
    if not isinstance(d, Mapping):
        _fail(path, d, "must be a mapping")
    unknown = sorted(set(d) - set(du))
    if unknown:
        raise ValueError(
            f"{path}: unknown key(s) {', '.join(map(repr, unknown))}; allowed: {', '.join(du)}"
        )
    cases = d.get("cases", du["cases"])
    allowed = ("stf_unit", "stf_thick")
    if not isinstance(cases, (list, tuple)) or any(c not in allowed for c in cases):
        _fail(f"{path}.cases", cases, "must be a list of " + ", ".join(allowed))
    method = d.get("method", du["method"])
    if method not in ("linearised", "sampling", "none"):
        _fail(f"{path}.method", method, "must be one of 'linearised', 'sampling', 'none'")
    return {
        "method": method,
        "samples": _number(f"{path}.samples", d.get("samples", du["samples"]), ("int", 0, 10000)),
        "seed": _number(f"{path}.seed", d.get("seed", du["seed"]), ("int", 0, 2**63 - 1)),
        "cases": list(cases),
    }


def law_files(cfg: Mapping[str, Any]) -> list[str]:
    """Law JSON paths referenced by the (normalised) section's interfaces."""
    seen: list[str] = []
    for itf in cfg["interfaces"]:
        law = itf.get("law")
        if isinstance(law, str) and law not in seen:
            seen.append(law)
    return seen


def load_law(spec: str | Mapping[str, Any], field: str, base_dir: str | Path = "."):
    """Callable eta(gd) from a path or an inline dict (rheology.law); names ``field`` on error."""
    from rheology import law as stf_law  # lazy: only needed for STF interfaces

    if isinstance(spec, str):
        path = Path(spec)
        if not path.is_absolute():
            path = Path(base_dir) / path
        if not path.is_file():
            raise ValueError(f"{field} = {spec!r}: law file does not exist ({path})")
        try:
            return stf_law.load_law(path)
        except (ValueError, KeyError, json.JSONDecodeError) as exc:
            raise ValueError(f"{field} = {spec!r}: {exc}") from exc
    try:
        return stf_law.law_from_dict(dict(spec))
    except (ValueError, KeyError) as exc:
        raise ValueError(f"{field}: {exc}") from exc


def build_model(cfg: Mapping[str, Any], base_dir: str | Path = ".", laws: Mapping | None = None):
    """Solver objects from a normalised section.

    Returns dict with plate, load, frequencies (array), numerics, stf (StfOptions),
    blast (BlastSpec). ``laws`` maps interface index -> callable to override the
    configured law (used by tests and by the workflow's Newtonian case).
    """
    from rmm.blast import BlastSpec
    from rmm.contour import ContourSpec
    from rmm.plate import Interface, Layer, Plate
    from rmm.response import Load, Numerics, StfOptions

    layers = [Layer(**lay) for lay in cfg["layers"]]
    cache: dict[str, Any] = {}
    interfaces = []
    for i, d in enumerate(cfg["interfaces"]):
        kind = d["type"]
        if kind == "stf":
            if laws is not None and i in laws:
                law, name = laws[i], "override"
            else:
                key = json.dumps(d["law"], sort_keys=True)
                if key not in cache:
                    cache[key] = load_law(d["law"], f"rmm.interfaces[{i}].law", base_dir)
                law = cache[key]
                name = d["law"] if isinstance(d["law"], str) else d["law"]["model"]
            rho = d.get("film_density_kg_m3")
            if rho == "suspension":
                raise ValueError(
                    f"rmm.interfaces[{i}].film_density_kg_m3 = 'suspension' needs the config's "
                    "suspension section; give a number in kg/m^3"
                )
            interfaces.append(
                Interface(
                    "stf",
                    film_thickness_m=d["film_thickness_m"],
                    law=law,
                    law_name=name,
                    film_density_kg_m3=rho,
                )
            )
        elif kind == "viscous":
            interfaces.append(Interface("viscous", c_eq_pa_s_per_m=d["c_eq_pa_s_per_m"]))
        else:
            interfaces.append(Interface(kind))
    plate = Plate.from_lists(layers, interfaces)
    ld = cfg["load"]
    load = Load(ld["type"], ld["amplitude_n_per_m"], ld["face"], ld.get("width_m"))
    nm = cfg["numerics"]
    numerics = Numerics(
        contour=ContourSpec(
            dip_nodes=nm["dip_nodes"],
            tail_nodes=nm["tail_nodes"],
            delta_per_thickness=nm["delta_per_thickness"],
            k1_factor=nm["k1_factor"],
            k2_factor=nm["k2_factor"],
            dip_node_factor=nm["dip_node_factor"],
            max_dip_growth=nm["max_dip_growth"],
        ),
        observation_half_width_m=cfg["observation_half_width_m"],
        x_points=nm["x_points"],
        chunk=nm["chunk_systems"],
        solver=nm["solver"],
        memory_limit_bytes=nm["memory_limit_bytes"],
    )
    stf = StfOptions(**cfg["stf_iteration"])
    blast = BlastSpec(face=ld["face"], **cfg["blast"])
    return {
        "plate": plate,
        "load": load,
        "frequencies": np.asarray(cfg["frequencies_hz"], dtype=float),
        "numerics": numerics,
        "stf": stf,
        "blast": blast,
    }
