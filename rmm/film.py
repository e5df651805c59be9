"""Film physics of a viscous or shear-thickening interface layer (time factor exp(-i w t)).

- Oscillating Couette layer (Stokes' second problem in a gap): a film of thickness h,
  density rho and viscosity eta between a fixed wall (z = 0) and a wall moving at
  V exp(-i w t) (z = h). Momentum rho dv/dt = eta d2v/dz2 gives v'' = q^2 v with
  q^2 = -i w rho / eta (Re q > 0), v = V sinh(q z) / sinh(q h), and the traction the moving
  wall must apply per unit slip velocity is

      Z = eta q coth(q h)                                  (Pa s / m)

  Limits: q h -> 0: Z = eta/h - i w rho h/3 + O(h^3) (Couette, plus a third of the film's
  mass moving with the wall); q h -> inf: Z = eta q = sqrt(-i w rho eta) = (1 - i)
  sqrt(w rho eta / 2) (a Stokes layer of penetration depth delta = sqrt(2 eta / (rho w))
  on the wall). Re Z > 0 dissipates, Im Z < 0 is inertia. The plate's interface law
  sigma_xz = C d(Delta u_x)/dt takes C = Z (complex).
- Energy-equivalent C of a nonlinear film: for a slip rate gd(x, t) = gd_a(x) |cos w t|
  the film dissipates <eta(gd) gd^2> h_f per unit area (mean over the cycle and the
  interface); the linear film that dissipates the same mean power has
  C = <eta(gd) gd^2> / (h_f <gd^2>), i.e. eta averaged with the dissipation weight gd^2.
- Strain amplitude gamma_a = |Delta u_x| / h_f = gd_a / w. A suspension needs a finite
  strain to build the contact network that thickens it; below ``threshold_strain`` the
  film is taken to stay on its low-rate (low-stress) branch eta_low.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

#: Gauss-Legendre nodes over a quarter cycle for the cycle average
_CYCLE_NODES = 24


def penetration_depth(omega: np.ndarray, density: float, viscosity: np.ndarray) -> np.ndarray:
    """Viscous penetration depth delta = sqrt(2 eta / (rho w)) (m) (Stokes' second problem)."""
    return np.sqrt(2.0 * np.asarray(viscosity) / (density * np.abs(np.asarray(omega))))


def couette_impedance(
    omega: np.ndarray, thickness: float, density: float, viscosity: np.ndarray
) -> np.ndarray:
    """Z = eta q coth(q h), q = sqrt(-i w rho / eta) (Re q > 0): traction per unit slip
    velocity of an oscillating Couette film (one wall fixed, one moving), Pa s / m.

    omega may be complex (the blast's shifted synthesis frequencies w + i eps: Z there is
    the causal film's transfer function); so may the viscosity (a linear viscoelastic film,
    eta* = (G'' + i G') / w: the same momentum balance with eta* in place of eta). Series
    for |q h| < 1e-3 (Z = eta/h + eta q^2 h / 3), eta q for Re(q h) > 20."""
    om = np.asarray(omega)
    eta = np.asarray(viscosity)
    eta = eta.astype(complex) if np.iscomplexobj(eta) else eta.astype(float)
    q = np.sqrt(-1j * om * density / eta)
    q = np.where(q.real < 0, -q, q)
    qh = q * thickness
    small = np.abs(qh) < 1e-3
    big = qh.real > 20.0
    safe = np.where(small | big, 1.0, qh)
    exact = eta * q / np.tanh(safe)
    series = eta / thickness + eta * q * q * thickness / 3.0
    return np.where(small, series, np.where(big, eta * q, exact))


def suspension_density(phi: float, particle_density: float, fluid_density: float) -> float:
    """Mixture density phi rho_p + (1 - phi) rho_f (kg/m^3)."""
    return phi * particle_density + (1.0 - phi) * fluid_density


def _cycle_nodes() -> tuple[np.ndarray, np.ndarray]:
    """|cos(theta)| at Gauss nodes on [0, pi/2] with weights normalised to a mean."""
    x, w = np.polynomial.legendre.leggauss(_CYCLE_NODES)
    theta = 0.25 * np.pi * (x + 1.0)
    return np.cos(theta), 0.5 * w


def energy_equivalent_viscosity(
    law: Callable[[np.ndarray], np.ndarray],
    x: np.ndarray,
    rate_amplitude: np.ndarray,
    omega: np.ndarray | float,
    eta_low: float,
    threshold_strain: float | None = None,
) -> np.ndarray:
    """eta_eq = <eta(gd) gd^2> / <gd^2> over the cycle and 0 <= x <= X (trapezoid in x).

    rate_amplitude: gd_a(..., x) (1/s), any leading shape; omega broadcasts against the
    leading shape. Where the strain amplitude gd_a / w is below ``threshold_strain`` the
    local viscosity is eta_low. Returns eta_eq (leading shape); eta_low where gd_a = 0."""
    ga = np.asarray(rate_amplitude, dtype=float)
    c, wc = _cycle_nodes()
    g = ga[..., None] * c  # (..., X, cycle)
    eta = np.asarray(law(g.ravel()), dtype=float).reshape(g.shape)
    if threshold_strain is not None:
        om = np.abs(np.asarray(omega, dtype=float))
        strain = ga / np.reshape(om, np.shape(om) + (1,) * (ga.ndim - np.ndim(om)))
        eta = np.where((strain < threshold_strain)[..., None], eta_low, eta)
    num = np.trapezoid(np.sum(wc * eta * g * g, axis=-1), x, axis=-1)
    den = np.trapezoid(np.sum(wc * g * g, axis=-1), x, axis=-1)
    return np.where(den > 0, num / np.where(den > 0, den, 1.0), eta_low)


def wall_rate_factor(impedance: np.ndarray, thickness: float, viscosity: np.ndarray) -> np.ndarray:
    """Wall shear rate of the film over its mean rate |Delta v| / h: the profile
    v = V sinh(q z) / sinh(q h) has dv/dz = V q cosh(q z) / sinh(q h), largest in modulus at
    the moving wall z = h (|cosh(q z)|^2 = cosh^2(z/d) - sin^2(z/d) grows with z), where the
    wall traction eta dv/dz = Z V gives |dv/dz| = |Z| |V| / eta, i.e. the factor
    |Z| h / eta = |q h coth(q h)|: 1 for a Couette film (Z = eta / h, delta >> h), ~ sqrt(2)
    h / delta once the Stokes layer of depth delta is thinner than the film. A complex
    (viscoelastic) eta* enters by its modulus: |dv/dz| = |Z| |V| / |eta*|."""
    return np.abs(np.asarray(impedance)) * thickness / np.abs(np.asarray(viscosity))
