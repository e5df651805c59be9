"""The plate schema (rmm/plate.schema.yaml, package data) and the defaults it gives.

The schema is the one place where a plate default, unit and range is written; the solver's
dataclasses take their defaults from it (``default("numerics.dip_nodes")``) and
rmm.config validates a plate section with it.
"""

from __future__ import annotations

import functools
from importlib import resources
from typing import Any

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
