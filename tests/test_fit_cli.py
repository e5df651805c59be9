"""Bad tables fail with a clear message; the stf-fit command works end to end; reference data."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from fit_helpers import ETA_F, PHI, micro_table

from stf.fit import fit_model, fit_reference, laws_from_models_csv, read_table
from stf.law import load_law

STF_FIT = Path(sys.executable).parent / "stf-fit"


def stf_fit(*args: str) -> subprocess.CompletedProcess[str]:
    """Run the ``stf-fit`` CLI with ``args`` and return the finished process."""
    return subprocess.run(
        [str(STF_FIT), *args], capture_output=True, text=True, check=False, timeout=120
    )


def _write(df: pd.DataFrame, tmp_path: Path, name: str = "viscosity.csv") -> Path:
    path = tmp_path / name
    df.to_csv(path, index=False)
    return path


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (lambda d: d.assign(viscosity_pa_s=-d.viscosity_pa_s), "negative or zero viscosity"),
        (
            lambda d: d.assign(viscosity_err_pa_s=d.viscosity_err_pa_s.where(d.index != 2)),
            r"viscosity_err_pa_s has NaN.*row\(s\) \[2\]",
        ),
        (lambda d: d.drop(columns="viscosity_err_pa_s"), "missing column.*viscosity_err_pa_s"),
        (
            lambda d: d.drop(columns=["viscosity_pa_s", "shear_stress_pa"]),
            "missing column.*viscosity_pa_s",
        ),
        (lambda d: d.assign(shear_rate_1_per_s=0.0), "shear_rate_1_per_s"),
        (lambda d: d.iloc[0:0], "no rows with state"),
    ],
)
def test_bad_tables_fail_clearly(tmp_path, edit, match):
    df = micro_table().query("state == 'frictional'").reset_index(drop=True)
    with pytest.raises(ValueError, match=match):
        read_table(_write(edit(df), tmp_path), state="frictional")


def test_too_few_points_and_state_choice(tmp_path):
    df = micro_table().query("state == 'frictional'").head(3)
    data = read_table(_write(df, tmp_path), state="frictional")
    with pytest.raises(ValueError, match="'cross' has 4 parameters but the table has only 3"):
        fit_model(data, "cross")
    with pytest.raises(ValueError, match="several states"):
        read_table(_write(micro_table(), tmp_path, "two.csv"))
    full = read_table(_write(micro_table(), tmp_path, "two.csv"), state="frictional")
    assert full.phi == pytest.approx(PHI) and full.eta_f == pytest.approx(ETA_F)
    with pytest.warns(UserWarning, match="differs from the requested 0.5"):
        assert read_table(tmp_path / "two.csv", state="frictional", phi=0.5).phi == PHI
    sweep = pd.concat([micro_table(), micro_table().assign(phi=0.55)])
    _write(sweep, tmp_path, "sweep.csv")
    with pytest.raises(ValueError, match="several solid fractions"):
        read_table(tmp_path / "sweep.csv", state="frictional")
    with pytest.raises(ValueError, match=r"no rows with phi = 0.5; phi present: \[0.55, 0.57\]"):
        read_table(tmp_path / "sweep.csv", state="frictional", phi=0.5)
    assert read_table(tmp_path / "sweep.csv", state="frictional", phi=0.55).n == 14


def test_cli_end_to_end(tmp_path):
    table = _write(micro_table(), tmp_path)
    out, models = tmp_path / "law.json", tmp_path / "models.csv"
    proc = stf_fit(
        str(table),
        "--model",
        "auto",
        "--out",
        str(out),
        "--models-out",
        str(models),
        "--state",
        "frictional",
    )
    assert proc.returncode == 0, proc.stderr
    law = json.loads(out.read_text())
    assert law["model"] == "wyart_cates" and law["state"] == "frictional"
    assert law["phi"] == pytest.approx(PHI) and law["fluid_viscosity_pa_s"] == pytest.approx(ETA_F)
    import hashlib

    assert law["data_sha256"] == hashlib.sha256(table.read_bytes()).hexdigest()
    tab = pd.read_csv(models)
    assert len(tab) == 5 and tab["selected"].sum() == 1
    assert tab.loc[tab["selected"], "model"].item() == "wyart_cates"
    eta = load_law(out)
    gd = np.array(law["shear_rate_range_1_per_s"])
    assert np.all(np.isfinite(eta(gd))) and eta(gd[1]) > 10 * eta(gd[0])
    laws = laws_from_models_csv(models)  # every converged row back as a law
    assert set(laws) == set(tab.loc[tab["converged"], "model"])
    np.testing.assert_allclose(laws["wyart_cates"](gd), eta(gd), rtol=1e-9)

    named = stf_fit(
        str(table),
        "--model",
        "quadratic",
        "--out",
        str(out),
        "--state",
        "frictional",
        "--extrapolation",
        "extrapolate",
    )
    assert named.returncode == 0, named.stderr
    law = json.loads(out.read_text())
    assert law["model"] == "quadratic" and law["extrapolation"] == "extrapolate"

    bad = stf_fit(str(table), "--model", "auto", "--out", str(tmp_path / "x.json"))
    assert bad.returncode == 1 and "several states" in bad.stderr
    assert not (tmp_path / "x.json").exists()


def test_reference_data_fitted_per_source(tmp_path):
    gd = np.geomspace(1.0, 1000.0, 10)
    rows = [dict(source="rheometer A", gd=g, eta=1.992 - 0.0015 * g + 4e-5 * g * g) for g in gd]
    rows += [dict(source="rheometer B", gd=g, sigma=0.5 * g**1.4) for g in gd]
    path = _write(pd.DataFrame(rows), tmp_path, "ref.csv")
    tab = fit_reference(path, relative_error=0.02)
    assert set(tab["source"]) == {"rheometer A", "rheometer B"}
    a = tab[(tab.source == "rheometer A") & (tab.model == "quadratic")].iloc[0]
    assert a["param_c2"] == pytest.approx(4e-5, rel=1e-8)
    b = tab[(tab.source == "rheometer B") & (tab.model == "power_law")].iloc[0]
    assert b["param_n"] == pytest.approx(1.4, rel=1e-8) and b["converged"]
