"""A small bidisperse packing made by LAMMPS (lammps_inputs/packing.in) for the tests."""

from __future__ import annotations

from pathlib import Path

from stf.geometry.packing import make_packing

ROOT = Path(__file__).resolve().parents[1]
TEMPLATE = ROOT / "lammps_inputs" / "packing.in"


def small_packing(
    folder: Path,
    n_particles: int,
    seed: int,
    *,
    target_fraction: float = 0.57,
    radius_ratio: float = 1.4,
    volume_ratio: float = 1.0,
    **options: int,
) -> tuple[Path, dict[str, object]]:
    """(data file, summary) of a packing in ``folder`` (overlap bound 1 % of a);
    ``options`` go to :func:`stf.geometry.packing.make_packing` (e.g. ``compress_steps``)."""
    data = Path(folder) / "packing.data"
    summary = make_packing(
        TEMPLATE,
        data,
        Path(folder) / "packing.log",
        n_particles=n_particles,
        radius_ratio=radius_ratio,
        volume_ratio=volume_ratio,
        target_fraction=target_fraction,
        seed=seed,
        overlap_bound=0.01,
        **options,
    )
    return data, summary
