"""The time series, profiles and result row of a finished Couette run: ``series.txt`` and
``profile.dump`` of lammps_inputs/couette.in -> the series (:data:`SERIES_COLUMNS`), the
steady window, ``profiles.csv`` (:data:`PROFILE_COLUMNS`) and the row.

Wall shear stress (reduced; A = L_x L_z the wall area, F the force the suspension exerts on a
wall's spheres, F_d,i the drag on suspension sphere i, xi_i its gap fraction): the drag's
reaction on the solvent reaches the top wall in the fraction xi and the bottom wall in 1 - xi
(the plane-averaged Stokes flow of a point force between two no-slip plates), so
  sigma_top = (-F_top,x + sum xi_i F_d,x,i) / A,
  sigma_bottom = (F_bottom,x - sum (1 - xi_i) F_d,x,i) / A
are the two walls' pair stresses (equal in steady state: the suspension's momentum balance,
F_top + F_bottom = sum F_d). The row's shear stress is sigma_top plus the solvent and one-body
terms eta_f (1 + 5/2 phi) gd at the nominal rate (stf.units.suspension_reduced_stress; phi the
suspension's volume over the gap volume A H), as the cone-plate cell adds them.
The normal stress on the top wall is F_top,y / A (> 0: the suspension pushes the wall out).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from stf import analysis, units
from stf.io.lammps import read_ave_time, read_dump
from stf.run import couette_profile as prof
from stf.run.rows import finite, flow_row
from stf.run.steady import SteadyWindow

#: columns of couette.in's fix ave/time (series.txt)
AVE_TIME_COLUMNS = [
    "step",
    "strain",
    "ftopx",
    "ftopy",
    "fbotx",
    "fboty",
    "dragx",
    "dragxw",
    "zfluid",
    "ketot",
]
SERIES_COLUMNS = [
    "step",
    "strain",
    "shear_stress_reduced",
    "top_pair_stress_reduced",
    "bottom_pair_stress_reduced",
    "top_normal_stress_reduced",
    "bottom_normal_stress_reduced",
    "drag_stress_reduced",
    "contact_number",
    "kinetic_energy_total",
    "shear_stress_pa",
]
PROFILE_COLUMNS = [
    "y_a",
    "gap_fraction",
    "phi_suspension",
    "phi_total",
    "velocity_ratio",
    "velocity_ratio_err",
    "count",
]
#: bins of the profiles beyond each wall surface (into the wall's roughness)
WALL_BINS = 4


def wall_series(raw: pd.DataFrame, area: float, gd: float, phi: float) -> pd.DataFrame:
    """The run's time series (:data:`SERIES_COLUMNS` but the Pa column) from ``series.txt``."""
    drag, dragw = raw["dragx"].to_numpy(), raw["dragxw"].to_numpy()
    top = (-raw["ftopx"].to_numpy() + dragw) / area
    bottom = (raw["fbotx"].to_numpy() - (drag - dragw)) / area
    return pd.DataFrame(
        {
            "step": raw["step"].astype(int),
            "strain": raw["strain"],
            "shear_stress_reduced": units.suspension_reduced_stress(top, gd, phi),
            "top_pair_stress_reduced": top,
            "bottom_pair_stress_reduced": bottom,
            "top_normal_stress_reduced": raw["ftopy"] / area,
            "bottom_normal_stress_reduced": -raw["fboty"] / area,
            "drag_stress_reduced": drag / area,
            "contact_number": raw["zfluid"],
            "kinetic_energy_total": raw["ketot"],
        }
    )


