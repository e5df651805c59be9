"""Rule cone_plate_shear: one cone-plate run at one shear rate (files in the run folder)."""

from pathlib import Path

from stf.cone_plate_run import run_cone_plate
from stf.lammps_run import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    run_cone_plate(
        snakemake.params.spec,
        snakemake.input.data,
        snakemake.input.cell,
        Path(snakemake.output.summary).parent,
        snakemake.input.plugin,
        nprocs=snakemake.resources.tasks,
        launcher=snakemake.resources.mpi,
        log_file=snakemake.log[0],
    )
