"""A tiny configuration runs the whole workflow end to end and gives sane tables."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from workflow_helpers import snakemake, tiny_args

pytestmark = pytest.mark.slow


def test_nothing_left_to_do(tiny_run: Path) -> None:
    proc = snakemake(tiny_run, "-n", *tiny_args())
    assert "Nothing to be done" in proc.stdout + proc.stderr


def test_packing_summary(tiny_run: Path) -> None:
    summary = pd.read_json(tiny_run / "results/packing/packing.json", typ="series")
    assert abs(summary["solid_fraction"] - summary["target_solid_fraction"]) < 0.002
    assert summary["max_overlap"] < 0.01


@pytest.mark.parametrize("geometry", ["periodic", "cone_plate"])
def test_viscosity_tables_are_finite(tiny_run: Path, geometry: str) -> None:
    import yaml

    table = pd.read_csv(tiny_run / f"results/micro/{geometry}/viscosity.csv")
    tiny = yaml.safe_load((tiny_run / "tests/config/tiny.yaml").read_text())[geometry]
    rates = sorted(float(r) for r in tiny["shear_rates_1_per_s"])
    states = len(tiny["states"]) if geometry == "periodic" else 1  # cone-plate: one state
    assert len(table) == states * len(rates)  # one row per run of the tiny config
    assert sorted(table["shear_rate_1_per_s"].unique()) == pytest.approx(rates)
    for column in ("shear_rate_1_per_s", "viscosity_pa_s", "viscosity_err_pa_s", "phi"):
        assert np.all(np.isfinite(table[column])), column
    assert np.all(table["viscosity_pa_s"] > 0)


def test_lammps_logs_keep_their_thermo_output(tiny_run: Path) -> None:
    packing = (tiny_run / "logs/packing/make_packing.log").read_text()
    assert "Loop time of" in packing and "PACKING_PE" in packing
    shear_logs = list((tiny_run / "logs/periodic").glob("*_gd*.log"))  # one per shear job
    assert shear_logs, "no periodic shear logs"
    for log in shear_logs:
        assert "Loading plugin: " in log.read_text(), log
