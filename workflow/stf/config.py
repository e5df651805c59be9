"""The workflow configuration as every rule sees it: validated, defaults filled, resolved.

``check_config(config, schema_path)`` (workflow/rules/common.smk, before any job):

1. the workflow schema (workflow/schemas/config.schema.yaml) and, for the plate keys of
   ``rmm:``, rmm's own schema, through the one validator of both (rmm.schema.check_schema:
   numeric strings converted, defaults filled, numbers cast);
2. :func:`resolve_config`: every key whose null or [] means another key's value gets that
   value, so no rule or module repeats a fallback;
3. the constraints between keys (stf.config_checks).

A bad configuration raises :class:`ConfigError`, one line per offending key naming it and
what is allowed: ``suspension.solid_fraction = 0.74 is invalid: must be a number in (0, 0.64)``.
"""

from __future__ import annotations

import copy
import functools
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from rmm.config import frequency_list, validate_plate_config
from rmm.film import suspension_density
from rmm.schema import SchemaError, check_schema
from stf.config_checks import constraint_errors
from stf.geometry.periodic_plan import state_list


class ConfigError(ValueError):
    """The configuration is invalid; ``lines`` holds one line per offending key."""

    def __init__(self, lines: list[str]) -> None:
        lines = list(dict.fromkeys(lines))  # both schemas may refuse the same key
        super().__init__("invalid configuration:\n  " + "\n  ".join(lines))
        self.lines = lines


def check_config_file(path: str | Path) -> None:
    """ConfigError naming the file, line and column if ``path`` is not a YAML mapping (the
    Snakefile calls it before its ``configfile:`` directive, whose own message has no line;
    a ``--configfile`` is read by Snakemake's command line before any workflow code runs,
    docs/configuration.md)."""
    from rmm.cli import load_yaml_file

    try:
        data = load_yaml_file(Path(path), "config file")
    except ValueError as exc:
        raise ConfigError([str(exc)]) from None
    if not isinstance(data, Mapping):
        raise ConfigError([f"config file {str(path)!r}: expected a mapping of top-level keys"])


def load_schema(schema_path: str | Path) -> dict[str, Any]:
    """The parsed schema file, parsed again only when the file changes (read only)."""
    path = Path(schema_path).resolve()
    stat = path.stat()
    return _parsed_schema(path, stat.st_mtime_ns, stat.st_size)


@functools.cache
def _parsed_schema(path: Path, mtime_ns: int, size: int) -> dict[str, Any]:
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml's parser: 40x faster
    with path.open() as fh:
        return yaml.load(fh, Loader=loader)


def _error_lines(exc: ValueError) -> list[str]:
    return exc.lines if isinstance(exc, SchemaError) else [str(exc)]


def _plate_section(section: Any, suspension: Any) -> dict[str, Any]:
    """The plate keys of the rmm section normalised by rmm (layers and interfaces listed per
    layer, frequencies listed, a ``suspension`` film density in kg/m^3)."""
    if not isinstance(section, Mapping):
        return validate_plate_config(section)  # refused: names the key
    plate = {k: v for k, v in section.items() if k != "workflow"}
    return validate_plate_config(
        plate, suspension=suspension if isinstance(suspension, Mapping) else None
    )


def check_config(config: Mapping[str, Any], schema_path: str | Path) -> dict[str, Any]:
    """The resolved configuration (see the module docstring); ConfigError if invalid."""
    lines: list[str] = []
    checked: dict[str, Any] = {}
    try:
        checked = check_schema(config, load_schema(schema_path), "")
    except SchemaError as exc:
        lines += exc.lines
    try:  # the film density 'suspension' needs a valid suspension section
        plate = _plate_section(config.get("rmm") or {}, checked.get("suspension"))
    except ValueError as exc:
        lines += _error_lines(exc)
    if lines:
        raise ConfigError(lines)
    workflow = checked["rmm"]["workflow"]
    dispersion = workflow["dispersion"]
    try:
        dispersion["frequencies_hz"] = frequency_list(
            dispersion["frequencies_hz"], "rmm.workflow.dispersion.frequencies_hz"
        )
    except ValueError as exc:
        raise ConfigError(_error_lines(exc)) from None
    if workflow["design_map"]["film_density_kg_m3"] == "suspension":
        sus = checked["suspension"]
        workflow["design_map"]["film_density_kg_m3"] = suspension_density(
            sus["solid_fraction"], sus["particle_density_kg_m3"], sus["fluid_density_kg_m3"]
        )
    checked["rmm"] = {**plate, "workflow": workflow}
    resolved = resolve_config(checked)
    lines = constraint_errors(resolved)
    if lines:
        raise ConfigError(lines)
    return resolved


def resolve_config(checked: Mapping[str, Any]) -> dict[str, Any]:
    """Copy of a validated config with every fallback written out:

    - ``periodic.solid_fractions: []``, ``cone_plate.solid_fraction``,
      ``couette.solid_fraction``, ``fit.solid_fraction`` null and a cross-check state without
      ``solid_fraction``: ``suspension.solid_fraction``;
    - ``periodic.seeds: []``, ``couette.seeds: []``: ``[packing.seed]``;
    - ``figures.state`` null: ``fit.state``;
    - ``figures.particles_shear_rate_1_per_s`` null: the highest rate of that state (stays
      null if it has none: stf.config_checks reports it).
    """
    out = copy.deepcopy(dict(checked))
    phi = out["suspension"]["solid_fraction"]
    per = out["periodic"]
    per["solid_fractions"] = per["solid_fractions"] or [phi]
    per["seeds"] = per["seeds"] or [out["packing"]["seed"]]
    out["couette"]["seeds"] = out["couette"]["seeds"] or [out["packing"]["seed"]]
    for name in ("cone_plate", "couette", "fit"):
        if out[name]["solid_fraction"] is None:
            out[name]["solid_fraction"] = phi
    states = out["crosscheck"]["states"]
    for name, state in states.items():
        states[name] = dict(state or {})
        states[name].setdefault("solid_fraction", phi)
    fig = out["figures"]
    fig["state"] = fig["state"] or out["fit"]["state"]
    if fig["particles_shear_rate_1_per_s"] is None and fig["state"] in per["states"]:
        rates = state_list(out, fig["state"], "shear_rates_1_per_s")
        fig["particles_shear_rate_1_per_s"] = max(rates) if rates else None
    return out
