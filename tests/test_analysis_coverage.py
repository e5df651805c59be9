"""Honest statistics: the steady-window error covers the true mean of AR(1) series (exact
var(mean)) at its stated rate, the two-halves stationarity test keeps its false-alarm rate on
stationary series and detects a step, and the seed average tests the seeds' consistency and
states Student-t intervals (tests/benchmarks/statistics_coverage.py: the full table)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from ar1_helpers import alarm_rate, ar1, coverage, mean_variance, plateau_coverage
from scipy import stats

from rheology.check import follow_check
from rheology.data import FlowRows, read_flow_rows
from stf import analysis
from stf.run.seed_average import coverage_factor, seed_consistency


def test_exact_variance_of_the_ar1_mean() -> None:
    """The closed form against the sample variance of 20000 means (and its white-noise limit)."""
    assert mean_variance(50, 0.0) == pytest.approx(1.0 / 50)
    r, n = 0.8, 60
    means = ar1(20000, n, r, np.random.default_rng(2)).mean(axis=1)
    assert np.var(means) == pytest.approx(mean_variance(n, r), rel=0.04)


@pytest.mark.parametrize("n, n_eff", [(300, 100), (300, 20), (1000, 40)])
def test_the_95_percent_interval_covers_the_true_mean(n: int, n_eff: float) -> None:
    """2000 series: coverage 95 +- 2 % (sampling error 0.5 %) and the error unbiased to 10 %."""
    covered, ratio = coverage(2000, n, n_eff, np.random.default_rng(n + int(n_eff)))
    assert 0.93 <= covered <= 0.97
    assert ratio == pytest.approx(1.0, abs=0.1)


def test_the_plain_plateau_error_undercovers_a_short_series() -> None:
    """What the overlapping batches, the bias correction and the t quantile repair: +-1.96
    plain blocking errors cover only ~88 % at n_eff = 20."""
    assert plateau_coverage(2000, 300, 20, np.random.default_rng(4)) < 0.91


@pytest.mark.parametrize("n, n_eff", [(300, 8), (150, 8), (300, 40)])
def test_the_stationarity_test_keeps_its_false_alarm_rate(n: int, n_eff: float) -> None:
    """Stationary series with 4-20 independent samples per half: <= 3 % flagged (alpha 1 %;
    the z = 3 test on per-half blocking errors flagged 11 % at n_eff = 8)."""
    assert alarm_rate(2000, n, n_eff, np.random.default_rng(n + 7 * int(n_eff))) <= 0.03


def test_the_stationarity_test_detects_a_step() -> None:
    """A step between the halves at n_eff = 40: one standard deviation of the process (3.2
    standard errors of the difference) in ~40-55 % of series, two in ~90 %."""
    rng = np.random.default_rng(11)
    assert 0.3 <= alarm_rate(1000, 300, 40, rng, step=1.0) <= 0.7
    assert alarm_rate(1000, 300, 40, rng, step=2.0) >= 0.85


def test_t_quantile_and_coverage_factor() -> None:
    """k seeds: t on k - 1; one run: t on its own degrees of freedom (unknown: the normal)."""
    assert coverage_factor(3, 5.0) == pytest.approx(4.3027, abs=1e-4)
    assert coverage_factor(1, 3.0) == pytest.approx(3.1824, abs=1e-4)
    assert coverage_factor(1, math.nan) == pytest.approx(1.95996, abs=1e-5)
    assert analysis.t_quantile(0.95, math.inf) == pytest.approx(1.95996, abs=1e-5)


def test_welch_satterthwaite_degrees_of_freedom() -> None:
    """Equal errors of d dof each: 2d; one error dominating: its own d."""
    assert analysis.combined_dof([1.0, 1.0], [4.0, 4.0]) == pytest.approx(8.0)
    assert analysis.combined_dof([1.0, 1e-4], [3.0, 100.0]) == pytest.approx(3.0, rel=1e-6)


def test_seed_consistency_chi2_and_p_value() -> None:
    """chi^2 about the weighted mean on k - 1 degrees of freedom; inflation = the seeds'
    scatter over the within-run error."""
    close = seed_consistency(np.array([1.0, 1.1]), np.array([0.1, 0.1]))
    assert close["seed_chi2"] == pytest.approx(0.5)
    assert close["seed_chi2_p"] == pytest.approx(stats.chi2.sf(0.5, 1))
    assert close["seed_consistent"] and close["relative_viscosity_err_inflation"] == 1.0
    far = seed_consistency(np.array([1.0, 2.0, 3.0]), np.array([0.1, 0.1, 0.2]))
    means, weights = np.array([1.0, 2.0, 3.0]), np.array([100.0, 100.0, 25.0])
    centre = float(np.sum(weights * means) / weights.sum())
    assert far["seed_chi2"] == pytest.approx(np.sum(weights * (means - centre) ** 2))
    assert not far["seed_consistent"]
    within = math.sqrt(0.01 + 0.01 + 0.04) / 3
    assert far["relative_viscosity_err_inflation"] == pytest.approx((1 / math.sqrt(3)) / within)
    assert far["coverage_factor_95"] == pytest.approx(coverage_factor(3, math.nan))
    one = seed_consistency(np.array([5.0]), np.array([0.2]), run_dof=4.0)
    assert math.isnan(one["seed_chi2"]) and one["seed_consistent"]
    assert one["coverage_factor_95"] == pytest.approx(2.7764, abs=1e-4)


def test_the_follow_check_uses_each_rows_interval(tmp_path) -> None:
    """A row 29 % and 4 standard errors off a law: outside 1.96 SE (one run, or a table without
    coverage_factor_95), inside a 3-seed row's 4.30 SE; read_flow_rows takes the column."""
    gd = np.array([10.0, 100.0])
    eta = np.array([1.0, 1.4])
    err = np.array([0.01, 0.1])
    table = pd.DataFrame(
        {
            "shear_rate_1_per_s": gd,
            "viscosity_pa_s": eta,
            "viscosity_err_pa_s": err,
            "coverage_factor_95": [coverage_factor(3, math.nan)] * 2,
        }
    )
    path = tmp_path / "viscosity.csv"
    table.to_csv(path, index=False)
    rows = read_flow_rows(path, phi=0.5)
    np.testing.assert_allclose(rows.coverage_factor, coverage_factor(3, math.nan))
    law = lambda g: np.ones_like(g)  # noqa: E731
    assert follow_check(law, rows, 0.5)["passed"]
    normal = FlowRows(**{**rows.__dict__, "coverage_factor": None})
    check = follow_check(law, normal, 0.5)
    assert not check["passed"] and check["worst_coverage_factor"] == pytest.approx(1.95996, 1e-5)
    table.drop(columns="coverage_factor_95").to_csv(path, index=False)
    assert not follow_check(law, read_flow_rows(path, phi=0.5), 0.5)["passed"]
