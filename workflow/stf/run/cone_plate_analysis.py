"""The time series, result row and velocity profile of a finished cone-plate run:
``series.txt``, ``pairs.txt`` and ``profile.dump`` of lammps_inputs/cone_plate.in -> the series
(:data:`SERIES_COLUMNS`), the checks (overlap bound, containment), the steady window and the row
(:data:`stf.run.cone_plate_tables.ROW_COLUMNS` plus the timings)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from stf import units
from stf.geometry import cone_plate as cp
from stf.geometry.cone_plate import ConePlateCell
from stf.geometry.cone_plate_fill import containment, reference_solid_fraction
from stf.io.lammps import read_ave_time, read_dump, read_dump_local_frames
from stf.run.cone_plate_profile import profile_frames, profile_table, slip_profile
from stf.run.contacts import contact_statistics
from stf.run.rows import finite, flow_row
from stf.run.steady import SteadyWindow, cone_plate_window

SERIES_COLUMNS = [
    "step",
    "strain",
    "cone_angle_turned",
    "cone_omega_reduced",
    "torque_reduced",
    "plate_torque_reduced",
    "drag_torque_reduced",
    "stress_torque_reduced",
    "shear_stress_reduced",
    "contact_number",
    "touching_fraction",
    "max_overlap",
    "max_radius",
    "kinetic_energy_total",
    "shear_stress_pa",
]


#: width of the compliant rim zone beyond R (the backstop acts from R + RIM_ZONE), in a
RIM_ZONE = 1.0


#: columns of cone_plate.in's fix ave/time (series.txt): Omega, torques on cone, plate, drag
#: (all, wall spheres), total kinetic energy, largest radius
AVE_TIME_COLUMNS = ["step", "omega", "tcone", "tplate", "tdrag", "tdragw", "ketot", "rmax"]


def strain_series(omega: np.ndarray, steps: np.ndarray, dt: float, cone_angle: float):
    """(angle turned, nominal strain) at each sample from the interval-mean Omega (reduced);
    strain = angle / I(alpha) (the nominal rate is Omega / I)."""
    d_steps = np.diff(np.r_[0, steps])
    angle = np.cumsum(omega * d_steps * dt)
    return angle, angle / cp.csc3_integral(cone_angle)


def _series_frame(spec, folder, cell, cell_info, nm, u):
    """The run's time series (SERIES_COLUMNS) from series.txt and the pair dumps."""
    inter = spec["interactions"]
    raw = read_ave_time(folder / "series.txt", AVE_TIME_COLUMNS)
    if not np.all(np.isfinite(raw.to_numpy())):
        raise ValueError("time series contains NaN or inf")
    phi = reference_solid_fraction(cell_info)
    n_susp = int(cell_info["n_suspension"])
    radii = {1: 1.0, 2: float(cell_info["radius_large"]), 3: cell.wall_radius, 4: cell.wall_radius}
    frames = {
        step: contact_statistics(
            rows,
            radii,
            inter["lubrication_max_gap_a"],
            n_susp,
            inter["friction_coefficient"],
            wall_types=frozenset({cp.TYPE_PLATE, cp.TYPE_CONE}),
        )
        for step, rows in read_dump_local_frames(folder / "pairs.txt")
    }
    contacts = pd.DataFrame([frames.get(int(s), {}) for s in raw["step"]])
    n_index = spec["run"]["truncation_flow_index"]
    omega = raw["omega"].to_numpy()
    angle, strain = strain_series(omega, raw["step"].to_numpy(), nm.timestep, cell.cone_angle)
    drive = -raw["tcone"].to_numpy()
    # pair torque averaged over the gap: what the drag-free periodic virial corresponds to
    gap_torque = drive + raw["tdragw"].to_numpy()
    rate = omega / cp.csc3_integral(cell.cone_angle)
    pair_tau = np.array([cp.cell_stress_from_torque(t, cell, n_index) for t in gap_torque])
    total = pair_tau + units.suspension_reduced_stress(0.0, 1.0, phi) * rate  # linear in gd
    series = pd.DataFrame(
        {
            "step": raw["step"].astype(int),
            "strain": strain,
            "cone_angle_turned": angle,
            "cone_omega_reduced": omega,
            "torque_reduced": drive,
            "plate_torque_reduced": raw["tplate"],
            "drag_torque_reduced": raw["tdrag"],
            "stress_torque_reduced": gap_torque,
            "shear_stress_reduced": total,
            "contact_number": contacts["contact_number"],
            "touching_fraction": contacts["touching_fraction"],
            "max_overlap": contacts["max_overlap"],
            "max_radius": raw["rmax"],
            "kinetic_energy_total": raw["ketot"],
        }
    )
    series["shear_stress_pa"] = [u.stress_to_pa(x) for x in total]
    max_overlap = float(max((f["max_overlap"] for f in frames.values()), default=0.0))
    return series, max_overlap


