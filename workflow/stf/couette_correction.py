"""The wall correction of the Couette gap series (``results/micro/couette/wall_correction.csv``).

Walls that slip by a length b each read an apparent viscosity eta_app = eta_bulk / (1 + 2 b / H)
across a gap H (a fixed-thickness wall layer in series with the bulk: Yoshimura & Prud'homme,
J. Rheol. 32, 53, 1988), i.e. 1 / eta_app = 1 / eta_bulk + (2 b / eta_bulk) / H, a straight line in
1 / H. Per shear rate, a weighted least-squares line through the stationary gaps gives eta_bulk
(the intercept) and b (slope over twice the intercept); its chi^2 says whether the form holds.
The fitted bulk is then compared with the periodic cell's viscosity at the same rate, state and
solid fraction (the bulk reference without walls), and with the core viscosity of the largest gap.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from stf.analysis import ratio_error
from stf.convergence import fit_line

#: columns of ``wall_correction.csv``
CORRECTION_COLUMNS = [
    "state",
    "phi",
    "shear_rate_1_per_s",
    "n_gaps",
    "gaps_diameters",
    "gaps_excluded_diameters",
    "relative_viscosity_bulk_fit",
    "relative_viscosity_bulk_fit_err",
    "slip_length_fit_diameters",
    "slip_length_fit_err_diameters",
    "chi2_per_dof",
    "form_p_value",
    "errors_scaled",
    "largest_gap_diameters",
    "largest_gap_relative_viscosity",
    "largest_gap_relative_viscosity_err",
    "largest_gap_core_relative_viscosity",
    "largest_gap_core_relative_viscosity_err",
    "largest_gap_slip_length_diameters",
    "periodic_relative_viscosity",
    "periodic_relative_viscosity_err",
    "bulk_fit_over_periodic",
    "bulk_fit_over_periodic_err",
    "bulk_fit_periodic_sigmas",
    "core_over_periodic",
    "core_over_periodic_err",
]

#: fewest stationary gaps a line is fitted through (two parameters, one degree of freedom left)
MIN_GAPS = 3


def fit_rate(group: pd.DataFrame) -> dict[str, object]:
    """The correction of one rate's rows of the gap series (one row per gap)."""
    group = group.sort_values("gap_diameters")
    used = group[group["stationary"].astype(bool)]
    excluded = group[~group["stationary"].astype(bool)]
    largest = group.iloc[-1]
    row: dict[str, object] = {
        "state": group["state"].iloc[0],
        "phi": float(group["phi"].iloc[0]),
        "shear_rate_1_per_s": float(group["shear_rate_1_per_s"].iloc[0]),
        "n_gaps": len(used),
        "gaps_diameters": ";".join(f"{h:.4g}" for h in used["gap_diameters"]),
        "gaps_excluded_diameters": ";".join(f"{h:.4g}" for h in excluded["gap_diameters"]),
        "largest_gap_diameters": float(largest["gap_diameters"]),
        "largest_gap_relative_viscosity": float(largest["relative_viscosity"]),
        "largest_gap_relative_viscosity_err": float(largest["relative_viscosity_err"]),
        "largest_gap_core_relative_viscosity": float(largest["core_relative_viscosity"]),
        "largest_gap_core_relative_viscosity_err": float(largest["core_relative_viscosity_err"]),
        "largest_gap_slip_length_diameters": float(largest["slip_length_diameters"]),
    }
    nan_fit = {
        "relative_viscosity_bulk_fit": math.nan,
        "relative_viscosity_bulk_fit_err": math.nan,
        "slip_length_fit_diameters": math.nan,
        "slip_length_fit_err_diameters": math.nan,
        "chi2_per_dof": math.nan,
        "form_p_value": math.nan,
        "errors_scaled": False,
    }
    if len(used) < MIN_GAPS:
        return row | nan_fit
    eta = used["relative_viscosity"].to_numpy(float)
    gaps = used["gap_diameters"].to_numpy(float)
    # y = 1 / eta_app, its error by the delta method; one state per gap (no replicates), so
    # the form's p-value is chi^2 with n - 2 dof and the errors are widened by the Birge ratio
    line = fit_line(1.0 / gaps, 1.0 / eta, used["relative_viscosity_err"] / eta**2, gaps)
    fit = {"chi2_per_dof": line.chi2 / line.dof, "errors_scaled": line.chi2 > line.dof}
    c0, c1 = line.intercept, line.slope
    if not c0 > 0:
        return row | nan_fit | fit
    # eta_bulk = 1 / c0, b = c1 / (2 c0), errors by the delta method with the covariance
    grad = np.array([-c1 / (2.0 * c0**2), 1.0 / (2.0 * c0)])
    cov = np.array([[line.intercept_err**2, line.covariance], [line.covariance, line.slope_err**2]])
    return (
        row
        | fit
        | {
            "relative_viscosity_bulk_fit": 1.0 / c0,
            "relative_viscosity_bulk_fit_err": line.intercept_err / c0**2,
            "slip_length_fit_diameters": c1 / (2.0 * c0),
            "slip_length_fit_err_diameters": math.sqrt(float(grad @ cov @ grad)),
            "form_p_value": line.lack_of_fit_p,
        }
    )


def with_periodic(row: dict[str, object], periodic: pd.DataFrame) -> dict[str, object]:
    """``row`` with the periodic bulk at its state, phi and rate (NaN where the table has none)."""
    match = periodic[
        (periodic["state"] == row["state"])
        & np.isclose(periodic["phi"].astype(float), float(row["phi"]), rtol=0, atol=5e-5)
        & np.isclose(periodic["shear_rate_1_per_s"].astype(float), float(row["shear_rate_1_per_s"]))
    ]
    keys = ["periodic_relative_viscosity", "periodic_relative_viscosity_err"]
    keys += ["bulk_fit_over_periodic", "bulk_fit_over_periodic_err", "bulk_fit_periodic_sigmas"]
    keys += ["core_over_periodic", "core_over_periodic_err"]
    if len(match) != 1:
        return row | dict.fromkeys(keys, math.nan)
    eta_p = float(match["relative_viscosity"].iloc[0])
    eta_p_err = float(match["relative_viscosity_err"].iloc[0])
    fit, fit_err = (
        float(row["relative_viscosity_bulk_fit"]),
        float(row["relative_viscosity_bulk_fit_err"]),
    )
    core = float(row["largest_gap_core_relative_viscosity"])
    core_err = float(row["largest_gap_core_relative_viscosity_err"])
    return row | {
        "periodic_relative_viscosity": eta_p,
        "periodic_relative_viscosity_err": eta_p_err,
        "bulk_fit_over_periodic": fit / eta_p,
        "bulk_fit_over_periodic_err": ratio_error(fit, fit_err, eta_p, eta_p_err),
        "bulk_fit_periodic_sigmas": abs(fit - eta_p) / math.hypot(fit_err, eta_p_err),
        "core_over_periodic": core / eta_p,
        "core_over_periodic_err": ratio_error(core, core_err, eta_p, eta_p_err),
    }


def wall_correction(gap_series: pd.DataFrame, periodic: pd.DataFrame) -> pd.DataFrame:
    """One row per rate of the gap series (:data:`CORRECTION_COLUMNS`): the fitted bulk viscosity
    and slip length, the form's chi^2, and both against the periodic bulk ``periodic`` (the
    periodic stage's ``viscosity.csv``)."""
    rows = [
        with_periodic(fit_rate(group), periodic)
        for _, group in gap_series.groupby("shear_rate_1_per_s", sort=True)
    ]
    return pd.DataFrame(rows, columns=CORRECTION_COLUMNS)
