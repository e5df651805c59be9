"""Profiles across the Couette gap and what they give: the solid fraction phi(y) (exact slices of
the spheres), the mean velocity v_x(y), the core line fitted over the central part of the gap
(:func:`core_line`: the core shear rate and the slip lengths) and the depletion layers
(:func:`depletion_thickness`).

Definitions (y_b, y_t: the walls' mean inner surfaces, H = y_t - y_b; stf.geometry.couette):

* core line: the least-squares line v_x = v0 + gd_core (y - y_b) through the binned profile over
  the central ``core_fraction`` of the gap;
* slip length b at the bottom wall: v_x(y) = gd_core (y - y_b + b_bottom), i.e. the core line
  extrapolated to the wall has the velocity gd_core b_bottom there (b_bottom = v0 / gd_core);
  at the top wall U - v_x(y) = gd_core (y_t - y + b_top). With U = gd H,
  b_bottom + b_top = U / gd_core - H, so eta_app = eta_core / (1 + 2 b / H), b their mean;
* depletion layer at a wall: the distance from its inner surface to the first bin (counted away
  from the wall) whose solid fraction of all spheres (suspension and wall) reaches
  ``fraction`` x the core's; 0 if the bin next to the surface does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def slab_volume(centres: np.ndarray, radii: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Volume of each sphere between the planes y = lo and y = hi:
    int pi (r^2 - (y - y_c)^2) dy over the overlap of [lo, hi] and [y_c - r, y_c + r]."""
    t0 = np.clip(lo - centres, -radii, radii)
    t1 = np.clip(hi - centres, -radii, radii)

    def primitive(t: np.ndarray) -> np.ndarray:
        return math.pi * (radii**2 * t - t**3 / 3.0)

    return primitive(t1) - primitive(t0)


def bin_edges(y_bottom: float, y_top: float, target_width: float, extra_bins: int) -> np.ndarray:
    """Bin edges that tile [y_b, y_t] exactly (width H / round(H / ``target_width``)), plus
    ``extra_bins`` of the same width beyond each surface."""
    n = max(1, round((y_top - y_bottom) / target_width))
    width = (y_top - y_bottom) / n
    return y_bottom + width * np.arange(-extra_bins, n + extra_bins + 1)


def solid_fraction_profile(
    centres: np.ndarray, radii: np.ndarray, edges: np.ndarray, area: float
) -> np.ndarray:
    """Solid fraction in each bin: the spheres' volume inside it over its volume."""
    return np.array(
        [
            slab_volume(centres, radii, lo, hi).sum() / (area * (hi - lo))
            for lo, hi in zip(edges[:-1], edges[1:], strict=True)
        ]
    )


def velocity_profile(
    centres: np.ndarray, vx: np.ndarray, edges: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Mean v_x of the sphere centres in each bin (NaN in an empty bin) and the counts."""
    index = np.digitize(centres, edges) - 1
    inside = (index >= 0) & (index < edges.size - 1)
    count = np.bincount(index[inside], minlength=edges.size - 1)
    total = np.bincount(index[inside], weights=vx[inside], minlength=edges.size - 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(count > 0, total / np.maximum(count, 1), np.nan), count


@dataclass(frozen=True)
class CoreLine:
    """The core line v_x = v0 + gd_core (y - y_b) and the slip lengths it gives (in a)."""

    core_rate: float
    v0: float
    slip_bottom: float
    slip_top: float

    @property
    def slip_length(self) -> float:
        """b: the mean of the two walls' slip lengths."""
        return 0.5 * (self.slip_bottom + self.slip_top)


def core_line(
    y: np.ndarray,
    vx: np.ndarray,
    y_bottom: float,
    y_top: float,
    wall_speed: float,
    core_fraction: float,
) -> CoreLine:
    """Least-squares core line through the profile points (``y``, ``vx``) (bin centres, NaN
    bins ignored) over the central ``core_fraction`` of the gap, and the slip lengths."""
    gap = y_top - y_bottom
    half = 0.5 * core_fraction * gap
    mid = 0.5 * (y_bottom + y_top)
    sel = (np.abs(y - mid) <= half + 1e-12) & np.isfinite(vx)
    if np.count_nonzero(sel) < 3:
        raise ValueError(
            f"core fit: {np.count_nonzero(sel)} profile bins in the central {core_fraction:g} "
            "of the gap (need 3; couette.profile_bin_a too coarse for this gap?)"
        )
    rate, v0 = np.polyfit(y[sel] - y_bottom, vx[sel], 1)
    if not rate > 0:
        raise ValueError(f"core shear rate {rate:.4g} is not positive: the core does not shear")
    return CoreLine(
        core_rate=float(rate),
        v0=float(v0),
        slip_bottom=float(v0 / rate),
        slip_top=float((wall_speed - (v0 + rate * gap)) / rate),
    )


def core_mean(
    values: np.ndarray, y: np.ndarray, y_bottom: float, y_top: float, core_fraction: float
) -> float:
    """Mean of a profile over the bins whose centres lie in the central ``core_fraction``."""
    half = 0.5 * core_fraction * (y_top - y_bottom)
    sel = np.abs(y - 0.5 * (y_bottom + y_top)) <= half + 1e-12
    return float(np.mean(values[sel]))


def depletion_thickness(
    edges: np.ndarray,
    phi: np.ndarray,
    y_wall: float,
    phi_core: float,
    fraction: float,
    bottom: bool,
) -> float:
    """Distance from the wall surface ``y_wall`` (a bin edge) to the nearest edge of the first
    bin, counted from the wall into the gap, whose solid fraction reaches ``fraction`` x
    ``phi_core``; 0 if the first bin does. Raises a ValueError if no bin does."""
    centres = 0.5 * (edges[:-1] + edges[1:])
    inside = centres > y_wall if bottom else centres < y_wall
    order = np.flatnonzero(inside)
    if not bottom:
        order = order[::-1]
    for k in order:
        if phi[k] >= fraction * phi_core:
            near = edges[k] if bottom else edges[k + 1]
            return round(float(abs(near - y_wall)), 9)  # whole bins: no rounding residue
    raise ValueError(f"no bin reaches {fraction:g} x the core solid fraction {phi_core:.4g}")
