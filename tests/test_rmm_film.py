"""Film physics: the inertial (Couette) film impedance, the energy-equivalent viscosity and
the energy balance of a plate with a complex-C interface."""

from __future__ import annotations

import numpy as np
import pytest

from rmm.film import couette_impedance, energy_equivalent_viscosity, penetration_depth
from rmm.plate import Interface, Layer, Plate
from rmm.response import Load, StfOptions, frequency_response
from rmm.system import solve_fields

STEEL = Layer(0.02, 200.0e9, 0.30, 7850.0, 0.0)
RHO, ETA, H = 1500.0, 2.0, 1.0e-3


def _fd_impedance(omega: float, h: float, n: int = 4000) -> complex:
    """Traction on the moving wall from a finite-difference solution of
    -i w rho v = eta v'' with v(0) = 0, v(h) = 1 (second-order one-sided stress)."""
    z = np.linspace(0.0, h, n + 1)
    dz = z[1] - z[0]
    q2 = -1j * omega * RHO / ETA
    main = np.full(n - 1, -2.0 - q2 * dz * dz, dtype=complex)
    a = np.diag(main) + np.diag(np.ones(n - 2), 1) + np.diag(np.ones(n - 2), -1)
    rhs = np.zeros(n - 1, dtype=complex)
    rhs[-1] = -1.0
    v = np.concatenate([[0.0], np.linalg.solve(a, rhs), [1.0]])
    dv = (3 * v[-1] - 4 * v[-2] + v[-3]) / (2 * dz)
    return ETA * dv


def test_couette_impedance_limits_and_finite_difference():
    om = 2 * np.pi * np.array([1.0, 20.0e3, 2.0e8])
    z = couette_impedance(om, H, RHO, ETA)
    # q h -> 0: eta/h - i w rho h / 3 (Couette plus a third of the film's mass) - eta q^4 h^3/45
    q2 = -1j * om[0] * RHO / ETA
    series = ETA / H + ETA * q2 * H / 3 - ETA * q2 * q2 * H**3 / 45
    assert z[0] == pytest.approx(series, rel=1e-9)
    # q h >> 1: sqrt(-i w rho eta) = (1 - i) sqrt(w rho eta / 2), a Stokes layer
    assert z[2] == pytest.approx((1 - 1j) * np.sqrt(om[2] * RHO * ETA / 2), rel=1e-9)
    # 20 kHz: delta = 0.15 mm < h: |Z| ~ 1.9e4 Pa s/m, ten times eta/h
    assert penetration_depth(om[1], RHO, ETA) == pytest.approx(1.457e-4, rel=1e-3)
    assert abs(z[1]) == pytest.approx(1.94e4, rel=0.01)
    for w in (2 * np.pi * 300.0, 2 * np.pi * 20.0e3):
        assert couette_impedance(np.array([w]), H, RHO, ETA)[0] == pytest.approx(
            _fd_impedance(w, H), rel=2e-5
        )
    assert np.all(z.real > 0) and np.all(z.imag < 0)  # dissipative, mass-like


def test_energy_equivalent_viscosity_against_brute_force():
    law = lambda g: 1.992 - 0.0015 * np.abs(g) + 4.0e-5 * np.abs(g) ** 2  # noqa: E731
    x = np.linspace(0.0, 0.5, 401)
    ga = 400.0 * np.exp(-3.0 * x) * (1 + 0.3 * np.cos(20 * x))
    om = 2 * np.pi * 800.0
    eq = energy_equivalent_viscosity(law, x, ga, om, eta_low=1.992)
    # brute force: slip rate gd_a(x) |cos w t| sampled over a period and the interface
    t = np.linspace(0.0, 2 * np.pi / om, 4001)
    g = ga[:, None] * np.abs(np.cos(om * t))[None, :]
    power = np.trapezoid(np.trapezoid(law(g) * g * g, t, axis=1), x)
    norm = np.trapezoid(np.trapezoid(g * g, t, axis=1), x)
    assert eq == pytest.approx(power / norm, rel=1e-6)
    # an amplitude-rate viscosity eta(gd_eff) overstates the thickening increment
    g_dw = np.trapezoid(ga**3, x) / np.trapezoid(ga**2, x)
    assert law(g_dw) - 1.992 > 1.1 * (eq - 1.992)
    # below the threshold strain the film stays at eta_low
    assert energy_equivalent_viscosity(law, x, ga, om, 1.992, threshold_strain=1.0) == 1.992


