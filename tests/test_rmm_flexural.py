"""Intrinsic damping: the complex flexural wavenumber against the sandwich theory."""

from __future__ import annotations

import numpy as np
import pytest

from rmm.flexural import flexural_wave, impedance_optimum, muller_root
from rmm.plate import Interface, Layer, Plate

STEEL = Layer(0.02, 200.0e9, 0.30, 7850.0, 0.0)


def _sandwich_root(f: float, c: float) -> tuple[complex, float]:
    """Ross-Kerwin-Ungar / Mead-Markus plate of two equal faces and a core of shear
    modulus -i w eta and thickness h_f -> 0 at fixed C = eta/h_f (exp(-i w t)):
    D* = (D1 + D3) (1 + Y X / (1 + X)), X = -i w C S / k^2, S = 2/(E'h), Y = 3; the free
    wave solves D*(k) k^4 = m w^2. Returns k and the loss factor -Im D* / Re D*."""
    om = 2 * np.pi * f
    h = STEEL.thickness_m
    ep = STEEL.youngs_modulus_pa / (1 - STEEL.poisson_ratio**2)
    d1 = ep * h**3 / 12
    m = 2 * STEEL.density_kg_m3 * h

    def dstar(k):
        x = -1j * om * c * (2 / (ep * h)) / k**2
        return 2 * d1 * (1 + 3 * x / (1 + x))

    k0 = np.array([(m * om**2 / (2 * d1)) ** 0.25 + 0j])
    k, ok = muller_root(lambda k: k**4 * dstar(k) - m * om**2, k0)
    assert ok[0]
    d = dstar(k[0])
    return complex(k[0]), float(-d.imag / d.real)


@pytest.mark.parametrize("c", [1.0e6, 1.0e7, 5.0e7, 2.0e8, 1.0e9])
def test_two_layer_viscous_film_against_ross_kerwin_ungar(c):
    """100 Hz: k h = 0.09, bending wavelength 70 x the thickness (thin-sandwich range)."""
    plate = Plate.uniform(STEEL, 2, Interface("viscous", c_eq_pa_s_per_m=c))
    w = flexural_wave(plate, [100.0], np.array([[c]]))
    assert w.converged[0]
    k_ref, eta_ref = _sandwich_root(100.0, c)
    assert abs(w.wavenumber[0] - k_ref) < 2e-3 * abs(k_ref)
    assert w.wavenumber[0].imag == pytest.approx(k_ref.imag, rel=3e-3)
    if eta_ref < 0.2:  # eta = 2 (c_g/c_p) Im k / Re k is the small-damping loss factor
        assert w.loss_factor[0] == pytest.approx(eta_ref, rel=1.5e-2)


def test_limits_have_no_loss_and_the_optimum_is_frequency_independent():
    plate = Plate.uniform(STEEL, 2, Interface("viscous", c_eq_pa_s_per_m=1.0))
    w = flexural_wave(plate, [200.0, 2000.0], np.full((1, 2), 1.0))
    assert np.all(w.loss_factor < 1e-6) and np.all(w.decay_length > 1e4)
    # the loss peak of the two-layer plate lies within a factor 3 of the impedance estimate
    cs = np.geomspace(1e6, 1e9, 13)
    for f in (100.0, 1000.0):
        eta = [flexural_wave(plate, [f], np.array([[c]])).loss_factor[0] for c in cs]
        c_peak = cs[int(np.nanargmax(eta))]
        assert impedance_optimum(plate) / 3 < c_peak < 3 * impedance_optimum(plate)


def test_root_near_the_exceptional_point_is_found_and_continuous():
    """5 x 0.02 m steel with four films at C = 3.55e7 Pa s/m (~2.5 C_opt; the default map's
    1 um STF film) at 1 kHz: both continuations lose the root with steps of 1.6 and 1.2 in C;
    with 1.02 it is found (k = 7.555 + 5.864i rad/m), is a root (sigma_min of the node
    matrix 1e-16 against 3e-7 at 1 % from it) and moves smoothly with C (1.5-2 % in k per
    1 % in C)."""
    from rmm.design import material_plate
    from rmm.system import smallest_singular_value

    plate = material_plate("steel", 0.02, 5, Interface("viscous", c_eq_pa_s_per_m=1.0))
    c = 3.55e7 * np.array([0.99, 1.0, 1.01])
    fw = flexural_wave(plate, np.full(3, 1000.0), np.tile(c + 0j, (4, 1)))
    assert np.all(fw.converged) and np.all(np.isfinite(fw.loss_factor))
    k = fw.wavenumber
    assert k[1] == pytest.approx(7.555 + 5.864j, rel=2e-3)
    assert np.all(np.abs(np.diff(k)) / np.abs(k[1]) < 0.03)  # continuous in C
    probe = k[1] * np.array([1.0, 1.01, 0.99, 1 + 0.01j, 1 - 0.01j])
    om = np.full(5, 2 * np.pi * 1000.0)
    sv = smallest_singular_value(plate, om, probe, np.full((4, 5), c[1] + 0j))
    assert sv[0] < 1e-6 * sv[1:].min()
