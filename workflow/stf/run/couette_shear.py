"""One Couette cell and one Couette run.

* :func:`build_cell`: a periodic packing -> the cell's data file (ids: suspension, bottom wall,
  top wall) and JSON summary (:func:`stf.geometry.couette.cut_walls`);
* :func:`run_couette`: the cell and a run spec (:mod:`stf.geometry.couette_plan`) -> LAMMPS
  (lammps_inputs/couette.in with forcefield.in, passed by the caller) -> ``series.csv``,
  ``summary.json`` (the row), ``profiles.csv`` and the particle dumps.
"""

from __future__ import annotations

import copy
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pandas as pd

from stf.geometry import couette as cw
from stf.geometry.packing import max_overlap
from stf.io.json_files import read_row, write_json
from stf.io.lammps import read_sphere_data, write_sphere_data
from stf.run import folders
from stf.run.bounded import logged_max_overlap, run_bounded
from stf.run.couette_analysis import analyse_run
from stf.run.forcefield import forcefield_variables, numerics_for
from stf.run.lammps import Launch
from stf.run.sampling import output_variables

PathLike = str | os.PathLike[str]


def build_cell(
    packing_data: str | os.PathLike[str],
    spec: Mapping[str, Any],
    data_out: str | os.PathLike[str],
    summary_out: str | os.PathLike[str],
) -> dict[str, Any]:
    """Cut the cell of ``spec`` (:func:`stf.geometry.couette_plan.cell_spec`) from the packing;
    write its data file and summary (:func:`write_cell`) and return the summary."""
    packing = read_sphere_data(packing_data)
    cell = cw.cut_walls(packing, spec["gap_a"], spec["wall_thickness_a"], spec["lateral_replicas"])
    extra = {"packing_max_overlap": max_overlap(packing), "requested": dict(spec)}
    return write_cell(cell, data_out, summary_out, extra)


def write_cell(
    cell: cw.CouetteCell,
    data_out: str | os.PathLike[str],
    summary_out: str | os.PathLike[str],
    extra: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """The cell's data file (ids: suspension, bottom wall, top wall) and JSON summary (lengths
    in a; ``extra`` added to it); returns the summary."""
    write_sphere_data(
        data_out,
        cell.positions,
        cell.radii,
        cell.types,
        cell.box,
        title="Couette cell: suspension, bottom wall, top wall (stf.geometry.couette)",
        n_types=2,
    )
    summary = {
        "gap_a": cell.gap,
        "y_bottom": cell.y_bottom,
        "y_top": cell.y_top,
        "wall_thickness_a": cell.wall_thickness,
        "area": cell.area,
        "box": list(cell.box),
        "n_fluid": cell.count(cw.FLUID),
        "n_bottom": cell.count(cw.BOTTOM),
        "n_top": cell.count(cw.TOP),
        "radius_large": float(cell.radii.max()),
        "gap_solid_fraction": cell.gap_solid_fraction,
        "wall_fluid_max_overlap": cw.max_wall_fluid_overlap(cell),
        **(extra or {}),
    }
    write_json(summary_out, summary)
    return summary


def template_variables(
    spec: Mapping[str, Any],
    cell_data: str | os.PathLike[str],
    cell: Mapping[str, Any],
    folder: Path,
    forcefield: str | os.PathLike[str],
) -> tuple[dict[str, object], Any, int]:
    """Index variables of ``couette.in`` (outputs into ``folder``), numerics, step count."""
    num, run = spec["numerics"], spec["run"]
    nm = numerics_for(spec)
    gd = nm.reduced_rate
    n_steps = nm.steps(run["strain"])
    n_fluid, n_bottom = int(cell["n_fluid"]), int(cell["n_bottom"])
    variables: dict[str, object] = {
        "data_file": str(Path(cell_data).resolve()),
        "forcefield": str(Path(forcefield).resolve()),
        "gd": gd,
        "wall_speed": gd * float(cell["gap_a"]),
        "y_bottom": float(cell["y_bottom"]),
        "gap": float(cell["gap_a"]),
        "n_fluid": n_fluid,
        "bottom_first": n_fluid + 1,
        "bottom_last": n_fluid + n_bottom,
        "top_first": n_fluid + n_bottom + 1,
        "top_last": n_fluid + n_bottom + int(cell["n_top"]),
        "profile_every": max(1, round(run["profile_interval_strain"] * nm.steps_per_strain)),
        "profile_file": str(folder / "profile.dump"),
        **output_variables(nm, n_steps, run, folder, num["neighbor_skin_a"]),
        "ff_overlap_bound": float(num["max_overlap_bound"]),
    }
    variables.update(forcefield_variables(spec, nm))
    return variables, nm, n_steps


def wall_spheres(cell_data: str | os.PathLike[str], n_fluid: int) -> pd.DataFrame:
    """y and radius of the cell's wall spheres (ids after the suspension's)."""
    data = read_sphere_data(cell_data)
    walls = data.ids > n_fluid
    return pd.DataFrame({"y": data.positions[walls, 1], "radius": data.radii[walls]})


def run_couette(
    params: Mapping[str, Any],
    cell: tuple[PathLike, PathLike],
    out_dir: PathLike,
    launch: Launch,
    *,
    template: PathLike,
    forcefield: PathLike,
    log_file: PathLike | None = None,
) -> dict[str, Any]:
    """Shear the cell (``cell``: its data file and JSON summary, :func:`build_cell`) at the
    spec's nominal rate (LAMMPS started as ``launch`` says); write the run's files into
    ``out_dir``.

    Files: ``series.csv`` (wall stresses, :data:`stf.run.couette_analysis.SERIES_COLUMNS`),
    ``summary.json`` (the row + spec), ``profiles.csv`` (phi(y), v_x(y) / U over the steady
    window), ``particles.dump`` (OVITO: id type radius x y z vx vy vz fx fy fz role; first and
    last frame, and every ``dump_interval_strain`` if > 0), ``final_particles.dump``. Written
    to a scratch folder, moved to ``out_dir`` only on success. Raises LammpsError / ValueError
    with one line (lost atoms, NaN, overlap above ``numerics.max_overlap_bound``, a wall stress
    of the wrong sign, steady window too short, a core that does not shear).
    """
    spec = copy.deepcopy(dict(params))
    if launch.plugin is None:
        raise ValueError("the Couette run needs the plugin .so (overlap bound, lubrication, drag)")
    cell_data, cell_json = cell
    summary = read_row(cell_json)
    out_dir = Path(out_dir)
    log_path = Path(log_file) if log_file is not None else out_dir.with_name(out_dir.name + ".log")
    with folders.scratch_output(out_dir) as scratch:
        variables, nm, n_steps = template_variables(spec, cell_data, summary, scratch, forcefield)
        bound = float(spec["numerics"]["max_overlap_bound"])
        log, wall = run_bounded(template, log_path, variables, launch, bound)
        walls = wall_spheres(cell_data, int(summary["n_fluid"]))
        series, row, profiles = analyse_run(scratch, spec, summary, walls, nm)
        n_atoms = int(summary["n_fluid"]) + int(summary["n_bottom"]) + int(summary["n_top"])
        row |= {
            "max_overlap": logged_max_overlap(log),
            "n_steps": n_steps,
            "wall_time_s": wall,
            "atom_steps_per_s": n_atoms * n_steps / wall if wall > 0 else float("nan"),
        }
        folders.write_run_files(scratch, series, {**row, "spec": spec})
        profiles.to_csv(scratch / "profiles.csv", index=False, float_format="%.10g")
        folders.remove_files(scratch, ("series.txt", "pairs.txt", "profile.dump"))
    return row
