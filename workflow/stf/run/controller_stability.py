"""Can the stress loop hold the flow curve between two rate-controlled points?

The loop moves ln gd by -(sigma - tau) / (tau gamma_c) per unit strain; the contact network
relaxes towards its steady state over a strain gamma_r. Linearised about a steady point whose
steady viscosity has the slope s = d ln eta / d ln sigma, the point is stable under stress
control if s <= 1 or gamma_r > gamma_c (s - 1) (docs/periodic-cell.md, "Can the loop hold an
S-shaped branch?"). Under rate control s = 1 - d ln gd / d ln sigma, so s > 1 exactly where
the stress falls as the rate rises.

Measured here from the rate-controlled runs:

- s on each interval between neighbouring seed-averaged rates (the rate is imposed, so only
  the stresses' errors enter);
- gamma_r from each run's stress series over its steady window: for an exponential
  autocorrelation exp(-strain / gamma_r) sampled every d gamma, the integrated autocorrelation
  time (in samples) is tau_int = 2 gamma_r / d gamma (Sokal, in Monte Carlo Methods in
  Statistical Mechanics, 1997), so gamma_r = tau_int d gamma / 2, averaged over the seeds.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from stf import analysis

#: columns of ``controller_stability.csv``, one row per interval between neighbouring rates
STABILITY_COLUMNS = [
    "state",
    "phi",
    "shear_rate_low_1_per_s",
    "shear_rate_high_1_per_s",
    "shear_stress_low_pa",
    "shear_stress_high_pa",
    "stress_slope",
    "viscosity_slope_s",
    "viscosity_slope_s_err",
    "stress_falls",
    "relaxation_strain",
    "relaxation_strain_err",
    "controller_strain",
    "critical_relaxation_strain",
    "loop_holds",
]


def relaxation_strain(strain: np.ndarray, stress: np.ndarray, start_strain: float) -> float:
    """gamma_r of one rate-controlled run: tau_int d gamma / 2 of its stress over the steady
    window (the samples from ``start_strain`` on)."""
    window = strain >= start_strain - 1e-12
    x, s = stress[window], strain[window]
    if x.size < 4:
        raise ValueError(
            f"steady window from strain {start_strain:g} holds {x.size} samples (need 4)"
        )
    return 0.5 * analysis.integrated_autocorrelation_time(x) * float(np.diff(s).mean())


def seed_relaxation(runs: Sequence[Mapping[str, float]]) -> pd.DataFrame:
    """Seed mean and standard error (NaN for one seed) of gamma_r per (state, phi, rate) from
    rows with ``state``, ``phi``, ``shear_rate_1_per_s`` and ``relaxation_strain``."""
    table = _rounded(pd.DataFrame(list(runs)))
    keys = ["state", "phi", "shear_rate_1_per_s"]
    grouped = table.groupby(keys)["relaxation_strain"]
    out = grouped.agg(["mean", "std", "count"]).reset_index()
    err = out["std"] / np.sqrt(out["count"])  # NaN for one seed: no error from one run
    return out[keys].assign(relaxation_strain=out["mean"], relaxation_strain_err=err)


def stability_table(
    rates: pd.DataFrame, relaxation: pd.DataFrame, controller_strain: float
) -> pd.DataFrame:
    """One row per interval between neighbouring rates of each (state, phi) of the seed-averaged
    rate-controlled table ``rates``: the slopes, gamma_r (the mean of the two ends) and whether
    the loop holds a steady point there. ``stress_falls``: the stress decreases with the rate
    by more than twice its error (the S-shaped part, s > 1 beyond error)."""
    keys = ["state", "phi", "shear_rate_1_per_s"]
    merged = _rounded(rates).merge(_rounded(relaxation), on=keys, how="left")
    rows: list[dict[str, object]] = []
    for (state, phi), group in merged.groupby(["state", "phi"], sort=True):
        group = group.sort_values("shear_rate_1_per_s")
        for lo, hi in zip(group.itertuples(), group.iloc[1:].itertuples(), strict=False):
            rows.append(_interval(state, phi, lo, hi, controller_strain))
    return pd.DataFrame(rows, columns=STABILITY_COLUMNS)


def _rounded(table: pd.DataFrame) -> pd.DataFrame:
    """``table`` with phi and the rate to 8 significant digits, the join keys (the tables hold
    8 digits, a run's row the packing's phi in full, 0.5700000000000002, and two seeds' packings
    may differ in the last bits)."""

    def sig8(x: float) -> float:
        return float(f"{x:.8g}")

    return table.assign(
        phi=table["phi"].map(sig8), shear_rate_1_per_s=table["shear_rate_1_per_s"].map(sig8)
    )


def _interval(state: str, phi: float, lo, hi, controller_strain: float) -> dict[str, object]:
    d_ln_gd = math.log(hi.shear_rate_1_per_s / lo.shear_rate_1_per_s)
    d_ln_sigma = math.log(hi.shear_stress_pa / lo.shear_stress_pa)
    d_ln_sigma_err = math.hypot(
        lo.shear_stress_err_pa / lo.shear_stress_pa, hi.shear_stress_err_pa / hi.shear_stress_pa
    )
    # s = 1 - d ln gd / d ln sigma at imposed rates; ds = d ln gd / (d ln sigma)^2 d(d ln sigma)
    s = 1.0 - d_ln_gd / d_ln_sigma if d_ln_sigma != 0.0 else math.inf
    s_err = d_ln_gd / d_ln_sigma**2 * d_ln_sigma_err if d_ln_sigma != 0.0 else math.inf
    gamma_r = 0.5 * (lo.relaxation_strain + hi.relaxation_strain)
    gamma_r_err = 0.5 * math.hypot(lo.relaxation_strain_err, hi.relaxation_strain_err)
    critical = controller_strain * (s - 1.0) if s > 1.0 else 0.0
    return {
        "state": state,
        "phi": phi,
        "shear_rate_low_1_per_s": lo.shear_rate_1_per_s,
        "shear_rate_high_1_per_s": hi.shear_rate_1_per_s,
        "shear_stress_low_pa": lo.shear_stress_pa,
        "shear_stress_high_pa": hi.shear_stress_pa,
        "stress_slope": d_ln_sigma / d_ln_gd,
        "viscosity_slope_s": s,
        "viscosity_slope_s_err": s_err,
        "stress_falls": bool(d_ln_sigma < -2.0 * d_ln_sigma_err),
        "relaxation_strain": gamma_r,
        "relaxation_strain_err": gamma_r_err,
        "controller_strain": controller_strain,
        "critical_relaxation_strain": critical,
        "loop_holds": bool(s <= 1.0 or gamma_r > critical),
    }
