"""Stationary AR(1) series of known variance of the mean, and the coverage and false-alarm
rates of stf.analysis on them (tests/test_analysis_coverage.py and
tests/benchmarks/statistics_coverage.py)."""

from __future__ import annotations

import math

import numpy as np
from scipy.signal import lfilter

from stf import analysis


def coefficient(n: int, n_eff: float) -> float:
    """r of the AR(1) series of n samples holding n_eff = n / tau_int independent samples,
    tau_int = (1 + r) / (1 - r) (the convention var(mean) ~ var tau_int / n)."""
    tau_int = n / n_eff
    return (tau_int - 1.0) / (tau_int + 1.0)


def ar1(trials: int, n: int, r: float, rng: np.random.Generator) -> np.ndarray:
    """``trials`` stationary series x_i = r x_{i-1} + sqrt(1 - r^2) e_i of unit variance (rows)."""
    x0 = rng.standard_normal(trials)
    noise = rng.standard_normal((trials, n))
    series, _ = lfilter([math.sqrt(1.0 - r * r)], [1.0, -r], noise, axis=1, zi=(r * x0)[:, None])
    return series


def mean_variance(n: int, r: float) -> float:
    """Exact var(mean) of n samples of the unit-variance AR(1) series:
    (1/n) [(1 + r)/(1 - r) - 2 r (1 - r^n) / (n (1 - r)^2)]."""
    return ((1.0 + r) / (1.0 - r) - 2.0 * r * (1.0 - r**n) / (n * (1.0 - r) ** 2)) / n


def coverage(
    trials: int, n: int, n_eff: float, rng: np.random.Generator, level: float = 0.95
) -> tuple[float, float]:
    """Fraction of ``trials`` whose ``level`` interval (:func:`stf.analysis.mean_interval`)
    covers the true mean 0, and the median ratio of the stated to the true standard error."""
    r = coefficient(n, n_eff)
    true_se = math.sqrt(mean_variance(n, r))
    covered, ratios = 0, []
    for series in ar1(trials, n, r, rng):
        mean, half_width = analysis.mean_interval(series, level)
        covered += abs(mean) <= half_width
        ratios.append(analysis.standard_error(series)[0] / true_se)
    return covered / trials, float(np.median(ratios))


def plateau_error(x: np.ndarray, min_blocks: int = 8) -> float:
    """The previous steady-window error: blocking (Flyvbjerg & Petersen 1989) at the first
    level k of at least ``min_blocks`` blocks with SE_{k+1} <= SE_k + SE_k / sqrt(2 (n_k - 1)),
    else the largest SE; never below the naive error."""
    levels, size = [], 1
    while x.size // size >= min_blocks:
        count = x.size // size
        means = x[: count * size].reshape(count, size).mean(axis=1)
        se = float(np.std(means, ddof=1) / math.sqrt(count))
        levels.append((se, se / math.sqrt(2.0 * (count - 1))))
        size *= 2
    for (se, dse), (se_next, _) in zip(levels, levels[1:], strict=False):
        if se_next <= se + dse:
            return max(se, levels[0][0])
    return max(se for se, _ in levels)


def plateau_coverage(
    trials: int, n: int, n_eff: float, rng: np.random.Generator, z: float = 1.96
) -> float:
    """Coverage of +-z :func:`plateau_error` (the estimate before the bias correction and the
    t quantile) of the true mean."""
    series = ar1(trials, n, coefficient(n, n_eff), rng)
    return float(np.mean([abs(s.mean()) <= z * plateau_error(s) for s in series]))


def alarm_rate(
    trials: int, n: int, n_eff: float, rng: np.random.Generator, step: float = 0.0
) -> float:
    """Fraction of ``trials`` that :func:`stf.analysis.two_halves_consistent` flags as not
    stationary; ``step`` (process standard deviations) is added to the second half."""
    r = coefficient(n, n_eff)
    shift = np.where(np.arange(n) >= n // 2, step, 0.0)
    flagged = sum(not analysis.two_halves_consistent(s + shift) for s in ar1(trials, n, r, rng))
    return flagged / trials
