"""YADE cross-check helpers: neutral packing files, parameter files, pair law, agreement table.

The YADE scripts in ``workflow/yade/`` run on Debian's system Python and may only read
plain CSV/JSON; this module (project environment) writes those files from the packing
stage's LAMMPS data file and from the validated config, and turns the results of both
engines into ``results/crosscheck/crosscheck.csv``.

YADE's implicit lubrication law (Chevremont, Chareyre & Bodiguel, Phys. Rev. Fluids 4,
064302, 2019) needs a strictly positive gap for every pair it starts with; the LAMMPS
packing has touching pairs (gap ~ 0), so :func:`relax_packing` pushes every surface pair
to a gap of at least ``min_gap`` while the radii, the box and hence phi stay unchanged.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.optimize import minimize
from scipy.spatial import cKDTree

PACKING_COLUMNS = ("id", "type", "radius", "x", "y", "z")


@dataclass(frozen=True)
class Packing:
    """Spheres in an orthogonal periodic box with its lower corner at the origin."""

    ids: np.ndarray
    types: np.ndarray
    radii: np.ndarray
    positions: np.ndarray
    box: np.ndarray

    @property
    def solid_fraction(self) -> float:
        return float(4.0 / 3.0 * math.pi * np.sum(self.radii**3) / np.prod(self.box))


def from_sphere_data(data) -> Packing:
    """Convert :class:`stf.packing.SphereData` (LAMMPS data file) to a :class:`Packing`."""
    box = np.asarray(data.box_lengths, dtype=float)
    pos = np.mod(np.asarray(data.positions, dtype=float) - data.box_lo, box)
    return Packing(
        np.asarray(data.ids, dtype=int),
        np.asarray(data.types, dtype=int),
        np.asarray(data.radii, dtype=float),
        pos,
        box,
    )


def pair_gaps(p: Packing, reach: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pairs (i, j), minimum-image separations and surface gaps, centre distance < reach."""
    tree = cKDTree(np.mod(p.positions, p.box), boxsize=p.box)
    pairs = tree.query_pairs(reach, output_type="ndarray")
    if len(pairs) == 0:
        return pairs.reshape(0, 2), np.zeros((0, 3)), np.zeros(0)
    d = p.positions[pairs[:, 1]] - p.positions[pairs[:, 0]]
    d -= p.box * np.round(d / p.box)
    gaps = np.linalg.norm(d, axis=1) - p.radii[pairs[:, 0]] - p.radii[pairs[:, 1]]
    return pairs, d, gaps


def min_gap(p: Packing) -> float:
    """Smallest surface gap of the packing (negative = overlap)."""
    _, _, gaps = pair_gaps(p, 2.0 * p.radii.max() + 0.5)
    return float(gaps.min()) if len(gaps) else math.inf


def relax_packing(p: Packing, gap: float, max_iter: int = 20000) -> Packing:
    """Move the spheres so every surface gap is >= ``gap`` (radii, box, phi unchanged).

    Minimises the harmonic overlap energy sum (gap - h_ij)^2 over pairs with h_ij < gap
    (equivalently: spheres inflated by gap/2 pushed apart) with L-BFGS; raises
    ``ValueError`` if some gap is still below 0.9 * gap (the inflated packing is jammed).
    """
    if gap <= 0:
        raise ValueError(f"relaxation gap must be > 0, got {gap}")
    reach = 2.0 * p.radii.max() + gap + 0.5
    pos0 = p.positions.copy()
    n = len(pos0)
    pairs = pair_gaps(p, reach)[0]

    def energy(flat: np.ndarray) -> tuple[float, np.ndarray]:
        x = flat.reshape(n, 3)
        d = x[pairs[:, 1]] - x[pairs[:, 0]]
        d -= p.box * np.round(d / p.box)
        r = np.linalg.norm(d, axis=1)
        short = gap - (r - p.radii[pairs[:, 0]] - p.radii[pairs[:, 1]])
        act = short > 0
        e = float(np.sum(short[act] ** 2))
        g = np.zeros((n, 3))
        f = (2.0 * short[act] / r[act])[:, None] * d[act]
        np.add.at(g, pairs[act, 0], f)
        np.add.at(g, pairs[act, 1], -f)
        return e, g.ravel()

    pos = pos0.ravel()
    for _ in range(5):  # rebuild the pair list after large moves
        res = minimize(
            energy,
            pos,
            jac=True,
            method="L-BFGS-B",
            options={"maxiter": max_iter, "ftol": 1e-30, "gtol": 1e-14},
        )
        pos = res.x
        moved = Packing(p.ids, p.types, p.radii, np.mod(pos.reshape(n, 3), p.box), p.box)
        pairs = pair_gaps(moved, reach)[0]
        if min_gap(moved) >= 0.95 * gap:
            break
    h = min_gap(moved)
    if h < 0.9 * gap:
        raise ValueError(
            f"could not relax the packing to a minimum gap {gap:g} a (reached {h:.3g} a); "
            "lower crosscheck.relax_gap or the solid fraction"
        )
    return moved


def write_packing_csv(path: str | Path, p: Packing) -> None:
    """Neutral packing file: a '# box Lx Ly Lz' line, then id,type,radius,x,y,z rows."""
    path = Path(path)
    with path.open("w", newline="") as fh:
        fh.write("# box " + " ".join(repr(float(v)) for v in p.box) + "\n")
        w = csv.writer(fh)
        w.writerow(PACKING_COLUMNS)
        for k in range(len(p.ids)):
            w.writerow(
                [
                    int(p.ids[k]),
                    int(p.types[k]),
                    repr(float(p.radii[k])),
                    *(repr(float(v)) for v in p.positions[k]),
                ]
            )


