"""Rule cone_plate_stress: one stress-controlled cone-plate run (files in the run folder)."""

from pathlib import Path

from stf.cone_plate_run import combine_rows, run_cone_plate, with_estimated_rate
from stf.lammps_run import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    spec = with_estimated_rate(snakemake.params.spec, combine_rows(list(snakemake.input.rate_runs)))
    run_cone_plate(
        spec,
        snakemake.input.data,
        snakemake.input.cell,
        Path(snakemake.output.summary).parent,
        snakemake.input.plugin,
        nprocs=snakemake.resources.tasks,
        launcher=snakemake.resources.mpi,
        log_file=snakemake.log[0],
    )
