"""Two spheres in oscillatory squeeze under the lubricate/stf plugin: a particle case of the
oscillatory analysis with a closed-form answer (docs/oscillatory.md, Checks).

Sphere 1 is held at rest; sphere 2 (another radius) moves along the line of centres by
``fix move wiggle``, so the gap is h(t) = h0 + A sin(omega t) and its rate of change
A omega cos(omega t). The squeeze resistance C(h) = 6 pi eta a*^2 / h (a* = a1 a2 / (a1 + a2);
plugins/lubricate_stf/README.md) pulls sphere 1 after sphere 2 with

    F(t) = C(h(t)) A omega cos(omega t) = 6 pi eta a*^2 A omega cos(theta) / (h0 + A sin(theta)).

Projected on sin(theta) and cos(theta) as the oscillatory analysis projects the stress on the
strain (stf.run.oscillatory_analysis.cycle_moduli, with the displacement amplitude A in place of
gamma0), the in-phase ("storage") part vanishes at every amplitude (theta -> pi - theta flips
cos and keeps sin), and the out-of-phase ("loss") part is

    G'' = (omega C0 h0 / pi) int_0^2pi cos^2 / (h0 + A sin) dtheta
        = 2 omega C0 h0 (h0 - sqrt(h0^2 - A^2)) / A^2,     C0 = C(h0),

with int_0^2pi cos^2(t) / (a + b sin t) dt = 2 pi (a - sqrt(a^2 - b^2)) / b^2 (a > |b|), which
tends to omega C0 (a dashpot) as A / h0 -> 0. The third harmonic of the closed form (spectral
quadrature) is the nonlinearity I3/I1, which a wrong resistance law C(h) would change; a wrong
phase shows in the storage part (I3/I1, a ratio of magnitudes, does not see it).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from plugin_helpers import run_plugin_input

from stf.run.oscillatory_analysis import cycle_moduli

ETA = 1.0 / (6.0 * math.pi)  # the project's reduced fluid viscosity
A1, A2 = 1.0, 1.4  # unequal radii: the resistance scales with a*^2, not a_m^2
HMIN, HMAX = 0.005, 0.3  # fractions of a_m; every gap of the cycle (>= 0.01 a_m) lies between
PERIOD, STEPS_PER_CYCLE, SAMPLES = 1.0, 2000, 50  # the motion and the sampling
CYCLES = 3  # the first is dropped: samples then start at theta = 0


def closed_form(h0: float, amplitude: float) -> tuple[float, float, float]:
    """(storage, loss, I3/I1) of F(t) per unit amplitude, from the formulas above."""
    rstar = A1 * A2 / (A1 + A2)
    omega = 2.0 * math.pi / PERIOD
    c0 = 6.0 * math.pi * ETA * rstar**2 / h0
    loss = 2.0 * omega * c0 * h0 * (h0 - math.sqrt(h0**2 - amplitude**2)) / amplitude**2
    theta = 2.0 * math.pi * np.arange(4096) / 4096  # spectral: the integrand is smooth, periodic
    force = c0 * h0 * amplitude * omega * np.cos(theta) / (h0 + amplitude * np.sin(theta))
    third = 2.0 / theta.size * np.abs(np.sum(force * np.exp(-3j * theta)))
    first = 2.0 / theta.size * np.abs(np.sum(force * np.exp(-1j * theta)))
    return 0.0, loss, third / first


def squeeze_run(plugin_so, tmp_path, h0: float, amplitude: float) -> np.ndarray:
    """The x force on the resting sphere at SAMPLES phases a cycle over CYCLES cycles."""
    dt = PERIOD / STEPS_PER_CYCLE
    every = STEPS_PER_CYCLE // SAMPLES
    body = f"""
region box block -10 10 -10 10 -10 10
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single {A1 + A2 + h0!r} 0 0
set atom 1 diameter {2 * A1}
set atom 2 diameter {2 * A2}
set type 1 density 1.0
velocity all set 0 0 0
comm_modify vel yes
pair_style lubricate/stf {ETA!r} {HMIN} {HMAX}
pair_coeff * *
group mover id 2
fix wiggle mover move wiggle {amplitude!r} 0 0 {PERIOD!r}
variable f1 equal fx[1]
variable x2 equal x[2]
variable n equal step
fix out all print {every} "${{n}} ${{x2}} ${{f1}}" file force.txt screen no
timestep {dt!r}
run {CYCLES * STEPS_PER_CYCLE}
"""
    run_plugin_input(body, plugin_so, tmp_path, name="squeeze_wiggle", dump=False)
    step, x2, force = np.loadtxt(tmp_path / "force.txt", comments="#", unpack=True)
    # the motion is the imposed one (sphere 2 at rest at t = 0: theta = 2 pi step / period)
    theta = 2.0 * math.pi * step / STEPS_PER_CYCLE
    np.testing.assert_allclose(x2 - (A1 + A2 + h0), amplitude * np.sin(theta), atol=1e-12)
    whole = step >= STEPS_PER_CYCLE  # from theta = 2 pi on: every cycle starts at theta = 0
    return force[whole][: (CYCLES - 1) * SAMPLES]


@pytest.mark.parametrize("amplitude_over_gap", [0.01, 0.5, 0.9])
def test_oscillatory_squeeze_has_the_closed_form_moduli(plugin_so, tmp_path, amplitude_over_gap):
    """Loss part to 1e-7, no storage part, and the closed form's I3/I1 (2.5e-5 to 0.39 over the
    three amplitudes), cycle after cycle."""
    h0 = 0.1 * 0.5 * (A1 + A2)  # a tenth of a_m: the cycle's gaps stay in (hmin, hmax) a_m
    amplitude = amplitude_over_gap * h0
    force = squeeze_run(plugin_so, tmp_path, h0, amplitude)
    moduli = cycle_moduli(force, amplitude, SAMPLES)
    storage, loss, i3 = closed_form(h0, amplitude)
    # SAMPLES points a cycle resolve harmonics below SAMPLES / 2 exactly; the higher ones of
    # this force (geometric, ratio (A / h0) / (1 + sqrt(1 - (A / h0)^2)) <= 0.63) alias < 1e-9
    np.testing.assert_allclose(moduli.loss, loss, rtol=1e-7)
    np.testing.assert_allclose(moduli.storage, storage, atol=1e-7 * loss)
    np.testing.assert_allclose(moduli.i3_over_i1, i3, rtol=1e-5, atol=1e-9)
    if amplitude_over_gap < 0.05:  # the small-amplitude limit: a dashpot of C(h0)
        rstar = A1 * A2 / (A1 + A2)
        dashpot = 2.0 * math.pi / PERIOD * 6.0 * math.pi * ETA * rstar**2 / h0
        assert abs(moduli.loss.mean() / dashpot - 1.0) < 1e-4
    else:  # the 1/h resistance makes the response nonlinear: a wrong closed form would miss
        assert i3 > 0.02
