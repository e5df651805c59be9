"""Rules make_packing and periodic_packing: a dense bidisperse packing and its JSON summary."""

import json

from stf.lammps_run import fail_cleanly
from stf.packing import make_packing_for_rule

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    summary = make_packing_for_rule(snakemake, snakemake.output.data)
    with open(snakemake.output.summary, "w") as fh:
        json.dump(summary, fh, indent=2, sort_keys=True)
        fh.write("\n")
