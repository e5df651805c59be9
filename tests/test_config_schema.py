"""The config schema rejects bad values before any job starts, naming key and range."""

from __future__ import annotations

import copy
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from stf.config import ConfigError, check_config

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


@pytest.fixture(scope="module")
def default_config() -> dict:
    return yaml.safe_load((ROOT / "config.yaml").read_text())


def test_default_config_is_valid(default_config: dict) -> None:
    checked = check_config(default_config, SCHEMA)
    assert checked["suspension"]["solid_fraction"] == pytest.approx(0.57)


def test_tiny_config_is_valid() -> None:
    """The tiny test configuration validates, keeps its own values and gets the schema's
    defaults for every key it leaves out."""
    tiny = yaml.safe_load((ROOT / "tests" / "config" / "tiny.yaml").read_text())
    checked = check_config(copy.deepcopy(tiny), SCHEMA)
    assert checked["packing"]["n_particles"] == tiny["packing"]["n_particles"]
    assert checked["periodic"]["shear_rates_1_per_s"] == tiny["periodic"]["shear_rates_1_per_s"]
    defaults = check_config({}, SCHEMA)
    for section, values in defaults.items():
        for key, value in values.items() if isinstance(values, dict) else ():
            if key not in tiny.get(section, {}):
                assert checked[section][key] == value, f"{section}.{key}"


def test_defaults_are_filled() -> None:
    checked = check_config({}, SCHEMA)
    assert checked["suspension"]["particle_diameter_m"] == pytest.approx(5.0e-7)
    assert checked["packing"]["n_particles"] == 500


@pytest.mark.parametrize(
    ("section", "key", "value", "expected"),
    [
        ("suspension", "fluid_viscosity_pa_s", -0.05, "in (0, 1000]"),
        ("suspension", "solid_fraction", 0.74, "in (0, 0.64)"),
        ("suspension", "solid_fraction", "dense", "number"),
        ("packing", "n_particles", 12.5, "integer"),
    ],
)
def test_bad_value_names_key_and_range(
    default_config: dict, section: str, key: str, value: object, expected: str
) -> None:
    bad = copy.deepcopy(default_config)
    bad[section][key] = value
    with pytest.raises(ConfigError) as info:
        check_config(bad, SCHEMA)
    message = str(info.value)
    assert f"{section}.{key}" in message
    assert expected in message


def test_typo_key_is_rejected(default_config: dict) -> None:
    bad = copy.deepcopy(default_config)
    bad["suspension"]["solid_fration"] = 0.5
    with pytest.raises(ConfigError, match=r"unknown key\(s\) 'solid_fration'.*solid_fraction"):
        check_config(bad, SCHEMA)


def test_unknown_section_is_rejected(default_config: dict) -> None:
    bad = copy.deepcopy(default_config)
    bad["suspensoin"] = {}
    with pytest.raises(ConfigError, match="suspensoin"):
        check_config(bad, SCHEMA)


def _dry_run(tmp_path: Path, config: dict) -> tuple[int, str]:
    """Exit status and output of ``snakemake -n`` with ``config`` as the config file."""
    configfile = tmp_path / "bad.yaml"
    configfile.write_text(yaml.safe_dump(config))
    proc = subprocess.run(
        [str(Path(sys.executable).parent / "snakemake"), "-n", "--configfile", str(configfile)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    return proc.returncode, proc.stdout + proc.stderr


def test_snakemake_stops_before_any_job(tmp_path: Path, default_config: dict) -> None:
    bad = copy.deepcopy(default_config)
    bad["suspension"]["fluid_viscosity_pa_s"] = -1.0
    returncode, output = _dry_run(tmp_path, bad)
    assert returncode != 0
    assert "suspension.fluid_viscosity_pa_s" in output
    assert "in (0, 1000]" in output
    assert "Job stats" not in output


def test_snakemake_stops_on_a_bad_plate_value_naming_it(tmp_path: Path, default_config: dict):
    """A plate key (rmm's own schema, checked when the rules are parsed) stops the run before
    any job, with the key, the value and the schema's range on one line."""
    bad = copy.deepcopy(default_config)
    bad["rmm"]["layers"][0]["poisson_ratio"] = 0.55
    returncode, output = _dry_run(tmp_path, bad)
    assert returncode != 0 and "Job stats" not in output
    line = "rmm.layers[0].poisson_ratio = 0.55 is invalid: must be a number in (-1, 0.5)"
    assert [ln for ln in output.splitlines() if line in ln], output


@pytest.mark.parametrize("name", ["frictional", "dry"])
def test_frictionless_state_must_be_another_periodic_state(default_config: dict, name: str):
    """The stress law's frictionless state names a periodic state other than the fitted one."""
    bad = copy.deepcopy(default_config)
    bad["fit"]["stress_law"]["frictionless_state"] = name
    with pytest.raises(ConfigError, match=f"fit.stress_law.frictionless_state = '{name}'"):
        check_config(bad, SCHEMA)
    good = copy.deepcopy(default_config)
    good["fit"]["stress_law"]["frictionless_state"] = "frictionless"
    assert check_config(good, SCHEMA)["fit"]["stress_law"]["frictionless_state"] == "frictionless"
