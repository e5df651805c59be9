"""Cone-plate cell: torque-stress relation, conversions, wall construction and fill (no LAMMPS)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from stf import cone_plate as cp
from stf import cone_plate_run as cr
from stf import units


def test_ideal_cone_formula_in_the_no_truncation_limit():
    # tau = 3 T / (2 pi R^3) (the study's Eq. 9) and its inverse
    assert cp.stress_from_torque(2.0 * math.pi, 1.0) == pytest.approx(3.0)
    assert cp.torque_from_stress(3.0, 1.0) == pytest.approx(2.0 * math.pi)
    # truncation factor -> 1 as r_t -> 0, for any flow index
    for n in (0.0, 1.0, 2.0):
        assert cp.truncation_factor(0.0, 10.0, n) == 1.0
        assert cp.truncation_factor(1e-3, 10.0, n) == pytest.approx(1.0, abs=1e-9)
    big = cp.stress_from_torque(1234.5, 17.0, truncation_radius=0.0)
    assert big == pytest.approx(3.0 * 1234.5 / (2.0 * math.pi * 17.0**3), rel=1e-14)


def test_truncation_factor_matches_the_integral_over_the_rate_profile():
    cell = cp.ConePlateCell(cone_radius=20.0, cone_angle=0.5, truncation_gap=6.0)
    omega = 0.3
    gd0 = cp.shear_rate_from_omega(omega, cell.cone_angle)
    for n in (1.0, 0.5, 2.0):
        # power-law fluid tau = k gd^n: the exact torque of the truncated cell by quadrature
        exact = cp.torque_profile_integral(lambda g, n=n: 2.0 * g**n, omega, cell, 200001)
        tau0 = 2.0 * gd0**n
        model = cp.torque_from_stress(tau0, cell.cone_radius, cell.truncation_radius, n)
        assert model == pytest.approx(exact, rel=2e-6)
    # Newtonian: f = 1 - (r_t/R)^3 / 4; here r_t/R = 0.549 so the correction is 4.1 %
    x = cell.truncation_radius / cell.cone_radius
    assert cp.truncation_factor(cell.truncation_radius, cell.cone_radius) == pytest.approx(
        1.0 - x**3 / 4.0
    )
    assert 0.95 < 1.0 - x**3 / 4.0 < 0.97
    # the ideal formula without the factor would overestimate nothing but underestimate tau
    t = 1000.0
    assert cp.stress_from_torque(t, 20.0, cell.truncation_radius) > cp.stress_from_torque(t, 20.0)


def test_rate_and_imposed_flow_of_the_truncated_cone():
    cell = cp.ConePlateCell(cone_radius=20.0, cone_angle=0.4, truncation_gap=5.0)
    omega = 0.2
    assert cp.shear_rate_from_omega(omega, 0.4) == pytest.approx(omega / math.tan(0.4))
    assert cp.omega_from_shear_rate(cp.shear_rate_from_omega(omega, 0.4), 0.4) == pytest.approx(
        omega
    )
    # small angles: gd -> Omega / alpha (the study's Eq. 8)
    assert cp.shear_rate_from_omega(0.01, 0.01) == pytest.approx(1.0, rel=1e-4)
    r = np.array([1.0, 5.0, 12.0, 15.0, 19.0])
    h = cell.gap(r)
    # u = 0 on the plate, = Omega r on the cone surface, linear in z in between
    assert np.allclose(cp.imposed_azimuthal_velocity(r, 0.0 * r, omega, cell), 0.0)
    assert np.allclose(cp.imposed_azimuthal_velocity(r, h, omega, cell), omega * r)
    du_dz = cp.imposed_azimuthal_velocity(r, h / 2, omega, cell) * 2 / h
    annulus = r > cell.truncation_radius
    assert np.allclose(du_dz[annulus], omega / math.tan(0.4))
    assert np.allclose(du_dz[~annulus], omega * r[~annulus] / cell.truncation_gap)


def test_physical_conversions_of_a_run():
    u = units.ReducedUnits(
        radius_m=2.5e-7,
        repulsion_force_n=2e-11,
        fluid_viscosity_pa_s=0.05,
        particle_density_kg_m3=2200.0,
        fluid_density_kg_m3=1125.0,
        solid_fraction=0.57,
        cone_radius_m=12.5e-3,
        cone_angle_rad=0.1,
    )
    # reduced torque T* on a cone of R = 20 a -> tau* -> tau in Pa -> the rheometer's torque
    t_star, big_r = 500.0, 20.0
    tau_star = cp.stress_from_torque(t_star, big_r)
    tau = u.stress_to_pa(tau_star)
    assert tau == pytest.approx(3 * t_star * 2e-11 * 2.5e-7 / (2 * math.pi * (20 * 2.5e-7) ** 3))
    # the same stress on the user's 12.5 mm cone
    t_rh = u.rheometer_torque_n_m(tau)
    assert t_rh == pytest.approx(2 * math.pi / 3 * 0.0125**3 * tau)
    # torque scales as R^3 at fixed stress: physical torque of the simulated cone
    t_sim = t_star * u.torque_unit_n_m
    assert t_rh / t_sim == pytest.approx((0.0125 / (20 * 2.5e-7)) ** 3)
    # eta_r from reduced values = eta / eta_f from physical ones
    gd_star = 0.3
    gd = u.physical_rate(gd_star)
    eta_r = u.relative_viscosity(u.viscosity_pa_s(tau, gd))
    assert eta_r == pytest.approx(u.relative_viscosity_reduced(tau_star, gd_star))


def test_cell_validation():
    with pytest.raises(ValueError, match="truncation radius"):
        cp.ConePlateCell(cone_radius=10.0, cone_angle=0.3, truncation_gap=6.0)
    with pytest.raises(ValueError, match="angle"):
        cp.ConePlateCell(cone_radius=10.0, cone_angle=1.5, truncation_gap=6.0)


def test_walls_are_dense_rough_layers_on_their_surfaces():
    cell = cp.ConePlateCell(cone_radius=15.0, cone_angle=0.5, truncation_gap=5.0)
    rng = np.random.default_rng(3)
    plate, cone = cp.plate_particles(cell, rng), cp.cone_particles(cell, rng)
    assert np.allclose(plate[:, 2], 0.0)
    r_cone = np.hypot(cone[:, 0], cone[:, 1])
    assert np.allclose(cone[:, 2], cell.gap(r_cone))
    assert r_cone.max() == pytest.approx(cell.cone_radius)
    assert np.hypot(plate[:, 0], plate[:, 1]).max() >= cell.cone_radius + cell.wall_radius
    from scipy.spatial import cKDTree

    for wall, z_of in ((plate, lambda r: 0.0 * r), (cone, cell.gap)):
        tree = cKDTree(wall)
        d, _ = tree.query(wall, k=2)
        assert 0.8 * cell.wall_spacing <= np.median(d[:, 1]) <= 1.05 * cell.wall_spacing
        # no hole a small sphere (radius 1) could pass: every point of the centre surface lies
        # within r_w + 1 of a wall sphere centre, with a margin
        pts = rng.uniform(-cell.cone_radius, cell.cone_radius, size=(20000, 2))
        r = np.hypot(pts[:, 0], pts[:, 1])
        pts = pts[r < cell.cone_radius - 0.5]
        surf = np.column_stack([pts, z_of(np.hypot(pts[:, 0], pts[:, 1]))])
        gap, _ = tree.query(surf)
        assert gap.max() < 0.8 * (cell.wall_radius + 1.0)
    # area density close to a touching square/hexagonal layer: 1/(2 r)^2 .. 1/(2 sqrt(3) r^2)
    density = len(plate) / (math.pi * (cell.cone_radius + 2.0) ** 2)
    assert 0.2 < density < 0.3


def test_fill_reaches_the_target_fraction_inside_the_cell():
    cell = cp.ConePlateCell(cone_radius=10.0, cone_angle=0.6, truncation_gap=5.0)
    filled = cp.fill_cell(cell, 0.45, 1.4, 0.268, seed=5, insertion_scale=0.7)
    susp = filled.types <= cp.TYPE_LARGE
    vol = 4.0 / 3.0 * math.pi * np.sum(filled.radii[susp] ** 3)
    assert filled.solid_fraction_gap == pytest.approx(vol / filled.accessible_volume)
    # within one large sphere's volume of the target
    assert (
        abs(filled.solid_fraction_gap - 0.45) * filled.accessible_volume
        <= 4.0 / 3.0 * math.pi * 1.4**3
    )
    large = np.mean(filled.types[susp] == cp.TYPE_LARGE)
    assert large == pytest.approx(0.268, abs=0.02)
    assert cr.containment(filled.positions, filled.radii, filled.types, cell, tol=0.0) is None
    # inserted at 0.7 of the radii: no overlap at that scale
    pos, rad = filled.positions[susp], filled.radii[susp]
    from scipy.spatial import cKDTree

    pairs = cKDTree(pos).query_pairs(2.8, output_type="ndarray")
    d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    assert np.all(d >= 0.7 * (rad[pairs[:, 0]] + rad[pairs[:, 1]]) - 1e-9)
    # same seed, same cell
    again = cp.fill_cell(cell, 0.45, 1.4, 0.268, seed=5, insertion_scale=0.7)
    assert np.array_equal(again.positions, filled.positions)


def test_accessible_volume_between_the_wall_surfaces():
    # flat disc (height h_t - 2 r_w) out to where the offset surfaces meet, then the cone
    cell = cp.ConePlateCell(cone_radius=10.0, cone_angle=0.6, truncation_gap=3.0)
    rw = cell.wall_radius
    rt = cell.truncation_radius
    t = cell.tan_alpha
    c = math.cos(cell.cone_angle)
    # corner: the offset surfaces meet where h_t - rw = r tan - rw / cos
    r_x = (cell.truncation_gap - rw + rw / c) / t
    flat = math.pi * r_x**2 * (cell.truncation_gap - 2 * rw)
    cone = 2 * math.pi * (t * (10.0**3 - r_x**3) / 3 - (rw / c + rw) * (10.0**2 - r_x**2) / 2)
    assert rt < r_x < 10.0
    assert cp.accessible_volume(cell) == pytest.approx(flat + cone, rel=1e-6)


def test_containment_detects_each_way_out():
    cell = cp.ConePlateCell(cone_radius=10.0, cone_angle=0.6, truncation_gap=5.0)
    ok = np.array([[0.0, 0.0, 2.5], [5.0, 0.0, 2.0]])
    rad = np.array([1.0, 1.4])
    typ = np.array([1, 2])
    assert cr.containment(ok, rad, typ, cell, tol=0.0) is None
    for bad in ([9.5, 0.0, 3.0], [0.0, 3.0, -0.1], [0.0, 8.0, cell.gap(8.0) + 0.1]):
        pos = np.vstack([ok, bad])
        assert cr.containment(pos, np.r_[rad, 1.0], np.r_[typ, 1], cell, tol=0.0)
    # wall spheres are ignored
    pos = np.vstack([ok, [30.0, 0.0, 0.0]])
    assert cr.containment(pos, np.r_[rad, 1.0], np.r_[typ, cp.TYPE_PLATE], cell, tol=0.0) is None


def test_consistency_table_ratio_and_error():
    cone = pd.DataFrame(
        {
            "state": ["frictional", "frictional"],
            "shear_rate_1_per_s": [10.0, 1000.0],
            "reduced_shear_rate": [0.03, 3.0],
            "relative_viscosity": [40.0, 400.0],
            "relative_viscosity_err": [4.0, 20.0],
            "phi": [0.57, 0.57],
            "contact_number": [1.0, 4.0],
        }
    )
    bulk = pd.DataFrame(
        {
            "state": ["frictional"] * 3 + ["frictionless"],
            "shear_rate_1_per_s": [10.0, 100.0, 1000.0, 10.0],
            "relative_viscosity": [20.0, 50.0, 500.0, 30.0],
            "relative_viscosity_err": [2.0, 5.0, 50.0, 3.0],
            "phi": [0.57] * 4,
            "contact_number": [1.5, 2.0, 4.5, 0.1],
        }
    )
    table = cr.consistency_table(cone, bulk)
    assert list(table["shear_rate_1_per_s"]) == [10.0, 1000.0]
    assert table["ratio"].tolist() == pytest.approx([2.0, 0.8])
    assert table["ratio_err"].iloc[0] == pytest.approx(2.0 * math.hypot(0.1, 0.1))
    assert table["ratio_err"].iloc[1] == pytest.approx(0.8 * math.hypot(0.05, 0.1))
    assert table["deviation_sigma"].iloc[0] == pytest.approx(1.0 / (2.0 * math.hypot(0.1, 0.1)))
    with pytest.raises(ValueError, match="no shear rate"):
        cr.consistency_table(cone.assign(shear_rate_1_per_s=[1.0, 2.0]), bulk)
