"""Cone-plate cell: torque-stress relation, conversions, wall construction and fill (no LAMMPS)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from stf import units
from stf.geometry import cone_plate as cp
from stf.geometry import cone_plate_fill as fill
from stf.geometry import cone_plate_run as cr
from stf.run import cone_plate_profile as gap_profile
from stf.run.cone_plate_tables import consistency_table
from stf.run.initial_rate import estimate_rate


def test_ideal_cone_formula_in_the_no_truncation_limit():
    # tau = 3 T / (2 pi R^3) (the study's Eq. 9) and its inverse
    assert cp.stress_from_torque(2.0 * math.pi, 1.0) == pytest.approx(3.0)
    cell = cp.ConePlateCell(cone_radius=20.0, cone_angle=0.5, truncation_gap=6.0)
    torque = cp.cell_torque_from_stress(3.0, cell)
    assert cp.cell_stress_from_torque(torque, cell) == pytest.approx(3.0, rel=1e-14)
    f = cp.truncation_factor(cell.truncation_radius, cell.cone_radius, 1.0, cell.cone_angle)
    assert torque == pytest.approx(2.0 * math.pi * 20.0**3 * 3.0 * f / 3.0, rel=1e-14)
    # truncation factor -> 1 as r_t -> 0, for any flow index
    for n in (0.0, 1.0, 2.0):
        assert cp.truncation_factor(0.0, 10.0, n) == 1.0
        assert cp.truncation_factor(1e-3, 10.0, n) == pytest.approx(1.0, abs=1e-9)
    big = cp.stress_from_torque(1234.5, 17.0, truncation_radius=0.0)
    assert big == pytest.approx(3.0 * 1234.5 / (2.0 * math.pi * 17.0**3), rel=1e-14)
    # the rim's clear gap: 20 tan(0.5) = 10.93 a between centre surfaces, less one wall
    # diameter, is 4.46 small-sphere diameters; the default cell (15 a, 0.7 rad) holds 5.3
    assert cell.rim_gap_diameters == pytest.approx((20.0 * math.tan(0.5) - 2.0) / 2.0)
    default = cp.ConePlateCell(cone_radius=15.0, cone_angle=0.7, truncation_gap=10.0)
    assert default.rim_gap_diameters == pytest.approx(5.317, abs=1e-3)


def test_truncation_factor_matches_the_integral_over_the_rate_profile():
    cell = cp.ConePlateCell(cone_radius=20.0, cone_angle=0.5, truncation_gap=6.0)
    omega = 0.3
    gd0 = cp.shear_rate_from_omega(omega, cell.cone_angle)
    for n in (1.0, 0.5, 2.0):
        # power-law fluid tau = k gd^n: the exact torque of the truncated cell by quadrature
        # over the plate (annulus: the exact Newtonian rate Omega / I; centre: Omega r / h_t)
        exact = cp.torque_profile_integral(lambda g, n=n: 2.0 * g**n, omega, cell, 200001)
        tau0 = 2.0 * gd0**n
        model = cp.cell_torque_from_stress(tau0, cell, n)
        assert model == pytest.approx(exact, rel=2e-6)
        # the small-angle factor (q = 1) misses the finite-angle centre share
        small_f = cp.truncation_factor(cell.truncation_radius, cell.cone_radius, n)
        small = 2.0 * math.pi * cell.cone_radius**3 * tau0 * small_f / 3.0
        assert abs(small / exact - 1.0) > 1e-3
    # Newtonian: f = 1 - (r_t/R)^3 (1 - 3 q / 4), q = I / tan(alpha)
    x = cell.truncation_radius / cell.cone_radius
    q = cp.finite_angle_ratio(cell.cone_angle)
    f = cp.truncation_factor(cell.truncation_radius, cell.cone_radius, 1.0, cell.cone_angle)
    assert f == pytest.approx(1.0 - x**3 * (1.0 - 0.75 * q))
    assert cp.truncation_factor(cell.truncation_radius, cell.cone_radius) == pytest.approx(
        1.0 - x**3 / 4.0
    )
    t = 1000.0
    assert cp.stress_from_torque(t, 20.0, cell.truncation_radius) > cp.stress_from_torque(t, 20.0)


def test_csc3_integral_against_quadrature_and_its_small_angle_limit():
    from scipy.integrate import quad

    for alpha in (0.01, 0.1, 0.3, 0.7, 1.0):
        num, _ = quad(lambda t: 1.0 / math.sin(t) ** 3, 0.5 * math.pi - alpha, 0.5 * math.pi)
        assert cp.csc3_integral(alpha) == pytest.approx(num, rel=1e-12)
    assert cp.csc3_integral(1e-3) == pytest.approx(1e-3 + 0.5e-9, rel=1e-9)
    # the size of the finite-angle correction to gd = Omega / tan(alpha)
    assert 1.0 / cp.finite_angle_ratio(0.7) - 1.0 == pytest.approx(-0.0975, abs=5e-4)
    assert 1.0 / cp.finite_angle_ratio(0.1) - 1.0 == pytest.approx(-0.00167, abs=1e-5)
    assert cp.finite_angle_ratio(0.05) == pytest.approx(1.0 + 0.05**2 / 6.0, rel=1e-5)


def test_exact_relation_against_a_numerical_solution_of_the_flow_ode():
    """d/dtheta (sin^3 theta dw/dtheta) = 0, w(pi/2 - alpha) = Omega, w(pi/2) = 0, solved as a
    boundary-value problem: its plate stress eta |dw/dtheta| and torque give gd = Omega / I and
    T = (2 pi / 3) R^3 eta gd, and w / Omega is the Newtonian fraction xi(theta)."""
    from scipy.integrate import solve_bvp

    alpha, omega, eta, big_r = 0.7, 0.37, 2.5, 15.0
    th1 = 0.5 * math.pi - alpha

    def rhs(t, y):  # y0 = w, y1 = sin^3 dw/dtheta
        return np.vstack([y[1] / np.sin(t) ** 3, np.zeros_like(t)])

    t = np.linspace(th1, 0.5 * math.pi, 201)
    guess = np.vstack([omega * (0.5 * math.pi - t) / alpha, -omega / alpha * np.ones_like(t)])
    sol = solve_bvp(rhs, lambda ya, yb: np.array([ya[0] - omega, yb[0]]), t, guess, tol=1e-10)
    assert sol.success
    plate_stress = eta * abs(sol.sol(0.5 * math.pi)[1])  # sin = 1 at the plate
    gd = cp.shear_rate_from_omega(omega, alpha)
    assert plate_stress == pytest.approx(eta * gd, rel=1e-7)
    assert gd == pytest.approx(omega / math.tan(alpha) / cp.finite_angle_ratio(alpha))
    # torque over the plate r < R (2 pi r^2 tau dr) = (2 pi / 3) R^3 eta gd
    torque = 2.0 * math.pi * big_r**3 / 3.0 * plate_stress
    assert cp.stress_from_torque(torque, big_r, cone_angle=alpha) == pytest.approx(eta * gd)
    # the profile across the gap
    tt = np.linspace(th1, 0.5 * math.pi, 9)
    assert cp.newtonian_fraction(tt, alpha) == pytest.approx(sol.sol(tt)[0] / omega, abs=1e-7)


def test_fluid_spin_is_half_the_curl_of_the_imposed_flow():
    cell = cp.ConePlateCell(cone_radius=15.0, cone_angle=0.7, truncation_gap=8.0)
    omega, eps = 0.4, 1e-5
    rng = np.random.default_rng(2)

    def u(p):
        x, y, z = p
        r = math.hypot(x, y)
        ut = float(cp.imposed_azimuthal_velocity(r, z, omega, cell))
        return np.array([-ut * y / r, ut * x / r, 0.0])

    pts = []
    for r in (2.0, 6.0, 9.0, 10.5, 14.0):  # centre (r_t = 9.5) and annulus
        th = rng.uniform(0, 2 * math.pi)
        pts.append([r * math.cos(th), r * math.sin(th), 0.4 * float(cell.gap(r))])
    for p in pts:
        grad = np.array(
            [(u(np.add(p, eps * e)) - u(np.subtract(p, eps * e))) / (2 * eps) for e in np.eye(3)]
        )  # grad[j, i] = d u_i / d x_j
        curl = np.array([grad[1, 2] - grad[2, 1], grad[2, 0] - grad[0, 2], grad[0, 1] - grad[1, 0]])
        w = np.array(cp.imposed_fluid_spin(*p, omega, cell), dtype=float)
        assert w == pytest.approx(0.5 * curl, abs=1e-8)
    # at the flat apex (z = h_t) the fluid turns rigidly with the cone: W = Omega e_z
    wx, wy, wz = cp.imposed_fluid_spin(0.0, 0.0, cell.truncation_gap, omega, cell)
    assert (float(wx), float(wy), float(wz)) == pytest.approx((0.0, 0.0, omega))


def _synthetic_frames(cell, profile, n_frames=6, n=4000, noise=0.02, seed=4):
    """Particles uniform in the cell moving at w / Omega = profile(xi) (+ noise); the centre's
    particles carry a wrong velocity that the extraction must ignore."""
    rng = np.random.default_rng(seed)
    omega = 0.25
    frames = []
    for _ in range(n_frames):
        r = cell.cone_radius * np.sqrt(rng.uniform(size=n))
        th = rng.uniform(0, 2 * math.pi, n)
        z = rng.uniform(size=n) * cell.gap(r)
        pos = np.column_stack([r * np.cos(th), r * np.sin(th), z])
        xi = cp.gap_fraction(r, z, cell)
        w = omega * (profile(xi) + noise * rng.standard_normal(n))
        w = np.where(r > cell.truncation_radius, w, 5.0 * omega)
        vel = np.column_stack([-w * pos[:, 1], w * pos[:, 0]])
        frames.append(gap_profile.frame_gap_samples(pos, vel, omega, cell))
    return frames


def test_slip_profile_recovers_a_known_field():
    cell = cp.ConePlateCell(cone_radius=15.0, cone_angle=0.7, truncation_gap=8.0)
    # no-slip Newtonian flow: w / Omega = xi exactly
    exact = gap_profile.slip_profile(
        _synthetic_frames(cell, lambda xi: xi, noise=0.0), 10, (0.25, 0.75)
    )
    assert exact.core_slope == pytest.approx(1.0, abs=1e-9)
    assert exact.plate_slip == pytest.approx(0.0, abs=1e-9)
    assert exact.cone_slip == pytest.approx(0.0, abs=1e-9)
    assert np.all(exact.ratio <= 1.0) and exact.ratio[0] < 0.1 and exact.ratio[-1] > 0.9

    # slip at both walls: a core of slope 0.64 with 0.2 plate and 0.16 cone slip, and
    # thin layers at the walls that deviate from the core line (not in the core range)
    def slipping(xi):
        core = 0.2 + 0.64 * xi
        return np.where(xi < 0.1, 0.5 * core, np.where(xi > 0.9, 1.0 - 0.5 * (1.0 - core), core))

    prof = gap_profile.slip_profile(_synthetic_frames(cell, slipping), 10, (0.25, 0.75))
    assert prof.core_slope == pytest.approx(0.64, abs=0.01)
    assert prof.plate_slip == pytest.approx(0.2, abs=0.01)
    assert prof.cone_slip == pytest.approx(0.16, abs=0.01)
    assert 0 < prof.core_slope_err < 0.01
    mid = (prof.xi > 0.25) & (prof.xi < 0.75)
    assert prof.ratio[mid] == pytest.approx(0.2 + 0.64 * prof.xi[mid], abs=0.01)
    assert prof.count.sum() == sum(len(f[0]) for f in _synthetic_frames(cell, slipping))
    with pytest.raises(ValueError, match="core range"):
        gap_profile.slip_profile(_synthetic_frames(cell, slipping, n_frames=1), 10, (0.8, 0.2))


def test_gap_fraction_on_walls_and_centre():
    cell = cp.ConePlateCell(cone_radius=15.0, cone_angle=0.7, truncation_gap=8.0)
    r = np.array([3.0, 9.0, 10.0, 12.0, 15.0])
    h = cell.gap(r)
    assert cp.gap_fraction(r, 0.0 * r, cell) == pytest.approx(np.zeros(5), abs=1e-12)
    assert cp.gap_fraction(r, h, cell) == pytest.approx(np.ones(5), abs=1e-12)
    centre = r < cell.truncation_radius
    assert cp.gap_fraction(r, 0.3 * h, cell)[centre] == pytest.approx(0.3)
    # on the annulus the Newtonian fraction lies below the linear z / h (stress ~ 1/sin^2)
    assert np.all(cp.gap_fraction(r, 0.5 * h, cell)[~centre] < 0.5)
    assert np.all(cp.gap_fraction(r, 0.5 * h, cell)[~centre] > 0.45)


def test_rate_estimate_of_a_stress_run_interpolates_log_log():
    rows = pd.DataFrame(
        {
            "control": ["rate"] * 3 + ["stress"],
            "shear_rate_1_per_s": [10.0, 100.0, 1000.0, 5.0],
            "shear_stress_pa": [10.0 * 10.0**1.5, 10.0 * 100.0**1.5, 10.0 * 1000.0**1.5, 1.0],
            "viscosity_pa_s": [1.0, 1.0, 1.0, 1.0],
        }
    )
    for gd in (3.0, 30.0, 500.0, 4000.0):  # power law tau = 10 gd^1.5, inside and outside
        assert estimate_rate(10.0 * gd**1.5, rows.iloc[:3]) == pytest.approx(gd, rel=1e-9)
    spec = cr.with_estimated_rate({"imposed_shear_stress_pa": 10.0 * 30.0**1.5}, rows)
    assert spec["shear_rate_1_per_s"] == pytest.approx(30.0)
    with pytest.raises(ValueError, match="rate-controlled"):
        cr.with_estimated_rate({"imposed_shear_stress_pa": 1.0}, rows.iloc[3:])


def test_physical_conversions_of_a_run():
    u = units.ReducedUnits(
        radius_m=2.5e-7,
        repulsion_force_n=2e-11,
        fluid_viscosity_pa_s=0.05,
        particle_density_kg_m3=2200.0,
        fluid_density_kg_m3=1125.0,
        repulsion_length_m=5e-9,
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
    plate, cone = fill.plate_particles(cell, rng), fill.cone_particles(cell, rng)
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
    filled = fill.fill_cell(cell, 0.45, 1.4, 0.268, seed=5, insertion_scale=0.7)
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
    assert fill.containment(filled.positions, filled.radii, filled.types, cell, tol=0.0) is None
    # inserted at 0.7 of the radii: no overlap at that scale
    pos, rad = filled.positions[susp], filled.radii[susp]
    from scipy.spatial import cKDTree

    pairs = cKDTree(pos).query_pairs(2.8, output_type="ndarray")
    d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    assert np.all(d >= 0.7 * (rad[pairs[:, 0]] + rad[pairs[:, 1]]) - 1e-9)
    # same seed, same cell
    again = fill.fill_cell(cell, 0.45, 1.4, 0.268, seed=5, insertion_scale=0.7)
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
    assert fill.accessible_volume(cell) == pytest.approx(flat + cone, rel=1e-6)


def test_containment_detects_each_way_out():
    cell = cp.ConePlateCell(cone_radius=10.0, cone_angle=0.6, truncation_gap=5.0)
    ok = np.array([[0.0, 0.0, 2.5], [5.0, 0.0, 2.0]])
    rad = np.array([1.0, 1.4])
    typ = np.array([1, 2])
    assert fill.containment(ok, rad, typ, cell, tol=0.0) is None
    for bad in ([9.5, 0.0, 3.0], [0.0, 3.0, -0.1], [0.0, 8.0, cell.gap(8.0) + 0.1]):
        pos = np.vstack([ok, bad])
        assert fill.containment(pos, np.r_[rad, 1.0], np.r_[typ, 1], cell, tol=0.0)
    # wall spheres are ignored
    pos = np.vstack([ok, [30.0, 0.0, 0.0]])
    assert fill.containment(pos, np.r_[rad, 1.0], np.r_[typ, cp.TYPE_PLATE], cell, tol=0.0) is None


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
    table = consistency_table(cone, bulk)
    assert list(table["shear_rate_1_per_s"]) == [10.0, 1000.0]
    assert table["ratio"].tolist() == pytest.approx([2.0, 0.8])
    assert table["ratio_err"].iloc[0] == pytest.approx(2.0 * math.hypot(0.1, 0.1))
    assert table["ratio_err"].iloc[1] == pytest.approx(0.8 * math.hypot(0.05, 0.1))
    assert table["deviation_sigma"].iloc[0] == pytest.approx(1.0 / (2.0 * math.hypot(0.1, 0.1)))
    with pytest.raises(ValueError, match="no shear rate"):
        consistency_table(cone.assign(shear_rate_1_per_s=[1.0, 2.0]), bulk)
    # stress-controlled rows are left out (their rate is measured, not one of the table's)
    mixed = cone.assign(control=["rate", "stress"])
    assert list(consistency_table(mixed, bulk)["shear_rate_1_per_s"]) == [10.0]


def test_per_rate_strains_and_bad_inputs_name_their_key():
    cone = {"shear_rates_1_per_s": [10.0, 30.0], "strain": 1.2, "strains": [2.4, 1.5]}
    assert cr.strain_for_rate(cone, 10.0) == 2.4
    assert cr.strain_for_rate(cone, 30.0) == 1.5
    assert cr.strain_for_rate(cone, 77.0) == 1.2  # not a configured rate (stress runs)
    assert cr.strain_for_rate({**cone, "strains": []}, 10.0) == 1.2
    with pytest.raises(ValueError, match="cone_plate.strains: 1 values for 2"):
        cr.check_strains({**cone, "strains": [2.0]})
    with pytest.raises(ValueError, match="cone_plate.shear_stresses_pa"):
        cr.stress_run_spec({}, -5.0)
