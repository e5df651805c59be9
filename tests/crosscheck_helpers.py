"""Shared helpers of the crosscheck tests (YADE runs in subprocesses, system Python)."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
YADE_DIR = ROOT / "workflow" / "yade"
ETA = 1.0 / (6.0 * math.pi)

needs_yade = pytest.mark.skipif(shutil.which("yade") is None, reason="Debian's yade not installed")


def run_yade(script: str, args: list, timeout: float = 120.0) -> subprocess.CompletedProcess:
    """``yade -n -x workflow/yade/<script> args`` (one OpenMP thread)."""
    return subprocess.run(
        ["yade", "-j", "1", "-n", "-x", str(YADE_DIR / script), *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        stdin=subprocess.DEVNULL,
    )


def write_json(path: Path, data: dict) -> Path:
    path.write_text(json.dumps(data))
    return path


def random_packing(n: int, phi: float, seed: int, gap: float):
    """A relaxed bidisperse periodic packing (radii 1 and 1.4, equal volumes) for tests."""
    from stf.crosscheck import packing as xc_packing
    from stf.geometry.packing import species_counts

    n_small, n_large = species_counts(n, 1.4, 1.0)
    radii = np.array([1.0] * n_small + [1.4] * n_large)
    box = (4.0 / 3.0 * math.pi * np.sum(radii**3) / phi) ** (1.0 / 3.0)
    rng = np.random.default_rng(seed)
    pos = rng.uniform(0.0, box, size=(n, 3))
    types = np.array([1] * n_small + [2] * n_large)
    p = xc_packing.Packing(np.arange(1, n + 1), types, radii, pos, np.array([box] * 3))
    return xc_packing.relax_packing(p, gap)
