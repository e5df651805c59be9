"""Rule crosscheck_lammps: one periodic LAMMPS run (matched or production state) on the
cross-check packing, through the periodic stage's entry point stf.periodic.run_periodic_shear."""

from pathlib import Path

from stf.lammps_run import fail_cleanly
from stf.periodic import run_periodic_shear

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    Path(snakemake.log[0]).unlink(missing_ok=True)
    run_periodic_shear(
        snakemake.params.spec,
        snakemake.input.packing,
        Path(snakemake.output.summary).parent,
        snakemake.input.plugin,
        nprocs=snakemake.resources.tasks,
        launcher=snakemake.resources.mpi,
        log_file=snakemake.log[0],
    )
