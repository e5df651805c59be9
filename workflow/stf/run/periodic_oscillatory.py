"""One oscillatory Lees-Edwards run of the periodic cell: a spec of
:func:`stf.geometry.periodic.oscillatory_run_spec` and a packing -> LAMMPS
(lammps_inputs/periodic_shear.in with control = oscillatory, oscillatory_control.in and
forcefield.in) -> ``series.csv`` (stress, strain, rate, box tilt), ``summary.json`` (the row:
G', G'', eta', I3/I1, contacts; docs/oscillatory.md)."""

from __future__ import annotations

import copy
import os
import shutil
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from stf import units
from stf.geometry.packing import packing_info
from stf.io.lammps import read_ave_time, read_dump_local_frames
from stf.run import folders
from stf.run.bounded import logged_max_overlap, run_bounded
from stf.run.contacts import contact_statistics
from stf.run.forcefield import forcefield_variables, numerics_arguments, reduced_units
from stf.run.lammps import Launch
from stf.run.oscillatory_analysis import CycleModuli, cycle_moduli
from stf.run.sampling import output_variables

#: columns of an oscillatory run's row (the table's, with seed for the seed average)
OSCILLATORY_COLUMNS = [
    "state",
    "phi",
    "seed",
    "n_particles",
    "frequency_hz",
    "strain_amplitude",
    "storage_modulus_pa",
    "storage_modulus_err_pa",
    "loss_modulus_pa",
    "loss_modulus_err_pa",
    "dynamic_viscosity_pa_s",
    "dynamic_viscosity_err_pa_s",
    "i3_over_i1",
    "i3_over_i1_err",
    "contact_number",
    "frictional_fraction",
    "n_cycles",
    "stationary",
    "loss_modulus_drift",
    "peak_rate_1_per_s",
    "reduced_angular_frequency",
    "stokes_number",
    "physical_stokes_number",
    "max_overlap",
    "timestep",
    "steps_per_cycle",
    "n_steps",
    "wall_time_s",
    "wall_time_per_cycle_s",
]

#: the run's input files (keyword -> its name in the scratch folder)
TEMPLATE_INPUTS = {
    "template": "periodic_shear.in",
    "forcefield": "forcefield.in",
    "oscillatory_control": "oscillatory_control.in",
}
PathLike = str | os.PathLike[str]

SERIES_NAMES = ["step", "strain", "pxy", "pyx", "pxx", "pyy", "pzz", "z", "keflu", "ketot"]
SERIES_NAMES += ["erot", "spin", "gd"]
TILT_NAMES = ["step", "xy", "lx", "ly", "strain", "gd"]


def oscillation_for(spec: Mapping[str, Any]) -> units.OscillationNumerics:
    """Density, stiffness and time step of an oscillatory spec
    (:func:`stf.units.oscillation_numerics`)."""
    u = reduced_units(spec)
    return units.oscillation_numerics(
        u.reduced_angular_frequency(spec["frequency_hz"]),
        spec["strain_amplitude"],
        int(spec["run"]["samples_per_cycle"]),
        **numerics_arguments(spec),
    )


