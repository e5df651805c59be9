"""The oscillatory film law: the complex viscosity eta*(omega, gamma0) of the periodic cell's
oscillatory table (results/fit/oscillatory_law.json, written by rheology.oscillatory_export),
read by the plate's STF films (rmm.response) instead of the steady law eta(gd)::

    law = rheology.oscillatory_law.load_oscillatory_law("results/fit/oscillatory_law.json")
    law.complex_viscosity(2 * np.pi * 1000.0, 1e-3)   # Pa s, complex
    law.complex_viscosity_error(2 * np.pi * 1000.0, 1e-3)  # (sd of Re, sd of Im), Pa s

**Sign convention** (the plate's time factor exp(-i w t), rmm.plate). The strain
gamma(t) = Re(gamma_hat e^{-i w t}) gives the first-harmonic stress sigma = G* gamma with
G* = G' - i G'' (the stress leads the strain; G' in phase with it, G'' with the rate, the
table's definitions). A film of thickness h whose wall strain is Delta u / h has the traction
sigma = G* Delta u / h = C d(Delta u)/dt = -i w C Delta u, so

    C* = eta* / h,    eta* = i G* / w = (G'' + i G') / w:

Re eta* = eta' = G''/w dissipates, Im eta* = G'/w > 0 stores (the viscoelastic interface's
C = G'(1 - i eta_loss) / (-i w h) is the same with a frequency-independent G*; the film's
inertia enters with Im C < 0, rmm.film).

**Interpolation**: over the grid of frequencies x strain amplitudes of one (phi, state), the
magnitude log|G*| and the loss angle delta = atan2(G'', G') (0 elastic, pi/2 viscous) are
bilinear in (log w, log gamma0). A power law in either variable and a constant loss angle are
reproduced exactly; a purely viscous (G' = 0) or purely elastic (G'' = 0) grid stays so.

**Outside the grid**: gamma0 is clamped to [smallest, largest] amplitude (G' and G'' held):
below the smallest the response is the linear regime's, which by definition does not depend
on gamma0 (the plate's unit-load films, ~1e-8, lie far below any simulated amplitude; the
stage's checks place the linear regime at gamma0 <= 0.01, docs/oscillatory.md); above the
largest the last measured amplitude is held. Each clamp is said once per process (INFO of
the ``rheology.oscillatory_law`` logger). A frequency outside ``frequency_range_hz`` is
refused (ValueError): no continuation in w is right for both parts (a viscous G'' grows as
w, an elastic G' stays put), so the law is not extrapolated in frequency.

**Uncertainty**: the table's standard errors of G' and G'' at the grid nodes, interpolated
with the same bilinear weights (linear in the errors: neighbouring nodes taken as fully
correlated, an upper bound) and divided by w: ``complex_viscosity_error``. ``shifted_laws``
gives, for G' and for G'', the laws of the modulus moved by + and - its error at every node
(the same correlation; - is None where it would make G'' <= 0), for a linearised propagation
of the two errors to a plate output.

JSON keys: ``model`` = ``oscillatory``; ``selected`` {phi, state}: the law the plate reads;
``laws``: one entry per (phi, state) with ``frequencies_hz`` [F], ``strain_amplitudes`` [A],
``frequency_range_hz`` and ``strain_amplitude_range`` [lo, hi], ``storage_modulus_pa``,
``loss_modulus_pa``, ``storage_modulus_err_pa``, ``loss_modulus_err_pa`` (F x A lists),
``i3_over_i1``, ``stationary`` (F x A); provenance (``data_file``, ``data_sha256``).
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from rheology.law import read_law_json

MODEL = "oscillatory"
#: relative slack of the frequency range (a grid frequency given with 8 digits)
_RANGE_SLACK = 1e-9
GRID_KEYS = ("storage_modulus_pa", "loss_modulus_pa", "storage_modulus_err_pa",
             "loss_modulus_err_pa")  # fmt: skip

log = logging.getLogger(__name__)
_said_clamped: set[tuple[float, str, str]] = set()


def _pair(entry: Mapping[str, Any], key: str, what: str) -> tuple[float, float]:
    value = entry.get(key)
    if not (isinstance(value, (list, tuple)) and len(value) == 2):
        raise ValueError(f"oscillatory law ({what}) has no {key!r} [lo, hi]")
    lo, hi = float(value[0]), float(value[1])
    if not 0 < lo <= hi:
        raise ValueError(f"oscillatory law ({what}) {key} = {list(value)} is not 0 < lo <= hi")
    return lo, hi


def _axis(entry: Mapping[str, Any], key: str, what: str) -> np.ndarray:
    axis = np.asarray(entry.get(key, []), dtype=float)
    if axis.ndim != 1 or axis.size == 0 or np.any(axis <= 0) or np.any(np.diff(axis) <= 0):
        raise ValueError(f"oscillatory law ({what}) {key} must be a rising list of numbers > 0")
    return axis


class OscillatoryLaw:
    """eta*(w, gamma0) of one (phi, state) entry of an oscillatory law; see the module
    docstring. ``phi``/``state`` None: the law's ``selected`` entry."""

    def __init__(
        self, d: Mapping[str, Any], phi: float | None = None, state: str | None = None
    ) -> None:
        if not isinstance(d, Mapping) or d.get("model") != MODEL:
            raise ValueError(f"an oscillatory law needs model = {MODEL!r}")
        sel = d.get("selected") or {}
        phi = sel.get("phi") if phi is None else phi
        state = sel.get("state") if state is None else state
        entry = next(
            (
                e
                for e in d.get("laws") or []
                if e.get("state") == state and abs(float(e.get("phi", -1)) - float(phi)) < 1e-6
            ),
            None,
        )
        if entry is None:
            raise ValueError(f"oscillatory law has no entry for phi = {phi}, state = {state!r}")
        what = f"phi {phi:g}, {state}"
        self.phi, self.state = float(phi), str(state)
        self.frequency_range_hz = _pair(entry, "frequency_range_hz", what)
        self.strain_amplitude_range = _pair(entry, "strain_amplitude_range", what)
        self.frequencies_hz = _axis(entry, "frequencies_hz", what)
        self.strain_amplitudes = _axis(entry, "strain_amplitudes", what)
        if not np.allclose(
            (self.frequencies_hz[0], self.frequencies_hz[-1]), self.frequency_range_hz
        ):
            raise ValueError(f"oscillatory law ({what}) frequency_range_hz is not its grid's")
        shape = (self.frequencies_hz.size, self.strain_amplitudes.size)
        grids = {}
        for key in GRID_KEYS:
            grids[key] = np.asarray(entry.get(key, []), dtype=float)
            if grids[key].shape != shape or not np.all(np.isfinite(grids[key])):
                raise ValueError(
                    f"oscillatory law ({what}) {key} must be a finite {shape[0]} x {shape[1]} list"
                )
        g1, g2 = grids["storage_modulus_pa"], grids["loss_modulus_pa"]
        if np.any(g2 <= 0):
            raise ValueError(f"oscillatory law ({what}) has loss_modulus_pa <= 0 (an active film)")
        for key in ("storage_modulus_err_pa", "loss_modulus_err_pa"):
            if np.any(grids[key] < 0):
                raise ValueError(f"oscillatory law ({what}) has {key} < 0 (an error is >= 0)")
        self.storage_modulus_pa, self.loss_modulus_pa = g1, g2
        self.storage_err_pa = grids["storage_modulus_err_pa"]
        self.loss_err_pa = grids["loss_modulus_err_pa"]
        self._log_mod = np.log(np.hypot(g1, g2))
        self._angle = np.arctan2(g2, g1)
        self._lf = np.log(2 * np.pi * self.frequencies_hz)
        self._la = np.log(self.strain_amplitudes)
        self._entry = dict(entry)
        self.metadata: dict[str, Any] = dict(d)

    def shifted_laws(self) -> list[tuple[OscillatoryLaw, OscillatoryLaw | None]]:
        """[(G' + its error, G' - its error), (G'' + its error, G'' - its error)]: each grid
        moved by one standard error at every node (nodes fully correlated, as
        ``complex_viscosity_error``); a minus law is None where G'' - error <= 0 somewhere."""
        out = []
        for key, err in (("storage_modulus_pa", self.storage_err_pa),
                         ("loss_modulus_pa", self.loss_err_pa)):  # fmt: skip
            pair = []
            for sign in (1.0, -1.0):
                grid = np.asarray(self._entry[key], dtype=float) + sign * err
                if key == "loss_modulus_pa" and np.any(grid <= 0):
                    pair.append(None)
                    continue
                entry = {**self._entry, key: grid.tolist()}
                d = {"model": MODEL, "selected": {"phi": self.phi, "state": self.state},
                     "laws": [entry]}  # fmt: skip
                pair.append(OscillatoryLaw(d))
            out.append((pair[0], pair[1]))
        return out

    def _weights(self, omega: Any, gamma0: Any):
        """Bilinear weights of (w, gamma0) on the grid: (i0, i1, u) in w, (j0, j1, v) in
        gamma0, arrays of the broadcast shape; gamma0 clamped, w outside refused."""
        om = np.abs(np.asarray(omega, dtype=float))
        ga = np.abs(np.asarray(gamma0, dtype=float))
        om, ga = np.broadcast_arrays(om, ga)
        f = om / (2 * np.pi)
        lo, hi = self.frequency_range_hz
        outside = (f < lo * (1 - _RANGE_SLACK)) | (f > hi * (1 + _RANGE_SLACK))
        if np.any(outside):
            bad = float(f[outside].flat[0])
            raise ValueError(
                f"oscillatory law (phi {self.phi:g}, {self.state}) evaluated at {bad:g} Hz, "
                f"outside its frequency_range_hz [{lo:g}, {hi:g}] (not extrapolated in frequency)"
            )
        if np.any(np.isnan(ga)):
            raise ValueError("strain amplitude contains NaN")
        self._say_clamped(ga)
        i0, i1, u = _cell(self._lf, np.log(np.maximum(om, 1e-300)))
        j0, j1, v = _cell(self._la, np.log(np.maximum(ga, 1e-300)))
        return i0, i1, u, j0, j1, v

    def _say_clamped(self, ga: np.ndarray) -> None:
        lo, hi = self.strain_amplitude_range
        for side, hit, edge in (("below", ga < lo, lo), ("above", ga > hi, hi)):
            key = (self.phi, self.state, side)
            if np.any(hit) and key not in _said_clamped:
                _said_clamped.add(key)
                log.info(
                    "oscillatory law (phi %g, %s) evaluated %s its strain amplitudes [%g, %g] "
                    "(e.g. %g): G', G'' at %g used there (said once)",
                    self.phi, self.state, side, lo, hi, float(ga[hit].flat[0]), edge,
                )  # fmt: skip

    def _bilinear(self, grid: np.ndarray, w: tuple) -> np.ndarray:
        i0, i1, u, j0, j1, v = w
        return (1 - u) * ((1 - v) * grid[i0, j0] + v * grid[i0, j1]) + u * (
            (1 - v) * grid[i1, j0] + v * grid[i1, j1]
        )

    def moduli(self, omega: Any, gamma0: Any) -> tuple[np.ndarray, np.ndarray]:
        """(G', G'') in Pa at angular frequencies ``omega`` (rad/s) and strain amplitudes."""
        w = self._weights(omega, gamma0)
        mod = np.exp(self._bilinear(self._log_mod, w))
        angle = self._bilinear(self._angle, w)
        return mod * np.cos(angle), mod * np.sin(angle)

    def complex_viscosity(self, omega: Any, gamma0: Any) -> np.ndarray:
        """eta* = (G'' + i G') / w (Pa s) under exp(-i w t)."""
        g1, g2 = self.moduli(omega, gamma0)
        return (g2 + 1j * g1) / np.abs(np.asarray(omega, dtype=float))

    def complex_viscosity_error(self, omega: Any, gamma0: Any) -> tuple[np.ndarray, np.ndarray]:
        """Standard errors (Pa s) of Re eta* = G''/w and Im eta* = G'/w."""
        w = self._weights(omega, gamma0)
        om = np.abs(np.asarray(omega, dtype=float))
        return self._bilinear(self.loss_err_pa, w) / om, self._bilinear(self.storage_err_pa, w) / om

    def covers(self, frequency_hz: Any) -> np.ndarray:
        """True where a frequency (Hz) lies inside the law's frequency range."""
        f = np.asarray(frequency_hz, dtype=float)
        lo, hi = self.frequency_range_hz
        return (f >= lo * (1 - _RANGE_SLACK)) & (f <= hi * (1 + _RANGE_SLACK))

    def __repr__(self) -> str:
        lo, hi = self.frequency_range_hz
        return f"OscillatoryLaw(phi {self.phi:g}, {self.state}: {lo:g}-{hi:g} Hz)"


def _cell(nodes: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lower and upper node index and the weight of the upper one for x clamped to the nodes
    (one node: weight 0)."""
    if nodes.size == 1:
        zero = np.zeros(x.shape, dtype=int)
        return zero, zero, np.zeros(x.shape)
    xc = np.clip(x, nodes[0], nodes[-1])
    i1 = np.clip(np.searchsorted(nodes, xc, side="right"), 1, nodes.size - 1)
    i0 = i1 - 1
    u = (xc - nodes[i0]) / (nodes[i1] - nodes[i0])
    return i0, i1, u


def is_oscillatory(d: Any) -> bool:
    """True for a law dictionary of this module's model."""
    return isinstance(d, Mapping) and d.get("model") == MODEL


def load_oscillatory_law(path: str | Path) -> OscillatoryLaw:
    """The selected law of an oscillatory law JSON; ValueError (one line, naming the file)."""
    return read_law_json(path, OscillatoryLaw)
