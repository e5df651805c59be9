"""The convergence matrix of the periodic cell: one factor at a time around the production state
(docs/convergence.md). The runs' rows -> :func:`convergence_table` (one row per run); each
factor's series of states -> a straight line in that factor's variable (:data:`FACTORS`,
:func:`fit_line`), checked against its points by a lack-of-fit test, extrapolated to the
factor's limit; :func:`extrapolate` -> one row per (phi, control, rate or stress) with the
extrapolated viscosity and the production point's systematic error per factor.

The forms, to first order in the small parameter of each factor:

* Stokes number: the particle-inertia stress adds to the viscous one in proportion to St at a
  fixed solid fraction (Trulsson, Andreotti & Claudin, Phys. Rev. Lett. 109, 118305 (2012));
  eta_r linear in St, limit St = 0 (the overdamped reference of Mari et al., J. Rheol. 58, 1693
  (2014));
* stiffness: the overlap of a contact carrying a force F is delta ~ F / k, and the soft-sphere
  stress approaches the rigid one to first order in delta / a (Mari et al. 2014 keep delta / a
  at a few per cent for that reason); eta_r linear in 1/k, limit 1/k = 0;
* size: a periodic cell with short-ranged forces has O(1/N) corrections to intensive averages
  (Lebowitz & Percus, Phys. Rev. 124, 1673 (1961)); eta_r linear in 1/N, limit N = infinity;
* strain: a start-up transient that relaxes within the window biases the window mean by its
  integral over the window length, O(1/T); eta_r linear in 1/(steady strain), limit an infinite
  window.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats

#: factor -> the variable its form is linear in (computed by :func:`factor_variable`; limit 0)
FACTORS: dict[str, str] = {
    "stokes": "St",
    "stiffness": "1/k",
    "size": "1/N",
    "strain": "1/strain_steady",
}

#: columns of results/micro/periodic/convergence.csv (one row per run)
TABLE_COLUMNS = [
    "state",
    "phi",
    "control",
    "shear_rate_1_per_s",
    "imposed_shear_stress_pa",
    "n_particles",
    "stokes_number",
    "contact_stiffness_reduced",
    "overlap_max_over_a",
    "strain_steady",
    "relative_viscosity",
    "relative_viscosity_err",
    "seed",
    "stationary",
]

#: the value of the form check of a factor: the line fits its points; it does not (lack-of-fit
#: p-value below the level); it cannot be checked (two states: a line through two points);
#: fewer than two states have runs at the point; the config has no series for the factor
FORM_VALUES = ("ok", "misfit", "unchecked", "missing", "not_run")


def convergence_table(runs: pd.DataFrame, states: Sequence[str]) -> pd.DataFrame:
    """One row per run of ``states`` (:data:`TABLE_COLUMNS`) from the runs table
    (stf.run.rows.ROW_COLUMNS): the largest overlap over a, the steady window's strain."""
    rows = runs[runs["state"].isin(list(states))]
    out = pd.DataFrame(
        {
            **{c: rows[c] for c in TABLE_COLUMNS if c in rows.columns},
            "overlap_max_over_a": rows["max_overlap"],
            "strain_steady": rows["strain_end"] - rows["strain_start"],
        }
    )[TABLE_COLUMNS]
    order = ["control", "phi", "shear_rate_1_per_s", "imposed_shear_stress_pa", "state", "seed"]
    return out.sort_values(order).reset_index(drop=True)


def factor_variable(table: pd.DataFrame, factor: str) -> np.ndarray:
    """The variable the factor's form is linear in (:data:`FACTORS`), per row of the
    convergence table; the limit is 0 in every case."""
    if factor == "stokes":
        return table["stokes_number"].to_numpy(float)
    if factor == "stiffness":
        return 1.0 / table["contact_stiffness_reduced"].to_numpy(float)
    if factor == "size":
        return 1.0 / table["n_particles"].to_numpy(float)
    if factor == "strain":
        return 1.0 / table["strain_steady"].to_numpy(float)
    raise ValueError(f"unknown convergence factor {factor!r}: one of {', '.join(FACTORS)}")


@dataclass(frozen=True)
class LineFit:
    """A weighted straight line y = intercept + slope x through a factor's runs.

    Errors: the weighted least-squares standard errors scaled by the Birge ratio
    sqrt(chi^2 / dof) when it exceeds 1 (the seeds scatter beyond their blocking errors).
    ``lack_of_fit_p``: p-value of the line against the state means (NaN: not checkable).
    """

    intercept: float
    slope: float
    intercept_err: float
    slope_err: float
    covariance: float  #: of intercept and slope (scaled like the errors)
    chi2: float
    dof: int
    groups: int  #: distinct states (x values) of the series
    lack_of_fit_p: float

    def at(self, x: float) -> float:
        """The line at ``x``."""
        return self.intercept + self.slope * x

    def form(self, level: float) -> str:
        """One of :data:`FORM_VALUES` (all but not_run) for the misfit ``level``."""
        if self.groups < 2:
            return "missing"
        if math.isnan(self.lack_of_fit_p):
            return "unchecked"
        return "misfit" if self.lack_of_fit_p < level else "ok"


