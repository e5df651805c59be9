"""The wall correction of the Couette gap series (stf.couette_correction): the slip-length
form eta_app = eta_bulk / (1 + 2 b / H) fitted per rate, and the fitted bulk against the periodic
cell."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from stf.couette_correction import CORRECTION_COLUMNS, MIN_GAPS, wall_correction

GAPS = np.array([5.0, 10.0, 20.0, 40.0])


def series(
    rate: float, eta_bulk: float, slip: float, rel_err: float = 0.02, noise=None
) -> pd.DataFrame:
    """A gap series at one rate that follows the slip form exactly (or with ``noise``, a
    relative perturbation per gap); core viscosity eta_bulk, profile slip length ``slip``."""
    eta = eta_bulk / (1.0 + 2.0 * slip / GAPS)
    if noise is not None:
        eta = eta * (1.0 + noise)
    return pd.DataFrame(
        {
            "gap_diameters": GAPS,
            "shear_rate_1_per_s": rate,
            "relative_viscosity": eta,
            "relative_viscosity_err": rel_err * eta,
            "core_relative_viscosity": eta_bulk,
            "core_relative_viscosity_err": rel_err * eta_bulk,
            "slip_length_diameters": slip,
            "state": "frictional",
            "phi": 0.57,
            "stationary": True,
        }
    )


def periodic(rows: list[tuple[float, float, float]]) -> pd.DataFrame:
    """A periodic viscosity table: (rate, eta_r, err) rows of state frictional at phi 0.57."""
    columns = ["state", "phi", "shear_rate_1_per_s", "relative_viscosity", "relative_viscosity_err"]
    return pd.DataFrame(
        [("frictional", 0.5700000000000002, r, eta, err) for r, eta, err in rows], columns=columns
    )


def test_an_exact_slip_series_returns_its_bulk_viscosity_and_slip_length() -> None:
    """A series built from the form gives eta_bulk and b (one positive, one negative: walls
    that drag a layer along) to rounding, chi^2 0, and the periodic comparison."""
    gaps = pd.concat([series(10.0, 40.0, 0.3), series(1000.0, 300.0, -0.5)])
    table = wall_correction(gaps, periodic([(10.0, 40.0, 2.0), (1000.0, 330.0, 15.0)]))
    assert list(table.columns) == CORRECTION_COLUMNS
    low, high = table.iloc[0], table.iloc[1]
    assert low["relative_viscosity_bulk_fit"] == pytest.approx(40.0, rel=1e-10)
    assert low["slip_length_fit_diameters"] == pytest.approx(0.3, rel=1e-9)
    assert high["relative_viscosity_bulk_fit"] == pytest.approx(300.0, rel=1e-10)
    assert high["slip_length_fit_diameters"] == pytest.approx(-0.5, rel=1e-9)
    assert low["chi2_per_dof"] == pytest.approx(0.0, abs=1e-12)
    assert not low["errors_scaled"] and low["n_gaps"] == 4
    assert low["bulk_fit_over_periodic"] == pytest.approx(1.0, rel=1e-10)
    assert high["bulk_fit_over_periodic"] == pytest.approx(300.0 / 330.0, rel=1e-10)
    assert high["bulk_fit_periodic_sigmas"] == pytest.approx(
        30.0 / math.hypot(high["relative_viscosity_bulk_fit_err"], 15.0), rel=1e-9
    )
    assert high["largest_gap_diameters"] == 40.0
    assert high["core_over_periodic"] == pytest.approx(300.0 / 330.0)


def test_the_fit_errors_cover_the_truth_at_their_stated_rate() -> None:
    """400 series with Gaussian noise of the stated relative error: the fitted eta_bulk and b lie
    within one standard error of the truth in 68 +- 5 % of them."""
    rng = np.random.default_rng(7)
    hits_eta = hits_b = 0
    trials = 400
    for _ in range(trials):
        gaps = series(1000.0, 300.0, 0.4, rel_err=0.05, noise=rng.normal(0.0, 0.05, GAPS.size))
        row = wall_correction(gaps, periodic([])).iloc[0]
        # without the Birge scaling the error is the propagated one, which the coverage tests
        hits_eta += abs(row["relative_viscosity_bulk_fit"] - 300.0) <= (
            row["relative_viscosity_bulk_fit_err"] / math.sqrt(max(row["chi2_per_dof"], 1.0))
        )
        hits_b += abs(row["slip_length_fit_diameters"] - 0.4) <= (
            row["slip_length_fit_err_diameters"] / math.sqrt(max(row["chi2_per_dof"], 1.0))
        )
    assert 0.63 <= hits_eta / trials <= 0.73
    assert 0.63 <= hits_b / trials <= 0.73


def test_a_series_that_does_not_follow_the_form_has_a_small_p_value_and_wider_errors() -> None:
    """eta_app falling as 1 / H^2 is not a straight line in 1 / H: chi^2 / dof >> 1, p < 1e-3,
    the errors widened by the Birge ratio."""
    gaps = series(10.0, 40.0, 0.0, rel_err=0.01)
    gaps["relative_viscosity"] = 40.0 / (1.0 + 20.0 / GAPS**2)
    exact = wall_correction(series(10.0, 40.0, 0.0, rel_err=0.01), periodic([])).iloc[0]
    row = wall_correction(gaps, periodic([])).iloc[0]
    assert row["chi2_per_dof"] > 10.0 and row["form_p_value"] < 1e-3
    assert row["errors_scaled"]
    assert row["relative_viscosity_bulk_fit_err"] > 3.0 * exact["relative_viscosity_bulk_fit_err"]


def test_non_stationary_gaps_are_left_out_and_too_few_gaps_give_no_fit() -> None:
    """A non-stationary gap is not fitted and is named; below MIN_GAPS stationary gaps the fit is
    NaN; a rate the periodic table lacks has NaN comparisons."""
    gaps = series(10.0, 40.0, 0.3)
    gaps.loc[gaps["gap_diameters"] == 5.0, ["relative_viscosity", "stationary"]] = [1e4, False]
    row = wall_correction(gaps, periodic([(10.0, 40.0, 2.0)])).iloc[0]
    assert row["n_gaps"] == 3 and row["gaps_excluded_diameters"] == "5"
    assert row["gaps_diameters"] == "10;20;40"
    assert row["relative_viscosity_bulk_fit"] == pytest.approx(40.0, rel=1e-10)
    gaps.loc[gaps["gap_diameters"] == 10.0, "stationary"] = False
    assert MIN_GAPS == 3
    row = wall_correction(gaps, periodic([(1000.0, 300.0, 10.0)])).iloc[0]
    assert row["n_gaps"] == 2 and math.isnan(row["relative_viscosity_bulk_fit"])
    assert math.isnan(row["periodic_relative_viscosity"])
