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
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import jsonschema
import numpy as np

from rmm.schema import plate_schema


def _resolve(node: Mapping[str, Any]) -> Mapping[str, Any]:
    """Follow a local ``$ref`` (``#/$defs/name``), keeping the node's own keys."""
    ref = node.get("$ref")
    if ref is None:
        return node
    target: Any = plate_schema()
    for part in ref.removeprefix("#/").split("/"):
        target = target[part]
    return {**_resolve(target), **{k: v for k, v in node.items() if k != "$ref"}}


def _types(node: Mapping[str, Any]) -> list[str]:
    t = node.get("type", [])
    return t if isinstance(t, list) else [t]


_JSON_TYPES = {dict: "object", list: "array", str: "string"}


def _branches(node: Mapping[str, Any], instance: Any) -> list[Mapping[str, Any]]:
    """The node and the parts of it that apply to ``instance``: the anyOf branch of its
    JSON type and the then/else of each if in allOf."""
    node = _resolve(node)
    out = [node]
    kind = _JSON_TYPES.get(type(instance))
    for branch in node.get("anyOf", []):
        branch = _resolve(branch)
        if kind in _types(branch):
            out.extend(_branches(branch, instance))
            break
    for part in node.get("allOf", []):
        if "if" in part:
            ok = jsonschema.Draft202012Validator(part["if"]).is_valid(instance)
            chosen = part.get("then" if ok else "else")
            if chosen:
                out.extend(_branches(chosen, instance))
    return out


def _numeric_string(value: Any, nodes: list[Mapping[str, Any]]) -> Any:
    """PyYAML reads 200.0e9 (no exponent sign) as a string: a numeric string where the
    schema wants a number becomes that number."""
    wants = any({"number", "integer"} & set(_types(n)) for n in nodes)
    wants = wants or any(
        {"number", "integer"} & set(_types(_resolve(b))) for n in nodes for b in n.get("anyOf", [])
    )
    if isinstance(value, str) and wants and not any("string" in _types(n) for n in nodes):
        try:
            return float(value)
        except ValueError:
            return value
    return value


def _property(nodes: list[Mapping[str, Any]], name: str) -> Mapping[str, Any]:
    """The schema of property ``name`` (its first declaration, else additionalProperties)."""
    subs = [n["properties"][name] for n in nodes if name in n.get("properties", {})]
    subs += [n.get("additionalProperties") for n in nodes]
    return next((s for s in subs if isinstance(s, Mapping)), {})


def _prepare(instance: Any, node: Mapping[str, Any]) -> Any:
    """Copy of ``instance`` with numeric strings converted and the schema's defaults filled
    (recursively, in list items and in the applicable anyOf/if-then branches)."""
    nodes = _branches(node, instance)
    instance = _numeric_string(instance, nodes)
    nodes = _branches(node, instance)
    if isinstance(instance, list):
        items = [n["items"] for n in nodes if isinstance(n.get("items"), Mapping)]
        return [_prepare(x, items[0]) if items else x for x in instance]
    if not isinstance(instance, dict):
        return instance
    out = dict(instance)
    for n in nodes:
        for name, sub in n.get("properties", {}).items():
            if name not in out and "default" in sub:
                out[name] = copy.deepcopy(sub["default"])
    for name, value in out.items():
        out[name] = _prepare(value, _property(nodes, name))
    return out


def _cast(instance: Any, node: Mapping[str, Any], path: str) -> Any:
    """Integers where the schema says integer, floats where it says number; refuses
    non-finite numbers (valid instance only)."""
    nodes = _branches(node, instance)
    if isinstance(instance, list):
        items = [n["items"] for n in nodes if isinstance(n.get("items"), Mapping)]
        return [_cast(x, items[0], f"{path}[{i}]") if items else x for i, x in enumerate(instance)]
    if isinstance(instance, dict):
        return {k: _cast(v, _property(nodes, k), f"{path}.{k}") for k, v in instance.items()}
    if isinstance(instance, bool) or not isinstance(instance, (int, float)):
        return instance
    if not math.isfinite(instance):
        raise ValueError(f"{path} = {instance!r} is invalid: must be finite")
    kinds = {t for n in nodes for t in _types(n)}
    kinds |= {t for n in nodes for b in n.get("anyOf", []) for t in _types(_resolve(b))}
    return int(instance) if "integer" in kinds and "number" not in kinds else float(instance)


def _key(prefix: str, parts: Any) -> str:
    out = prefix
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else f".{p}"
    return out


def _number(x: float) -> str:
    return str(int(x)) if float(x).is_integer() and abs(x) < 1e7 else f"{x:g}"


