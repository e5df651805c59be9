"""The oscillatory viscosities against the steady one at the oscillation's peak rate.

The Cox-Merz rule (Cox & Merz, J. Polym. Sci. 28, 619, 1958) equates the magnitude of the
complex viscosity |eta*|(omega) with the steady viscosity eta(gd) at gd = omega; its form for
suspensions with a yield stress (the Rutgers-Delaware rule, Doraiswamy et al., J. Rheol. 35,
647, 1991), meant for amplitudes beyond yield, takes the steady rate equal to the peak rate
gamma0 omega of the oscillation. This table makes the second comparison (the first needs steady
rates near omega, 600-60000 1/s over the plate's band); both rules are empirical, so the table
reports how far the suspension is from it and imposes nothing.

Per oscillatory row (state, phi, frequency, amplitude): |eta*| = |G*| / omega, eta' = G''/omega,
and eta(gd) at gd = gamma0 omega interpolated linearly in (ln gd, ln eta) between the two
nearest steady points of the same state and phi (stationary rate-controlled rows, and
stress-controlled rows that held their stress and are stationary, at their measured rate; points
at one rate averaged); no value outside the steady points' range. The bracketing rates and both
cells' particle numbers are in the table: an interpolation across the thickening onset over a
wide bracket is only as good as the bracket is narrow, and the two cells may differ in size.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

#: columns of ``oscillatory_cox_merz.csv``, one row per oscillatory row
COX_MERZ_COLUMNS = [
    "state",
    "phi",
    "frequency_hz",
    "strain_amplitude",
    "n_particles",
    "peak_rate_1_per_s",
    "complex_viscosity_pa_s",
    "complex_viscosity_err_pa_s",
    "dynamic_viscosity_pa_s",
    "dynamic_viscosity_err_pa_s",
    "steady_viscosity_pa_s",
    "steady_viscosity_err_pa_s",
    "steady_rate_low_1_per_s",
    "steady_rate_high_1_per_s",
    "steady_n_particles",
    "complex_over_steady",
    "complex_over_steady_err",
    "dynamic_over_steady",
    "dynamic_over_steady_err",
    "stationary",
]

_POINT_COLUMNS = ["state", "phi", "shear_rate_1_per_s", "viscosity_pa_s", "viscosity_err_pa_s"]


def steady_points(rate_table: pd.DataFrame, stress_table: pd.DataFrame | None) -> pd.DataFrame:
    """(state, phi, rate, viscosity, error, particle number) of the steady rows that are
    stationary (stress rows: and held their stress), one per (state, phi, rate): rows at one
    rate averaged, their errors too (a NaN error stays NaN)."""
    parts = [rate_table[rate_table["stationary"].astype(bool)]]
    if stress_table is not None and len(stress_table):
        held = stress_table["stress_held"].astype(bool) & stress_table["stationary"].astype(bool)
        parts.append(stress_table[held])
    cols = _POINT_COLUMNS + ["n_particles"]
    points = pd.concat([p.reindex(columns=cols) for p in parts], ignore_index=True)
    points = points[(points["shear_rate_1_per_s"] > 0) & (points["viscosity_pa_s"] > 0)]
    points = points.assign(phi=points["phi"].round(4))
    return points.groupby(["state", "phi", "shear_rate_1_per_s"], as_index=False).agg(
        viscosity_pa_s=("viscosity_pa_s", "mean"),
        viscosity_err_pa_s=("viscosity_err_pa_s", lambda e: e.mean(skipna=False)),
        n_particles=("n_particles", "max"),
    )


def interpolate_log(
    rates: np.ndarray, values: np.ndarray, errors: np.ndarray, rate: float
) -> tuple[float, float, float, float]:
    """(value, error, lower rate, upper rate) at ``rate`` on the (ln rate, ln value) line
    between the two bracketing points of the sorted, distinct ``rates``. The relative error is
    the points' relative errors weighted as the values are, i.e. taken fully correlated (an
    upper bound of the independent case's). NaN outside the range."""
    if rates.size == 0 or not rates[0] <= rate <= rates[-1]:
        return math.nan, math.nan, math.nan, math.nan
    if rates.size == 1:
        return float(values[0]), float(errors[0]), float(rates[0]), float(rates[0])
    hi = int(np.clip(np.searchsorted(rates, rate), 1, rates.size - 1))
    lo = hi - 1
    w = math.log(rate / rates[lo]) / math.log(rates[hi] / rates[lo])
    value = math.exp((1 - w) * math.log(values[lo]) + w * math.log(values[hi]))
    rel = sum(c * errors[k] / values[k] for c, k in ((1 - w, lo), (w, hi)) if c > 0)
    return value, value * rel, float(rates[lo]), float(rates[hi])


