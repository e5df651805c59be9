"""Compare two result trees file by file (reproducibility, interruption and SLURM tests).

Usable as a script: ``python tests/figures_helpers.py DIR_A DIR_B`` prints the differences
and exits 1 if there are any.
"""

from __future__ import annotations

import hashlib
import json
import re
import sys
from collections.abc import Iterable
from pathlib import Path

# Build products that embed their build folder (debug info) and are not tables.
SKIP_SUFFIXES = (".so", ".o", ".a", ".html")
SKIP_PARTS = ("build", "__pycache__", ".snakemake")
# Scratch folders of running jobs (results/.../.tmp_*; a crashed job leaves its own behind).
SCRATCH_PREFIX = ".tmp"
# Keys that measure the machine, not the physics (wall time, throughput). They appear only in
# the per-run summary.json files; a summary that differs only in these is reported as "equal
# apart from timings". Every table (CSV) and every other file must be byte-identical.
VOLATILE = re.compile(r"(wall_time|atom_steps_per_s|steps_per_second|slowdown|elapsed)")


def result_files(root: Path, skip_suffixes: Iterable[str] = SKIP_SUFFIXES) -> dict[str, str]:
    """Map each file under ``root`` (relative path) to its SHA-256."""
    skip = tuple(skip_suffixes)
    found: dict[str, str] = {}
    for path in sorted(root.rglob("*")):
        if not path.is_file() or path.name.endswith(skip):
            continue
        rel = path.relative_to(root)
        if any(part in SKIP_PARTS or part.startswith(SCRATCH_PREFIX) for part in rel.parts):
            continue
        found[rel.as_posix()] = hashlib.sha256(path.read_bytes()).hexdigest()
    return found


def _numeric_detail(a: Path, b: Path) -> str:
    """For two CSV tables that differ: the largest relative difference per column."""
    try:
        import numpy as np
        import pandas as pd

        ta, tb = pd.read_csv(a), pd.read_csv(b)
    except Exception as exc:  # not a table: the byte difference is all we can say
        return f"not comparable as tables ({type(exc).__name__})"
    if list(ta.columns) != list(tb.columns) or len(ta) != len(tb):
        return (
            f"shape/columns differ: {ta.shape} {list(ta.columns)} vs {tb.shape} {list(tb.columns)}"
        )
    parts = []
    for col in ta.columns:
        if pd.api.types.is_numeric_dtype(ta[col]) and pd.api.types.is_numeric_dtype(tb[col]):
            x, y = ta[col].to_numpy(float), tb[col].to_numpy(float)
            with np.errstate(divide="ignore", invalid="ignore"):
                rel = np.abs(x - y) / np.maximum(np.abs(x), np.abs(y))
            rel = np.nan_to_num(rel, nan=0.0)
            if rel.max() > 0:
                parts.append(f"{col}: max rel diff {rel.max():.3g}")
        elif not ta[col].equals(tb[col]):
            parts.append(f"{col}: text differs")
    return "; ".join(parts) or "same values, different text formatting"


def _strip_volatile(obj: object) -> object:
    if isinstance(obj, dict):
        return {k: _strip_volatile(v) for k, v in obj.items() if not VOLATILE.search(str(k))}
    if isinstance(obj, list):
        return [_strip_volatile(v) for v in obj]
    return obj


def equal_apart_from_timings(a: Path, b: Path) -> bool:
    """True if two JSON summaries are equal once the VOLATILE keys are dropped."""
    if a.suffix != ".json":
        return False
    try:
        ja, jb = json.loads(a.read_text()), json.loads(b.read_text())
    except ValueError:
        return False
    return _strip_volatile(ja) == _strip_volatile(jb)


