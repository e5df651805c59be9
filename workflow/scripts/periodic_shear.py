"""Rule periodic_shear: one Lees-Edwards shear run of the periodic cell (stf.periodic)."""

from stf.lammps_run import fail_cleanly
from stf.periodic import run_periodic_shear
from stf.runs import rule_run_arguments

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    run_periodic_shear(
        snakemake.params.spec,
        snakemake.input.packing,
        **rule_run_arguments(snakemake),
        template=snakemake.input.template,
        forcefield=snakemake.input.forcefield,
    )
