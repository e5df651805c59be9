"""The seed averages of the periodic stage's tables: one row per (state, phi, rate or imposed
stress) over the seeds (``results/micro/periodic/viscosity.csv``, ``flow_curve_stress.csv``).

Each error column is :func:`combined_error` (a standard error); the seeds' consistency with
their within-run errors is tested per point (:func:`seed_consistency`), and a stated interval
is ``coverage_factor_95`` standard errors wide on either side (Student's t on k - 1 degrees
of freedom for k seeds: the seed scatter of few seeds is itself uncertain; on the run's own
degrees of freedom for one seed)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd
from scipy import stats

from stf.analysis import t_quantile
from stf.run.rows import ROW_COLUMNS

#: the seeds of a point are inconsistent with their within-run errors below this p-value
SEED_CONSISTENCY_P = 0.05
#: coverage of the intervals the tables state (``coverage_factor_95``)
INTERVAL_COVERAGE = 0.95
#: columns of the seed-consistency test and the stated interval (:func:`seed_consistency`)
CONSISTENCY_COLUMNS = [
    "seed_chi2",
    "seed_chi2_p",
    "seed_consistent",
    "relative_viscosity_err_inflation",
    "coverage_factor_95",
    "relative_viscosity_ci95",
]

#: columns of the seed-averaged tables (seed -> seeds, n_seeds); flow_curve_stress.csv keeps
#: imposed_shear_stress_pa, viscosity.csv (rate control) drops it; a run's degrees of freedom
#: become coverage_factor_95
PER_RUN_COLUMNS = ("seed", "imposed_shear_stress_pa", "relative_viscosity_err_dof")
TABLE_COLUMNS = (
    [c for c in ROW_COLUMNS if c not in PER_RUN_COLUMNS]
    + [
        "seeds",
        "n_seeds",
        "steady_strain",
    ]
    + CONSISTENCY_COLUMNS
)


#: value column -> its standard-error column (the pairs the seed average combines)
ERROR_OF = {
    "shear_rate_1_per_s": "shear_rate_err_1_per_s",
    "shear_stress_pa": "shear_stress_err_pa",
    "viscosity_pa_s": "viscosity_err_pa_s",
    "relative_viscosity": "relative_viscosity_err",
    "reduced_stress": "reduced_stress_err",
    "contact_number": "contact_number_err",
    "torque_n_m": "torque_err_n_m",
    "shear_stress_xy_pa": "shear_stress_xy_err_pa",
    "shear_stress_yx_pa": "shear_stress_yx_err_pa",
    "spin_ratio": "spin_ratio_err",
}


def combined_error(means: np.ndarray, errors: np.ndarray) -> float:
    """Standard error of the mean of k runs (seeds) with blocking errors ``errors``.

    The larger of the seed-to-seed estimate std(means, ddof=1)/sqrt(k) (which contains each
    run's own noise) and the propagated within-run estimate sqrt(sum errors^2)/k: with few
    seeds the scatter of the means is itself uncertain, and it must not come out below what
    each run's blocking error already says. One run: its blocking error.
    """
    k = means.size
    within = within_error(errors)
    if k < 2:
        return within
    return max(float(np.std(means, ddof=1)) / math.sqrt(k), within)


def within_error(errors: np.ndarray) -> float:
    """Standard error of the mean of k runs from their own errors: sqrt(sum errors^2) / k."""
    return float(np.sqrt(np.sum(np.square(errors)))) / errors.size


def coverage_factor(k: int, run_dof: float, coverage: float = INTERVAL_COVERAGE) -> float:
    """Half-width of the ``coverage`` interval of a k-seed mean in standard errors: Student's t
    on k - 1 degrees of freedom (k = 3: 4.30 at 95 %); one run: on its own error's degrees of
    freedom ``run_dof`` (:attr:`stf.analysis.SteadyStats.stderr_dof`; NaN: the normal
    quantile)."""
    if k > 1:
        return t_quantile(coverage, k - 1)
    return t_quantile(coverage, run_dof if math.isfinite(run_dof) and run_dof > 0 else math.inf)


def seed_consistency(
    means: np.ndarray, errors: np.ndarray, run_dof: float = math.nan
) -> dict[str, Any]:
    """Are k seeds' means consistent with their within-run errors s_i? chi^2 =
    sum (x_i - x_w)^2 / s_i^2 about the weighted mean x_w (weights 1/s_i^2), its p-value on
    k - 1 degrees of freedom, consistent if p >= :data:`SEED_CONSISTENCY_P` (one run, or an
    error of 0: NaN and consistent). ``relative_viscosity_err_inflation`` is
    :func:`combined_error` / :func:`within_error`: how much the seeds' scatter widens the
    error beyond the runs' own (1: not at all); ``coverage_factor_95`` is :func:`coverage_factor`
    (``run_dof``: the one run's degrees of freedom)."""
    k = means.size
    chi2, p = math.nan, math.nan
    if k > 1 and np.all(errors > 0):
        weights = 1.0 / np.square(errors)
        centre = float(np.sum(weights * means) / np.sum(weights))
        chi2 = float(np.sum(weights * np.square(means - centre)))
        p = float(stats.chi2.sf(chi2, k - 1))
    within = within_error(errors)
    return {
        "seed_chi2": chi2,
        "seed_chi2_p": p,
        "seed_consistent": bool(not p < SEED_CONSISTENCY_P),
        "relative_viscosity_err_inflation": combined_error(means, errors) / within
        if within > 0
        else 1.0,
        "coverage_factor_95": coverage_factor(k, run_dof),
    }


def average_group(
    group: pd.DataFrame, columns: list[str], error_of: dict[str, str]
) -> dict[str, Any]:
    """The seed average of one point's runs ``group``: the value columns of ``columns`` (the
    mean; ``stationary`` and booleans only if every run is; ``max_overlap`` the largest; text
    the first run's), :func:`combined_error` for the error columns of ``error_of``, and
    ``seeds`` and ``n_seeds``."""
    row: dict[str, Any] = {}
    for col in columns:
        if col in error_of.values():
            continue
        values = group[col]
        if values.dtype == bool or col == "stationary":
            row[col] = bool(values.all())
        elif col == "max_overlap":
            row[col] = float(values.max())
        elif pd.api.types.is_numeric_dtype(values):
            mean = float(values.mean())
            row[col] = int(round(mean)) if pd.api.types.is_integer_dtype(values) else mean
        else:
            row[col] = values.iloc[0]
    for col, err in error_of.items():
        row[err] = combined_error(group[col].to_numpy(float), group[err].to_numpy(float))
    row["seeds"] = ";".join(str(s) for s in sorted(group["seed"]))
    row["n_seeds"] = len(group)
    return row


def seed_average(runs_table: pd.DataFrame, control: str) -> pd.DataFrame:
    """One row per (state, phi, rate or imposed stress) of the runs of one ``control`` mode,
    averaged over seeds (:func:`combined_error` for the columns of :data:`ERROR_OF`; the mean
    otherwise; ``stationary`` only if every run is; ``max_overlap`` the largest), with the
    seeds' consistency (:func:`seed_consistency`, on the relative viscosity) and the half-width
    ``relative_viscosity_ci95`` of its 95 % interval (``coverage_factor_95`` standard errors)."""
    rows = runs_table[runs_table["control"] == control]
    point = "shear_rate_1_per_s" if control == "rate" else "imposed_shear_stress_pa"
    columns = TABLE_COLUMNS + (["imposed_shear_stress_pa"] if control == "stress" else [])
    out = []
    keys = [rows["state"], rows["phi"].round(4), rows[point]]
    for _, group in rows.groupby(keys, sort=True):
        own = {"seeds", "n_seeds", "steady_strain", *CONSISTENCY_COLUMNS}
        row = average_group(group, [c for c in columns if c not in own], ERROR_OF)
        row["steady_strain"] = float((group["strain_end"] - group["strain_start"]).mean())
        row |= seed_consistency(
            group["relative_viscosity"].to_numpy(float),
            group["relative_viscosity_err"].to_numpy(float),
            float(group["relative_viscosity_err_dof"].iloc[0]),
        )
        row["relative_viscosity_ci95"] = row["coverage_factor_95"] * row["relative_viscosity_err"]
        out.append(row)
    return pd.DataFrame(out, columns=columns)


#: value column -> its error column in results/micro/periodic/oscillatory.csv
OSCILLATORY_ERROR_OF = {
    "storage_modulus_pa": "storage_modulus_err_pa",
    "loss_modulus_pa": "loss_modulus_err_pa",
    "dynamic_viscosity_pa_s": "dynamic_viscosity_err_pa_s",
    "i3_over_i1": "i3_over_i1_err",
}


def oscillatory_seed_average(runs_table: pd.DataFrame) -> pd.DataFrame:
    """One row per (state, phi, frequency, strain amplitude) of the oscillatory runs over the
    seeds: :func:`combined_error` for :data:`OSCILLATORY_ERROR_OF`, ``stationary`` only if every
    run is, ``max_overlap`` the largest, the mean otherwise; ``seeds`` and ``n_seeds``."""
    keys = [runs_table["state"], runs_table["phi"].round(4)]
    keys += [runs_table["frequency_hz"], runs_table["strain_amplitude"]]
    averaged = [c for c in runs_table.columns if c != "seed"]
    out = [
        average_group(group, averaged, OSCILLATORY_ERROR_OF)
        for _, group in runs_table.groupby(keys, sort=True)
    ]
    columns = [c for c in runs_table.columns if c != "seed"] + ["seeds", "n_seeds"]
    return pd.DataFrame(out, columns=columns)
