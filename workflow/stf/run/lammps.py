"""Run the wheel's LAMMPS in a subprocess and turn its failures into one-line errors.

Every LAMMPS job of the workflow goes through :func:`run_lammps`: it resolves ``lmp``
and ``mpiexec`` from the project environment, passes index variables with ``-var``,
writes the full LAMMPS log (thermo output included) to the job's log file, and raises
:class:`LammpsError` with the first ``ERROR`` line, a lost-atoms or NaN message, or a
failed plugin load.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from stf.run.paths import lammps_command

PLUGIN_LOADED = re.compile(r"^Loading plugin: ", re.MULTILINE)
PLUGIN_OPEN_FAILED = re.compile(r"^Open of file .* failed.*$", re.MULTILINE)
ERROR_LINE = re.compile(r"^(?:ERROR|ERROR on proc \d+)\s*:.*$", re.MULTILINE)
NAN_THERMO = re.compile(r"^\s*\d+\s.*\b(?:nan|-nan|inf)\b", re.MULTILINE | re.IGNORECASE)


class LammpsError(RuntimeError):
    """A LAMMPS run failed; the message is one line that says why."""


@dataclass(frozen=True)
class Launch:
    """How a shear run starts LAMMPS: the plugin .so it loads, MPI ranks and launcher (the
    rule's ``resources.mpi``, see :func:`stf.run.paths.lammps_command`)."""

    plugin: str | os.PathLike[str] | None = None
    nprocs: int = 1
    launcher: str | None = None


def _format_var(value: object) -> list[str]:
    if isinstance(value, (list, tuple)):
        return [str(v) for v in value]
    if isinstance(value, float):
        return [repr(value)]
    return [str(value)]


def lammps_arguments(
    input_file: Path, log_file: Path, variables: Mapping[str, object] | None = None
) -> list[str]:
    """Command-line arguments after the executable: input, log and ``-var`` pairs."""
    args = ["-in", str(input_file), "-log", str(log_file), "-nocite", "-screen", "none"]
    for name, value in (variables or {}).items():
        args += ["-var", name, *_format_var(value)]
    return args


def diagnose_log(text: str, *, plugin_expected: bool) -> str | None:
    """Return a one-line failure reason found in a LAMMPS log, or ``None``."""
    if plugin_expected and not PLUGIN_LOADED.search(text):
        failed = PLUGIN_OPEN_FAILED.search(text)
        detail = failed.group(0).strip() if failed else "no 'Loading plugin:' line in the log"
        return f"plugin did not load: {detail}"
    error = ERROR_LINE.search(text)
    if error:
        return error.group(0).strip()
    if NAN_THERMO.search(text):
        return "thermo output contains NaN or inf"
    return None


def run_captured(
    cmd: list[str],
    *,
    threads: int,
    timeout_s: float | None,
    cwd: str | os.PathLike[str] | None = None,
    extra_env: Mapping[str, str] | None = None,
) -> subprocess.CompletedProcess[str]:
    """Run ``cmd`` with OMP_NUM_THREADS = ``threads`` (then ``extra_env``), stdin closed, its
    text output captured; raises subprocess.TimeoutExpired after ``timeout_s``."""
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = str(int(threads))
    env.update(extra_env or {})
    return subprocess.run(
        cmd,
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout_s,
        check=False,
        stdin=subprocess.DEVNULL,
    )


def run_lammps(
    input_file: str | os.PathLike[str],
    log_file: str | os.PathLike[str],
    variables: Mapping[str, object] | None = None,
    *,
    nprocs: int = 1,
    launcher: str | None = None,
    plugin: str | os.PathLike[str] | None = None,
    cwd: str | os.PathLike[str] | None = None,
    timeout_s: float | None = None,
    extra_env: Mapping[str, str] | None = None,
) -> str:
    """Run ``input_file`` with the wheel's LAMMPS and return the log text.

    ``launcher`` is the rule's ``resources.mpi`` (see :func:`stf.run.paths.lammps_command`).
    ``plugin`` is passed as the index variable ``plugin`` (the input runs
    ``plugin load ${plugin}``) and its load is verified from the log.
    Raises :class:`LammpsError` with a one-line reason on any failure.
    """
    input_file = Path(input_file).resolve()
    log_file = Path(log_file).resolve()
    log_file.parent.mkdir(parents=True, exist_ok=True)
    variables = dict(variables or {})
    if plugin is not None:
        variables["plugin"] = str(Path(plugin).resolve())
    cmd = lammps_command(nprocs, launcher) + lammps_arguments(input_file, log_file, variables)
    try:
        proc = run_captured(cmd, threads=1, timeout_s=timeout_s, cwd=cwd, extra_env=extra_env)
    except subprocess.TimeoutExpired as exc:
        raise LammpsError(f"LAMMPS timed out after {timeout_s} s (log: {log_file})") from exc
    text = log_file.read_text(errors="replace") if log_file.exists() else ""
    console = (proc.stdout or "") + (proc.stderr or "")
    reason = diagnose_log(text + "\n" + console, plugin_expected=plugin is not None)
    if proc.returncode != 0 or reason:
        with log_file.open("a") as fh:
            fh.write("\n# ---- console output of the failed run ----\n" + console)
        reason = reason or f"LAMMPS exited with code {proc.returncode}"
        raise LammpsError(f"{reason} (log: {log_file})")
    return text


@contextmanager
def fail_cleanly(log_file: str | os.PathLike[str] | None = None) -> Iterator[None]:
    """Turn expected failures of a rule script into one line on stderr and exit code 1.

    Use around the body of a Snakemake ``script:``; Snakemake then removes the job's
    outputs and keeps its log.
    """
    try:
        yield
    except (LammpsError, ValueError, FileNotFoundError) as exc:
        message = f"{type(exc).__name__}: {exc}"
        if log_file is not None:
            with Path(log_file).open("a") as fh:
                fh.write("\n" + message + "\n")
        sys.exit(message)
