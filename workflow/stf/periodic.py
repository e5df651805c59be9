"""One periodic Lees-Edwards shear run: config -> reduced LAMMPS inputs -> one result row.

Public interface (used by the periodic rules, the YADE cross-check and the cone-plate stage):

* :func:`run_spec` merges the config sections (suspension, interactions, numerics, periodic)
  and a named *state* (a set of overrides, e.g. ``frictionless: {friction_coefficient: 0}``)
  into one JSON-able dict for one shear rate;
* :func:`forcefield_variables` turns a spec into the index variables of
  ``lammps_inputs/forcefield.in`` (every micro run uses it);
* :func:`run_periodic_shear` runs LAMMPS and writes ``series.csv`` (time series),
  ``summary.json`` (the row), the particle dumps, and returns the row;
* :data:`ROW_COLUMNS` are the columns of ``results/micro/periodic/viscosity.csv``.
"""

from __future__ import annotations

import copy
import json
import math
import os
import re
import shutil
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from stf import analysis, runs, units
from stf.lammps_io import read_ave_time, read_dump_local_frames, read_sphere_data
from stf.lammps_run import LammpsError, run_lammps

ROOT = Path(__file__).resolve().parents[2]
TEMPLATE = ROOT / "lammps_inputs" / "periodic_shear.in"
FORCEFIELD = ROOT / "lammps_inputs" / "forcefield.in"

#: keys of the interactions section a state may override
INTERACTION_KEYS = (
    "contact_model",
    "friction_coefficient",
    "youngs_modulus_pa",
    "poisson_ratio",
    "restitution_coefficient",
    "tangential_damping_ratio",
    "linear_tangential_stiffness_ratio",
    "repulsion",
    "repulsion_force_n",
    "repulsion_length_a",
    "repulsion_cutoff_lengths",
    "lubrication",
    "tangential_lubrication",
    "lubrication_form",
    "lubrication_min_gap_a",
    "lubrication_max_gap_a",
    "drag",
)
#: keys of the numerics section a state may override
NUMERICS_KEYS = (
    "stokes_number",
    "target_max_overlap",
    "max_overlap_bound",
    "contact_force_floor",
    "contact_force_per_rate",
    "timestep_fraction_contact",
    "timestep_fraction_lubrication",
    "timestep_fraction_drag",
    "neighbor_skin_a",
)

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

#: columns of the combined periodic table
ROW_COLUMNS = CORE_COLUMNS + [
    "normal_stress_difference_1_pa",
    "normal_stress_difference_2_pa",
    "particle_pressure_pa",
    "pair_relative_viscosity",
    "kinetic_energy",
    "stationary",
    "physical_stokes_number",
    "contact_model",
    "lubrication",
    "tangential_lubrication",
    "repulsion",
    "drag",
    "repulsion_force_n",
    "repulsion_length_m",
    "lubrication_min_gap_a",
    "lubrication_max_gap_a",
    "timestep",
    "n_steps",
    "tau_int_samples",
    "shear_stress_xy_pa",
    "shear_stress_xy_err_pa",
    "shear_stress_yx_pa",
    "shear_stress_yx_err_pa",
    "spin_ratio",
    "spin_ratio_err",
]
# Timings (wall_time_s, atom_steps_per_s) stay in each run's summary.json, not in the
# table, so that the same config gives the same table.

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
    "shear_stress_pa",
]


def rate_label(rate: float) -> str:
    """Canonical text of a shear rate in paths and wildcards (``%g``)."""
    return f"{float(rate):g}"


# ---- configuration -> run spec ---------------------------------------------------------
def run_spec(
    config: Mapping[str, Any],
    state: str,
    shear_rate_1_per_s: float,
    *,
    phi: float | None = None,
    seed: int | None = None,
) -> dict[str, Any]:
    """Everything one periodic run depends on, as a plain dict (Snakemake ``params:``).

    ``state`` names an entry of ``config['periodic']['states']``; its keys override the
    interactions and numerics sections.
    """
    per = config["periodic"]
    states = per["states"]
    if state not in states:
        raise ValueError(f"unknown periodic state {state!r}; configured: {sorted(states)}")
    overrides = dict(states[state] or {})
    inter = copy.deepcopy(dict(config["interactions"]))
    numer = copy.deepcopy(dict(config["numerics"]))
    for key, value in overrides.items():
        if key in INTERACTION_KEYS:
            inter[key] = value
        elif key in NUMERICS_KEYS:
            numer[key] = value
        else:
            raise ValueError(f"state {state!r}: key {key!r} overrides nothing")
    sus = copy.deepcopy(dict(config["suspension"]))
    if phi is not None:
        sus["solid_fraction"] = float(phi)
    return {
        "state": state,
        "shear_rate_1_per_s": float(shear_rate_1_per_s),
        "seed": int(seed if seed is not None else config["packing"]["seed"]),
        "suspension": sus,
        "interactions": inter,
        "numerics": numer,
        "cone_plate": {
            k: v for k, v in (config.get("cone_plate") or {}).items() if k.startswith("rheometer_")
        },
        "run": {
            k: per[k]
            for k in (
                "strain",
                "transient_strain",
                "min_steady_strain",
                "samples_per_strain",
                "dump_interval_strain",
            )
        },
    }


