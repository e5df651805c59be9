"""Run the workflow in a scratch copy of the repository (for end-to-end tests)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = str(Path(sys.executable).parent / "snakemake")
SOURCES = ("Snakefile", "config.yaml", "workflow", "lammps_inputs", "plugins", "profiles", "tests")
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", ".pytest_cache", "build")


def copy_workflow(dest: Path) -> Path:
    """Copy the workflow's sources (no results, logs or environment) into ``dest``."""
    dest.mkdir(parents=True, exist_ok=True)
    for name in SOURCES:
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, dest / name, ignore=IGNORE, dirs_exist_ok=True)
        else:
            shutil.copy2(source, dest / name)
    return dest


def snakemake(
    workdir: Path, *args: str, check: bool = True, timeout: float = 1200
) -> subprocess.CompletedProcess[str]:
    """Run the environment's snakemake in ``workdir`` and return the finished process."""
    proc = subprocess.run(
        [SNAKEMAKE, *args], cwd=workdir, capture_output=True, text=True, timeout=timeout
    )
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def tiny_args(cores: int = 2) -> list[str]:
    """Arguments of a tiny end-to-end run.

    ``--replace-workflow-config`` makes tiny.yaml replace config.yaml instead of being
    merged into it key by key (a merge would keep config.yaml's extra states and rates).
    """
    return [
        "--cores",
        str(cores),
        "--replace-workflow-config",
        "--configfile",
        "tests/config/tiny.yaml",
    ]


def comparison_law() -> dict:
    """The study's quadratic law as config.yaml gives it (rmm.workflow.comparison_law)."""
    import yaml

    return yaml.safe_load((ROOT / "config.yaml").read_text())["rmm"]["workflow"]["comparison_law"]


def plate_cfg(section: dict, suspension: dict | None = None, **workflow) -> dict:
    """The workflow's validated rmm section (stf.plate_cases.plate_settings) of ``section``
    with the ``workflow:`` keys given, config.yaml's comparison law unless given."""
    from stf.plate_cases import plate_settings

    wf = {"comparison_law": comparison_law(), **workflow}
    return plate_settings({**section, "workflow": wf}, suspension=suspension)
