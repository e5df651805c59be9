"""Bad tables fail with one clear line; the CLI on a measured table and on a phi sweep;
the check that a law follows its data; reference data; the fit figures' numbers."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from fit_helpers import (
    ETA_F,
    PHI,
    STUDY,
    measured_tables,
    stress_law_tables,
    write_tables,
)

from rheology import cli, figures
from rheology.check import choose, follow_check
from rheology.data import read_flow_rows, read_table
from rheology.export import laws_from_models_csv
from rheology.fitting import FitResult, fit_model
from rheology.law import law_from_dict, load_law
from rheology.models import relative_viscosity

STUDY_ARG = json.dumps(STUDY)


def stf_fit(*args: str) -> subprocess.CompletedProcess[str]:
    """Run the ``stf-fit`` entry point (rheology.cli) with ``args``."""
    return subprocess.run(
        [sys.executable, "-m", "rheology.cli", *args],
        capture_output=True,
        text=True,
        check=False,
        timeout=300,
    )


def _frictional(tmp_path: Path) -> pd.DataFrame:
    rate, _ = measured_tables(tmp_path)
    return pd.read_csv(rate).query("state == 'frictional'").reset_index(drop=True)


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
            lambda d: d.drop(columns=["shear_stress_pa", "viscosity_pa_s"]),
            r"missing column\(s\) viscosity_pa_s \(or shear_stress_pa\)",
        ),
        (lambda d: d.assign(shear_rate_1_per_s=0.0), "shear_rate_1_per_s"),
        (lambda d: d.assign(control="stress"), r"control has \['stress'\].* 'rate' rows"),
        (lambda d: d.iloc[0:0], "no rate-controlled rows"),
    ],
)
def test_bad_tables_fail_clearly(tmp_path, edit, match):
    path = tmp_path / "bad.csv"
    edit(_frictional(tmp_path)).to_csv(path, index=False)
    with pytest.raises(ValueError, match=match):
        read_flow_rows(path, state="frictional")


def test_too_few_points_and_state_choice(tmp_path):
    rate, _ = measured_tables(tmp_path)
    data = read_table(rate, state="frictional")
    head = type(data)(data.gd[:3], data.eta[:3], data.err[:3])
    with pytest.raises(ValueError, match="'cross' has 4 parameters but the table has only 3"):
        fit_model(head, "cross")
    with pytest.raises(ValueError, match="several states"):
        read_flow_rows(rate)
    with pytest.raises(ValueError, match=r"no rows with state 'x'; states present: \['fric"):
        read_flow_rows(rate, state="x")
    assert data.phi == pytest.approx(PHI) and data.eta_f == pytest.approx(ETA_F)


@pytest.fixture(scope="module")
def measured_fit(tmp_path_factory):
    """stf-fit auto on the measured table (rate rows; empty stress table)."""
    tmp = tmp_path_factory.mktemp("default")
    rate, stress = measured_tables(tmp)
    out, models = tmp / "law.json", tmp / "models.csv"
    proc = stf_fit(
        str(rate), "--stress-table", str(stress), "--state", "frictional", "--out", str(out),
        "--models-out", str(models), "--comparison-law", STUDY_ARG,
    )  # fmt: skip
    return proc, rate, stress, out, models


def test_measured_table_passes_with_a_law_that_follows_it(measured_fit):
    """The law handed to the plate, as load_law reads it, is within max(25 %, 1.96 SE: the 95 %
    interval of one run) of every frictional row; models.csv carries each law's check numbers."""
    proc, rate, _, out, models = measured_fit
    assert proc.returncode == 0, proc.stderr
    law = load_law(out)
    rows = pd.read_csv(rate).query("state == 'frictional'")
    gd, eta, err = (rows[c].to_numpy() for c in
                    ("shear_rate_1_per_s", "viscosity_pa_s", "viscosity_err_pa_s"))  # fmt: skip
    assert np.all(np.abs(law(gd) - eta) <= np.maximum(0.25 * eta, 1.96 * err))
    d = json.loads(out.read_text())
    assert d["model"] == "wyart_cates_stress" and d["state"] == "frictional"
    assert d["check"]["passed"] and d["comparison_law"]["max_deviation_percent"] > 25.0
    tab = pd.read_csv(models)
    assert len(tab) == 5 and tab["selected"].sum() == 1
    sel = tab[tab["selected"]].iloc[0]
    assert sel["check_passed"] and sel["model"] == "wyart_cates_stress"
    dev = 100 * np.max(np.abs(law(gd) - eta) / eta)
    assert sel["check_max_deviation_percent"] == pytest.approx(dev, rel=1e-6)
    assert sel["check_max_deviation_se"] == pytest.approx(np.max(np.abs(law(gd) - eta) / err))
    # the polynomial of the study's kind cannot follow the thinning and the jump
    quad = tab[tab["model"] == "quadratic"].iloc[0]
    assert not quad["check_passed"] and quad["check_max_deviation_percent"] > 25.0
    laws = laws_from_models_csv(models)
    np.testing.assert_allclose(laws["wyart_cates_stress"](gd), law(gd), rtol=1e-12)


