"""The planar Couette cell: the wall builder (no LAMMPS), the profile analysis against synthetic
profiles with known slip, bad input, and two tiny LAMMPS runs (a lone sphere far from both walls:
the wall stress is the solvent's and the one-body term's; a dense cell: the two walls' forces
balance)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from input_files import CONFIG_SCHEMA, COUETTE_INPUTS
from packing_helpers import small_packing

from stf import units
from stf.config import ConfigError, check_config
from stf.geometry import couette as cw
from stf.geometry import couette_plan
from stf.io.lammps import read_ave_time, read_sphere_data
from stf.run import couette_profile as prof
from stf.run.bounded import run_bounded
from stf.run.couette_analysis import AVE_TIME_COLUMNS, wall_series
from stf.run.couette_shear import build_cell, run_couette, template_variables, write_cell
from stf.run.couette_tables import GAP_SERIES_COLUMNS, RUN_COLUMNS, gap_series
from stf.run.lammps import Launch

SCHEMA = CONFIG_SCHEMA
TEMPLATE = COUETTE_INPUTS["template"]
FORCEFIELD = COUETTE_INPUTS["forcefield"]
RATIO = 1.4


@pytest.fixture(scope="module")
def packing(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 300-sphere periodic packing at phi 0.57 (LAMMPS, a few seconds)."""
    data, _ = small_packing(tmp_path_factory.mktemp("couette_packing"), 300, 7)
    return data


# ---- wall builder -----------------------------------------------------------------------------
def test_walls_are_cut_from_the_suspension_thick_and_without_overlaps(packing: Path) -> None:
    """Both walls are at least t_w thick, hold both species in the packing's volume ratio and
    its solid fraction, touch no suspension sphere beyond the packing's own overlaps, and the
    gap between their mean probe surfaces is the requested one to a fraction of a radius."""
    source = read_sphere_data(packing)
    gap, wall = 12.0, 5.0
    cell = cw.cut_walls(source, gap, wall)
    assert abs(cell.gap - gap) < 0.5
    for role in (cw.BOTTOM, cw.TOP):
        sel = cell.role == role
        y, r = cell.positions[sel, 1], cell.radii[sel]
        assert (y + r).max() - (y - r).min() >= wall
        assert sorted(set(np.round(r, 9))) == [1.0, RATIO]
        large = np.sum(r[r > 1.2] ** 3) / np.sum(r**3)
        assert abs(large - 0.5) < 0.15  # volume_ratio 1: half the solid volume is large spheres
        centres_slab = 4.0 / 3.0 * math.pi * np.sum(r**3) / (cell.area * wall)
        assert abs(centres_slab - 0.57) < 0.06
    assert cell.count(cw.FLUID) + cell.count(cw.BOTTOM) + cell.count(cw.TOP) == len(cell.radii)
    assert cw.max_wall_fluid_overlap(cell) <= 0.01
    # the probe surface lies above the bottom wall's centre slab, within one large radius of it
    assert wall < cell.y_bottom < wall + RATIO
    assert cell.y_top - cell.gap == pytest.approx(cell.y_bottom)


def test_probe_surface_of_a_square_layer_matches_its_integral() -> None:
    """A square layer of touching unit spheres (spacing 2, centres at y = 0): the mean probe
    height is the cell average of max over the four nearest spheres of
    sqrt(4 - rho^2) - 1 (probe radius 1), integrated here on a fine independent grid."""
    positions = np.array([[1.0, 0.0, 1.0]])
    height = cw.inner_surface(positions, np.array([1.0]), (2.0, 2.0), facing_up=True)
    fine = (np.arange(400) + 0.5) / 200.0  # 0..2
    dx = np.minimum(np.abs(fine - 1.0), 2.0 - np.abs(fine - 1.0))
    rho2 = dx[:, None] ** 2 + dx[None, :] ** 2
    expected = float(np.mean(np.sqrt(4.0 - rho2) - 1.0))
    assert height.mean() == pytest.approx(expected, abs=5e-3)
    # the lowest grid point (0.1, 0.1) lies next to the hollow between four spheres
    assert height.min() == pytest.approx(math.sqrt(4.0 - 2.0 * 0.9**2) - 1.0, rel=1e-12)


def test_a_wall_with_a_hole_is_refused() -> None:
    """One small sphere in a 6 a x 6 a cell leaves room for a probe: refused, one line."""
    with pytest.raises(ValueError, match="hole"):
        cw.inner_surface(np.array([[3.0, 0.0, 3.0]]), np.array([1.0]), (6.0, 6.0), True)


# ---- profiles ---------------------------------------------------------------------------------
def test_slab_volumes_add_up_to_the_sphere() -> None:
    """Slices of a sphere of radius 1.4 sum to 4/3 pi r^3; the upper half is half of it."""
    r = np.array([1.4])
    edges = np.linspace(-3.0, 3.0, 13)
    slices = [
        prof.slab_volume(np.zeros(1), r, lo, hi)[0]
        for lo, hi in zip(edges[:-1], edges[1:], strict=True)
    ]
    assert sum(slices) == pytest.approx(4.0 / 3.0 * math.pi * 1.4**3, rel=1e-12)
    assert prof.slab_volume(np.zeros(1), r, 0.0, 5.0)[0] == pytest.approx(
        2.0 / 3.0 * math.pi * 1.4**3
    )


