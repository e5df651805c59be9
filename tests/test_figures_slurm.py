"""The SLURM profile on a real one-node SLURM (Debian's slurm-wlm + munge) on localhost.

Opt-in (it starts root daemons and runs the tiny workflow twice):

    STF_SLURM_TEST=1 .venv/bin/pytest -m slurm tests/test_figures_slurm.py

The work is done by tests/slurm/run_local_slurm.sh (runnable by hand); this wrapper checks
that every job went through sbatch and that the results equal the local run's byte for byte.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "tests" / "slurm" / "run_local_slurm.sh"

pytestmark = [
    pytest.mark.slurm,
    pytest.mark.slow,
    pytest.mark.skipif(
        os.environ.get("STF_SLURM_TEST") != "1", reason="set STF_SLURM_TEST=1 to run"
    ),
    pytest.mark.skipif(
        shutil.which("slurmctld") is None or shutil.which("munged") is None,
        reason="needs slurm-wlm and munge (apt-get install -y slurm-wlm munge)",
    ),
    pytest.mark.skipif(os.geteuid() != 0, reason="slurmd must run as root"),
]


def test_local_slurm_runs_tiny_config_with_identical_tables(tmp_path: Path) -> None:
    proc = subprocess.run(
        ["bash", str(SCRIPT), str(tmp_path / "work")],
        capture_output=True,
        text=True,
        timeout=3600,
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    submitted = int(re.search(r"(\d+) jobs submitted through sbatch", out).group(1))
    compared = re.search(r"(\d+) files compared, (\d+) differences", out)
    assert submitted >= 1, out
    assert int(compared.group(1)) >= 2 and int(compared.group(2)) == 0, out
    # Every non-local job of the SLURM run was a SLURM job with its own log.
    logs = list((tmp_path / "work" / "slurm" / ".snakemake" / "slurm_logs").rglob("*.log"))
    assert len(logs) == submitted, out