def compare_trees(
    a: Path,
    b: Path,
    skip_suffixes: Iterable[str] = SKIP_SUFFIXES,
    timings: list[str] | None = None,
) -> list[str]:
    """Differences between the result trees ``a`` and ``b``; empty if identical.

    Files must be byte-identical, except JSON run summaries that differ only in timing keys
    (:data:`VOLATILE`); their names are appended to ``timings`` if a list is given.
    """
    fa, fb = result_files(Path(a), skip_suffixes), result_files(Path(b), skip_suffixes)
    problems = [f"only in {a}: {name}" for name in sorted(fa.keys() - fb.keys())]
    problems += [f"only in {b}: {name}" for name in sorted(fb.keys() - fa.keys())]
    for name in sorted(fa.keys() & fb.keys()):
        if fa[name] != fb[name]:
            if equal_apart_from_timings(Path(a) / name, Path(b) / name):
                if timings is not None:
                    timings.append(name)
                continue
            detail = ""
            if name.endswith(".csv"):
                detail = " (" + _numeric_detail(Path(a) / name, Path(b) / name) + ")"
            problems.append(f"differs: {name}{detail}")
    return problems


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print("usage: figures_helpers.py DIR_A DIR_B", file=sys.stderr)
        return 2
    a, b = Path(argv[0]), Path(argv[1])
    timings: list[str] = []
    problems = compare_trees(a, b, timings=timings)
    count = len(result_files(a))
    for line in problems:
        print(line)
    for name in timings:
        print(f"equal apart from timing keys: {name}")
    print(f"{count} files compared, {len(problems)} differences")
    return 1 if problems or count == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))


# ---- a shared tiny reference run ---------------------------------------------------------------
JOB_STARTED = re.compile(r"^(?:local)?rule (\w+):$", re.MULTILINE)
JOB_FINISHED = re.compile(r"^Finished jobid: \d+ \(Rule: (\w+)\)$", re.MULTILINE)


def copy_sources(source: Path, dest: Path) -> Path:
    """Copy the workflow sources of the run folder ``source`` (not its results) to ``dest``.

    Used instead of copying the repository so that a run compared with the reference runs the
    very same code even if the repository changed in between.
    """
    import shutil

    from workflow_helpers import IGNORE, SOURCES

    dest.mkdir(parents=True, exist_ok=True)
    for name in SOURCES:
        src = Path(source) / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=IGNORE, dirs_exist_ok=True)
        elif src.exists():
            shutil.copy2(src, dest / name)
    return dest


def scratch_files(root: Path) -> list[str]:
    """Files under ``root`` inside jobs' scratch folders (names starting with .tmp)."""
    return sorted(
        p.relative_to(root).as_posix()
        for p in Path(root).rglob("*")
        if p.is_file() and any(x.startswith(SCRATCH_PREFIX) for x in p.relative_to(root).parts)
    )


def snapshot_env(workdir: Path) -> dict[str, str]:
    """Environment in which a run in ``workdir`` imports ``stf`` and ``rmm`` from its own copy.

    The project is installed editable, so by default every copy would import the repository's
    live modules; PYTHONPATH comes before the editable finder.
    """
    import os

    env = dict(os.environ)
    paths = [str(Path(workdir) / "workflow"), str(Path(workdir))]
    env["PYTHONPATH"] = os.pathsep.join(paths + [p for p in [env.get("PYTHONPATH")] if p])
    return env


def smk(workdir: Path, *args: str, check: bool = True, timeout: float = 1800):
    """Run snakemake in ``workdir`` with its own code (:func:`snapshot_env`)."""
    import subprocess

    from workflow_helpers import SNAKEMAKE

    proc = subprocess.run(
        [SNAKEMAKE, *args], cwd=workdir, capture_output=True, text=True, timeout=timeout,
        env=snapshot_env(workdir),
    )  # fmt: skip
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def run_args(cores: int = 2) -> list[str]:
    """The tiny run's arguments; ``STF_TEST_EXTRA_CONFIG=FILE.yaml`` is merged over tiny.yaml
    (a debugging aid while a stage fails at tiny size, e.g. ``crosscheck: {enabled: false}``)."""
    import os

    from workflow_helpers import tiny_args

    extra = os.environ.get("STF_TEST_EXTRA_CONFIG")
    return tiny_args(cores) + ([str(Path(extra).resolve())] if extra else [])


def tiny_reference(base: Path, timeout: float = 1800) -> Path:
    """Folder of one complete, uninterrupted tiny run (made once per pytest session).

    ``STF_TINY_REFERENCE=DIR`` reuses a finished tiny run in DIR (its ``results/``) instead.
    """
    import os

    from workflow_helpers import copy_workflow

    given = os.environ.get("STF_TINY_REFERENCE")
    if given:
        return Path(given)
    folder = Path(base) / "tiny_reference"
    done = folder / "REFERENCE_DONE"
    if not done.exists():
        copy_workflow(folder)
        proc = smk(folder, *run_args(2), timeout=timeout)
        (folder / "reference.log").write_text(proc.stdout + proc.stderr)
        done.write_text("complete\n")
    return folder
