"""Each viscosity model recovers known parameters from noisy synthetic data; selection by AIC."""

from __future__ import annotations

import numpy as np
import pytest
from fit_helpers import ETA_F, PHI, TRUTH, synthetic

from stf.fit import FitData, FitResult, choose, fit_all, fit_model, results_table
from stf.viscosity_models import (
    SPECS,
    evaluate,
    wyart_cates_rate_viscosity,
    wyart_cates_stress,
    wyart_cates_viscosity_of_stress,
)


def _data(model: str, **kw) -> FitData:
    gd, eta, err = synthetic(model, **kw)
    return FitData(gd, eta, err, phi=PHI, eta_f=ETA_F, source=f"synthetic {model}")


@pytest.mark.parametrize("model", list(TRUTH))
def test_model_recovers_its_parameters_within_interval(model):
    result = fit_model(_data(model), model)
    assert result.converged, result.message
    for name in SPECS[model].parameter_names:
        value, err = result.parameters[name], result.errors[name]
        truth = TRUTH[model][name]
        assert np.isfinite(err) and err > 0
        assert abs(value - truth) < 3.0 * err, (name, value, err, truth)
    # 3 % noise: a correct fit has chi2 ~ dof, never hundreds
    assert result.chi2 < 3.0 * result.dof + 10


def test_quadratic_recovers_study_coefficients_exactly():
    gd = np.linspace(10.0, 1500.0, 9)
    eta = 1.992 - 0.0015 * gd + 4e-5 * gd**2
    r = fit_model(FitData(gd, eta, 0.01 * eta), "quadratic")
    assert r.converged
    np.testing.assert_allclose(
        [r.parameters["c0"], r.parameters["c1"], r.parameters["c2"]],
        [1.992, -0.0015, 4e-5],
        rtol=1e-9,
    )
    assert r.chi2 < 1e-12
    # weighted linear least squares: covariance (A^T W A)^-1 with W = 1/err^2
    a = np.column_stack([np.ones_like(gd), gd, gd**2]) / (0.01 * eta)[:, None]
    np.testing.assert_allclose(r.covariance, np.linalg.inv(a.T @ a), rtol=1e-6)


def test_weighting_follows_the_errors():
    """A point with a huge error bar must not pull the fit; with a small one it must."""
    gd = np.linspace(10.0, 1000.0, 8)
    eta = 1.992 - 0.0015 * gd + 4e-5 * gd**2
    bad = eta.copy()
    bad[3] *= 3.0
    loose = np.full_like(eta, 0.01)
    loose[3] = 1e6
    r = fit_model(FitData(gd, bad, loose), "quadratic")
    np.testing.assert_allclose(r.parameters["c2"], 4e-5, rtol=1e-6)
    tight = fit_model(FitData(gd, bad, np.full_like(eta, 0.01)), "quadratic")
    assert abs(tight.parameters["c2"] - 4e-5) > 1e-7


def test_auto_takes_lowest_aic_among_converged():
    for model in ("wyart_cates", "power_law"):
        results = fit_all(_data(model))
        best = choose(results, "auto")
        ok = [r for r in results if r.converged]
        assert best.aic == min(r.aic for r in ok)
        table = results_table(results, best.model)
        assert list(table["model"]) == list(TRUTH)
        assert table.loc[table["selected"], "delta_aic"].iloc[0] == 0.0
        assert {"aic", "bic", "converged", "param_phi_0", "err_phi_0"} <= set(table.columns)
        gen = next(r for r in results if r.model == model)
        # the generating model is the best or statistically indistinguishable (delta AIC < 4)
        assert gen.converged and gen.aic - best.aic < 4.0
        if model == "wyart_cates":  # the polynomial and power law cannot follow a thickening jump
            assert best.model == "wyart_cates"
            for other in ("quadratic", "power_law"):
                assert next(r for r in results if r.model == other).aic > best.aic + 100
    by_bic = choose(results, "auto", "bic")
    assert by_bic.bic == min(r.bic for r in results if r.converged)


