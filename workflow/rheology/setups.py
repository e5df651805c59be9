"""Fit set-ups: internal coordinates, bounds, start values and predictions of every law.

Each nonlinear law is fitted in internal coordinates x (logs of scale parameters, the gap
phi_0 - phi_mu instead of phi_mu so that phi_mu <= phi_0 is a bound) by
:func:`rheology.fitting.solve`; a :class:`Setup` maps x to the reported parameters and the
parameters to the model viscosity at every data row.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from rheology.data import FitData, FlowRows
from rheology.models import (
    SPECS,
    STRESS_MODEL,
    evaluate,
    frictionless_parameters,
    relative_viscosity,
    stress_roots,
)

SCALE_WINDOW = 1e3  # sigma_star and sigma_r may lie this factor beyond the data's stresses
PHI_0_MAX = 0.80  # above random close packing of any bidisperse mixture of this size ratio


@dataclass
class Setup:
    """A law fitted in internal coordinates x with bounds on x."""

    internal_names: tuple[str, ...]
    to_params: Callable[[np.ndarray], dict[str, float]]
    starts: list[np.ndarray]
    lower: np.ndarray
    upper: np.ndarray
    predict: Callable[[dict[str, float]], np.ndarray]
    eta: np.ndarray
    err: np.ndarray


def _loglog_slope(data: FitData) -> tuple[float, float]:
    """Weighted straight line ln eta = b0 + b1 ln gd (power-law start values)."""
    x, y = np.log(data.gd), np.log(data.eta)
    w = (data.eta / data.err) ** 2
    if np.ptp(x) == 0:
        return float(np.average(y, weights=w)), 0.0
    b1, b0 = np.polyfit(x, y, 1, w=np.sqrt(w))
    return float(b0), float(b1)


def _power_law_setup(data: FitData) -> Setup:
    b0, b1 = _loglog_slope(data)

    def to_params(x: np.ndarray) -> dict[str, float]:
        return {"K": float(np.exp(x[0])), "n": float(x[1])}

    return Setup(
        ("ln K", "n"),
        to_params,
        [np.array([b0, 1.0 + b1])],
        np.array([-np.inf, -5.0]),
        np.array([np.inf, 10.0]),
        lambda p: evaluate("power_law", data.gd, p, {}),
        data.eta,
        data.err,
    )


def _rate_window(data: FitData) -> tuple[float, float]:
    lo, hi = float(data.gd.min()), float(data.gd.max())
    return math.log(lo / 100.0), math.log(hi * 100.0)


def _cross_setup(data: FitData) -> Setup:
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

    return Setup(
        ("ln eta0", "ln eta_inf", "ln gd_c", "m"),
        to_params,
        starts,
        np.array([-np.inf, -np.inf, l_lo, 0.05]),
        np.array([np.inf, np.inf, l_hi, 20.0]),
        lambda p: evaluate("cross", data.gd, p, {}),
        data.eta,
        data.err,
    )


def _carreau_yasuda_setup(data: FitData) -> Setup:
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

    return Setup(
        ("ln eta0", "ln lam", "a", "n"),
        to_params,
        starts,
        np.array([-np.inf, -l_hi, 0.05, -5.0]),
        np.array([np.inf, -l_lo, 20.0, 10.0]),
        lambda p: evaluate("carreau_yasuda", data.gd, p, {}),
        data.eta,
        data.err,
    )


ONE_CURVE_SETUPS: dict[str, Callable[[FitData], Setup]] = {
    "power_law": _power_law_setup,
    "cross": _cross_setup,
    "carreau_yasuda": _carreau_yasuda_setup,
}

# ------------------------------------------------------------- the stress law ---------------


@dataclass(frozen=True)
class StressLawOptions:
    """Which parameters of ``wyart_cates_stress`` are fixed (a number fixes, None fits), and the
    state whose rows enter the fit as the frictionless limit (None: none)."""

    prefactor: float | None = 1.0  # A
    beta: float | None = 1.0
    repulsion: bool = True  # False: delta = 0 (no low-stress term)
    frictionless_state: str | None = None

    def free(self) -> tuple[str, ...]:
        """Names of the fitted parameters, in the order of the covariance."""
        names = ["A"] if self.prefactor is None else []
        names += ["phi_0", "phi_mu", "sigma_star"]
        names += ["beta"] if self.beta is None else []
        names += ["delta", "sigma_r"] if self.repulsion else []
        return tuple(names)


def predict_rows(rows: FlowRows, p: dict[str, float]) -> np.ndarray:
    """Model viscosity at every row: at the imposed stress for stress rows; for rate rows the
    stress root of gd(sigma) = gd_i on the stable branch (lowest or highest root) nearest the
    measured stress, divided by gd_i (the imposed rate is exact)."""
    pred = np.empty(rows.n)
    for phi in rows.phis:
        at = rows.at_phi(phi)
        st = at & (rows.control == "stress")
        pred[st] = rows.eta_f * relative_viscosity(rows.sigma[st], phi, p)
        rt = at & (rows.control == "rate")
        if rt.any():
            low, high = stress_roots(rows.gd[rt], phi, p, rows.eta_f)
            ln_s = np.log(rows.sigma[rt])
            near_high = np.abs(np.log(high) - ln_s) < np.abs(np.log(low) - ln_s)
            pred[rt] = np.where(near_high, high, low) / rows.gd[rt]
    return pred


def _jamming_start(rows: FlowRows, prefactor: float) -> np.ndarray:
    """phi_J of every row from eta_r = A (1 - phi/phi_J)^-2 (the law inverted row by row)."""
    eta_r = np.maximum(rows.eta / rows.eta_f, 1.001 * prefactor)
    return rows.phi / (1.0 - np.sqrt(prefactor / eta_r))


def stress_law_setup(
    rows: FlowRows, opts: StressLawOptions, frictionless: FlowRows | None = None
) -> Setup:
    """Bounds and starts of the joint fit; phi_J(0) = phi_0 - delta exceeds every fitted phi.
    ``frictionless`` rows (the same suspension without friction) are fitted with f = 0."""
    free = opts.free()
    a0 = 1.0 if opts.prefactor is None else opts.prefactor
    phi_j = _jamming_start(rows, a0)
    phi_max = float(rows.phi.max())
    phi_0 = min(max(float(phi_j.max()) + 0.01, phi_max + 0.01), PHI_0_MAX - 0.01)
    if frictionless is not None:  # phi_J of frictionless rows is phi_0 (minus the repulsion)
        phi_max = max(phi_max, float(frictionless.phi.max()))
        phi_j0 = float(_jamming_start(frictionless, a0).max()) + 0.005
        phi_0 = min(max(phi_j0, phi_max + 0.01), PHI_0_MAX - 0.01)
    gap = min(max(phi_0 - float(phi_j.min()), 0.005), 0.29)
    low = np.argmin(rows.sigma)
    delta = min(max(phi_0 - float(phi_j[low]), 0.002), phi_0 - phi_max - 0.002)
    s_lo, s_hi = float(rows.sigma.min()), float(rows.sigma.max())
    ln_lo, ln_hi = math.log(s_lo / SCALE_WINDOW), math.log(s_hi * SCALE_WINDOW)
    box = {  # name: (internal name, lower, upper)
        "A": ("ln A", math.log(0.05), math.log(20.0)),
        "phi_0": ("phi_0", phi_max + 1e-4, PHI_0_MAX),
        "phi_mu": ("phi_0 - phi_mu", 0.0, 0.3),
        "sigma_star": ("ln sigma_star", ln_lo, ln_hi),
        "beta": ("beta", 0.2, 5.0),
        "delta": ("delta / (phi_0 - max phi)", 0.0, 0.98),
        "sigma_r": ("ln sigma_r", ln_lo, ln_hi),
    }
    fixed = {"A": a0, "beta": opts.beta or 1.0, "delta": 0.0, "sigma_r": 1.0}

    def to_params(x: np.ndarray) -> dict[str, float]:
        v = dict(zip(free, x.tolist(), strict=True))
        p = dict(fixed)
        p.update({k: v[k] for k in ("phi_0", "beta") if k in v})
        if "delta" in v:  # a fraction of phi_0 - max phi: no fitted phi is jammed at rest
            p["delta"] = v["delta"] * (v["phi_0"] - phi_max)
        p.update({k: math.exp(v[k]) for k in ("A", "sigma_star", "sigma_r") if k in v})
        p["phi_mu"] = v["phi_0"] - v["phi_mu"]
        return {n: p[n] for n in SPECS[STRESS_MODEL].parameter_names}

    u = delta / (phi_0 - phi_max)
    base = {"A": math.log(a0), "phi_0": phi_0, "phi_mu": gap, "beta": 1.0, "delta": u}
    starts = []
    for ln_star in np.linspace(math.log(s_lo), math.log(s_hi), 4):
        for ln_r in np.linspace(
            math.log(s_lo), 0.5 * math.log(s_lo * s_hi), 2 if opts.repulsion else 1
        ):
            start = dict(base, sigma_star=ln_star, sigma_r=ln_r)
            starts.append(np.array([start[k] for k in free]))
    if frictionless is None:
        predict, eta, err = (lambda p: predict_rows(rows, p)), rows.eta, rows.err
    else:

        def predict(p: dict[str, float]) -> np.ndarray:
            return np.concatenate(
                [predict_rows(rows, p), predict_rows(frictionless, frictionless_parameters(p))]
            )

        eta = np.concatenate([rows.eta, frictionless.eta])
        err = np.concatenate([rows.err, frictionless.err])
    return Setup(
        tuple(box[k][0] for k in free),
        to_params,
        starts,
        np.array([box[k][1] for k in free]),
        np.array([box[k][2] for k in free]),
        predict,
        eta,
        err,
    )