def read_packing_csv(path: str | Path) -> Packing:
    """Read a file written by :func:`write_packing_csv`."""
    lines = Path(path).read_text().splitlines()
    if not lines or not lines[0].startswith("# box "):
        raise ValueError(f"{path}: first line must be '# box Lx Ly Lz'")
    box = np.array([float(v) for v in lines[0].split()[2:5]])
    rows = list(csv.DictReader(lines[1:]))
    return Packing(
        np.array([int(r["id"]) for r in rows]),
        np.array([int(r["type"]) for r in rows]),
        np.array([float(r["radius"]) for r in rows]),
        np.array([[float(r["x"]), float(r["y"]), float(r["z"])] for r in rows]),
        box,
    )


def write_lammps_data(path: str | Path, p: Packing) -> None:
    """LAMMPS ``atom_style sphere`` data file of the same packing (density 1, at rest)."""
    ntypes = int(p.types.max())
    lines = [
        "LAMMPS data file of the relaxed cross-check packing (stf.crosscheck)",
        "",
        f"{len(p.ids)} atoms",
        f"{ntypes} atom types",
        "",
        f"0 {float(p.box[0])!r} xlo xhi",
        f"0 {float(p.box[1])!r} ylo yhi",
        f"0 {float(p.box[2])!r} zlo zhi",
        "",
        "Atoms # sphere",
        "",
    ]
    for k in range(len(p.ids)):
        x, y, z = (repr(float(v)) for v in p.positions[k])
        lines.append(f"{int(p.ids[k])} {int(p.types[k])} {2.0 * float(p.radii[k])!r} 1 {x} {y} {z}")
    lines.append("")
    Path(path).write_text("\n".join(lines) + "\n")


# ---- the matched configuration ---------------------------------------------------------
#: interaction keys every matched state sets (stf.periodic.INTERACTION_KEYS); the values
#: make LAMMPS use YADE's laws: linear springs, no contact damping, no one-body drag, the
#: plugin's normal squeeze regularised at the roughness gap
MATCHED_FIXED = {
    "contact_model": "linear",
    "lubrication": True,
    "lubrication_form": "standard",
    "repulsion": True,
    "drag": False,
    # normal lubrication only: YADE's tangential lubrication cannot be kept (see
    # workflow/yade/shear_periodic.py, fix_new_interactions), so LAMMPS drops it too
    "tangential_lubrication": False,
}
#: crosscheck keys copied into the matched LAMMPS spec's numerics section
NUMERICS_FROM_CROSSCHECK = (
    "stokes_number",
    "target_max_overlap",
    "max_overlap_bound",
    "contact_force_floor",
    "contact_force_per_rate",
)
#: crosscheck keys that define the run length and sampling (spec["run"])
RUN_FROM_CROSSCHECK = ("strain", "transient_strain", "min_steady_strain", "samples_per_strain")


def surface_scale(roughness: float) -> float:
    """Radius factor s = 2 / (2 + eps) of the YADE spheres.

    YADE's roughness contact starts at fluid gap eps * a_m' (a_m' = s a_m the YADE mean
    radius); shrinking every radius by s puts that onset at centre distance
    (r_i + r_j)(1 - s) + s (r_i + r_j) = r_i + r_j, i.e. where the packing's (and LAMMPS's)
    surfaces touch, for every pair: 2 (1 - s) a_m = eps s a_m.
    """
    if roughness <= 0:
        raise ValueError(f"roughness must be > 0, got {roughness}")
    return 2.0 / (2.0 + roughness)


#: state keys that are cross-check settings, not force-field or numerics overrides
STATE_SETTINGS = ("roughness_a", "solid_fraction", "n_particles", "shear_rates_1_per_s")


def state_setting(crosscheck: dict, state: str, key: str):
    """A per-state cross-check setting (STATE_SETTINGS) or its stage-wide value.

    ``solid_fraction`` has no stage-wide key: None means the suspension's solid fraction.
    """
    states = crosscheck["states"]
    if state not in states:
        raise ValueError(f"unknown crosscheck state {state!r}; configured: {sorted(states)}")
    value = (states[state] or {}).get(key)
    return value if value is not None else crosscheck.get(key)


def state_rates(crosscheck: dict, state: str) -> list[float]:
    """Shear rates (1/s) of one matched state."""
    return [float(r) for r in state_setting(crosscheck, state, "shear_rates_1_per_s")]


def packing_label(solid_fraction: float, n_particles: int | None = None) -> str:
    """File label of a cross-check packing, e.g. 'phi0.585' or 'phi0.58_n300'.

    ``n_particles`` None (the stage's ``crosscheck.n_particles``) keeps the short label.
    """
    label = f"phi{float(solid_fraction):.4g}"
    return label if n_particles is None else f"{label}_n{int(n_particles)}"


def state_packing(config: dict, state: str) -> tuple[str, float, int]:
    """(label, solid fraction, particle count) of the packing a matched state runs on.

    A state's own ``n_particles`` (different from ``crosscheck.n_particles``) gets its own
    packing file; the seed and relaxation gap are the stage's.
    """
    cc = config["crosscheck"]
    phi = state_solid_fraction(config, state)
    n = int(state_setting(cc, state, "n_particles"))
    own_n = n if n != int(cc["n_particles"]) else None
    return packing_label(phi, own_n), phi, n


def state_solid_fraction(config: dict, state: str) -> float:
    """Solid fraction of the packing a matched state runs on (default: the suspension's)."""
    phi = state_setting(config["crosscheck"], state, "solid_fraction")
    return float(phi if phi is not None else config["suspension"]["solid_fraction"])