def test_unconstrained_parameter_is_not_converged():
    """Data only on the low-stress plateau say nothing about phi_mu: flagged, not trusted."""
    gd = np.geomspace(1e-3, 1e-2, 6)
    eta = wyart_cates_rate_viscosity(gd, 0.64, 0.58, 200.0, PHI, ETA_F)
    eta *= 1.0 + 0.01 * np.random.default_rng(2).standard_normal(gd.size)
    r = fit_model(FitData(gd, eta, 0.01 * eta, phi=PHI, eta_f=ETA_F), "wyart_cates")
    assert not r.converged and r.message
    with pytest.raises(ValueError, match="did not converge"):
        choose([r], "wyart_cates")


def test_wyart_cates_roots_and_branches():
    """S-shaped flow curve: lower and upper roots solve sigma = eta(sigma) gd; lower jumps up."""
    p = dict(phi_0=0.64, phi_mu=0.575, sigma_star=50.0, phi=PHI, eta_f=ETA_F)
    gd = np.geomspace(0.1, 1e4, 300)
    for branch in ("lower", "upper"):
        s = wyart_cates_stress(gd, **p, branch=branch)
        eta = wyart_cates_viscosity_of_stress(
            s, p["phi_0"], p["phi_mu"], p["sigma_star"], PHI, ETA_F
        )
        np.testing.assert_allclose(s, eta * gd, rtol=1e-10)
    lo = wyart_cates_stress(gd, **p, branch="lower")
    hi = wyart_cates_stress(gd, **p, branch="upper")
    assert np.all(hi >= lo * (1 - 1e-12))
    assert np.any(hi > 2 * lo)  # there is a multivalued window
    # the lower-branch law is monotonic in stress and jumps by > 10x (discontinuous thickening)
    assert np.all(np.diff(lo) > 0)
    assert np.max(lo[1:] / lo[:-1]) > 10.0
    # limits: eta_r(0) = (1 - phi/phi_0)^-2, eta_r(inf) = (1 - phi/phi_mu)^-2
    law = evaluate(
        "wyart_cates", np.array([1e-9, 1e9]), p, {"phi": PHI, "fluid_viscosity_pa_s": ETA_F}
    )
    np.testing.assert_allclose(
        law / ETA_F, [(1 - PHI / 0.64) ** -2, (1 - PHI / 0.575) ** -2], rtol=1e-6
    )


def test_wyart_cates_fit_on_both_branches():
    """Rate-controlled data in the hysteresis window may sit on the upper branch: still fitted."""
    p = dict(phi_0=0.64, phi_mu=0.575, sigma_star=50.0)
    gd = np.geomspace(0.05, 50.0, 18)
    lo = wyart_cates_stress(gd, **p, phi=PHI, eta_f=ETA_F, branch="lower")
    hi = wyart_cates_stress(gd, **p, phi=PHI, eta_f=ETA_F, branch="upper")
    window = np.flatnonzero(hi > 1.5 * lo)
    assert window.size >= 2
    sigma = lo.copy()
    sigma[window[-1]] = hi[window[-1]]  # the last point of the window on the upper branch
    eta = sigma / gd
    rng = np.random.default_rng(5)
    err = 0.02 * eta
    data = FitData(gd, eta + err * rng.standard_normal(gd.size), err, phi=PHI, eta_f=ETA_F)
    r = fit_model(data, "wyart_cates")
    assert r.converged or "upper branch" in r.message
    assert "upper branch" in r.message
    for k, v in p.items():
        assert abs(r.parameters[k] - v) < 3 * r.errors[k], (k, r.parameters[k], r.errors[k])