def _ratio(value: float, err: float, steady: float, steady_err: float) -> tuple[float, float]:
    """value / steady and its error (relative errors in quadrature); NaN without a steady value."""
    if not steady > 0:
        return math.nan, math.nan
    q = value / steady
    return q, math.hypot(err / steady, q * steady_err / steady)


def cox_merz_table(
    oscillatory: pd.DataFrame, rate_table: pd.DataFrame, stress_table: pd.DataFrame | None = None
) -> pd.DataFrame:
    """One row per oscillatory row: its viscosities, the steady one at its peak rate and their
    ratios (columns :data:`COX_MERZ_COLUMNS`)."""
    points = steady_points(rate_table, stress_table)
    rows = []
    for r in oscillatory.to_dict("records"):
        omega = 2.0 * math.pi * r["frequency_hz"]
        g1, g2 = r["storage_modulus_pa"], r["loss_modulus_pa"]
        g_abs = math.hypot(g1, g2)
        g_abs_err = math.hypot(g1 * r["storage_modulus_err_pa"], g2 * r["loss_modulus_err_pa"])
        g_abs_err = g_abs_err / g_abs if g_abs > 0 else math.nan
        same = points[(points["state"] == r["state"]) & np.isclose(points["phi"], r["phi"])]
        same = same.sort_values("shear_rate_1_per_s")
        steady, steady_err, low, high = interpolate_log(
            same["shear_rate_1_per_s"].to_numpy(float),
            same["viscosity_pa_s"].to_numpy(float),
            same["viscosity_err_pa_s"].to_numpy(float),
            float(r["peak_rate_1_per_s"]),
        )
        bracket = same[same["shear_rate_1_per_s"].isin([low, high])]
        complex_eta, complex_err = g_abs / omega, g_abs_err / omega
        eta1, eta1_err = r["dynamic_viscosity_pa_s"], r["dynamic_viscosity_err_pa_s"]
        q_complex, q_complex_err = _ratio(complex_eta, complex_err, steady, steady_err)
        q_dynamic, q_dynamic_err = _ratio(eta1, eta1_err, steady, steady_err)
        rows.append(
            {
                **{k: r[k] for k in ("state", "phi", "frequency_hz", "strain_amplitude")},
                "n_particles": r.get("n_particles", math.nan),
                "peak_rate_1_per_s": r["peak_rate_1_per_s"],
                "complex_viscosity_pa_s": complex_eta,
                "complex_viscosity_err_pa_s": complex_err,
                "dynamic_viscosity_pa_s": eta1,
                "dynamic_viscosity_err_pa_s": eta1_err,
                "steady_viscosity_pa_s": steady,
                "steady_viscosity_err_pa_s": steady_err,
                "steady_rate_low_1_per_s": low,
                "steady_rate_high_1_per_s": high,
                "steady_n_particles": bracket["n_particles"].max() if len(bracket) else math.nan,
                "complex_over_steady": q_complex,
                "complex_over_steady_err": q_complex_err,
                "dynamic_over_steady": q_dynamic,
                "dynamic_over_steady_err": q_dynamic_err,
                "stationary": bool(r["stationary"]),
            }
        )
    return pd.DataFrame(rows, columns=COX_MERZ_COLUMNS)
