"""The LAMMPS runner turns failures into one-line reasons and never uses PATH's lmp."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from stf.run.lammps import LammpsError, diagnose_log, run_lammps
from stf.run.paths import lammps_command, lmp_executable

BOX = "region box block 0 4 0 4 0 4\ncreate_box 1 box\nmass 1 1.0\n"


def test_lmp_comes_from_the_environment() -> None:
    assert lmp_executable().parent == Path(sys.executable).parent
    command = lammps_command(2)
    assert Path(command[0]).name == "mpiexec" and Path(command[0]).parent == lmp_executable().parent


def test_srun_launcher_is_used_as_given() -> None:
    assert lammps_command(4, "srun")[:3] == ["srun", "-n", "4"]


def test_error_line_is_the_reason(tmp_path: Path) -> None:
    script = tmp_path / "in.bad"
    script.write_text(BOX + "pair_style nonexistent/style\n")
    with pytest.raises(LammpsError, match=r"^ERROR: Unrecognized pair style 'nonexistent/style'"):
        run_lammps(script, tmp_path / "bad.log")
    assert (tmp_path / "bad.log").exists()


def test_failed_plugin_load_is_reported(tmp_path: Path) -> None:
    script = tmp_path / "in.plugin"
    script.write_text("plugin load ${plugin}\n" + BOX)
    with pytest.raises(LammpsError, match="plugin did not load"):
        run_lammps(script, tmp_path / "plugin.log", plugin=tmp_path / "missing_plugin.so")


def test_variables_reach_the_input_on_two_ranks(tmp_path: Path) -> None:
    script = tmp_path / "in.vars"
    script.write_text(BOX + 'print "VALUE = ${value}"\n')
    text = run_lammps(script, tmp_path / "vars.log", {"value": 0.125}, nprocs=2)
    assert "VALUE = 0.125" in text
    assert "1 by 1 by 2 MPI processor grid" in text


def test_nan_in_thermo_is_a_failure() -> None:
    log = "Step Temp\n       0   0\n     100   nan\n"
    assert diagnose_log(log, plugin_expected=False) == "thermo output contains NaN or inf"