NAN = float("nan")
MISSING_FIT = LineFit(NAN, NAN, NAN, NAN, NAN, NAN, 0, 0, NAN)


def fit_line(
    x: Sequence[float], y: Sequence[float], err: Sequence[float], groups: Sequence[object]
) -> LineFit:
    """Weighted least squares of ``y`` (errors ``err``) on ``x``; ``groups`` names the state of
    each point (its seeds are replicates). Fewer than two groups: :data:`MISSING_FIT` (NaN).

    Lack of fit (the regression F test with replicates, Draper & Smith, Applied Regression
    Analysis, 3rd ed., section 2.1): chi^2 of the line = pure error (the runs about their
    state's weighted mean, n - m dof) + lack of fit (m - 2 dof, m states); F = (lack of fit /
    (m - 2)) / (pure error / (n - m)). The ratio does not depend on a common scale of the
    errors, so blocking errors that underestimate the seed scatter do not flag a good form.
    Without replicates (n = m) the lack of fit is tested as chi^2 with m - 2 dof against the
    stated errors; with m = 2 the line passes through the two state means: NaN (unchecked).
    """
    xs, ys, es = (np.asarray(v, dtype=float) for v in (x, y, err))
    names = np.asarray([str(g) for g in groups])
    keep = np.isfinite(xs) & np.isfinite(ys) & np.isfinite(es) & (es > 0)
    xs, ys, es, names = xs[keep], ys[keep], es[keep], names[keep]
    m = len(set(names.tolist()))
    if m < 2 or np.ptp(xs) == 0:
        return MISSING_FIT
    w = 1.0 / es**2
    design = np.column_stack([np.ones_like(xs), xs])
    normal = design.T @ (w[:, None] * design)
    cov = np.linalg.inv(normal)
    intercept, slope = cov @ (design.T @ (w * ys))
    chi2 = float(np.sum(w * (ys - intercept - slope * xs) ** 2))
    n = len(ys)
    dof = n - 2
    scale = max(1.0, chi2 / dof) if dof > 0 else 1.0
    pure = 0.0
    for name in set(names.tolist()):
        g = names == name
        mean = np.sum(w[g] * ys[g]) / np.sum(w[g])
        pure += float(np.sum(w[g] * (ys[g] - mean) ** 2))
    lof, dof_lof, dof_pure = max(chi2 - pure, 0.0), m - 2, n - m
    if dof_lof > 0 and dof_pure > 0 and pure > 0:
        p = float(stats.f.sf((lof / dof_lof) / (pure / dof_pure), dof_lof, dof_pure))
    elif dof_lof > 0:
        p = float(stats.chi2.sf(lof, dof_lof))
    else:
        p = NAN
    return LineFit(
        intercept=float(intercept),
        slope=float(slope),
        intercept_err=math.sqrt(cov[0, 0] * scale),
        slope_err=math.sqrt(cov[1, 1] * scale),
        covariance=float(cov[0, 1] * scale),
        chi2=chi2,
        dof=dof,
        groups=m,
        lack_of_fit_p=p,
    )


def weighted_mean(y: Sequence[float], err: Sequence[float]) -> tuple[float, float]:
    """Weighted mean of ``y`` and its error, scaled by the Birge ratio when it exceeds 1 (the
    line fit with zero slope); NaN if there is no point."""
    ys, es = np.asarray(y, dtype=float), np.asarray(err, dtype=float)
    if ys.size == 0:
        return NAN, NAN
    w = 1.0 / es**2
    mean = float(np.sum(w * ys) / np.sum(w))
    chi2 = float(np.sum(w * (ys - mean) ** 2))
    scale = max(1.0, chi2 / (ys.size - 1)) if ys.size > 1 else 1.0
    return mean, math.sqrt(scale / float(np.sum(w)))


#: the point columns of the extrapolated table (the rate of a rate-controlled point, the
#: imposed stress of a stress-controlled one; the other NaN)
POINT_COLUMNS = ["phi", "control", "shear_rate_1_per_s", "imposed_shear_stress_pa"]


