"""Frequency response of the plate and the equivalent-linear STF iteration.

Outputs per frequency (line or strip load of total force F per unit length, normal to the
loaded face and pushing into the plate):

- u_z(top face, x = 0), from u(x) = (1/pi) int_C U(k) cos(k x) dk (U_z is even in k);
- input power P_in = (1/2) w Im int p(x) u_n(x) dx = (1/2) w Im[(1/pi) int_C P(k) U_n(k) dk]
  (u_n: displacement into the plate; for a line load this is (1/2) w F Im u_n(0));
- slip Delta u_x(x) = (i/pi) int_C Delta U_x(k) sin(k x) dk at each interface on
  0 <= x <= X (X = observation half-width), film shear rate gd(x) = |w| |Delta u_x(x)| / h_f
  (amplitude of the harmonic rate), for a film with inertia its wall rate, that times
  |C| h_f / eta (rmm.film.wall_rate_factor; the Stokes layer is thinner than the film at kHz);
- dissipated power per interface inside |x| <= X: (1/2) Re C w^2 int_{-X}^{X} |Delta u_x|^2 dx,
  and their sum over P_in (dissipated_fraction). In an infinite plate all the power that
  is not carried away by undamped modes is eventually dissipated, so the fraction is
  reported over the plate section |x| <= X.

STF interfaces: C = eta_eq / h_f (or the inertial film impedance, rmm.film), eta_eq the
energy-equivalent viscosity of the cycle and the window (or eta at a rate statistic, see
``StfOptions`` and ``effective_rate``), iterated (log relaxation) to a fixed point. A film on
an oscillatory law (rmm.plate.OscillatoryViscosity) iterates on its wall strain amplitude
instead: gamma0 = (the ``effective_rate`` statistic of its wall rate) / w, and
C* = eta*(w, gamma0) / h_f (or the inertial impedance with eta*), complex.

A little over the project's ~500 lines: the response synthesis and the STF fixed point share
one sweep plan and one set of per-frequency fields; splitting them would pass those around.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from rmm.contour import ContourSpec
from rmm.film import energy_equivalent_viscosity, wall_rate_factor
from rmm.fixed_point import Bracket
from rmm.plan import Group, SweepPlan, block_frequencies, check_memory, check_x_sampling
from rmm.plate import Plate
from rmm.schema import default
from rmm.system import DEFAULT_CHUNK, SOLVERS, solve_displacements

EFFECTIVE_RATES = ("energy_equivalent", "dissipation_weighted", "max", "rms")


@dataclass(frozen=True)
class Load:
    """Normal surface load: ``line`` (F delta(x)) or ``strip`` (F/width on |x| < width/2).

    amplitude_n_per_m is the total force per unit length F (N/m) in both cases.
    """

    kind: str = default("load.type")
    amplitude_n_per_m: float = default("load.amplitude_n_per_m")
    face: str = default("load.face")
    width_m: float | None = None

    def __post_init__(self) -> None:
        if self.kind not in ("line", "strip"):
            raise ValueError(f"load type must be 'line' or 'strip', got {self.kind!r}")
        if self.face not in ("bottom", "top"):
            raise ValueError(f"load face must be 'bottom' or 'top', got {self.face!r}")
        if self.kind == "strip" and not (self.width_m is not None and self.width_m > 0):
            raise ValueError("a strip load needs width_m > 0")
        if self.kind == "line" and self.face == "top":
            raise ValueError(
                "a line load on the top face makes u_z(top, x=0) log-divergent; use a strip"
            )

    def spectrum(self, k: np.ndarray) -> np.ndarray:
        """P(k) = int p(x) exp(-i k x) dx (analytic in k)."""
        k = np.asarray(k, dtype=complex)
        if self.kind == "line":
            return np.full(k.shape, self.amplitude_n_per_m, dtype=complex)
        z = 0.5 * k * self.width_m
        small = np.abs(z) < 1e-6
        zs = np.where(small, 1.0, z)
        return self.amplitude_n_per_m * np.where(small, 1.0 - z * z / 6.0, np.sin(zs) / zs)

    def scaled(self, amplitude: float) -> Load:
        return Load(self.kind, amplitude, self.face, self.width_m)


@dataclass(frozen=True)
class StfOptions:
    """Equivalent-linear iteration on the film viscosity:
    eta_{n+1} = exp((1-r) log eta_n + r log eta_target), C = eta/h_f (or the inertial film
    impedance, rmm.film.couette_impedance, when the film has a density).

    eta_target: ``energy_equivalent`` (default) the dissipation-weighted mean of eta(gd) over
    the cycle and the interface, <eta(gd) gd^2> / <gd^2> (rmm.film); otherwise eta at the
    statistic ``effective_rate`` of the rate amplitude (the former model). Stops when
    |eta_target / eta - 1| < tolerance; r is halved when the residual grows.
    ``threshold_strain``: below this strain amplitude |Delta u_x| / h_f the film keeps its
    low-rate viscosity (None: off).
    """

    effective_rate: str = default("stf_iteration.effective_rate")
    relaxation: float = default("stf_iteration.relaxation")
    tolerance: float = default("stf_iteration.tolerance")
    max_iterations: int = default("stf_iteration.max_iterations")
    initial_rate_1_per_s: float = default("stf_iteration.initial_rate_1_per_s")
    threshold_strain: float | None = default("stf_iteration.threshold_strain")

    def __post_init__(self) -> None:
        if self.effective_rate not in EFFECTIVE_RATES:
            raise ValueError(f"effective_rate must be one of {EFFECTIVE_RATES}")
        if not 0 < self.relaxation <= 1:
            raise ValueError("relaxation must be in (0, 1]")
        if not self.tolerance > 0:
            raise ValueError("tolerance must be > 0")
        if self.max_iterations < 1:
            raise ValueError("max_iterations must be >= 1")
        if self.threshold_strain is not None and not self.threshold_strain > 0:
            raise ValueError("threshold_strain must be > 0 or None")


@dataclass(frozen=True)
class Numerics:
    """Contour, synthesis grid, batching, solver (O(N) ``compiled``, default, or
    ``recursion``, or the ``dense`` reference), the memory bound of a sweep (bytes) and the
    time bound of one solve pass (CPU seconds)."""

    contour: ContourSpec = field(default_factory=ContourSpec)
    observation_half_width_m: float = default("observation_half_width_m")
    x_points: int = default("numerics.x_points")
    chunk: int = DEFAULT_CHUNK
    solver: str = default("numerics.solver")
    memory_limit_bytes: float = default("numerics.memory_limit_bytes")
    time_limit_s: float = default("numerics.time_limit_s")

    def __post_init__(self) -> None:
        if self.solver not in SOLVERS:
            raise ValueError(f"solver must be one of {SOLVERS}, got {self.solver!r}")

    def x_grid(self) -> np.ndarray:
        return np.linspace(0.0, self.observation_half_width_m, self.x_points)

    def plan(self, plate: Plate, omega: np.ndarray, reuse: bool = True) -> SweepPlan:
        """Contour (and, with ``reuse`` and if it fits the memory bound, layer matrices) of a
        sweep; raises ValueError (x grid too coarse, ``check_x_sampling``) or MemoryBoundError
        (a ValueError) before any expensive work."""
        check_x_sampling(
            plate,
            np.atleast_1d(omega),
            self.contour,
            self.observation_half_width_m,
            self.x_points,
        )
        fits = check_memory(
            plate,
            np.atleast_1d(omega),
            self.contour,
            self.observation_half_width_m,
            self.x_points,
            self.chunk,
            self.memory_limit_bytes,
            self.time_limit_s,
        )
        cache = reuse and fits and self.solver != "dense"
        return SweepPlan.build(plate, omega, self.contour, self.observation_half_width_m, cache)


def effective_rate(x: np.ndarray, rate: np.ndarray, statistic: str) -> np.ndarray:
    """Effective shear rate of rate profiles rate(..., x) on 0 <= x <= X (even in x).

    - ``dissipation_weighted`` (also reported for ``energy_equivalent``): int gd^3 dx /
      int gd^2 dx (the rate weighted by the local dissipation density C gd^2 h_f^2);
    - ``max``: max over x;
    - ``rms``: sqrt(int gd^2 dx / X).
    """
    if statistic == "max":
        return rate.max(axis=-1)
    statistic = "dissipation_weighted" if statistic == "energy_equivalent" else statistic
    g2 = np.trapezoid(rate**2, x, axis=-1)
    if statistic == "rms":
        return np.sqrt(g2 / (x[-1] - x[0]))
    g3 = np.trapezoid(rate**3, x, axis=-1)
    return np.where(g2 > 0, g3 / np.where(g2 > 0, g2, 1.0), 0.0)


@dataclass
class HarmonicResult:
    """Per-frequency results of a fixed-C solve (arrays over frequencies F)."""

    frequency_hz: np.ndarray
    uz_top: np.ndarray  # complex, m
    un_load: np.ndarray  # complex int p u_n dx / F (m)
    input_power: np.ndarray  # W/m
    slip: np.ndarray  # (F, N-1, X) complex Delta u_x(x), m
    x: np.ndarray
    c_eq: np.ndarray  # (N-1, F), complex for inertial films
    dissipated_power: np.ndarray  # (N-1, F) W/m inside |x| <= X
    un_center: np.ndarray | None = None  # (F,) complex u_n(loaded face, x = 0), m
    szz_center: np.ndarray | None = None  # (F, N+1) complex sigma_zz(x = 0) at nodes 0..N, Pa


def _powers(k: np.ndarray, dx: float, n: int, sign: float, block: int = 16) -> np.ndarray:
    """exp(sign i k m dx) for m = 0..n-1 (..., n): E^(block q + r) = (E^block)^q E^r, the
    two short power sequences by cumulative products, then one broadcast product (a
    cumulative product over all n is sequential and ~10x slower)."""
    e1 = np.exp(sign * 1j * k * dx)
    n_q = -(-n // block)
    low = np.empty(k.shape + (block,), dtype=complex)
    low[..., 0] = 1.0
    low[..., 1:] = e1[..., None]
    np.cumprod(low, axis=-1, out=low)
    high = np.empty(k.shape + (n_q,), dtype=complex)
    high[..., 0] = 1.0
    high[..., 1:] = (low[..., -1] * e1)[..., None]
    np.cumprod(high, axis=-1, out=high)
    out = high[..., :, None] * low[..., None, :]
    return out.reshape(k.shape + (n_q * block,))[..., :n]


def _synthesise_slip(k: np.ndarray, wk: np.ndarray, slip_k: np.ndarray, x: np.ndarray):
    """Delta u_x(x) = (i/pi) int_C Delta U_x(k) sin(k x) dk on the uniform grid x for a
    block of frequencies: k, wk (F, K), slip_k (F, K, J) -> (F, J, X).

    Complex (dip) nodes: 2i sin(k x) = e^(ikx) - e^(-ikx); real (tail) nodes, about two
    thirds: sin(k x) = Im e^(ikx) is real, so the sum splits into two real contractions
    (a quarter of the complex work). Powers of exp(+-i k dx) by cumulative products.
    """
    dx = x[1] - x[0]
    a = np.swapaxes(wk[..., None] * slip_k, 1, 2) / np.pi  # (F, J, K): (1/pi) dk Delta U_x
    real = np.all(k.imag == 0, axis=0)
    out = np.zeros(a.shape[:2] + (x.size,), dtype=complex)
    # einsum, not BLAS: a threaded zgemm of this shape is ~30x slower on a busy machine
    if not np.all(real):
        kc = k[:, ~real]
        two_i_sin = _powers(kc, dx, x.size, 1.0) - _powers(kc, dx, x.size, -1.0)
        out += 0.5 * np.einsum("fjk,fkx->fjx", a[:, :, ~real], two_i_sin)
    if np.any(real):
        sin = np.ascontiguousarray(_powers(k[:, real].real, dx, x.size, 1.0).imag)
        ar = a[:, :, real]
        re = np.einsum("fjk,fkx->fjx", np.ascontiguousarray(ar.real), sin)
        im = np.einsum("fjk,fkx->fjx", np.ascontiguousarray(ar.imag), sin)
        out += 1j * re - im  # i (re + i im)
    return out


def _solve_block(
    plate: Plate,
    load: Load,
    om: np.ndarray,
    c_eq: np.ndarray,
    blk: Group,
    numerics: Numerics,
    x: np.ndarray,
    normal_stress: bool = False,
):
    """u_z(top, 0), int p u_n dx, u_n(loaded face, 0), the slip Delta u_x(x) and (with
    ``normal_stress``, else None) sigma_zz(x = 0) at the nodes 0..N of a block of
    frequencies."""
    nf, nk = blk.k.shape
    n = plate.n_layers
    pk = load.spectrum(blk.k)
    uz_bot, uz_top_k, slip_k, *szz_k = solve_displacements(
        plate,
        np.repeat(om, nk),
        blk.k.ravel(),
        np.repeat(c_eq, nk, axis=1),
        pk.ravel(),
        face=load.face,
        chunk=numerics.chunk,
        solver=numerics.solver,
        mats=blk.mats,
        normal_stress=normal_stress,
    )
    uz_top_k = uz_top_k.reshape(nf, nk)
    uz_top = np.sum(blk.wk * uz_top_k, axis=1) / np.pi
    un = uz_bot.reshape(nf, nk) if load.face == "bottom" else -uz_top_k
    pu = np.sum(blk.wk * pk * un, axis=1) / np.pi
    un0 = np.sum(blk.wk * un, axis=1) / np.pi
    szz0 = None  # sigma_zz(0) = (1/pi) int_C S_zz(k) dk (even in x, as u_n)
    if normal_stress:
        szz0 = np.einsum("fk,fkn->fn", blk.wk, szz_k[0].reshape(nf, nk, n + 1)) / np.pi
    slip_k = slip_k.reshape(nf, nk, n - 1)
    # a bonded interface (C = inf) has Delta u_x = 0 exactly (its row is Delta u_x = 0)
    slipping = ~np.all(np.isinf(c_eq), axis=1)
    slip = np.zeros((nf, slip_k.shape[2], x.size), dtype=complex)
    if np.any(slipping):
        slip[:, slipping] = _synthesise_slip(blk.k, blk.wk, slip_k[:, :, slipping], x)
    return uz_top, pu, un0, slip, szz0


def harmonic_solve(
    plate: Plate,
    frequency_hz: np.ndarray,
    load: Load,
    c_eq: np.ndarray,
    numerics: Numerics = Numerics(),
    omega: np.ndarray | None = None,
    plan: SweepPlan | None = None,
    normal_stress: bool = False,
) -> HarmonicResult:
    """Solve the plate at fixed interface C (shape (N-1, F)); omega overrides 2 pi f
    (complex frequencies for the blast synthesis). ``plan``: the contour (and layer
    matrices) of exactly these frequencies, prepared once by ``Numerics.plan`` and reused
    across the STF iteration; built here (without cached matrices) if not given.
    ``normal_stress``: also sigma_zz(x = 0) at every node (``szz_center``)."""
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    om = 2 * np.pi * f if omega is None else np.atleast_1d(np.asarray(omega))
    n_if = plate.n_layers - 1
    c_eq = np.asarray(c_eq).reshape(n_if, f.size)
    complex_c = np.iscomplexobj(c_eq) and bool(np.any(c_eq.imag != 0))
    c_eq = c_eq if complex_c else c_eq.real.astype(float)
    x = numerics.x_grid()
    if plan is None:
        plan = numerics.plan(plate, om, reuse=False)
    nf = f.size
    uz_top = np.empty(nf, dtype=complex)
    pu = np.empty(nf, dtype=complex)
    un0 = np.empty(nf, dtype=complex)
    slip = np.empty((nf, n_if, x.size), dtype=complex)
    szz0 = np.empty((nf, n_if + 2), dtype=complex) if normal_stress else None
    for g in plan.groups:
        fb = block_frequencies(numerics.chunk, g.k.shape[1])
        for i0 in range(0, g.idx.size, fb):
            blk = g.take(np.arange(i0, min(i0 + fb, g.idx.size)))
            i = blk.idx
            uz_top[i], pu[i], un0[i], slip[i], s0 = _solve_block(
                plate, load, om[i], c_eq[:, i], blk, numerics, x, normal_stress
            )
            if normal_stress:
                szz0[i] = s0
    p_in = 0.5 * np.real(om) * np.imag(pu)
    diss = np.zeros((n_if, nf))
    s2 = 2.0 * np.trapezoid(np.abs(slip) ** 2, x, axis=-1).T  # (N-1, F)
    c_re = np.real(c_eq)  # the film power is (1/2) Re(C) |Delta v|^2
    finite = np.isfinite(c_re) & (c_re > 0)
    aw2 = np.abs(om) ** 2
    diss[finite] = (0.5 * c_re * aw2[None, :] * s2)[finite]
    return HarmonicResult(
        frequency_hz=f,
        uz_top=uz_top,
        un_load=pu / load.amplitude_n_per_m,
        input_power=p_in,
        slip=slip,
        x=x,
        c_eq=c_eq,
        dissipated_power=diss,
        un_center=un0,
        szz_center=szz0,
    )


def window_tag(half_width_m: float) -> str:
    """Column-name tag of the observation window |x| <= X, e.g. ``x0p5m`` for X = 0.5 m."""
    return "x" + f"{half_width_m:g}".replace(".", "p").replace("-", "m").replace("+", "") + "m"


@dataclass
class FrequencyResponse:
    """Frequency sweep with (possibly iterated) interface C; see module docstring.

    c_eq is complex where a film has inertia (Re C dissipates); eta_eq the films' equivalent
    viscosity; strain_eff / max_strain the strain amplitudes |Delta u_x| / h_f at the
    effective and the peak rate. The dissipated power and fraction are those of the window
    |x| <= observation_half_width_m (a property of the window, not of the plate)."""

    frequency_hz: np.ndarray
    uz_top: np.ndarray
    input_power: np.ndarray
    dissipated_power: np.ndarray  # (N-1, F)
    c_eq: np.ndarray  # (N-1, F)
    effective_rate: np.ndarray  # (N-1, F) 1/s (STF films only, NaN otherwise)
    converged: np.ndarray  # (F,) bool
    iterations: np.ndarray  # (F,) int
    interface_kinds: tuple[str, ...]
    max_rate: np.ndarray  # (N-1, F) peak slip rate over x, 1/s
    observation_half_width_m: float = float("nan")
    eta_eq: np.ndarray | None = None  # (N-1, F) Pa s (STF films only, NaN otherwise)
    #: (N-1, F) complex eta*(w, gamma0) of films on an oscillatory law (Pa s), NaN otherwise;
    #: their eta_eq is Re eta* = G''/w
    complex_viscosity: np.ndarray | None = None
    #: (N-1, F) the oscillatory films' strain amplitude gamma0 at which C* was taken
    strain_amplitude: np.ndarray | None = None
    #: the contour of each frequency's last solve (fixed-C solves around the result reuse it)
    plan: SweepPlan | None = field(default=None, repr=False, compare=False)

    @property
    def strain_eff(self) -> np.ndarray:
        """Strain amplitude at the effective rate, gd_eff / w (N-1, F)."""
        return self.effective_rate / (2 * np.pi * self.frequency_hz)

    @property
    def max_strain(self) -> np.ndarray:
        """Peak strain amplitude over the window, max_x |Delta u_x| / h_f (N-1, F)."""
        return self.max_rate / (2 * np.pi * self.frequency_hz)

    @property
    def response_per_power(self) -> np.ndarray:
        return np.abs(self.uz_top) / self.input_power

    @property
    def dissipated_fraction(self) -> np.ndarray:
        return self.dissipated_power.sum(axis=0) / self.input_power

    def table(self) -> dict[str, np.ndarray]:
        """Columns of the response CSV (see rmm.cli); windowed columns carry window_tag(X).

        c_eq_i_pa_s_per_m is Re C (c_eq_imag_i_pa_s_per_m follows where a film has inertia)."""
        tag = window_tag(self.observation_half_width_m)
        cols: dict[str, np.ndarray] = {
            "frequency_hz": self.frequency_hz,
            "uz_top_abs_m": np.abs(self.uz_top),
            "input_power_w_per_m": self.input_power,
            "response_per_power_m_per_w": self.response_per_power,
            f"dissipated_fraction_{tag}": self.dissipated_fraction,
        }
        inertial = np.iscomplexobj(self.c_eq) and bool(np.any(np.imag(self.c_eq) != 0))
        eta = self.eta_eq if self.eta_eq is not None else np.full(self.c_eq.shape, np.nan)
        for i in range(self.c_eq.shape[0]):
            cols[f"c_eq_{i + 1}_pa_s_per_m"] = np.real(self.c_eq[i])
            cols[f"shear_rate_eff_{i + 1}_1_per_s"] = self.effective_rate[i]
            if inertial:
                cols[f"c_eq_imag_{i + 1}_pa_s_per_m"] = np.imag(self.c_eq[i])
            cols[f"eta_eq_{i + 1}_pa_s"] = eta[i]
            star = self.complex_viscosity
            if star is not None and np.any(np.isfinite(star[i])):
                cols[f"eta_imag_{i + 1}_pa_s"] = np.imag(star[i])
            cols[f"strain_amp_eff_{i + 1}"] = self.strain_eff[i]
            cols[f"strain_amp_max_{i + 1}"] = self.max_strain[i]
        for i in range(self.c_eq.shape[0]):
            cols[f"dissipated_power_{i + 1}_{tag}_w_per_m"] = self.dissipated_power[i]
        cols["converged"] = self.converged
        cols["iterations"] = self.iterations
        return cols


def _wall_factor(plate: Plate, res: HarmonicResult, eta: np.ndarray) -> np.ndarray:
    """(N-1, F) wall shear rate over the mean rate |Delta v| / h_f of each film
    (rmm.film.wall_rate_factor: |C| h_f / eta, 1 without film inertia; 1 for non-STF)."""
    out = np.ones(res.c_eq.shape)
    for i, itf in enumerate(plate.interfaces):
        if itf.kind == "stf" and itf.film_density_kg_m3 is not None:
            out[i] = wall_rate_factor(res.c_eq[i], itf.film_thickness_m, eta[i])
    return out


def _rates(
    plate: Plate, res: HarmonicResult, stf: StfOptions, eta: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Effective and peak wall shear rates (N-1, F) of the films' velocity profiles
    (``_wall_factor`` x |w| |Delta u_x| / h_f); film thickness 1 m for non-STF interfaces."""
    hf = np.array([i.film_thickness_m or 1.0 for i in plate.interfaces])
    om = np.abs(2 * np.pi * res.frequency_hz)
    fac = _wall_factor(plate, res, eta).T  # (F, N-1)
    rate = om[:, None, None] * fac[:, :, None] * np.abs(res.slip) / hf[None, :, None]
    eff = effective_rate(res.x, rate, stf.effective_rate).T
    return eff, rate.max(axis=-1).T


