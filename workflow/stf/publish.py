"""Run the study and publish its tables with their provenance (``make study``).

``python -m stf.publish --out docs/results/study -- snakemake --cores 2 --configfile ...``,
from the repository root, runs the command, appends one entry (command, commit, start, end,
wall time, the CPU time of the command's processes, exit status) to ``OUT/run.json`` per
invocation (the command as run from the repository root, with no absolute path of the
machine: ``relative_command``; an interrupted study resumes with the same command, so the wall
and CPU times of the study are the sums over entries), and on success copies the study's
tables into ``OUT`` with the summed CPU time of the jobs (Snakemake's ``benchmarks/``, where
rules have ``benchmark:`` files). A result is published from one commit: a ``run.json`` that
records another commit is refused (exit 2) before the command runs; publish into a fresh
folder (or remove it) to start over.
``run.json`` also lists every Snakemake invocation of the checkout from its log's first and
last job time stamps (``snakemake_invocations``), which counts killed invocations too.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import time
from collections.abc import Sequence
from datetime import UTC, datetime
from pathlib import Path

import pandas as pd

from stf.io.json_files import write_json

#: the published tables and fit figures (source under results/ -> name in OUT)
TABLES = {
    "results/micro/periodic/viscosity.csv": "periodic_viscosity.csv",
    "results/micro/periodic/flow_curve_stress.csv": "periodic_flow_curve_stress.csv",
    "results/micro/periodic/viscosity_runs.csv": "periodic_viscosity_runs.csv",
    "results/micro/cone_plate/viscosity.csv": "cone_plate_viscosity.csv",
    "results/crosscheck/crosscheck.csv": "crosscheck.csv",
    "results/fit/law.json": "law.json",
    "results/fit/models.csv": "models.csv",
    "results/rmm/summary.json": "plate_summary.json",
    "results/figures/fit_stress_space.png": "fit_stress_space.png",
    "results/figures/fit_flow_curve.png": "fit_flow_curve.png",
}
#: the periodic stage's tables and the onset figure alone (sweeps of the periodic stage such as
#: profiles/onset, whose commands target only this stage)
PERIODIC_TABLES = {
    "results/micro/periodic/flow_curve_stress.csv": "flow_curve_stress.csv",
    "results/micro/periodic/viscosity.csv": "flow_curve_rate.csv",
    "results/micro/periodic/viscosity_runs.csv": "runs.csv",
    "results/micro/periodic/controller_stability.csv": "controller_stability.csv",
    "results/micro/periodic/onset_stress.csv": "onset_stress.csv",
    "results/figures/onset.png": "onset.png",
    "results/figures/onset.csv": "onset.csv",
}
#: the convergence matrix of the periodic cell (profiles/convergence)
CONVERGENCE_TABLES = {
    "results/micro/periodic/convergence.csv": "convergence.csv",
    "results/micro/periodic/extrapolated.csv": "extrapolated.csv",
    "results/micro/periodic/viscosity_runs.csv": "runs.csv",
    "results/figures/convergence.png": "convergence.png",
    "results/figures/convergence.csv": "convergence_figure.csv",
}
#: the oscillatory grid (profiles/oscillatory_grid), its steady references and the plate's
#: design map under both film laws
OSCILLATORY_TABLES = {
    "results/micro/periodic/oscillatory.csv": "oscillatory.csv",
    "results/micro/periodic/oscillatory_cox_merz.csv": "oscillatory_cox_merz.csv",
    "results/micro/periodic/viscosity.csv": "steady_viscosity.csv",
    "results/micro/periodic/flow_curve_stress.csv": "steady_flow_curve_stress.csv",
    "results/fit/oscillatory_law.json": "oscillatory_law.json",
    "results/fit/law.json": "law.json",
    "results/rmm/design_map.csv": "design_map.csv",
    "results/figures/oscillatory_moduli.png": "oscillatory_moduli.png",
    "results/figures/lissajous.png": "lissajous.png",
}
#: the oscillatory cell at three contact stiffnesses (profiles/oscillatory_stiffness)
OSCILLATORY_STIFFNESS_TABLES = {
    "results/micro/periodic/oscillatory.csv": "oscillatory.csv",
}
#: the Couette gap series, its wall correction and the periodic bulk it is checked against
#: (profiles/gap_series)
GAP_SERIES_TABLES = {
    "results/micro/couette/gap_series.csv": "gap_series.csv",
    "results/micro/couette/runs.csv": "runs.csv",
    "results/micro/couette/wall_correction.csv": "wall_correction.csv",
    "results/micro/periodic/viscosity.csv": "periodic_viscosity.csv",
    "results/figures/couette_profiles.png": "couette_profiles.png",
}
#: --tables choice -> the tables it publishes
TABLE_SETS = {
    "study": TABLES,
    "periodic": PERIODIC_TABLES,
    "convergence": CONVERGENCE_TABLES,
    "oscillatory": OSCILLATORY_TABLES,
    "oscillatory_stiffness": OSCILLATORY_STIFFNESS_TABLES,
    "gap_series": GAP_SERIES_TABLES,
}
LOG_STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ +\d+:\d\d:\d\d \d{4})\]$")


def commit() -> str:
    """The checkout's commit (with ``-dirty`` if the work tree has changes)."""
    out = subprocess.run(
        ["git", "describe", "--always", "--dirty", "--abbrev=40"],
        capture_output=True,
        text=True,
        check=False,
    )
    return out.stdout.strip() or "unknown"


