"""The blast's film: energy-equivalent viscosity over the event and the film impedance per
synthesis frequency (oscillating Couette layer with inertia, complex C(w))."""

from __future__ import annotations

import numpy as np
import pytest

from rmm.blast import BlastSpec, blast_response, film_impedance
from rmm.contour import ContourSpec
from rmm.film import couette_impedance
from rmm.plate import Interface, Layer, Plate
from rmm.response import Load, Numerics, harmonic_solve

STEEL = Layer(0.02, 200.0e9, 0.30, 7850.0, 0.0)
SPEC = BlastSpec(time_samples=64, window_s=0.012, width_m=0.2, peak_pressure_pa=1.0e6)
NUM = Numerics(
    contour=ContourSpec(dip_nodes=96, tail_nodes=64, k2_factor=8.0),
    observation_half_width_m=0.3,
    x_points=61,
)
RHO = 1738.0  # kg/m^3, the project's suspension


def _newtonian(eta: float):
    return lambda g: np.full(np.shape(g), eta)


def _plate(h: float, eta: float, rho: float | None) -> Plate:
    itf = Interface("stf", film_thickness_m=h, law=_newtonian(eta), film_density_kg_m3=rho)
    return Plate.uniform(STEEL, 3, itf)


def test_thin_newtonian_film_with_and_without_inertia_agree():
    """30 um, 20 Pa s: w rho h^2 / eta <= 2e-3 below the synthesis' 2.7 kHz Nyquist, so the
    Couette impedance is eta/h to < 1e-3 and the absorbed energy agrees to 1e-3; a Newtonian
    film's energy-equivalent viscosity is its viscosity."""
    runs = [blast_response(_plate(30e-6, 20.0, rho), SPEC, NUM) for rho in (None, RHO)]
    cc = film_impedance(_plate(30e-6, 20.0, RHO), np.array([20.0, 20.0]), SPEC.omegas())
    assert np.iscomplexobj(cc) and np.max(np.abs(cc.imag / cc.real)) > 1e-5  # inertia applied
    for r in runs:
        np.testing.assert_allclose(r.viscosity_eq, 20.0, rtol=1e-12)
        assert r.absorbed_fraction > 0.01
    a, b = (r.absorbed_energy.sum() for r in runs)
    assert b == pytest.approx(a, rel=1e-3)
    assert runs[1].input_energy == pytest.approx(runs[0].input_energy, rel=1e-3)


@pytest.fixture(scope="module")
def thick():
    """1 mm film of 2 Pa s with the suspension's density: delta < h_f above ~420 Hz."""
    return blast_response(_plate(1e-3, 2.0, RHO), SPEC, NUM)


def test_inertial_film_work_is_the_exact_time_integral_of_traction_times_slip(thick):
    """E_i(t) = int int sigma Delta v dx dt with sigma synthesised from C(w_m) Delta V(w_m):
    the series equals the trapezoidal rule on a 32x zero-padded synthesis to 1e-4."""
    plate = _plate(1e-3, 2.0, RHO)
    om = SPEC.omegas()
    cc = film_impedance(plate, thick.viscosity_eq, om)
    load = Load("strip", SPEC.width_m, "bottom", SPEC.width_m)
    res = harmonic_solve(plate, om.real / (2 * np.pi), load, cc, NUM, omega=om)
    slip = np.moveaxis(-1j * om[:, None, None] * res.slip, 0, -1) * SPEC.pressure_spectrum(om)
    q, n = 32, SPEC.time_samples
    t = np.arange(q * n) * SPEC.window_s / (q * n)

    def fine(spectrum):
        padded = np.zeros(spectrum.shape[:-1] + (q * n // 2 + 1,), dtype=complex)
        padded[..., : n // 2] = spectrum[..., : n // 2]
        sig = np.fft.irfft(np.conj(padded), n=q * n, axis=-1) * (q * n / SPEC.window_s)
        return sig * np.exp(SPEC.shift_factor / SPEC.window_s * t)

    v, sigma = fine(slip), fine(slip * cc[:, None, :])
    power = 2.0 * np.trapezoid(sigma * v, res.x, axis=1)  # (2, T) W/m
    e = np.concatenate(
        [np.zeros((2, 1)), np.cumsum(0.5 * (power[:, 1:] + power[:, :-1]), axis=1)], 1
    )
    e *= t[1] - t[0]
    err = np.max(np.abs(e[:, ::q] - thick.absorbed_energy_t)) / thick.absorbed_energy.sum()
    assert err < 1e-4


def test_inertial_film_energy_balance_and_effect(thick):
    """A passive film: 0 <= absorbed <= input work at every instant (lossless layers), and the
    inertia raises the absorption of the 1 mm film (|Z| ~ 2 eta/h_f at 1 kHz; the pulse's
    content is mostly below that) by 16 % (1.551e-3 against 1.336e-3 J/m)."""
    e_in, e_abs = thick.input_energy_t, thick.absorbed_energy_t.sum(axis=0)
    tol = 1e-9 * e_in[-1]
    assert np.all(e_abs >= -tol) and np.all(e_abs <= e_in + tol)
    no_inertia = blast_response(_plate(1e-3, 2.0, None), SPEC, NUM)
    assert thick.absorbed_energy.sum() > 1.1 * no_inertia.absorbed_energy.sum()
    z = couette_impedance(2 * np.pi * 1e3, 1e-3, RHO, 2.0)
    assert abs(z) > 1.8 * 2.0 / 1e-3
