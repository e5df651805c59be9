"""Result rows of the micro runs: their columns, the flow columns every row shares
(:func:`flow_row`), and the table of the runs' ``summary.json`` rows (:func:`combine_rows`).

:data:`CORE_COLUMNS` start every micro table (periodic, cone-plate, YADE); :data:`ROW_COLUMNS`
are those of one periodic run's row (its ``summary.json``, a row of
``results/micro/periodic/viscosity_runs.csv``, and the YADE cross-check's rows).
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from typing import Any

import pandas as pd

from stf import analysis, units
from stf.io.json_files import read_row
from stf.run.steady import RATE_FLUCTUATION_COLUMNS

#: columns every micro table starts with (the fit, cone-plate, YADE and figures code against them)
CORE_COLUMNS = [
    "engine",
    "geometry",
    "state",
    "phi",
    "seed",
    "n_particles",
    "friction_coefficient",
    "shear_rate_1_per_s",
    "reduced_shear_rate",
    "shear_stress_pa",
    "shear_stress_err_pa",
    "viscosity_pa_s",
    "viscosity_err_pa_s",
    "relative_viscosity",
    "relative_viscosity_err",
    "reduced_stress",
    "reduced_stress_err",
    "stokes_number",
    "max_overlap",
    "strain_start",
    "strain_end",
    "contact_number",
    "contact_number_err",
    "frictional_fraction",
    "touching_fraction",
    "torque_n_m",
    "torque_err_n_m",
]


#: columns of one run's row (summary.json) and of results/micro/periodic/viscosity_runs.csv
ROW_COLUMNS = CORE_COLUMNS + [
    "control",
    "imposed_shear_stress_pa",
    "shear_rate_err_1_per_s",
    "normal_stress_difference_1_pa",
    "normal_stress_difference_2_pa",
    "particle_pressure_pa",
    "pair_relative_viscosity",
    "kinetic_energy",
    "stationary",
    "stress_held",
    "physical_stokes_number",
    "contact_model",
    "lubrication",
    "tangential_lubrication",
    "repulsion",
    "drag",
    "repulsion_force_n",
    "repulsion_length_m",
    "repulsion_form",
    "contact_stiffness_reduced",
    "lubrication_min_gap_a",
    "lubrication_max_gap_a",
    "timestep",
    "n_steps",
    "tau_int_samples",
    "relative_viscosity_err_dof",
    "shear_stress_xy_pa",
    "shear_stress_xy_err_pa",
    "shear_stress_yx_pa",
    "shear_stress_yx_err_pa",
    "spin_ratio",
    "spin_ratio_err",
    *RATE_FLUCTUATION_COLUMNS,
]
# Timings (wall_time_s, atom_steps_per_s) stay in each run's summary.json, not in the
# table, so that the same config gives the same table.


def finite(name: str, value: float) -> float:
    """``value`` if it is finite, else a ValueError naming it."""
    if not math.isfinite(value):
        raise ValueError(f"{name} is not finite ({value})")
    return value


def flow_row(
    spec: Mapping[str, Any],
    stats: analysis.SteadyStats,
    u: units.ReducedUnits,
    nm: units.RunNumerics,
    *,
    engine: str,
    geometry: str,
    phi: float,
    n_particles: int,
) -> dict[str, Any]:
    """The row columns every micro run shares: rate, stress, viscosity and their errors.

    ``stats`` is the steady-state mean of the reduced shear stress (solvent and one-body
    terms included); tau = stats.mean F0/a^2, eta = tau / gd, eta_r = eta / eta_f.
    """
    rate = float(spec["shear_rate_1_per_s"])
    tau = finite("shear stress", u.stress_to_pa(stats.mean))
    tau_err = u.stress_to_pa(stats.stderr)
    eta, eta_err = u.viscosity_pa_s(tau, rate), u.viscosity_pa_s(tau_err, rate)
    return {
        "engine": engine,
        "geometry": geometry,
        "state": spec["state"],
        "phi": phi,
        "seed": int(spec["seed"]),
        "n_particles": n_particles,
        "friction_coefficient": float(spec["interactions"]["friction_coefficient"]),
        "shear_rate_1_per_s": rate,
        "reduced_shear_rate": nm.reduced_rate,
        "shear_stress_pa": tau,
        "shear_stress_err_pa": tau_err,
        "viscosity_pa_s": eta,
        "viscosity_err_pa_s": eta_err,
        "relative_viscosity": u.relative_viscosity(eta),
        "relative_viscosity_err": u.relative_viscosity(eta_err),
        # Student's t of the run's own 95 % interval (a stress-controlled row: both errors')
        "relative_viscosity_err_dof": stats.stderr_dof,
        "reduced_stress": stats.mean,
        "reduced_stress_err": stats.stderr,
        "stokes_number": nm.stokes_number,
        # which runs share a force field: the repulsion's form and the contact stiffness
        # (linear: k_n; Hertz: the tangent stiffness at the target overlap; reduced, F0 / a)
        "repulsion_form": u.repulsion_form,
        "contact_stiffness_reduced": nm.contact_stiffness,
        "strain_start": stats.x_start,
        "strain_end": stats.x_end,
    }


def combine_rows(
    summaries: list[str | os.PathLike[str]], columns: list[str] = ROW_COLUMNS
) -> pd.DataFrame:
    """The combined table of ``columns`` from the runs' ``summary.json`` files (sorted)."""
    rows = []
    for path in summaries:
        data = read_row(path)
        rows.append({k: data[k] for k in columns})
    table = pd.DataFrame(rows, columns=columns)
    order = [c for c in ("control", "state", "phi", "seed", "shear_rate_1_per_s") if c in columns]
    return table.sort_values(order).reset_index(drop=True)
