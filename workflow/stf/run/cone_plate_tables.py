"""The cone-plate stage's two tables: the runs' rows (``results/micro/cone_plate/viscosity.csv``,
columns :data:`ROW_COLUMNS`) and their comparison with the periodic cell
(``consistency.csv``, :func:`consistency_table`)."""

from __future__ import annotations

import os

import numpy as np
import pandas as pd

from stf import analysis
from stf.run import rows as run_rows

#: the periodic table's core columns first, then the cone-plate ones
ROW_COLUMNS = run_rows.CORE_COLUMNS + [
    "control",
    "imposed_shear_stress_pa",
    "cone_torque_n_m",
    "cone_torque_err_n_m",
    "plate_torque_n_m",
    "plate_torque_err_n_m",
    "drag_torque_n_m",
    "stress_torque_n_m",
    "stress_torque_err_n_m",
    "cone_torque_reduced",
    "cone_torque_reduced_err",
    "plate_torque_reduced",
    "plate_torque_reduced_err",
    "drag_torque_reduced",
    "stress_torque_reduced",
    "stress_torque_reduced_err",
    "core_shear_rate_1_per_s",
    "core_shear_rate_err_1_per_s",
    "viscosity_core_pa_s",
    "viscosity_core_err_pa_s",
    "plate_slip_fraction",
    "plate_slip_fraction_err",
    "cone_slip_fraction",
    "cone_slip_fraction_err",
    "plate_slip_velocity_m_per_s",
    "cone_slip_velocity_m_per_s",
    "rheometer_torque_n_m",
    "rheometer_torque_err_n_m",
    "omega_rad_per_s",
    "rheometer_omega_rad_per_s",
    "cone_angle_rad",
    "finite_angle_ratio",
    "cone_radius",
    "rim_gap_diameters",
    "truncation",
    "truncation_radius",
    "truncation_factor",
    "phi_core",
    "phi_gap",
    "n_wall_particles",
    "kinetic_energy",
    "stationary",
    "repulsion_form",
    "contact_stiffness_reduced",
    "timestep",
    "n_steps",
    "tau_int_samples",
]
# Timings (wall_time_s, atom_steps_per_s) stay in each run's summary.json, not in the
# table, so that the same config gives the same table.


def combine_rows(summaries: list[str | os.PathLike[str]]) -> pd.DataFrame:
    """results/micro/cone_plate/viscosity.csv from the runs' summary.json files."""
    return run_rows.combine_rows(summaries, ROW_COLUMNS)


CONSISTENCY_COLUMNS = [
    "state",
    "shear_rate_1_per_s",
    "reduced_shear_rate",
    "relative_viscosity_cone_plate",
    "relative_viscosity_cone_plate_err",
    "relative_viscosity_periodic",
    "relative_viscosity_periodic_err",
    "ratio",
    "ratio_err",
    "deviation_sigma",
    "phi_cone_plate",
    "phi_periodic",
    "contact_number_cone_plate",
    "contact_number_periodic",
]


def consistency_table(cone: pd.DataFrame, bulk: pd.DataFrame) -> pd.DataFrame:
    """eta_r(cone-plate) / eta_r(periodic) at the rates (and state) both tables hold.

    The periodic rows are those at the periodic phi closest to the cone-plate's (one seed:
    the first); ratio_err by first-order propagation of both standard errors;
    deviation_sigma = (ratio - 1) / ratio_err.
    """
    rows = []
    if "control" in cone.columns:
        cone = cone[cone["control"] == "rate"]
    for _, c in cone.iterrows():
        match = bulk[
            (bulk["state"] == c["state"])
            & np.isclose(bulk["shear_rate_1_per_s"], c["shear_rate_1_per_s"], rtol=1e-9)
        ]
        if match.empty:
            continue
        match = match.iloc[np.argsort(np.abs(match["phi"].to_numpy() - c["phi"]), kind="stable")]
        p = match.iloc[0]
        a, da = float(c["relative_viscosity"]), float(c["relative_viscosity_err"])
        b, db = float(p["relative_viscosity"]), float(p["relative_viscosity_err"])
        ratio = a / b
        err = analysis.ratio_error(a, da, b, db)
        rows.append(
            {
                **analysis.rate_point(c),
                "relative_viscosity_cone_plate": a,
                "relative_viscosity_cone_plate_err": da,
                "relative_viscosity_periodic": b,
                "relative_viscosity_periodic_err": db,
                "ratio": ratio,
                "ratio_err": err,
                "deviation_sigma": (ratio - 1.0) / err if err > 0 else float("nan"),
                "phi_cone_plate": float(c["phi"]),
                "phi_periodic": float(p["phi"]),
                "contact_number_cone_plate": float(c["contact_number"]),
                "contact_number_periodic": float(p["contact_number"]),
            }
        )
    if not rows:
        raise ValueError("no shear rate common to the cone-plate and periodic tables")
    return pd.DataFrame(rows, columns=CONSISTENCY_COLUMNS)