def reduced_units(spec: Mapping[str, Any]) -> units.ReducedUnits:
    """The unit system of a run spec."""
    return units.ReducedUnits.from_config(spec)


def numerics_for(spec: Mapping[str, Any]) -> units.RunNumerics:
    """Density, stiffness and time step of a run spec (:func:`stf.units.run_numerics`)."""
    u = reduced_units(spec)
    inter, num = spec["interactions"], spec["numerics"]
    return units.run_numerics(
        u.reduced_rate(spec["shear_rate_1_per_s"]),
        stokes_number=num["stokes_number"],
        target_overlap=num["target_max_overlap"],
        force_floor=num["contact_force_floor"],
        force_per_rate=num["contact_force_per_rate"],
        h_min=inter["lubrication_min_gap_a"],
        radius_ratio=spec["suspension"]["radius_ratio"],
        contact_model=inter["contact_model"],
        poisson_ratio=inter["poisson_ratio"],
        lubrication=bool(inter["lubrication"]),
        drag=bool(inter["drag"]),
        timestep_fraction_contact=num["timestep_fraction_contact"],
        timestep_fraction_lubrication=num["timestep_fraction_lubrication"],
        timestep_fraction_drag=num["timestep_fraction_drag"],
    )


def forcefield_variables(
    spec: Mapping[str, Any], numerics: units.RunNumerics | None = None
) -> dict[str, object]:
    """Index variables of ``lammps_inputs/forcefield.in`` for a run spec (reduced units)."""
    inter = spec["interactions"]
    num = numerics or numerics_for(spec)
    u = reduced_units(spec)
    lam = u.repulsion_length_a
    k_n = num.contact_stiffness
    youngs = num.youngs_modulus if inter["contact_model"] == "hertz_mindlin" else k_n
    return {
        "ff_contact": inter["contact_model"],
        "ff_youngs": float(youngs),
        "ff_poisson": float(inter["poisson_ratio"]),
        "ff_kn": float(k_n),
        "ff_kt": float(inter["linear_tangential_stiffness_ratio"] * k_n),
        "ff_restitution": float(inter["restitution_coefficient"]),
        "ff_xgt": float(inter["tangential_damping_ratio"]),
        "ff_mu": float(inter["friction_coefficient"]),
        "ff_rlarge": float(spec["suspension"]["radius_ratio"]),
        "ff_repulsion": int(bool(inter["repulsion"])),
        "ff_kappa": 1.0 / lam,
        "ff_rep_hcut": float(inter["repulsion_cutoff_lengths"] * lam),
        "ff_lubrication": int(bool(inter["lubrication"])),
        "ff_eta": units.ETA_F_REDUCED,
        "ff_hmin": float(inter["lubrication_min_gap_a"]),
        "ff_hmax": float(inter["lubrication_max_gap_a"]),
        "ff_lub_tangential": "yes" if inter["tangential_lubrication"] else "no",
        "ff_lub_form": inter["lubrication_form"],
        "ff_drag": int(bool(inter["drag"])),
    }


def packing_info(path: str | os.PathLike[str]) -> dict[str, float]:
    """Particle count, solid fraction and box of a packing data file."""
    from stf.packing import solid_fraction

    data = read_sphere_data(path)
    return {
        "n_particles": int(data.radii.size),
        "phi": solid_fraction(data),
        "radius_large": float(data.radii.max()),
    }


# ---- the run ---------------------------------------------------------------------------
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
        "reduced_stress": stats.mean,
        "reduced_stress_err": stats.stderr,
        "stokes_number": nm.stokes_number,
        "strain_start": stats.x_start,
        "strain_end": stats.x_end,
    }


OVERLAP_HALT = re.compile(r"fix-id ff_overlap_halt met on step (\d+) with value (\S+)")
MAX_OVERLAP_LINE = re.compile(r"^MAX_OVERLAP = (\S+)$", re.MULTILINE)


