"""LAMMPS text files: dump frames, ``fix ave/time`` series and ``atom_style sphere`` data files.

Every reader and writer of LAMMPS files in the package (and its tests) goes through here.
Formats (LAMMPS manual): ``dump custom``/``dump local`` frames are ``ITEM: TIMESTEP``,
``ITEM: NUMBER OF ATOMS|ENTRIES``, ``ITEM: BOX BOUNDS`` (3 lines), ``ITEM: ATOMS|ENTRIES
<column names>`` and one row per atom/entry; the column names are those of the dump command
or of ``dump_modify colname``. ``fix ave/time`` files are comment lines (``#``) and one row
per output step. Data files: header counts and box, then ``Atoms # sphere`` rows
``id type diameter density x y z`` and optional ``Velocities`` rows ``id vx vy vz wx wy wz``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

#: dump columns that hold integers (ids, types, processor ranks; with dump_modify colname)
INTEGER_COLUMNS = frozenset({"id", "type", "mol", "proc", "id1", "id2", "type1", "type2"})
#: lines of a frame header before its rows: TIMESTEP, step, NUMBER OF, n, BOX BOUNDS + 3, ITEM
FRAME_HEADER_LINES = 9
#: the box lines of a data file, in axis order
AXES = ("xlo xhi", "ylo yhi", "zlo zhi")


# ---- dump custom / dump local -------------------------------------------------------------
def _frame_table(header: str, block: list[str]) -> pd.DataFrame:
    """The rows of one frame as a table named by its ``ITEM: ATOMS|ENTRIES`` line."""
    columns = header.split()[2:]
    data = np.array([line.split() for line in block], dtype=float).reshape(len(block), len(columns))
    table = pd.DataFrame(data, columns=columns)
    for name in INTEGER_COLUMNS.intersection(columns):
        table[name] = table[name].astype(np.int64)
    return table


def read_dump(path: str | os.PathLike[str]) -> list[tuple[int, pd.DataFrame]]:
    """(step, table) of every frame of a ``dump custom`` or ``dump local`` text file.

    Columns are named as in the file; ids and types are integers, everything else float.
    ``table.attrs["box"]`` holds the frame's four box-bound lines as written.
    """
    frames: list[tuple[int, pd.DataFrame]] = []
    lines = Path(path).read_text().splitlines()
    i = 0
    while i < len(lines):
        if not lines[i].startswith("ITEM: TIMESTEP"):
            i += 1
            continue
        step = int(lines[i + 1].split()[0])
        n = int(lines[i + 3])
        start = i + FRAME_HEADER_LINES
        table = _frame_table(lines[start - 1], lines[start : start + n])
        table.attrs["box"] = lines[i + 4 : i + 8]
        frames.append((step, table))
        i = start + n
    return frames


def read_dump_local_frames(path: str | os.PathLike[str]) -> list[tuple[int, np.ndarray]]:
    """(step, rows) of every frame of a ``dump local`` file, rows as a float array."""
    return [(step, table.to_numpy(dtype=float)) for step, table in read_dump(path)]


# ---- fix ave/time ------------------------------------------------------------------------
def read_ave_time(path: str | os.PathLike[str], names: list[str]) -> pd.DataFrame:
    """Rows of a ``fix ave/time`` file (comment lines skipped), columns named ``names``."""
    data = np.loadtxt(path, comments="#", ndmin=2)
    if data.size == 0:
        raise ValueError(f"no samples in {path}")
    if data.shape[1] != len(names):
        raise ValueError(f"{path}: {data.shape[1]} columns, expected {len(names)}")
    return pd.DataFrame(data, columns=names)


# ---- data files (atom_style sphere) -------------------------------------------------------
@dataclass(frozen=True)
class SphereData:
    """Atoms of a LAMMPS ``atom_style sphere`` data file in an orthogonal periodic box."""

    ids: np.ndarray
    types: np.ndarray
    radii: np.ndarray
    positions: np.ndarray
    box_lo: np.ndarray
    box_hi: np.ndarray

    @property
    def box_lengths(self) -> np.ndarray:
        return self.box_hi - self.box_lo


def read_sphere_data(path: str | Path) -> SphereData:
    """Read the Atoms section (``id type diameter density x y z ...``) of a data file."""
    lines = Path(path).read_text().splitlines()
    lo = np.zeros(3)
    hi = np.zeros(3)
    for line in lines[:40]:
        for axis, tag in enumerate(AXES):
            if line.strip().endswith(tag):
                lo[axis], hi[axis] = (float(v) for v in line.split()[:2])
    try:
        start = next(i for i, line in enumerate(lines) if line.startswith("Atoms"))
    except StopIteration as exc:
        raise ValueError(f"{path}: no Atoms section") from exc
    rows = []
    for line in lines[start + 2 :]:
        if not line.strip():
            break
        rows.append([float(v) for v in line.split()[:7]])
    table = np.asarray(rows)
    order = np.argsort(table[:, 0])
    table = table[order]
    return SphereData(
        ids=table[:, 0].astype(int),
        types=table[:, 1].astype(int),
        radii=0.5 * table[:, 2],
        positions=table[:, 4:7],
        box_lo=lo,
        box_hi=hi,
    )


def write_sphere_data(
    path: str | os.PathLike[str],
    positions: np.ndarray,
    radii: np.ndarray,
    types: np.ndarray,
    box: np.ndarray,
    *,
    title: str,
    n_types: int | None = None,
    density: float = 1.0,
    tilt: tuple[float, float, float] | None = None,
    velocities: np.ndarray | None = None,
    size_format: str = "%.17g",
    position_format: str = "%.17g",
) -> Path:
    """Write an ``atom_style sphere`` data file; ids 1..N in the order given.

    ``box``: (xlo, xhi, ylo, yhi, zlo, zhi); ``tilt``: (xy, xz, yz) of a triclinic box;
    ``velocities``: N x 6 rows (vx vy vz wx wy wz) of a Velocities section. ``size_format``
    formats the box, diameters and density, ``position_format`` positions and velocities.
    """
    n = len(positions)
    n_types = int(np.max(types)) if n_types is None else n_types
    s, p = size_format, position_format
    lines = [title, "", f"{n} atoms", f"{n_types} atom types", ""]
    lines += [f"{s % box[2 * k]} {s % box[2 * k + 1]} {axis}" for k, axis in enumerate(AXES)]
    if tilt is not None:
        lines.append(" ".join(s % t for t in tilt) + " xy xz yz")
    lines += ["", "Atoms # sphere", ""]
    for k in range(n):
        coords = " ".join(p % c for c in positions[k])
        lines.append(f"{k + 1} {types[k]} {s % (2.0 * radii[k])} {s % density} {coords}")
    if velocities is not None:
        lines += ["", "Velocities", ""]
        lines += [f"{k + 1} " + " ".join(p % c for c in velocities[k]) for k in range(n)]
    Path(path).write_text("\n".join(lines) + "\n")
    return Path(path)
