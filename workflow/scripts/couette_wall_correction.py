"""Rule couette_wall_correction: the slip-length correction fitted over the gap series and
checked against the periodic bulk (stf.couette_correction)."""

import pandas as pd

from stf.couette_correction import wall_correction
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    table = wall_correction(
        pd.read_csv(snakemake.input.gap_series), pd.read_csv(snakemake.input.periodic)
    )
    table.to_csv(snakemake.output.table, index=False, float_format="%.10g")
