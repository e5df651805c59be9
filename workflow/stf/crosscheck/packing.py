"""Neutral packing files of the cross-check: the relaxed packing both engines start from
(CSV for YADE, a LAMMPS data file)."""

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
    """Convert :class:`stf.geometry.packing.SphereData` (LAMMPS data file) to a :class:`Packing`."""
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