def overlap_error(message: str, bound: float) -> ValueError | None:
    """The one-line ValueError for a run stopped by forcefield.in's per-step overlap bound."""
    hit = OVERLAP_HALT.search(message)
    if hit is None:
        return None
    return ValueError(
        f"max overlap {float(hit.group(2)):.4g} a exceeds the bound {bound:.4g} a "
        f"(step {hit.group(1)}, numerics.max_overlap_bound, checked every step); stiffen the "
        "contact (numerics.contact_force_per_rate / target_max_overlap)"
    )


def logged_max_overlap(log: str) -> float:
    """The largest overlap of every step (``MAX_OVERLAP = ...`` printed by the template)."""
    hit = MAX_OVERLAP_LINE.search(log)
    if hit is None:
        raise ValueError("LAMMPS log has no MAX_OVERLAP line")
    return float(hit.group(1))


def run_periodic_shear(
    params: Mapping[str, Any],
    packing_data: str | os.PathLike[str],
    out_dir: str | os.PathLike[str],
    plugin: str | os.PathLike[str] | None,
    nprocs: int = 1,
    launcher: str | None = None,
    *,
    log_file: str | os.PathLike[str] | None = None,
    template: str | os.PathLike[str] = TEMPLATE,
    forcefield: str | os.PathLike[str] = FORCEFIELD,
    postprocess: Callable[[Path], dict[str, Any]] | None = None,
) -> dict[str, Any]:
    """Shear ``packing_data`` at the spec's rate; write the run's files into ``out_dir``.

    ``postprocess(folder)``, if given, runs on the finished files in the scratch folder (before
    it replaces ``out_dir``) and returns the row (e.g. the cross-check's contact statistics).

    Files: ``series.csv`` (time series, reduced and SI stress), ``summary.json`` (the row),
    ``particles.dump`` (OVITO trajectory: first frame before shear, last at steady shear, and
    every ``dump_interval_strain`` if > 0), ``final_particles.dump`` (per-atom virial stress
    and contact count), ``final_pairs.dump`` (pair ids, distance, normal pair force).
    Everything is written into a scratch folder and moved into ``out_dir`` only on success.
    Raises LammpsError / ValueError with one line on failure (lost atoms, NaN, overlap above
    ``numerics.max_overlap_bound``, steady window shorter than ``min_steady_strain``).
    """
    spec = copy.deepcopy(dict(params))
    num, run = spec["numerics"], spec["run"]
    if plugin is None:
        raise ValueError("no plugin .so was given (drag/stf, overlap/stf, lubricate/stf)")
    if run["strain"] < run["transient_strain"] + run["min_steady_strain"]:
        raise ValueError(
            f"steady window too short: strain {run['strain']:g} < transient "
            f"{run['transient_strain']:g} + minimum steady window {run['min_steady_strain']:g}"
        )
    out_dir = Path(out_dir)
    pack = packing_info(packing_data)
    u = reduced_units(spec)
    nm = numerics_for(spec)
    gd = nm.reduced_rate
    n_steps = nm.steps(run["strain"])
    log_path = Path(log_file) if log_file is not None else out_dir.with_name(out_dir.name + ".log")
    with runs.scratch_output(out_dir) as scratch:
        # private copies: LAMMPS reads its input lazily, so edits during a run cannot leak in
        shutil.copy(template, scratch / "periodic_shear.in")
        shutil.copy(forcefield, scratch / "forcefield.in")
        variables: dict[str, object] = {
            "data_file": str(Path(packing_data).resolve()),
            "forcefield": str(scratch / "forcefield.in"),
            "gd": gd,
            "final_local": str(scratch / "final_pairs.dump"),
            **runs.output_variables(nm, n_steps, run, scratch, num["neighbor_skin_a"]),
            "ff_overlap_bound": float(num["max_overlap_bound"]),
        }
        variables.update(forcefield_variables(spec, nm))
        t0 = time.perf_counter()
        try:
            log = run_lammps(
                scratch / "periodic_shear.in",
                log_path,
                variables,
                nprocs=nprocs,
                launcher=launcher,
                plugin=plugin,
            )
        except LammpsError as exc:
            overlap = overlap_error(str(exc), num["max_overlap_bound"])
            if overlap is None:
                raise
            raise overlap from exc
        wall = time.perf_counter() - t0
        series, row = analyse_run(
            spec, scratch, pack, u, nm, n_steps, wall, nprocs, logged_max_overlap(log)
        )
        series.to_csv(scratch / "series.csv", index=False, float_format="%.10g")
        with open(scratch / "summary.json", "w") as fh:
            json.dump({**row, "spec": spec}, fh, indent=2, sort_keys=True)
            fh.write("\n")
        if postprocess is not None:
            row = postprocess(scratch)
        for tmp in ("series.txt", "pairs.txt", "periodic_shear.in", "forcefield.in"):
            (scratch / tmp).unlink(missing_ok=True)
    return row