def frequency_response(
    plate: Plate,
    frequency_hz: np.ndarray,
    load: Load,
    numerics: Numerics = Numerics(),
    stf: StfOptions = StfOptions(),
    *,
    plan: SweepPlan | None = None,
) -> FrequencyResponse:
    """Frequency sweep; STF interfaces by the equivalent-linear iteration (per frequency).

    ``plan``: the contour and layer matrices of these frequencies (``Numerics.plan`` of a
    plate with the same layers; they do not depend on the interfaces), to reuse across
    plates that differ only in their films; None: built here.

    Start: eta = eta(initial_rate); each step solves the plate with the current C (eta/h_f,
    or the inertial impedance of a film with a density), synthesises the slip rate, takes
    the target viscosity (``StfOptions``) and moves log eta a fraction r towards it (r
    starts at ``relaxation`` and is halved whenever the log residual of that frequency
    grows, i.e. when the map oscillates; an STF film is far from the bonded limit, where
    the slip hardly depends on C, so r = 1 converges in a few steps). Once the residual
    g = log(eta_target / eta) has taken both signs, the root of g is bracketed and the step
    is the Illinois false position instead (``rmm.fixed_point.Bracket``: a thickening film
    whose wall rate falls steeply as eta grows makes the relaxed map cycle between two
    values); a frequency has
    converged when |eta_target/eta - 1| < tolerance on every STF interface (then its last
    solve, made with that eta, is kept). After max_iterations the last solve is kept and
    converged = False. The iteration runs on the plain dip (the films' C is unknown when the
    contour is built); at real frequencies the frequencies whose contour the damped plates'
    pole corrections change with the final C (``SweepPlan.corrected``) are solved once more
    with it on the corrected contour. A frequency whose pole corrections could not be
    verified (``rmm.near_poles``: a circle not shown to hold its pole alone, or a pole's dip
    parameter not converged) has converged = False.

    A film on an oscillatory law iterates the same way on log gamma0 instead of log eta:
    start gamma0 = initial_rate / w, C* = eta*(w, gamma0) / h_f (the inertial impedance with
    eta* when the film has a density), target gamma0 = the film's wall-rate statistic
    ``effective_rate`` (``energy_equivalent``: the dissipation-weighted one; the wall rate
    as for a steady film, ``_rates``) over w; converged when |gamma0_target / gamma0 - 1| <
    tolerance. The cycle needs no average here: the first harmonic's G'' gives the energy a
    nonlinear film dissipates per cycle exactly (pi G'' gamma0^2).
    """
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    if f.min() < 20.0:
        warnings.warn(
            "below ~20 Hz the P and SV potentials become nearly degenerate (bonded 0.1 m steel: "
            "relative error 5e-10 at 20 Hz, 1e-8 at 5 Hz, 1e-6 at 0.5 Hz)",
            RuntimeWarning,
            stacklevel=2,
        )
    if load.kind == "line" and any(lay.loss_factor > 0 for lay in plate.layers):
        warnings.warn(
            "a line load on a lossy layer has a log-divergent input power (its value depends "
            "on K2); use a strip load for loss_factor > 0",
            RuntimeWarning,
            stacklevel=2,
        )
    n_if = plate.n_layers - 1
    stf_idx = [i for i, itf in enumerate(plate.interfaces) if itf.kind == "stf"]
    osc_idx = [i for i in stf_idx if plate.interfaces[i].oscillatory]
    steady_idx = [i for i in stf_idx if i not in osc_idx]
    if osc_idx and stf.threshold_strain is not None:
        raise ValueError(
            "stf_iteration.threshold_strain does not apply to a film on an oscillatory law "
            "(its strain dependence is measured); set it to null"
        )
    om_all = 2 * np.pi * f
    eta = np.full((n_if, f.size), np.nan)  # steady films: eta; oscillatory films: |eta*|
    eta_star = np.full((n_if, f.size), np.nan, dtype=complex)
    strain = np.full((n_if, f.size), np.nan)  # the oscillatory films' iterated gamma0
    c = np.empty((n_if, f.size), dtype=complex)
    for i, itf in enumerate(plate.interfaces):
        if itf.oscillatory:
            strain[i] = stf.initial_rate_1_per_s / om_all
            eta_star[i] = itf.complex_viscosity(om_all, strain[i])
            eta[i] = np.abs(eta_star[i])
            c[i] = itf.c_from_viscosity(eta_star[i], om_all)
        elif itf.kind == "stf":
            eta[i] = itf.viscosity(np.full(f.size, stf.initial_rate_1_per_s))
            c[i] = itf.c_from_viscosity(eta[i], om_all)
        else:
            c[i] = itf.c_at(om_all)
    uz = np.empty(f.size, dtype=complex)
    p_in = np.empty(f.size)
    diss = np.empty((n_if, f.size))
    eff = np.full((n_if, f.size), np.nan)
    peak = np.full((n_if, f.size), np.nan)
    c_out = c.copy()
    eta_out = eta.copy()
    star_out = eta_star.copy()
    strain_out = strain.copy()
    converged = np.zeros(f.size, dtype=bool)
    iterations = np.zeros(f.size, dtype=int)
    active = np.arange(f.size)
    relax = np.full(f.size, stf.relaxation)
    prev_resid = np.full(f.size, np.inf)
    bracket = Bracket((n_if, f.size))
    max_it = stf.max_iterations if stf_idx else 1
    if plan is None:
        plan = numerics.plan(plate, 2 * np.pi * f, reuse=bool(stf_idx))
    for it in range(1, max_it + 1):
        res = harmonic_solve(
            plate, f[active], load, c[:, active], numerics, plan=plan.subset(active)
        )
        e, pk = _rates(plate, res, stf, eta[:, active])
        uz[active] = res.uz_top
        p_in[active] = res.input_power
        diss[:, active] = res.dissipated_power
        eff[:, active] = e
        peak[:, active] = pk
        c_out[:, active] = c[:, active]
        eta_out[:, active] = eta[:, active]
        star_out[:, active] = eta_star[:, active]
        strain_out[:, active] = strain[:, active]
        iterations[active] = it
        if not stf_idx:
            converged[:] = True
            break
        done = np.ones(active.size, dtype=bool)
        resid = np.zeros(active.size)
        fac = _wall_factor(plate, res, eta[:, active])
        # the iterated variable: eta of a steady film, gamma0 of an oscillatory one
        now = {i: eta[i, active] for i in steady_idx}
        now.update({i: strain[i, active] for i in osc_idx})
        targets = {i: _target_viscosity(plate, i, res, e[i], stf, fac[i]) for i in steady_idx}
        # the oscillatory film's wall strain amplitude: its wall-rate statistic over w
        targets.update({i: np.maximum(e[i] / om_all[active], 1e-300) for i in osc_idx})
        for i in stf_idx:
            step = np.log(targets[i] / now[i])
            done &= np.abs(targets[i] / now[i] - 1.0) < stf.tolerance
            resid = np.maximum(resid, np.abs(step))
        # adaptive relaxation: halve r where the log-eta residual grew (oscillation)
        r = relax[active]
        r = np.where(resid > prev_resid[active], 0.5 * r, r)
        relax[active] = r
        prev_resid[active] = resid
        for i in stf_idx:
            x = np.log(now[i])
            relaxed = (1 - r) * x + r * np.log(targets[i])
            new = np.exp(bracket.step(i, active, x, np.log(targets[i]) - x, relaxed))
            itf = plate.interfaces[i]
            if itf.oscillatory:
                strain[i, active] = new
                eta_star[i, active] = itf.complex_viscosity(om_all[active], new)
                eta[i, active] = np.abs(eta_star[i, active])
                c[i, active] = itf.c_from_viscosity(eta_star[i, active], om_all[active])
            else:
                eta[i, active] = new
                c[i, active] = itf.c_from_viscosity(new, om_all[active])
        converged[active[done]] = True
        active = active[~done]
        if active.size == 0:
            break
    if stf_idx:
        # the contour was built before the films' C was known: evaluate the final C on the
        # contour a fixed film of that C gets (rmm.near_poles), where it differs
        redo, fixed = SweepPlan.corrected(
            plate, om_all, numerics.contour, numerics.observation_half_width_m, c_out
        )
        if redo.size:
            res = harmonic_solve(plate, f[redo], load, c_out[:, redo], numerics, plan=fixed)
            e, pk = _rates(plate, res, stf, eta_out[:, redo])
            uz[redo], p_in[redo], diss[:, redo] = res.uz_top, res.input_power, res.dissipated_power
            eff[:, redo], peak[:, redo] = e, pk
            plan = plan.replaced(redo, fixed)
    converged &= plan.verified()  # a pole correction not verified: not trusted
    for i, itf in enumerate(plate.interfaces):
        if itf.kind != "stf":  # a rate needs a film thickness
            eff[i] = np.nan
            peak[i] = np.nan
    if not np.any(c_out.imag != 0):
        c_out = c_out.real
    eta_out[osc_idx] = star_out[osc_idx].real  # an oscillatory film reports eta' = G''/w
    return FrequencyResponse(
        frequency_hz=f,
        uz_top=uz,
        input_power=p_in,
        dissipated_power=diss,
        c_eq=c_out,
        effective_rate=eff,
        converged=converged,
        iterations=iterations,
        interface_kinds=tuple(itf.kind for itf in plate.interfaces),
        max_rate=peak,
        observation_half_width_m=float(numerics.observation_half_width_m),
        eta_eq=eta_out,
        plan=plan,
        complex_viscosity=star_out if osc_idx else None,
        strain_amplitude=strain_out if osc_idx else None,
    )


