# Shared by every rule file: config validation (before any job starts), paths, targets.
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