def _interval(node: Mapping[str, Any]) -> str:
    lo = node.get("exclusiveMinimum", node.get("minimum"))
    hi = node.get("exclusiveMaximum", node.get("maximum"))
    if lo is None and hi is None:
        return ""
    left = "(" if lo is None or "exclusiveMinimum" in node else "["
    right = ")" if hi is None or "exclusiveMaximum" in node else "]"
    lo_s = "-inf" if lo is None else _number(lo)
    hi_s = "inf" if hi is None else _number(hi)
    if hi is None and "exclusiveMinimum" in node:
        return f" > {lo_s}"
    if hi is None:
        return f" >= {lo_s}"
    return f" in {left}{lo_s}, {hi_s}{right}"


def allowed(node: Mapping[str, Any]) -> str:
    """What a schema node allows, in words: 'a number in (-1, 0.5)', 'one of ...'."""
    node = _resolve(node)
    if "enum" in node:
        return "one of " + ", ".join(repr(v) for v in node["enum"])
    if "const" in node:
        return repr(node["const"])
    if "anyOf" in node:
        return " or ".join(allowed(b) for b in node["anyOf"])
    words = {"number": "a number", "integer": "an integer", "string": "a string"}
    words |= {"object": "a mapping", "array": "a non-empty list", "null": "null"}
    kinds = [words.get(t, t) for t in _types(node)]
    if node.get("multipleOf") == 2:
        kinds = ["an even integer"]
    if node.get("minLength"):
        kinds = ["a non-empty string" if k == "a string" else k for k in kinds]
    text = " or ".join(kinds) + _interval(node)
    if "items" in node:
        text += " of " + allowed(node["items"]).removeprefix("a ").removeprefix("an ") + "s"
    return text.strip()


def _message(error: jsonschema.ValidationError, prefix: str, root: Any) -> str:
    path = list(error.absolute_path)
    key = _key(prefix, path)
    if "propertyNames" in error.schema_path:
        obj = root
        for p in path:
            obj = obj[p]
        names = ", ".join(error.validator_value)
        what = f" for type {obj['type']!r}" if isinstance(obj, Mapping) and "type" in obj else ""
        return f"{key}: unknown key {error.instance!r}{what}; allowed: {names}"
    if error.validator == "additionalProperties":
        known = list(error.schema.get("properties", {}))
        extra = sorted(set(error.instance) - set(known))
        return f"{key}: unknown key(s) {', '.join(map(repr, extra))}; allowed: {', '.join(known)}"
    if error.validator == "required":
        missing = [k for k in error.validator_value if k not in error.instance]
        what = f" for type {error.instance['type']!r}" if "type" in error.instance else ""
        return f"{_key(prefix, [*path, missing[0]])} is required{what}"
    return f"{key} = {error.instance!r} is invalid: must be {allowed(error.schema)}"


def check_schema(instance: Any, node: Mapping[str, Any], prefix: str) -> Any:
    """``instance`` with defaults filled and numbers cast, valid against the schema ``node``
    (resolved against the plate schema); ValueError with one line naming the key."""
    prepared = _prepare(instance, node)
    schema = {"$defs": plate_schema()["$defs"], **_resolve(node)}
    error = jsonschema.exceptions.best_match(
        jsonschema.Draft202012Validator(schema).iter_errors(prepared)
    )
    if error is not None:
        raise ValueError(_message(error, prefix, prepared))
    return _cast(prepared, node, prefix)


def frequency_list(spec: Any, path: str) -> list[float]:
    """Frequencies (Hz) of a list or a {start, stop, count, spacing} mapping."""
    d = check_schema(spec, {"$ref": "#/$defs/frequencies"}, path)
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
    cfg["interfaces"] = [] if n == 1 else _repeat(f"{prefix}.interfaces", ifs, n - 1, f"{n} layers")
    if cfg["load"]["type"] == "line" and cfg["load"]["face"] == "top":
        raise ValueError(
            f"{prefix}.load.face = 'top' is invalid: a line load on the top face makes "
            "u_z(top, x=0) log-divergent; use type: strip"
        )
    cfg["frequencies_hz"] = frequency_list(cfg["frequencies_hz"], f"{prefix}.frequencies_hz")
    return cfg


def law_files(cfg: Mapping[str, Any]) -> list[str]:
    """Law JSON paths referenced by the (normalised) section's interfaces."""
    seen: list[str] = []
    for itf in cfg["interfaces"]:
        law = itf.get("law")
        if isinstance(law, str) and law not in seen:
            seen.append(law)
    return seen


def law_callable(spec: str | Mapping[str, Any], field: str, base_dir: str | Path = "."):
    """Callable eta(gd) from a path or an inline dict (via stf.law); names ``field`` on error."""
    from stf.law import law_from_dict, load_law  # lazy: STF interfaces only

    if isinstance(spec, str):
        path = Path(spec)
        if not path.is_absolute():
            path = Path(base_dir) / path
        if not path.is_file():
            raise ValueError(f"{field} = {spec!r}: law file does not exist ({path})")
        try:
            return load_law(path)
        except (ValueError, KeyError, json.JSONDecodeError) as exc:
            raise ValueError(f"{field} = {spec!r}: {exc}") from exc
    try:
        return law_from_dict(dict(spec))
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
