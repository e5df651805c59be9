"""Layers, interfaces and the plate: the physical description the solver works on.

Conventions (rmm.md): time factor exp(-i w t), spatial factor exp(i k x), z up, layers
1..N from bottom to top, nodes 0..N (node 0 = bottom face). Material damping enters as
complex Lame constants mu* = mu (1 - i eta_m), lambda* = lambda (1 - i eta_m).

Interfaces carry a uniform viscous slip law sigma_xz = C d(Delta u_x)/dt with
Delta = (layer above) - (layer below), i.e. sigma_xz = -i w C Delta u_x; C = inf is a
bonded interface, C = 0 a frictionless slip interface, and an STF interface has
C = eta_eq / h_f with eta_eq found by the equivalent-linear iteration, or the complex
Couette impedance eta q coth(q h_f) of a film with inertia (rmm.film). An STF film on an
oscillatory law (an object with ``complex_viscosity(omega, gamma0)``, e.g.
rheology.oscillatory_law.OscillatoryLaw) has the complex C* = eta*(w, gamma0) / h_f,
eta* = (G'' + i G') / w (Im C* > 0 stores), iterated on its wall strain amplitude gamma0.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from rmm.schema import default

ViscosityLaw = Callable[[np.ndarray], np.ndarray]


class OscillatoryViscosity(Protocol):
    """A film law eta*(w, gamma0) (Pa s, complex, exp(-i w t)) at angular frequencies w and
    wall strain amplitudes gamma0."""

    def complex_viscosity(self, omega: Any, gamma0: Any) -> np.ndarray: ...


INTERFACE_TYPES = ("bonded", "slip", "viscous", "stf", "viscoelastic")


@dataclass(frozen=True)
class Layer:
    """An isotropic elastic layer (SI units)."""

    thickness_m: float
    youngs_modulus_pa: float
    poisson_ratio: float
    density_kg_m3: float
    loss_factor: float = default("layers[].loss_factor")

    def __post_init__(self) -> None:
        if not self.thickness_m > 0:
            raise ValueError(f"layer thickness_m must be > 0, got {self.thickness_m}")
        if not self.youngs_modulus_pa > 0:
            raise ValueError(f"layer youngs_modulus_pa must be > 0, got {self.youngs_modulus_pa}")
        if not -1.0 < self.poisson_ratio < 0.5:
            raise ValueError(f"layer poisson_ratio must be in (-1, 0.5), got {self.poisson_ratio}")
        if not self.density_kg_m3 > 0:
            raise ValueError(f"layer density_kg_m3 must be > 0, got {self.density_kg_m3}")
        if not 0.0 <= self.loss_factor < 1.0:
            raise ValueError(f"layer loss_factor must be in [0, 1), got {self.loss_factor}")

    @property
    def shear_modulus(self) -> float:
        return self.youngs_modulus_pa / (2.0 * (1.0 + self.poisson_ratio))

    @property
    def lame_lambda(self) -> float:
        nu = self.poisson_ratio
        return self.youngs_modulus_pa * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))

    @property
    def mu_c(self) -> complex:
        """Complex shear modulus mu (1 - i eta_m) (exp(-i w t) convention)."""
        return self.shear_modulus * (1.0 - 1j * self.loss_factor)

    @property
    def lambda_c(self) -> complex:
        return self.lame_lambda * (1.0 - 1j * self.loss_factor)

    @property
    def cs(self) -> float:
        return float(np.sqrt(self.shear_modulus / self.density_kg_m3))

    @property
    def cp(self) -> float:
        return float(np.sqrt((self.lame_lambda + 2 * self.shear_modulus) / self.density_kg_m3))

    @property
    def bending_stiffness(self) -> float:
        """Kirchhoff D = E h^3 / (12 (1 - nu^2)) of this layer alone (N m)."""
        nu = self.poisson_ratio
        return self.youngs_modulus_pa * self.thickness_m**3 / (12.0 * (1.0 - nu**2))

    def key(self) -> tuple[float, ...]:
        return (
            self.thickness_m,
            self.youngs_modulus_pa,
            self.poisson_ratio,
            self.density_kg_m3,
            self.loss_factor,
        )


@dataclass(frozen=True)
class Interface:
    """An interface between two layers.

    kind: ``bonded`` (C = inf), ``slip`` (C = 0), ``viscous`` (fixed C = c_eq_pa_s_per_m,
    real or complex), ``stf`` (C = eta_eq / film_thickness_m, eta_eq found by the
    equivalent-linear iteration) or ``viscoelastic`` (a thin shear layer of complex modulus
    G* = shear_modulus_pa (1 - i shear_loss_factor), frequency independent: sigma_xz =
    G* Delta u_x / h_f = -i w C Delta u_x, so C(w) = G* / (-i w h_f), Re C > 0; the
    constrained-layer polymer of Ross, Kerwin & Ungar). An stf film with
    ``film_density_kg_m3`` has the inertial (oscillating Couette) impedance
    C = eta q coth(q h_f) instead (rmm.film). An stf ``law`` is a callable eta(gd) (the
    steady law) or an ``OscillatoryViscosity`` (``oscillatory``: C* = eta*(w, gamma0) / h_f).
    """

    kind: str = "bonded"
    c_eq_pa_s_per_m: complex | None = None
    film_thickness_m: float | None = None
    law: ViscosityLaw | OscillatoryViscosity | None = field(default=None, compare=False)
    law_name: str = ""
    film_density_kg_m3: float | None = None
    shear_modulus_pa: float | None = None
    shear_loss_factor: float | None = None  # required for viscoelastic (no default here)

    def __post_init__(self) -> None:
        if self.kind not in INTERFACE_TYPES:
            raise ValueError(f"interface type must be one of {INTERFACE_TYPES}, got {self.kind!r}")
        if self.kind == "viscous" and not (
            self.c_eq_pa_s_per_m is not None and np.real(self.c_eq_pa_s_per_m) >= 0
        ):
            raise ValueError("a viscous interface needs c_eq_pa_s_per_m with Re >= 0")
        if self.film_density_kg_m3 is not None and not self.film_density_kg_m3 > 0:
            raise ValueError("film_density_kg_m3 must be > 0 or None")
        if self.kind == "stf":
            if not (self.film_thickness_m is not None and self.film_thickness_m > 0):
                raise ValueError("an stf interface needs film_thickness_m > 0")
            if self.law is None or not (callable(self.law) or self.oscillatory):
                raise ValueError(
                    "an stf interface needs a callable law eta(gd) or an oscillatory law"
                )
        if self.kind == "viscoelastic" and not (
            (self.film_thickness_m or 0) > 0
            and (self.shear_modulus_pa or 0) > 0
            and self.shear_loss_factor is not None
            and self.shear_loss_factor >= 0
        ):
            raise ValueError(
                "a viscoelastic interface needs film_thickness_m > 0, shear_modulus_pa > 0 "
                "and shear_loss_factor >= 0"
            )

    def c_at(self, omega: np.ndarray) -> np.ndarray:
        """C(w) of a non-STF interface at (complex) frequencies ``omega``: the fixed C, or
        G* / (-i w h_f) of a viscoelastic layer."""
        om = np.asarray(omega)
        if self.kind != "viscoelastic":
            return np.full(om.shape, self.fixed_c())
        assert self.shear_modulus_pa is not None and self.film_thickness_m is not None
        assert self.shear_loss_factor is not None
        g = self.shear_modulus_pa * (1.0 - 1j * self.shear_loss_factor)
        return g / (-1j * om * self.film_thickness_m)

    def fixed_c(self) -> complex:
        """C of a non-STF interface (inf bonded, 0 slip; a viscoelastic layer: its w -> 0
        limit, inf, as C(w) = G* / (-i w h_f))."""
        if self.kind in ("bonded", "viscoelastic"):
            return np.inf
        if self.kind == "slip":
            return 0.0
        if self.kind == "viscous":
            c = complex(self.c_eq_pa_s_per_m)
            return c.real if c.imag == 0 else c
        raise ValueError("an stf interface has no fixed C")

    @property
    def oscillatory(self) -> bool:
        """An stf film on an oscillatory law eta*(w, gamma0)."""
        return self.kind == "stf" and hasattr(self.law, "complex_viscosity")

    def c_from_viscosity(self, eta: np.ndarray, omega: np.ndarray) -> np.ndarray:
        """STF: C = eta / h_f, or the Couette impedance eta q coth(q h_f) with film inertia
        (eta complex for a viscoelastic film: eta* = (G'' + i G') / w)."""
        assert self.film_thickness_m is not None
        eta = np.asarray(eta)
        eta = eta.astype(complex) if np.iscomplexobj(eta) else eta.astype(float)
        if self.film_density_kg_m3 is None:
            return eta / self.film_thickness_m
        from rmm.film import couette_impedance

        return couette_impedance(omega, self.film_thickness_m, self.film_density_kg_m3, eta)

    def complex_viscosity(self, omega: np.ndarray, strain: np.ndarray) -> np.ndarray:
        """Oscillatory STF: eta*(w, gamma0) of the film's law (Pa s, complex); ValueError if
        Re eta* <= 0 or not finite (an active or a garbage film)."""
        assert self.oscillatory
        eta = np.asarray(self.law.complex_viscosity(omega, strain), dtype=complex)
        bad = ~(np.isfinite(eta) & (eta.real > 0))
        if np.any(bad):
            i = np.flatnonzero(bad)[0]
            raise ValueError(
                f"oscillatory stf law {self.law_name or 'eta*'!r} returned eta* = "
                f"{eta.ravel()[i]:.4g} Pa s; Re eta* must be finite and > 0"
            )
        return eta

    def viscosity(self, rate: np.ndarray) -> np.ndarray:
        """STF: eta(gd) of the film's law (Pa s); ValueError if the law gives eta <= 0 or NaN
        (a negative C would be an active film, NaN a silent garbage result)."""
        assert self.law is not None
        if self.oscillatory:
            raise ValueError(
                f"stf law {self.law_name or 'eta*'!r} is an oscillatory law eta*(w, gamma0): "
                "it has no steady viscosity eta(gd) (a blast or a Newtonian reference needs one)"
            )
        rate = np.asarray(rate, dtype=float)
        eta = np.asarray(self.law(rate), dtype=float)
        bad = ~(np.isfinite(eta) & (eta > 0))
        if np.any(bad):
            i = np.flatnonzero(np.broadcast_to(bad, eta.shape))[0]
            g = np.broadcast_to(rate, eta.shape).ravel()[i]
            raise ValueError(
                f"stf law {self.law_name or 'eta(gd)'!r} returned eta = {eta.ravel()[i]:.4g} Pa s "
                f"at shear rate {g:.4g} 1/s; a viscosity must be finite and > 0"
            )
        return eta

    def c_from_rate(self, rate: np.ndarray) -> np.ndarray:
        """STF: C = eta(gd) / h_f (Pa s / m), the law checked by ``viscosity``."""
        assert self.film_thickness_m is not None
        return self.viscosity(rate) / self.film_thickness_m


@dataclass(frozen=True)
class Plate:
    """An N-layer plate (layers bottom to top) with N - 1 interfaces."""

    layers: tuple[Layer, ...]
    interfaces: tuple[Interface, ...]

    def __post_init__(self) -> None:
        if len(self.layers) < 1:
            raise ValueError("a plate needs at least one layer")
        if len(self.interfaces) != len(self.layers) - 1:
            raise ValueError(
                f"{len(self.layers)} layers need {len(self.layers) - 1} interfaces, "
                f"got {len(self.interfaces)}"
            )

    @classmethod
    def uniform(cls, layer: Layer, n: int, interface: Interface | None = None) -> Plate:
        """n identical layers with identical interfaces (bonded by default)."""
        iface = interface or Interface("bonded")
        return cls(tuple([layer] * n), tuple([iface] * (n - 1)))

    @classmethod
    def from_lists(cls, layers: Sequence[Layer], interfaces: Sequence[Interface]) -> Plate:
        return cls(tuple(layers), tuple(interfaces))

    @property
    def n_layers(self) -> int:
        return len(self.layers)

    @property
    def thickness(self) -> float:
        return float(sum(layer.thickness_m for layer in self.layers))

    @property
    def mass_per_area(self) -> float:
        return float(sum(layer.thickness_m * layer.density_kg_m3 for layer in self.layers))

    @property
    def interface_heights(self) -> np.ndarray:
        """z of nodes 1..N-1 above the bottom face (m)."""
        return np.cumsum([layer.thickness_m for layer in self.layers])[:-1]

    def bending_stiffness_bonded(self) -> float:
        """Kirchhoff D of the bonded stack about its neutral axis (N m)."""
        z = np.concatenate([[0.0], np.cumsum([lay.thickness_m for lay in self.layers])])
        ex = [lay.youngs_modulus_pa / (1 - lay.poisson_ratio**2) for lay in self.layers]
        a = sum(e * (z[i + 1] - z[i]) for i, e in enumerate(ex))
        b = sum(e * (z[i + 1] ** 2 - z[i] ** 2) / 2 for i, e in enumerate(ex))
        c = sum(e * (z[i + 1] ** 3 - z[i] ** 3) / 3 for i, e in enumerate(ex))
        return float(c - b * b / a)

    def bending_stiffness_slipping(self) -> float:
        """Kirchhoff D of the fully slipping stack: the sum of the layers' own D (N m)."""
        return float(sum(lay.bending_stiffness for lay in self.layers))

    def interface_c(self) -> np.ndarray:
        """C of every interface for fixed (non-STF) interfaces; NaN where STF (complex
        only if a viscous interface has a complex C)."""
        c = np.array([np.nan if i.kind == "stf" else i.fixed_c() for i in self.interfaces])
        return c if np.any(np.imag(c) != 0) else np.real(c).astype(float)
