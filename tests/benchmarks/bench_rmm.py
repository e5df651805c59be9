"""Benchmark of the RMM solver (not a test): ``python tests/benchmarks/bench_rmm.py``.

1. The same (w, k) grid solved by the vectorised batched solve (rmm.system.solve_fields)
   and by a per-(w, k) Python loop (assemble one 20x20 system, numpy.linalg.solve):
   speed-up and systems per second.
2. Wall time of the default frequency sweep (config.yaml rmm section, bonded and STF
   with the study's quadratic law at the unit load) and of one blast run (STF).
Prints a table and the machine load (numbers on a loaded machine are provisional).
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np
import yaml

from rmm.blast import blast_response
from rmm.config import STUDY_QUADRATIC_LAW, build_model, validate_plate_config
from rmm.contour import contour
from rmm.response import frequency_response
from rmm.system import _all_layer_waves, assemble, equilibrate, load_vector, solve_fields

ROOT = Path(__file__).resolve().parents[2]


def _default_cfg(law) -> dict:
    section = yaml.safe_load((ROOT / "config.yaml").read_text())["rmm"]
    section = dict(section)
    section["interfaces"] = [
        dict(itf, law=law) if itf.get("type") == "stf" else itf for itf in section["interfaces"]
    ]
    return validate_plate_config(section)


def bench_grid(n_freq: int, repeat: int) -> dict:
    cfg = _default_cfg(STUDY_QUADRATIC_LAW)
    m = build_model(cfg)
    plate = m["plate"]
    f = np.geomspace(100.0, 20000.0, n_freq)
    om = 2 * np.pi * f
    k, _ = contour(plate, om, m["numerics"].contour)
    nk = k.shape[1]
    c = np.full(plate.n_layers - 1, 2.0e3)  # a 1 mm film of ~2 Pa s
    om_flat = np.repeat(om, nk)
    k_flat = k.ravel()
    best_vec = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        wb, wt = solve_fields(plate, om_flat, k_flat, c, 1.0)
        best_vec = min(best_vec, time.perf_counter() - t0)
    t0 = time.perf_counter()
    loop_uz = np.empty(k_flat.size, dtype=complex)
    for s in range(k_flat.size):
        oo = om_flat[s : s + 1]
        kk = k_flat[s : s + 1]
        waves = _all_layer_waves(plate, oo, kk)
        mat = assemble(plate, oo, kk, c, waves=waves)
        rhs = load_vector(plate.n_layers, np.ones(1), 0.0, "bottom")
        mat, rhs = equilibrate(mat, rhs)
        amps = np.linalg.solve(mat[0], rhs[0])
        eu, ed, ph = waves[-1]
        up, dn = amps[-4:-2], amps[-2:]
        loop_uz[s] = (eu[0] @ (ph[0] * up) + ed[0] @ dn)[1]
    t_loop = time.perf_counter() - t0
    err = np.max(np.abs(loop_uz - wt[:, -1, 1])) / np.max(np.abs(wt[:, -1, 1]))
    n = k_flat.size
    return {
        "systems": n,
        "size": 4 * plate.n_layers,
        "t_vec": best_vec,
        "t_loop": t_loop,
        "speedup": t_loop / best_vec,
        "sys_per_s_vec": n / best_vec,
        "sys_per_s_loop": n / t_loop,
        "max_rel_diff": err,
    }


def bench_sweep() -> dict:
    cfg = _default_cfg(STUDY_QUADRATIC_LAW)
    out = {}
    for name, itf in (("bonded", {"type": "bonded"}), ("stf_unit", None)):
        c = dict(cfg)
        if itf is not None:
            c["interfaces"] = [itf] * len(cfg["interfaces"])
        m = build_model(c)
        t0 = time.perf_counter()
        res = frequency_response(m["plate"], m["frequencies"], m["load"], m["numerics"], m["stf"])
        out[name] = (time.perf_counter() - t0, res.frequency_hz.size, int(res.iterations.max()))
    m = build_model(cfg)
    t0 = time.perf_counter()
    b = blast_response(m["plate"], m["blast"], m["numerics"], m["stf"])
    out["blast_stf"] = (time.perf_counter() - t0, m["blast"].time_samples // 2 + 1, b.iterations)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--freqs", type=int, default=8, help="frequencies of the loop comparison")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    g = bench_grid(args.freqs, args.repeat)
    print(f"grid: {g['systems']} systems of {g['size']}x{g['size']} (same grid both ways)")
    print(f"{'method':<28}{'wall s':>10}{'systems/s':>14}")
    print(f"{'vectorised (batched)':<28}{g['t_vec']:>10.3f}{g['sys_per_s_vec']:>14.0f}")
    print(f"{'per-(w,k) Python loop':<28}{g['t_loop']:>10.3f}{g['sys_per_s_loop']:>14.0f}")
    print(f"speed-up {g['speedup']:.1f}x, max relative difference {g['max_rel_diff']:.1e}")
    print(f"{'run (default config)':<28}{'wall s':>10}{'freqs':>8}{'iters':>7}")
    for name, (t, nf, it) in bench_sweep().items():
        print(f"{name:<28}{t:>10.2f}{nf:>8d}{it:>7d}")
    load = os.getloadavg()
    print(f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
