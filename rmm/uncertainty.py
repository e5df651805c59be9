"""Propagation of a viscosity law's parameter covariance to plate outputs by sampling.

A law object with a ``sample(n, seed)`` method (stf.law.ViscosityLaw: parameters drawn from
N(parameters, covariance)) gives n laws; each is run through the same plate computation
and the band is the 5 % and 95 % quantiles over the samples (linear interpolation; with
few samples this is close to the min and max).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np

QUANTILES = (0.05, 0.95)


def sample_laws(law, n: int, seed: int, field: str) -> list:
    """n laws drawn from ``law``'s parameter covariance; ValueError naming ``field`` if the
    law carries none."""
    if not hasattr(law, "sample") or getattr(law, "covariance", None) is None:
        raise ValueError(
            f"{field}: the law has no parameter covariance to sample from; set "
            "rmm.workflow.uncertainty.samples: 0"
        )
    return law.sample(n, seed=seed)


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
