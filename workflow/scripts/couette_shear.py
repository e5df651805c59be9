"""Rule couette_shear: one rate-controlled Couette run (files in the run folder)."""

from rule_io import run_arguments

from stf.run.couette_shear import run_couette
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    cell = (snakemake.input.data, snakemake.input.cell)
    run_couette(snakemake.params.spec, cell, **run_arguments(snakemake))