def matched_state_overrides(crosscheck: dict, state: str) -> dict:
    """Interaction and numerics overrides of one matched state (for stf.periodic.run_spec)."""
    eps = float(state_setting(crosscheck, state, "roughness_a"))
    s = surface_scale(eps)
    hmax = float(crosscheck["lubrication_max_gap_a"])
    over = dict(MATCHED_FIXED)
    over.update(
        {
            # the YADE contact onset (fluid gap eps s a_m) is where the squeeze saturates
            "lubrication_min_gap_a": eps * s,
            "lubrication_max_gap_a": hmax,
            "restitution_coefficient": float(crosscheck["restitution_coefficient"]),
            "linear_tangential_stiffness_ratio": float(
                crosscheck["linear_tangential_stiffness_ratio"]
            ),
        }
    )
    for key in NUMERICS_FROM_CROSSCHECK:
        over[key] = crosscheck[key]
    own = dict(crosscheck["states"][state] or {})
    over.update({k: v for k, v in own.items() if k not in STATE_SETTINGS})
    return over


def matched_spec(config: dict, state: str, shear_rate_1_per_s: float) -> dict:
    """Run spec (stf.periodic.run_spec) of a matched state, run settings of crosscheck."""
    import copy

    from stf import periodic

    cc = config["crosscheck"]
    over = matched_state_overrides(cc, state)
    cfg = copy.deepcopy(dict(config))
    lam = float(cfg["interactions"]["repulsion_length_a"])
    # yukawa/colloid cut at the lubrication range, as YADE's interaction range
    over.setdefault("repulsion_cutoff_lengths", float(cc["lubrication_max_gap_a"]) / lam)
    cfg["periodic"] = dict(cfg["periodic"])
    cfg["periodic"]["states"] = {**cfg["periodic"]["states"], state: over}
    spec = periodic.run_spec(cfg, state, shear_rate_1_per_s, seed=cc["seed"])
    spec["run"] = {k: float(cc[k]) for k in RUN_FROM_CROSSCHECK}
    spec["run"]["dump_interval_strain"] = 0.0
    return spec


def production_spec(config: dict, state: str, shear_rate_1_per_s: float) -> dict:
    """Run spec of a production periodic state on the cross-check packing and run settings."""
    from stf import periodic

    cc = config["crosscheck"]
    spec = periodic.run_spec(config, state, shear_rate_1_per_s, seed=cc["seed"])
    spec["run"] = {k: float(cc[k]) for k in RUN_FROM_CROSSCHECK}
    # the production runs are only compared in level with the matched ones, and their
    # thickened frictional state at 100 particles reaches the overlap bound in long runs
    spec["run"]["strain"] = float(cc["production_strain"])
    spec["run"]["dump_interval_strain"] = 0.0
    return spec


def yade_parameters(spec: dict, crosscheck: dict) -> dict:
    """Reduced parameters of workflow/yade/shear_periodic.py for a matched spec.

    Mapping (LAMMPS matched -> YADE; a_m = (r_i + r_j)/2, s = surface_scale(eps)):

    * radii r -> s r; density rho -> rho / s^3 (same masses);
    * roughness eps (YADE contact at fluid gap u < eps s a_m = LAMMPS h < 0);
    * lubrication: eta -> eta / s^2, so (3/2) pi eta' (s a_m)^2 = (3/2) pi eta a_m^2
      = 6 pi eta R*^2 for equal spheres (unequal radii: a_m^2 / (4 R*^2) = 1.058 times the
      plugin's value for r_j / r_i = 1.4); YADE's gap u = h + eps s a_m;
    * range: YADE drops a pair at u > MaxDist s a_m -> MaxDist = h_max / s + eps;
    * contact: YADE's elastic spring kn (2 E R*) is in series with the film, whose gap u
      carries the lubrication and the asperity spring alpha kn in parallel. With
      kn = K k_n (K = yade_series_stiffness_factor) and alpha = 1 / (K - 1) the static contact
      stiffness is kn alpha / (1 + alpha) = k_n (LAMMPS Hooke), and the stiff series spring
      leaves the contact damped by the lubrication as in LAMMPS (with K ~ 1 the contact would
      be a Maxwell element that bounces almost elastically); tangential ks = poisson * kn ->
      poisson = k_t / (K k_n); friction mu on the asperity force (LAMMPS: on the Hooke force;
      no contact damping in either, restitution 1);
    * repulsion F0 exp(-h / lambda): LinExponentialPotential in x = u / (s a_m) with decay
      L = lambda / s (exact for small-small pairs; lambda a_m for the others) and amplitude
      F0 exp(eps s / lambda) (the shift u = h + eps s a_m removed);
    * same Stokes number, stiffness and shear rate as :func:`stf.periodic.numerics_for`.
    """
    from stf import periodic, units

    inter = spec["interactions"]
    nm = periodic.numerics_for(spec)
    u = periodic.reduced_units(spec)
    eps = float(state_setting(crosscheck, spec["state"], "roughness_a"))
    s = surface_scale(eps)
    lam = u.repulsion_length_a
    k_n = nm.contact_stiffness
    k_t = float(inter["linear_tangential_stiffness_ratio"]) * k_n
    big_k = float(crosscheck["yade_series_stiffness_factor"])
    return {
        "eta": units.ETA_F_REDUCED / s**2,
        "roughness": eps,
        "lubrication_range": float(inter["lubrication_max_gap_a"]) / s + eps,
        "kn": big_k * k_n,
        "contact_alpha": 1.0 / (big_k - 1.0),
        "ks_over_kn": k_t / (big_k * k_n),
        "friction": float(inter["friction_coefficient"]),
        "density": nm.density / s**3,
        "repulsion_amplitude": math.exp(eps * s / lam) if inter["repulsion"] else 0.0,
        "repulsion_length": lam / s,
        "shear_rate": nm.reduced_rate,
        "strain": float(spec["run"]["strain"]),
        "samples_per_strain": float(spec["run"]["samples_per_strain"]),
        "dt_factor": float(crosscheck["yade_dt_factor"]),
        "max_overlap": float(spec["numerics"]["max_overlap_bound"]),
        "timeout_s": float(crosscheck["yade_timeout_s"]),
        "radius_scale": s,
        "coulomb_tolerance": float(crosscheck["coulomb_tolerance"]),
    }


