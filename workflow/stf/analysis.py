"""Steady-state statistics of a time series (stress, torque, contact number, ...).

Engine- and geometry-agnostic: the periodic LAMMPS runs, the cone-plate torque series and
the YADE stress series all go through :func:`steady_state`.

1. Start-up transient: the first ``min_start`` units of the abscissa (strain) are always
   discarded; the start then moves to the MSER-5 truncation point (White 1997) and is checked
   by a two-halves stationarity test (:func:`two_halves_p_value`: Student's t of the halves'
   mean difference against the long-run variance pooled within the halves), advancing further
   if the test fails.
2. Mean and standard error of the mean from the long-run variance
   sigma^2 = lim n var(mean) (:func:`long_run_variance`): batch means (the blocking method of
   Flyvbjerg & Petersen, J. Chem. Phys. 91, 461, 1989) over blocks of ~3 integrated
   autocorrelation times (at least 8 blocks), corrected for the blocks' residual correlation
   by extrapolation over the block length (the estimate's bias is -gamma_1/b to first order,
   Song & Schmeiser, Oper. Res. 43, 1995: twice the rise from b to 2b is added), never below
   the naive one. Intervals use Student's t on the estimate's degrees of freedom
   (:func:`mean_interval`); tests/benchmarks/statistics_coverage.py measures their coverage
   on AR(1) series of known variance of the mean.
3. The integrated autocorrelation time (Sokal's automatic window, Madras & Sokal, J. Stat.
   Phys. 50, 109, 1988) sets the block length and is reported: SE^2 ~ var tau_int / N.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any, TypedDict, Unpack

import numpy as np
from scipy import stats as sps

#: fewest blocks the standard error's block length leaves
MIN_BLOCKS = 8
#: fewest blocks of twice that length, whose rise corrects the batch means' bias
MIN_CORRECTION_BLOCKS = 4
#: the block length is the largest power of two up to this many autocorrelation times
BLOCK_TAUS = 3.0
#: false-alarm rate of the two-halves stationarity test (two-sided)
STATIONARITY_ALPHA = 0.01
#: fewest independent samples n / tau_int a window must hold to be called stationary
MIN_EFFECTIVE_SAMPLES = 8.0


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
    stderr_dof: float  #: degrees of freedom of stderr (Student's t for its intervals)

    def as_dict(self) -> dict[str, float | int | bool]:
        return asdict(self)


def _as_array(values: Sequence[float] | np.ndarray) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1:
        raise ValueError("expected a one-dimensional series")
    if not np.all(np.isfinite(arr)):
        raise ValueError("series contains NaN or inf")
    return arr


def batch_variance(segments: Sequence[np.ndarray], size: int) -> tuple[float, float]:
    """Long-run variance by disjoint batch means of length ``size``, pooled over ``segments``
    (each about its own batch average), and its degrees of freedom sum (m_s - 1):
    size sum_s sum_j (M_sj - M_s)^2 / sum_s (m_s - 1) for the m_s batch means M_sj."""
    squares, dof = 0.0, 0
    for x in segments:
        count = x.size // size
        means = x[: count * size].reshape(count, size).mean(axis=1)
        squares += size * float(np.sum((means - means.mean()) ** 2))
        dof += count - 1
    return squares / dof, float(dof)


def block_length(segments: Sequence[np.ndarray]) -> int:
    """The largest power of two up to :data:`BLOCK_TAUS` integrated autocorrelation times of
    the series (the segments, each about its own mean, joined) that leaves at least
    :data:`MIN_BLOCKS` blocks, and two per segment."""
    tau = integrated_autocorrelation_time(np.concatenate([x - x.mean() for x in segments]))
    total = sum(x.size for x in segments)
    size = 1
    while (
        2 * size <= BLOCK_TAUS * tau
        and total // (2 * size) >= MIN_BLOCKS
        and min(x.size // (2 * size) for x in segments) >= 2
    ):
        size *= 2
    return size


def long_run_variance(*segments: Sequence[float] | np.ndarray) -> tuple[float, float, int]:
    """sigma^2 = lim n var(mean) of a stationary series (or pooled within ``segments``, each
    about its own mean), its degrees of freedom and the block length b (:func:`block_length`).

    The batch-means estimate V(b) (:func:`batch_variance`) is biased low by ~gamma_1 / b
    (gamma_1 = 2 sum_l l R(l); Song & Schmeiser, Oper. Res. 43, 1995), so the estimate is
    V(b) + 2 max(0, V(2b) - V(b)) (Richardson extrapolation to b -> infinity) with the degrees
    of freedom of V(2b), where 2b leaves :data:`MIN_CORRECTION_BLOCKS` blocks (two per
    segment); never below the pooled sample variance.
    """
    xs = [_as_array(v) for v in segments]
    if min(x.size for x in xs) < 2:
        raise ValueError("need at least two samples per segment for a standard error")
    size = block_length(xs)
    variance, dof = batch_variance(xs, size)
    coarse = [x.size // (2 * size) for x in xs]
    if sum(coarse) >= MIN_CORRECTION_BLOCKS and min(coarse) >= 2:
        rise, dof = batch_variance(xs, 2 * size)
        variance += 2.0 * max(0.0, rise - variance)
    naive = sum(float(np.sum((x - x.mean()) ** 2)) for x in xs) / sum(x.size - 1 for x in xs)
    return max(variance, naive), dof, size


def standard_error(values: Sequence[float] | np.ndarray) -> tuple[float, float, int]:
    """Standard error of the mean (:func:`long_run_variance`), its degrees of freedom and the
    block length."""
    x = _as_array(values)
    variance, dof, size = long_run_variance(x)
    return math.sqrt(variance / x.size), dof, size


def block_standard_error(values: Sequence[float] | np.ndarray) -> tuple[float, int]:
    """Standard error of the mean (:func:`standard_error`) and the block length used."""
    se, _dof, size = standard_error(values)
    return se, size


def t_quantile(coverage: float, dof: float) -> float:
    """Half-width of a two-sided ``coverage`` interval in standard errors: Student's t on
    ``dof`` degrees of freedom (the normal quantile for infinite ``dof``)."""
    return float(sps.t.ppf(0.5 + 0.5 * coverage, dof))


def combined_dof(errors: Sequence[float], dofs: Sequence[float]) -> float:
    """Degrees of freedom of sqrt(sum e_i^2), the quadrature sum of independent errors e_i with
    d_i degrees of freedom each (Welch-Satterthwaite): (sum e_i^2)^2 / sum (e_i^4 / d_i)."""
    e2 = np.square(np.asarray(errors, dtype=float))
    denominator = float(np.sum(np.square(e2) / np.asarray(dofs, dtype=float)))
    return float(np.sum(e2)) ** 2 / denominator if denominator > 0 else math.inf


def mean_interval(
    values: Sequence[float] | np.ndarray, coverage: float = 0.95
) -> tuple[float, float]:
    """Mean of ``values`` and the half-width of its two-sided ``coverage`` interval
    (t quantile on the standard error's degrees of freedom times :func:`standard_error`)."""
    x = _as_array(values)
    se, dof, _size = standard_error(x)
    return float(x.mean()), t_quantile(coverage, dof) * se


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


def two_halves_p_value(values: Sequence[float] | np.ndarray) -> float:
    """Two-sided p-value of "the two halves have one mean": t = (mean_2 - mean_1) /
    sqrt(sigma^2 (1/n_1 + 1/n_2)), sigma^2 the :func:`long_run_variance` pooled within the
    halves (each about its own mean, so a step between them does not inflate it), against
    Student's t on its degrees of freedom."""
    x = _as_array(values)
    half = x.size // 2
    if half < 2:
        return 0.0
    a, b = x[:half], x[half : 2 * half]
    variance, dof, _size = long_run_variance(a, b)
    spread = math.sqrt(variance * 2.0 / half)
    if spread == 0.0:
        return 1.0 if a.mean() == b.mean() else 0.0
    return float(2.0 * sps.t.sf(abs(b.mean() - a.mean()) / spread, dof))


def two_halves_consistent(
    values: Sequence[float] | np.ndarray, alpha: float = STATIONARITY_ALPHA
) -> bool:
    """Stationarity test: :func:`two_halves_p_value` is at least ``alpha`` (the false-alarm
    rate on a stationary series) and the window holds at least :data:`MIN_EFFECTIVE_SAMPLES`
    independent samples n / tau_int. Below that the halves cannot be told apart from a drift:
    a linear drift has n / tau_int = 6.85 whatever its length and noise-free (Sokal's window on
    its autocorrelation 1 - 3s + 2s^3 at lag s n closes at s = 0.73), while Sokal's estimate on
    a stationary AR(1) series of 8 independent samples falls below 8 in under 1 % of series."""
    x = _as_array(values)
    if x.size / integrated_autocorrelation_time(x) < MIN_EFFECTIVE_SAMPLES:
        return False
    return two_halves_p_value(x) >= alpha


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
    alpha: float = STATIONARITY_ALPHA,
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
    if va.size - mser >= 2 * MIN_BLOCKS and two_halves_consistent(va[mser:], alpha):
        return mser, True
    span = xa[-1] - xa[mser]
    step = step if step is not None else max((xa[-1] - min_start) / 10.0, 1e-12)
    start = xa[mser] + step
    while xa[-1] - start >= min_window - slack - 1e-12 and span > 0:
        idx = int(np.searchsorted(xa, start - 1e-12))
        if va.size - idx >= 2 * MIN_BLOCKS and two_halves_consistent(va[idx:], alpha):
            return idx, True
        start += step
    return mser, False


class Detection(TypedDict, total=False):
    """Keywords of :func:`detect_start` that :func:`steady_state` passes on (defaults there)."""

    min_start: float
    min_window: float
    step: float | None
    alpha: float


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
    contact number, over the window found for the stress; only ``alpha`` is used then).
    Raises ValueError if fewer than ``min_window`` units of x remain after the transient.
    """
    xa = _as_array(x)
    va = _as_array(values)
    if start_index is None:
        start_index, stationary = detect_start(xa, va, **detection)
    else:
        alpha = detection.get("alpha", STATIONARITY_ALPHA)
        stationary = two_halves_consistent(va[start_index:], alpha)
    window = va[start_index:]
    if window.size < 2:
        raise ValueError("steady window holds fewer than two samples")
    se, dof, block = standard_error(window)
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
        stderr_dof=float(dof),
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
