"""The time series and result row of a finished periodic run: ``series.txt`` and ``pairs.txt``
of lammps_inputs/periodic_shear.in -> the series (:data:`SERIES_COLUMNS`), its steady window,
and the row (:data:`stf.run.rows.ROW_COLUMNS` plus the timings)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from stf import analysis, units
from stf.io.lammps import read_ave_time, read_dump_local_frames
from stf.run.contacts import contact_statistics
from stf.run.rows import finite, flow_row
from stf.run.steady import SteadyWindow, periodic_stress_window, rate_fluctuations

SERIES_COLUMNS = [
    "step",
    "strain",
    "shear_stress_reduced",
    "pair_shear_stress_reduced",
    "pair_shear_stress_xy_reduced",
    "pair_shear_stress_yx_reduced",
    "pxx",
    "pyy",
    "pzz",
    "particle_pressure_reduced",
    "n1_reduced",
    "n2_reduced",
    "contact_number",
    "touching_fraction",
    "frictional_fraction",
    "max_overlap",
    "kinetic_energy_fluct",
    "kinetic_energy_total",
    "rotational_energy",
    "spin_ratio",
    "reduced_shear_rate",
    "shear_stress_pa",
]


def component_stress_pa(
    pair_stress: np.ndarray, gd: np.ndarray, phi: float, u: units.ReducedUnits
) -> tuple[float, float]:
    """Mean total shear stress (Pa) and its blocking error for one off-diagonal component
    of the reduced pair stress over the steady window (solvent and Einstein terms added at
    each sample's rate ``gd``)."""
    total = units.suspension_reduced_stress(pair_stress, gd, phi)
    return u.stress_to_pa(float(total.mean())), u.stress_to_pa(
        float(analysis.block_standard_error(total)[0])
    )


def analyse_run(
    spec: Mapping[str, Any],
    folder: Path,
    pack: Mapping[str, float],
    u: units.ReducedUnits,
    nm: units.RunNumerics,
    n_steps: int,
    wall_time_s: float,
    nprocs: int,
    max_overlap: float,
) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Time series and the result row of a finished run in ``folder``.

    ``max_overlap``: the largest overlap of every step (from the log); the ``max_overlap``
    series column holds that of the sampled pair dumps only.
    """
    inter, run = spec["interactions"], spec["run"]
    raw = read_ave_time(
        folder / "series.txt",
        [
            "step",
            "strain",
            "pxy",
            "pyx",
            "pxx",
            "pyy",
            "pzz",
            "z",
            "keflu",
            "ketot",
            "erot",
            "spin",
            "gd",
        ],
    )
    if not np.all(np.isfinite(raw.to_numpy())):
        raise ValueError("time series contains NaN or inf")
    phi = float(pack["phi"])
    stress = spec["control"] == "stress"
    # the imposed rate, or the controlled rate of each sample (its interval's time average)
    gd_t = raw["gd"].to_numpy() if stress else np.full(len(raw), nm.reduced_rate)
    n = int(pack["n_particles"])
    radii = {1: 1.0, 2: float(pack["radius_large"])}
    frames = {
        step: contact_statistics(
            rows, radii, inter["lubrication_max_gap_a"], n, inter["friction_coefficient"]
        )
        for step, rows in read_dump_local_frames(folder / "pairs.txt")
    }
    contacts = pd.DataFrame([frames.get(int(s), {}) for s in raw["step"]])
    # the two off-diagonal pair stresses -sum dx F_y / V and -sum dy F_x / V; the stated shear
    # stress is their mean, the symmetric part (docs/micro-drag-and-stress.md)
    pair_xy = -raw["pxy"].to_numpy()
    pair_yx = -raw["pyx"].to_numpy()
    pair_sigma = 0.5 * (pair_xy + pair_yx)
    total = units.suspension_reduced_stress(pair_sigma, gd_t, phi)
    series = pd.DataFrame(
        {
            "step": raw["step"].astype(int),
            "strain": raw["strain"],
            "shear_stress_reduced": total,
            "pair_shear_stress_reduced": pair_sigma,
            "pair_shear_stress_xy_reduced": pair_xy,
            "pair_shear_stress_yx_reduced": pair_yx,
            "pxx": raw["pxx"],
            "pyy": raw["pyy"],
            "pzz": raw["pzz"],
            "particle_pressure_reduced": (raw["pxx"] + raw["pyy"] + raw["pzz"]) / 3.0,
            "n1_reduced": raw["pyy"] - raw["pxx"],
            "n2_reduced": raw["pzz"] - raw["pyy"],
            "contact_number": contacts["contact_number"],
            "touching_fraction": contacts["touching_fraction"],
            "frictional_fraction": contacts["frictional_fraction"],
            "max_overlap": contacts["max_overlap"],
            "kinetic_energy_fluct": raw["keflu"] / n,
            "kinetic_energy_total": raw["ketot"] / n,
            "rotational_energy": raw["erot"] / n,
            # mean spin over that of the fluid, W_inf = -gd/2 e_z
            "spin_ratio": raw["spin"] / (-0.5 * gd_t),
            "reduced_shear_rate": gd_t,
        }
    )
    series["shear_stress_pa"] = [u.stress_to_pa(s) for s in series["shear_stress_reduced"]]
    strain = series["strain"].to_numpy()
    # steady window: of the stress under rate control, of the rate under stress control
    stats = analysis.steady_state(
        strain,
        gd_t if stress else total,
        min_start=run["transient_strain"],
        min_window=run["min_steady_strain"],
    )
    sl = slice(stats.start_index, None)
    gd = float(gd_t[sl].mean())
    if stress:
        spec, stats = periodic_stress_window(spec, series, stats, u)

    row: dict[str, Any] = flow_row(
        spec, stats, u, nm, engine="lammps", geometry="periodic", phi=phi, n_particles=n
    )
    if stress:
        rel = spec["viscosity_relative_err"]
        row["reduced_shear_rate"] = gd
        row["stokes_number"] = nm.stokes_number * gd / nm.reduced_rate  # St ~ gd at fixed mass
        row["viscosity_err_pa_s"] = row["viscosity_pa_s"] * rel
        row["relative_viscosity_err"] = row["relative_viscosity"] * rel
        row["relative_viscosity_err_dof"] = spec["viscosity_relative_err_dof"]
    tau, tau_err = row["shear_stress_pa"], row["shear_stress_err_pa"]
    w = SteadyWindow(series, sl.start)
    pair_mean = float(pair_sigma[sl].mean())
    component = {}
    for name, pair in (("xy", pair_xy), ("yx", pair_yx)):
        mean, err = component_stress_pa(pair[sl], gd_t[sl], phi, u)
        component |= {f"shear_stress_{name}_pa": mean, f"shear_stress_{name}_err_pa": err}
    row |= {
        "control": spec["control"],
        "imposed_shear_stress_pa": spec.get("imposed_shear_stress_pa", float("nan")),
        "shear_rate_err_1_per_s": spec.get("shear_rate_err_1_per_s", 0.0),
        "max_overlap": max_overlap,
        "contact_number": w.mean("contact_number"),
        "contact_number_err": w.err("contact_number"),
        "frictional_fraction": w.mean("frictional_fraction"),
        "touching_fraction": w.mean("touching_fraction"),
        "torque_n_m": u.rheometer_torque_n_m(tau),
        "torque_err_n_m": u.rheometer_torque_n_m(tau_err),
        "normal_stress_difference_1_pa": u.stress_to_pa(w.mean("n1_reduced")),
        "normal_stress_difference_2_pa": u.stress_to_pa(w.mean("n2_reduced")),
        "particle_pressure_pa": u.stress_to_pa(w.mean("particle_pressure_reduced")),
        "pair_relative_viscosity": u.relative_viscosity_reduced(pair_mean, gd),
        "kinetic_energy": w.mean("kinetic_energy_fluct"),
        "stationary": bool(stats.stationary),
        "stress_held": bool(spec.get("stress_held", True)),
        "physical_stokes_number": u.stokes_number(spec["shear_rate_1_per_s"]),
        "contact_model": inter["contact_model"],
        "lubrication": bool(inter["lubrication"]),
        "tangential_lubrication": bool(inter["tangential_lubrication"]),
        "repulsion": bool(inter["repulsion"]),
        "drag": bool(inter["drag"]),
        "repulsion_force_n": u.repulsion_force_n,
        "repulsion_length_m": u.repulsion_length_m,
        "lubrication_min_gap_a": float(inter["lubrication_min_gap_a"]),
        "lubrication_max_gap_a": float(inter["lubrication_max_gap_a"]),
        "timestep": nm.timestep,
        "n_steps": int(n_steps),
        "tau_int_samples": stats.tau_int,
        **component,
        "spin_ratio": w.mean("spin_ratio"),
        "spin_ratio_err": w.err("spin_ratio"),
        **rate_fluctuations(gd_t[sl] if stress else None),
        "wall_time_s": wall_time_s,
        "atom_steps_per_s": n * n_steps / wall_time_s if wall_time_s > 0 else float("nan"),
    }
    for key in ("relative_viscosity", "viscosity_pa_s", "contact_number"):
        finite(key, row[key])
    return series, row