# ---- contact statistics (both engines) ---------------------------------------------------
LMP_INPUTS = Path(__file__).resolve().parents[2] / "lammps_inputs"
CONTACT_SNIPPET = LMP_INPUTS / "crosscheck_contacts.in"
#: the include line of periodic_shear.in after which the contact block is spliced
FORCEFIELD_INCLUDE = "include         ${forcefield}\n"
#: per-pair file the contact block writes (beside the template's pair list)
CONTACT_FILE = "pairs.txt.contacts"


def contact_template(out_path: str | Path, template: str | Path | None = None) -> Path:
    """periodic_shear.in with lammps_inputs/crosscheck_contacts.in spliced in after the force field.

    The block only re-issues the same pair style (granular coefficients last, so that
    ``compute pair/local p4`` sees the tangential force) and adds a per-pair dump.
    """
    from stf import periodic

    text = Path(template or periodic.TEMPLATE).read_text()
    if text.count(FORCEFIELD_INCLUDE) != 1:
        raise ValueError(
            f"{template or periodic.TEMPLATE}: expected one '{FORCEFIELD_INCLUDE.strip()}'"
        )
    out_path = Path(out_path)
    out_path.write_text(
        text.replace(FORCEFIELD_INCLUDE, FORCEFIELD_INCLUDE + CONTACT_SNIPPET.read_text())
    )
    return out_path


def frictional_mask(fn: np.ndarray, ft: np.ndarray, mu: float, tol: float) -> np.ndarray:
    """Contacts at the Coulomb limit: |F_t| >= (1 - tol) mu |F_n| (none when mu = 0).

    F_n is the contact (spring) normal force the Coulomb criterion of the engine uses, F_t
    the tangential contact force; both engines cap |F_t| at mu |F_n| exactly while sliding.
    """
    if mu <= 0:
        return np.zeros(np.shape(fn), dtype=bool)
    return np.asarray(ft) >= (1.0 - tol) * mu * np.abs(np.asarray(fn))


def lammps_contact_frame(
    rows: np.ndarray, radius_large: float, kn: float, mu: float, tol: float, n_particles: int
) -> tuple[float, float]:
    """(contact number, frictional fraction) of one frame of the contact dump.

    Rows are (centre distance, |F_t|, type_i, type_j) of every pair in force range; a contact
    is a pair with surface gap h < 0, its normal contact force the Hooke force k_n (-h)
    (matched contacts are undamped). Z = 2 N_contact / N.
    """
    if rows.size == 0:
        return 0.0, 0.0
    rad = np.where(rows[:, 2:4] > 1.5, radius_large, 1.0)
    h = rows[:, 0] - rad.sum(axis=1)
    touch = h < 0.0
    n_touch = int(np.count_nonzero(touch))
    if n_touch == 0:
        return 0.0, 0.0
    fric = frictional_mask(kn * (-h[touch]), rows[touch, 1], mu, tol)
    return 2.0 * n_touch / n_particles, float(np.count_nonzero(fric)) / n_touch


def window_mean_err(values: np.ndarray) -> tuple[float, float]:
    """Mean and blocking standard error of a steady-window series."""
    from stf import analysis

    values = np.asarray(values, dtype=float)
    if values.size < 2:
        return float(values.mean()) if values.size else math.nan, 0.0
    return float(values.mean()), float(analysis.block_standard_error(values)[0])


def add_lammps_contacts(out_dir: str | Path, spec: dict, tolerance: float) -> dict:
    """Contact number and frictional fraction of a matched run, from its contact dump.

    Adds ``contact_number``/``frictional_fraction`` series to ``series.csv`` and their steady
    window means and errors (the stress's window) to ``summary.json``; returns the row.
    """
    import json

    import pandas as pd

    from stf import periodic

    out_dir = Path(out_dir)
    with open(out_dir / "summary.json") as fh:
        summary = json.load(fh)
    nm = periodic.numerics_for(spec)
    ff = periodic.forcefield_variables(spec, nm)
    mu = float(spec["interactions"]["friction_coefficient"])
    frames = {
        step: lammps_contact_frame(
            rows, float(ff["ff_rlarge"]), float(ff["ff_kn"]), mu, tolerance, summary["n_particles"]
        )
        for step, rows in periodic.read_dump_local_frames(out_dir / CONTACT_FILE)
    }
    series = pd.read_csv(out_dir / "series.csv")
    missing = [int(s) for s in series["step"] if int(s) not in frames]
    if missing:
        raise ValueError(f"contact dump lacks steps {missing[:3]} of the stress series")
    series["contact_number"] = [frames[int(s)][0] for s in series["step"]]
    series["frictional_fraction"] = [frames[int(s)][1] for s in series["step"]]
    steady = series["strain"].to_numpy() >= summary["strain_start"] - 1e-12
    z, dz = window_mean_err(series["contact_number"].to_numpy()[steady])
    f, df = window_mean_err(series["frictional_fraction"].to_numpy()[steady])
    summary |= {
        "contact_number": z,
        "contact_number_err": dz,
        "frictional_fraction": f,
        "frictional_fraction_err": df,
        "coulomb_tolerance": tolerance,
    }
    series.to_csv(out_dir / "series.csv", index=False, float_format="%.10g")
    with open(out_dir / "summary.json", "w") as fh:
        json.dump(summary, fh, indent=2, sort_keys=True)
        fh.write("\n")
    (out_dir / CONTACT_FILE).unlink()  # read: a scratch file of the run
    return summary


