"""Closed-form viscosity laws eta(gd) shared by the fit (:mod:`stf.fit`) and the loader
(:mod:`stf.law`).

Every law maps a shear rate gd (1/s, its magnitude is used) to a viscosity eta (Pa s):

- ``quadratic``: eta = c0 + c1 gd + c2 gd^2 (the original study's least-squares polynomial).
- ``power_law``: eta = K gd^(n - 1) (Ostwald-de Waele; n > 1 thickens).
- ``cross``: eta = eta0 + (eta_inf - eta0) x^m / (1 + x^m), x = gd / gd_c
  (Cross, J. Colloid Sci. 20, 417, 1965, written with gd_c = 1/lambda; eta_inf > eta0 thickens).
- ``carreau_yasuda``: eta = eta0 [1 + (lam gd)^a]^((n - 1) / a)
  (Yasuda, Armstrong & Cohen, Rheol. Acta 20, 163, 1981, with the infinite-shear plateau set to
  zero: a thickening fluid has none; n > 1 thickens).
- ``wyart_cates``: stress-controlled eta(sigma) = eta_f (1 - phi / phi_J(sigma))^-2,
  phi_J = f phi_mu + (1 - f) phi_0, f = 1 - exp(-sigma / sigma_star)
  (Wyart & Cates, PRL 112, 098302, 2014). ``f`` is the fraction of frictional contacts and
  rises from 0 to 1 with stress. The rate law follows from sigma = eta(sigma) gd, which has
  one root or, in the discontinuous-thickening window, three; see :func:`wyart_cates_stress`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

MODEL_NAMES = ("quadratic", "power_law", "cross", "carreau_yasuda", "wyart_cates")
BRANCHES = ("lower", "upper")


@dataclass(frozen=True)
class ModelSpec:
    """Name, parameter names (with units) and the rate-space formula of one law."""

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
    "wyart_cates": ModelSpec(
        "wyart_cates",
        ("phi_0", "phi_mu", "sigma_star"),
        ("1", "1", "Pa"),
        "eta = eta_f (1 - phi/phi_J(sigma))^-2, phi_J = f phi_mu + (1-f) phi_0, "
        "f = 1 - exp(-sigma/sigma_star), sigma = eta gd",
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


# ---------------------------------------------------------------- Wyart-Cates -----------------


def frictional_fraction(sigma: np.ndarray, sigma_star: float) -> np.ndarray:
    """f(sigma) = 1 - exp(-sigma / sigma_star) (Wyart & Cates 2014), 0 at rest, 1 at high stress."""
    return -np.expm1(-np.asarray(sigma, dtype=float) / sigma_star)


def wyart_cates_viscosity_of_stress(
    sigma: np.ndarray, phi_0: float, phi_mu: float, sigma_star: float, phi: float, eta_f: float
) -> np.ndarray:
    """eta(sigma) = eta_f (1 - phi/phi_J)^-2; +inf where phi >= phi_J (shear-jammed)."""
    f = frictional_fraction(sigma, sigma_star)
    phi_j = f * phi_mu + (1.0 - f) * phi_0
    gap = 1.0 - phi / phi_j
    with np.errstate(divide="ignore"):
        return np.where(gap > 0.0, eta_f / np.square(np.where(gap > 0.0, gap, 1.0)), np.inf)


def jamming_stress(phi_0: float, phi_mu: float, sigma_star: float, phi: float) -> float:
    """Stress above which phi >= phi_J(sigma) (shear jamming); inf if phi < phi_mu."""
    if phi < phi_mu or phi_0 <= phi_mu:
        return float("inf")
    f_jam = (phi_0 - phi) / (phi_0 - phi_mu)  # phi_J(sigma) = phi
    if f_jam <= 0.0:
        return 0.0
    return float(-sigma_star * np.log1p(-f_jam)) if f_jam < 1.0 else float("inf")


def wyart_cates_max_rate(
    phi_0: float, phi_mu: float, sigma_star: float, phi: float, eta_f: float, n_grid: int = 4000
) -> tuple[float, float]:
    """(largest flowing rate, its stress) of a shear-jamming law (phi >= phi_mu); (inf, inf) if
    the suspension flows at every rate."""
    s_jam = jamming_stress(phi_0, phi_mu, sigma_star, phi)
    if not np.isfinite(s_jam):
        return float("inf"), float("inf")
    grid = np.geomspace(s_jam * 1e-12, s_jam * (1.0 - 1e-12), n_grid)
    rate = grid / wyart_cates_viscosity_of_stress(grid, phi_0, phi_mu, sigma_star, phi, eta_f)
    k = int(np.argmax(rate))
    return float(rate[k]), float(grid[k])


def _wc_bounds(phi_0: float, phi_mu: float, sigma_star: float, phi: float, eta_f: float):
    """Viscosity limits eta(sigma -> 0), eta(sigma -> inf) and the jamming stress."""
    eta_lo = eta_f / (1.0 - phi / phi_0) ** 2 if phi < phi_0 else np.inf
    eta_hi = eta_f / (1.0 - phi / phi_mu) ** 2 if phi < phi_mu else np.inf
    return eta_lo, eta_hi, jamming_stress(phi_0, phi_mu, sigma_star, phi)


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


def wyart_cates_stress(
    gd: np.ndarray,
    phi_0: float,
    phi_mu: float,
    sigma_star: float,
    phi: float,
    eta_f: float,
    branch: str = "lower",
    n_grid: int = 2000,
) -> np.ndarray:
    """Stress sigma(gd) solving sigma = eta(sigma) gd on the chosen branch (vectorised).

    ``sigma / eta(sigma)`` is the flow curve gd_m(sigma), single-valued in sigma. In the
    discontinuous-thickening window gd_m is not monotonic and a rate has three roots:
    ``branch="lower"`` takes the lowest-stress root (the branch reached by ramping the rate up
    from rest, always on a stable, dgd/dsigma > 0 part of the curve; the rate law then jumps to
    the upper branch where the lower one ends); ``branch="upper"`` takes the highest root. The
    bracket is found on a log grid of ``n_grid`` stresses (running maximum / minimum of gd_m),
    then refined by the Illinois (modified regula falsi) method in log sigma to ~1e-13. If
    phi >= phi_mu the suspension shear-jams at :func:`jamming_stress`; rates above the largest
    rate it can flow at return the stress at that maximum (stress-limited: it cannot carry more
    while flowing).
    """
    return wyart_cates_stresses(gd, phi_0, phi_mu, sigma_star, phi, eta_f, (branch,), n_grid)[0]


def wyart_cates_stresses(
    gd: np.ndarray,
    phi_0: float,
    phi_mu: float,
    sigma_star: float,
    phi: float,
    eta_f: float,
    branches: tuple[str, ...] = BRANCHES,
    n_grid: int = 2000,
) -> list[np.ndarray]:
    """:func:`wyart_cates_stress` for several branches from one grid (one array per branch)."""
    bad = [b for b in branches if b not in BRANCHES]
    if bad:
        raise ValueError(f"wyart_cates branch must be one of {BRANCHES}, got {bad[0]!r}")
    gd = np.abs(np.asarray(gd, dtype=float))
    eta_lo, eta_hi, s_jam = _wc_bounds(phi_0, phi_mu, sigma_star, phi, eta_f)
    if not np.isfinite(eta_lo):
        raise ValueError(f"wyart_cates: phi = {phi} >= phi_0 = {phi_0}: jammed at rest")
    pos = gd > 0.0
    if not np.any(pos):
        return [np.zeros_like(gd) for _ in branches]
    g = gd[pos]
    # eta(sigma) lies between its two limits, so every root lies in [gd eta_min, gd eta_max]
    eta_min, eta_max = min(eta_lo, eta_hi), max(eta_lo, eta_hi)
    s_min = 0.5 * float(np.min(g)) * eta_min
    s_max = 2.0 * float(np.max(g)) * eta_max if np.isfinite(eta_max) else np.inf
    s_max = min(s_max, s_jam * (1.0 - 1e-12)) if np.isfinite(s_jam) else s_max
    if not np.isfinite(s_max):
        s_max = 1e6 * sigma_star + 2.0 * float(np.max(g)) * eta_lo
    s_max = max(s_max, 2.0 * s_min)
    grid = np.geomspace(s_min, s_max, n_grid)

    def ln_rate(s: np.ndarray) -> np.ndarray:
        eta = wyart_cates_viscosity_of_stress(s, phi_0, phi_mu, sigma_star, phi, eta_f)
        with np.errstate(divide="ignore"):
            return np.log(s) - np.log(eta)

    lg = ln_rate(grid)
    target = np.log(g)
    out = []
    for branch in branches:
        if branch == "lower":
            run = np.maximum.accumulate(lg)  # first grid point with gd_m >= gd
        else:
            run = np.minimum.accumulate(lg[::-1])[::-1]  # first point after which gd_m >= gd
        k = np.searchsorted(run, target, side="left")
        beyond = k >= n_grid  # rate above every rate the flow curve reaches
        k = np.clip(k, 1, n_grid - 1)
        sig = np.exp(_illinois(ln_rate, np.log(grid[k - 1]), np.log(grid[k]), target))
        if np.any(beyond):
            sig = np.where(beyond, grid[int(np.argmax(lg))], sig)
        res = np.zeros_like(gd)
        res[pos] = sig
        out.append(res)
    return out


def wyart_cates_rate_viscosity(
    gd: np.ndarray,
    phi_0: float,
    phi_mu: float,
    sigma_star: float,
    phi: float,
    eta_f: float,
    branch: str = "lower",
) -> np.ndarray:
    """eta(gd) = sigma(gd) / gd on the chosen branch; eta(0) = eta_f (1 - phi/phi_0)^-2."""
    gd = np.abs(np.asarray(gd, dtype=float))
    sig = wyart_cates_stress(gd, phi_0, phi_mu, sigma_star, phi, eta_f, branch)
    eta_lo = eta_f / (1.0 - phi / phi_0) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(gd > 0.0, sig / np.where(gd > 0.0, gd, 1.0), eta_lo)


def evaluate(
    model: str, gd: np.ndarray, parameters: Mapping[str, float], context: Mapping[str, object]
) -> np.ndarray:
    """eta(gd) in Pa s of ``model`` with ``parameters``; ``context`` holds phi, eta_f, branch."""
    if model not in SPECS:
        raise ValueError(f"unknown viscosity model {model!r}; known: {', '.join(MODEL_NAMES)}")
    names = SPECS[model].parameter_names
    missing = [n for n in names if n not in parameters]
    if missing:
        raise ValueError(f"model {model!r} lacks parameter(s) {', '.join(missing)}")
    values = [float(parameters[n]) for n in names]
    gd = np.abs(np.asarray(gd, dtype=float))
    if model == "wyart_cates":
        for key in ("phi", "fluid_viscosity_pa_s"):
            if context.get(key) is None:
                raise ValueError(f"model 'wyart_cates' needs {key!r} in the law")
        return wyart_cates_rate_viscosity(
            gd,
            *values,
            phi=float(context["phi"]),  # type: ignore[arg-type]
            eta_f=float(context["fluid_viscosity_pa_s"]),  # type: ignore[arg-type]
            branch=str(context.get("branch") or "lower"),
        )
    return RATE_LAWS[model](gd, *values)
