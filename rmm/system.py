"""Assembly and batched solution of the RMM node system (M_d + M_a P U) d = f.

Unknowns (per layer j, contiguous): the up-going P and SV potential amplitudes referenced
at the bottom node of layer j (where they depart) and the down-going ones referenced at
its top node, so only phase factors exp(i alpha h), exp(i beta h) with |.| <= 1 appear
(Pao, Su & Tian, J. Sound Vib. 230, 743 (2000); Su, Tian & Pao, IJSS 39, 5447 (2002)).
With that ordering the rows of node n and the departing amplitudes of node n occupy the
same index range, so M_d (departing part) is block diagonal (2x2 faces, 4x4 interfaces)
and M_a P U (arriving part) holds the phase factors. The direct solve uses the full
(un-inverted) matrix, which is regular at the free-surface Rayleigh pole where the local
scattering matrix -M_d^-1 M_a is singular.

Potentials: u = grad(phi) + curl(psi e_y), so u_x = d_x phi - d_z psi, u_z = d_z phi + d_x psi.
State vector w = (u_x, u_z, sigma_zz, sigma_xz).
"""

from __future__ import annotations

import numpy as np

from rmm.plate import Layer, Plate

#: systems solved per batched call (bounds memory: a 20x20 complex system is 6.4 kB)
DEFAULT_CHUNK = 4096


def _sqrt_up(z: np.ndarray) -> np.ndarray:
    """Square root on the branch Im >= 0 (any branch is valid inside a finite layer;
    this one keeps |exp(i alpha h)| <= 1)."""
    s = np.sqrt(z.astype(complex))
    return np.where(s.imag < 0, -s, s)


