# Shear-thickening fluid workflow: LAMMPS/YADE micro-rheology -> viscosity law -> plate model.
# Run:  snakemake --cores 2   (config.yaml over the schemas' defaults, profile from profiles/default/)
from snakemake.utils import min_version

min_version("9.0")

from stf.config import check_config_file

# names the line of a YAML error in config.yaml (Snakemake's own message does not)
check_config_file("config.yaml")


configfile: "config.yaml"


# No rule names a conda environment or container (snakemake --lint asks for one): every rule
# runs in the project's virtualenv, installed from requirements.lock (pinned LAMMPS wheel, mpich,
# numba), plus Debian's yade for the cross-check; one locked environment for the whole workflow.


include: "workflow/rules/common.smk"
include: "workflow/rules/plugin.smk"
include: "workflow/rules/packing.smk"
include: "workflow/rules/periodic.smk"
include: "workflow/rules/oscillatory.smk"
include: "workflow/rules/convergence.smk"
include: "workflow/rules/cone_plate.smk"
include: "workflow/rules/couette.smk"
include: "workflow/rules/crosscheck.smk"
include: "workflow/rules/fit.smk"
include: "workflow/rules/rmm.smk"
include: "workflow/rules/figures.smk"


rule all:
    default_target: True
    input:
        FINAL_TARGETS,
