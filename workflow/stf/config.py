"""Validate the workflow configuration against its JSON schema, with readable messages.

Snakemake's own ``validate`` reports the first jsonschema error verbatim; here every
error names the config key (``suspension.solid_fraction``) and the allowed range or
type taken from the schema, and defaults are filled in afterwards.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import jsonschema
import yaml


class ConfigError(ValueError):
    """The configuration breaks the schema; the message lists every offending key."""


def _key_path(path: Any, prefix: str = "") -> str:
    parts: list[str] = [prefix] if prefix else []
    for item in path:
        if isinstance(item, int):
            parts.append(f"[{item}]")
        else:
            parts.append(("." if parts else "") + str(item))
    return "".join(parts) or "<top level>"


def _allowed(schema: Mapping[str, Any]) -> str:
    """Human description of what a schema node allows."""
    bits: list[str] = []
    if "enum" in schema:
        bits.append("one of " + ", ".join(repr(v) for v in schema["enum"]))
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        bits.append(" or ".join(types))
    lo = schema.get("exclusiveMinimum", schema.get("minimum"))
    hi = schema.get("exclusiveMaximum", schema.get("maximum"))
    if lo is not None or hi is not None:
        left = "(" if "exclusiveMinimum" in schema else "["
        right = ")" if "exclusiveMaximum" in schema else "]"
        lo_s = "-inf" if lo is None else f"{lo:g}"
        hi_s = "inf" if hi is None else f"{hi:g}"
        if lo is None:
            left = "("
        if hi is None:
            right = ")"
        bits.append(f"in {left}{lo_s}, {hi_s}{right}")
    if "minItems" in schema:
        bits.append(f"at least {schema['minItems']} items")
    if "items" in schema and isinstance(schema["items"], Mapping):
        inner = _allowed(schema["items"])
        if inner:
            bits.append(f"items {inner}")
    if "description" in schema:
        bits.append(f"({schema['description']})")
    return ", ".join(bits)


def _message(error: jsonschema.ValidationError, prefix: str = "") -> str:
    key = _key_path(error.absolute_path, prefix)
    if error.validator == "additionalProperties":
        allowed = sorted(error.schema.get("properties", {}))
        extra = (
            sorted(set(error.instance) - set(allowed)) if isinstance(error.instance, dict) else []
        )
        names = ", ".join(repr(e) for e in extra)
        return f"config key {key}: unknown key(s) {names}; allowed keys: {', '.join(allowed)}"
    if error.validator == "required":
        return f"config key {key}: {error.message}"
    return f"config key {key} = {error.instance!r} is invalid: allowed {_allowed(error.schema)}"


def _fill_defaults(instance: Any, schema: Mapping[str, Any]) -> None:
    if not isinstance(instance, dict):
        return
    for name, sub in schema.get("properties", {}).items():
        if name not in instance and "default" in sub:
            instance[name] = copy.deepcopy(sub["default"])
        if name in instance:
            _fill_defaults(instance[name], sub)
            if isinstance(instance[name], list) and isinstance(sub.get("items"), Mapping):
                for item in instance[name]:
                    _fill_defaults(item, sub["items"])


def load_schema(schema_path: str | Path) -> dict[str, Any]:
    with Path(schema_path).open() as fh:
        return yaml.safe_load(fh)


def check_config(config: Mapping[str, Any], schema_path: str | Path) -> dict[str, Any]:
    """Return a validated copy of ``config`` with schema defaults filled in.

    Raises :class:`ConfigError` naming every offending key and its allowed range.
    """
    checked = check_section(config, load_schema(schema_path))
    check_fit_states(checked)
    return checked


def check_fit_states(config: Mapping[str, Any]) -> None:
    """The stress law's frictionless state is one of periodic.states and not the fitted one."""
    fit = config["fit"]
    name = fit["stress_law"]["frictionless_state"]
    if name is None:
        return
    states = sorted(config["periodic"]["states"])
    if name not in states or name == fit["state"]:
        raise ConfigError(
            f"invalid configuration:\n  fit.stress_law.frictionless_state = {name!r}: one of "
            f"periodic.states other than fit.state = {fit['state']!r} ({', '.join(states)}) or null"
        )


def check_section(section: Mapping[str, Any], schema: Mapping[str, Any], key: str = "") -> dict:
    """Validated copy of ``section`` against ``schema`` (the whole config's or one key's
    sub-schema, e.g. rmm.workflow), defaults filled; errors name ``key``.sub.keys."""
    checked = copy.deepcopy(dict(section))
    _fill_defaults(checked, schema)
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(checked), key=lambda e: list(e.absolute_path))
    if errors:
        lines = [_message(e, key) for e in errors]
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(lines))
    return checked
