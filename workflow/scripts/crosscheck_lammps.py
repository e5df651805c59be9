"""Rule crosscheck_lammps: one periodic LAMMPS run (matched or production state) on the
cross-check packing, through the periodic stage's entry point stf.periodic.run_periodic_shear.

Matched runs (params.coulomb_tolerance set) use periodic_shear.in with the cross-check contact
block (stf.crosscheck.run_matched_lammps) and add the contact number and frictional fraction.
"""

from pathlib import Path

from stf import crosscheck as cc
from stf.lammps_run import fail_cleanly
from stf.periodic import run_periodic_shear

snakemake = globals()["snakemake"]
p = snakemake.params

with fail_cleanly(snakemake.log[0]):
    Path(snakemake.log[0]).unlink(missing_ok=True)
    args = (p.spec, snakemake.input.packing, Path(snakemake.output.summary).parent)
    kwargs = {
        "nprocs": snakemake.resources.tasks,
        "launcher": snakemake.resources.mpi,
        "log_file": snakemake.log[0],
    }
    if p.coulomb_tolerance is None:
        run_periodic_shear(*args, snakemake.input.plugin, **kwargs)
    else:
        cc.run_matched_lammps(*args, snakemake.input.plugin, p.coulomb_tolerance, **kwargs)
