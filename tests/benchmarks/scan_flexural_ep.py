"""Flexural root of the 5 x 0.02 m steel stack across the exceptional point (not a test):
``python tests/benchmarks/scan_flexural_ep.py [--count 12]``.

Four equal viscous films with C from C_opt = 1.44e7 to 8.09e7 Pa s/m (geometric), 1 kHz:
prints k, the loss-factor index eta = 2 (c_g/c_p) k''/k', c_g/c_p and flexural_converged,
and the CPU seconds of the batched call (time.process_time).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from rmm.design import material_plate
from rmm.flexural import flexural_wave
from rmm.plate import Interface


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=12)
    args = ap.parse_args()
    plate = material_plate("steel", 0.02, 5, Interface("viscous", c_eq_pa_s_per_m=1.0))
    c = np.geomspace(1.44e7, 8.09e7, args.count)
    cpu = time.process_time()
    fw = flexural_wave(plate, np.full(c.size, 1000.0), np.tile(c + 0j, (4, 1)))
    cpu = time.process_time() - cpu
    ratio = fw.group_velocity / fw.phase_velocity
    for ci, k, eta, r, ok in zip(
        c, fw.wavenumber, fw.loss_factor, ratio, fw.converged, strict=True
    ):
        print(f"C = {ci:.3g} Pa s/m: k = {k:.4f} rad/m, eta = {eta:.3f}, cg/cp = {r:.3f}, {ok}")
    print(f"CPU {cpu:.1f} s")


if __name__ == "__main__":
    main()