def test_wyart_cates_fit_finds_the_lowest_minimum_on_a_measured_curve():
    """A measured flow curve (default periodic run, frictional, phi = 0.57) whose chi^2 has
    several minima: the fit must not stop in a worse one. A fit that ran every start for a few
    iterations and refined only the best stopped at chi^2 = 252.9 (phi_mu = 0.467, DST-like);
    the continuous-thickening point below already gives 243.1."""
    gd = np.array([3.0, 10.0, 30.0, 100.0, 300.0, 1000.0])
    eta = np.array([2.654410, 1.967528, 1.679005, 9.674289, 22.310457, 25.917468])
    err = np.array([0.060287, 0.027244, 0.048936, 0.994195, 2.833477, 3.490837])
    data = FitData(gd, eta, err, phi=0.57, eta_f=0.05)
    competing = dict(phi_0=0.6781, phi_mu=0.5955, sigma_star=1775.2)
    model = wyart_cates_rate_viscosity(gd, **competing, phi=0.57, eta_f=0.05)
    chi2_competing = float(np.sum(((model - eta) / err) ** 2))
    assert chi2_competing == pytest.approx(243.1, abs=0.1)
    r = fit_model(data, "wyart_cates")
    assert r.chi2 <= chi2_competing + 1e-6
    assert 0.57 < r.parameters["phi_mu"] < r.parameters["phi_0"]


def test_intervals_have_nominal_coverage():
    """Over many noise draws the 1-sigma interval holds the truth ~68 % of the time."""
    hits, n_draws = [], 300
    for seed in range(n_draws):
        r = fit_model(_data("power_law", seed=seed), "power_law")
        hits.append([abs(r.parameters[k] - v) < r.errors[k] for k, v in TRUTH["power_law"].items()])
    frac = np.mean(hits, axis=0)
    # binomial sd at p = 0.68, N = 300 is 0.027: allow ~3 sd (Birge scaling makes it a bit wider)
    assert np.all((frac > 0.6) & (frac < 0.8)), frac


def test_covariance_inflated_when_errors_are_underestimated():
    gd, eta, err = synthetic("power_law", rel_err=0.03)
    honest = fit_model(FitData(gd, eta, err), "power_law")
    claimed = fit_model(FitData(gd, eta, err / 10.0), "power_law")  # error bars 10x too small
    assert honest.covariance_scale == pytest.approx(max(1.0, honest.chi2_reduced))
    assert claimed.covariance_scale == pytest.approx(claimed.chi2_reduced)
    assert claimed.chi2_reduced > 50
    # the scatter, not the claimed bars, sets the errors: sd(unscaled) * sqrt(chi2/dof)
    unscaled = honest.errors["n"] / np.sqrt(honest.covariance_scale)
    expected = unscaled * np.sqrt(honest.chi2_reduced)
    assert claimed.errors["n"] == pytest.approx(expected, rel=1e-3)


def test_auto_skips_an_implausible_law():
    """Thinning then a sharp jump: the best-chi2 quadratic dips far below every measured point
    between two rates; auto must not hand that to the plate model."""
    gd = np.array([3.0, 10.0, 30.0, 100.0, 300.0, 1000.0])
    eta = np.array([2.7, 2.0, 1.6, 7.8, 19.0, 38.0])
    err = np.array([0.053, 0.048, 0.036, 1.19, 1.29, 2.88])  # the default run's error pattern
    data = FitData(gd, eta, err, phi=PHI, eta_f=ETA_F)
    results = fit_all(data)
    quad = next(r for r in results if r.model == "quadratic")
    assert quad.converged and not quad.plausible and "law leaves" in quad.message
    assert quad.eta_range[0] < eta.min() / 2
    best = choose(results, "auto")
    assert best.plausible and best.model != "quadratic"
    # the check can be switched off, and a named model is returned as asked
    loose = fit_all(data, ("quadratic",), plausibility_factor=None)
    assert loose[0].plausible
    assert choose(results, "quadratic") is quad


def test_parameter_text_pairs_each_value_with_its_standard_error() -> None:
    power = FitResult("power_law", {"K": 2.0, "n": 1.1}, np.diag([0.04, 0.0001]), 1.0, 5, True, "")
    assert power.parameter_text() == "K=2±0.2, n=1.1±0.01"
    assert power.parameter_text(".3f", "+-") == "K=2.000+-0.2, n=1.100+-0.01"
