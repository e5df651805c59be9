"""Interruption safety: kill a tiny run twice (Ctrl-C, then a crash), resume, compare.

1. Start the tiny workflow; once some jobs have finished and others are running, send SIGINT to
   its process group (Ctrl-C). Snakemake must stop; every result file must be either complete
   (equal to the uninterrupted reference run's) or an output of a killed job that Snakemake
   removed or marked incomplete (so that the next run redoes it).
2. Resume; once more jobs have finished, SIGKILL the whole process group (a crash: no clean-up).
   Every result file that differs from the reference must be an output Snakemake marked
   incomplete (a killed job's own scratch folder, results/.../.tmp_*, is not an output: listed,
   ignored; nor are the files a killed job's run folder holds beside its outputs, such as a
   LAMMPS dump that no rule declares: they appear with the outputs and go with them).
3. `--unlock`, then resume with `--rerun-incomplete` to the end: no job that had finished is run
   again (their outputs keep their mtimes), and the final results equal the reference run's
   (byte for byte; tables that carry wall-time columns apart from those columns).
"""

from __future__ import annotations

import base64
import os
import signal
import subprocess
import time
from collections import Counter
from pathlib import Path

import pytest
from workflow_helpers import (
    JOB_FINISHED,
    JOB_STARTED,
    SNAKEMAKE,
    compare_trees,
    copy_workflow,
    scratch_files,
    snakemake,
    snapshot_env,
    tiny_args,
)

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def reference(tiny_run: Path) -> Path:
    return tiny_run


def _default_sigint() -> None:
    # A background pytest may run with SIGINT ignored, and an ignored signal stays ignored
    # across exec: give snakemake the default disposition so it reacts as to Ctrl-C.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def start(workdir: Path, log: Path, *extra: str) -> subprocess.Popen:
    fh = log.open("w")
    proc = subprocess.Popen(
        [SNAKEMAKE, *extra, *tiny_args(2)],
        cwd=workdir,
        stdout=fh,
        stderr=subprocess.STDOUT,
        start_new_session=True,  # its own process group: the signal reaches the jobs too
        env=snapshot_env(workdir),
        preexec_fn=_default_sigint,
    )
    STARTED.append(proc)
    return proc


STARTED: list[subprocess.Popen] = []


@pytest.fixture(autouse=True)
def _stop_leftovers():
    """Never leave a snakemake (or its jobs) running when a test fails."""
    yield
    while STARTED:
        proc = STARTED.pop()
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def wait_for_jobs(proc: subprocess.Popen, log: Path, finished: int, timeout: float = 900) -> None:
    """Wait until ``finished`` jobs have finished and another one is running."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        text = log.read_text()
        done = len(JOB_FINISHED.findall(text))
        started = len(JOB_STARTED.findall(text))
        if done >= finished and started > done:
            return
        if proc.poll() is not None:
            pytest.fail(f"snakemake ended before it could be interrupted:\n{text[-3000:]}")
        time.sleep(0.2)
    pytest.fail(f"no {finished} finished jobs after {timeout} s")


def snakemake_records(folder: Path) -> set[str]:
    """The paths Snakemake keeps a record of in ``folder`` (.snakemake/incomplete or metadata):
    each file name is the urlsafe base64 of the path, split into ``@``-prefixed folders when it
    is longer than a file name may be (snakemake.persistence)."""
    out = set()
    for record in folder.rglob("*") if folder.exists() else []:
        if not record.is_file():
            continue
        parts = record.relative_to(folder).parts
        try:
            out.add(base64.urlsafe_b64decode("".join(p.lstrip("@") for p in parts)).decode())
        except ValueError:
            continue
    return out


def incomplete_outputs(workdir: Path) -> set[str]:
    """Outputs Snakemake marked incomplete (.snakemake/incomplete)."""
    return snakemake_records(workdir / ".snakemake" / "incomplete")


def recorded_outputs(workdir: Path) -> set[str]:
    """Outputs of finished jobs (.snakemake/metadata)."""
    return snakemake_records(workdir / ".snakemake" / "metadata")


def by_products(workdir: Path, marked: set[str]) -> set[str]:
    """Undeclared files (no metadata record) in the folder of an output marked incomplete.

    A run writes its folder in scratch and renames it into place, so a run killed after the
    rename but before Snakemake recorded the job leaves, beside its marked outputs, files that
    belong to that job (e.g. its final LAMMPS dump): the rerun replaces them with the folder.
    Paths relative to ``workdir``.
    """
    folders = {(workdir / f).parent for f in marked}
    recorded = recorded_outputs(workdir)
    return {
        p.relative_to(workdir).as_posix()
        for folder in folders
        if folder.is_dir()
        for p in folder.iterdir()
        if p.is_file() and p.relative_to(workdir).as_posix() not in recorded | marked
    }


def changed_files(results: Path, reference: Path) -> set[str]:
    """Files that differ from the reference's, or that the reference does not have."""
    return {
        p.split(": ", 1)[1].split(" (")[0]
        for p in compare_trees(results, reference)
        if p.startswith(("differs: ", f"only in {results}"))
    }