def gap_profiles(
    frames: list[pd.DataFrame],
    walls: pd.DataFrame,
    cell: Mapping[str, Any],
    wall_speed: float,
    run: Mapping[str, Any],
) -> tuple[pd.DataFrame, dict[str, float]]:
    """The steady window's profiles (``frames``: suspension frames id radius y vx; ``walls``:
    the wall spheres' y and radius) and what they give: core rate, slip lengths, depletion
    layers, core solid fraction (lengths in a). Errors: blocking errors of the per-frame fits."""
    y_b, y_t, area = cell["y_bottom"], cell["y_top"], cell["area"]
    edges = prof.bin_edges(y_b, y_t, run["profile_bin_a"], WALL_BINS)
    centres = 0.5 * (edges[:-1] + edges[1:])
    core = run["core_fraction"]
    counts = np.zeros(centres.size)
    sums = np.zeros(centres.size)
    phi_fluid = np.zeros(centres.size)
    per_frame = []
    for frame in frames:
        y, vx = frame["y"].to_numpy(), frame["vx"].to_numpy()
        mean, count = prof.velocity_profile(y, vx, edges)
        counts += count
        sums += np.nan_to_num(mean) * count
        phi_fluid += prof.solid_fraction_profile(y, frame["radius"].to_numpy(), edges, area)
        line = prof.core_line(centres, mean, y_b, y_t, wall_speed, core)
        per_frame.append((line.core_rate, line.slip_length))
    if not per_frame:
        raise ValueError("no profile frame in the steady window (couette.profile_interval_strain)")
    phi_fluid /= len(frames)
    with np.errstate(invalid="ignore", divide="ignore"):
        velocity = np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)
    samples = np.array(
        [prof.velocity_profile(f["y"].to_numpy(), f["vx"].to_numpy(), edges)[0] for f in frames]
    )
    velocity_err = np.array(
        [
            analysis.block_standard_error(col[np.isfinite(col)])[0]
            if np.isfinite(col).sum() > 1
            else np.nan
            for col in samples.T
        ]
    )
    phi_wall = prof.solid_fraction_profile(
        walls["y"].to_numpy(), walls["radius"].to_numpy(), edges, area
    )
    phi_total = phi_fluid + phi_wall
    line = prof.core_line(centres, velocity, y_b, y_t, wall_speed, core)
    phi_core = prof.core_mean(phi_total, centres, y_b, y_t, core)
    fraction = run["depletion_fraction"]
    depletion = [
        prof.depletion_thickness(edges, phi_total, y, phi_core, fraction, bottom)
        for y, bottom in ((y_b, True), (y_t, False))
    ]
    rates, slips = (np.array(v) for v in zip(*per_frame, strict=True))
    table = pd.DataFrame(
        {
            "y_a": centres,
            "gap_fraction": (centres - y_b) / (y_t - y_b),
            "phi_suspension": phi_fluid,
            "phi_total": phi_total,
            "velocity_ratio": velocity / wall_speed,
            "velocity_ratio_err": velocity_err / wall_speed,
            "count": counts.astype(int),
        }
    )
    result = {
        "core_rate": line.core_rate,
        "core_rate_err": _frames_error(rates),
        "slip_bottom": line.slip_bottom,
        "slip_top": line.slip_top,
        "slip_length": line.slip_length,
        "slip_length_err": _frames_error(slips),
        "depletion_bottom": depletion[0],
        "depletion_top": depletion[1],
        "phi_core": phi_core,
        "n_frames": len(frames),
    }
    return table, result


def _frames_error(values: np.ndarray) -> float:
    return float(analysis.block_standard_error(values)[0]) if values.size > 1 else float("nan")


