"""Scaled cone-plate cell: its geometry and the torque-stress relation of the cell as built (its
wall spheres and fill: :mod:`stf.geometry.cone_plate_fill`).

Lengths are in units of the small radius a (the packing's unit). The cell, from the plate up:

* **plate**: one layer of glued spheres (radius ``wall_radius``) whose centres lie on the
  plane z = 0, in concentric rings out to ``cone_radius + 2 wall_radius`` (it covers the rim);
* **cone**: one layer of glued spheres whose centres lie on the surface
  z = h(r) = max(r tan(alpha), h_t): the virtual apex touches the plate's centre plane and the
  apex is cut flat at the truncation gap h_t (radius r_t = h_t / tan(alpha)), as in a real
  truncated rheometer cone. Between r_t and R the local rate is uniform, Omega / tan(alpha);
  inside r_t the flat centre is a small parallel-plate cell with rate Omega r / h_t;
* **rim**: a smooth, frictionless cylinder of radius R coaxial with the rotation axis
  (``fix wall/region``, harmonic on the sphere surface: compliant from r = R, stiff from
  R + 1 a, see ``cone_plate.in``). Its force is purely radial, so it carries no torque about the
  axis and no shear traction, and its compliance lets the sample dilate at the rim: the same
  boundary condition as the free (meniscus) surface of a real rheometer, which a ring of
  glued particles (rotating with the cone or fixed to the plate) would not be;
* **suspension**: the species of the periodic packing (radii 1 and 1.4, its number fraction
  of large spheres), as many as give the target solid fraction in the gap, inserted at random
  at 0.75 of their radii and grown to full size by ``cone_plate_fill.in`` (soft repulsion,
  energy minimisation at each growth stage), the same procedure the packing stage uses in
  its periodic box. Carving the periodic packing instead leaves only phi ~ 0.40 in a gap of
  3-5 diameters (the depleted layers at the walls and the rim).

The solid fraction *in the gap* is the suspension volume over the volume between the wall
surfaces (the plane through the tops of the plate's spheres and the cone's centre surface
offset by one wall radius along its normal) inside the rim;
``stf.geometry.cone_plate_fill.core_solid_fraction`` gives the fraction in the core, away from
the walls, for the comparison with the bulk.

Torque-stress relation (exact Newtonian cone-plate flow, docs/micro-cone-plate.md): in
spherical coordinates (theta from the axis) the azimuthal flow u_phi = r sin(theta) w(theta)
between the cone (theta_1 = pi/2 - alpha, w = Omega) and the plate (theta = pi/2, w = 0) obeys
d/dtheta (sin^3 theta dw/dtheta) = 0, so the stress on the plate is tau = eta Omega / I(alpha),
I(alpha) = int_{pi/2-alpha}^{pi/2} csc^3 = (sec(alpha) tan(alpha) + ln(sec(alpha) + tan(alpha)))/2,
and the torque is T = (2 pi / 3) R^3 tau. The nominal rate is therefore gd = Omega / I(alpha)
(-> Omega / tan(alpha) -> Omega / alpha for small angles). The flat truncated centre
(r < r_t) is a parallel-plate cell with plate rate Omega r / h_t; for a locally power-law fluid
(tau ~ gd^n) it carries tau r_t^3 3 q^n / (3 + n) with q = I(alpha) / tan(alpha), so
T = (2 pi / 3) R^3 tau f, f = 1 - (r_t/R)^3 (1 - 3 q^n / (3 + n)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# Atom types of the cone-plate data file.
TYPE_SMALL = 1
TYPE_LARGE = 2
TYPE_PLATE = 3
TYPE_CONE = 4


@dataclass(frozen=True)
class ConePlateCell:
    """Dimensions of the simulated cell, in units of the small radius a.

    ``cone_radius`` R: outer radius of the cone (and of the rim wall);
    ``cone_angle`` alpha in rad; ``truncation_gap`` h_t: distance between the plate's and
    the flat truncated apex's sphere-centre planes; ``wall_radius``/``wall_spacing``: radius
    and centre distance of the glued spheres (the wall roughness).
    """

    cone_radius: float
    cone_angle: float
    truncation_gap: float
    wall_radius: float = 1.0
    wall_spacing: float = 2.0

    def __post_init__(self) -> None:
        if not 0.0 < self.cone_angle < 1.2:
            raise ValueError(f"cone angle {self.cone_angle} rad outside (0, 1.2)")
        if self.truncation_gap <= 2.0 * self.wall_radius:
            raise ValueError("truncation gap must exceed one wall-sphere diameter")
        if self.truncation_radius >= self.cone_radius:
            raise ValueError(
                f"truncation radius {self.truncation_radius:.3g} a >= cone radius "
                f"{self.cone_radius} a: increase the radius or the angle, or reduce the gap"
            )
        if self.wall_spacing < self.wall_radius or self.wall_spacing > 2.2 * self.wall_radius:
            raise ValueError("wall spacing must lie in [wall_radius, 2.2 wall_radius]")

    @property
    def tan_alpha(self) -> float:
        return math.tan(self.cone_angle)

    @property
    def truncation_radius(self) -> float:
        """r_t = h_t / tan(alpha), the radius of the flat truncated centre."""
        return self.truncation_gap / self.tan_alpha

    @property
    def rim_gap(self) -> float:
        """Gap between the wall-centre surfaces at the rim, R tan(alpha)."""
        return self.cone_radius * self.tan_alpha

    @property
    def rim_gap_diameters(self) -> float:
        """Clear gap at the rim between the wall spheres' surfaces, (R tan(alpha) - 2 r_w) / 2,
        in small-sphere diameters 2a: how many suspension layers the rim holds."""
        return (self.rim_gap - 2.0 * self.wall_radius) / 2.0

    def gap(self, r: np.ndarray | float) -> np.ndarray | float:
        """h(r) = max(r tan(alpha), h_t): height of the cone's centre surface above the plate's."""
        return np.maximum(np.asarray(r) * self.tan_alpha, self.truncation_gap)

    def centre_surface_volume(self) -> float:
        """Volume between the two wall-centre surfaces inside r <= R."""
        rt, big_r = self.truncation_radius, self.cone_radius
        return (
            math.pi * rt**2 * self.truncation_gap
            + 2.0 * math.pi * self.tan_alpha * (big_r**3 - rt**3) / 3.0
        )


# ---------------------------------------------------------------- shear field and torque-stress


def csc3_integral(cone_angle: float) -> float:
    """I(alpha) = int_{pi/2-alpha}^{pi/2} csc^3(theta) dtheta = int_0^alpha sec^3.

    Closed form (sec tan + ln(sec + tan)) / 2; I = alpha + alpha^3 / 2 + O(alpha^5).
    """
    sec, tan = 1.0 / math.cos(cone_angle), math.tan(cone_angle)
    return 0.5 * (sec * tan + math.log(sec + tan))


def finite_angle_ratio(cone_angle: float) -> float:
    """q = I(alpha) / tan(alpha): the small-angle rate Omega / tan(alpha) over the exact one.

    1.108 at 0.7 rad, 1.0033 at 0.1 rad; -> 1 + alpha^2 / 6 for small angles.
    """
    if cone_angle == 0.0:
        return 1.0
    return csc3_integral(cone_angle) / math.tan(cone_angle)


def shear_rate_from_omega(omega: float, cone_angle: float) -> float:
    """Nominal rate gd = Omega / I(alpha): the exact Newtonian rate (and stress / eta) at the
    plate (-> Omega / alpha, the study's Eq. 8, for small alpha)."""
    return omega / csc3_integral(cone_angle)


def omega_from_shear_rate(shear_rate: float, cone_angle: float) -> float:
    """Omega = gd I(alpha): the cone's angular velocity for a nominal rate gd."""
    return shear_rate * csc3_integral(cone_angle)


def newtonian_fraction(theta: np.ndarray | float, cone_angle: float) -> np.ndarray | float:
    """xi(theta) = w / Omega of the exact Newtonian flow: int_theta^{pi/2} csc^3 / I(alpha).

    0 on the plate (theta = pi/2), 1 on the cone (theta = pi/2 - alpha), linear in the
    no-slip Newtonian angular velocity, so a slipping profile w / Omega = a + k xi has core
    rate k gd.
    """
    th = np.asarray(theta, dtype=float)
    csc, cot = 1.0 / np.sin(th), np.cos(th) / np.sin(th)
    # int csc^3 = -(csc cot)/2 + ln tan(theta/2)/2, zero at pi/2
    j = 0.5 * csc * cot - 0.5 * np.log(np.tan(0.5 * th))
    return j / csc3_integral(cone_angle)


def gap_fraction(r: np.ndarray, z: np.ndarray, cell: ConePlateCell) -> np.ndarray:
    """xi of a point (cylindrical r, height z): the Newtonian fraction on the conical annulus
    (theta = atan2(r, z)), z / h_t (the parallel-plate profile) over the flat centre; clipped
    to [0, 1]."""
    r, z = np.asarray(r, dtype=float), np.asarray(z, dtype=float)
    theta = np.arctan2(r, np.clip(z, 0.0, None))
    with np.errstate(divide="ignore", invalid="ignore"):
        cone = newtonian_fraction(np.clip(theta, 1e-12, 0.5 * math.pi), cell.cone_angle)
    xi = np.where(r > cell.truncation_radius, cone, z / cell.truncation_gap)
    return np.clip(xi, 0.0, 1.0)


def truncation_factor(
    truncation_radius: float, cone_radius: float, flow_index: float = 1.0, cone_angle: float = 0.0
) -> float:
    """f = 1 - (r_t/R)^3 (1 - 3 q^n / (3 + n)), q = I(alpha)/tan(alpha): T = (2 pi/3) R^3 tau f.

    ``flow_index`` n is the local power-law index of tau(gd) over the centre's rates
    (1: Newtonian, the default); ``cone_angle`` 0 is the small-angle limit q = 1, where
    f = 1 - (r_t/R)^3 n / (3 + n).
    """
    if truncation_radius < 0 or truncation_radius > cone_radius:
        raise ValueError("truncation radius must lie in [0, cone radius]")
    if flow_index < 0:
        raise ValueError("flow index must be >= 0")
    x = truncation_radius / cone_radius
    q = finite_angle_ratio(cone_angle)
    return 1.0 - x**3 * (1.0 - 3.0 * q**flow_index / (3.0 + flow_index))


def stress_from_torque(
    torque: float,
    cone_radius: float,
    truncation_radius: float = 0.0,
    flow_index: float = 1.0,
    cone_angle: float = 0.0,
) -> float:
    """tau = 3 T / (2 pi R^3 f) (the study's Eq. 9 when r_t = 0, at any angle)."""
    f = truncation_factor(truncation_radius, cone_radius, flow_index, cone_angle)
    return 3.0 * torque / (2.0 * math.pi * cone_radius**3 * f)


def cell_stress_from_torque(torque: float, cell: ConePlateCell, flow_index: float = 1.0) -> float:
    """:func:`stress_from_torque` for the simulated cell (its radius, truncation, angle)."""
    return stress_from_torque(
        torque, cell.cone_radius, cell.truncation_radius, flow_index, cell.cone_angle
    )


def cell_torque_from_stress(stress: float, cell: ConePlateCell, flow_index: float = 1.0) -> float:
    """T = (2 pi / 3) R^3 tau f, the inverse of :func:`cell_stress_from_torque`."""
    f = truncation_factor(cell.truncation_radius, cell.cone_radius, flow_index, cell.cone_angle)
    return 2.0 * math.pi * cell.cone_radius**3 * stress * f / 3.0


def plate_shear_rate(r: np.ndarray, omega: float, cell: ConePlateCell) -> np.ndarray:
    """Exact Newtonian rate on the plate: Omega / I(alpha) on the annulus, Omega r / h_t inside."""
    r = np.asarray(r, dtype=float)
    annulus = omega / csc3_integral(cell.cone_angle)
    return np.where(r > cell.truncation_radius, annulus, omega * r / cell.truncation_gap)


def torque_profile_integral(
    stress_of_rate, omega: float, cell: ConePlateCell, n_points: int = 4001
) -> float:
    """T = 2 pi int_0^R r^2 tau(gd(r)) dr on the plate for a given tau(gd), by quadrature
    (test reference; gd(r) = :func:`plate_shear_rate`)."""
    r = np.linspace(0.0, cell.cone_radius, n_points)
    rate = plate_shear_rate(r, omega, cell)
    integrand = r**2 * np.asarray([stress_of_rate(g) for g in rate])
    return float(2.0 * math.pi * np.trapezoid(integrand, r))


def imposed_azimuthal_velocity(r: np.ndarray, z: np.ndarray, omega: float, cell: ConePlateCell):
    """u_theta(r, z) = Omega r z / h(r).

    Omega z / tan(alpha) on the conical annulus, Omega r z / h_t over the truncated centre.
    """
    return omega * np.asarray(r) * np.asarray(z) / cell.gap(r)


def imposed_fluid_spin(
    x: np.ndarray, y: np.ndarray, z: np.ndarray, omega: float, cell: ConePlateCell
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """W = curl(u)/2 of u = Omega r z / h(r) e_theta (Cartesian components).

    curl(u_theta e_theta) = -du_theta/dz e_r + (1/r) d(r u_theta)/dr e_z, hence
    W_r = -Omega r / (2 h) and W_z = Omega z (2 - r h'/h) / (2 h): on the annulus (h = r tan,
    r h'/h = 1) W = Omega/(2 tan(alpha)) (-x/r, -y/r, z/r); over the flat centre (h = h_t)
    W = (-Omega x / (2 h_t), -Omega y / (2 h_t), Omega z / h_t), which at the apex (z = h_t)
    is the cone's own spin Omega e_z.
    """
    x, y, z = (np.asarray(v, dtype=float) for v in (x, y, z))
    r = np.hypot(x, y)
    h = cell.gap(r)
    centre = r * cell.tan_alpha <= cell.truncation_gap
    wz = np.where(centre, omega * z / h, 0.5 * omega * z / h)
    return -0.5 * omega * x / h, -0.5 * omega * y / h, wz