def component_stress_pa(
    pair_stress: np.ndarray, gd: float, phi: float, u: units.ReducedUnits
) -> tuple[float, float]:
    """Mean total shear stress (Pa) and its blocking error for one off-diagonal component
    of the reduced pair stress over the steady window (solvent and Einstein terms added)."""
    total = np.array([units.suspension_reduced_stress(s, gd, phi) for s in pair_stress])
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
        ],
    )
    if not np.all(np.isfinite(raw.to_numpy())):
        raise ValueError("time series contains NaN or inf")
    phi = float(pack["phi"])
    gd = nm.reduced_rate
    n = int(pack["n_particles"])
    radii = {1: 1.0, 2: float(pack["radius_large"])}
    frames = {
        step: runs.contact_statistics(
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
    total = np.array([units.suspension_reduced_stress(s, gd, phi) for s in pair_sigma])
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
            "spin_ratio": raw["spin"] / (-0.5 * gd),
        }
    )
    series["shear_stress_pa"] = [u.stress_to_pa(s) for s in series["shear_stress_reduced"]]
    strain = series["strain"].to_numpy()
    stats = analysis.steady_state(
        strain,
        total,
        min_start=run["transient_strain"],
        min_window=run["min_steady_strain"],
    )
    sl = slice(stats.start_index, None)

    def window_mean(col: str) -> tuple[float, float]:
        vals = series[col].to_numpy()[sl]
        return float(vals.mean()), float(analysis.block_standard_error(vals)[0])

    rate = spec["shear_rate_1_per_s"]
    row: dict[str, Any] = flow_row(
        spec, stats, u, nm, engine="lammps", geometry="periodic", phi=phi, n_particles=n
    )
    tau, tau_err = row["shear_stress_pa"], row["shear_stress_err_pa"]
    z, z_err = window_mean("contact_number")
    frict, _ = window_mean("frictional_fraction")
    touch, _ = window_mean("touching_fraction")
    n1, _ = window_mean("n1_reduced")
    n2, _ = window_mean("n2_reduced")
    ppart, _ = window_mean("particle_pressure_reduced")
    ke, _ = window_mean("kinetic_energy_fluct")
    pair_mean = float(pair_sigma[sl].mean())
    spin, spin_err = window_mean("spin_ratio")
    component = {}
    for name, pair in (("xy", pair_xy), ("yx", pair_yx)):
        mean, err = component_stress_pa(pair[sl], gd, phi, u)
        component |= {f"shear_stress_{name}_pa": mean, f"shear_stress_{name}_err_pa": err}
    row |= {
        "max_overlap": max_overlap,
        "contact_number": z,
        "contact_number_err": z_err,
        "frictional_fraction": frict,
        "touching_fraction": touch,
        "torque_n_m": u.rheometer_torque_n_m(tau),
        "torque_err_n_m": u.rheometer_torque_n_m(tau_err),
        "normal_stress_difference_1_pa": u.stress_to_pa(n1),
        "normal_stress_difference_2_pa": u.stress_to_pa(n2),
        "particle_pressure_pa": u.stress_to_pa(ppart),
        "pair_relative_viscosity": u.relative_viscosity_reduced(pair_mean, gd),
        "kinetic_energy": ke,
        "stationary": bool(stats.stationary),
        "physical_stokes_number": u.stokes_number(rate),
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
        "spin_ratio": spin,
        "spin_ratio_err": spin_err,
        "wall_time_s": wall_time_s,
        "atom_steps_per_s": n * n_steps / wall_time_s if wall_time_s > 0 else float("nan"),
    }
    for key in ("relative_viscosity", "viscosity_pa_s", "contact_number"):
        finite(key, row[key])
    return series, row


def combine_rows(
    summaries: list[str | os.PathLike[str]], columns: list[str] = ROW_COLUMNS
) -> pd.DataFrame:
    """The combined table of ``columns`` from the runs' ``summary.json`` files (sorted)."""
    rows = []
    for path in summaries:
        with open(path) as fh:
            data = json.load(fh)
        rows.append({k: data[k] for k in columns})
    table = pd.DataFrame(rows, columns=columns)
    return table.sort_values(["state", "phi", "seed", "shear_rate_1_per_s"]).reset_index(drop=True)
