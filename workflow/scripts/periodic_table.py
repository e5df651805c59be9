"""Rule periodic_table: combine the runs' summary rows into viscosity.csv."""

from stf.lammps_run import fail_cleanly
from stf.periodic import combine_rows

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    table = combine_rows(list(snakemake.input.summaries))
    table.to_csv(snakemake.output.table, index=False, float_format="%.8g")
    with open(snakemake.log[0], "a") as fh:
        fh.write(f"{len(table)} rows -> {snakemake.output.table}\n")
