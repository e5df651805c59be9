"""Plate-config validation and the ``python -m rmm`` command line."""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest
import yaml

from rmm.cli import main
from rmm.config import validate_plate_config

GOOD = {
    "layers": [
        {
            "thickness_m": 0.02,
            "youngs_modulus_pa": "200.0e9",  # PyYAML reads 200.0e9 as a string
            "poisson_ratio": 0.30,
            "density_kg_m3": 7850,
            "loss_factor": 0.0,
        }
    ],
    "layer_count": 5,
    "interfaces": [{"type": "stf", "film_thickness_m": 1.0e-3, "law": "results/fit/law.json"}],
    "load": {"type": "line", "amplitude_n_per_m": 1.0, "face": "bottom"},
    "frequencies_hz": [100, 1000, 5000, 20000],
}


def _with(path: str, value):
    cfg = copy.deepcopy(GOOD)
    node = cfg
    keys = path.split(".")
    for key in keys[:-1]:
        node = node[int(key)] if key.isdigit() else node[key]
    last = keys[-1]
    if value is KeyError:
        del node[last]
    else:
        node[int(last) if last.isdigit() else last] = value
    return cfg


def test_validate_normalises_without_touching_files():
    out = validate_plate_config(GOOD)  # the law file does not exist: not checked here
    assert len(out["layers"]) == 5 and out["layer_count"] == 5
    assert out["layers"][3]["youngs_modulus_pa"] == 200.0e9
    assert len(out["interfaces"]) == 4
    assert out["interfaces"][2]["law"] == "results/fit/law.json"
    assert out["frequencies_hz"] == [100.0, 1000.0, 5000.0, 20000.0]
    assert out["stf_iteration"]["effective_rate"] == "energy_equivalent"
    d = validate_plate_config(
        _with("frequencies_hz", {"start": 100, "stop": 1000, "count": 3, "spacing": "log"})
    )
    np.testing.assert_allclose(d["frequencies_hz"], [100.0, 316.227766, 1000.0], rtol=1e-6)
    assert validate_plate_config({})["layer_count"] == 5  # defaults: the study's plate


@pytest.mark.parametrize(
    ("path", "value", "field"),
    [
        ("layers.0.poisson_ratio", 0.5, "rmm.layers[0].poisson_ratio"),
        ("layers.0.poisson_ratio", -1.0, "rmm.layers[0].poisson_ratio"),
        ("layers.0.thickness_m", 0.0, "rmm.layers[0].thickness_m"),
        ("layers.0.thickness_m", -0.02, "rmm.layers[0].thickness_m"),
        ("frequencies_hz", [100, 0.0], "rmm.frequencies_hz[1]"),
        ("frequencies_hz", [-5.0], "rmm.frequencies_hz[0]"),
        ("frequencies_hz", {"start": 0, "stop": 10, "count": 3}, "rmm.frequencies_hz.start"),
        ("interfaces.0.film_thickness_m", -1e-3, "rmm.interfaces[0].film_thickness_m"),
        ("interfaces.0.type", "glue", "rmm.interfaces[0].type"),
        ("load.face", "side", "rmm.load.face"),
        ("layer_count", 3.5, "rmm.layer_count"),
        ("load.colour", "red", "rmm.load"),
    ],
)
def test_bad_values_name_the_field(path, value, field):
    with pytest.raises(ValueError) as exc:
        validate_plate_config(_with(path, value))
    assert field in str(exc.value)


def _run(tmp_path, cfg, *extra):
    plate = tmp_path / "plate.yaml"
    plate.write_text(yaml.safe_dump(cfg))
    out = tmp_path / "table.csv"
    return main(["response", str(plate), "--out", str(out), *extra]), out


def test_cli_bad_input_messages(tmp_path, capsys):
    rc, out = _run(tmp_path, _with("layers.0.poisson_ratio", 0.55))
    assert rc == 2 and not out.exists()
    assert "rmm.layers[0].poisson_ratio" in capsys.readouterr().err
    rc, out = _run(tmp_path, GOOD)  # law file results/fit/law.json missing (cwd = tmp)
    err = capsys.readouterr().err
    assert rc == 2 and not out.exists()
    assert "rmm.interfaces[0].law" in err and "does not exist" in err
    rc, _ = _run(tmp_path, _with("frequencies_hz", [0.0]))
    assert rc == 2 and "rmm.frequencies_hz[0]" in capsys.readouterr().err
    rc, _ = _run(tmp_path, _with("layers.0.thickness_m", -1))
    assert rc == 2 and "rmm.layers[0].thickness_m" in capsys.readouterr().err


