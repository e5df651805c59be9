"""The packing stage: species counts, a real LAMMPS packing, and its reproducibility."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from packing_helpers import small_packing

from stf.geometry.packing import (
    SphereData,
    max_overlap,
    plan_packing,
    read_sphere_data,
    species_counts,
)


def test_equal_volume_species_counts() -> None:
    n_small, n_large = species_counts(500, 1.4, 1.0)
    assert n_small + n_large == 500
    assert n_large * 1.4**3 / n_small == pytest.approx(1.0, rel=0.01)


def test_plan_box_gives_target_fraction() -> None:
    plan = plan_packing(300, 1.4, 1.0, 0.57)
    volume = 4 / 3 * math.pi * (plan.n_small + plan.n_large * 1.4**3)
    assert volume / plan.box_end**3 == pytest.approx(0.57, rel=1e-12)
    assert plan.box_start > plan.box_end


def test_max_overlap_uses_periodic_images() -> None:
    # Two unit spheres across the x boundary, centres 1.9 apart through it.
    data = SphereData(
        ids=np.array([1, 2]),
        types=np.array([1, 1]),
        radii=np.array([1.0, 1.0]),
        positions=np.array([[0.95, 5.0, 5.0], [9.05, 5.0, 5.0]]),
        box_lo=np.zeros(3),
        box_hi=np.full(3, 10.0),
    )
    assert max_overlap(data) == pytest.approx(0.1)


@pytest.fixture(scope="module")
def packings(tmp_path_factory: pytest.TempPathFactory) -> list[tuple[Path, dict]]:
    out = []
    for run in range(2):
        folder = tmp_path_factory.mktemp(f"packing{run}")
        data, summary = small_packing(folder, 200, 4242, compress_steps=10000)
        out.append((data, summary))
    return out


def test_packing_reaches_target_without_overlap(packings: list[tuple[Path, dict]]) -> None:
    data, summary = packings[0]
    spheres = read_sphere_data(data)
    phi = 4 / 3 * np.pi * np.sum(spheres.radii**3) / np.prod(spheres.box_lengths)
    assert abs(phi - 0.57) < 0.002
    assert max_overlap(spheres) < 0.01 * spheres.radii.min()
    assert summary["n_particles"] == 200
    assert summary["n_small"] + summary["n_large"] == 200
    assert set(np.unique(spheres.radii)) == {1.0, 1.4}


def test_same_seed_gives_same_data_file(packings: list[tuple[Path, dict]]) -> None:
    (first, _), (second, _) = packings
    assert first.read_bytes() == second.read_bytes()


def test_jammed_target_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="max overlap"):
        small_packing(tmp_path, 100, 1, target_fraction=0.70, compress_steps=2000)
    assert not (tmp_path / "jammed.data").exists()
    assert not (tmp_path / "jammed.data.tmp").exists()
