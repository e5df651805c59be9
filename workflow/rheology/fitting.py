"""Weighted fits of eta(gd) with parameter covariance, AIC/BIC and model selection; ``stf-fit`` CLI.

Every model is fitted by minimising chi^2 = sum_i ((eta_i - eta_model(gd_i)) / s_i)^2 with s_i the
standard error of eta_i (the micro tables' ``viscosity_err_pa_s``); the shear rate is imposed and
taken as exact. ``quadratic`` is linear least squares; the others use
``scipy.optimize.least_squares`` (trust-region reflective, bounds, several starts, best kept).

Wyart-Cates is a law eta(sigma) of the stress. It is fitted in the (sigma, gd) plane: for each
imposed gd_i the model stress sigma_m solves sigma = eta(sigma) gd_i, and where that equation has
several roots (the S-shaped flow curve of discontinuous thickening) the stable root (lowest or
highest) nearest to the measured sigma_i = eta_i gd_i is used; eta_model(gd_i) = sigma_m / gd_i.
Since gd_i is exact, the residual (eta_i - sigma_m / gd_i) / s_i is the stress residual
(sigma_i - sigma_m) / (s_i gd_i), so all five models share one chi^2 and their AIC are comparable.

Covariance: C = (J^T J)^-1 with J the Jacobian of the weighted residuals in the reported
parameters (central differences at the optimum), multiplied by chi^2/dof when that exceeds 1
(Birge ratio: the spread of the points, not only their error bars, sets the uncertainty when the
model does not fit within the errors). Scores: AIC = chi^2 + 2k, AICc = AIC + 2k(k+1)/(n-k-1),
BIC = chi^2 + k ln n (the Gaussian log-likelihood up to a model-independent constant).
``auto`` picks the converged model with the lowest score (AIC by default).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import sys
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from stf.law import ViscosityLaw, law_from_dict
from stf.viscosity_models import (
    MODEL_NAMES,
    SPECS,
    evaluate,
    wyart_cates_stresses,
)

STUDY_QUADRATIC = {"c0": 1.992, "c1": -0.0015, "c2": 4e-5}
PLAUSIBILITY_FACTOR = 2.0
CRITERIA = ("aic", "aicc", "bic")

# column name -> accepted aliases (reference rheometer data may use the short names)
COLUMNS = {
    "shear_rate_1_per_s": ("shear_rate_1_per_s", "gd"),
    "viscosity_pa_s": ("viscosity_pa_s", "eta"),
    "viscosity_err_pa_s": ("viscosity_err_pa_s", "eta_err"),
    "shear_stress_pa": ("shear_stress_pa", "sigma"),
    "phi": ("phi",),
    "relative_viscosity": ("relative_viscosity", "eta_r"),
    "state": ("state",),
    "source": ("source",),
}


# ------------------------------------------------------------------------- data -----------


@dataclass
class FitData:
    """One flow curve to fit: rates (1/s), viscosities and their standard errors (Pa s)."""

    gd: np.ndarray
    eta: np.ndarray
    err: np.ndarray
    phi: float | None = None
    eta_f: float | None = None
    source: str = ""
    sha256: str | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def n(self) -> int:
        return int(self.gd.size)

    @property
    def sigma(self) -> np.ndarray:
        return self.eta * self.gd


def file_sha256(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _canonical(df: pd.DataFrame) -> pd.DataFrame:
    """Rename alias columns (gd, eta, eta_err, sigma, eta_r) to the micro tables' names."""
    rename = {}
    for name, aliases in COLUMNS.items():
        if name in df.columns:
            continue
        for alias in aliases[1:]:
            if alias in df.columns:
                rename[alias] = name
                break
    return df.rename(columns=rename)


def select_rows(
    df: pd.DataFrame, *, state: str | None = None, phi: float | None = None, label: str = "table"
) -> pd.DataFrame:
    """Rows of one state and one phi; errors name what the table holds instead."""
    if "state" in df.columns:
        states = sorted(str(s) for s in df["state"].dropna().unique())
        if state is not None:
            df = df[df["state"].astype(str) == state]
            if df.empty:
                raise ValueError(f"{label}: no rows with state {state!r}; states present: {states}")
        elif len(states) > 1:
            raise ValueError(f"{label}: several states {states}; choose one (--state)")
    if "phi" in df.columns and df["phi"].notna().any():
        phis = sorted({round(float(p), 6) for p in df["phi"].dropna()})
        if len(phis) > 1:  # a phi sweep: keep the requested one
            if phi is None:
                raise ValueError(f"{label}: several solid fractions {phis}; choose one (--phi)")
            df = df[np.isclose(df["phi"].astype(float), phi, rtol=0.0, atol=5e-4)]
            if df.empty:
                raise ValueError(f"{label}: no rows with phi = {phi}; phi present: {phis}")
        elif phi is not None and abs(phis[0] - phi) > 5e-4:
            # one flow curve at a slightly different phi (e.g. the cone-plate's measured core
            # fraction): fitted as it is, with its own phi
            warnings.warn(
                f"{label}: the table's phi = {phis[0]} differs from the requested {phi}; "
                "fitting the table's rows with the table's phi",
                stacklevel=2,
            )
    return df