def test_complex_c_interface_balances_energy_per_wavenumber():
    om = 2 * np.pi * 2000.0
    z = couette_impedance(np.array([om]), H, RHO, 20.0)[0]
    assert z.imag < -0.1 * z.real
    plate = Plate.from_lists([STEEL, STEEL, STEEL], [Interface("viscous", c_eq_pa_s_per_m=z)] * 2)
    k = np.linspace(0.5, 60.0, 37) + 0j
    c = np.array([z, z])
    w_bot, w_top = solve_fields(plate, om, k, c, np.ones(k.size))
    p_in = 0.5 * om * np.imag(w_bot[:, 0, 1])  # unit line load on the bottom face
    slip = w_bot[:, 1:, 0] - w_top[:, :-1, 0]
    p_diss = 0.5 * z.real * om**2 * np.sum(np.abs(slip) ** 2, axis=1)
    np.testing.assert_allclose(p_in, p_diss, rtol=1e-8)
    # the same film without inertia (real C = Re Z) gives a different field
    w_real, _ = solve_fields(plate, om, k, np.array([z.real, z.real]), np.ones(k.size))
    assert np.max(np.abs(w_real[:, 0, 1] - w_bot[:, 0, 1])) > 1e-6 * np.max(np.abs(w_bot[:, 0, 1]))


def test_inertial_stf_film_in_the_sweep():
    """A Newtonian film with a density: C = Couette impedance at every frequency."""
    from rmm.contour import ContourSpec
    from rmm.response import Numerics

    num = Numerics(ContourSpec(dip_nodes=96, tail_nodes=64), 0.2, 41)
    f = np.array([300.0, 8000.0])
    itf = Interface("stf", film_thickness_m=H, law=lambda g: ETA + 0 * g, film_density_kg_m3=RHO)
    res = frequency_response(Plate.uniform(STEEL, 3, itf), f, Load(), num, StfOptions())
    np.testing.assert_allclose(res.c_eq[0], couette_impedance(2 * np.pi * f, H, RHO, ETA))
    assert np.all(res.converged) and np.all(res.iterations == 1)
    cols = res.table()
    assert "dissipated_fraction_x0p2m" in cols and "c_eq_imag_1_pa_s_per_m" in cols


def test_threshold_strain_keeps_the_film_on_its_low_rate_branch():
    from rmm.contour import ContourSpec
    from rmm.response import Numerics

    num = Numerics(ContourSpec(dip_nodes=96, tail_nodes=64), 0.2, 41)
    law = lambda g: 1.992 - 0.0015 * np.abs(g) + 4.0e-5 * np.abs(g) ** 2  # noqa: E731
    plate = Plate.uniform(STEEL, 3, Interface("stf", film_thickness_m=H, law=law))
    f, load = np.array([300.0]), Load(amplitude_n_per_m=2.0e6)
    free = frequency_response(plate, f, load, num, StfOptions())
    assert np.all(free.eta_eq > 1.3 * law(1e-3))  # thickened
    gamma = free.strain_eff[0, 0]
    assert gamma == pytest.approx(free.effective_rate[0, 0] / (2 * np.pi * 300.0))
    held = frequency_response(plate, f, load, num, StfOptions(threshold_strain=10 * gamma))
    np.testing.assert_allclose(held.c_eq, law(1e-3) / H, rtol=1e-12)
    low = frequency_response(plate, f, load, num, StfOptions(threshold_strain=1e-9))
    np.testing.assert_allclose(low.c_eq, free.c_eq, rtol=1e-12)
