"""Steady-state statistics of a time series (stress, torque, contact number, ...).

Engine- and geometry-agnostic: the periodic LAMMPS runs, the cone-plate torque series and
the YADE stress series all go through :func:`steady_state`.

1. Start-up transient: the first ``min_start`` units of the abscissa (strain) are always
   discarded; the start then moves to the MSER-5 truncation point (White 1997) and is checked
   by a two-halves stationarity test (the means of the first and second half of the window
   agree within ``z`` combined standard errors, each from block averaging), advancing further
   if the test fails.
2. Mean and standard error of the mean by the blocking method (Flyvbjerg & Petersen,
   J. Chem. Phys. 91, 461, 1989): the standard error of block means is computed while the
   block length doubles; the value on the plateau is taken (the first level whose successor
   does not exceed it by more than its own uncertainty), never less than the naive one.
3. The integrated autocorrelation time (Sokal's automatic window, Madras & Sokal, J. Stat.
   Phys. 50, 109, 1988) is reported as a cross-check: SE^2 ~ var tau_int / N.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any, TypedDict, Unpack

import numpy as np

#: fewest blocks a blocking level may have to be used for the standard error
MIN_BLOCKS = 8


@dataclass(frozen=True)
class SteadyStats:
    """Steady-state mean of a series and its uncertainty."""

    mean: float
    stderr: float  #: standard error of the mean (blocking)
    std: float  #: standard deviation of the samples in the window
    n_samples: int
    tau_int: float  #: integrated autocorrelation time, in samples
    start_index: int  #: first sample of the steady window
    x_start: float  #: abscissa (strain) at the start of the window
    x_end: float  #: abscissa at the end of the window
    stationary: bool  #: the two-halves test passed at x_start
    block_size: int  #: block length (samples) of the chosen blocking level

    def as_dict(self) -> dict[str, float | int | bool]:
        return asdict(self)


def _as_array(values: Sequence[float] | np.ndarray) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1:
        raise ValueError("expected a one-dimensional series")
    if not np.all(np.isfinite(arr)):
        raise ValueError("series contains NaN or inf")
    return arr


def blocking_levels(values: Sequence[float] | np.ndarray) -> list[tuple[int, int, float, float]]:
    """(block size, number of blocks, standard error, its uncertainty) for every level of
    the blocking transformation with at least :data:`MIN_BLOCKS` blocks.

    SE_k = std(block means, ddof=1) / sqrt(n_k); uncertainty SE_k / sqrt(2 (n_k - 1)).
    """
    x = _as_array(values)
    levels: list[tuple[int, int, float, float]] = []
    size = 1
    while True:
        n_blocks = x.size // size
        if n_blocks < MIN_BLOCKS:
            break
        means = x[: n_blocks * size].reshape(n_blocks, size).mean(axis=1)
        se = float(np.std(means, ddof=1) / math.sqrt(n_blocks))
        levels.append((size, n_blocks, se, se / math.sqrt(2.0 * (n_blocks - 1))))
        size *= 2
    return levels


def block_standard_error(values: Sequence[float] | np.ndarray) -> tuple[float, int]:
    """Standard error of the mean by blocking and the block size used.

    The plateau is the first level k with SE_{k+1} <= SE_k + dSE_k; if the standard
    error keeps growing (correlations longer than the series allows to resolve), the
    largest value over the levels is returned (a conservative lower bound).
    """
    x = _as_array(values)
    if x.size < 2:
        raise ValueError("need at least two samples for a standard error")
    levels = blocking_levels(x)
    if not levels:
        return float(np.std(x, ddof=1) / math.sqrt(x.size)), 1
    for (size, _n, se, dse), (_s2, _n2, se_next, _d2) in zip(levels, levels[1:], strict=False):
        if se_next <= se + dse:
            return max(se, levels[0][2]), size
    best = max(levels, key=lambda lev: lev[2])
    return best[2], best[0]


def integrated_autocorrelation_time(values: Sequence[float] | np.ndarray, c: float = 5.0) -> float:
    """tau_int = 1 + 2 sum_t rho(t), summed up to Sokal's window M >= c tau_int(M).

    Convention: var(mean) = var(x) tau_int / N (tau_int = 1 for uncorrelated data).
    """
    x = _as_array(values)
    n = x.size
    if n < 4:
        return 1.0
    d = x - x.mean()
    var = float(np.dot(d, d) / n)
    if var == 0.0:
        return 1.0
    nfft = 1 << (2 * n - 1).bit_length()
    f = np.fft.rfft(d, nfft)
    acf = np.fft.irfft(f * np.conj(f), nfft)[:n] / (n * var)
    tau = 1.0
    for m in range(1, n):
        tau += 2.0 * acf[m]
        if m >= c * tau:
            break
    return max(tau, 1.0)


def two_halves_consistent(values: Sequence[float] | np.ndarray, z: float = 3.0) -> bool:
    """Stationarity test: means of the two halves agree within z combined block errors."""
    x = _as_array(values)
    half = x.size // 2
    if half < 2:
        return False
    a, b = x[:half], x[half : 2 * half]
    ea, _ = block_standard_error(a)
    eb, _ = block_standard_error(b)
    return abs(a.mean() - b.mean()) <= z * math.hypot(ea, eb) + 1e-300


def mser_truncation(
    values: Sequence[float] | np.ndarray, batch: int = 5, max_fraction: float = 0.5
) -> int:
    """Truncation index of the MSER-5 rule (White, Simulation 69, 323, 1997).

    On batch means of ``batch`` samples, d* minimises var(x[d:]) / (n - d), i.e. the squared
    standard error of the mean of the retained series, over d <= max_fraction n.
    """
    x = _as_array(values)
    nb = x.size // batch
    if nb < 4:
        return 0
    means = x[: nb * batch].reshape(nb, batch).mean(axis=1)
    # suffix sums give mean and variance of means[d:] for every d in O(n)
    rev = means[::-1]
    csum = np.cumsum(rev)[::-1]
    csq = np.cumsum(rev**2)[::-1]
    count = np.arange(nb, 0, -1, dtype=float)
    mean = csum / count
    var = np.maximum(csq / count - mean**2, 0.0)
    crit = var / count
    last = max(1, int(max_fraction * nb))
    return int(np.argmin(crit[:last])) * batch


def detect_start(
    x: Sequence[float] | np.ndarray,
    values: Sequence[float] | np.ndarray,
    *,
    min_start: float = 1.0,
    min_window: float = 1.0,
    step: float | None = None,
    z: float = 3.0,
) -> tuple[int, bool]:
    """Index where the steady state starts and whether it passed the stationarity test.

    The start is the later of ``min_start`` and the MSER-5 truncation point of the series
    after ``min_start`` (limited so that ``min_window`` remains). If the window then fails
    :func:`two_halves_consistent`, the start is advanced in steps of ``step`` (default: a
    tenth of the span after ``min_start``) while ``min_window`` remains; if no start passes,
    the MSER start is returned with ``False``.
    """
    xa = _as_array(x)
    va = _as_array(values)
    if xa.size != va.size:
        raise ValueError("abscissa and values differ in length")
    # one sampling interval of slack: averaged samples sit mid-interval
    slack = float(np.median(np.diff(xa))) if xa.size > 1 else 0.0
    if xa.size == 0 or xa[-1] - min_start < min_window - slack - 1e-12:
        end = xa[-1] if xa.size else float("nan")
        raise ValueError(
            f"steady window too short: series ends at {end:.3g}, needs "
            f"{min_start:.3g} transient + {min_window:.3g} steady"
        )
    first = int(np.searchsorted(xa, min_start - 1e-12))
    latest = int(np.searchsorted(xa, xa[-1] - min_window + slack + 1e-12, side="right")) - 1
    latest = max(first, latest)
    span_fraction = (latest - first) / max(va.size - first, 1)
    mser = first + mser_truncation(va[first:], max_fraction=max(span_fraction, 0.0))
    mser = min(max(mser, first), latest)
    if va.size - mser >= 2 * MIN_BLOCKS and two_halves_consistent(va[mser:], z=z):
        return mser, True
    span = xa[-1] - xa[mser]
    step = step if step is not None else max((xa[-1] - min_start) / 10.0, 1e-12)
    start = xa[mser] + step
    while xa[-1] - start >= min_window - slack - 1e-12 and span > 0:
        idx = int(np.searchsorted(xa, start - 1e-12))
        if va.size - idx >= 2 * MIN_BLOCKS and two_halves_consistent(va[idx:], z=z):
            return idx, True
        start += step
    return mser, False


class Detection(TypedDict, total=False):
    """Keywords of :func:`detect_start` that :func:`steady_state` passes on (defaults there)."""

    min_start: float
    min_window: float
    step: float | None
    z: float


def steady_state(
    x: Sequence[float] | np.ndarray,
    values: Sequence[float] | np.ndarray,
    *,
    start_index: int | None = None,
    **detection: Unpack[Detection],
) -> SteadyStats:
    """Steady-state mean and error of ``values`` sampled at abscissa ``x`` (e.g. strain).

    The window starts where :func:`detect_start` (with ``detection``) finds the transient over;
    ``start_index`` overrides that detection (use it to average a second series, e.g. the
    contact number, over the window found for the stress; only ``z`` is used then).
    Raises ValueError if fewer than ``min_window`` units of x remain after the transient.
    """
    xa = _as_array(x)
    va = _as_array(values)
    if start_index is None:
        start_index, stationary = detect_start(xa, va, **detection)
    else:
        stationary = two_halves_consistent(va[start_index:], z=detection.get("z", 3.0))
    window = va[start_index:]
    if window.size < 2:
        raise ValueError("steady window holds fewer than two samples")
    se, block = block_standard_error(window)
    return SteadyStats(
        mean=float(window.mean()),
        stderr=float(se),
        std=float(np.std(window, ddof=1)),
        n_samples=int(window.size),
        tau_int=float(integrated_autocorrelation_time(window)),
        start_index=int(start_index),
        x_start=float(xa[start_index]),
        x_end=float(xa[-1]),
        stationary=bool(stationary),
        block_size=int(block),
    )


def rate_point(row: Mapping[str, Any]) -> dict[str, Any]:
    """The columns that name a point compared between two tables: state, shear rate (1/s)
    and reduced shear rate."""
    return {
        "state": row["state"],
        "shear_rate_1_per_s": float(row["shear_rate_1_per_s"]),
        "reduced_shear_rate": float(row["reduced_shear_rate"]),
    }


def ratio_error(a: float, da: float, b: float, db: float) -> float:
    """Standard error of a / b for independent a, b (first-order propagation)."""
    return abs(a / b) * math.hypot(da / a if a else 0.0, db / b if b else 0.0)
