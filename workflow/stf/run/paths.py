"""Executables of the project's virtual environment.

Debian's own ``lammps`` (no PLUGIN package) and OpenMPI (its ``mpiexec`` aborts the
MPICH-linked wheel binary) may be on ``PATH``; every LAMMPS launch therefore resolves
``lmp`` and ``mpiexec`` from the environment that runs this Python.
"""

from __future__ import annotations

import sys
import sysconfig
from pathlib import Path


def venv_executable(name: str) -> Path:
    """Return the absolute path of ``name`` in this interpreter's scripts folder."""
    candidates = [Path(sysconfig.get_path("scripts")) / name, Path(sys.prefix) / "bin" / name]
    for path in candidates:
        if path.is_file():
            return path
    raise FileNotFoundError(
        f"'{name}' not found in the project environment ({candidates[0].parent}); "
        "run 'make bootstrap' to install the pinned LAMMPS and MPICH wheels"
    )


def lmp_executable() -> Path:
    """The pinned LAMMPS wheel's ``lmp`` console script."""
    return venv_executable("lmp")


def mpiexec_executable() -> Path:
    """The MPICH wheel's ``mpiexec`` (never OpenMPI's from ``PATH``)."""
    return venv_executable("mpiexec")


def lammps_command(nprocs: int = 1, launcher: str | None = None) -> list[str]:
    """Command prefix that runs the wheel's LAMMPS on ``nprocs`` MPI ranks.

    ``launcher`` is the rule's ``resources.mpi``: ``None`` or ``"mpiexec"`` means the
    project environment's MPICH ``mpiexec``; anything else (``"srun"`` on a SLURM
    cluster) is used as given, with ``-n nprocs``.
    """
    if nprocs < 1:
        raise ValueError(f"nprocs must be >= 1, got {nprocs}")
    lmp = str(lmp_executable())
    if launcher in (None, "", "mpiexec"):
        if nprocs == 1:
            return [lmp]
        launcher = str(mpiexec_executable())
    return [*launcher.split(), "-n", str(nprocs), lmp]
