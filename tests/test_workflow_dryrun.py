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


@pytest.mark.parametrize("configfile", [None, "tests/config/tiny.yaml"])
def test_full_dag_dry_runs(configfile: str | None) -> None:
    args = [] if configfile is None else ["--configfile", configfile]
    output = dry_run(*args)
    for rule in ("make_packing", "all"):
        assert rule in output


def test_lint_is_clean() -> None:
    ruff = str(Path(sys.executable).parent / "ruff")
    proc = subprocess.run([ruff, "check", "."], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout
