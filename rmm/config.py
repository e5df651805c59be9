"""The plate configuration: a PLATE.yaml file of ``python -m rmm`` or the plate keys of a
workflow's ``rmm:`` section.

Every key, unit, range and default is written once, in the JSON schema
``rmm/plate.schema.yaml`` (package data; docs/plate-model.md lists the keys).
``validate_plate_config(section)`` fills the schema's defaults, validates with it and adds
the checks a schema cannot express (layer and interface counts, a line load on the top
face, ``stop >= start``, the ``suspension`` film density); it opens no file and raises
ValueError with one line naming the key and its allowed range, e.g.
``rmm.layers[0].poisson_ratio = 0.55 is invalid: must be a number in (-1, 0.5)``.
``build_model(cfg)`` turns a validated section into solver objects; ``law_callable`` is the one
place where a law file or an inline law becomes a callable eta(gd).
"""

from __future__ import annotations

import copy
import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from rmm.schema import check_schema, plate_schema


def frequency_list(spec: Any, path: str) -> list[float]:
    """Frequencies (Hz) of a list or a {start, stop, count, spacing} mapping."""
    d = check_schema(spec, plate_schema(), path, node={"$ref": "#/$defs/frequencies"})
    if isinstance(d, list):
        return d
    if d["stop"] < d["start"]:
        raise ValueError(
            f"{path}.stop = {d['stop']:g} is invalid: must be >= start ({d['start']:g})"
        )
    fn = np.geomspace if d["spacing"] == "log" else np.linspace
    return [float(x) for x in fn(d["start"], d["stop"], d["count"])]


def _film_density(path: str, rho: Any, suspension: Mapping[str, Any] | None) -> Any:
    """``suspension``: phi rho_p + (1 - phi) rho_f of the config's suspension section (left
    as is without that section; build_model refuses it then)."""
    if rho != "suspension" or suspension is None:
        return rho
    from rmm.film import suspension_density

    keys = ("solid_fraction", "particle_density_kg_m3", "fluid_density_kg_m3")
    missing = [k for k in keys if not isinstance(suspension.get(k), (int, float))]
    if missing:
        raise ValueError(
            f"{path} = 'suspension' needs suspension.{missing[0]} (a number) in the config"
        )
    return suspension_density(*(float(suspension[k]) for k in keys))


def _particle_diameter(path: str, dp: Any, suspension: Mapping[str, Any] | None) -> Any:
    """``suspension`` or null: suspension.particle_diameter_m of the config when it has a
    suspension section; null stays null without one (no continuum check), ``suspension``
    is refused then."""
    if dp is not None and dp != "suspension":
        return float(dp)
    value = None if suspension is None else suspension.get("particle_diameter_m")
    if isinstance(value, (int, float)):
        return float(value)
    if dp == "suspension":
        raise ValueError(
            f"{path} = 'suspension' needs suspension.particle_diameter_m in the config"
        )
    return None


def _repeat(path: str, entries: list, n: int, what: str) -> list:
    """One entry for all n, or exactly n entries."""
    if len(entries) == 1:
        return [copy.deepcopy(entries[0]) for _ in range(n)]
    if len(entries) != n:
        raise ValueError(f"{path} has {len(entries)} entries: {what} need one entry or {n} entries")
    return entries


def validate_plate_config(
    section: Mapping[str, Any] | None,
    prefix: str = "rmm",
    suspension: Mapping[str, Any] | None = None,
) -> dict:
    """Validate a plate section with the schema and normalise it: ``layers`` expanded to N
    entries, ``interfaces`` to N-1, ``frequencies_hz`` a list, every default filled. No
    file is opened. ``suspension`` (a config's suspension section) resolves a film density
    given as ``suspension``."""
    section = {} if section is None else section
    count_given = isinstance(section, Mapping) and (
        "layer_count" in section or "layers" not in section
    )
    cfg = check_schema(section, plate_schema(), prefix)
    layers = cfg["layers"]
    n = cfg["layer_count"] if count_given else len(layers)
    if count_given and len(layers) not in (1, n):
        raise ValueError(
            f"{prefix}.layer_count = {n} is invalid: must equal the number of listed layers "
            f"({len(layers)}) or list one layer"
        )
    cfg["layers"] = _repeat(f"{prefix}.layers", layers, n, f"{n} layers")
    cfg["layer_count"] = n
    ifs = cfg["interfaces"]
    if n > 1 and not ifs:
        raise ValueError(f"{prefix}.interfaces = [] is invalid: {n} layers need an interface")
    for i, d in enumerate(ifs):
        if d["type"] == "stf":
            field = f"{prefix}.interfaces[{i}].film_density_kg_m3"
            d["film_density_kg_m3"] = _film_density(field, d["film_density_kg_m3"], suspension)
            d["particle_diameter_m"] = _particle_diameter(
                f"{prefix}.interfaces[{i}].particle_diameter_m",
                d["particle_diameter_m"],
                suspension,
            )
    cfg["interfaces"] = [] if n == 1 else _repeat(f"{prefix}.interfaces", ifs, n - 1, f"{n} layers")
    if cfg["load"]["type"] == "line" and cfg["load"]["face"] == "top":
        raise ValueError(
            f"{prefix}.load.face = 'top' is invalid: a line load on the top face makes "
            "u_z(top, x=0) log-divergent; use type: strip"
        )
    cfg["frequencies_hz"] = frequency_list(cfg["frequencies_hz"], f"{prefix}.frequencies_hz")
    _check_continuum(cfg, prefix)
    return cfg