def prepare_data(
    df: pd.DataFrame,
    *,
    label: str = "table",
    phi: float | None = None,
    eta_f: float | None = None,
    relative_error: float | None = None,
) -> FitData:
    """Check a table (already restricted to one state and phi) and turn it into :class:`FitData`.

    Required: ``shear_rate_1_per_s``, and ``viscosity_pa_s`` or ``shear_stress_pa``, and
    ``viscosity_err_pa_s`` (or ``relative_error`` given: then s_i = relative_error * eta_i where
    the error is missing). Raises ``ValueError`` naming the column and row of any bad value.
    """
    df = _canonical(df).reset_index(drop=True)
    if {"shear_stress_pa", "shear_rate_1_per_s"} <= set(df.columns):  # eta = sigma / gd
        from_stress = df["shear_stress_pa"] / df["shear_rate_1_per_s"]
        if "viscosity_pa_s" not in df.columns:
            df["viscosity_pa_s"] = from_stress
        else:
            df["viscosity_pa_s"] = df["viscosity_pa_s"].fillna(from_stress)
    required = ["shear_rate_1_per_s", "viscosity_pa_s"]
    if relative_error is None:
        required.append("viscosity_err_pa_s")
    missing = [c for c in required if c not in df.columns]
    if missing:
        raise ValueError(
            f"{label}: missing column(s) {', '.join(missing)} "
            f"(have: {', '.join(map(str, df.columns))})"
        )
    if df.empty:
        raise ValueError(f"{label}: no data rows")
    notes: list[str] = []
    if "viscosity_err_pa_s" not in df.columns:
        df["viscosity_err_pa_s"] = np.nan
    if relative_error is not None:
        fill = df["viscosity_err_pa_s"].isna()
        if fill.any():
            df.loc[fill, "viscosity_err_pa_s"] = relative_error * df.loc[fill, "viscosity_pa_s"]
            notes.append(f"{int(fill.sum())} missing errors set to {relative_error:g} * eta")
    for col in ("shear_rate_1_per_s", "viscosity_pa_s", "viscosity_err_pa_s"):
        values = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
        bad = np.flatnonzero(~np.isfinite(values))
        if bad.size:
            raise ValueError(
                f"{label}: column {col} has NaN/non-numeric/infinite value(s) in data row(s) "
                f"{bad[:5].tolist()}"
            )
        nonpos = np.flatnonzero(values <= 0.0)
        if nonpos.size:
            what = {"viscosity_pa_s": "negative or zero viscosity"}.get(col, "non-positive value")
            raise ValueError(
                f"{label}: {what} in column {col}, data row(s) {nonpos[:5].tolist()} "
                f"(values {values[nonpos[:5]].tolist()})"
            )
        df[col] = values
    if "phi" in df.columns and df["phi"].notna().any():  # the table's own phi wins
        phi = float(df["phi"].astype(float).median())
    if "relative_viscosity" in df.columns:
        ratio = df["viscosity_pa_s"] / pd.to_numeric(df["relative_viscosity"], errors="coerce")
        ratio = ratio[np.isfinite(ratio) & (ratio > 0)]
        if not ratio.empty:
            table_eta_f = float(ratio.median())
            if eta_f is None:
                eta_f = table_eta_f
            elif abs(table_eta_f / eta_f - 1.0) > 0.01:
                msg = (
                    f"{label}: viscosity / relative_viscosity = {table_eta_f:.6g} Pa s differs "
                    f"from the fluid viscosity {eta_f:.6g} Pa s used for wyart_cates"
                )
                notes.append(msg)
                warnings.warn(msg, stacklevel=2)
    if "stationary" in df.columns:
        moving = df["stationary"].astype(str).str.lower().isin(["false", "0"])
        if moving.any():
            notes.append(
                f"{int(moving.sum())} point(s) flagged non-stationary by the micro stage "
                f"(rates {df.loc[moving, 'shear_rate_1_per_s'].tolist()}); fitted with their errors"
            )
    order = np.argsort(df["shear_rate_1_per_s"].to_numpy(), kind="stable")
    return FitData(
        gd=df["shear_rate_1_per_s"].to_numpy()[order],
        eta=df["viscosity_pa_s"].to_numpy()[order],
        err=df["viscosity_err_pa_s"].to_numpy()[order],
        phi=phi,
        eta_f=eta_f,
        source=label,
        notes=notes,
    )