def run_matched_lammps(
    spec: dict,
    packing_data: str | Path,
    out_dir: str | Path,
    plugin: str | Path,
    tolerance: float,
    **kwargs,
) -> dict:
    """A matched LAMMPS run (stf.periodic.run_periodic_shear with the contact block) and its
    contact statistics (:func:`add_lammps_contacts`, inside the run's scratch folder, so an
    interrupted run leaves no half-updated output); returns the row."""
    import tempfile

    from stf import periodic

    with tempfile.TemporaryDirectory() as tmp:
        template = contact_template(Path(tmp) / "crosscheck_shear.in")
        return periodic.run_periodic_shear(
            spec,
            packing_data,
            out_dir,
            plugin,
            template=template,
            postprocess=lambda folder: add_lammps_contacts(folder, spec, tolerance),
            **kwargs,
        )


# ---- running YADE ------------------------------------------------------------------------
class YadeError(RuntimeError):
    """A YADE run failed; the message is one line that says why."""


YADE_SCRIPT = Path(__file__).resolve().parents[1] / "yade" / "shear_periodic.py"
YADE_PAIR_SCRIPT = Path(__file__).resolve().parents[1] / "yade" / "pair_squeeze.py"


def yade_executable() -> str:
    """Debian's ``yade`` launcher (system Python); raises FileNotFoundError if absent."""
    import shutil

    exe = shutil.which("yade")
    if exe is None:
        raise FileNotFoundError(
            "'yade' not found on PATH; install Debian's package: apt-get install -y yade"
        )
    return exe


def run_yade(
    script: str | Path,
    args: list[str],
    log_file: str | Path,
    *,
    threads: int = 1,
    timeout_s: float = 3600.0,
) -> float:
    """Run ``yade -j threads -n -x script args`` headless; return the wall time in s.

    The console output goes to ``log_file``; a failure raises :class:`YadeError` with the
    script's one-line ``error:`` message (or the last line of output).
    """
    import os
    import subprocess
    import time

    cmd = [yade_executable(), "-j", str(int(threads)), "-n", "-x", str(script), *map(str, args)]
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = str(int(threads))
    log_file = Path(log_file)
    log_file.parent.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(
            cmd,
            capture_output=True,
            text=True,
            timeout=timeout_s,
            env=env,
            check=False,
            stdin=subprocess.DEVNULL,
        )
    except subprocess.TimeoutExpired as exc:
        out = (exc.stdout or b"") if isinstance(exc.stdout, bytes) else (exc.stdout or "")
        log_file.write_text(f"$ {' '.join(cmd)}\n{out}\n# killed after {timeout_s} s\n")
        raise YadeError(f"YADE timed out after {timeout_s:.0f} s (log: {log_file})") from exc
    wall = time.perf_counter() - t0
    text = f"$ {' '.join(cmd)}\n# exit code {proc.returncode}\n{proc.stdout}\n{proc.stderr}"
    log_file.write_text(text)
    if proc.returncode != 0:
        lines = [ln for ln in (proc.stderr + proc.stdout).splitlines() if "error:" in ln]
        tail = [ln for ln in (proc.stderr + proc.stdout).splitlines() if ln.strip()]
        reason = lines[-1] if lines else (tail[-1] if tail else f"exit code {proc.returncode}")
        raise YadeError(f"{reason.strip()} (exit code {proc.returncode}; log: {log_file})")
    return wall


def yade_row(
    spec: dict,
    series_csv: str | Path,
    summary_json: str | Path,
    phi: float,
) -> tuple[dict, object]:
    """Result row (stf.periodic.ROW_COLUMNS, engine 'yade') and the series as a DataFrame.

    The pair stress is the sum of YADE's five stress tensors (xy); the total stress adds
    the same solvent and one-body terms as the LAMMPS rows
    (:func:`stf.units.suspension_reduced_stress`), and the steady window, mean and error
    come from :func:`stf.analysis.steady_state` with the run's transient settings.
    """
    import json

    import pandas as pd

    from stf import analysis, periodic, units

    inter, run = spec["interactions"], spec["run"]
    nm = periodic.numerics_for(spec)
    u = periodic.reduced_units(spec)
    raw = pd.read_csv(series_csv)
    with open(summary_json) as fh:
        summary = json.load(fh)
    gd = nm.reduced_rate
    pair = raw["stress_xy"].to_numpy()
    total = np.array([units.suspension_reduced_stress(s, gd, phi) for s in pair])
    strain = raw["strain"].to_numpy()
    stats = analysis.steady_state(
        strain, total, min_start=run["transient_strain"], min_window=run["min_steady_strain"]
    )
    sl = slice(stats.start_index, None)
    z, dz = window_mean_err(raw["contact_number"].to_numpy()[sl])
    f, df = window_mean_err(raw["frictional_fraction"].to_numpy()[sl])
    n = int(summary["n_particles"])
    # the summed tensors are the Cauchy stress (tension positive; xy > 0 in positive shear),
    # i.e. minus LAMMPS's pressure tensor: particle pressure = -trace / 3
    pxx, pyy, pzz = (raw[c].to_numpy()[sl].mean() for c in ("stress_xx", "stress_yy", "stress_zz"))
    row = periodic.flow_row(
        spec, stats, u, nm, engine="yade", geometry="periodic", phi=phi, n_particles=n
    )
    row |= {
        "max_overlap": float(max(raw["max_overlap"].max(), 0.0)),
        "contact_number": z,
        "contact_number_err": dz,
        "frictional_fraction": f,
        "frictional_fraction_err": df,
        "sliding_fraction": float(raw["sliding_fraction"].to_numpy()[sl].mean()),
        "particle_pressure_pa": u.stress_to_pa(-(pxx + pyy + pzz) / 3.0),
        "pair_relative_viscosity": u.relative_viscosity_reduced(float(pair[sl].mean()), gd),
        "pair_relative_viscosity_err": u.relative_viscosity_reduced(stats.stderr, gd),
        "stationary": bool(stats.stationary),
        "timestep": float(summary["timestep"]),
        "n_steps": int(summary["steps"]),
        "tau_int_samples": stats.tau_int,
        "wall_time_s": float(summary["wall_time_s"]),
        "atom_steps_per_s": float(summary["atom_steps_per_s"]),
        "contact_model": "yade_linear_roughness",
        "lubrication": True,
        "tangential_lubrication": bool(inter["tangential_lubrication"]),
        "repulsion": bool(inter["repulsion"]),
        "drag": False,
    }
    return row, raw


