"""Rule crosscheck_table: results/crosscheck/crosscheck.csv and the parity figure."""

import json
import os

from stf import crosscheck as cc
from stf.lammps_run import fail_cleanly

snakemake = globals()["snakemake"]
p = snakemake.params


def rows(paths):
    out = []
    for path in paths:
        with open(path) as fh:
            out.append(json.load(fh))
    return out


with fail_cleanly(snakemake.log[0]):
    table = cc.build_table(
        rows(snakemake.input.lammps),
        rows(snakemake.input.yade),
        rows(snakemake.input.production),
        dict(p.production_states),
        p.tolerance,
        dict(p.network),
    )
    out = snakemake.output
    table.to_csv(out.table + ".tmp", index=False, float_format="%.6g")
    cc.parity_figure(table, out.png, out.svg, p.tolerance)
    cc.timing_table(rows(snakemake.input.lammps), rows(snakemake.input.yade)).to_csv(
        out.timings, index=False, float_format="%.4g"
    )
    os.replace(out.table + ".tmp", out.table)
