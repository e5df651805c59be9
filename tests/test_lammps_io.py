"""stf.io.lammps: dump frames, fix ave/time series and data files, checked against LAMMPS."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stf.io import lammps as lammps_io
from stf.run.lammps import run_lammps

BOX = "ITEM: BOX BOUNDS xy xz yz pp pp pp\n0 10 0\n0 10 0\n0 10 0\n"


def test_read_dump_custom_and_local(tmp_path: Path) -> None:
    dump = tmp_path / "p.dump"
    dump.write_text(
        f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\n{BOX}"
        "ITEM: ATOMS id type radius x y z\n1 1 1 0.5 0.5 0.5\n2 2 1.4 3 3 3\n"
        f"ITEM: TIMESTEP\n100\nITEM: NUMBER OF ENTRIES\n1\n{BOX}"
        "ITEM: ENTRIES id1 id2 dist force\n1 2 2.3 0.7\n"
    )
    frames = lammps_io.read_dump(dump)
    assert [s for s, _ in frames] == [0, 100]
    assert list(frames[0][1].columns) == ["id", "type", "radius", "x", "y", "z"]
    assert frames[0][1]["radius"].tolist() == [1.0, 1.4]
    assert frames[0][1]["id"].dtype.kind == "i" and frames[0][1]["x"].dtype.kind == "f"
    assert frames[1][1].iloc[0].tolist() == [1, 2, 2.3, 0.7]
    assert frames[1][1].attrs["box"] == BOX.splitlines()
    rows = lammps_io.read_dump_local_frames(dump)
    assert rows[1][1].tolist() == [[1.0, 2.0, 2.3, 0.7]]


def test_an_empty_dump_local_frame_has_no_rows(tmp_path: Path) -> None:
    dump = tmp_path / "pairs.txt"
    dump.write_text(
        f"ITEM: TIMESTEP\n5\nITEM: NUMBER OF ENTRIES\n0\n{BOX}ITEM: ENTRIES dist type1 type2\n"
        f"ITEM: TIMESTEP\n10\nITEM: NUMBER OF ENTRIES\n1\n{BOX}ITEM: ENTRIES dist type1 type2\n"
        "2.5 1 2\n"
    )
    (s0, r0), (s1, r1) = lammps_io.read_dump_local_frames(dump)
    assert (s0, r0.size, s1, r1.tolist()) == (5, 0, 10, [[2.5, 1.0, 2.0]])


def test_read_ave_time_names_columns_and_rejects_bad_files(tmp_path: Path) -> None:
    good = tmp_path / "series.txt"
    good.write_text("# Time-averaged data\n# TimeStep v_a v_b\n10 1.5 -2\n20 2.5 -3\n")
    table = lammps_io.read_ave_time(good, ["step", "a", "b"])
    assert table["a"].tolist() == [1.5, 2.5] and table["step"].tolist() == [10, 20]
    with pytest.raises(ValueError, match="3 columns, expected 2"):
        lammps_io.read_ave_time(good, ["step", "a"])
    empty = tmp_path / "empty.txt"
    empty.write_text("# Time-averaged data\n")
    with pytest.raises(ValueError, match="no samples"):
        lammps_io.read_ave_time(empty, ["step"])


def test_a_written_data_file_is_read_back_exactly_by_lammps_and_by_python(tmp_path: Path) -> None:
    rng = np.random.default_rng(7)
    pos = rng.uniform(-4.0, 4.0, (5, 3))
    radii = np.array([1.0, 1.4, 1.0, 1.4, 1.0])
    types = np.array([1, 2, 1, 2, 1])
    data = lammps_io.write_sphere_data(
        tmp_path / "in.data", pos, radii, types, np.array([-5, 5, -6, 6, -7, 7.5]), title="t"
    )
    back = lammps_io.read_sphere_data(data)
    assert np.array_equal(back.positions, pos) and np.array_equal(back.radii, radii)
    assert back.box_lengths.tolist() == [10.0, 12.0, 14.5]
    script = tmp_path / "read.in"
    script.write_text(
        "units lj\natom_style sphere\nboundary p p p\nread_data ${data}\n"
        "write_dump all custom ${out} id type radius x y z modify sort id "
        'format line "%d %d %.17g %.17g %.17g %.17g"\n'
    )
    out = tmp_path / "out.dump"
    run_lammps(script, tmp_path / "log.lammps", {"data": data, "out": out})
    table = lammps_io.read_dump(out)[0][1]
    assert table["type"].tolist() == types.tolist()
    assert np.array_equal(table[["x", "y", "z"]].to_numpy(), pos)
    assert np.array_equal(table["radius"].to_numpy(), radii)