# ---- the agreement table and figure ---------------------------------------------------------
TABLE_COLUMNS = [
    "state",
    "shear_rate_1_per_s",
    "reduced_shear_rate",
    "eta_r_lammps_matched",
    "eta_r_lammps_matched_err",
    "eta_r_yade",
    "eta_r_yade_err",
    "ratio_yade_over_lammps",
    "ratio_err",
    "pair_eta_r_lammps_matched",
    "pair_eta_r_lammps_matched_err",
    "pair_eta_r_yade",
    "pair_eta_r_yade_err",
    "pair_ratio",
    "pair_ratio_err",
    "relative_difference",
    "combined_error_sigmas",
    "agree",
    "contact_number_lammps",
    "contact_number_lammps_err",
    "contact_number_yade",
    "contact_number_yade_err",
    "frictional_fraction_lammps",
    "frictional_fraction_lammps_err",
    "frictional_fraction_yade",
    "frictional_fraction_yade_err",
    "frictional_network",
    "eta_r_lammps_production",
    "eta_r_lammps_production_err",
    "production_state",
    "production_over_matched",
    "n_particles",
    "phi",
    "strain_end",
    # same strain window in both engines, [transient_strain, strain] (no transient detection)
    "pair_eta_r_lammps_fixed",
    "pair_eta_r_lammps_fixed_err",
    "pair_eta_r_yade_fixed",
    "pair_eta_r_yade_fixed_err",
    "fixed_relative_difference",
    "fixed_combined_error_sigmas",
    "fixed_agree",
    # only the strain windows in which both engines form a frictional network (NETWORK_COLUMNS)
    "network_strain",
    "pair_eta_r_lammps_network",
    "pair_eta_r_lammps_network_err",
    "pair_eta_r_yade_network",
    "pair_eta_r_yade_network_err",
    "contact_number_lammps_network",
    "contact_number_yade_network",
    "frictional_fraction_lammps_network",
    "frictional_fraction_yade_network",
    "network_relative_difference",
    "network_combined_error_sigmas",
    "network_agree",
]


def _pair_err(row: dict) -> float:
    """Standard error of the pair part of eta_r (= that of the total: the rest is exact)."""
    return float(row["relative_viscosity_err"])


def agreement(
    a: float, da: float, b: float, db: float, tolerance: float, sigmas: float = 2.0
) -> tuple[float, float, bool]:
    """(relative difference |b - a| / a, difference in combined standard errors, agree?).

    Agreement: within ``tolerance`` relative or within ``sigmas`` combined standard errors.
    """
    diff = abs(b - a)
    rel = diff / abs(a) if a else math.inf
    comb = math.hypot(da, db)
    n_sig = diff / comb if comb > 0 else math.inf
    return rel, n_sig, bool(rel <= tolerance or n_sig <= sigmas)


def frictional_network(row: dict, network: dict) -> bool:
    """True if one engine's run formed a frictional contact network under load: contact number
    and frictional fraction at or above ``network`` (keys contact_number, frictional_fraction)."""
    return bool(
        float(row["contact_number"]) >= float(network["contact_number"])
        and float(row["frictional_fraction"]) >= float(network["frictional_fraction"])
    )


def engine_series(path: str | Path, engine: str, reduced_rate: float):
    """strain, pair eta_r, contact number, frictional fraction of one run's series.csv."""
    import pandas as pd

    from stf import units

    raw = pd.read_csv(path)
    sigma = raw["pair_shear_stress_reduced" if engine == "lammps" else "stress_xy"]
    return pd.DataFrame(
        {
            "strain": raw["strain"],
            "pair_eta_r": sigma / (units.ETA_F_REDUCED * reduced_rate),
            "contact_number": raw["contact_number"],
            "frictional_fraction": raw["frictional_fraction"],
        }
    )


def _window(series, mask: np.ndarray) -> tuple[float, float, float, float]:
    """(pair eta_r, its blocking error, Z, frictional fraction) over the selected samples."""
    eta, err = window_mean_err(series["pair_eta_r"].to_numpy()[mask])
    z = float(series["contact_number"].to_numpy()[mask].mean())
    return eta, err, z, float(series["frictional_fraction"].to_numpy()[mask].mean())


