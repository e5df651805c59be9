"""Rule periodic_shear: one Lees-Edwards shear run of the periodic cell (stf.periodic)."""

from pathlib import Path

from stf.lammps_run import fail_cleanly
from stf.periodic import run_periodic_shear

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    run_periodic_shear(
        snakemake.params.spec,
        snakemake.input.packing,
        Path(snakemake.output.summary).parent,
        snakemake.input.plugin,
        nprocs=snakemake.resources.tasks,
        launcher=snakemake.resources.mpi,
        log_file=snakemake.log[0],
        template=snakemake.input.template,
        forcefield=snakemake.input.forcefield,
    )
