"""Rule convergence_table: the convergence matrix's run summaries -> convergence.csv, one row
per run (stf.convergence.convergence_table)."""

from stf.convergence import convergence_table
from stf.run.lammps import fail_cleanly
from stf.run.rows import combine_rows

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    states = snakemake.params.states
    table = convergence_table(combine_rows(list(snakemake.input.summaries)), states)
    table.to_csv(snakemake.output.table, index=False, float_format="%.8g")
    with open(snakemake.log[0], "a") as fh:
        fh.write(f"{len(table)} runs of {len(states)} states -> {snakemake.output.table}\n")
