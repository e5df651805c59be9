"""Rule couette_table: every Couette run's row and the gap series (stf.run.couette_tables)."""

from stf.run.couette_tables import gap_series, run_rows
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    runs = run_rows(list(snakemake.input.summaries))
    runs.to_csv(snakemake.output.runs, index=False, float_format="%.10g")
    gap_series(runs).to_csv(snakemake.output.table, index=False, float_format="%.10g")