def _check_continuum(cfg: Mapping[str, Any], prefix: str) -> None:
    """Refuse an stf film thinner than min_film_diameters particle diameters (one line)."""
    limit = cfg["min_film_diameters"]
    for i, d in enumerate(cfg["interfaces"]):
        dp = d.get("particle_diameter_m") if d["type"] == "stf" else None
        if isinstance(dp, float) and not continuum_valid(d["film_thickness_m"], dp, limit):
            raise ValueError(
                f"{prefix}.interfaces[{i}].film_thickness_m = {d['film_thickness_m']:g} is "
                f"invalid: must be >= {prefix}.min_film_diameters x particle_diameter_m = "
                f"{limit:g} x {dp:g} = {limit * dp:g} m (a thinner film is not a continuum)"
            )


def continuum_valid(film_thickness_m: Any, particle_diameter_m: Any, min_diameters: float) -> Any:
    """film_thickness_m >= min_diameters x particle_diameter_m (True without a diameter)."""
    if particle_diameter_m is None:
        return (
            np.ones(np.shape(film_thickness_m), dtype=bool) if np.ndim(film_thickness_m) else True
        )
    ok = np.asarray(film_thickness_m) >= min_diameters * particle_diameter_m * (1 - 1e-12)
    return ok if ok.ndim else bool(ok)


def law_files(cfg: Mapping[str, Any]) -> list[str]:
    """Law JSON paths referenced by the (normalised) section's interfaces."""
    seen: list[str] = []
    for itf in cfg["interfaces"]:
        law = itf.get("law")
        if isinstance(law, str) and law not in seen:
            seen.append(law)
    return seen


def law_callable(spec: str | Mapping[str, Any], field: str, base_dir: str | Path = "."):
    """Callable eta(gd) from a path or an inline dict (rheology.law), or the oscillatory law
    eta*(w, gamma0) of a JSON whose model is ``oscillatory`` (rheology.oscillatory_law);
    names ``field`` on error."""
    from rheology.law import ViscosityLaw, law_from_dict, read_law_json  # lazy: STF only
    from rheology.oscillatory_law import OscillatoryLaw, is_oscillatory

    def any_law(d: Any) -> Any:
        return OscillatoryLaw(d) if is_oscillatory(d) else ViscosityLaw(d)

    if isinstance(spec, str):
        path = Path(spec)
        if not path.is_absolute():
            path = Path(base_dir) / path
        if not path.is_file():
            raise ValueError(f"{field} = {spec!r}: law file does not exist ({path})")
        try:
            return read_law_json(path, any_law)
        except (ValueError, KeyError, json.JSONDecodeError) as exc:
            raise ValueError(f"{field} = {spec!r}: {exc}") from exc
    try:
        return OscillatoryLaw(spec) if is_oscillatory(spec) else law_from_dict(dict(spec))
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
                    cache[key] = law_callable(d["law"], f"rmm.interfaces[{i}].law", base_dir)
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
        elif kind == "viscoelastic":
            keys = ("film_thickness_m", "shear_modulus_pa", "shear_loss_factor")
            interfaces.append(Interface("viscoelastic", **{key: d[key] for key in keys}))
        else:
            interfaces.append(Interface(kind))
    plate = Plate.from_lists(layers, interfaces)
    ld = cfg["load"]
    load = Load(ld["type"], ld["amplitude_n_per_m"], ld["face"], ld.get("width_m"))
    nm = cfg["numerics"]
    contour = ("dip_nodes", "tail_nodes", "delta_per_thickness", "k1_factor", "k2_factor")
    contour += ("dip_node_factor", "max_dip_growth")
    numerics = Numerics(
        contour=ContourSpec(**{k: nm[k] for k in contour}),
        observation_half_width_m=cfg["observation_half_width_m"],
        x_points=nm["x_points"],
        chunk=nm["chunk_systems"],
        solver=nm["solver"],
        memory_limit_bytes=nm["memory_limit_bytes"],
        time_limit_s=nm["time_limit_s"],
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
