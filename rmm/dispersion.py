"""Dispersion curves: zeros of the RMM node determinant vs Rayleigh-Lamb roots.

Rayleigh-Lamb functions of a free plate of thickness 2d, written without tangents:
symmetric (β²-k²)² cos(αd) sin(βd)/β + 4k² α sin(αd) cos(βd) = 0,
antisymmetric (β²-k²)² sin(αd)/α cos(βd) + 4k² β cos(αd) sin(βd) = 0
(real for real k whether α, β are real or imaginary). The RMM modes are the minima of
the smallest singular value of the row-equilibrated node matrix that reach ~0; the
potential basis is degenerate where α = 0 or β = 0 (k = k_p, k_s), so roots there are
discarded.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from rmm.plate import Layer, Plate
from rmm.system import smallest_singular_value


def _sinc(z):
    return np.sinc(z / np.pi)


def rayleigh_lamb(k, omega: float, layer: Layer, thickness: float, symmetric: bool):
    """Rayleigh-Lamb function (real) of a single free plate."""
    k = np.asarray(k, dtype=complex)
    d = 0.5 * thickness
    a = np.sqrt(omega**2 / layer.cp**2 - k**2 + 0j)
    b = np.sqrt(omega**2 / layer.cs**2 - k**2 + 0j)
    q = (b * b - k * k) ** 2
    if symmetric:
        v = q * np.cos(a * d) * _sinc(b * d) * d + 4 * k * k * a * np.sin(a * d) * np.cos(b * d)
    else:
        v = q * _sinc(a * d) * d * np.cos(b * d) + 4 * k * k * b * np.cos(a * d) * np.sin(b * d)
    return v.real


def rayleigh_lamb_roots(
    omega: float, layer: Layer, thickness: float, k_max: float, n_scan: int = 4000
) -> list[tuple[float, str]]:
    """Real roots k in (0, k_max] with their family (``symmetric``/``antisymmetric``)."""
    grid = np.linspace(1e-6 * k_max, k_max, n_scan)
    out = []
    for sym, name in ((True, "symmetric"), (False, "antisymmetric")):
        v = rayleigh_lamb(grid, omega, layer, thickness, sym)
        for i in np.nonzero(np.sign(v[1:]) != np.sign(v[:-1]))[0]:
            r = brentq(
                rayleigh_lamb, grid[i], grid[i + 1], args=(omega, layer, thickness, sym), xtol=1e-12
            )
            out.append((float(r), name))
    return sorted(out)


def determinant_roots(
    plate: Plate, omega: float, k_max: float, n_scan: int = 1500, threshold: float = 1e-8
) -> list[float]:
    """Real wavenumbers where sigma_min of the node matrix vanishes (free modes)."""
    grid = np.linspace(1e-4 * k_max, k_max, n_scan)
    s = smallest_singular_value(plate, omega, grid + 0j)
    special = []
    for lay in plate.layers:
        special += [omega / lay.cp, omega / lay.cs]
    roots = []
    for i in range(1, n_scan - 1):
        if not (s[i] <= s[i - 1] and s[i] <= s[i + 1]):
            continue
        res = minimize_scalar(
            lambda kk: smallest_singular_value(plate, omega, np.array([kk + 0j]))[0],
            bounds=(grid[i - 1], grid[i + 1]),
            method="bounded",
            options={"xatol": 1e-12 * k_max},
        )
        if res.fun < threshold:  # O(1e-3) away from a mode, O(1e-15) on it
            if all(abs(res.x / ks - 1) > 1e-5 for ks in special):
                roots.append(float(res.x))
    return roots