@pytest.mark.parametrize(("b_bottom", "b_top"), [(0.7, 0.7), (0.4, 1.3), (-0.2, 0.5)])
def test_core_line_recovers_slip_lengths_and_core_rate(b_bottom: float, b_top: float) -> None:
    """A profile v = gd_core (y - y_b + b_bottom) in the core, with U = gd_core (H + b_bottom +
    b_top) and a distorted wall layer (outside the central half) that the fit must ignore."""
    y_b, gap, gd_core = 5.1, 20.0, 0.037
    wall_speed = gd_core * (gap + b_bottom + b_top)
    edges = prof.bin_edges(y_b, y_b + gap, 0.5, 4)
    y = 0.5 * (edges[:-1] + edges[1:])
    v = gd_core * (y - y_b + b_bottom)
    xi = (y - y_b) / gap
    v[xi < 0.2] = 0.3 * wall_speed  # a plug-like wall layer
    v[xi > 0.8] = 0.8 * wall_speed
    line = prof.core_line(y, v, y_b, y_b + gap, wall_speed, 0.5)
    assert line.core_rate == pytest.approx(gd_core, rel=1e-10)
    assert line.slip_bottom == pytest.approx(b_bottom, abs=1e-9)
    assert line.slip_top == pytest.approx(b_top, abs=1e-9)
    # the wall correction: eta_app / eta_core = gd_core / gd_nominal = 1 / (1 + 2 b / H)
    assert gd_core / (wall_speed / gap) == pytest.approx(1.0 / (1.0 + 2.0 * line.slip_length / gap))


def test_depletion_thickness_counts_the_bins_below_the_threshold() -> None:
    """phi 0.3 in the first two 0.5 a bins at the bottom wall and one at the top: 1.0 a and
    0.5 a; a profile dense up to the wall: 0."""
    edges = prof.bin_edges(0.0, 10.0, 0.5, 2)
    centres = 0.5 * (edges[:-1] + edges[1:])
    phi = np.full(centres.size, 0.57)
    phi[(centres > 0.0) & (centres < 1.0)] = 0.3
    phi[(centres > 9.5) & (centres < 10.0)] = 0.3
    assert prof.depletion_thickness(edges, phi, 0.0, 0.57, 0.9, True) == pytest.approx(1.0)
    assert prof.depletion_thickness(edges, phi, 10.0, 0.57, 0.9, False) == pytest.approx(0.5)
    flat = np.full(centres.size, 0.57)
    assert prof.depletion_thickness(edges, flat, 0.0, 0.57, 0.9, True) == 0.0


# ---- bad input --------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("section", "key"),
    [
        ({"gaps_diameters": [2.0, 10.0]}, "couette.gaps_diameters[0]"),
        ({"gaps_diameters": [10.0]}, "couette.gaps_diameters"),
        ({"wall_thickness_diameters": 1.5}, "couette.wall_thickness_diameters"),
    ],
)
def test_bad_couette_input_is_refused_in_one_line(section: dict, key: str) -> None:
    with pytest.raises(ConfigError) as err:
        check_config({"couette": section}, SCHEMA)
    lines = [line for line in str(err.value).splitlines()[1:] if line.strip()]
    assert len(lines) == 1 and lines[0].strip().startswith(key), str(err.value)


def test_walls_thinner_than_the_interaction_range_are_refused() -> None:
    """Lubrication cut-off 2 a_m: the largest pair reaches 2.8 + 2.8 = 5.6 a = 2.8 diameters."""
    with pytest.raises(ConfigError) as err:
        check_config(
            {
                "couette": {"wall_thickness_diameters": 2.5},
                "interactions": {"lubrication_max_gap_a": 2.0},
            },
            SCHEMA,
        )
    lines = [line.strip() for line in str(err.value).splitlines()[1:] if line.strip()]
    assert lines == [
        "couette.wall_thickness_diameters = 2.5 is invalid: must be >= the interaction range "
        "2.8 diameters (state 'frictional')"
    ]


# ---- LAMMPS runs ------------------------------------------------------------------------------
def _spec(gap_diameters: float, strain: float) -> dict:
    config = check_config(
        {
            "couette": {
                "gaps_diameters": [gap_diameters, 10.0],
                "strain": strain,
                "transient_strain": strain / 3.0,
                "min_steady_strain": strain / 3.0,
                "samples_per_strain": 200,
            }
        },
        SCHEMA,
    )
    return couette_plan.run_spec(config, gap_diameters, 10.0, 7)


