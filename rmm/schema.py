"""The plate schema (rmm/plate.schema.yaml, package data): its defaults and validation.

The schema is the one place where a plate default, unit and range is written; the solver's
dataclasses take their defaults from it (``default("numerics.dip_nodes")``) and
``check_schema`` validates an instance against a node of it (jsonschema, draft 2020-12):
numeric strings converted (PyYAML reads 2.0e9 as a string), defaults filled (also in list
items and in the applicable anyOf/if-then branches), integers and floats cast, and the first
error as one line naming the key and what the schema allows.
"""

from __future__ import annotations

import copy
import functools
import math
from collections.abc import Mapping
from importlib import resources
from typing import Any

import jsonschema
import yaml

SCHEMA_FILE = "plate.schema.yaml"


@functools.cache
def plate_schema() -> dict[str, Any]:
    """The plate schema, parsed once."""
    return yaml.safe_load(resources.files("rmm").joinpath(SCHEMA_FILE).read_text())


def default(path: str) -> Any:
    """The schema's default of a plate key: ``numerics.dip_nodes``, ``layers[].loss_factor``."""
    node: Any = plate_schema()
    for part in path.split("."):
        items = part.endswith("[]")
        node = node["properties"][part.removesuffix("[]")]
        if items:
            node = node["items"]
    return node["default"]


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
