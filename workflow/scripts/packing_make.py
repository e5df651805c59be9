"""Rules make_packing and periodic_packing: a dense bidisperse packing and its JSON summary."""

import json

from rule_io import packing_arguments

from stf.geometry.packing import make_packing
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    summary = make_packing(
        snakemake.input.template,
        snakemake.output.data,
        snakemake.log[0],
        **packing_arguments(snakemake),
    )
    with open(snakemake.output.summary, "w") as fh:
        json.dump(summary, fh, indent=2, sort_keys=True)
        fh.write("\n")