def window_comparison(
    lammps, yade, start: float, end: float, width: float, network: dict, tolerance: float
) -> dict:
    """Both engines on the same strain windows (the runs start from the same packing and flow).

    ``fixed``: all of [start, end). ``network``: only the bins of ``width`` strain in which
    both engines' mean contact number and frictional fraction reach ``network`` (a conditional
    comparison: the stress while a frictional network carries the load in both); the bins
    start at whole multiples of ``width``.
    """
    out: dict = {}
    masks = {}
    for name, ser in (("lammps", lammps), ("yade", yade)):
        st = ser["strain"].to_numpy()
        masks[name] = (st >= start) & (st < end)
    fl, fy = _window(lammps, masks["lammps"]), _window(yade, masks["yade"])
    rel, nsig, ok = agreement(fl[0], fl[1], fy[0], fy[1], tolerance)
    out |= {
        "pair_eta_r_lammps_fixed": fl[0],
        "pair_eta_r_lammps_fixed_err": fl[1],
        "pair_eta_r_yade_fixed": fy[0],
        "pair_eta_r_yade_fixed_err": fy[1],
        "fixed_relative_difference": rel,
        "fixed_combined_error_sigmas": nsig,
        "fixed_agree": ok,
    }
    # bins at whole multiples of ``width`` inside [start, end)
    edges = np.arange(math.ceil(start / width - 1e-9) * width, end - 0.5 * width, width)
    sel = {"lammps": np.zeros(len(lammps), bool), "yade": np.zeros(len(yade), bool)}
    n_bins = 0
    for lo in edges:
        binned = {}
        for name, ser in (("lammps", lammps), ("yade", yade)):
            st = ser["strain"].to_numpy()
            binned[name] = (st >= lo) & (st < lo + width)
        if all(binned[k].any() for k in binned) and all(
            frictional_network(
                {
                    "contact_number": ser["contact_number"].to_numpy()[binned[k]].mean(),
                    "frictional_fraction": ser["frictional_fraction"].to_numpy()[binned[k]].mean(),
                },
                network,
            )
            for k, ser in (("lammps", lammps), ("yade", yade))
        ):
            n_bins += 1
            for k in sel:
                sel[k] |= binned[k]
    out["network_strain"] = n_bins * width
    if n_bins:
        nl, ny = _window(lammps, sel["lammps"]), _window(yade, sel["yade"])
        rel, nsig, ok = agreement(nl[0], nl[1], ny[0], ny[1], tolerance)
    else:
        nl = ny = (math.nan,) * 4
        rel, nsig, ok = math.nan, math.nan, False
    out |= {
        "pair_eta_r_lammps_network": nl[0],
        "pair_eta_r_lammps_network_err": nl[1],
        "pair_eta_r_yade_network": ny[0],
        "pair_eta_r_yade_network_err": ny[1],
        "contact_number_lammps_network": nl[2],
        "contact_number_yade_network": ny[2],
        "frictional_fraction_lammps_network": nl[3],
        "frictional_fraction_yade_network": ny[3],
        "network_relative_difference": rel,
        "network_combined_error_sigmas": nsig,
        "network_agree": ok,
    }
    return out


def build_table(
    lammps_rows: list[dict],
    yade_rows: list[dict],
    production_rows: list[dict],
    production_of: dict[str, str],
    tolerance: float,
    network: dict,
    windows: dict | None = None,
):
    """The cross-check table: one line per (matched state, shear rate).

    ``production_of`` maps a matched state to the production state it is compared with
    (LAMMPS, same packing, rate and run length, production force field).
    Agreement is judged on the pair part of eta_r (contacts + lubrication + repulsion), which
    excludes the solvent and one-body terms both engines share exactly. ``frictional_network``
    is true when both engines reach the ``network`` thresholds (:func:`frictional_network`).
    ``windows`` maps (state, rate) to (LAMMPS series, YADE series, start, end) of
    :func:`engine_series` for the same-window columns (:func:`window_comparison`; NaN without).
    """
    import pandas as pd

    from stf.analysis import ratio_error

    def key(r: dict) -> tuple[str, float]:
        return (r["state"], round(float(r["shear_rate_1_per_s"]), 9))

    def packed(r: dict) -> tuple[str, float, float]:
        return (*key(r), round(float(r["phi"]), 4))

    lam = {key(r): r for r in lammps_rows}
    prod = {packed(r): r for r in production_rows}
    out = []
    for y in sorted(yade_rows, key=key):
        k = key(y)
        if k not in lam:
            raise ValueError(f"no matched LAMMPS run for state {k[0]} at {k[1]} 1/s")
        m = lam[k]
        er_l, de_l = float(m["relative_viscosity"]), float(m["relative_viscosity_err"])
        er_y, de_y = float(y["relative_viscosity"]), float(y["relative_viscosity_err"])
        pr_l, pr_y = float(m["pair_relative_viscosity"]), float(y["pair_relative_viscosity"])
        dp_l, dp_y = _pair_err(m), _pair_err(y)
        rel, nsig, ok = agreement(pr_l, dp_l, pr_y, dp_y, tolerance)
        pstate = production_of.get(k[0], "")
        p = prod.get((pstate, k[1], round(float(y["phi"]), 4)))
        er_p = float(p["relative_viscosity"]) if p else math.nan
        de_p = float(p["relative_viscosity_err"]) if p else math.nan
        out.append(
            {
                "state": k[0],
                "shear_rate_1_per_s": float(y["shear_rate_1_per_s"]),
                "reduced_shear_rate": float(y["reduced_shear_rate"]),
                "eta_r_lammps_matched": er_l,
                "eta_r_lammps_matched_err": de_l,
                "eta_r_yade": er_y,
                "eta_r_yade_err": de_y,
                "ratio_yade_over_lammps": er_y / er_l,
                "ratio_err": ratio_error(er_y, de_y, er_l, de_l),
                "pair_eta_r_lammps_matched": pr_l,
                "pair_eta_r_lammps_matched_err": dp_l,
                "pair_eta_r_yade": pr_y,
                "pair_eta_r_yade_err": dp_y,
                "pair_ratio": pr_y / pr_l,
                "pair_ratio_err": ratio_error(pr_y, dp_y, pr_l, dp_l),
                "relative_difference": rel,
                "combined_error_sigmas": nsig,
                "agree": ok,
                "contact_number_lammps": float(m["contact_number"]),
                "contact_number_lammps_err": float(m["contact_number_err"]),
                "contact_number_yade": float(y["contact_number"]),
                "contact_number_yade_err": float(y["contact_number_err"]),
                "frictional_fraction_lammps": float(m["frictional_fraction"]),
                "frictional_fraction_lammps_err": float(m["frictional_fraction_err"]),
                "frictional_fraction_yade": float(y["frictional_fraction"]),
                "frictional_fraction_yade_err": float(y["frictional_fraction_err"]),
                "frictional_network": frictional_network(m, network)
                and frictional_network(y, network),
                "eta_r_lammps_production": er_p,
                "eta_r_lammps_production_err": de_p,
                "production_state": pstate,
                "production_over_matched": er_p / er_l if p else math.nan,
                "n_particles": int(y["n_particles"]),
                "phi": float(y["phi"]),
                "strain_end": float(y["strain_end"]),
            }
        )
        if windows and k in windows:
            ls, ys, start, end = windows[k]
            out[-1] |= window_comparison(
                ls, ys, start, end, float(network["window_strain"]), network, tolerance
            )
    return pd.DataFrame(out, columns=TABLE_COLUMNS)