def layer_waves(
    layer: Layer, omega: np.ndarray, k: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Partial-wave state vectors of one layer.

    Returns E_up (S,4,2), E_dn (S,4,2): columns (P, SV) of w for unit potential amplitude
    at the reference node, and ph (S,2) = (exp(i alpha h), exp(i beta h)).
    For phi = exp(i k x + i s alpha z): w = (ik, i s alpha, mu(2k^2 - ks^2), -2 mu k s alpha);
    for psi = exp(i k x + i s beta z): w = (-i s beta, ik, -2 mu k s beta, mu(ks^2 - 2k^2)).
    """
    omega = np.asarray(omega)
    k = np.asarray(k, dtype=complex)
    mu = layer.mu_c
    lam = layer.lambda_c
    rho = layer.density_kg_m3
    w2 = rho * omega.astype(complex) ** 2
    kp2 = w2 / (lam + 2 * mu)
    ks2 = w2 / mu
    k2 = k * k
    alpha = _sqrt_up(kp2 - k2)
    beta = _sqrt_up(ks2 - k2)
    shape = np.broadcast_shapes(omega.shape, k.shape)
    e_up = np.empty(shape + (4, 2), dtype=complex)
    e_dn = np.empty(shape + (4, 2), dtype=complex)
    ik = 1j * k
    szz_p = mu * (2 * k2 - ks2)
    sxz_s = mu * (ks2 - 2 * k2)
    for s, e in ((1.0, e_up), (-1.0, e_dn)):
        e[..., 0, 0] = ik
        e[..., 1, 0] = 1j * s * alpha
        e[..., 2, 0] = szz_p
        e[..., 3, 0] = -2 * mu * k * s * alpha
        e[..., 0, 1] = -1j * s * beta
        e[..., 1, 1] = ik
        e[..., 2, 1] = -2 * mu * k * s * beta
        e[..., 3, 1] = sxz_s
    h = layer.thickness_m
    ph = np.stack([np.exp(1j * alpha * h), np.exp(1j * beta * h)], axis=-1)
    ph = np.broadcast_to(ph, shape + (2,))
    return e_up, e_dn, ph


def _all_layer_waves(plate: Plate, omega: np.ndarray, k: np.ndarray) -> list:
    cache: dict = {}
    out = []
    for layer in plate.layers:
        key = layer.key()
        if key not in cache:
            cache[key] = layer_waves(layer, omega, k)
        out.append(cache[key])
    return out


def _interface_weights(omega: np.ndarray, c: np.ndarray, zs: float):
    """Weights (a, b) of the slip-law row a sigma_xz(below) + b (u_x(above) - u_x(below)) = 0.

    sigma_xz = -i w C Delta u_x gives a = 1/(1+g), b = i w C/(1+g) with g = |w| C / zs; the
    row tends to the compliance form Delta u_x = 0 as C -> inf (bonded, a = 0) and to
    sigma_xz = 0 as C -> 0 (slip). The other three rows are continuity of u_z, sigma_zz,
    sigma_xz.
    """
    omega = np.asarray(omega)
    c = np.broadcast_to(np.asarray(c, dtype=float), omega.shape)
    inf = np.isinf(c)
    cf = np.where(inf, 0.0, c)
    g = np.abs(omega) * cf / zs
    a = np.where(inf, 0.0, 1.0 / (1.0 + g))
    phase = omega / np.where(omega == 0, 1.0, np.abs(omega))
    b = np.where(inf, 1j * phase * zs, 1j * omega * cf / (1.0 + g))
    return a, b


def _put_below(m: np.ndarray, r0: int, c0: int, v: np.ndarray, a, b) -> None:
    """Rows r0..r0+3, columns c0..c0+1: interface rows applied to w_below = v @ amps."""
    m[..., r0, c0 : c0 + 2] = v[..., 1, :]
    m[..., r0 + 1, c0 : c0 + 2] = v[..., 2, :]
    m[..., r0 + 2, c0 : c0 + 2] = v[..., 3, :]
    m[..., r0 + 3, c0 : c0 + 2] = a[..., None] * v[..., 3, :] - b[..., None] * v[..., 0, :]


def _put_above(m: np.ndarray, r0: int, c0: int, v: np.ndarray, b) -> None:
    """Rows r0..r0+3, columns c0..c0+1: interface rows applied to w_above = v @ amps."""
    m[..., r0, c0 : c0 + 2] = -v[..., 1, :]
    m[..., r0 + 1, c0 : c0 + 2] = -v[..., 2, :]
    m[..., r0 + 2, c0 : c0 + 2] = -v[..., 3, :]
    m[..., r0 + 3, c0 : c0 + 2] = b[..., None] * v[..., 0, :]


def _stress_scale(plate: Plate) -> float:
    lay = plate.layers[0]
    return lay.shear_modulus / lay.thickness_m


def assemble(
    plate: Plate,
    omega: np.ndarray,
    k: np.ndarray,
    c: np.ndarray,
    split: bool = False,
    waves: list | None = None,
):
    """Node matrix of S systems (omega, k of shape (S,), c of shape (N-1, S) or (N-1,)).

    Returns M (S, 4N, 4N) or, with ``split``, (M_d, M_a P U) whose sum is M.
    """
    n = plate.n_layers
    omega = np.asarray(omega)
    k = np.asarray(k)
    shape = np.broadcast_shapes(omega.shape, k.shape)
    waves = waves if waves is not None else _all_layer_waves(plate, omega, k)
    md = np.zeros(shape + (4 * n, 4 * n), dtype=complex)
    ma = np.zeros_like(md) if split else md  # the two parts occupy disjoint columns
    c = np.asarray(c, dtype=float)
    if c.ndim == 1:
        c = c[:, None] * np.ones(shape)
    zs = _stress_scale(plate)
    om = np.broadcast_to(omega, shape)
    # bottom face, node 0: rows 0,1 are (sigma_zz, sigma_xz) at the bottom of layer 1
    eu, ed, ph = waves[0]
    md[..., 0:2, 0:2] = eu[..., 2:4, :]
    ma[..., 0:2, 2:4] = ed[..., 2:4, :] * ph[..., None, :]
    # interfaces, node j between layer j (below) and j+1 (above)
    for j in range(1, n):
        eu_b, ed_b, ph_b = waves[j - 1]
        eu_a, ed_a, ph_a = waves[j]
        a, b = _interface_weights(om, c[j - 1], zs)
        r0 = 4 * j - 2
        cb = 4 * (j - 1)
        ca = 4 * j
        _put_below(ma, r0, cb, eu_b * ph_b[..., None, :], a, b)
        _put_below(md, r0, cb + 2, ed_b, a, b)
        _put_above(md, r0, ca, eu_a, b)
        _put_above(ma, r0, ca + 2, ed_a * ph_a[..., None, :], b)
    # top face, node N
    eu, ed, ph = waves[n - 1]
    cb = 4 * (n - 1)
    ma[..., 4 * n - 2 : 4 * n, cb : cb + 2] = eu[..., 2:4, :] * ph[..., None, :]
    md[..., 4 * n - 2 : 4 * n, cb + 2 : cb + 4] = ed[..., 2:4, :]
    if split:
        return md, ma
    return md


def load_vector(n_layers: int, pz: np.ndarray, px: np.ndarray, face: str) -> np.ndarray:
    """Right-hand side for a surface load on ``face``: P_z a normal pressure pushing into the
    plate, P_x a tangential traction along +x.

    Bottom face (outward normal -z): traction (P_x, +P_z), i.e. -sigma_xz = P_x,
    -sigma_zz = P_z; top face (outward normal +z): traction (P_x, -P_z), i.e.
    sigma_xz = P_x, sigma_zz = -P_z.
    """
    pz = np.asarray(pz, dtype=complex)
    px = np.broadcast_to(np.asarray(px, dtype=complex), pz.shape)
    f = np.zeros(pz.shape + (4 * n_layers,), dtype=complex)
    if face == "bottom":
        f[..., 0] = -pz
        f[..., 1] = -px
    elif face == "top":
        f[..., 4 * n_layers - 2] = -pz
        f[..., 4 * n_layers - 1] = px
    else:
        raise ValueError(f"face must be 'bottom' or 'top', got {face!r}")
    return f


def equilibrate(m: np.ndarray, f: np.ndarray | None = None):
    """Scale every row to unit 2-norm, in place (exact for the solution)."""
    mv = m.view(np.float64)
    s = np.sqrt(np.einsum("...ij,...ij->...i", mv, mv))  # row 2-norm (einsum: fast)
    s = np.where(s > 0, 1.0 / s, 1.0)
    m *= s[..., None]  # in place: the caller's matrix is scaled
    if f is None:
        return m
    return m, f * s


def fields_from_amplitudes(waves: list, amps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """State vectors at the bottom and top of every layer: (S, N, 4) each."""
    n = len(waves)
    shape = amps.shape[:-1]
    w_bot = np.empty(shape + (n, 4), dtype=complex)
    w_top = np.empty(shape + (n, 4), dtype=complex)
    for j, (eu, ed, ph) in enumerate(waves):
        up = amps[..., 4 * j : 4 * j + 2]
        dn = amps[..., 4 * j + 2 : 4 * j + 4]
        w_bot[..., j, :] = np.einsum("...ij,...j->...i", eu, up) + np.einsum(
            "...ij,...j->...i", ed, ph * dn
        )
        w_top[..., j, :] = np.einsum("...ij,...j->...i", eu, ph * up) + np.einsum(
            "...ij,...j->...i", ed, dn
        )
    return w_bot, w_top


def solve_fields(
    plate: Plate,
    omega: np.ndarray,
    k: np.ndarray,
    c: np.ndarray,
    pz: np.ndarray,
    face: str = "bottom",
    px: np.ndarray | float = 0.0,
    chunk: int = DEFAULT_CHUNK,
) -> tuple[np.ndarray, np.ndarray]:
    """Direct batched solve for S = len(k) systems in chunks; returns (w_bot, w_top) (S, N, 4).

    omega, pz, px broadcast against k (1-D); c has shape (N-1, S) or (N-1,).
    """
    k = np.asarray(k, dtype=complex).ravel()
    s_total = k.size
    omega = np.broadcast_to(np.asarray(omega), k.shape)
    pz = np.broadcast_to(np.asarray(pz, dtype=complex), k.shape)
    px = np.broadcast_to(np.asarray(px, dtype=complex), k.shape)
    c = np.asarray(c, dtype=float)
    if c.ndim == 1:
        c = np.broadcast_to(c[:, None], (c.size, s_total))
    n = plate.n_layers
    w_bot = np.empty((s_total, n, 4), dtype=complex)
    w_top = np.empty((s_total, n, 4), dtype=complex)
    for start in range(0, s_total, chunk):
        sl = slice(start, min(start + chunk, s_total))
        waves = _all_layer_waves(plate, omega[sl], k[sl])
        m = assemble(plate, omega[sl], k[sl], c[:, sl], waves=waves)
        f = load_vector(n, pz[sl], px[sl], face)
        m, f = equilibrate(m, f)
        amps = np.linalg.solve(m, f[..., None])[..., 0]
        w_bot[sl], w_top[sl] = fields_from_amplitudes(waves, amps)
    return w_bot, w_top


def determinant(plate: Plate, omega: np.ndarray, k: np.ndarray, c: np.ndarray | None = None):
    """det of the row-equilibrated node matrix (zeros = free modes of the plate)."""
    omega = np.asarray(omega)
    k = np.asarray(k)
    if c is None:
        c = plate.interface_c()
    m = equilibrate(assemble(plate, omega, k, c))
    return np.linalg.det(m)


def smallest_singular_value(plate: Plate, omega, k, c=None) -> np.ndarray:
    """sigma_min of the row-equilibrated node matrix (a scale-free modal indicator)."""
    if c is None:
        c = plate.interface_c()
    m = equilibrate(assemble(plate, np.asarray(omega), np.asarray(k), c))
    return np.linalg.svd(m, compute_uv=False)[..., -1]


class NeumannDivergenceError(RuntimeError):
    """The reverberation matrix has spectral radius >= 1: the ray series diverges."""


def reverberation_matrix(plate: Plate, omega, k, c=None) -> np.ndarray:
    """R = S P U = -M_d^-1 (M_a P U) (S, 4N, 4N); singular where M_d is (Rayleigh pole)."""
    if c is None:
        c = plate.interface_c()
    md, ma = assemble(plate, np.asarray(omega), np.asarray(k), c, split=True)
    return -np.linalg.solve(md, ma)


def spectral_radius(plate: Plate, omega, k, c=None) -> np.ndarray:
    """max |eig(R)|; ~1 for propagating waves, > 1 just above the Rayleigh wavenumber."""
    r = reverberation_matrix(plate, omega, k, c)
    return np.max(np.abs(np.linalg.eigvals(r)), axis=-1)


def neumann_solve(
    plate: Plate,
    omega,
    k,
    pz,
    face: str = "bottom",
    c=None,
    terms: int = 200,
    on_divergence: str = "raise",
) -> np.ndarray:
    """Ray (Neumann) expansion d = sum_m R^m s, s = M_d^-1 f, truncated at ``terms``.

    The series converges only where the spectral radius of R is < 1; for this plate it is
    ~1 for propagating waves and exceeds 1 just above the Rayleigh wavenumber, so it is
    offered only as the ray expansion (early arrivals), never as the default solver.
    ``on_divergence``: ``raise`` (NeumannDivergenceError) or ``warn`` (sum anyway).
    Returns the amplitudes (S, 4N).
    """
    import warnings

    if on_divergence not in ("raise", "warn"):
        raise ValueError("on_divergence must be 'raise' or 'warn'")
    if c is None:
        c = plate.interface_c()
    omega = np.asarray(omega)
    k = np.asarray(k)
    md, ma = assemble(plate, omega, k, c, split=True)
    r = -np.linalg.solve(md, ma)
    rho = np.max(np.abs(np.linalg.eigvals(r)), axis=-1)
    if np.any(rho >= 1.0):
        msg = (
            f"Neumann (ray) series diverges: spectral radius of R = {np.max(rho):.4g} >= 1 "
            f"at {int(np.sum(rho >= 1))} of {rho.size} (w, k) points; use the direct solve"
        )
        if on_divergence == "raise":
            raise NeumannDivergenceError(msg)
        warnings.warn(msg, RuntimeWarning, stacklevel=2)
    f = load_vector(plate.n_layers, np.broadcast_to(pz, rho.shape), 0.0, face)
    s = np.linalg.solve(md, f[..., None])[..., 0]
    total = s.copy()
    term = s
    for _ in range(terms):
        term = np.einsum("...ij,...j->...i", r, term)
        total = total + term
    return total


def direct_amplitudes(plate: Plate, omega, k, pz, face: str = "bottom", c=None) -> np.ndarray:
    """Amplitudes of the direct solve (S, 4N), unchunked (for small batches and tests)."""
    if c is None:
        c = plate.interface_c()
    omega = np.asarray(omega)
    k = np.asarray(k)
    m = assemble(plate, omega, k, c)
    f = load_vector(plate.n_layers, np.broadcast_to(pz, m.shape[:-2]), 0.0, face)
    m, f = equilibrate(m, f)
    return np.linalg.solve(m, f[..., None])[..., 0]
