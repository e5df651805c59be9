"""The steady window of a shear run: averages over it (:class:`SteadyWindow`), and the window
of a stress-controlled periodic run (:func:`periodic_stress_window`) and of a cone-plate run
(:func:`cone_plate_window`). Where a window starts is :func:`stf.analysis.steady_state`'s
(MSER) answer."""

from __future__ import annotations

import copy
import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from stf import analysis, units

#: the rate-fluctuation columns of a stress-controlled row (:func:`rate_fluctuations`)
RATE_FLUCTUATION_COLUMNS = [
    "shear_rate_rel_std",
    "rate_fraction_below_mean",
    "rate_fraction_above_mean",
    "rate_fraction_below_half_mean",
    "rate_fraction_above_twice_mean",
]


@dataclass(frozen=True)
class SteadyWindow:
    """Averages of a run's time series over its steady window (the rows from ``start`` on)."""

    series: pd.DataFrame
    start: int

    def mean(self, col: str) -> float:
        return float(self.series[col].to_numpy()[self.start :].mean())

    def err(self, col: str) -> float:
        """Blocking standard error of :meth:`mean`."""
        return float(analysis.block_standard_error(self.series[col].to_numpy()[self.start :])[0])

    def mean_err(self, col: str) -> tuple[float, float]:
        return self.mean(col), self.err(col)


def rate_fluctuations(rate: np.ndarray | None) -> dict[str, float]:
    """Fluctuations of the controlled shear rate over a stress-controlled run's steady window
    (``rate``: its samples, equally spaced in time, each the average over its output interval):
    the relative standard deviation std / mean, and the fractions of the window spent below and
    above the mean (0.5 each for symmetric noise; intermittent bursts put most of the time on
    one side) and below half / above twice the mean (the time spent jammed or flowing fast).
    ``None`` (rate control: the rate is imposed, a constant): zero for every column."""
    if rate is None:
        return dict.fromkeys(RATE_FLUCTUATION_COLUMNS, 0.0)
    mean = float(rate.mean())
    return {
        "shear_rate_rel_std": float(rate.std(ddof=1)) / mean if rate.size > 1 else 0.0,
        "rate_fraction_below_mean": float(np.mean(rate < mean)),
        "rate_fraction_above_mean": float(np.mean(rate > mean)),
        "rate_fraction_below_half_mean": float(np.mean(rate < 0.5 * mean)),
        "rate_fraction_above_twice_mean": float(np.mean(rate > 2.0 * mean)),
    }


def periodic_stress_window(
    spec: Mapping[str, Any],
    series: pd.DataFrame,
    rate_stats: analysis.SteadyStats,
    u: units.ReducedUnits,
) -> tuple[dict[str, Any], analysis.SteadyStats]:
    """A stress-controlled run over its steady window: the spec with the measured rate (and
    its blocking error) in place of the initial one and the viscosity's relative error, and
    the window's stress statistics.

    eta = <sigma> / <gd> (time averages over the window); the row's viscosity error
    combines the relative errors of both in quadrature (its degrees of freedom by
    :func:`stf.analysis.combined_dof`). If the window's mean stress
    is off the imposed one by more than ``stress_control.tolerance`` the spec's ``stress_held``
    is false and the window not stationary; with ``stress_control.off_stress`` = fail that
    raises a ValueError instead.
    """
    out = copy.deepcopy(dict(spec))
    stress = analysis.steady_state(
        series["strain"].to_numpy(),
        series["shear_stress_reduced"].to_numpy(),
        start_index=rate_stats.start_index,
        min_window=0.0,
    )
    tau = out["imposed_shear_stress_pa"]
    held = u.stress_to_pa(stress.mean)
    tolerance = out["stress_control"]["tolerance"]
    out["stress_held"] = abs(held / tau - 1.0) <= tolerance
    if not out["stress_held"] and out["stress_control"]["off_stress"] == "fail":
        raise ValueError(
            f"stress control did not hold {tau:g} Pa: steady-window mean {held:.4g} Pa is off by "
            f"more than periodic.stress_control.tolerance = {tolerance:g}"
        )
    rate = u.physical_rate(rate_stats.mean)
    out["shear_rate_1_per_s"] = rate
    out["shear_rate_err_1_per_s"] = u.physical_rate(rate_stats.stderr)
    relative = (stress.stderr / stress.mean, rate_stats.stderr / rate_stats.mean)
    out["viscosity_relative_err"] = math.hypot(*relative)
    out["viscosity_relative_err_dof"] = analysis.combined_dof(
        relative, (stress.stderr_dof, rate_stats.stderr_dof)
    )
    steady = rate_stats.stationary and stress.stationary and out["stress_held"]
    return out, dataclasses.replace(stress, stationary=steady)


def cone_plate_window(spec, series, u):
    """Steady-state statistics: of the stress (rate control) or of the cone's rate (stress
    control, whose stress is then averaged over the same window); checks signs and, under
    stress control, that the stress held within ``stress_tolerance``."""
    run = spec["run"]
    strain = series["strain"].to_numpy()
    stress = series["shear_stress_reduced"].to_numpy()
    kw = {"min_start": run["transient_strain"], "min_window": run["min_steady_strain"]}
    if spec["control"] == "rate":
        stats = analysis.steady_state(strain, stress, **kw)
        if stats.mean <= 0:
            raise ValueError(f"mean driving torque is not positive ({stats.mean:.4g}): wrong sign")
        return stats, stats
    omega = series["cone_omega_reduced"].to_numpy()
    rate_stats = analysis.steady_state(strain, omega, **kw)
    if rate_stats.mean <= 0:
        raise ValueError(
            f"stress-controlled cone turns the wrong way (mean Omega* {rate_stats.mean:.4g})"
        )
    stats = analysis.steady_state(strain, stress, start_index=rate_stats.start_index)
    imposed = u.stress_to_reduced(spec["imposed_shear_stress_pa"])
    off = stats.mean / imposed - 1.0
    if abs(off) > run["stress_tolerance"]:
        raise ValueError(
            f"stress control: measured {u.stress_to_pa(stats.mean):.4g} Pa is {100 * off:+.1f} % "
            f"off the imposed {spec['imposed_shear_stress_pa']:.4g} Pa over the steady window "
            f"(cone_plate.stress_tolerance {run['stress_tolerance']:.3g})"
        )
    return stats, rate_stats