def extrapolated_columns() -> list[str]:
    """Columns of results/micro/periodic/extrapolated.csv."""
    per_factor = [f"{kind}_{f}" for f in FACTORS for kind in ("form", "lack_of_fit_p", "limit")]
    return [
        *POINT_COLUMNS,
        "relative_viscosity_production",
        "relative_viscosity_production_err",
        "relative_viscosity_extrapolated",
        "relative_viscosity_stat_err",
        "relative_viscosity_sys_err",
        *(f"sys_err_{f}" for f in FACTORS),
        *per_factor,
    ]


def point_key(table: pd.DataFrame) -> pd.Series:
    """The rate (rate control) or imposed stress (stress control) of each row."""
    stress = table["control"] == "stress"
    return table["imposed_shear_stress_pa"].where(stress, table["shear_rate_1_per_s"])


def series_fit(rows: pd.DataFrame, factor: str, states: Sequence[str]) -> tuple[LineFit, float]:
    """The line of ``factor`` through the runs of its ``states`` (``rows``: one point's
    convergence rows) and the factor's production variable: the mean of its first state's."""
    own = rows[rows["state"].isin(list(states))]
    x = factor_variable(own, factor)
    fit = fit_line(x, own["relative_viscosity"], own["relative_viscosity_err"], own["state"])
    first = own["state"] == states[0]
    x_production = float(np.mean(x[first.to_numpy()])) if first.any() else NAN
    return fit, x_production


def extrapolate(
    table: pd.DataFrame,
    factors: Mapping[str, Sequence[str]],
    production_state: str,
    misfit_level: float = 0.05,
) -> pd.DataFrame:
    """Per (phi to 4 decimals, control, rate or stress) of the production state's runs
    (:func:`extrapolated_columns`):

    * each factor's line (:func:`series_fit`) is moved from its production variable x_p (its
      first state's) to the limit 0: shift_f = -slope_f x_p; ``sys_err_<f>`` = |shift_f|, the
      production point's systematic error along that factor (``limit_<f>``: the line's
      intercept, the factor's own limit with the others at their series' settings);
    * ``relative_viscosity_extrapolated`` = the production point's seed mean
      (:func:`weighted_mean`) + the sum of the shifts (the factors act additively to first
      order, the premise of a one-factor-at-a-time design); ``relative_viscosity_stat_err``:
      the mean's error and each shift's (x_p slope_err) in quadrature, the correlation
      through the shared production runs neglected;
    * ``relative_viscosity_sys_err``: the sys_err_<f> in quadrature (independent factors);
    * a factor without two states at the point gives NaN for its shift, the extrapolated
      value and the sum (form ``missing``), a factor the config does not vary ``not_run``
      (left out of the sums); a misfitting form is kept and flagged ``misfit``.
    """
    table = table.assign(phi=table["phi"].round(4))  # the packings' measured phi, per seed and N
    prod = table[table["state"] == production_state]
    keys = prod.assign(point=point_key(prod))[["phi", "control", "point"]].drop_duplicates()
    out = []
    for phi, control, point in keys.itertuples(index=False):
        at = table[(table["phi"] == phi) & (table["control"] == control)]
        at = at[np.isclose(point_key(at), point, rtol=1e-9)]
        base = at[at["state"] == production_state]
        eta, eta_err = weighted_mean(base["relative_viscosity"], base["relative_viscosity_err"])
        row: dict[str, object] = {
            "phi": phi,
            "control": control,
            "shear_rate_1_per_s": point if control == "rate" else NAN,
            "imposed_shear_stress_pa": point if control == "stress" else NAN,
            "relative_viscosity_production": eta,
            "relative_viscosity_production_err": eta_err,
        }
        shifts, variances, sys = [], [eta_err**2], []
        for factor in FACTORS:
            states = list(factors.get(factor) or [])
            if not states:
                row |= {f"sys_err_{factor}": NAN, f"form_{factor}": "not_run"}
                row |= {f"lack_of_fit_p_{factor}": NAN, f"limit_{factor}": NAN}
                continue
            fit, x_p = series_fit(at, factor, states)
            shift = -fit.slope * x_p
            shifts.append(shift)
            variances.append((x_p * fit.slope_err) ** 2)
            sys.append(shift**2)
            row |= {
                f"sys_err_{factor}": abs(shift),
                f"form_{factor}": fit.form(misfit_level),
                f"lack_of_fit_p_{factor}": fit.lack_of_fit_p,
                f"limit_{factor}": fit.intercept,
            }
        row["relative_viscosity_extrapolated"] = eta + sum(shifts)  # NaN if any shift is
        row["relative_viscosity_stat_err"] = math.sqrt(sum(variances))
        row["relative_viscosity_sys_err"] = math.sqrt(sum(sys)) if sys else NAN
        out.append(row)
    result = pd.DataFrame(out, columns=extrapolated_columns())
    return result.sort_values(["control", "phi", "shear_rate_1_per_s", "imposed_shear_stress_pa"])