def relative_command(command: Sequence[str], root: Path) -> str:
    """``command`` as one line that names no absolute path of this machine: paths inside
    ``root`` (also the values of ``--option=PATH`` and ``key=PATH``) relative to it, an
    executable outside it by its name (as found on PATH), any other path relative to ``root``."""

    def relative(arg: str, executable: bool) -> str:
        path = Path(arg)
        if not path.is_absolute():
            return arg
        if path.is_relative_to(root):
            return path.relative_to(root).as_posix()
        return path.name if executable else os.path.relpath(path, root)

    words = []
    for i, arg in enumerate(command):
        key, sep, value = arg.partition("=")
        if sep:
            words.append(f"{key}={relative(value, False)}")
        else:
            words.append(relative(arg, i == 0))
    return " ".join(words)


def benchmark_cpu_seconds(folder: Path = Path("benchmarks")) -> float:
    """Summed ``cpu_time`` of every job benchmark (Snakemake ``benchmark:`` files)."""
    total = 0.0
    for path in folder.rglob("*.tsv"):
        table = pd.read_csv(path, sep="\t")
        if "cpu_time" in table.columns:
            total += float(pd.to_numeric(table["cpu_time"], errors="coerce").fillna(0.0).sum())
    return total


def snakemake_invocations(folder: Path = Path(".snakemake/log")) -> list[dict]:
    """Start, end and wall time of every Snakemake invocation of this checkout, from the first
    and last job time stamps of its log (also for invocations that were killed)."""
    entries = []
    for path in sorted(folder.glob("*.snakemake.log")):
        stamps = [
            datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y")
            for m in map(LOG_STAMP.match, path.read_text().splitlines())
            if m
        ]
        if stamps:
            entries.append(
                {
                    "log": path.name,
                    "first_job_start": stamps[0].isoformat(),
                    "last_job_end": stamps[-1].isoformat(),
                    "wall_time_s": (stamps[-1] - stamps[0]).total_seconds(),
                }
            )
    return entries