def run_periodic_oscillatory(
    spec_in: Mapping[str, Any],
    packing_data: PathLike,
    out_dir: PathLike,
    launch: Launch,
    log_file: PathLike | None = None,
    **inputs: PathLike,
) -> dict[str, Any]:
    """Oscillate ``packing_data`` as the spec says; write ``series.csv`` and ``summary.json``
    (and the template's particle dumps) into ``out_dir`` (through a scratch folder, so a failed
    run leaves nothing). ``inputs``: the files :data:`TEMPLATE_INPUTS` names (``template`` =
    lammps_inputs/periodic_shear.in, ``forcefield``, ``oscillatory_control``), copied into the
    scratch folder and run from there. Raises ValueError with one line on a failure (overlap
    bound, NaN, no analysed cycle)."""
    if sorted(inputs) != sorted(TEMPLATE_INPUTS):
        raise ValueError(
            f"an oscillatory run needs {sorted(TEMPLATE_INPUTS)}, got {sorted(inputs)}"
        )
    spec = copy.deepcopy(dict(spec_in))
    run, num = spec["run"], spec["numerics"]
    if launch.plugin is None:
        raise ValueError("no plugin .so was given (drag/stf, overlap/stf, lubricate/stf)")
    if not run["cycles"] > run["transient_cycles"]:
        raise ValueError(f"oscillatory.cycles = {run['cycles']} must exceed transient_cycles")
    osc = oscillation_for(spec)
    nm = osc.numerics
    pack = packing_info(packing_data)
    out_dir = Path(out_dir)
    samples = int(run["samples_per_cycle"])
    every = osc.steps_per_cycle // samples
    n_steps = int(run["cycles"]) * osc.steps_per_cycle
    log_path = Path(log_file) if log_file is not None else out_dir.with_name(out_dir.name + ".log")
    with folders.scratch_output(out_dir) as scratch:
        for key, name in TEMPLATE_INPUTS.items():
            shutil.copy(inputs[key], scratch / name)
        sampled = {"strain": 1.0, "samples_per_strain": 1.0, "dump_interval_strain": 0.0}
        variables: dict[str, object] = {
            "data_file": str(Path(packing_data).resolve()),
            "forcefield": str(scratch / "forcefield.in"),
            "final_local": str(scratch / "final_pairs.dump"),
            **output_variables(nm, n_steps, sampled, scratch, num["neighbor_skin_a"]),
            "control": "oscillatory",
            "gd": osc.peak_rate,
            "osc_omega": osc.angular_frequency,
            "osc_gamma0": osc.strain_amplitude,
            "oscillatory_control": str(scratch / "oscillatory_control.in"),
            "tilt_file": str(scratch / "tilt.txt"),
            "dt": osc.timestep,
            # instantaneous samples, M per cycle (fix ave/time with nrepeat = 1)
            "nevery": every,
            "nrepeat": 1,
            "nfreq": every,
            "local_every": every * max(1, samples // int(run["contact_frames_per_cycle"])),
            "ff_overlap_bound": float(num["max_overlap_bound"]),
        }
        variables.update(forcefield_variables(spec, nm))
        log, wall = run_bounded(
            scratch / "periodic_shear.in", log_path, variables, launch, num["max_overlap_bound"]
        )
        series, row = analyse_oscillation(spec, scratch, osc, pack, wall)
        row["max_overlap"] = logged_max_overlap(log)
        folders.write_run_files(scratch, series, {**row, "spec": spec})
        scratch_files = ("series.txt", "pairs.txt", "tilt.txt", *TEMPLATE_INPUTS.values())
        folders.remove_files(scratch, scratch_files)
    return row


def analyse_oscillation(
    spec: Mapping[str, Any],
    folder: Path,
    osc: units.OscillationNumerics,
    pack: Mapping[str, float],
    wall_time_s: float,
) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Series and row of a finished oscillatory run in ``folder`` (packing ``pack``)."""
    run = spec["run"]
    u = reduced_units(spec)
    n_steps = int(run["cycles"]) * osc.steps_per_cycle
    raw = read_ave_time(folder / "series.txt", SERIES_NAMES)
    tilt = read_ave_time(folder / "tilt.txt", TILT_NAMES)
    if not np.all(np.isfinite(raw.to_numpy())):
        raise ValueError("time series contains NaN or inf")
    phi = float(pack["phi"])
    gd_t = raw["gd"].to_numpy()
    pair = -0.5 * (raw["pxy"].to_numpy() + raw["pyx"].to_numpy())
    # solvent + Einstein terms at the instantaneous rate (units.suspension_reduced_stress)
    total = units.suspension_reduced_stress(pair, gd_t, phi)
    series = pd.DataFrame(
        {
            "step": raw["step"].astype(int),
            "time_s": raw["step"] * osc.timestep * u.time_s,
            "strain": raw["strain"],
            "reduced_shear_rate": gd_t,
            "box_tilt_strain": tilt["xy"] / tilt["ly"],
            "box_length_x": tilt["lx"],
            "box_length_y": tilt["ly"],
            "pair_shear_stress_reduced": pair,
            "shear_stress_reduced": total,
            "shear_stress_pa": u.stress_to_pa(total),
            "contact_number": raw["z"],
        }
    )
    samples = int(run["samples_per_cycle"])
    every = osc.steps_per_cycle // samples
    first = int(run["transient_cycles"]) * osc.steps_per_cycle
    kept = (series["step"] >= first) & (series["step"] < n_steps)
    moduli = cycle_moduli(
        series.loc[kept, "shear_stress_reduced"].to_numpy(), osc.strain_amplitude, samples
    )
    if int(kept.sum()) != moduli.n_cycles * samples or series.loc[kept, "step"].iloc[0] != first:
        raise ValueError(f"the series is not sampled every {every} steps from step {first}")
    contacts = analysed_contacts(spec, folder, pack, first, n_steps)
    row = oscillation_row(spec, u, osc, moduli, phi)
    row |= contacts | {
        "n_particles": int(pack["n_particles"]),
        "n_steps": int(n_steps),
        "wall_time_s": wall_time_s,
        "wall_time_per_cycle_s": wall_time_s / float(run["cycles"]),
    }
    return series, row


def oscillation_row(
    spec: Mapping[str, Any],
    u: units.ReducedUnits,
    osc: units.OscillationNumerics,
    moduli: CycleModuli,
    phi: float,
) -> dict[str, Any]:
    """The moduli part of the row (SI): G', G'', eta' = G'' / omega, I3/I1, their errors."""
    omega = 2.0 * np.pi * spec["frequency_hz"]
    g1, g1_err = moduli.mean_err(moduli.storage)
    g2, g2_err = moduli.mean_err(moduli.loss)
    i31, i31_err = moduli.mean_err(moduli.i3_over_i1)
    return {
        "state": spec["state"],
        "phi": phi,
        "seed": int(spec["seed"]),
        "frequency_hz": float(spec["frequency_hz"]),
        "strain_amplitude": float(spec["strain_amplitude"]),
        "storage_modulus_pa": u.stress_to_pa(g1),
        "storage_modulus_err_pa": u.stress_to_pa(g1_err),
        "loss_modulus_pa": u.stress_to_pa(g2),
        "loss_modulus_err_pa": u.stress_to_pa(g2_err),
        "dynamic_viscosity_pa_s": u.stress_to_pa(g2) / omega,
        "dynamic_viscosity_err_pa_s": u.stress_to_pa(g2_err) / omega,
        "i3_over_i1": i31,
        "i3_over_i1_err": i31_err,
        "n_cycles": moduli.n_cycles,
        "stationary": bool(moduli.stationary),
        "loss_modulus_drift": moduli.loss_drift,
        "peak_rate_1_per_s": float(spec["shear_rate_1_per_s"]),
        "reduced_angular_frequency": osc.angular_frequency,
        "stokes_number": osc.numerics.stokes_number,
        "physical_stokes_number": u.oscillation_stokes_number(spec["frequency_hz"]),
        "timestep": osc.timestep,
        "steps_per_cycle": osc.steps_per_cycle,
    }


def analysed_contacts(
    spec: Mapping[str, Any], folder: Path, pack: Mapping[str, float], first: int, last: int
) -> dict[str, float]:
    """Contact number and frictional fraction averaged over the pair frames of the analysed
    cycles (steps first <= s < last)."""
    inter = spec["interactions"]
    n = int(pack["n_particles"])
    radii = {1: 1.0, 2: float(pack["radius_large"])}
    frames = [
        contact_statistics(
            rows, radii, inter["lubrication_max_gap_a"], n, inter["friction_coefficient"]
        )
        for step, rows in read_dump_local_frames(folder / "pairs.txt")
        if first <= step < last
    ]
    if not frames:
        raise ValueError("no pair frame in the analysed cycles")
    return {
        key: float(np.mean([f[key] for f in frames]))
        for key in ("contact_number", "frictional_fraction")
    }
