"""Does a law follow its data? The rate-law branch of an S-shaped flow curve, the check, and
the choice among the laws that pass it.

The law handed to the plate is a single-valued eta(gd). It must reproduce every tabulated
viscosity of the rows at the plate's phi (rate and stress rows, evaluated at the row's measured
rate) within ``TOLERANCE`` (25 %) or the row's 95 % interval, whichever is larger: the row's
``coverage_factor_95`` standard errors (Student's t of its k seeds, 4.30 for k = 3, or of its
one run's error; the normal 1.96 for a table without the column).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from rheology.data import NORMAL_95, FlowRows
from rheology.fitting import CRITERIA, FitResult
from rheology.models import MODEL_NAMES, flow_curve_window, stress_roots

TOLERANCE = 0.25


def branch_switch_rate(parameters: dict[str, float], rows: FlowRows, phi: float) -> float | None:
    """The rate from which the rate law takes the upper branch, chosen from the rate rows.

    None where gd(sigma) is monotone (or no rate row lies in the S-shape's window [lo, hi]):
    the lower branch to its end, the branch reached by ramping the rate up from rest. Otherwise
    each rate row in the window is assigned to the root (lowest or highest stress) nearest its
    measured stress, and the switch lies halfway (geometrically) between the fastest row on the
    lower and the slowest row on the upper branch, inside the window.
    """
    lo, hi = flow_curve_window(phi, parameters, rows.eta_f)
    m = rows.at_phi(phi) & (rows.control == "rate") & (rows.gd >= lo) & (rows.gd <= hi)
    if not np.isfinite(lo) or not m.any():
        return None
    low, high = stress_roots(rows.gd[m], phi, parameters, rows.eta_f)
    ln_s = np.log(rows.sigma[m])
    upper = np.abs(np.log(high) - ln_s) < np.abs(np.log(low) - ln_s)
    if not upper.any():
        return None
    last_low = float(rows.gd[m][~upper].max()) if (~upper).any() else lo
    first_up = float(rows.gd[m][upper].min())
    return float(np.sqrt(max(last_low, lo) * min(first_up, hi)))


def effective_errors(
    law: Callable[[np.ndarray], np.ndarray],
    gd: np.ndarray,
    eta: np.ndarray,
    err: np.ndarray,
    gd_err: np.ndarray,
) -> np.ndarray:
    """Standard errors of eta - law(gd) at rows whose rate is measured (stress control).

    Such a row has eta = sigma / gd with both measured: a rate error e_g moves the row by -e_g
    in ln eta and the law by s e_g, s = d ln law / d ln gd, so the deviation's relative variance
    is e_s^2 + (1 + s)^2 e_g^2 (errors in both variables, Orear, Am. J. Phys. 50, 912, 1982),
    with e_s^2 = (err/eta)^2 - e_g^2 the stress's part of the row's error. s = 0 gives back the
    row's own error; on a thickening law (s > 0) the rate's error counts (1 + s) times. Rows
    of imposed rate (gd_err = 0) keep ``err``."""
    rel_g = np.divide(gd_err, gd, out=np.zeros_like(gd), where=gd > 0)
    rel_s2 = np.maximum((err / eta) ** 2 - rel_g**2, 0.0)
    step = 0.01  # central difference in ln gd
    with np.errstate(all="ignore"):
        up, down = (np.asarray(law(gd * math.exp(h)), dtype=float) for h in (step, -step))
        slope = np.log(up / down) / (2.0 * step)
    slope = np.where(np.isfinite(slope), slope, 0.0)
    eff = eta * np.sqrt(rel_s2 + ((1.0 + slope) * rel_g) ** 2)
    return np.where(rel_g > 0, eff, err)


def follow_check(
    law: Callable[[np.ndarray], np.ndarray], rows: FlowRows, phi: float | None
) -> dict:
    """Deviations of ``law`` from the rows at ``phi``: the largest in % and in standard errors
    (:func:`effective_errors`: a stress row's measured rate counts through the law's slope),
    whether every row lies within max(25 %, its 95 % interval), the chi^2 there and the worst
    row (with its interval's half-width in standard errors)."""
    m = rows.at_phi(phi)
    gd, eta = rows.gd[m], rows.eta[m]
    gd_err = np.zeros_like(gd) if rows.gd_err is None else rows.gd_err[m]
    factors = rows.coverage_factor
    factor = np.full(gd.size, NORMAL_95) if factors is None else factors[m]
    err = effective_errors(law, gd, eta, rows.err[m], gd_err)
    with np.errstate(all="ignore"):
        model = np.asarray(law(gd), dtype=float)
    dev = np.abs(model - eta)
    dev = np.where(np.isfinite(dev), dev, np.inf)
    pct, se = 100.0 * dev / eta, dev / err
    allowed = np.maximum(TOLERANCE * eta, factor * err)
    ok = dev <= allowed
    worst = int(np.argmax(dev / allowed))
    return {
        "passed": bool(ok.all()),
        "n_rows": int(m.sum()),
        "max_deviation_percent": float(pct.max()),
        "max_deviation_se": float(se.max()),
        "chi2": float(np.sum(se**2)),
        "worst_rate_1_per_s": float(gd[worst]),
        "worst_control": str(rows.control[m][worst]),
        "worst_percent": float(pct[worst]),
        "worst_se": float(se[worst]),
        "worst_coverage_factor": float(factor[worst]),
    }


def check_line(model: str, check: dict, phi: float | None) -> str:
    """One line saying how a law misses its data (at ``phi``; None: a table of no phi)."""
    at = "" if phi is None else f" at phi = {phi:g}"
    return (
        f"{model} misses its data{at}: {check['worst_percent']:.0f} % "
        f"({check['worst_se']:.1f} standard errors) at the {check['worst_control']} row "
        f"gd = {check['worst_rate_1_per_s']:.4g} 1/s (allowed: {100 * TOLERANCE:.0f} % or its "
        f"95 % interval, {check['worst_coverage_factor']:.3g} standard errors)"
    )


def check_score(result: FitResult, criterion: str) -> float:
    """The criterion on the check's rows (the same rows for every law, so scores compare):
    chi^2 there plus 2k (aic), its small-sample form (aicc) or k ln n (bic)."""
    chi2, k, n = result.check["chi2"], result.n_parameters, result.check["n_rows"]
    if criterion == "aic":
        return chi2 + 2.0 * k
    if criterion == "aicc":
        return chi2 + 2.0 * k + (2.0 * k * (k + 1) / (n - k - 1) if n - k - 1 > 0 else math.inf)
    return chi2 + k * math.log(max(n, 1))


def choose(
    results: Sequence[FitResult], model: str, criterion: str, phi: float | None
) -> FitResult:
    """The named law, or for ``auto`` the converged, plausible law with the lowest score among
    those passing the check; ``ValueError`` (one line) if the named law did not converge or
    misses its data, or if no law passes."""
    if criterion not in CRITERIA:
        raise ValueError(f"criterion must be one of {CRITERIA}, got {criterion!r}")
    if model != "auto":
        r = next((r for r in results if r.model == model), None)
        if r is None:
            raise ValueError(f"model {model!r} was not fitted; known: {', '.join(MODEL_NAMES)}")
        if not r.converged:
            raise ValueError(f"model {model!r} did not converge: {r.message}")
        if not r.check.get("passed"):
            raise ValueError(check_line(model, r.check, phi))
        return r
    ok = [r for r in results if r.converged and r.plausible and r.check.get("passed")]
    if not ok:
        tried = [r for r in results if r.check]
        if not tried:
            why = "; ".join(f"{r.model}: {r.message}" for r in results)
            raise ValueError(f"no law could be fitted ({why})")
        best = min(tried, key=lambda r: r.check["max_deviation_se"])
        raise ValueError(
            "fit.model auto: no converged, plausible law follows its data; closest: "
            + check_line(best.model, best.check, phi)
        )
    return min(ok, key=lambda r: check_score(r, criterion))
