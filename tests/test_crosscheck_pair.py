"""Pair-level cross-check: two spheres squeezing in YADE vs the plugin vs the formula.

Normal squeeze at constant approach speed v: the plugin gives 6 pi eta R*^2 v / h
(R* = r1 r2 / (r1 + r2)); YADE's law gives (3/2) pi eta a_m^2 v / u with a_m the mean radius,
identical for equal spheres and a_m^2 / (4 R*^2) = 1.0580 times larger for r2 / r1 = 1.4.
"""

from __future__ import annotations

import csv
import math
import re
import shutil

import numpy as np
import pytest
from crosscheck_helpers import ETA, needs_yade, run_yade, write_json

V = 0.01


def _yade_squeeze(folder, r1: float, r2: float) -> np.ndarray:
    params = write_json(
        folder / f"pair_{r2}.json",
        {
            "r1": r1,
            "r2": r2,
            "eta": ETA,
            "kn": 1.0e7,
            "velocity": V,
            "gap_start": 0.1,
            "gap_end": 0.004,
            "roughness": 0.0,
            "samples": 200,
            "timeout_s": 60,
        },
    )
    out = folder / f"pair_{r2}.csv"
    proc = run_yade("pair_squeeze.py", [params, out])
    assert proc.returncode == 0, proc.stderr
    rows = list(csv.DictReader(out.open()))
    return np.array(
        [[float(r["gap"]), float(r["fluid_gap"]), float(r["lubrication_force"])] for r in rows]
    )


@pytest.fixture(scope="module")
def yade_pairs(tmp_path_factory) -> dict[float, np.ndarray]:
    """YADE squeeze series (gap, film gap, lubrication force) for r2 = 1 and 1.4 (r1 = 1)."""
    if shutil.which("yade") is None:
        pytest.skip("Debian's yade not installed")
    folder = tmp_path_factory.mktemp("yade_pair")
    return {r2: _yade_squeeze(folder, 1.0, r2) for r2 in (1.0, 1.4)}


def plugin_squeeze(plugin_so, tmp_path, r1: float, r2: float, gaps: list[float]) -> dict:
    from stf.run.lammps import run_lammps
    from stf.run.paths import lmp_executable  # noqa: F401  (fails clearly without the wheel)

    log = tmp_path / f"lmp_{r2}.log"
    text = run_lammps(
        __import__("pathlib").Path(__file__).resolve().parents[1]
        / "lammps_inputs"
        / "crosscheck_pair.in",
        log,
        {"r1": r1, "r2": r2, "eta": ETA, "v": V, "hmin": 1.0e-4, "hmax": 0.5, "gaps": gaps},
        plugin=plugin_so,
    )
    found = {}
    for m in re.finditer(r"^PAIR_FORCE (\S+) (\S+) (\S+)$", text, re.MULTILINE):
        h, f1, f2 = map(float, m.groups())
        found[round(h, 12)] = (f1, f2)
    return found


@needs_yade
@pytest.mark.parametrize("r2", [1.0, 1.4])
def test_yade_squeeze_follows_mean_radius_formula(yade_pairs, r2):
    data = yade_pairs[r2]
    assert len(data) > 50
    a_m = 0.5 * (1.0 + r2)
    expected = 1.5 * math.pi * ETA * a_m**2 * V / data[:, 1]
    np.testing.assert_allclose(data[:, 2], expected, rtol=2e-3)
    # film gap = geometric gap for a stiff surface spring
    np.testing.assert_allclose(data[:, 1], data[:, 0], rtol=1e-3)
    # the range covers a decade of gaps (0.1 .. 0.004)
    assert data[:, 0].max() > 0.09 and data[:, 0].min() < 0.005


@needs_yade
@pytest.mark.parametrize("r2", [1.0, 1.4])
def test_plugin_and_yade_agree_up_to_the_mean_radius_factor(plugin_so, tmp_path, yade_pairs, r2):
    gaps = [0.08, 0.04, 0.02, 0.01, 0.005]
    lmp = plugin_squeeze(plugin_so, tmp_path, 1.0, r2, gaps)
    r_star = r2 / (1.0 + r2)
    a_m = 0.5 * (1.0 + r2)
    yade = yade_pairs[r2]
    for h in gaps:
        f1, f2 = lmp[round(h, 12)]
        analytic = 6.0 * math.pi * ETA * r_star**2 * V / h
        assert f2 == pytest.approx(analytic, rel=1e-10)  # repulsive on the approaching sphere
        assert f1 == pytest.approx(-f2, rel=1e-12)  # Newton's third law
        f_yade = np.interp(h, yade[::-1, 0], yade[::-1, 2])
        assert f_yade / f2 == pytest.approx(a_m**2 / (4.0 * r_star**2), rel=3e-3)
    if r2 == 1.4:
        assert a_m**2 / (4.0 * r_star**2) == pytest.approx(1.0580, abs=1e-4)
