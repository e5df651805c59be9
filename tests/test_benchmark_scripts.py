"""The benchmark scripts of `make bench` import the current package and parse their options
(they run outside the test suite, so a moved module would otherwise go unnoticed). A script is a
file of tests/benchmarks with a ``__main__`` block; the others (checkout.py) are what they
import."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

SCRIPTS = sorted(
    path
    for path in (Path(__file__).resolve().parent / "benchmarks").glob("*.py")
    if 'if __name__ == "__main__":' in path.read_text()
)


def test_every_benchmark_is_found() -> None:
    assert len(SCRIPTS) == 13 and "bench_periodic.py" in {s.name for s in SCRIPTS}


@pytest.mark.parametrize("script", SCRIPTS, ids=[s.name for s in SCRIPTS])
def test_benchmark_script_starts(script: Path) -> None:
    proc = subprocess.run(
        [sys.executable, str(script), "--help"], capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, proc.stderr.strip().splitlines()[-1:]
    assert "usage:" in proc.stdout