def test_a_law_that_contradicts_its_data_fails_in_one_line(measured_fit, tmp_path):
    """A named law that misses a row by more than 25 % and its 95 % interval: exit 2, one line,
    no law (the measured table is one seed: the normal 1.96 standard errors)."""
    _, rate, _, _, _ = measured_fit
    out = tmp_path / "law.json"
    named = stf_fit(str(rate), "--state", "frictional", "--model", "power_law", "--out", str(out))
    assert named.returncode == 2
    line = named.stderr.strip()
    assert "\n" not in line and "power_law misses its data at phi = 0.57" in line
    assert "25 % or its 95 % interval, 1.96 standard errors" in line and not out.exists()


def test_auto_fails_when_no_law_follows_its_data(measured_fit):
    """Every law of the measured table's models table but the one that passes: auto refuses, and
    names the closest law and its miss."""
    _, rate, _, _, models = measured_fit
    tab = pd.read_csv(models)
    rows = read_flow_rows(rate, state="frictional")
    results = []
    for _, m in tab[~tab["check_passed"]].iterrows():
        r = FitResult(m["model"], json.loads(m["parameters_json"]), None, m["chi2"], 6, True, "")
        law = law_from_dict({"model": r.model, "parameters": r.parameters})
        r.check = follow_check(law, rows, PHI)
        results.append(r)
    assert results and not any(r.check["passed"] for r in results)
    with pytest.raises(ValueError, match="no converged, plausible law follows its data") as exc:
        choose(results, "auto", "aic", PHI)
    assert "\n" not in str(exc.value) and "misses its data at phi = 0.57" in str(exc.value)


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (["--model", "wyart_cates"], "fit.model = 'wyart_cates'; allowed: auto, quadratic"),
        (["--prefactor", "-1"], r"--prefactor = '-1': a number in \[0.05, 20\] or 'fit'"),
        (["--beta", "x"], r"--beta = 'x': a number in \[0.2, 5\] or 'fit'"),
        (["--stress-table", "nope.csv"], "viscosity table nope.csv does not exist"),
        ([], "several states"),
    ],
)
def test_cli_exits_2_on_bad_input(tmp_path, capsys, args, match):
    rate, _ = measured_tables(tmp_path)
    out = tmp_path / "law.json"
    state = [] if not args else ["--state", "frictional"]
    assert cli.main([str(rate), *state, *args, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and re.search(match, err), err
    assert not out.exists()


@pytest.fixture(scope="module")
def sweep_fit(tmp_path_factory):
    """The stress law fitted to a synthetic phi sweep (stress and rate rows, frictional) plus the
    measured table's frictionless control rows; the plate at phi = 0.55."""
    tmp = tmp_path_factory.mktemp("sweep")
    rate, stress = stress_law_tables()
    control = pd.read_csv(measured_tables(tmp)[0]).query("state == 'frictionless'")
    rate = pd.concat([rate, control], ignore_index=True)
    paths = write_tables(tmp, rate, stress)
    out, models = tmp / "law.json", tmp / "models.csv"
    code = cli.main([str(paths[0]), "--stress-table", str(paths[1]), "--state", "frictional",
                     "--phi", "0.55", "--model", "wyart_cates_stress", "--out", str(out),
                     "--models-out", str(models)])  # fmt: skip
    return code, paths, rate, stress, out, models


def test_phi_sweep_fitted_jointly_and_checked_at_the_plate_phi(sweep_fit):
    code, paths, _, _, out, models = sweep_fit
    assert code == 0
    rows = read_flow_rows(*paths, state="frictional")
    with pytest.raises(
        ValueError, match=r"solid_fraction = 0.5: no rows at it; phi present: \[0.53"
    ):
        cli.plate_phi(rows, 0.5)
    one = read_flow_rows(measured_tables(paths[0].parent / "one")[0], state="frictional")
    with pytest.warns(UserWarning, match="only phi = 0.57 differs from fit.solid_fraction = 0.5"):
        assert cli.plate_phi(one, 0.5) == 0.57
    d = json.loads(out.read_text())
    assert d["phi"] == 0.55 and d["fitted_phi"] == [0.53, 0.55, 0.57]
    assert d["check"]["n_rows"] == 15 and d["check"]["passed"]  # 9 stress + 6 rate rows
    tab = pd.read_csv(models)
    assert tab["selected"].sum() == 1 and len(tab) == 5


def test_reference_data_fitted_per_source(tmp_path):
    gd = np.geomspace(1.0, 1000.0, 10)
    rows = [dict(source="rheometer A", gd=g, eta=1.992 - 0.0015 * g + 4e-5 * g * g) for g in gd]
    rows += [dict(source="rheometer B", gd=g, sigma=0.5 * g**1.4) for g in gd]
    path = tmp_path / "ref.csv"
    pd.DataFrame(rows).to_csv(path, index=False)
    tab = cli.fit_reference(path, relative_error=0.02)
    assert set(tab["source"]) == {"rheometer A", "rheometer B"}
    a = tab[(tab.source == "rheometer A") & (tab.model == "quadratic")].iloc[0]
    assert a["param_c2"] == pytest.approx(4e-5, rel=1e-8) and a["check_passed"]
    b = tab[(tab.source == "rheometer B") & (tab.model == "power_law")].iloc[0]
    assert b["param_n"] == pytest.approx(1.4, rel=1e-8) and b["converged"]


def test_fit_figures_write_the_plotted_numbers(sweep_fit, tmp_path):
    """eta_r(sigma): every row of both states and control modes, the law at each phi equal to
    the formula; eta(gd): the rows at the plate's phi and the plate's law as load_law gives it."""
    _, paths, rate, stress, out, models = sweep_fit
    law = load_law(out)
    stress_law = figures.stress_law_from_models(models, "frictional")
    assert stress_law.parameters == pytest.approx(law.parameters, rel=1e-12)
    table = figures.stress_space_table(*paths, stress_law)
    data = table[table["kind"] == "data"]
    assert len(data) == len(rate) + len(stress)
    assert set(data["state"]) == {"frictional", "frictionless"}
    assert set(data["control"]) == {"rate", "stress"}
    curves = table[table["kind"] == "law"]
    assert sorted(curves["phi"].unique()) == [0.53, 0.55, 0.57]
    c = curves[curves["phi"] == 0.55]
    np.testing.assert_allclose(
        c["eta_r"], relative_viscosity(c["sigma_pa"].to_numpy(), 0.55, law.parameters)
    )
    assert len(table[table["kind"] == "phi_J"]) > 0
    flow = figures.flow_curve_table(*paths, law, STUDY)
    line = flow[flow["kind"] == "law"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        np.testing.assert_allclose(line["viscosity_pa_s"], law(line["shear_rate_1_per_s"]))
    assert len(flow[flow["kind"] == "data"]) == 15 and len(flow[flow["kind"] == "comparison"])
    files = [tmp_path / f"f.{e}" for e in ("png", "svg", "csv")]
    figures.save(figures.plot_flow_curve(flow), flow, *files)
    assert all(f.stat().st_size > 0 for f in files)
    back = pd.read_csv(files[2])
    np.testing.assert_allclose(back["viscosity_pa_s"], flow["viscosity_pa_s"], rtol=1e-9)
    figures.save(figures.plot_stress_space(table), table, *files)
    assert len(pd.read_csv(files[2])) == len(table)
