"""Snakemake builds the whole DAG of the default and the tiny configuration."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = str(Path(sys.executable).parent / "snakemake")


def dry_run(*args: str, target: str | None = None) -> str:
    """The dry run's output (of ``target``, default the default target); ``args`` options."""
    proc = subprocess.run(
        [SNAKEMAKE, *([target] if target else []), "-n", "--forceall", "--quiet", "rules", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout + proc.stderr


def job_counts(output: str) -> dict[str, int]:
    """Rule -> job count from the dry run's "Job stats" table."""
    counts: dict[str, int] = {}
    lines = output.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("Job stats"))
    for line in lines[start + 3 :]:
        parts = line.split()
        if len(parts) != 2 or not parts[1].isdigit():
            break
        counts[parts[0]] = int(parts[1])
    return counts


@pytest.mark.parametrize(
    ("configfile", "rate_jobs", "stress_jobs"),
    [(None, 2 + 1, 5), ("tests/config/tiny.yaml", 2 + 2, 1)],
)
def test_full_dag_dry_runs(configfile: str | None, rate_jobs: int, stress_jobs: int) -> None:
    """Every stage is in the DAG once per configured job: one plugin build and packing, one
    periodic job per (state, rate) and per (state, stress) of that state's lists, one fit.
    Default: frictional 2 rates + 5 stresses, frictionless its own 1 rate; tiny (merged over
    config.yaml): 2 rates per state, one stress (frictional). Both: config.yaml's small
    oscillatory set (frictional, 1 frequency x 2 amplitudes on a 100-sphere packing of its own),
    its table and the oscillatory film law the design map reads."""
    args = [] if configfile is None else ["--configfile", configfile]
    counts = job_counts(dry_run(*args))
    assert counts["build_plugin"] == 1
    assert counts["fit_viscosity"] == 1
    assert counts["all"] == 1
    assert counts["periodic_shear"] == rate_jobs
    assert counts["periodic_shear_stress"] == stress_jobs
    assert counts["periodic_oscillatory"] == 2 and counts["oscillatory_table"] == 1
    assert counts["fit_oscillatory_law"] == 1 and counts["figure_lissajous"] == 1
    assert counts["figure_oscillatory_moduli"] == 1
    assert counts["oscillatory_cox_merz"] == 1
    assert counts["periodic_packing_sized"] == 1  # the oscillatory set's 100 spheres
    assert not {"convergence_table", "convergence_extrapolated", "figure_convergence"} & set(counts)


def test_the_convergence_profile_runs_its_matrix() -> None:
    """profiles/convergence: 8 states x 2 phi x 2 seeds x (2 rates + 1 stress) and N = 4000 at
    1000 1/s (4 runs), the N = 2000 and 4000 packings of each phi and seed (8), one table each;
    the default target (all) stays the default run's (the rates of config.yaml)."""
    targets = ["results/micro/periodic/extrapolated.csv", "results/figures/convergence.png"]
    counts = job_counts(
        dry_run("--configfile", "profiles/convergence/convergence.yaml", "--", *targets)
    )
    assert counts["periodic_shear"] == 8 * 2 * 2 * 2 + 4
    assert counts["periodic_shear_stress"] == 8 * 2 * 2
    assert counts["periodic_packing_sized"] == 2 * 2 * 2
    assert counts["convergence_table"] == counts["convergence_extrapolated"] == 1
    assert counts["figure_convergence"] == 1


def test_the_convergence_tables_refuse_a_config_without_a_matrix() -> None:
    proc = subprocess.run(
        [SNAKEMAKE, "-n", "--quiet", "rules", "--", "results/micro/periodic/convergence.csv"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode != 0
    assert "convergence.factors = {} is invalid here" in proc.stdout + proc.stderr


def test_the_oscillatory_profile_replaces_the_small_set_by_its_runs() -> None:
    """profiles/oscillatory: 2 states x 1 frequency x 2 amplitudes on the steady runs' packing
    (config.yaml's small set: the frictional state on 100 spheres of their own), the table, the
    oscillatory film law (fit_oscillatory_law), which the design map reads, and the Lissajous
    figure; the default run's other jobs are as they were."""
    profile = ("--configfile", "profiles/oscillatory/oscillatory.yaml")
    counts = job_counts(dry_run(*profile))
    default = job_counts(dry_run())
    assert counts["periodic_oscillatory"] == 4 and default["periodic_oscillatory"] == 2
    assert "periodic_packing_sized" not in counts and default["periodic_packing_sized"] == 1
    changed = {"periodic_oscillatory", "periodic_packing_sized", "total"}
    assert {k: v for k, v in counts.items() if k not in changed} == {
        k: v for k, v in default.items() if k not in changed
    }
    assert counts["total"] == default["total"] + 2 - 1
    design = job_counts(dry_run(*profile, target="results/rmm/design_map.csv"))
    assert design["fit_oscillatory_law"] == 1 and design["periodic_oscillatory"] == 4
    design = job_counts(dry_run(target="results/rmm/design_map.csv"))
    assert design["fit_oscillatory_law"] == 1 and design["periodic_oscillatory"] == 2
    # fit.film_law: steady (the profile's): the responses keep the steady law only
    assert "fit_oscillatory_law" not in job_counts(
        dry_run(*profile, target="results/rmm/response_stf_unit.csv")
    )


def test_film_law_oscillatory_puts_the_law_under_the_stf_responses_only(tmp_path: Path) -> None:
    """fit.film_law: oscillatory (with the plate's frequencies inside the oscillatory ones):
    the STF responses need the oscillatory law, the bonded one does not."""
    overlay = tmp_path / "film_law.yaml"
    overlay.write_text("fit: {film_law: oscillatory}\nrmm: {frequencies_hz: [1000.0]}\n")
    args = ("--configfile", "profiles/oscillatory/oscillatory.yaml", str(overlay))
    stf = job_counts(dry_run(*args, target="results/rmm/response_stf_thick.csv"))
    assert stf["fit_oscillatory_law"] == 1
    bonded = job_counts(dry_run(*args, target="results/rmm/response_bonded.csv"))
    assert "fit_oscillatory_law" not in bonded


def test_the_gap_series_profile_adds_the_couette_stage_and_the_default_run_has_none() -> None:
    """couette.enabled is false by default: the default DAG holds no Couette job;
    profiles/gap_series enables it: 2 seeds x 4 gaps cells, x 2 rates runs, one table, the
    wall correction, one figure, and the second seed's packing."""
    default = job_counts(dry_run())
    assert not [rule for rule in default if "couette" in rule]
    counts = job_counts(dry_run("--configfile", "profiles/gap_series/gap_series.yaml"))
    assert counts["couette_cell"] == 2 * 4
    assert counts["couette_shear"] == 2 * 4 * 2
    assert counts["couette_table"] == 1
    assert counts["couette_wall_correction"] == 1
    assert counts["figure_couette_profiles"] == 1
    assert counts["periodic_packing"] == 1
    assert counts["periodic_shear"] == 2 + 1  # the default run's jobs are unchanged


# Cluster executors name a job's script with Job.format_wildcards: Snakemake's default
# --jobname formatted by snakemake.utils.format(pattern, **variables), the variables being
# every global of the Snakefile plus the job's own (name, jobid, ...).
JOB_SCRIPT_NAMES = """
from pathlib import Path
from snakemake.api import SnakemakeApi
from snakemake.settings.types import OutputSettings, ResourceSettings
from snakemake.utils import format as snakemake_format

with SnakemakeApi(OutputSettings()) as api:
    workflow = api.workflow(
        resource_settings=ResourceSettings(cores=1), snakefile=Path("Snakefile")
    )._workflow
    for rule in workflow.rules:
        variables = {**workflow.globals, "name": rule.name, "jobid": 7}
        print(snakemake_format("snakejob.{name}.{jobid}.sh", **variables))
"""


def test_every_rule_gets_a_cluster_job_script_name() -> None:
    """A global of the Snakefile named like a parameter of snakemake.utils.format (a loop
    variable `_pattern`, say) makes the SLURM executor refuse every job with more than 20
    inputs ("format() got multiple values for argument '_pattern'")."""
    proc = subprocess.run(
        [sys.executable, "-c", JOB_SCRIPT_NAMES],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    names = set(proc.stdout.split())
    assert {"snakejob.crosscheck_yade.7.sh", "snakejob.figure_timeseries.7.sh"} <= names


def test_slurm_profile_sizes_every_rule(tmp_path: Path) -> None:
    """profiles/slurm lists runtime and memory for exactly the workflow's rules (fit_reference
    included: it exists when fit.reference_data is set), so no cluster job silently gets the
    30 minutes of default-resources and no entry names a rule that is gone."""
    overlay = tmp_path / "reference.yaml"
    overlay.write_text("fit:\n  reference_data: tests/data/default_viscosity.csv\n")
    proc = subprocess.run(
        [SNAKEMAKE, "--list-rules", "--configfile", str(overlay)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    rules = set(proc.stdout.split()) - {"all"}
    profile = yaml.safe_load((ROOT / "profiles" / "slurm" / "config.yaml").read_text())
    assert "fit_reference" in rules and "periodic_shear_stress" in rules
    assert set(profile["set-resources"]) == rules
    for rule, resources in profile["set-resources"].items():
        assert resources["runtime"] >= 10 and resources["mem_mb"] >= 2000, rule