TIMING_COLUMNS = [
    "state",
    "shear_rate_1_per_s",
    "n_particles",
    "lammps_atom_steps_per_s",
    "yade_atom_steps_per_s",
    "yade_slowdown",
    "lammps_wall_time_s",
    "yade_wall_time_s",
]


def timing_table(lammps: list[dict], yade: list[dict]):
    """Atom-steps per second and wall times of the matched LAMMPS and the YADE run of each
    state and rate.

    Kept apart from the cross-check table (it goes to ``benchmarks/``), so that the same
    config gives the same ``crosscheck.csv``.
    """
    import pandas as pd

    by_key = {(r["state"], float(r["shear_rate_1_per_s"])): r for r in lammps}
    out = []
    for y in yade:
        m = by_key[(y["state"], float(y["shear_rate_1_per_s"]))]
        out.append(
            {
                "state": y["state"],
                "shear_rate_1_per_s": float(y["shear_rate_1_per_s"]),
                "n_particles": int(y["n_particles"]),
                "lammps_atom_steps_per_s": float(m["atom_steps_per_s"]),
                "yade_atom_steps_per_s": float(y["atom_steps_per_s"]),
                "yade_slowdown": float(m["atom_steps_per_s"]) / float(y["atom_steps_per_s"]),
                "lammps_wall_time_s": float(m["wall_time_s"]),
                "yade_wall_time_s": float(y["wall_time_s"]),
            }
        )
    return pd.DataFrame(out, columns=TIMING_COLUMNS)


def parity_figure(table, png: str | Path, svg: str | Path, tolerance: float) -> None:
    """Parity plot eta_r(YADE) vs eta_r(LAMMPS matched), pair part, with error bars.

    States where both engines form a frictional contact network (``frictional_network``) are
    ringed; stars: the same runs restricted to the strain windows in which both engines form
    one (``*_network`` columns); every point is labelled with its rate and the LAMMPS contact
    number.

    Deterministic output: Agg backend, fixed ``svg.hashsalt``, no date metadata.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with matplotlib.rc_context({"svg.hashsalt": "stf-crosscheck", "font.size": 9}):
        fig, ax = plt.subplots(figsize=(4.2, 4.0))
        net = table[table["network_strain"].fillna(0) > 0]
        markers = ["o", "s", "^", "D", "v", "P"]
        for i, (state, grp) in enumerate(table.groupby("state", sort=True)):
            ax.errorbar(
                grp["pair_eta_r_lammps_matched"],
                grp["pair_eta_r_yade"],
                xerr=grp["pair_eta_r_lammps_matched_err"],
                yerr=grp["pair_eta_r_yade_err"],
                fmt=markers[i % len(markers)],
                ms=5,
                capsize=2,
                label=state.replace("_", " "),
            )
            for _, r in grp.iterrows():
                if bool(r["frictional_network"]):
                    ax.plot(
                        r["pair_eta_r_lammps_matched"],
                        r["pair_eta_r_yade"],
                        "o",
                        ms=13,
                        mfc="none",
                        mec="k",
                        mew=0.9,
                    )
                ax.annotate(
                    f"{r['shear_rate_1_per_s']:g} 1/s, Z {r['contact_number_lammps']:.1f}",
                    (r["pair_eta_r_lammps_matched"], r["pair_eta_r_yade"]),
                    textcoords="offset points",
                    xytext=(4, -9),
                    fontsize=7,
                )
        vals = np.concatenate(
            [
                table["pair_eta_r_lammps_matched"],
                table["pair_eta_r_yade"],
                net["pair_eta_r_lammps_network"],
                net["pair_eta_r_yade_network"],
            ]
        )
        vals = vals[np.isfinite(vals) & (vals > 0)]
        lo, hi = (vals.min() / 1.6, vals.max() * 1.6) if vals.size else (1.0, 10.0)
        x = np.geomspace(lo, hi, 50)
        if len(net):
            ax.errorbar(
                net["pair_eta_r_lammps_network"],
                net["pair_eta_r_yade_network"],
                xerr=net["pair_eta_r_lammps_network_err"],
                yerr=net["pair_eta_r_yade_network_err"],
                fmt="*",
                ms=9,
                color="k",
                capsize=2,
                label="windows with a frictional network in both",
            )
        if table["frictional_network"].astype(bool).any():
            ax.plot([], [], "o", ms=9, mfc="none", mec="k", label="frictional network (both)")
        ax.plot(x, x, "k-", lw=0.8, label="parity")
        ax.fill_between(
            x, x * (1 - tolerance), x * (1 + tolerance), color="0.85", label=f"±{tolerance:.0%}"
        )
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(lo, hi)
        ax.set_ylim(lo, hi)
        ax.set_xlabel(r"LAMMPS (matched laws): pair part of $\eta_r$")
        ax.set_ylabel(r"YADE: pair part of $\eta_r$")
        ax.set_title("YADE cross-check, periodic simple shear", fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
        fig.tight_layout()
        fig.savefig(png, dpi=150, metadata={"Software": None})
        fig.savefig(svg, metadata={"Date": None, "Creator": None})
        plt.close(fig)
