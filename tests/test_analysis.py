"""stf.analysis: transient detection and block-averaged errors on synthetic series."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stf import analysis


def ar1(n: int, rho: float, sigma: float, rng: np.random.Generator) -> np.ndarray:
    """Stationary AR(1) series x_t = rho x_{t-1} + sigma e_t (variance sigma^2/(1-rho^2))."""
    x = np.empty(n)
    x[0] = rng.normal(0.0, sigma / math.sqrt(1 - rho**2))
    noise = rng.normal(0.0, sigma, n)
    for t in range(1, n):
        x[t] = rho * x[t - 1] + noise[t]
    return x


def true_stderr(n: int, rho: float, sigma: float) -> float:
    """Asymptotic standard error of the mean of AR(1): sqrt(var tau_int / n)."""
    var = sigma**2 / (1 - rho**2)
    tau = (1 + rho) / (1 - rho)
    return math.sqrt(var * tau / n)


def test_block_error_of_white_noise_is_the_naive_error() -> None:
    rng = np.random.default_rng(1)
    x = rng.normal(3.0, 2.0, 4096)
    se, _ = analysis.block_standard_error(x)
    assert se == pytest.approx(2.0 / math.sqrt(4096), rel=0.2)
    assert analysis.integrated_autocorrelation_time(x) == pytest.approx(1.0, abs=0.3)


def test_block_error_of_correlated_series_matches_theory() -> None:
    """For AR(1) with rho = 0.9 the naive error is ~4.4x too small; blocking recovers it."""
    rho, sigma, n = 0.9, 1.0, 8192
    rng = np.random.default_rng(7)
    ratios, covered = [], 0
    for _ in range(40):
        x = ar1(n, rho, sigma, rng) + 5.0
        stats = analysis.steady_state(np.arange(n) / 1000.0, x, min_start=0.0, min_window=1.0)
        ratios.append(stats.stderr / true_stderr(n, rho, sigma))
        covered += abs(stats.mean - 5.0) <= 2 * stats.stderr
    assert np.median(ratios) == pytest.approx(1.0, abs=0.25)
    assert covered >= 32  # ~95 % nominal coverage of +-2 SE
    naive = np.std(x, ddof=1) / math.sqrt(n)
    assert stats.stderr > 3 * naive
    tau = analysis.integrated_autocorrelation_time(x)
    assert tau == pytest.approx((1 + rho) / (1 - rho), rel=0.35)


def test_transient_is_detected_and_excluded() -> None:
    """An exponential start-up transient lasting ~2 strain units is cut off."""
    rng = np.random.default_rng(3)
    strain = np.linspace(0.0, 8.0, 801)
    x = 10.0 + 30.0 * np.exp(-strain / 0.4) + ar1(strain.size, 0.5, 0.3, rng)
    stats = analysis.steady_state(strain, x, min_start=1.0, min_window=2.0)
    assert stats.stationary
    assert stats.x_start >= 1.0
    assert stats.x_end == pytest.approx(8.0)
    assert abs(stats.mean - 10.0) < 3 * stats.stderr + 0.02
    # averaging from strain 0 would be biased far beyond the error
    assert np.mean(x) - 10.0 > 10 * stats.stderr


def test_slow_transient_moves_the_start_beyond_the_first_strain_unit() -> None:
    strain = np.linspace(0.0, 10.0, 2001)
    rng = np.random.default_rng(11)
    x = 5.0 + 5.0 * np.exp(-strain / 0.8) + rng.normal(0.0, 0.05, strain.size)
    stats = analysis.steady_state(strain, x, min_start=1.0, min_window=2.0)
    assert stats.stationary
    assert stats.x_start > 2.0
    assert abs(stats.mean - 5.0) < 4 * stats.stderr + 1e-3


def test_too_short_a_window_and_nan_raise() -> None:
    strain = np.linspace(0.0, 1.8, 181)
    with pytest.raises(ValueError, match="steady window too short"):
        analysis.steady_state(strain, np.ones_like(strain), min_start=1.0, min_window=1.0)
    bad = np.ones(100)
    bad[40] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        analysis.steady_state(np.linspace(0, 5, 100), bad)


def test_drifting_series_is_flagged_not_stationary() -> None:
    strain = np.linspace(0.0, 5.0, 501)
    rng = np.random.default_rng(5)
    x = 1.0 + 2.0 * strain + rng.normal(0.0, 0.01, strain.size)
    stats = analysis.steady_state(strain, x, min_start=1.0, min_window=1.0)
    assert not stats.stationary


def test_ratio_error() -> None:
    assert analysis.ratio_error(10.0, 1.0, 2.0, 0.0) == pytest.approx(0.5)
    assert analysis.ratio_error(10.0, 0.0, 2.0, 0.2) == pytest.approx(0.5)
