"""The planar Couette cell: rough amorphous walls cut from a periodic packing of the suspension.

A periodic packing (same bidisperse spheres, same phi) is stacked along y with its own periodic
images (seamless: the packing is periodic) until it is tall enough; the spheres whose centres lie
in the bottom slab [0, t_w) become the bottom wall, those in the top slab the top wall, and the
spheres in between are the sample (:func:`cut_walls`). Both walls are frozen rigid bodies in the
run: the bottom at rest, the top moving in x at U = gd H (lammps_inputs/couette.in). x (flow) and
z (vorticity) stay periodic.

Definitions (lengths in units of the small radius a):

* inner surface of a wall: the height map h(x, z) of the lowest point of a small sphere
  (radius a) lowered vertically onto the bottom wall (raised onto the top wall) at each point of
  the (x, z) plane, sampled on a grid of spacing :data:`SURFACE_GRID_A`; the wall's surface
  height y_wall is the mean of that map (:func:`inner_surface`);
* gap H = y_top - y_bottom between the two mean inner surfaces;
* wall thickness t_w: the thickness of the centre slab each wall is cut from; its solid extends
  from below the slab to about one radius above it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from stf.io.lammps import SphereData

#: spacing of the (x, z) grid on which the inner-surface height maps are sampled, in a
SURFACE_GRID_A = 0.2
#: radius of the probe sphere that defines a wall's inner surface (the small radius), in a
PROBE_RADIUS_A = 1.0
#: role of a sphere in the cell
FLUID, BOTTOM, TOP = 0, 1, 2
#: adjustments of the centre-slab spacing that bring H to the requested gap
GAP_ITERATIONS = 4


@dataclass(frozen=True)
class CouetteCell:
    """A cut cell: spheres ordered fluid, bottom wall, top wall (``role``), box and surfaces.

    ``box``: (xlo, xhi, ylo, yhi, zlo, zhi), periodic in x and z; ``y_bottom``/``y_top``: the
    mean inner-surface heights, ``gap`` = y_top - y_bottom (all in a).
    """

    positions: np.ndarray
    radii: np.ndarray
    types: np.ndarray
    role: np.ndarray
    box: tuple[float, float, float, float, float, float]
    y_bottom: float
    y_top: float
    wall_thickness: float

    @property
    def gap(self) -> float:
        return self.y_top - self.y_bottom

    @property
    def area(self) -> float:
        """Wall area L_x L_z."""
        return (self.box[1] - self.box[0]) * (self.box[5] - self.box[4])

    def count(self, role: int) -> int:
        return int(np.count_nonzero(self.role == role))

    @property
    def gap_solid_fraction(self) -> float:
        """Volume of the fluid spheres over the gap volume A H."""
        r = self.radii[self.role == FLUID]
        return float(4.0 / 3.0 * math.pi * np.sum(r**3) / (self.area * self.gap))


def inner_surface(
    positions: np.ndarray, radii: np.ndarray, lengths_xz: tuple[float, float], facing_up: bool
) -> np.ndarray:
    """Probe height map of a wall's surface facing the gap, on the periodic (x, z) grid of
    :data:`SURFACE_GRID_A`: the lowest point of a probe sphere of radius :data:`PROBE_RADIUS_A`
    lowered vertically onto a bottom wall (``facing_up``),
    max_i [y_i + sqrt((r_i + p)^2 - rho_i^2)] - p over the spheres within rho_i < r_i + p of the
    vertical (rho_i: in-plane distance to sphere i), or the highest point of one raised onto a
    top wall. A random slab a few diameters thick leaves straight lines of sight through it; a
    sphere does not pass them, so the surface is the one a suspension sphere meets. Raises a
    ValueError if a grid point has no wall sphere within reach (a hole a sphere passes)."""
    lx, lz = lengths_xz
    nx, nz = max(1, round(lx / SURFACE_GRID_A)), max(1, round(lz / SURFACE_GRID_A))
    gx = (np.arange(nx) + 0.5) * lx / nx
    gz = (np.arange(nz) + 0.5) * lz / nz
    sign = 1.0 if facing_up else -1.0
    probe = PROBE_RADIUS_A
    height = np.full((nx, nz), -np.inf)
    for (x, y, z), r in zip(positions, radii, strict=True):
        dx = gx - x
        dx -= lx * np.round(dx / lx)
        dz = gz - z
        dz -= lz * np.round(dz / lz)
        rho2 = dx[:, None] ** 2 + dz[None, :] ** 2
        reach2 = (r + probe) ** 2
        cap = np.where(rho2 < reach2, sign * y + np.sqrt(np.maximum(reach2 - rho2, 0.0)), -np.inf)
        np.maximum(height, cap, out=height)
    if not np.all(np.isfinite(height)):
        raise ValueError("the wall has a hole: a probe sphere passes it at some (x, z)")
    return sign * (height - probe)


def stacked(packing: SphereData, height: float, lateral_replicas: int) -> SphereData:
    """The periodic packing wrapped into its box and tiled with its periodic images: ``lateral_
    replicas`` copies in x and z, as many in y as reach ``height`` (box origin at 0)."""
    lengths = packing.box_lengths
    base = np.mod(packing.positions - packing.box_lo, lengths)
    n_y = max(1, math.ceil(height / lengths[1]))
    shifts = np.array(
        [
            (i * lengths[0], j * lengths[1], k * lengths[2])
            for i in range(lateral_replicas)
            for j in range(n_y)
            for k in range(lateral_replicas)
        ]
    )
    n = len(base)
    positions = (base[None, :, :] + shifts[:, None, :]).reshape(-1, 3)
    reps = len(shifts)
    hi = lengths * np.array([lateral_replicas, n_y, lateral_replicas])
    return SphereData(
        ids=np.arange(1, reps * n + 1),
        types=np.tile(packing.types, reps),
        radii=np.tile(packing.radii, reps),
        positions=positions,
        box_lo=np.zeros(3),
        box_hi=hi,
    )


def _cut(tiles: SphereData, wall: float, spacing: float) -> CouetteCell:
    """Walls of centre-slab thickness ``wall`` at the bottom and top of a fluid slab ``spacing``
    thick (centre slabs [0, wall), [wall, wall + spacing), [wall + spacing, 2 wall + spacing))."""
    y = tiles.positions[:, 1]
    role = np.full(y.size, -1)
    role[y < wall] = BOTTOM
    role[(y >= wall) & (y < wall + spacing)] = FLUID
    role[(y >= wall + spacing) & (y < 2.0 * wall + spacing)] = TOP
    order = np.concatenate([np.flatnonzero(role == r) for r in (FLUID, BOTTOM, TOP)])
    positions, radii = tiles.positions[order], tiles.radii[order]
    lx, lz = float(tiles.box_hi[0]), float(tiles.box_hi[2])
    roles = role[order]
    bottom = inner_surface(positions[roles == BOTTOM], radii[roles == BOTTOM], (lx, lz), True)
    top = inner_surface(positions[roles == TOP], radii[roles == TOP], (lx, lz), False)
    margin = float(radii.max()) + 1.0
    return CouetteCell(
        positions=positions,
        radii=radii,
        types=tiles.types[order],
        role=roles,
        box=(0.0, lx, -margin, 2.0 * wall + spacing + margin, 0.0, lz),
        y_bottom=float(bottom.mean()),
        y_top=float(top.mean()),
        wall_thickness=wall,
    )


def cut_walls(
    packing: SphereData, gap: float, wall_thickness: float, lateral_replicas: int = 1
) -> CouetteCell:
    """The Couette cell with gap H ~ ``gap`` between rough walls cut from ``packing``.

    ``gap``, ``wall_thickness`` in a. The centre-slab spacing starts at ``gap`` and is corrected
    by the measured H - ``gap`` (:data:`GAP_ITERATIONS` times), so H misses ``gap`` by the
    granularity of the packing only (a fraction of a radius).
    """
    if gap <= 0 or wall_thickness <= 0 or lateral_replicas < 1:
        raise ValueError(
            f"gap {gap:g} a, wall thickness {wall_thickness:g} a must be > 0 and lateral "
            f"replicas {lateral_replicas} >= 1"
        )
    spacing = gap
    tiles = stacked(
        packing, 2.0 * wall_thickness + gap + 4.0 * float(packing.radii.max()), lateral_replicas
    )
    cell = _cut(tiles, wall_thickness, spacing)
    for _ in range(GAP_ITERATIONS):
        spacing += gap - cell.gap
        cell = _cut(tiles, wall_thickness, spacing)
    return cell


def max_wall_fluid_overlap(cell: CouetteCell) -> float:
    """Largest a_i + a_j - r_ij between a wall sphere and a fluid sphere (0 if none touch),
    periodic in x and z."""
    lo = np.array([cell.box[0], cell.box[2], cell.box[4]])
    lengths = np.array([cell.box[1], cell.box[3], cell.box[5]]) - lo
    lengths[1] += 10.0 * float(cell.radii.max())  # y is not periodic: no wrap across it
    wrapped = np.mod(cell.positions - lo, lengths)
    fluid = cell.role == FLUID
    tree = cKDTree(wrapped[fluid], boxsize=lengths)
    walls = np.flatnonzero(~fluid)
    worst = 0.0
    fluid_idx = np.flatnonzero(fluid)
    for i, near in zip(
        walls, tree.query_ball_point(wrapped[walls], 2.0 * cell.radii.max()), strict=True
    ):
        if not near:
            continue
        j = fluid_idx[near]
        d = wrapped[j] - wrapped[i]
        d -= lengths * np.round(d / lengths)
        overlap = cell.radii[i] + cell.radii[j] - np.linalg.norm(d, axis=1)
        worst = max(worst, float(overlap.max()))
    return worst


def interaction_range(
    radius_ratio: float, lubrication_max_gap: float, repulsion_cutoff: float
) -> float:
    """Centre distance (a) beyond which two spheres do not interact: the largest pair's contact
    distance 2 r_large plus the larger of its lubrication cut-off (``lubrication_max_gap`` x the
    pair's mean radius) and the repulsion's cut-off gap (both in a)."""
    return 2.0 * radius_ratio + max(lubrication_max_gap * radius_ratio, repulsion_cutoff)
