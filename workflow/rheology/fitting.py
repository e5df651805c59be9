"""Weighted least squares of every law with parameter covariance and scores.

Every law minimises chi^2 = sum_i ((eta_i - eta_model,i) / s_i)^2 with s_i the combined standard
error of eta_i (``viscosity_err_pa_s``). The one-curve laws are fitted to every row of one
phi (rate rows at their imposed rate, stress rows at their measured rate); ``quadratic`` is
linear least squares. The stress law is
fitted jointly to every row of one state (all phi, both control modes; the rows' error handling
is in :func:`rheology.setups.predict_rows`). Nonlinear laws use
``scipy.optimize.least_squares`` (trust-region reflective with bounds, several starts, the best
kept) in the internal coordinates of :mod:`rheology.setups`.

Covariance: C_x = (J^T J)^-1 from the optimiser's Jacobian J of the weighted residuals in the
internal coordinates x, carried to the reported parameters p by C_p = T C_x T^T with
T = dp/dx (first-order error propagation), multiplied by chi^2/dof when that exceeds 1 (Birge
ratio: the scatter of the points, not only their error bars, sets the uncertainty when the law
does not fit within the errors). Scores: AIC = chi^2 + 2k, AICc = AIC + 2k(k+1)/(n-k-1),
BIC = chi^2 + k ln n with k the fitted parameters.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.optimize import least_squares

from rheology.data import FitData, FlowRows
from rheology.models import ONE_CURVE_MODELS, SPECS, STRESS_MODEL, evaluate
from rheology.setups import ONE_CURVE_SETUPS, Setup, StressLawOptions, stress_law_setup

PLAUSIBILITY_FACTOR = 2.0
CRITERIA = ("aic", "aicc", "bic")


@dataclass
class FitResult:
    """Parameters, covariance (of the fitted parameters ``free``) and scores of one law."""

    model: str
    parameters: dict[str, float]
    covariance: np.ndarray | None
    chi2: float
    n_points: int
    converged: bool
    message: str
    free: tuple[str, ...] = ()
    covariance_scale: float = 1.0
    context: dict[str, Any] = field(default_factory=dict)
    plausible: bool = True
    eta_range: tuple[float, float] = (float("nan"), float("nan"))
    check: dict[str, float] = field(default_factory=dict)  # filled by rheology.check
    #: False if the curve is fitted but some parameters are not (at a bound, or an error above
    #: 10x the value: e.g. phi_0 and delta of the stress law from one phi); such a law has no
    #: covariance, so the plate gets no parameter bands from it
    determined: bool = True

    def __post_init__(self) -> None:
        self.free = self.free or SPECS[self.model].parameter_names

    @property
    def n_parameters(self) -> int:
        return len(self.free)

    @property
    def dof(self) -> int:
        return self.n_points - self.n_parameters

    @property
    def chi2_reduced(self) -> float:
        return self.chi2 / self.dof if self.dof > 0 else float("nan")

    @property
    def errors(self) -> dict[str, float]:
        """Standard errors of every parameter: nan without a covariance, 0 for a fixed one."""
        out = {n: 0.0 if n not in self.free else float("nan") for n in self.parameters}
        if self.covariance is not None:
            for n, v in zip(self.free, np.diag(self.covariance), strict=True):
                out[n] = float(np.sqrt(v)) if v >= 0 else float("nan")
        return out

    def parameter_text(self, value_format: str = ".5g", plus_minus: str = "±") -> str:
        """``name=value±error`` of every parameter, comma separated (for logs and the CLI)."""
        err = self.errors
        return ", ".join(
            f"{k}={v:{value_format}}{plus_minus}{err[k]:.2g}"
            + ("" if k in self.free else "(fixed)")
            for k, v in self.parameters.items()
        )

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

    def predict(self, gd: np.ndarray) -> np.ndarray:
        """eta(gd) of the law in rate space (the stress law at the context's phi)."""
        return evaluate(self.model, gd, self.parameters, self.context)


def failed(model: str, n_points: int, message: str) -> FitResult:
    """An unfitted law with the reason."""
    names = SPECS[model].parameter_names
    nan = {n: float("nan") for n in names}
    return FitResult(model, nan, None, float("nan"), n_points, False, message)


def _propagated(setup: Setup, x: np.ndarray, jac: np.ndarray, free: Sequence[str]):
    """(C_p, reason): C_p = T (J^T J)^-1 T^T with T = dp/dx by central differences of the
    (cheap, closed-form) coordinate map; None and the reason if J is singular."""
    norms = np.linalg.norm(jac, axis=0)
    if not np.all(np.isfinite(jac)) or np.any(norms == 0):
        return None, "a parameter does not change the fit (not constrained by the data)"
    js = jac / norms  # unit-free conditioning test
    sv = np.linalg.svd(js, compute_uv=False)
    if sv[-1] < 1e-8 * sv[0]:
        return None, "parameters degenerate (singular Jacobian): not constrained by the data"
    cov_x = np.linalg.inv(js.T @ js) / np.outer(norms, norms)
    t = np.empty((len(free), x.size))
    for j in range(x.size):
        h = 1e-7 * max(abs(x[j]), 1.0)
        up, dn = x.copy(), x.copy()
        up[j] += h
        dn[j] -= h
        p_up, p_dn = setup.to_params(up), setup.to_params(dn)
        t[:, j] = [(p_up[n] - p_dn[n]) / (2.0 * h) for n in free]
    return t @ cov_x @ t.T, ""


def solve(setup: Setup, model: str, free: Sequence[str] | None = None) -> FitResult:
    """Every start to convergence (a start cut short can lose the global minimum), the best
    kept; its covariance and the reasons it is not trusted (bound, singular, undetermined)."""
    free = tuple(free or SPECS[model].parameter_names)

    def residual(x: np.ndarray) -> np.ndarray:
        with np.errstate(all="ignore"):
            r = (setup.predict(setup.to_params(x)) - setup.eta) / setup.err
        return np.where(np.isfinite(r), r, 1e6)

    margin = np.where(np.isfinite(setup.upper - setup.lower), 1e-6 * (setup.upper - setup.lower), 0)
    best = None
    for x0 in setup.starts:
        x0 = np.clip(x0, setup.lower + margin, setup.upper - margin)
        sol = least_squares(
            residual,
            x0,
            bounds=(setup.lower, setup.upper),
            method="trf",
            x_scale="jac",
            max_nfev=3000,
            xtol=1e-10,
            ftol=1e-12,
            gtol=1e-10,
        )
        if best is None or sol.cost < best.cost:
            best = sol
    params = setup.to_params(best.x)
    reasons = [] if best.status > 0 else [f"optimizer: {best.message}"]
    loose_reasons: list[str] = []  # the curve is fitted, some parameters are not
    span = setup.upper - setup.lower
    at_bound = [
        n
        for n, x, lo, hi, s in zip(
            setup.internal_names, best.x, setup.lower, setup.upper, span, strict=True
        )
        if np.isfinite(s) and (x - lo < 1e-6 * s or hi - x < 1e-6 * s)
    ]
    if at_bound:
        loose_reasons.append(f"parameter(s) at their bound: {', '.join(at_bound)}")
    cov, why = _propagated(setup, best.x, best.jac, free)
    if cov is None:
        reasons.append(why)
    elif not np.all(np.diag(cov) > 0):
        reasons.append("covariance not positive")
        cov = None
    else:
        err = np.sqrt(np.diag(cov))
        loose = [n for n, e in zip(free, err, strict=True) if e > 10.0 * abs(params[n])]
        if loose:
            loose_reasons.append(
                f"parameter(s) undetermined (error > 10x value): {', '.join(loose)}"
            )
    chi2 = float(2.0 * best.cost)
    determined = not loose_reasons
    return FitResult(
        model,
        params,
        cov if determined else None,
        chi2,
        setup.eta.size,
        not reasons,
        "; ".join(reasons + loose_reasons),
        free,
        determined=determined,
    )


def _fit_quadratic(data: FitData) -> FitResult:
    """Weighted linear least squares in gd / max(gd) (well conditioned)."""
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


def _inflate(result: FitResult) -> FitResult:
    """Birge ratio: the covariance times chi^2/dof when that exceeds 1."""
    if result.covariance is not None and result.dof > 0 and result.chi2_reduced > 1.0:
        result.covariance_scale = result.chi2_reduced
        result.covariance = result.covariance * result.chi2_reduced
    return result


def _judge_range(result: FitResult, gd: np.ndarray, eta: np.ndarray, factor: float | None):
    """Unconverged if eta is not positive and finite over the rates; implausible if it leaves
    [min eta / F, F max eta] there (e.g. a polynomial dipping far below every point)."""
    if not result.converged:
        return
    grid = np.geomspace(gd.min(), gd.max(), 200)
    model = result.predict(grid)
    if not np.all(np.isfinite(model) & (model > 0)):
        result.converged = False
        result.message = "model viscosity not positive and finite over the fitted range"
        return
    result.eta_range = (float(model.min()), float(model.max()))
    if factor:
        lo, hi = float(eta.min()) / factor, factor * float(eta.max())
        if model.min() < lo or model.max() > hi:
            result.plausible = False
            k = int(np.argmin(model) if model.min() < lo else np.argmax(model))
            result.message = (
                f"law leaves [{lo:.4g}, {hi:.4g}] Pa s (measured range / {factor:g}, x "
                f"{factor:g}): eta = {model[k]:.4g} Pa s at gd = {grid[k]:.4g} 1/s"
            )


def fit_model(
    data: FitData, model: str, plausibility_factor: float | None = PLAUSIBILITY_FACTOR
) -> FitResult:
    """Fit one one-curve law to one flow curve; ``ValueError`` if it cannot be fitted at all."""
    if model not in ONE_CURVE_MODELS:
        raise ValueError(f"unknown one-curve model {model!r}; known: {', '.join(ONE_CURVE_MODELS)}")
    k = len(SPECS[model].parameter_names)
    if data.n < k:
        raise ValueError(
            f"{data.source}: model {model!r} has {k} parameters but the table has only "
            f"{data.n} point(s)"
        )
    if model == "quadratic":
        result = _fit_quadratic(data)
    else:
        result = solve(ONE_CURVE_SETUPS[model](data), model)
    _judge_range(_inflate(result), data.gd, data.eta, plausibility_factor)
    return result


def fit_stress_law(
    rows: FlowRows,
    phi: float,
    options: StressLawOptions | None = None,
    plausibility_factor: float | None = PLAUSIBILITY_FACTOR,
    frictionless: FlowRows | None = None,
) -> FitResult:
    """Fit ``wyart_cates_stress`` jointly to every row (and, with f = 0, to the rows of the
    frictionless state if given); the result's rate law is at ``phi``."""
    options = options or StressLawOptions()
    free = options.free()
    n_rows = rows.n + (0 if frictionless is None else frictionless.n)
    if n_rows < len(free):
        raise ValueError(
            f"model {STRESS_MODEL!r} has {len(free)} free parameters but the tables have only "
            f"{n_rows} row(s)"
        )
    if options.prefactor is None and len(rows.phis) < 2:
        raise ValueError(
            "fit.prefactor: null (A fitted) needs rows at two or more phi; the tables hold "
            f"{rows.phis}"
        )
    result = solve(stress_law_setup(rows, options, frictionless), STRESS_MODEL, free)
    result.context = {"phi": phi, "fluid_viscosity_pa_s": rows.eta_f}
    at = rows.at_phi(phi)
    if not at.any():
        raise ValueError(f"no rows at the plate's phi = {phi}; phi present: {rows.phis}")
    _judge_range(_inflate(result), rows.gd[at], rows.eta[at], plausibility_factor)
    return result


def fit_all(
    data: FitData,
    models: Sequence[str] = ONE_CURVE_MODELS,
    plausibility_factor: float | None = PLAUSIBILITY_FACTOR,
) -> list[FitResult]:
    """Fit every one-curve law; one that cannot be fitted is returned unconverged with why."""
    results = []
    for model in models:
        try:
            results.append(fit_model(data, model, plausibility_factor))
        except ValueError as exc:
            results.append(failed(model, data.n, str(exc)))
    return results
