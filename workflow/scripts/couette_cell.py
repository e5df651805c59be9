"""Rule couette_cell: one Couette cell cut from a periodic packing (stf.run.couette_shear)."""

from stf.run.couette_shear import build_cell
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

inputs, outputs = snakemake.input, snakemake.output

with fail_cleanly(snakemake.log[0]):
    build_cell(inputs.packing, snakemake.params.spec, outputs.data, outputs.summary)