def read_table(
    path: str | Path,
    *,
    state: str | None = None,
    phi: float | None = None,
    eta_f: float | None = None,
    relative_error: float | None = None,
) -> FitData:
    """Read a micro-stage CSV, keep one state and phi, validate, and hash the file."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"viscosity table {path} does not exist")
    df = _canonical(pd.read_csv(path))
    df = select_rows(df, state=state, phi=phi, label=str(path))
    data = prepare_data(df, label=str(path), phi=phi, eta_f=eta_f, relative_error=relative_error)
    data.sha256 = file_sha256(path)
    return data


# ------------------------------------------------------------------------- results --------


@dataclass
class FitResult:
    """Parameters, covariance and scores of one model fitted to one :class:`FitData`."""

    model: str
    parameters: dict[str, float]
    covariance: np.ndarray | None
    chi2: float
    n_points: int
    converged: bool
    message: str
    covariance_scale: float = 1.0
    context: dict[str, Any] = field(default_factory=dict)
    plausible: bool = True
    eta_range: tuple[float, float] = (float("nan"), float("nan"))

    @property
    def n_parameters(self) -> int:
        return len(SPECS[self.model].parameter_names)

    @property
    def dof(self) -> int:
        return self.n_points - self.n_parameters

    @property
    def chi2_reduced(self) -> float:
        return self.chi2 / self.dof if self.dof > 0 else float("nan")

    def parameter_text(self, value_format: str = ".5g", plus_minus: str = "±") -> str:
        """``name=value±error`` of every parameter, comma separated (for logs and the CLI)."""
        return ", ".join(
            f"{k}={v:{value_format}}{plus_minus}{e:.2g}"
            for (k, v), e in zip(self.parameters.items(), self.errors.values(), strict=True)
        )

    @property
    def errors(self) -> dict[str, float]:
        names = SPECS[self.model].parameter_names
        if self.covariance is None:
            return {n: float("nan") for n in names}
        diag = np.diag(self.covariance)
        return {
            n: float(np.sqrt(v)) if v >= 0 else float("nan")
            for n, v in zip(names, diag, strict=True)
        }

    @property
    def aic(self) -> float:
        return self.chi2 + 2.0 * self.n_parameters

    @property
    def aicc(self) -> float:
        k, n = self.n_parameters, self.n_points
        return self.aic + 2.0 * k * (k + 1) / (n - k - 1) if n - k - 1 > 0 else float("nan")

    @property
    def bic(self) -> float:
        return self.chi2 + self.n_parameters * math.log(max(self.n_points, 1))

    def score(self, criterion: str) -> float:
        return float(getattr(self, criterion))

    def predict(self, gd: np.ndarray) -> np.ndarray:
        return evaluate(self.model, gd, self.parameters, self.context)


def _failed(model: str, data: FitData, message: str) -> FitResult:
    names = SPECS[model].parameter_names
    return FitResult(
        model, {n: float("nan") for n in names}, None, float("nan"), data.n, False, message
    )


# ------------------------------------------------------------------------- models ---------


@dataclass
class _Nonlinear:
    """A model fitted in internal coordinates x (logs of scales) with bounds on x."""

    to_params: Callable[[np.ndarray], dict[str, float]]
    starts: list[np.ndarray]
    lower: np.ndarray
    upper: np.ndarray
    predict: Callable[[dict[str, float]], np.ndarray]


def _loglog_slope(data: FitData) -> tuple[float, float]:
    """Weighted straight line ln eta = b0 + b1 ln gd (power-law start values)."""
    x, y = np.log(data.gd), np.log(data.eta)
    w = (data.eta / data.err) ** 2
    if np.ptp(x) == 0:
        return float(np.average(y, weights=w)), 0.0
    b1, b0 = np.polyfit(x, y, 1, w=np.sqrt(w))
    return float(b0), float(b1)


def _power_law_setup(data: FitData) -> _Nonlinear:
    b0, b1 = _loglog_slope(data)

    def to_params(x: np.ndarray) -> dict[str, float]:
        return {"K": float(np.exp(x[0])), "n": float(x[1])}

    return _Nonlinear(
        to_params,
        [np.array([b0, 1.0 + b1])],
        np.array([-np.inf, -5.0]),
        np.array([np.inf, 10.0]),
        lambda p: evaluate("power_law", data.gd, p, {}),
    )


def _rate_window(data: FitData) -> tuple[float, float]:
    lo, hi = float(data.gd.min()), float(data.gd.max())
    return math.log(lo / 100.0), math.log(hi * 100.0)


def _cross_setup(data: FitData) -> _Nonlinear:
    e_lo = float(np.log(data.eta[: max(1, data.n // 3)].mean()))
    e_hi = float(np.log(data.eta[-max(1, data.n // 3) :].mean()))
    l_lo, l_hi = _rate_window(data)
    centres = np.linspace(math.log(data.gd.min()), math.log(data.gd.max()), 4)
    starts = [np.array([e_lo, e_hi, c, m]) for c in centres for m in (1.0, 3.0)]

    def to_params(x: np.ndarray) -> dict[str, float]:
        return {
            "eta0": float(np.exp(x[0])),
            "eta_inf": float(np.exp(x[1])),
            "gd_c": float(np.exp(x[2])),
            "m": float(x[3]),
        }

    return _Nonlinear(
        to_params,
        starts,
        np.array([-np.inf, -np.inf, l_lo, 0.05]),
        np.array([np.inf, np.inf, l_hi, 20.0]),
        lambda p: evaluate("cross", data.gd, p, {}),
    )


def _carreau_yasuda_setup(data: FitData) -> _Nonlinear:
    e_lo = float(np.log(data.eta[: max(1, data.n // 3)].mean()))
    _, slope = _loglog_slope(data)
    l_lo, l_hi = _rate_window(data)
    centres = np.linspace(math.log(data.gd.min()), math.log(data.gd.max()), 4)
    n0 = 1.0 + 2.0 * slope if slope != 0 else 1.5
    starts = [np.array([e_lo, -c, a, n0]) for c in centres for a in (1.0, 3.0)]

    def to_params(x: np.ndarray) -> dict[str, float]:
        return {
            "eta0": float(np.exp(x[0])),
            "lam": float(np.exp(x[1])),
            "a": float(x[2]),
            "n": float(x[3]),
        }

    return _Nonlinear(
        to_params,
        starts,
        np.array([-np.inf, -l_hi, 0.05, -5.0]),
        np.array([np.inf, -l_lo, 20.0, 10.0]),
        lambda p: evaluate("carreau_yasuda", data.gd, p, {}),
    )


def wyart_cates_nearest_branch(
    data: FitData, params: dict[str, float], phi: float, eta_f: float
) -> np.ndarray:
    """Model eta at each gd_i on the stable branch (lower/upper root) nearest the data point."""
    args = (params["phi_0"], params["phi_mu"], params["sigma_star"], phi, eta_f)
    s_lo, s_hi = wyart_cates_stresses(data.gd, *args, branches=("lower", "upper"))
    ln_s = np.log(data.sigma)
    use_hi = np.abs(np.log(s_hi) - ln_s) < np.abs(np.log(s_lo) - ln_s)
    return np.where(use_hi, s_hi, s_lo) / data.gd


def _wyart_cates_setup(data: FitData) -> _Nonlinear:
    phi, eta_f = float(data.phi), float(data.eta_f)  # type: ignore[arg-type]

    def phi_j_of(eta: float) -> float:
        eta_r = max(eta / eta_f, 1.0 + 1e-9)
        return phi / (1.0 - eta_r**-0.5)

    p0 = min(max(phi_j_of(float(data.eta.min())), phi + 1e-3), 0.74)
    pm = min(max(phi_j_of(float(data.eta.max())), 0.3), p0)
    s_min, s_max = float(data.sigma.min()), float(data.sigma.max())
    # the chi^2 surface has several minima (continuous vs discontinuous branch, sigma_star
    # beyond the data): a grid of starts over phi_0 - phi_mu and sigma_star, each refined
    centres = np.linspace(math.log(s_min) - 1.0, math.log(s_max) + 1.0, 6)
    starts = [np.array([p0, w * (p0 - pm), c]) for c in centres for w in (1.0, 0.75, 0.5, 1.5)]

    def to_params(x: np.ndarray) -> dict[str, float]:
        return {
            "phi_0": float(x[0]),
            "phi_mu": float(x[0] - x[1]),
            "sigma_star": float(np.exp(x[2])),
        }

    return _Nonlinear(
        to_params,
        starts,
        np.array([phi * (1 + 1e-6), 0.0, math.log(s_min) - math.log(1e3)]),
        np.array([0.74, 0.4, math.log(s_max) + math.log(1e3)]),
        lambda p: wyart_cates_nearest_branch(data, p, phi, eta_f),
    )


SETUPS: dict[str, Callable[[FitData], _Nonlinear]] = {
    "power_law": _power_law_setup,
    "cross": _cross_setup,
    "carreau_yasuda": _carreau_yasuda_setup,
    "wyart_cates": _wyart_cates_setup,
}


# ------------------------------------------------------------------------- fitting --------


def _covariance(
    residual: Callable[[np.ndarray], np.ndarray], p: np.ndarray
) -> tuple[np.ndarray | None, str]:
    """(J^T J)^-1 from central differences of the weighted residuals in the parameters p."""
    jac = np.empty((residual(p).size, p.size))
    for j in range(p.size):
        h = 1e-5 * max(abs(p[j]), 1e-12)
        dp = np.zeros_like(p)
        dp[j] = h
        jac[:, j] = (residual(p + dp) - residual(p - dp)) / (2.0 * h)
    if not np.all(np.isfinite(jac)):
        return None, "Jacobian not finite"
    # scale columns so the conditioning test is unit-free
    norms = np.linalg.norm(jac, axis=0)
    if np.any(norms == 0):
        return None, "a parameter does not change the fit (not constrained by the data)"
    js = jac / norms
    sv = np.linalg.svd(js, compute_uv=False)
    if sv[-1] < 1e-8 * sv[0]:
        return None, "parameters degenerate (singular Jacobian): not constrained by the data"
    cov_s = np.linalg.inv(js.T @ js)
    return cov_s / np.outer(norms, norms), ""


def _fit_quadratic(data: FitData) -> FitResult:
    scale = float(data.gd.max())
    x = data.gd / scale
    a = np.column_stack([np.ones_like(x), x, x * x]) / data.err[:, None]
    b = data.eta / data.err
    coef, *_ = np.linalg.lstsq(a, b, rcond=None)
    sv = np.linalg.svd(a, compute_uv=False)
    d = np.array([1.0, 1.0 / scale, 1.0 / scale**2])
    params = dict(zip(("c0", "c1", "c2"), (coef * d).tolist(), strict=True))
    chi2 = float(np.sum((a @ coef - b) ** 2))
    if sv[-1] < 1e-10 * sv[0]:
        return FitResult("quadratic", params, None, chi2, data.n, False, "singular design matrix")
    cov = np.linalg.inv(a.T @ a) * np.outer(d, d)
    return FitResult("quadratic", params, cov, chi2, data.n, True, "")


def fit_model(
    data: FitData, model: str, plausibility_factor: float | None = PLAUSIBILITY_FACTOR
) -> FitResult:
    """Fit one model; raises ``ValueError`` if the model cannot be fitted to these data at all.

    ``plausible`` is False when, inside the fitted rate range, the law leaves
    [min(eta_i) / F, F max(eta_i)] with F = ``plausibility_factor`` (None or 0: no check), e.g. a
    polynomial that dips far below every measured viscosity between two points.
    """
    if model not in SPECS:
        raise ValueError(f"unknown model {model!r}; known: {', '.join(MODEL_NAMES)}")
    k = len(SPECS[model].parameter_names)
    if data.n < k:
        raise ValueError(
            f"{data.source}: model {model!r} has {k} parameters but the table has only "
            f"{data.n} point(s)"
        )
    context: dict[str, Any] = {}
    if model == "wyart_cates":
        if data.phi is None or data.eta_f is None:
            raise ValueError(
                f"{data.source}: model 'wyart_cates' needs phi and the fluid viscosity "
                "(a 'phi' column or --phi, and 'relative_viscosity' or --fluid-viscosity)"
            )
        context = {"phi": data.phi, "fluid_viscosity_pa_s": data.eta_f, "branch": "lower"}
    if model == "quadratic":
        result = _fit_quadratic(data)
    else:
        result = _fit_nonlinear(data, model)
    result.context = context
    if result.covariance is not None and result.dof > 0 and result.chi2_reduced > 1.0:
        result.covariance_scale = result.chi2_reduced
        result.covariance = result.covariance * result.chi2_reduced
    if result.converged:
        grid = np.geomspace(data.gd.min(), data.gd.max(), 200)
        eta = result.predict(grid)
        if not np.all(np.isfinite(eta) & (eta > 0)):
            result.converged = False
            result.message = "model viscosity not positive and finite over the fitted range"
        else:
            result.eta_range = (float(eta.min()), float(eta.max()))
            if plausibility_factor:
                f = float(plausibility_factor)
                lo, hi = float(data.eta.min()) / f, f * float(data.eta.max())
                if eta.min() < lo or eta.max() > hi:
                    result.plausible = False
                    k = int(np.argmin(eta) if eta.min() < lo else np.argmax(eta))
                    result.message = (
                        f"law leaves [{lo:.4g}, {hi:.4g}] Pa s (measured range / {f:g}, x {f:g}): "
                        f"eta = {eta[k]:.4g} Pa s at gd = {grid[k]:.4g} 1/s"
                    )
    if result.converged and model == "wyart_cates":
        on_law = evaluate(model, data.gd, result.parameters, context)
        fitted = wyart_cates_nearest_branch(data, result.parameters, data.phi, data.eta_f)
        off = int(np.sum(~np.isclose(on_law, fitted, rtol=1e-9)))
        if off:
            note = f"{off} point(s) lie nearer the upper branch than the law's lower branch"
            result.message = "; ".join(m for m in (result.message, note) if m)
    return result


def _fit_nonlinear(data: FitData, model: str) -> FitResult:
    setup = SETUPS[model](data)
    names = SPECS[model].parameter_names

    def res_x(x: np.ndarray) -> np.ndarray:
        with np.errstate(all="ignore"):
            r = (setup.predict(setup.to_params(x)) - data.eta) / data.err
        return np.where(np.isfinite(r), r, 1e6)

    def solve(x0: np.ndarray, max_nfev: int):
        try:
            return least_squares(
                res_x,
                x0,
                bounds=(setup.lower, setup.upper),
                method="trf",
                x_scale="jac",
                max_nfev=max_nfev,
                xtol=1e-10,
                ftol=1e-12,
                gtol=1e-10,
            )
        except ValueError:
            return None

    # every start to convergence (a start cut short can lose the global minimum), best kept
    margin = 1e-6 * (setup.upper - setup.lower)
    margin = np.where(np.isfinite(margin), margin, 0.0)
    best = None
    for x0 in setup.starts:
        x0 = np.clip(np.where(np.isfinite(x0), x0, 0.0), setup.lower + margin, setup.upper - margin)
        sol = solve(x0, 600)
        if sol is not None and (best is None or sol.cost < best.cost):
            best = sol
    if best is None:
        return _failed(model, data, "optimizer could not start")
    params = setup.to_params(best.x)
    chi2 = float(2.0 * best.cost)
    reasons = []
    if best.status <= 0:
        reasons.append(f"optimizer: {best.message}")
    span = setup.upper - setup.lower
    at_bound = [
        n
        for n, x, lo, hi, s in zip(
            names_internal(model), best.x, setup.lower, setup.upper, span, strict=True
        )
        if np.isfinite(s) and (x - lo < 1e-6 * s or hi - x < 1e-6 * s)
    ]
    if at_bound:
        reasons.append(f"parameter(s) at their bound: {', '.join(at_bound)}")
    p = np.array([params[n] for n in names])

    def res_p(pv: np.ndarray) -> np.ndarray:
        with np.errstate(all="ignore"):
            return (setup.predict(dict(zip(names, pv.tolist(), strict=True))) - data.eta) / data.err

    cov, why = _covariance(res_p, p)
    if cov is None:
        reasons.append(why)
    elif not np.all(np.isfinite(np.diag(cov))) or np.any(np.diag(cov) <= 0):
        reasons.append("covariance not positive")
        cov = None
    else:
        err = np.sqrt(np.diag(cov))
        loose = [n for n, v, e in zip(names, p, err, strict=True) if e > 10.0 * abs(v)]
        if loose:
            reasons.append(f"parameter(s) undetermined (error > 10x value): {', '.join(loose)}")
    return FitResult(model, params, cov, chi2, data.n, not reasons, "; ".join(reasons))


def names_internal(model: str) -> tuple[str, ...]:
    """Names of the internal (optimised) coordinates, for messages."""
    return {
        "power_law": ("ln K", "n"),
        "cross": ("ln eta0", "ln eta_inf", "ln gd_c", "m"),
        "carreau_yasuda": ("ln eta0", "ln lam", "a", "n"),
        "wyart_cates": ("phi_0", "phi_0 - phi_mu", "ln sigma_star"),
    }[model]


def fit_all(
    data: FitData,
    models: Sequence[str] = MODEL_NAMES,
    plausibility_factor: float | None = PLAUSIBILITY_FACTOR,
) -> list[FitResult]:
    """Fit every model; a model that cannot be fitted is returned unconverged with the reason."""
    results = []
    for model in models:
        try:
            results.append(fit_model(data, model, plausibility_factor))
        except ValueError as exc:
            results.append(_failed(model, data, str(exc)))
    return results


def choose(results: Sequence[FitResult], model: str = "auto", criterion: str = "aic") -> FitResult:
    """The named model's result (it must have converged) or, for ``auto``, the best score among
    the converged and plausible models (among the converged ones, with a warning, if none is
    plausible)."""
    if criterion not in CRITERIA:
        raise ValueError(f"criterion must be one of {CRITERIA}, got {criterion!r}")
    if model == "auto":
        ok = [r for r in results if r.converged and np.isfinite(r.score(criterion))]
        if not ok:
            why = "; ".join(f"{r.model}: {r.message}" for r in results)
            raise ValueError(f"no model converged ({why})")
        good = [r for r in ok if r.plausible]
        if not good:
            warnings.warn(
                "no converged model is plausible; choosing the best converged one", stacklevel=2
            )
            good = ok
        return min(good, key=lambda r: r.score(criterion))
    for r in results:
        if r.model == model:
            if not np.isfinite(r.chi2):
                raise ValueError(f"model {model!r} could not be fitted: {r.message}")
            if not r.converged:
                raise ValueError(f"model {model!r} did not converge: {r.message}")
            return r
    raise ValueError(f"model {model!r} was not fitted; known: {', '.join(MODEL_NAMES)}")


# ------------------------------------------------------------------------- outputs --------


def results_table(
    results: Sequence[FitResult],
    selected: str | None = None,
    criterion: str = "aic",
    source: str | None = None,
    data: FitData | None = None,
) -> pd.DataFrame:
    """One row per model: parameters, standard errors, chi^2, AIC, AICc, BIC, converged flag.

    With ``data``, also the fitted rate range, phi and eta_f, so that every row can be turned
    back into a law (:func:`laws_from_models_csv`).
    """
    scores = [r.score(criterion) for r in results if r.converged]
    best = min(scores) if scores else float("nan")
    rows = []
    for r in results:
        row: dict[str, Any] = {}
        if source is not None:
            row["source"] = source
        row.update(
            model=r.model,
            formula=SPECS[r.model].formula,
            converged=bool(r.converged),
            plausible=bool(r.plausible) if r.converged else False,
            selected=r.model == selected,
            n_points=r.n_points,
            n_parameters=r.n_parameters,
            chi2=r.chi2,
            dof=r.dof,
            chi2_reduced=r.chi2_reduced,
            covariance_scale=r.covariance_scale,
            aic=r.aic,
            aicc=r.aicc,
            bic=r.bic,
            **{f"delta_{criterion}": r.score(criterion) - best if r.converged else float("nan")},
            eta_min_in_range_pa_s=r.eta_range[0],
            eta_max_in_range_pa_s=r.eta_range[1],
            parameters_json=json.dumps(r.parameters),
            errors_json=json.dumps(r.errors),
            message=r.message,
        )
        if data is not None:
            row.update(
                gd_min_1_per_s=float(data.gd.min()),
                gd_max_1_per_s=float(data.gd.max()),
                phi=data.phi,
                fluid_viscosity_pa_s=data.eta_f,
            )
        rows.append(row)
    df = pd.DataFrame(rows)
    # wide parameter columns (union of all models' names), value and standard error
    for r_i, r in enumerate(results):
        for n, v in r.parameters.items():
            df.loc[r_i, f"param_{n}"] = v
            df.loc[r_i, f"err_{n}"] = r.errors[n]
    return df


def laws_from_models_csv(
    path: str | Path, extrapolation: str = "clamp", converged_only: bool = True
) -> dict[str, ViscosityLaw]:
    """Laws of every row of a models CSV, keyed ``model`` (or ``source/model`` with a source)."""
    df = pd.read_csv(path)
    laws: dict[str, ViscosityLaw] = {}
    for _, row in df.iterrows():
        if converged_only and not bool(row["converged"]):
            continue
        params = json.loads(row["parameters_json"])
        d: dict[str, Any] = {"model": row["model"], "parameters": params}
        if {"gd_min_1_per_s", "gd_max_1_per_s"} <= set(row.index):
            d["shear_rate_range_1_per_s"] = [row["gd_min_1_per_s"], row["gd_max_1_per_s"]]
        for key in ("phi", "fluid_viscosity_pa_s"):
            if key in row.index and pd.notna(row[key]):
                d[key] = float(row[key])
        key = f"{row['source']}/{row['model']}" if "source" in row.index else str(row["model"])
        laws[key] = law_from_dict(d, extrapolation)
    return laws


def study_quadratic_on(data: FitData) -> dict[str, Any]:
    """The original study's polynomial judged on these data (no parameter fitted: k = 0)."""
    pred = evaluate("quadratic", data.gd, STUDY_QUADRATIC, {})
    chi2 = float(np.sum(((data.eta - pred) / data.err) ** 2))
    return {
        "parameters": dict(STUDY_QUADRATIC),
        "chi2_on_data": chi2,
        "aic_on_data": chi2,
        "median_ratio_data_to_study": float(np.median(data.eta / pred)),
    }


