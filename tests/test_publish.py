"""stf.publish: the study's provenance record and its published tables."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from stf import publish


def test_invocations_add_up_and_only_a_success_publishes(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    table = tmp_path / "results/micro/periodic/viscosity.csv"
    table.parent.mkdir(parents=True)
    table.write_text("a,b\n1,2\n")
    (tmp_path / "benchmarks/periodic").mkdir(parents=True)
    (tmp_path / "benchmarks/periodic/x.tsv").write_text("s\tcpu_time\n10.0\t7.5\n")
    (tmp_path / "benchmarks/y.tsv").write_text("s\tcpu_time\n3.0\t2.5\n")
    out = tmp_path / "published"
    failed = publish.main(["--out", str(out), "--", sys.executable, "-c", "raise SystemExit(3)"])
    assert failed == 3 and not (out / "periodic_viscosity.csv").exists()
    assert publish.main(["--out", str(out), "--", sys.executable, "-c", "pass"]) == 0
    record = json.loads((out / "run.json").read_text())
    runs = record["invocations"]
    assert [r["exit_status"] for r in runs] == [3, 0]
    assert record["wall_time_s"] == pytest.approx(sum(r["wall_time_s"] for r in runs))
    assert runs[1]["job_cpu_time_s"] == pytest.approx(10.0) and "job_cpu_time_s" not in runs[0]
    assert (out / "periodic_viscosity.csv").read_text() == table.read_text()
    assert not (out / "law.json").exists()  # only what the study produced


def test_the_periodic_set_publishes_the_periodic_stage_alone(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    for name in ("flow_curve_stress", "viscosity", "viscosity_runs"):
        table = tmp_path / f"results/micro/periodic/{name}.csv"
        table.parent.mkdir(parents=True, exist_ok=True)
        table.write_text(f"{name}\n1\n")
    (tmp_path / "results/fit").mkdir(parents=True)
    (tmp_path / "results/fit/law.json").write_text("{}")
    out = tmp_path / "onset"
    argv = ["--out", str(out), "--tables", "periodic", "--", sys.executable, "-c", "pass"]
    assert publish.main(argv) == 0
    published = sorted(p.name for p in out.iterdir())
    assert published == ["flow_curve_rate.csv", "flow_curve_stress.csv", "run.json", "runs.csv"]
    assert (out / "flow_curve_rate.csv").read_text() == "viscosity\n1\n"


def test_a_command_is_required(tmp_path: Path) -> None:
    with pytest.raises(SystemExit) as err:
        publish.main(["--out", str(tmp_path)])
    assert err.value.code == 2


def test_invocations_from_snakemake_logs_count_killed_runs(tmp_path: Path) -> None:
    """Wall time per Snakemake log from its first and last job stamps; a log without a job
    stamp (an unlock, a dry run) is not an invocation."""
    logs = tmp_path / ".snakemake/log"
    logs.mkdir(parents=True)
    (logs / "2026-12-17T170926.snakemake.log").write_text(
        "Building DAG of jobs...\n[Thu Dec 17 17:09:35 2026]\nrule a:\n"
        "[Thu Dec 17 17:22:23 2026]\nFinished jobid: 1\n"  # killed after this: no summary line
    )
    (logs / "2026-12-17T185208.snakemake.log").write_text("Unlocked working directory.\n")
    (logs / "2026-12-17T185223.snakemake.log").write_text(
        "[Thu Dec 17 18:52:27 2026]\n[Thu Dec 17  9:00:00 2026]\n[Thu Dec 17 19:22:00 2026]\n"
    )
    runs = publish.snakemake_invocations(logs)
    assert [r["wall_time_s"] for r in runs] == [768.0, 1773.0]
    assert runs[0]["first_job_start"] == "2026-12-17T17:09:35"


def test_the_recorded_command_names_no_path_of_the_machine(tmp_path: Path) -> None:
    """Paths inside the repository relative to it, an outside executable by its name."""
    root = tmp_path / "repo"
    command = [
        str(root / ".venv/bin/snakemake"),
        "--cores",
        "2",
        "--configfile",
        str(root / "profiles/study/study.yaml"),
        f"--directory={root / 'work'}",
        f"out={tmp_path / 'elsewhere'}",
        "results/fit/law.json",
    ]
    assert publish.relative_command(command, root) == (
        ".venv/bin/snakemake --cores 2 --configfile profiles/study/study.yaml "
        "--directory=work out=../elsewhere results/fit/law.json"
    )
    assert publish.relative_command(["/usr/bin/python3", "-c", "pass"], root) == "python3 -c pass"


def test_a_publish_records_the_command_relative_to_the_repository(
    tmp_path: Path, monkeypatch
) -> None:
    monkeypatch.chdir(tmp_path)
    script = tmp_path / "ok.py"
    script.write_text("")
    assert publish.main(["--out", "published", "--", sys.executable, str(script)]) == 0
    command = json.loads((tmp_path / "published/run.json").read_text())["invocations"][0]
    assert command["command"] == f"{Path(sys.executable).name} ok.py"


def _strings(value) -> list[str]:
    if isinstance(value, dict):
        return [s for v in value.values() for s in _strings(v)]
    if isinstance(value, list):
        return [s for v in value for s in _strings(v)]
    return [value] if isinstance(value, str) else []


@pytest.mark.parametrize(
    "record",
    sorted((Path(__file__).resolve().parents[1] / "docs" / "results").rglob("run.json")),
    ids=lambda p: p.parent.name,
)
def test_published_records_name_no_absolute_path(record: Path) -> None:
    """Every published run.json records its commands relative to the repository."""
    for text in _strings(json.loads(record.read_text())):
        for word in text.split():
            path = word.partition("=")[2] if "=" in word else word
            assert not (path.startswith(("/", "~")) or path[1:3] == ":\\"), (record, text)


def test_run_json_records_one_commit_and_the_commands_cpu_time(tmp_path: Path, monkeypatch):
    """A tiny command that burns CPU in a child of the command (as Snakemake's jobs are): its
    CPU time is recorded (resource usage of the finished children), the one commit is named,
    and no string of run.json holds an absolute path."""
    monkeypatch.chdir(tmp_path)
    burn = "import subprocess, sys; subprocess.run([sys.executable, '-c', 'sum(range(10**7))'])"
    assert publish.main(["--out", "published", "--", sys.executable, "-c", burn]) == 0
    assert publish.main(["--out", "published", "--", sys.executable, "-c", "pass"]) == 0
    record = json.loads((tmp_path / "published/run.json").read_text())
    first, second = record["invocations"]
    assert 0.05 < first["cpu_time_s"] <= first["wall_time_s"] + 0.2
    assert second["cpu_time_s"] < first["cpu_time_s"]
    assert record["cpu_time_s"] == pytest.approx(first["cpu_time_s"] + second["cpu_time_s"])
    assert record["one_commit"] and record["commit"] == first["commit"] == publish.commit()
    assert publish.absolute_paths(record, tmp_path) == []
    assert str(tmp_path) not in (tmp_path / "published/run.json").read_text()


def test_a_run_json_of_another_commit_is_refused(tmp_path: Path, monkeypatch, capsys) -> None:
    """Invocations of two commits are not one result: exit 2 before the command runs."""
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "published"
    out.mkdir()
    old = {"invocations": [{"commit": "0" * 40, "wall_time_s": 1.0, "exit_status": 0}]}
    (out / "run.json").write_text(json.dumps(old))
    marker = tmp_path / "ran"
    touch = f"open({str(marker)!r}, 'w').close()"
    assert publish.main(["--out", str(out), "--", sys.executable, "-c", touch]) == 2
    assert not marker.exists() and json.loads((out / "run.json").read_text()) == old
    line = capsys.readouterr().err.strip()
    assert "\n" not in line and "records commit 0000000000" in line and "one commit" in line
    with pytest.raises(ValueError, match="absolute paths"):
        publish.record(out, {"commit": "0" * 40, "wall_time_s": 1.0, "log": str(tmp_path)})