def analyse_run(
    folder: Path,
    spec: Mapping[str, Any],
    cell: Mapping[str, Any],
    walls: pd.DataFrame,
    nm: units.RunNumerics,
) -> tuple[pd.DataFrame, dict[str, Any], pd.DataFrame]:
    """Series, row (without the run's cost and per-step overlap, which the driver adds) and
    profiles of a finished run in ``folder`` (``cell``: the cell's JSON summary; ``walls``: its
    wall spheres' y and radius)."""
    run = spec["run"]
    u = units.ReducedUnits.from_config(spec)
    raw = read_ave_time(folder / "series.txt", AVE_TIME_COLUMNS)
    if not np.all(np.isfinite(raw.to_numpy())):
        raise ValueError("time series contains NaN or inf")
    gd = nm.reduced_rate
    phi = float(cell["gap_solid_fraction"])
    series = wall_series(raw, float(cell["area"]), gd, phi)
    series["shear_stress_pa"] = [u.stress_to_pa(s) for s in series["shear_stress_reduced"]]
    strain = series["strain"].to_numpy()
    stats = analysis.steady_state(
        strain,
        series["shear_stress_reduced"].to_numpy(),
        min_start=run["transient_strain"],
        min_window=run["min_steady_strain"],
    )
    if stats.mean <= 0:
        raise ValueError(f"mean wall shear stress {stats.mean:.4g} is not positive: wrong sign")
    w = SteadyWindow(series, stats.start_index)
    first_step = int(series["step"].iloc[stats.start_index])
    frames = [f for step, f in read_dump(folder / "profile.dump") if step >= first_step]
    wall_speed = gd * float(cell["gap_a"])
    profiles, gap = gap_profiles(frames, walls, cell, wall_speed, run)

    n_fluid = int(cell["n_fluid"])
    packing_phi = float(spec["suspension"]["solid_fraction"])
    row: dict[str, Any] = flow_row(
        spec,
        stats,
        u,
        nm,
        engine="lammps",
        geometry="couette",
        phi=packing_phi,
        n_particles=n_fluid,
    )
    tau, tau_err = row["shear_stress_pa"], row["shear_stress_err_pa"]
    core_rate = u.physical_rate(gap["core_rate"])
    core_rate_err = u.physical_rate(gap["core_rate_err"])
    core_eta = u.relative_viscosity(u.viscosity_pa_s(tau, core_rate))
    diameter = 2.0  # the small sphere's diameter in a
    n_walls = int(cell["n_bottom"]) + int(cell["n_top"])
    top_mean, top_err = w.mean_err("top_pair_stress_reduced")
    bottom_mean, bottom_err = w.mean_err("bottom_pair_stress_reduced")
    row |= {
        "gap_nominal_diameters": float(spec["gap_diameters"]),
        "gap_diameters": float(cell["gap_a"]) / diameter,
        "wall_thickness_diameters": float(cell["wall_thickness_a"]) / diameter,
        "n_wall_particles": n_walls,
        "gap_solid_fraction": phi,
        "stationary": bool(stats.stationary),
        "contact_number": w.mean("contact_number"),
        "contact_number_err": w.err("contact_number"),
        "top_pair_stress_pa": u.stress_to_pa(top_mean),
        "top_pair_stress_err_pa": u.stress_to_pa(top_err),
        "bottom_pair_stress_pa": u.stress_to_pa(bottom_mean),
        "bottom_pair_stress_err_pa": u.stress_to_pa(bottom_err),
        "wall_normal_stress_pa": u.stress_to_pa(w.mean("top_normal_stress_reduced")),
        "wall_normal_stress_err_pa": u.stress_to_pa(w.err("top_normal_stress_reduced")),
        "bottom_normal_stress_pa": u.stress_to_pa(w.mean("bottom_normal_stress_reduced")),
        "core_shear_rate_1_per_s": core_rate,
        "core_shear_rate_err_1_per_s": core_rate_err,
        "core_rate_ratio": gap["core_rate"] / gd,
        "core_relative_viscosity": core_eta,
        "core_relative_viscosity_err": analysis.ratio_error(
            core_eta, core_eta * tau_err / tau, 1.0, core_rate_err / core_rate
        ),
        "slip_length_diameters": gap["slip_length"] / diameter,
        "slip_length_err_diameters": gap["slip_length_err"] / diameter,
        "slip_bottom_diameters": gap["slip_bottom"] / diameter,
        "slip_top_diameters": gap["slip_top"] / diameter,
        "depletion_thickness_diameters": 0.5
        * (gap["depletion_bottom"] + gap["depletion_top"])
        / diameter,
        "depletion_bottom_diameters": gap["depletion_bottom"] / diameter,
        "depletion_top_diameters": gap["depletion_top"] / diameter,
        "phi_core": gap["phi_core"],
        "profile_frames": gap["n_frames"],
        "timestep": nm.timestep,
        "tau_int_samples": stats.tau_int,
    }
    for key in ("relative_viscosity", "core_relative_viscosity", "slip_length_diameters"):
        finite(key, row[key])
    return series, row, profiles
