"""Every default is written once, in its schema (docs/configuration.md).

config.yaml and the overlays hold only values that change the configuration the rules see:
a key whose removal leaves the resolved configuration (stf.config.check_config) unchanged, in
every way the file is used, restates a default. And a default changed in its schema (a copy
of it) changes the default run's resolved configuration, fallbacks included.
"""

from __future__ import annotations

import copy
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml
from snakemake.utils import update_config

from stf.config import ConfigError, check_config

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"

#: each configuration file and the bases it is used on: None = it replaces config.yaml
#: (Snakefile's configfile or --replace-workflow-config), "config.yaml" = merged over it
USES = {
    "config.yaml": (None,),
    "profiles/study/study.yaml": ("config.yaml",),
    "profiles/study/crosscheck.yaml": ("config.yaml",),
    "profiles/paper/paper.yaml": ("config.yaml",),
    "profiles/onset/onset.yaml": ("config.yaml",),
    "profiles/dst/dst.yaml": ("config.yaml",),
    "profiles/dst/phi058.yaml": ("config.yaml",),
    "profiles/debye/debye.yaml": ("config.yaml",),
    "profiles/oscillatory/oscillatory.yaml": ("config.yaml",),
    "profiles/oscillatory_grid/oscillatory_grid.yaml": ("config.yaml",),
    "profiles/oscillatory_stiffness/oscillatory_stiffness.yaml": ("config.yaml",),
    "profiles/convergence/convergence.yaml": ("config.yaml",),
    "tests/config/tiny.yaml": (None, "config.yaml"),
}


def _load(name: str) -> dict:
    return yaml.safe_load((ROOT / name).read_text()) or {}


def _resolved(base: str | None, overlay: dict) -> dict | str:
    """The resolved config of ``overlay`` merged over ``base`` as snakemake --configfile
    merges it (nested keys one by one, lists replaced), or the error if it is invalid."""
    config = {} if base is None else _load(base)
    update_config(config, copy.deepcopy(overlay))
    try:
        return check_config(config, SCHEMA)
    except ConfigError as exc:
        return str(exc)


def _keys(tree: dict, path: tuple = ()) -> Iterator[tuple]:
    """Key paths of a nested mapping, each before the keys below it."""
    for key, value in tree.items():
        yield (*path, key)
        if isinstance(value, dict):
            yield from _keys(value, (*path, key))


def _without(tree: dict, path: tuple) -> dict:
    out = copy.deepcopy(tree)
    node = out
    for key in path[:-1]:
        node = node[key]
    del node[path[-1]]
    return out


def restated(name: str) -> list[str]:
    """Keys of the file ``name`` whose removal (with what is below them) changes the resolved
    config in none of its uses: they restate a schema default or the value the file is
    merged over. A key is listed, not the keys below it."""
    overlay = _load(name)
    full = {base: _resolved(base, overlay) for base in USES[name]}
    found: list[tuple] = []
    for path in _keys(overlay):
        if any(path[: len(p)] == p for p in found):
            continue
        if all(_resolved(base, _without(overlay, path)) == full[base] for base in USES[name]):
            found.append(path)
    return [".".join(map(str, path)) for path in found]


@pytest.mark.parametrize("name", list(USES))
def test_no_file_restates_a_default(name: str) -> None:
    assert restated(name) == [], f"{name} restates defaults (remove them)"


def test_restated_detects_a_schema_default_and_a_merged_value(tmp_path, monkeypatch) -> None:
    """The check itself: a key equal to its schema default in config.yaml, a plate key equal
    to rmm's default, and an overlay key equal to config.yaml's value are all found."""
    config = _load("config.yaml")
    config["packing"] = {"n_particles": 500, "seed": 7}  # 500: the schema default
    config.setdefault("rmm", {})["layer_count"] = 5  # the plate schema's default
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    overlay = {"cone_plate": {"strain": 1.2, "cone_radius_a": 20.0}}  # config.yaml: strain 1.2
    (tmp_path / "overlay.yaml").write_text(yaml.safe_dump(overlay))
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    monkeypatch.setitem(USES, "overlay.yaml", ("config.yaml",))
    assert restated("config.yaml") == ["packing.n_particles", "rmm.layer_count"]
    assert restated("overlay.yaml") == ["cone_plate.strain"]


def _with_default(tmp_path: Path, section: str, key: str, value: object) -> Path:
    schema = yaml.safe_load(SCHEMA.read_text())
    schema["properties"][section]["properties"][key]["default"] = value
    path = tmp_path / "config.schema.yaml"
    path.write_text(yaml.safe_dump(schema, sort_keys=False))
    return path


def test_a_default_changed_in_its_schema_changes_the_default_run(tmp_path) -> None:
    """suspension.solid_fraction lives in the schema only: changing it there moves the
    default run's phi and every fallback that means it; packing.n_particles likewise."""
    config = _load("config.yaml")
    before = check_config(config, SCHEMA)
    assert before["suspension"]["solid_fraction"] == 0.57
    schema = _with_default(tmp_path, "suspension", "solid_fraction", 0.55)
    after = check_config(config, schema)
    assert after["suspension"]["solid_fraction"] == 0.55
    assert after["periodic"]["solid_fractions"] == [0.55]
    assert after["fit"]["solid_fraction"] == after["cone_plate"]["solid_fraction"] == 0.55
    assert {s["solid_fraction"] for s in after["crosscheck"]["states"].values()} == {0.55}
    # the film density 'suspension' of the plate follows: phi rho_p + (1 - phi) rho_f
    assert after["rmm"]["interfaces"][0]["film_density_kg_m3"] == pytest.approx(
        0.55 * 2200.0 + 0.45 * 1125.0
    )
    schema = _with_default(tmp_path, "packing", "n_particles", 640)
    assert check_config(config, schema)["packing"]["n_particles"] == 640


def test_a_plate_default_changed_in_rmm_schema_changes_the_default_run(monkeypatch) -> None:
    """The plate keys' defaults live in rmm/plate.schema.yaml only."""
    import rmm.config
    from rmm.schema import plate_schema

    config = _load("config.yaml")
    assert check_config(config, SCHEMA)["rmm"]["stf_iteration"]["max_iterations"] == 40
    changed = copy.deepcopy(plate_schema())
    changed["properties"]["stf_iteration"]["properties"]["max_iterations"]["default"] = 55
    monkeypatch.setattr(rmm.config, "plate_schema", lambda: changed)
    assert check_config(config, SCHEMA)["rmm"]["stf_iteration"]["max_iterations"] == 55
