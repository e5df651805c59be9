"""The first- and third-harmonic response of an oscillatory run: the Fourier projection of the
total shear stress on the imposed strain gamma0 sin(omega t), cycle by cycle.

sigma(t) = gamma0 (G' sin(omega t) + G'' cos(omega t)) + higher odd harmonics, so over one
cycle of M equally spaced samples (phase theta_k = 2 pi k / M, exactly orthogonal)

    G'  = (2 / (M gamma0)) sum_k sigma_k sin(theta_k),
    G'' = (2 / (M gamma0)) sum_k sigma_k cos(theta_k)

and the n-th harmonic's amplitude I_n = (2 / M) |sum_k sigma_k exp(-i n theta_k)| (Hyun et al.,
Prog. Polym. Sci. 36, 1697, 2011: Fourier-transform rheology, I3/I1 the nonlinearity).
Means over the analysed cycles, errors their scatter std / sqrt(n_cycles).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class CycleModuli:
    """Per-cycle storage and loss moduli and third-harmonic ratio (the stress's units)."""

    storage: np.ndarray  #: G' of each cycle
    loss: np.ndarray  #: G'' of each cycle
    i3_over_i1: np.ndarray  #: I3 / I1 of each cycle

    @property
    def n_cycles(self) -> int:
        return int(self.storage.size)

    def mean_err(self, values: np.ndarray) -> tuple[float, float]:
        """Mean over cycles and its standard error std(ddof=1) / sqrt(n) (0 for one cycle)."""
        n = values.size
        err = float(np.std(values, ddof=1)) / math.sqrt(n) if n > 1 else 0.0
        return float(values.mean()), err

    @property
    def stationary(self) -> bool:
        """G' and G'' of the first and second halves of the cycles agree within
        :data:`HALVES_Z` combined errors (each half's scatter over its cycles)."""
        return halves_agree(self.storage) and halves_agree(self.loss)

    @property
    def loss_drift(self) -> float:
        """How far G'' moved over the run: :func:`halves_change` of the loss moduli."""
        return halves_change(self.loss)


#: the halves' means may differ by this many combined standard errors (the per-cycle values
#: are treated as independent: no blocking, unlike :func:`stf.analysis.two_halves_consistent`)
HALVES_Z = 3.0


def halves_agree(values: np.ndarray, z: float = HALVES_Z) -> bool:
    """Means of the first and second halves of the per-cycle ``values`` within ``z`` combined
    errors std / sqrt(n) (plus rounding); False with fewer than two cycles per half."""
    half = values.size // 2
    if half < 2:
        return False
    a, b = values[:half], values[half : 2 * half]
    err = math.hypot(np.std(a, ddof=1) / math.sqrt(half), np.std(b, ddof=1) / math.sqrt(half))
    return bool(abs(a.mean() - b.mean()) <= z * err + 1e-12 * np.abs(values).max())


def halves_change(values: np.ndarray) -> float:
    """(mean of the second half - mean of the first half) / mean of both, the halves of
    :func:`halves_agree`; NaN with fewer than one cycle per half or a zero mean."""
    half = values.size // 2
    if half < 1:
        return math.nan
    a, b = values[:half], values[half : 2 * half]
    mean = float(np.concatenate([a, b]).mean())
    return float(b.mean() - a.mean()) / mean if mean != 0.0 else math.nan


def harmonic(cycles: np.ndarray, order: int) -> tuple[np.ndarray, np.ndarray]:
    """Sine and cosine coefficients (2/M) sum sigma_k sin(n theta_k), (2/M) sum sigma_k
    cos(n theta_k) of each row of ``cycles`` (one cycle of M samples per row, theta_k = 2 pi k / M
    for the k-th sample, k = 0 at the cycle's start)."""
    m = cycles.shape[1]
    theta = 2.0 * math.pi * order * np.arange(m) / m
    return 2.0 / m * cycles @ np.sin(theta), 2.0 / m * cycles @ np.cos(theta)


def cycle_moduli(
    stress: np.ndarray, strain_amplitude: float, samples_per_cycle: int
) -> CycleModuli:
    """G', G'' and I3/I1 of each whole cycle of ``stress`` (samples at theta_k = 2 pi k / M from
    the first cycle's start, M = ``samples_per_cycle``; a trailing partial cycle is dropped)."""
    n = stress.size // samples_per_cycle
    if n < 1:
        raise ValueError(
            f"no whole cycle in {stress.size} samples of {samples_per_cycle} per cycle"
        )
    cycles = np.asarray(stress[: n * samples_per_cycle], float).reshape(n, samples_per_cycle)
    s1, c1 = harmonic(cycles, 1)
    s3, c3 = harmonic(cycles, 3)
    return CycleModuli(
        storage=s1 / strain_amplitude,
        loss=c1 / strain_amplitude,
        i3_over_i1=np.hypot(s3, c3) / np.hypot(s1, c1),
    )