def test_a_lone_sphere_far_from_the_walls_leaves_the_solvent_stress(
    packing: Path, plugin_so: Path, tmp_path: Path
) -> None:
    """One suspension sphere at mid-gap, beyond every cut-off from both walls, follows the
    imposed flow: the walls feel no pair force and the drag shares vanish, so the wall stress of
    every sample is the analytic solvent and one-body term eta_f (1 + 5/2 phi) gd."""
    cell = cw.cut_walls(read_sphere_data(packing), 10.0, 5.0)
    mid = 0.5 * (cell.y_bottom + cell.y_top)
    keep = cell.role != cw.FLUID
    lone = np.flatnonzero((cell.role == cw.FLUID) & (cell.radii == 1.0))[0]
    keep[lone] = True
    positions = cell.positions.copy()
    positions[lone, 1] = mid
    order = np.r_[lone, np.flatnonzero(keep & (cell.role != cw.FLUID))]
    alone = dataclasses.replace(
        cell,
        positions=positions[order],
        radii=cell.radii[order],
        types=cell.types[order],
        role=cell.role[order],
    )
    summary = write_cell(alone, tmp_path / "cell.data", tmp_path / "cell.json")
    spec = _spec(5.0, 0.15)
    variables, nm, _ = template_variables(
        spec, tmp_path / "cell.data", summary, tmp_path, FORCEFIELD
    )
    run_bounded(TEMPLATE, tmp_path / "run.log", variables, Launch(plugin_so), 0.05)
    raw = read_ave_time(tmp_path / "series.txt", AVE_TIME_COLUMNS)
    phi = 4.0 / 3.0 * math.pi / (alone.area * alone.gap)
    assert summary["gap_solid_fraction"] == pytest.approx(phi)
    series = wall_series(raw, alone.area, nm.reduced_rate, phi)
    solvent = units.ETA_F_REDUCED * nm.reduced_rate * (1.0 + 2.5 * phi)
    np.testing.assert_allclose(series["shear_stress_reduced"], solvent, rtol=1e-6)
    np.testing.assert_allclose(series["top_pair_stress_reduced"], 0.0, atol=1e-9 * solvent)
    np.testing.assert_allclose(series["bottom_pair_stress_reduced"], 0.0, atol=1e-9 * solvent)
    # the sphere moves with the imposed flow at mid-gap: U / 2
    frame = np.loadtxt(tmp_path / "final_particles.dump", skiprows=9)
    assert frame[0, 6] == pytest.approx(0.5 * variables["wall_speed"], rel=1e-3)


def test_the_two_walls_forces_balance_in_steady_shear(
    packing: Path, plugin_so: Path, tmp_path: Path
) -> None:
    """Dense cell, gap 4 d at 10 1/s: over the steady window the bottom wall's stress (pair
    force plus its share 1 - xi of the drag) equals the top wall's within their errors (the
    suspension's momentum balance F_top + F_bottom = sum F_drag), and both are positive."""
    spec = _spec(4.0, 0.3)
    cell_spec = {"gap_a": 8.0, "wall_thickness_a": 5.0, "lateral_replicas": 1}
    build_cell(packing, cell_spec, tmp_path / "cell.data", tmp_path / "cell.json")
    row = run_couette(
        spec,
        (tmp_path / "cell.data", tmp_path / "cell.json"),
        tmp_path / "run",
        Launch(plugin_so),
        template=TEMPLATE,
        forcefield=FORCEFIELD,
        log_file=tmp_path / "run.log",
    )
    top, bottom = row["top_pair_stress_pa"], row["bottom_pair_stress_pa"]
    err = math.hypot(row["top_pair_stress_err_pa"], row["bottom_pair_stress_err_pa"])
    assert top > 0 and bottom > 0
    assert abs(top - bottom) < 3.0 * err, (top, bottom, err)
    assert err < 0.2 * top
    assert row["relative_viscosity"] > 5.0
    for name in ("summary.json", "series.csv", "profiles.csv", "particles.dump"):
        assert (tmp_path / "run" / name).is_file()


def test_the_gap_series_averages_the_seeds_of_each_gap_and_rate() -> None:
    """Two seeds of one (gap, rate) and one of another: the seed mean, the combined error (the
    larger of the seed scatter and the propagated run errors) and n_seeds."""
    base = {c: 1.0 for c in RUN_COLUMNS} | {"state": "frictional", "stationary": True}
    rows = [
        base | {"seed": 1, "gap_nominal_diameters": 10.0, "relative_viscosity": 40.0,
                "relative_viscosity_err": 1.0},
        base | {"seed": 2, "gap_nominal_diameters": 10.0, "relative_viscosity": 44.0,
                "relative_viscosity_err": 1.0},
        base | {"seed": 1, "gap_nominal_diameters": 5.0, "relative_viscosity": 30.0,
                "relative_viscosity_err": 2.0},
    ]  # fmt: skip
    table = gap_series(pd.DataFrame(rows, columns=RUN_COLUMNS))
    assert list(table.columns) == GAP_SERIES_COLUMNS
    assert list(table["gap_nominal_diameters"]) == [5.0, 10.0]
    assert list(table["n_seeds"]) == [1, 2]
    assert table["relative_viscosity"].tolist() == [30.0, 42.0]
    # seed scatter std(40, 44) / sqrt(2) = 2 > propagated sqrt(2) / 2
    assert table["relative_viscosity_err"].tolist() == pytest.approx([2.0, 2.0])
