"""Node systems whose viscous interfaces carry a complex C (e.g. an inertial film).

The slip-law row of interface i is sigma_xz(below) + i w C Delta u_x = 0 up to a row
factor. ``rmm.system.assemble`` builds it for real C only; the row is affine in C, so it
is rebuilt from assemblies at C = 0 (row R0 = sigma_xz) and C = inf (row R_inf, prop. to
Delta u_x) and one at a real reference C_r (row s (R0 + lam_r R_inf)): the complex-C row is
R0 + lam_r (C / C_r) R_inf. Only the public ``assemble``, ``load_vector``, ``equilibrate``,
``layer_waves`` and ``fields_from_amplitudes`` are used; the rows of each interface are
found by comparing assemblies (no layout is assumed).
"""

from __future__ import annotations

import functools

import numpy as np

from rmm.plate import Plate
from rmm.system import assemble, equilibrate, fields_from_amplitudes, layer_waves, load_vector


@functools.lru_cache(maxsize=64)
def _slip_rows(plate: Plate) -> tuple[int, ...]:
    """Row index of the slip law of each interface (probe assemblies at one (w, k)); the
    layout depends on the layer count only, cached per plate (laws do not enter the hash)."""
    n_if = plate.n_layers - 1
    om = np.array([2 * np.pi * 1000.0])
    k = np.array([3.0 + 0.1j])
    base = assemble(plate, om, k, np.zeros((n_if, 1)))[0]
    rows = []
    for i in range(n_if):
        c = np.zeros((n_if, 1))
        c[i] = np.inf
        diff = np.nonzero(np.any(assemble(plate, om, k, c)[0] != base, axis=1))[0]
        if diff.size != 1:
            raise RuntimeError(f"interface {i}: {diff.size} rows depend on C (expected 1)")
        rows.append(int(diff[0]))
    return tuple(rows)


def _waves(plate: Plate, omega: np.ndarray, k: np.ndarray) -> list:
    cache: dict = {}
    out = []
    for layer in plate.layers:
        if layer.key() not in cache:
            cache[layer.key()] = layer_waves(layer, omega, k)
        out.append(cache[layer.key()])
    return out


def node_matrix(plate: Plate, omega: np.ndarray, k: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Un-equilibrated node matrix (S, 4N, 4N) for complex C of shape (N-1, S) or (N-1,);
    infinite (bonded) entries must be real inf."""
    omega = np.asarray(omega)
    k = np.asarray(k, dtype=complex)
    shape = np.broadcast_shapes(omega.shape, k.shape)
    c = np.asarray(c, dtype=complex)
    if c.ndim == 1:
        c = c[:, None] * np.ones(shape)
    if not np.any(c.imag != 0):
        return assemble(plate, omega, k, c.real)
    bonded = np.isinf(c.real)
    c_abs = np.where(bonded, 0.0, np.abs(c))
    # reference real C where the row weights are O(1) (g = |w| C / (mu/h) ~ 1)
    lay = plate.layers[0]
    c_ref = np.where(c_abs > 0, c_abs, lay.shear_modulus / lay.thickness_m / np.abs(omega))
    m0 = assemble(plate, omega, k, np.zeros(c.shape))
    m_inf = assemble(plate, omega, k, np.full(c.shape, np.inf))
    m_ref = assemble(plate, omega, k, c_ref)
    m = m0.copy()
    for i, r in enumerate(_slip_rows(plate)):
        r0, ri, rr = m0[..., r, :], m_inf[..., r, :], m_ref[..., r, :]
        # least squares rr = s r0 + t ri  (t = s lam_ref)
        a = np.stack([r0, ri], axis=-1)
        ah = np.conj(np.swapaxes(a, -1, -2))
        st = np.linalg.solve(ah @ a, (ah @ rr[..., None]))[..., 0]
        lam = st[..., 1] / st[..., 0] * (np.where(bonded[i], 0.0, c[i]) / c_ref[i])
        row = r0 + lam[..., None] * ri
        m[..., r, :] = np.where(bonded[i][..., None], ri, row)
    return m


def solve_fields_complex(
    plate: Plate,
    omega: np.ndarray,
    k: np.ndarray,
    c: np.ndarray,
    pz: np.ndarray,
    face: str = "bottom",
    chunk: int = 4096,
) -> tuple[np.ndarray, np.ndarray]:
    """Like ``rmm.system.solve_fields`` for complex C (N-1, S): (w_bot, w_top) (S, N, 4)."""
    k = np.asarray(k, dtype=complex).ravel()
    omega = np.broadcast_to(np.asarray(omega), k.shape)
    pz = np.broadcast_to(np.asarray(pz, dtype=complex), k.shape)
    c = np.asarray(c, dtype=complex)
    if c.ndim == 1:
        c = np.broadcast_to(c[:, None], (c.size, k.size))
    n = plate.n_layers
    w_bot = np.empty((k.size, n, 4), dtype=complex)
    w_top = np.empty((k.size, n, 4), dtype=complex)
    for start in range(0, k.size, chunk):
        sl = slice(start, min(start + chunk, k.size))
        m = node_matrix(plate, omega[sl], k[sl], c[:, sl])
        f = load_vector(n, pz[sl], 0.0, face)
        m, f = equilibrate(m, f)
        amps = np.linalg.solve(m, f[..., None])[..., 0]
        w_bot[sl], w_top[sl] = fields_from_amplitudes(_waves(plate, omega[sl], k[sl]), amps)
    return w_bot, w_top
