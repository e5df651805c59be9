"""Snakemake builds the whole DAG of the default and the tiny configuration."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = str(Path(sys.executable).parent / "snakemake")


def dry_run(*args: str) -> str:
    proc = subprocess.run(
        [SNAKEMAKE, "-n", "--forceall", "--quiet", "rules", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout + proc.stderr


def job_counts(output: str) -> dict[str, int]:
    """Rule -> job count from the dry run's "Job stats" table."""
    counts: dict[str, int] = {}
    lines = output.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("Job stats"))
    for line in lines[start + 3 :]:
        parts = line.split()
        if len(parts) != 2 or not parts[1].isdigit():
            break
        counts[parts[0]] = int(parts[1])
    return counts


@pytest.mark.parametrize(
    ("configfile", "rate_jobs", "stress_jobs"),
    [(None, 3 + 2, 3), ("tests/config/tiny.yaml", 2 + 2, 1)],
)
def test_full_dag_dry_runs(configfile: str | None, rate_jobs: int, stress_jobs: int) -> None:
    """Every stage is in the DAG once per configured job: one plugin build and packing, one
    periodic job per (state, rate) and per (state, stress) of that state's lists, one fit.
    Default: frictional 3 rates + 3 stresses, frictionless its own 2 rates; tiny (merged over
    config.yaml): 2 rates per state, one stress (frictional)."""
    args = [] if configfile is None else ["--configfile", configfile]
    counts = job_counts(dry_run(*args))
    assert counts["build_plugin"] == 1
    assert counts["fit_viscosity"] == 1
    assert counts["all"] == 1
    assert counts["periodic_shear"] == rate_jobs
    assert counts["periodic_shear_stress"] == stress_jobs