def _target_viscosity(
    plate: Plate,
    i: int,
    res: HarmonicResult,
    rate_eff: np.ndarray,
    stf: StfOptions,
    wall: np.ndarray,
) -> np.ndarray:
    """Film viscosity the current slip field asks for (per frequency of ``res``), at the
    wall shear rate of the film's profile (``wall``: its ratio to |Delta v| / h_f).

    ``energy_equivalent``: <eta(gd) gd^2> / <gd^2> over the cycle and 0 <= x <= X
    (rmm.film.energy_equivalent_viscosity); otherwise eta(gd_eff). Below the threshold
    strain (local, resp. at gd_eff) the low-rate viscosity eta(initial_rate) is used."""
    itf = plate.interfaces[i]
    om = 2 * np.pi * res.frequency_hz
    eta_low = float(np.asarray(itf.viscosity(np.array([stf.initial_rate_1_per_s])))[0])
    if stf.effective_rate == "energy_equivalent":
        rate = (wall * om)[:, None] * np.abs(res.slip[:, i, :]) / itf.film_thickness_m  # (F, X)
        return energy_equivalent_viscosity(
            itf.viscosity, res.x, rate, om, eta_low, stf.threshold_strain
        )
    eta = np.asarray(itf.viscosity(rate_eff), dtype=float)
    if stf.threshold_strain is not None:
        eta = np.where(rate_eff / om < stf.threshold_strain, eta_low, eta)
    return eta
