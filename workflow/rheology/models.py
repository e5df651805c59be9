"""Closed-form viscosity laws: four one-curve laws eta(gd) and a Wyart-Cates law in stress space.

One-curve laws (one solid fraction, rate space; gd in 1/s, its magnitude is used; eta in Pa s):

- ``quadratic``: eta = c0 + c1 gd + c2 gd^2 (the original study's least-squares polynomial).
- ``power_law``: eta = K gd^(n - 1) (Ostwald-de Waele; n > 1 thickens).
- ``cross``: eta = eta0 + (eta_inf - eta0) x^m / (1 + x^m), x = gd / gd_c
  (Cross, J. Colloid Sci. 20, 417, 1965, written with gd_c = 1/lambda; eta_inf > eta0 thickens).
- ``carreau_yasuda``: eta = eta0 [1 + (lam gd)^a]^((n - 1) / a)
  (Yasuda, Armstrong & Cohen, Rheol. Acta 20, 163, 1981, with the infinite-shear plateau set to
  zero: a thickening fluid has none; n > 1 thickens).

Stress-space law ``wyart_cates_stress`` (Wyart & Cates, PRL 112, 098302, 2014, with the
frictional fraction of Singh, Mari, Denn & Morris, J. Rheol. 62, 457, 2018)::

    eta_r(sigma, phi) = A (1 - phi / phi_J(sigma))^-2
    phi_J(sigma)      = phi_0 (1 - f) + phi_mu f - delta / (1 + sigma / sigma_r)
    f(sigma)          = exp(-(sigma_star / sigma)^beta)

f is the fraction of frictional contacts (0 at rest, 1 at high stress). The last term of phi_J
is the short-range repulsion: below sigma_r it holds the particles apart, so they jam as if
larger (phi_J lowered by delta); above sigma_r it is pushed through and phi_J -> phi_0. The
rate law follows from gd(sigma) = sigma / (eta_f eta_r(sigma)); see :func:`stress_roots`.
A frictionless suspension is the f = 0 limit, phi_J = phi_0 - delta / (1 + sigma / sigma_r)
(:func:`frictionless_parameters`): its rows pin phi_0, delta and sigma_r in a joint fit.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

ONE_CURVE_MODELS = ("quadratic", "power_law", "cross", "carreau_yasuda")
STRESS_MODEL = "wyart_cates_stress"
MODEL_NAMES = (*ONE_CURVE_MODELS, STRESS_MODEL)
JAMMING_EXPONENT = 2.0  # eta_r ~ (1 - phi/phi_J)^-2 (Wyart & Cates 2014; Mari et al. 2014)


@dataclass(frozen=True)
class ModelSpec:
    """Name, parameter names (with units) and the formula of one law."""

    name: str
    parameter_names: tuple[str, ...]
    units: tuple[str, ...]
    formula: str


SPECS: dict[str, ModelSpec] = {
    "quadratic": ModelSpec(
        "quadratic",
        ("c0", "c1", "c2"),
        ("Pa s", "Pa s^2", "Pa s^3"),
        "eta = c0 + c1 gd + c2 gd^2",
    ),
    "power_law": ModelSpec("power_law", ("K", "n"), ("Pa s^n", "1"), "eta = K gd^(n - 1)"),
    "cross": ModelSpec(
        "cross",
        ("eta0", "eta_inf", "gd_c", "m"),
        ("Pa s", "Pa s", "1/s", "1"),
        "eta = eta0 + (eta_inf - eta0) (gd/gd_c)^m / (1 + (gd/gd_c)^m)",
    ),
    "carreau_yasuda": ModelSpec(
        "carreau_yasuda",
        ("eta0", "lam", "a", "n"),
        ("Pa s", "s", "1", "1"),
        "eta = eta0 [1 + (lam gd)^a]^((n - 1)/a)",
    ),
    STRESS_MODEL: ModelSpec(
        STRESS_MODEL,
        ("A", "phi_0", "phi_mu", "sigma_star", "beta", "delta", "sigma_r"),
        ("1", "1", "1", "Pa", "1", "1", "Pa"),
        "eta = eta_f A (1 - phi/phi_J(sigma))^-2, phi_J = phi_0 (1-f) + phi_mu f "
        "- delta/(1 + sigma/sigma_r), f = exp(-(sigma_star/sigma)^beta), gd = sigma/eta",
    ),
}


def _quadratic(gd: np.ndarray, c0: float, c1: float, c2: float) -> np.ndarray:
    return c0 + c1 * gd + c2 * gd * gd


def _power_law(gd: np.ndarray, K: float, n: float) -> np.ndarray:  # noqa: N803
    with np.errstate(divide="ignore"):
        return K * np.power(gd, n - 1.0)


def _cross(gd: np.ndarray, eta0: float, eta_inf: float, gd_c: float, m: float) -> np.ndarray:
    xm = np.power(gd / gd_c, m)
    # x^m / (1 + x^m) written to stay finite for huge x
    frac = np.where(np.isinf(xm), 1.0, xm / (1.0 + np.where(np.isinf(xm), 0.0, xm)))
    return eta0 + (eta_inf - eta0) * frac


def _carreau_yasuda(gd: np.ndarray, eta0: float, lam: float, a: float, n: float) -> np.ndarray:
    return eta0 * np.power(1.0 + np.power(lam * gd, a), (n - 1.0) / a)


RATE_LAWS: dict[str, Callable[..., np.ndarray]] = {
    "quadratic": _quadratic,
    "power_law": _power_law,
    "cross": _cross,
    "carreau_yasuda": _carreau_yasuda,
}


# ------------------------------------------------------- Wyart-Cates in stress space ----------


def frictional_fraction(sigma: np.ndarray, sigma_star: float, beta: float) -> np.ndarray:
    """f(sigma) = exp(-(sigma_star / sigma)^beta) (Singh et al. 2018): 0 at rest, 1 at high
    stress."""
    s = np.asarray(sigma, dtype=float)
    with np.errstate(divide="ignore", over="ignore"):
        return np.exp(-np.power(sigma_star / s, beta))


def jamming_fraction(sigma: np.ndarray, p: Mapping[str, float]) -> np.ndarray:
    """phi_J(sigma): frictionless phi_0 -> frictional phi_mu, lowered by the repulsion below
    sigma_r."""
    f = frictional_fraction(sigma, p["sigma_star"], p["beta"])
    s = np.asarray(sigma, dtype=float)
    return p["phi_0"] * (1.0 - f) + p["phi_mu"] * f - p["delta"] / (1.0 + s / p["sigma_r"])


def frictionless_parameters(p: Mapping[str, float]) -> dict[str, float]:
    """The law of the same suspension without friction (f = 0, Wyart & Cates 2014): phi_mu =
    phi_0 makes phi_J independent of f."""
    return {**p, "phi_mu": p["phi_0"]}


def relative_viscosity(sigma: np.ndarray, phi: np.ndarray | float, p: Mapping[str, float]):
    """eta_r(sigma, phi) = A (1 - phi/phi_J)^-2; +inf where phi >= phi_J (shear-jammed)."""
    gap = 1.0 - np.asarray(phi, dtype=float) / jamming_fraction(sigma, p)
    ok = gap > 0.0
    return np.where(ok, p["A"] * np.power(np.where(ok, gap, 1.0), -JAMMING_EXPONENT), np.inf)


def shear_rate_of_stress(
    sigma: np.ndarray, phi: float, p: Mapping[str, float], eta_f: float
) -> np.ndarray:
    """The flow curve gd(sigma) = sigma / (eta_f eta_r(sigma)) (0 where shear-jammed)."""
    return np.asarray(sigma, dtype=float) / (eta_f * relative_viscosity(sigma, phi, p))


def _stress_grid(
    gd: np.ndarray, phi: float, p: Mapping[str, float], eta_f: float, n: int
) -> tuple[np.ndarray, bool]:
    """Log grid of stresses holding every root of gd(sigma) = gd, cut where the law jams, and
    whether it jams (phi >= phi_J at some stress: shear jamming)."""
    scales = np.geomspace(1e-6, 1e6, 121) * np.sqrt(p["sigma_star"] * p["sigma_r"])
    eta_r = relative_viscosity(scales, phi, p)
    if not np.isfinite(eta_r[0]):
        raise ValueError(f"{STRESS_MODEL}: phi = {phi} is jammed at rest (phi >= phi_J(0))")
    lo = 0.5 * float(gd.min()) * eta_f * float(eta_r.min())
    finite = eta_r[np.isfinite(eta_r)]
    hi = 2.0 * float(gd.max()) * eta_f * float(finite.max())
    grid = np.geomspace(lo, max(hi, 4.0 * lo), n)
    jam = ~np.isfinite(relative_viscosity(grid, phi, p))
    if jam.any():  # shear jamming: the flow curve ends at the first jammed stress
        grid = grid[: max(int(np.argmax(jam)), 2)]
    return grid, bool(jam.any())


def _illinois(
    ln_rate: Callable[[np.ndarray], np.ndarray],
    lo: np.ndarray,
    hi: np.ndarray,
    target: np.ndarray,
    tol: float = 1e-13,
    max_iter: int = 200,
) -> np.ndarray:
    """Vectorised Illinois root of ln_rate(exp(x)) = target in brackets f(lo) < 0 <= f(hi)."""
    f_lo = ln_rate(np.exp(lo)) - target
    f_hi = ln_rate(np.exp(hi)) - target
    side = np.zeros(lo.shape, dtype=int)
    x = hi.copy()
    for _ in range(max_iter):
        denom = f_hi - f_lo
        x = np.where(denom > 0, (lo * f_hi - hi * f_lo) / np.where(denom > 0, denom, 1.0), hi)
        x = np.clip(x, lo, hi)
        fx = ln_rate(np.exp(x)) - target
        up = fx >= 0.0
        # Illinois: halve the stale end's value when the same end is replaced twice running
        f_lo = np.where(up & (side == 1), 0.5 * f_lo, f_lo)
        f_hi = np.where(~up & (side == -1), 0.5 * f_hi, f_hi)
        hi, f_hi = np.where(up, x, hi), np.where(up, fx, f_hi)
        lo, f_lo = np.where(up, lo, x), np.where(up, f_lo, fx)
        side = np.where(up, 1, -1)
        if np.all((np.abs(fx) < tol) | (hi - lo < tol)):
            break
    return x


def stress_roots(
    gd: np.ndarray,
    phi: float,
    p: Mapping[str, float],
    eta_f: float,
    n_grid: int = 600,
) -> tuple[np.ndarray, np.ndarray]:
    """Lowest and highest stress roots of gd(sigma) = gd (vectorised; gd > 0).

    Where gd(sigma) is monotone both are the one root. On an S-shaped flow curve
    (discontinuous thickening) a rate in the window has three roots; the lowest lies on the
    lower (rate ramped up from rest) and the highest on the upper stable branch, the middle one
    (dgd/dsigma < 0) is unstable under rate control and never returned. The bracket is the first
    grid point where the running maximum (lowest root) or, from the right, running minimum
    (highest root) of ln gd(sigma) reaches ln gd; the Illinois method refines it in ln sigma
    (vectorised here: scipy's elementwise solver costs ~1 ms per iteration in call overhead,
    too slow inside the least-squares loop). A shear-jamming curve (phi >= phi_J at some stress)
    has no upper branch: both returned roots are the lowest, and a rate above its maximum rate
    returns the stress of that maximum (the largest stress it carries while flowing).
    """
    gd = np.asarray(gd, dtype=float)
    grid, jams = _stress_grid(gd, phi, p, eta_f, n_grid)
    ln_s = np.log(grid)

    def ln_rate(x: np.ndarray) -> np.ndarray:
        with np.errstate(divide="ignore"):
            return np.log(shear_rate_of_stress(np.exp(x), phi, p, eta_f))

    lg = ln_rate(ln_s)
    target = np.log(gd)
    roots = []
    for run in (np.maximum.accumulate(lg), np.minimum.accumulate(lg[::-1])[::-1]):
        k = np.searchsorted(run, target, side="left")
        beyond = k >= grid.size
        k = np.clip(k, 1, grid.size - 1)
        x = _illinois(lambda s: ln_rate(np.log(s)), ln_s[k - 1], ln_s[k], target)
        roots.append(np.where(beyond, grid[int(np.argmax(lg))], np.exp(x)))
        if jams:  # a shear-jamming curve has no upper branch: one stable root
            return roots[0], roots[0]
    return roots[0], roots[1]


def stress_of_rate(
    gd: np.ndarray,
    phi: float,
    p: Mapping[str, float],
    eta_f: float,
    switch_rate: float = float("inf"),
) -> np.ndarray:
    """sigma(gd) of the single-valued rate law: the lowest root below ``switch_rate``, the
    highest at and above it (inf: the lower branch up to its end, then the jump up; 0: the upper
    branch everywhere). On a monotone flow curve the switch changes nothing."""
    gd = np.abs(np.asarray(gd, dtype=float))
    out = np.zeros_like(gd)
    pos = gd > 0.0
    if np.any(pos):
        low, high = stress_roots(gd[pos], phi, p, eta_f)
        out[pos] = np.where(gd[pos] < switch_rate, low, high)
    return out


def flow_curve_window(
    phi: float, p: Mapping[str, float], eta_f: float, n_grid: int = 3000
) -> tuple[float, float]:
    """(lowest, highest) rate with three roots (the S-shape's window); (nan, nan) if gd(sigma)
    is monotone or the law shear-jams (no upper branch)."""
    grid, jams = _stress_grid(np.array([1e-9, 1e9]), phi, p, eta_f, n_grid)
    if jams:
        return float("nan"), float("nan")
    lg = np.log(shear_rate_of_stress(grid, phi, p, eta_f))
    falls = np.flatnonzero(np.diff(lg) < 0.0)
    if falls.size == 0:
        return float("nan"), float("nan")
    top = float(np.exp(lg[: falls[0] + 1].max()))  # end of the lower branch
    bottom = float(np.exp(lg[falls[-1] + 1 :].min()))  # start of the upper branch
    return (bottom, top) if bottom < top else (float("nan"), float("nan"))


def stress_law_viscosity(
    gd: np.ndarray,
    p: Mapping[str, float],
    phi: float,
    eta_f: float,
    switch_rate: float = float("inf"),
) -> np.ndarray:
    """eta(gd) = sigma(gd) / gd of the stress law at one phi; eta(0) = the low-stress limit."""
    gd = np.abs(np.asarray(gd, dtype=float))
    sig = stress_of_rate(gd, phi, p, eta_f, switch_rate)
    rest = eta_f * float(relative_viscosity(np.array([1e-12 * p["sigma_r"]]), phi, p)[0])
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(gd > 0.0, sig / np.where(gd > 0.0, gd, 1.0), rest)


def evaluate(
    model: str, gd: np.ndarray, parameters: Mapping[str, float], context: Mapping[str, object]
) -> np.ndarray:
    """eta(gd) in Pa s of ``model``; ``context`` holds phi, fluid_viscosity_pa_s and
    branch_switch_rate_1_per_s (stress law only)."""
    if model not in SPECS:
        raise ValueError(f"unknown viscosity model {model!r}; known: {', '.join(MODEL_NAMES)}")
    names = SPECS[model].parameter_names
    missing = [n for n in names if n not in parameters]
    if missing:
        raise ValueError(f"model {model!r} lacks parameter(s) {', '.join(missing)}")
    gd = np.abs(np.asarray(gd, dtype=float))
    if model == STRESS_MODEL:
        for key in ("phi", "fluid_viscosity_pa_s"):
            if context.get(key) is None:
                raise ValueError(f"model {STRESS_MODEL!r} needs {key!r} in the law")
        switch = context.get("branch_switch_rate_1_per_s")
        return stress_law_viscosity(
            gd,
            {n: float(parameters[n]) for n in names},
            float(context["phi"]),  # type: ignore[arg-type]
            float(context["fluid_viscosity_pa_s"]),  # type: ignore[arg-type]
            float("inf") if switch is None else float(switch),  # type: ignore[arg-type]
        )
    return RATE_LAWS[model](gd, *[float(parameters[n]) for n in names])