def children_cpu_seconds() -> float:
    """User + system CPU time of this process's finished (and waited-for) descendants: the
    command's processes and theirs, e.g. every Snakemake job run locally."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def recorded_commits(out: Path) -> list[str]:
    """The commits of the invocations OUT/run.json records, in order of first appearance."""
    path = out / "run.json"
    if not path.exists():
        return []
    invocations = json.loads(path.read_text()).get("invocations", [])
    return list(dict.fromkeys(str(e.get("commit")) for e in invocations))


def absolute_paths(value: object, root: Path) -> list[str]:
    """The strings in ``value`` (nested dicts and lists) that hold an absolute path: one
    starting with "/" or naming ``root``."""
    if isinstance(value, dict):
        return [s for v in value.values() for s in absolute_paths(v, root)]
    if isinstance(value, list):
        return [s for v in value for s in absolute_paths(v, root)]
    if isinstance(value, str) and (value.startswith("/") or str(root) in value):
        return [value]
    return []


def record(out: Path, entry: dict) -> dict:
    """Append ``entry`` to OUT/run.json and return the whole record: the sums of wall and CPU
    time over the invocations, their commit and whether there is one (``one_commit``).
    Raises ValueError (writing nothing) if the record would hold an absolute path."""
    path = out / "run.json"
    data = json.loads(path.read_text()) if path.exists() else {"invocations": []}
    data["invocations"].append(entry)
    commits = list(dict.fromkeys(str(e.get("commit")) for e in data["invocations"]))
    data["commit"] = commits[0] if len(commits) == 1 else commits
    data["one_commit"] = len(commits) == 1
    data["wall_time_s"] = round(sum(e["wall_time_s"] for e in data["invocations"]), 1)
    cpu = [e.get("cpu_time_s", 0.0) for e in data["invocations"]]
    data["cpu_time_s"] = round(sum(cpu), 1)
    data["snakemake_invocations"] = snakemake_invocations()
    leaked = absolute_paths(data, Path.cwd())
    if leaked:
        raise ValueError(f"{path}: would record absolute paths {leaked[:3]}")
    write_json(path, data, sort_keys=False)
    return data


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="folder of the published tables")
    parser.add_argument(
        "--tables",
        choices=sorted(TABLE_SETS),
        default="study",
        help="which tables to publish: the whole study's or the periodic stage's alone",
    )
    parser.add_argument("command", nargs=argparse.REMAINDER, help="-- then the study's command")
    args = parser.parse_args(argv)
    command = [c for c in args.command if c != "--"]
    if not command:
        parser.error("give the study's command after --")
    current = commit()
    others = [c for c in recorded_commits(args.out) if c != current]
    if others:
        print(
            f"stf.publish: error: {args.out / 'run.json'} records commit {others[0]}, this "
            f"checkout is {current}: a result is published from one commit (publish into a "
            "fresh folder, or remove run.json)",
            file=sys.stderr,
        )
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    start = datetime.now(UTC)
    t0, cpu0 = time.perf_counter(), children_cpu_seconds()
    status = 130  # an interruption is recorded too: the study's wall time is the sum
    try:
        status = subprocess.run(command, check=False).returncode
    finally:
        times = (time.perf_counter() - t0, children_cpu_seconds() - cpu0)
        publish(args.out, command, start, times, status, TABLE_SETS[args.tables])
    return status


def publish(
    out: Path,
    command: list[str],
    start: datetime,
    times: tuple[float, float],
    status: int,
    tables: dict[str, str] = TABLES,
) -> None:
    """Record one invocation (``times``: its wall and its processes' CPU time, s); on success
    copy ``tables`` (source -> name in ``out``; a stale copy of a table the run no longer
    produces is dropped)."""
    wall, cpu = times
    entry = {
        "command": relative_command(command, Path.cwd()),
        "commit": commit(),
        "start_utc": start.isoformat(timespec="seconds"),
        "wall_time_s": round(wall, 1),
        "cpu_time_s": round(cpu, 1),
        "exit_status": status,
    }
    if status == 0:
        for source, name in tables.items():
            if Path(source).exists():
                shutil.copy(source, out / name)
            else:
                (out / name).unlink(missing_ok=True)
        entry["job_cpu_time_s"] = round(benchmark_cpu_seconds(), 1)
    record(out, entry)


if __name__ == "__main__":
    sys.exit(main())
