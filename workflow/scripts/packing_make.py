"""Rules make_packing and periodic_packing: a dense bidisperse packing and its JSON summary."""

import json

from stf.lammps_run import fail_cleanly
from stf.packing import make_packing

snakemake = globals()["snakemake"]
p = snakemake.params

with fail_cleanly(snakemake.log[0]):
    summary = make_packing(
        snakemake.input.template,
        snakemake.output.data,
        snakemake.log[0],
        n_particles=p.n_particles,
        radius_ratio=p.radius_ratio,
        volume_ratio=p.volume_ratio,
        target_fraction=p.solid_fraction,
        seed=p.seed,
        overlap_bound=p.max_overlap,
        nprocs=snakemake.resources.tasks,
        launcher=snakemake.resources.mpi,
    )
    with open(snakemake.output.summary, "w") as fh:
        json.dump(summary, fh, indent=2, sort_keys=True)
        fh.write("\n")
