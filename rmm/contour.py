"""Wavenumber contour for the inverse transform over k (rmm.md, "Inverse transform over k").

A free plate has poles (Lamb modes) and no branch points, so the real-axis integral over
k >= 0 is deformed below the poles: k = t - i delta sin(pi t / K1) on t in [0, K1], then
the real axis on [K1, K2]. Both pieces use composite Gauss-Legendre panels.

K1 = k1_factor * max(|w| / c_min, k_flex) with c_min = 0.8 min(c_s) (below every Rayleigh
speed for nu >= 0) and k_flex = (m |w|^2 / D_slip)^(1/4) the flexural wavenumber of the
fully slipping stack (the largest flexural wavenumber any interface state can give);
K2 = k2_factor / h_min (the field of the thinnest layer next to the load has decayed by
exp(-k2_factor)). delta = min(delta_per_thickness / H, K1 / (2 pi)): the cap keeps the
contour above the evanescent flexural pole, which for a complex frequency w = w_r + i eps
(blast synthesis) rotates into the fourth quadrant.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rmm.plate import Plate

PANEL = 8  # Gauss-Legendre nodes per panel


@dataclass(frozen=True)
class ContourSpec:
    """Numerical parameters of the k-integration (dimensionless factors)."""

    dip_nodes: int = 320
    tail_nodes: int = 320
    delta_per_thickness: float = 0.2
    k1_factor: float = 1.5
    k2_factor: float = 20.0

    def __post_init__(self) -> None:
        if self.dip_nodes < PANEL or self.tail_nodes < PANEL:
            raise ValueError(f"contour node counts must be >= {PANEL}")
        if not self.delta_per_thickness > 0:
            raise ValueError("delta_per_thickness must be > 0")
        if not self.k1_factor > 1.0:
            raise ValueError("k1_factor must be > 1")
        if not self.k2_factor > 0:
            raise ValueError("k2_factor must be > 0")


def _round_panel(n: int) -> int:
    return PANEL * max(1, int(np.ceil(n / PANEL)))


GRADED = 6  # geometric panels that replace the first uniform panel of the dipped segment


def _composite_gauss(
    a: np.ndarray, b: np.ndarray, n: int, graded: int = 0
) -> tuple[np.ndarray, np.ndarray]:
    """Nodes/weights (F, n) of composite Gauss-Legendre on [a, b] (arrays of shape (F,)).

    ``graded`` > 0 splits the first panel into that many panels shrinking geometrically
    (by 2) towards a: it resolves a pole close to k = 0, e.g. the extensional pole
    k ~ i eps / c at the complex frequency w = i eps of the blast synthesis.
    """
    n_panels = n // PANEL
    x, w = np.polynomial.legendre.leggauss(PANEL)
    edges = np.linspace(0.0, 1.0, n_panels + 1)
    if graded:
        first = edges[1] * 0.5 ** np.arange(graded - 1, -1, -1)
        edges = np.concatenate([[0.0], first, edges[2:]])
    lo = edges[:-1, None]
    hi = edges[1:, None]
    u = (0.5 * (hi - lo) * x[None, :] + 0.5 * (hi + lo)).ravel()
    wu = (0.5 * (hi - lo) * w[None, :]).ravel()
    span = (b - a)[:, None]
    return a[:, None] + span * u[None, :], span * wu[None, :]


def _graded_tail(
    a: np.ndarray, b: np.ndarray, n_min: int, w_cap: float
) -> tuple[np.ndarray, np.ndarray]:
    """Gauss panels on [a, b] whose width is at most half their left edge (the integrand
    ~ 1/k e^(-k z) varies on the scale k) and at most w_cap (9 rad of k x at x_max), at
    least n_min panels; the same panel count for every frequency (widest panels split)."""
    edges_f = []
    for lo, hi in zip(a, b, strict=True):
        cap = min(w_cap, (hi - lo) / max(n_min, 1))
        e = [lo]
        while e[-1] < hi * (1 - 1e-12):
            e.append(min(e[-1] + min(0.5 * e[-1], cap), hi))
        edges_f.append(e)
    n_p = max(len(e) - 1 for e in edges_f)
    for e in edges_f:
        while len(e) - 1 < n_p:
            w = np.diff(e)
            i = int(np.argmax(w))
            e.insert(i + 1, 0.5 * (e[i] + e[i + 1]))
    edges = np.array(edges_f)  # (F, n_p + 1)
    x, w = np.polynomial.legendre.leggauss(PANEL)
    lo = edges[:, :-1, None]
    hi = edges[:, 1:, None]
    k = (0.5 * (hi - lo) * x + 0.5 * (hi + lo)).reshape(len(a), -1)
    wk = (0.5 * (hi - lo) * w).reshape(len(a), -1)
    return k, wk


def contour_limits(plate: Plate, omega: np.ndarray, spec: ContourSpec):
    """K1, K2, delta (arrays over frequencies) for the given plate."""
    aw = np.abs(np.asarray(omega, dtype=complex))
    cmin = 0.8 * min(lay.cs for lay in plate.layers)
    kflex = (plate.mass_per_area * aw**2 / plate.bending_stiffness_slipping()) ** 0.25
    k1 = spec.k1_factor * np.maximum(aw / cmin, kflex)
    k1 = np.maximum(k1, 1e-3 / plate.thickness)
    hmin = min(lay.thickness_m for lay in plate.layers)
    k2 = np.maximum(spec.k2_factor / hmin, 4.0 * k1)
    delta = np.minimum(spec.delta_per_thickness / plate.thickness, k1 / (2 * np.pi))
    return k1, k2, delta


def contour(
    plate: Plate, omega: np.ndarray, spec: ContourSpec, x_max: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:
    """Complex nodes k (F, n) and weights dk (F, n) of the contour for each frequency.

    The real tail is split into [K1, 2 K1] (half of ``tail_nodes``, resolves the poles
    just left of K1) and [2 K1, K2] with graded panels (see ``_graded_tail``); when the
    result is to be synthesised at |x| <= x_max one 8-node panel spans at most 9 rad of k x.
    """
    omega = np.atleast_1d(np.asarray(omega))
    k1, k2, delta = contour_limits(plate, omega, spec)
    n1 = _round_panel(spec.dip_nodes)
    n_near = _round_panel(spec.tail_nodes // 2)
    n_far = _round_panel(spec.tail_nodes - n_near)
    t, wt = _composite_gauss(np.zeros_like(k1), k1, n1, graded=GRADED)
    arg = np.pi * t / k1[:, None]
    k_dip = t - 1j * delta[:, None] * np.sin(arg)
    w_dip = wt * (1.0 - 1j * delta[:, None] * np.cos(arg) * np.pi / k1[:, None])
    k_near, w_near = _composite_gauss(k1, 2 * k1, n_near)
    k_far, w_far = _graded_tail(2 * k1, k2, n_far // PANEL, 9.0 / x_max if x_max > 0 else np.inf)
    k = np.concatenate([k_dip, k_near.astype(complex), k_far.astype(complex)], axis=1)
    w = np.concatenate([w_dip, w_near.astype(complex), w_far.astype(complex)], axis=1)
    return k, w
