"""Shared pytest fixtures.

``plugin_so``: the lubricate/stf LAMMPS plugin built once per test session from the current
sources in plugins/lubricate_stf/ (one build shared by all pytest-xdist workers, guarded by a
file lock).
"""

from __future__ import annotations

import fcntl
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def plugin_so(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Path of a freshly built ``lubricate_stf_plugin.so`` (shared across xdist workers)."""
    from stf.plugin_build import build_plugin

    # getbasetemp() is per worker under xdist; its parent is shared by the whole session
    root = tmp_path_factory.getbasetemp()
    shared = root.parent if root.name.startswith("popen-gw") else root
    shared = shared / "lubricate_stf_plugin"
    shared.mkdir(parents=True, exist_ok=True)
    out = shared / "lubricate_stf_plugin.so"
    with (shared / "build.lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            if not out.is_file():
                build_plugin(out, shared / "build", log_file=shared / "build.log")
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
    return out
