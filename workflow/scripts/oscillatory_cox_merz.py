"""Rule oscillatory_cox_merz: results/micro/periodic/oscillatory.csv and the steady tables ->
results/micro/periodic/oscillatory_cox_merz.csv (stf.run.cox_merz)."""

import pandas as pd

from stf.run.cox_merz import cox_merz_table
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    table = cox_merz_table(
        pd.read_csv(snakemake.input.oscillatory),
        pd.read_csv(snakemake.input.rate_table),
        pd.read_csv(snakemake.input.stress_table),
    )
    table.to_csv(snakemake.output[0], index=False, float_format="%.8g")
    with open(snakemake.log[0], "a") as fh:
        fh.write(f"{len(table)} rows -> {snakemake.output[0]}\n")