def mtimes(root: Path) -> dict[str, int]:
    return {
        p.relative_to(root).as_posix(): p.stat().st_mtime_ns
        for p in sorted(root.rglob("*"))
        if p.is_file()
    }


def test_killed_run_resumes_without_redoing_jobs(reference: Path, tmp_path: Path) -> None:
    work = copy_workflow(tmp_path / "work", reference)  # the reference's code, not the repo's
    results, ref_results = work / "results", reference / "results"

    # 1. Ctrl-C while jobs run
    log1 = tmp_path / "run1.log"
    proc = start(work, log1)
    wait_for_jobs(proc, log1, finished=2)
    os.killpg(proc.pid, signal.SIGINT)
    assert proc.wait(timeout=120) != 0
    text1 = log1.read_text()
    finished1 = JOB_FINISHED.findall(text1)
    assert finished1, text1[-2000:]
    killed = incomplete_outputs(work)  # the jobs that were running when Ctrl-C came
    assert killed, "no job was running at the interruption"
    left = sorted(f for f in killed if (work / f).exists())  # flagged: the next run redoes them
    changed = changed_files(results, ref_results)
    assert not {f for f in changed if f"results/{f}" not in killed}, (
        f"files neither complete nor marked incomplete after Ctrl-C: {changed}"
    )
    killed_job = killed | by_products(work, killed)
    after_int = {n: m for n, m in mtimes(results).items() if f"results/{n}" not in killed_job}

    # 2. resume, then crash (SIGKILL of the whole process group)
    log2 = tmp_path / "run2.log"
    proc = start(work, log2)
    wait_for_jobs(proc, log2, finished=2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=60)
    text2 = log2.read_text()
    rerun2 = JOB_FINISHED.findall(text2)
    marked = incomplete_outputs(work)
    differing = changed_files(results, ref_results)
    unmarked = {f for f in differing if f"results/{f}" not in marked}
    assert not unmarked, f"changed files not marked incomplete after SIGKILL: {unmarked}"
    for name, mtime in after_int.items():  # the second run redid nothing of the first
        assert mtimes(results).get(name) == mtime, f"{name} was rewritten by the resumed run"
    crash_scratch = scratch_files(results)  # a killed job's scratch folder (not an output)
    crashed_job = marked | by_products(work, marked)
    after_kill = {n: m for n, m in mtimes(results).items() if f"results/{n}" not in crashed_job}

    # 3. unlock, resume to the end
    snakemake(work, "--unlock", *tiny_args(2))
    log3 = tmp_path / "run3.log"
    proc = start(work, log3, "--rerun-incomplete")
    assert proc.wait(timeout=1800) == 0, log3.read_text()[-3000:]
    text3 = log3.read_text()
    for name, mtime in after_kill.items():
        assert mtimes(results).get(name) == mtime, f"finished output {name} was redone"
    timings: list[str] = []
    problems = compare_trees(results, ref_results, timings=timings)
    assert not problems, problems
    # nothing left to do, and the three runs together ran each job about once
    dry = snakemake(work, "-n", *tiny_args(2))
    assert "Nothing to be done" in dry.stdout + dry.stderr
    ref_log = reference / "reference.log"
    ran = Counter(finished1 + rerun2 + JOB_FINISHED.findall(text3))
    if ref_log.exists():  # every job finished exactly once over the three runs
        assert ran == Counter(JOB_FINISHED.findall(ref_log.read_text()))
    print(
        f"jobs finished: {len(finished1)} before SIGINT, {len(rerun2)} before SIGKILL, "
        f"{len(JOB_FINISHED.findall(text3))} on resume (of {sum(ran.values())}); "
        f"{len(killed)} outputs of jobs killed by Ctrl-C ({len(left)} left behind, flagged), "
        f"{len(marked)} marked incomplete by the crash; "
        f"tables equal apart from timing columns: {timings}; "
        f"scratch files left by the crash: {crash_scratch}; "
        f"undeclared files beside the crashed jobs' outputs: {sorted(crashed_job - marked)}"
    )