def law_dict(
    result: FitResult,
    data: FitData,
    *,
    extrapolation: str = "clamp",
    selection: str = "auto",
    criterion: str = "aic",
    extra: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """The law JSON of one fitted model (read back by :func:`stf.law.load_law`)."""
    spec = SPECS[result.model]
    d: dict[str, Any] = {
        "model": result.model,
        "formula": spec.formula,
        "parameters": result.parameters,
        "parameter_names": list(spec.parameter_names),
        "parameter_units": dict(zip(spec.parameter_names, spec.units, strict=True)),
        "parameter_errors": result.errors,
        "covariance": None if result.covariance is None else result.covariance.tolist(),
        "covariance_scale": result.covariance_scale,
        "shear_rate_range_1_per_s": [float(data.gd.min()), float(data.gd.max())],
        "extrapolation": extrapolation,
        "phi": data.phi,
        "fluid_viscosity_pa_s": data.eta_f,
        "selection": selection,
        "criterion": criterion,
        "scores": {
            "chi2": result.chi2,
            "dof": result.dof,
            "chi2_reduced": result.chi2_reduced,
            "aic": result.aic,
            "aicc": result.aicc,
            "bic": result.bic,
        },
        "n_points": data.n,
        "data_file": data.source,
        "data_sha256": data.sha256,
        "study_quadratic": study_quadratic_on(data),
        "notes": data.notes + ([result.message] if result.message else []),
    }
    if result.model == "wyart_cates":
        d["branch"] = "lower"
    d.update(extra or {})
    return _jsonable(d)


def _jsonable(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {k: _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        return float(obj) if np.isfinite(obj) else None
    if isinstance(obj, np.integer):
        return int(obj)
    return obj


def write_json(d: dict[str, Any], path: str | Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(d, indent=2, allow_nan=False) + "\n")
    tmp.replace(path)


def write_csv(df: pd.DataFrame, path: str | Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    df.to_csv(tmp, index=False, float_format="%.10g")
    tmp.replace(path)


def fit_reference(
    path: str | Path,
    *,
    models: Sequence[str] = MODEL_NAMES,
    phi: float | None = None,
    eta_f: float | None = None,
    relative_error: float = 0.05,
    criterion: str = "aic",
    plausibility_factor: float | None = PLAUSIBILITY_FACTOR,
) -> pd.DataFrame:
    """Fit user reference data (one flow curve per ``source``) the same way; models table."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"reference data {path} does not exist")
    df = _canonical(pd.read_csv(path))
    if "source" not in df.columns:
        df["source"] = path.stem
    tables = []
    for source, sub in df.groupby("source", sort=True):
        data = prepare_data(
            sub, label=f"{path} [{source}]", phi=phi, eta_f=eta_f, relative_error=relative_error
        )
        results = fit_all(data, models, plausibility_factor)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                best = choose(results, "auto", criterion).model
        except ValueError:
            best = None
        tables.append(results_table(results, best, criterion, source=str(source), data=data))
    return pd.concat(tables, ignore_index=True)


# ------------------------------------------------------------------------- CLI ------------


def run(
    table: str | Path,
    out: str | Path,
    *,
    model: str = "auto",
    models_out: str | Path | None = None,
    state: str | None = None,
    phi: float | None = None,
    fluid_viscosity: float | None = None,
    extrapolation: str = "clamp",
    criterion: str = "aic",
    relative_error: float | None = None,
    plausibility_factor: float | None = PLAUSIBILITY_FACTOR,
    extra: dict[str, Any] | None = None,
) -> tuple[FitResult, list[FitResult]]:
    """Read, fit every model, choose, write the law JSON (and the models CSV)."""
    if model != "auto" and model not in SPECS:
        raise ValueError(f"unknown model {model!r}; use auto or one of {', '.join(MODEL_NAMES)}")
    data = read_table(
        table, state=state, phi=phi, eta_f=fluid_viscosity, relative_error=relative_error
    )
    # a named model without a models table needs no comparison: fit only that one
    models = MODEL_NAMES if model == "auto" or models_out is not None else (model,)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        results = fit_all(data, models, plausibility_factor)
    chosen = choose(results, model, criterion)
    extra = dict(extra or {})
    if state is not None:
        extra.setdefault("state", state)
    selection = "named" if model != "auto" else "auto"
    if model == "auto" and not chosen.plausible:
        selection = "auto (no model plausible)"
    extra.setdefault("plausibility_factor", plausibility_factor)
    law = law_dict(
        chosen,
        data,
        extrapolation=extrapolation,
        selection=selection,
        criterion=criterion,
        extra=extra,
    )
    if models_out is not None:
        write_csv(results_table(results, chosen.model, criterion, data=data), models_out)
    write_json(law, out)
    return chosen, results


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="stf-fit",
        description="Fit eta(gd) laws (quadratic, power_law, cross, carreau_yasuda, wyart_cates) "
        "to a viscosity table, weighted by its standard errors, and write the chosen law as JSON.",
    )
    p.add_argument(
        "table",
        help="CSV with shear_rate_1_per_s, viscosity_pa_s, viscosity_err_pa_s "
        "[, shear_stress_pa, phi, relative_viscosity, state]",
    )
    p.add_argument("--model", default="auto", help="auto (best score among converged) or a model")
    p.add_argument("--out", required=True, help="law JSON to write")
    p.add_argument("--models-out", help="CSV of every model's parameters, errors and scores")
    p.add_argument("--state", help="keep rows of this state (e.g. frictional)")
    p.add_argument("--phi", type=float, help="solid fraction (selects rows; needed by wyart_cates)")
    p.add_argument("--fluid-viscosity", type=float, help="eta_f in Pa s (default: from the table)")
    p.add_argument("--extrapolation", choices=("clamp", "extrapolate"), default="clamp")
    p.add_argument("--criterion", choices=CRITERIA, default="aic")
    p.add_argument(
        "--relative-error",
        type=float,
        help="use this relative error where viscosity_err_pa_s is missing",
    )
    p.add_argument(
        "--plausibility-factor",
        type=float,
        default=PLAUSIBILITY_FACTOR,
        help="auto skips laws leaving [min eta / F, F max eta] inside the data range (0: off)",
    )
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        chosen, results = run(
            args.table,
            args.out,
            model=args.model,
            models_out=args.models_out,
            state=args.state,
            phi=args.phi,
            fluid_viscosity=args.fluid_viscosity,
            extrapolation=args.extrapolation,
            criterion=args.criterion,
            relative_error=args.relative_error,
            plausibility_factor=args.plausibility_factor,
        )
    except (ValueError, FileNotFoundError) as exc:
        print(f"stf-fit: error: {exc}", file=sys.stderr)
        return 1
    for r in results:
        flag = "*" if r is chosen else " "
        p = r.parameter_text()
        if r.converged:
            state = ("ok" if r.plausible else "IMPLAUSIBLE") + (
                f" ({r.message})" if r.message else ""
            )
        else:
            state = f"{'NOT CONVERGED' if np.isfinite(r.chi2) else 'NOT FITTED'} ({r.message})"
        print(f"{flag} {r.model:15s} AIC={r.aic:10.4g} BIC={r.bic:10.4g} {p}  [{state}]")
    print(f"wrote {args.out} (model {chosen.model})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
