"""The stress law fitted jointly to a frictional state and its frictionless limit (f = 0)."""

import numpy as np
import pandas as pd
import pytest
from fit_helpers import ETA_F, PHI, STRESS_TRUTH, stress_law_tables, write_tables

from rheology import cli
from rheology.data import read_flow_rows
from rheology.figures import stress_law_from_models, stress_space_table
from rheology.fitting import fit_stress_law
from rheology.law import load_law
from rheology.models import frictionless_parameters, relative_viscosity
from rheology.setups import StressLawOptions

PHIS = (0.53, 0.55, 0.57)


def test_frictionless_limit_is_the_law_without_friction():
    """f drops out: eta_r = A (1 - phi/(phi_0 - delta/(1 + sigma/sigma_r)))^-2 at every stress,
    whatever sigma_star and beta."""
    sigma = np.geomspace(1.0, 1e5, 30)
    p = frictionless_parameters(STRESS_TRUTH)
    q = frictionless_parameters({**STRESS_TRUTH, "sigma_star": 1.0, "beta": 3.0})
    t = STRESS_TRUTH
    phi_j = t["phi_0"] - t["delta"] / (1.0 + sigma / t["sigma_r"])
    expected = t["A"] * (1.0 - PHI / phi_j) ** -2
    np.testing.assert_allclose(relative_viscosity(sigma, PHI, p), expected, rtol=1e-12)
    np.testing.assert_allclose(relative_viscosity(sigma, PHI, q), expected, rtol=1e-12)


def _two_state_tables(tmp_path):
    """Frictional rows from 3 Pa to 3 kPa and 3-1000 1/s and the frictionless limit at the same
    points, 3 % noise, in one pair of tables."""
    window = dict(phis=PHIS, stresses=np.geomspace(3.0, 3000.0, 4), rates=np.geomspace(3, 1e3, 4))
    fr_rate, fr_stress = stress_law_tables(**window)
    fl_truth = frictionless_parameters(STRESS_TRUTH)
    fl_rate, fl_stress = stress_law_tables(fl_truth, **window, seed=11, state="frictionless")
    return write_tables(tmp_path, pd.concat([fr_rate, fl_rate]), pd.concat([fr_stress, fl_stress]))


def test_joint_fit_recovers_every_parameter(tmp_path):
    """24 frictional + 24 frictionless rows, seven free parameters: each within 3 standard
    errors of the truth and phi_0 to better than 0.005; the frictionless rows are fitted."""
    paths = _two_state_tables(tmp_path)
    rows = read_flow_rows(*paths, state="frictional")
    frictionless = read_flow_rows(*paths, state="frictionless")
    opts = StressLawOptions(prefactor=None, beta=None, frictionless_state="frictionless")
    r = fit_stress_law(rows, PHI, opts, frictionless=frictionless)
    assert r.converged and r.determined, r.message
    assert r.n_points == rows.n + frictionless.n == 48
    for name in r.free:
        value, err = r.parameters[name], r.errors[name]
        assert abs(value - STRESS_TRUTH[name]) < 3.0 * err, (name, value, err)
    assert r.errors["phi_0"] < 0.005


def test_cli_takes_the_frictionless_state(tmp_path):
    """The command fits the stress law with the frictionless rows (whichever law it hands on)
    and the figure's table draws that law's frictionless limit over the frictionless rows."""
    paths = _two_state_tables(tmp_path)
    out = tmp_path / "law.json"
    opts = StressLawOptions(prefactor=None, beta=None, frictionless_state="frictionless")
    chosen, results = cli.run(
        *paths[:1],
        out,
        stress_table=paths[1],
        model="auto",
        models_out=tmp_path / "models.csv",
        state="frictional",
        phi=PHI,
        fluid_viscosity=ETA_F,
        options=opts,
    )
    stress = next(r for r in results if r.model == "wyart_cates_stress")
    assert stress.n_points == 48 and stress.check["passed"]
    if chosen is stress:
        options = load_law(out).metadata["stress_law_options"]
        assert options["frictionless_state"] == "frictionless"
    law = stress_law_from_models(tmp_path / "models.csv", "frictional", "frictionless")
    assert law.parameters == pytest.approx(stress.parameters, rel=1e-12)
    table = stress_space_table(*paths, law)
    fl = table[(table["kind"] == "law") & (table["state"] == "frictionless")]
    assert sorted(fl["phi"].unique()) == list(PHIS)
    at = fl[fl["phi"] == PHI]
    expected = relative_viscosity(at["sigma_pa"], PHI, frictionless_parameters(law.parameters))
    np.testing.assert_allclose(at["eta_r"], expected, rtol=1e-12)
    assert len(table[(table["kind"] == "phi_J") & (table["state"] == "frictionless")]) > 0


@pytest.mark.parametrize(
    ("name", "message"),
    [
        ("frictional", "is the fitted state itself"),
        ("dry", "frictionless_state = 'dry': .*no rows with state 'dry'"),
    ],
)
def test_cli_rejects_a_wrong_frictionless_state(tmp_path, name, message):
    paths = _two_state_tables(tmp_path)
    argv = [str(paths[0]), "--stress-table", str(paths[1]), "--state", "frictional"]
    argv += ["--prefactor", "fit", "--frictionless-state", name, "--out", str(tmp_path / "l.json")]
    with pytest.raises(ValueError, match=message):
        cli.run(
            paths[0],
            tmp_path / "l.json",
            stress_table=paths[1],
            model="wyart_cates_stress",
            state="frictional",
            phi=PHI,
            options=StressLawOptions(prefactor=None, frictionless_state=name),
        )
    assert cli.main(argv) == 2
    assert not (tmp_path / "l.json").exists()
