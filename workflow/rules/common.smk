# Shared by every rule file - config validation (before any job starts), paths, targets, and the
# helper functions of the rule files (the stage files hold rules only).
# The workflow's Python package `stf` is the installed project (pip install -e .), one import path.
from pathlib import Path

from stf.code_inputs import import_closure
from stf.config import check_config

config = check_config(
    config, Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml"
)

# Paths are relative to the repository root, the working directory of every run.
ROOT = Path(".")
LMP_INPUTS = ROOT / "lammps_inputs"
PLUGIN_SO = "results/plugin/lubricate_stf_plugin.so"

# Each rule file appends the files its stage contributes to the default target.
FINAL_TARGETS = []


# ---- helpers of the stage files ------------------------------------------------------------------
def rule_defined(*names):
    """True if every named rule is part of this workflow (rules.X raises if X is not)."""
    for name in names:
        try:
            getattr(rules, name)
        except Exception:
            return False
    return True


def periodic_files(phi, seed, name, state, rates):
    """Files ``name`` (an output of rule periodic_shear) of one solid fraction and seed."""
    pattern = getattr(rules.periodic_shear.output, name)
    return expand(pattern, state=state, phi=phi, seed=seed, rate=rates)


def periodic_tasks(wildcards):
    """MPI ranks of a periodic run: its state's mpi_tasks, else periodic.mpi_tasks."""
    from stf.geometry.periodic_plan import state_value

    return state_value(config, wildcards.state, "mpi_tasks")


def convergence_summaries(wildcards):
    """summary.json of every run of the convergence matrix's states (convergence.factors);
    refused with one line when the config has no convergence series."""
    from stf.geometry import periodic_plan

    states = periodic_plan.convergence_states(config)
    if not states:
        raise ValueError(
            "convergence.factors = {} is invalid here: the convergence tables need the "
            "convergence profile (--configfile profiles/convergence/convergence.yaml)"
        )
    runs = [
        run
        for state in states
        for run in periodic_plan.rate_runs(config, state)
        + periodic_plan.stress_runs(config, state)
    ]
    return [f"{run}/summary.json" for run in runs]


def figure_outputs(name, category, subcategory=None):
    """PNG (in the report, caption workflow/report/<name>.rst), SVG and the CSV of the plotted
    numbers (stf.plotting.plotted_data) of a figure."""
    kw = {"caption": f"../report/{name}.rst", "category": category}
    if subcategory:
        kw["subcategory"] = subcategory
    return {
        "png": report(f"results/figures/{name}.png", **kw),
        "svg": f"results/figures/{name}.svg",
        "csv": f"results/figures/{name}.csv",
    }