def test_cli_response_table(tmp_path, monkeypatch):
    law = {
        "model": "quadratic",
        "parameters": {"c0": 1.992, "c1": -0.0015, "c2": 4e-5},
        "shear_rate_range_1_per_s": [1e-6, 1e4],
        "extrapolation": "clamp",
    }
    (tmp_path / "law.json").write_text(json.dumps(law))
    monkeypatch.chdir(tmp_path)
    cfg = _with("interfaces.0.law", "law.json")
    cfg["frequencies_hz"] = [500.0, 4000.0]
    cfg["numerics"] = {"dip_nodes": 64, "tail_nodes": 32, "x_points": 41}
    cfg["observation_half_width_m"] = 0.2
    rc, out = _run(tmp_path, cfg)
    assert rc == 0
    import pandas as pd

    df = pd.read_csv(out)
    head = [
        "frequency_hz",
        "uz_top_abs_m",
        "input_power_w_per_m",
        "response_per_power_m_per_w",
        "dissipated_fraction_x0p2m",
        "c_eq_1_pa_s_per_m",
        "shear_rate_eff_1_1_per_s",
    ]
    assert list(df.columns[:7]) == head
    assert "c_eq_4_pa_s_per_m" in df.columns and "converged" in df.columns
    assert df["converged"].all()
    np.testing.assert_allclose(df["c_eq_1_pa_s_per_m"], 1.992 / 1e-3, rtol=1e-3)
    ratio = df["uz_top_abs_m"] / df["input_power_w_per_m"]
    np.testing.assert_allclose(ratio, df["response_per_power_m_per_w"], rtol=1e-8)


def test_schema_defaults_agree_with_validate_plate_config():
    """config.schema.yaml's rmm defaults and rmm.config.DEFAULTS describe the same plate."""
    from pathlib import Path

    from stf.config import check_config

    root = Path(__file__).resolve().parents[1]
    cfg = yaml.safe_load((root / "config.yaml").read_text())
    filled = check_config({**cfg, "rmm": {}}, root / "workflow" / "schemas" / "config.schema.yaml")
    assert validate_plate_config(filled["rmm"]) == validate_plate_config({})
    # and config.yaml's own section validates
    validate_plate_config(check_config(cfg, root / "workflow/schemas/config.schema.yaml")["rmm"])


def test_validate_is_idempotent():
    """common.smk may store the normalised section; validating it again changes nothing."""
    once = validate_plate_config(GOOD)
    assert validate_plate_config(once) == once
    d = validate_plate_config({})
    assert validate_plate_config(d) == d


def test_cli_blast_outputs(tmp_path):
    cfg = {
        "interfaces": [{"type": "viscous", "c_eq_pa_s_per_m": 2.0e3}],
        "observation_half_width_m": 0.2,
        "numerics": {"dip_nodes": 48, "tail_nodes": 32, "x_points": 21, "k2_factor": 6.0},
        "blast": {"time_samples": 16, "window_s": 0.008},
    }
    plate = tmp_path / "plate.yaml"
    plate.write_text(yaml.safe_dump({"rmm": cfg}))  # an rmm: section is accepted too
    out, summary = tmp_path / "blast.csv", tmp_path / "blast.json"
    assert main(["blast", str(plate), "--out", str(out), "--summary", str(summary)]) == 0
    import pandas as pd

    df = pd.read_csv(out)
    assert list(df.columns[:6]) == [
        "time_s",
        "pressure_pa",
        "uz_top_m",
        "vz_top_m_per_s",
        "input_energy_j_per_m",
        "absorbed_energy_j_per_m",
    ]  # then absorbed_energy_i_j_per_m (tests/test_rmm_blast_energy.py)
    assert len(df) == 16
    s = json.loads(summary.read_text())
    assert s["input_energy_j_per_m"] > 0 and len(s["absorbed_energy_j_per_m"]) == 4
    assert s["shear_rate_eff_1_per_s"] == [None] * 4  # a viscous interface has no film rate