def _check_run(spec, folder, cell, max_overlap):
    """One-line ValueError for an overlap above the bound or a sphere outside the cell."""
    bound = spec["numerics"]["max_overlap_bound"]
    if max_overlap > bound:
        raise ValueError(f"max overlap {max_overlap:.4g} a exceeds the bound {bound:.4g} a")
    final = read_dump(folder / "final_particles.dump")[-1][1]
    where = containment(
        final[["x", "y", "z"]].to_numpy(),
        final["radius"].to_numpy(),
        final["type"].to_numpy().astype(int),
        cell,
        tol=RIM_ZONE + bound,
    )
    if where:
        raise ValueError(where)


def analyse_run(
    spec: Mapping[str, Any],
    folder: Path,
    cell: ConePlateCell,
    cell_info: Mapping[str, Any],
    nm: units.RunNumerics,
    n_steps: int,
    wall_time_s: float,
    step_max_overlap: float = 0.0,
) -> tuple[pd.DataFrame, dict[str, Any], pd.DataFrame]:
    """Time series, result row and velocity profile of a finished run in ``folder``
    (``step_max_overlap``: the largest overlap of every step, from the LAMMPS log).

    Stress: tau_pair = 3 T_gap / (2 pi R^3 f)
    (:func:`stf.geometry.cone_plate.cell_stress_from_torque`) from the pair torque averaged over
    the gap, T_gap = -T_cone + sum xi_i T_drag,i, plus the solvent and one-body (Einstein) terms
    of :func:`stf.units.suspension_reduced_stress`, as the periodic cell adds them to its (drag-
    free) pair virial. Rate: gd = Omega / I(alpha).
    """
    inter, run = spec["interactions"], spec["run"]
    u = units.ReducedUnits.from_config(spec)
    phi = reference_solid_fraction(cell_info)
    n_susp = int(cell_info["n_suspension"])
    n_wall = int(cell_info["n_plate"]) + int(cell_info["n_cone"])
    series, sampled_overlap = _series_frame(spec, folder, cell, cell_info, nm, u)
    max_overlap = max(sampled_overlap, step_max_overlap)
    _check_run(spec, folder, cell, max_overlap)
    stats, rate_stats = cone_plate_window(spec, series, u)
    w = SteadyWindow(series, stats.start_index)
    omega_mean = w.mean("cone_omega_reduced")
    gd_star = omega_mean / cp.csc3_integral(cell.cone_angle)
    rate = (
        float(spec["shear_rate_1_per_s"]) if spec["control"] == "rate" else u.physical_rate(gd_star)
    )
    measured = {**spec, "shear_rate_1_per_s": rate}
    row: dict[str, Any] = flow_row(
        measured, stats, u, nm, engine="lammps", geometry="cone_plate", phi=phi, n_particles=n_susp
    )
    row["reduced_shear_rate"] = gd_star
    tau, tau_err = row["shear_stress_pa"], row["shear_stress_err_pa"]
    profile = slip_profile(
        profile_frames(folder / "profile.dump", cell, int(series["step"].iloc[stats.start_index])),
        int(run["profile_bins"]),
        tuple(run["profile_core_range"]),
    )
    core_rate = profile.core_slope * rate
    core_rate_err = profile.core_slope_err * rate
    wall_speed = u.physical_rate(omega_mean) * cell.cone_radius * u.length_m  # Omega R, m/s
    torque_unit = u.torque_unit_n_m
    t_mean, t_err = w.mean_err("torque_reduced")
    tp_mean, tp_err = w.mean_err("plate_torque_reduced")
    td_mean = w.mean("drag_torque_reduced")
    ts_mean, ts_err = w.mean_err("stress_torque_reduced")
    touch = w.mean("touching_fraction")
    n_index = run["truncation_flow_index"]
    row |= {
        "max_overlap": max_overlap,
        "contact_number": w.mean("contact_number"),
        "contact_number_err": w.err("contact_number"),
        "frictional_fraction": touch if inter["friction_coefficient"] > 0 else 0.0,
        "touching_fraction": touch,
        "torque_n_m": t_mean * torque_unit,
        "torque_err_n_m": t_err * torque_unit,
        "control": spec["control"],
        "imposed_shear_stress_pa": float(spec.get("imposed_shear_stress_pa", float("nan"))),
        "cone_torque_n_m": t_mean * torque_unit,
        "cone_torque_err_n_m": t_err * torque_unit,
        "plate_torque_n_m": tp_mean * torque_unit,
        "plate_torque_err_n_m": tp_err * torque_unit,
        "drag_torque_n_m": td_mean * torque_unit,
        "stress_torque_n_m": ts_mean * torque_unit,
        "stress_torque_err_n_m": ts_err * torque_unit,
        "cone_torque_reduced": t_mean,
        "cone_torque_reduced_err": t_err,
        "plate_torque_reduced": tp_mean,
        "plate_torque_reduced_err": tp_err,
        "drag_torque_reduced": td_mean,
        "stress_torque_reduced": ts_mean,
        "stress_torque_reduced_err": ts_err,
        "core_shear_rate_1_per_s": core_rate,
        "core_shear_rate_err_1_per_s": core_rate_err,
        "viscosity_core_pa_s": tau / core_rate,
        "viscosity_core_err_pa_s": abs(tau / core_rate)
        * math.hypot(tau_err / tau, core_rate_err / core_rate),
        "plate_slip_fraction": profile.plate_slip,
        "plate_slip_fraction_err": profile.plate_slip_err,
        "cone_slip_fraction": profile.cone_slip,
        "cone_slip_fraction_err": profile.cone_slip_err,
        "plate_slip_velocity_m_per_s": profile.plate_slip * wall_speed,
        "cone_slip_velocity_m_per_s": profile.cone_slip * wall_speed,
        "rheometer_torque_n_m": u.rheometer_torque_n_m(tau),
        "rheometer_torque_err_n_m": u.rheometer_torque_n_m(tau_err),
        "omega_rad_per_s": u.physical_rate(omega_mean),
        "rheometer_omega_rad_per_s": cp.omega_from_shear_rate(rate, u.cone_angle_rad),
        "cone_angle_rad": cell.cone_angle,
        "finite_angle_ratio": cp.finite_angle_ratio(cell.cone_angle),
        "cone_radius": cell.cone_radius,
        "rim_gap_diameters": cell.rim_gap_diameters,
        "truncation": cell.truncation_gap,
        "truncation_radius": cell.truncation_radius,
        "truncation_factor": cp.truncation_factor(
            cell.truncation_radius, cell.cone_radius, n_index, cell.cone_angle
        ),
        "phi_core": float(cell_info["solid_fraction_core"]),
        "phi_gap": float(cell_info["solid_fraction_gap"]),
        "n_wall_particles": n_wall,
        "kinetic_energy": w.mean("kinetic_energy_total"),
        "stationary": bool(stats.stationary and rate_stats.stationary),
        "timestep": nm.timestep,
        "n_steps": int(n_steps),
        "tau_int_samples": stats.tau_int,
        "wall_time_s": wall_time_s,
        "atom_steps_per_s": (n_susp + n_wall) * n_steps / wall_time_s
        if wall_time_s > 0
        else float("nan"),
    }
    for key in ("relative_viscosity", "torque_n_m", "plate_torque_n_m", "contact_number"):
        finite(key, row[key])
    return series, row, profile_table(profile)
