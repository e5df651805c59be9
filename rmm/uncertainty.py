"""Propagation of a viscosity law's parameter covariance to plate outputs by sampling.

A law object with a ``sample(n, seed)`` method (stf.law.ViscosityLaw: parameters drawn from
N(parameters, covariance)) gives n laws; each is run through the same plate computation
and the band is the 5 % and 95 % quantiles over the samples (linear interpolation; with
few samples this is close to the min and max).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping, Sequence

import numpy as np

QUANTILES = (0.05, 0.95)


def sample_laws(law, n: int, seed: int, field: str) -> list | None:
    """n laws drawn from ``law``'s parameter covariance; None (with a RuntimeWarning naming
    ``field``) if the law carries none, e.g. an inline law or a fit without covariance."""
    if not hasattr(law, "sample") or getattr(law, "covariance", None) is None:
        warnings.warn(
            f"{field}: the law has no parameter covariance; the uncertainty bands are NaN "
            "(rmm.workflow.uncertainty.samples: 0 turns them off)",
            RuntimeWarning,
            stacklevel=2,
        )
        return None
    return law.sample(n, seed=seed)


def nan_bands(template: Mapping[str, np.ndarray], keys: Sequence[str]) -> dict:
    """NaN ``{key}_lo``, ``{key}_hi`` columns shaped like ``template[key]``."""
    out: dict[str, np.ndarray] = {}
    for key in keys:
        nan = np.full(np.shape(template[key]), np.nan)
        out[f"{key}_lo"], out[f"{key}_hi"] = nan, nan.copy()
    return out


def bands(samples: Sequence[Mapping[str, np.ndarray]], keys: Sequence[str]) -> dict:
    """``{key}_lo``, ``{key}_hi``: quantiles QUANTILES over the samples of each column."""
    out: dict[str, np.ndarray] = {}
    for key in keys:
        stack = np.array([np.asarray(s[key], dtype=float) for s in samples])
        lo, hi = np.nanquantile(stack, QUANTILES, axis=0)
        out[f"{key}_lo"] = lo
        out[f"{key}_hi"] = hi
    return out


def sampled_runs(
    laws: Sequence, run: Callable[[object], Mapping[str, np.ndarray]]
) -> list[Mapping[str, np.ndarray]]:
    """``run(law)`` for every sampled law."""
    return [run(law) for law in laws]
