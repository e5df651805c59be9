"""Rule periodic_onset_stress: the seed-averaged stress-controlled table -> onset_stress.csv,
the midpoint onset of each state and phi (stf.onset_stress)."""

import pandas as pd

from stf.onset_stress import midpoint_onsets
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    onsets = midpoint_onsets(pd.read_csv(snakemake.input.table))
    onsets.to_csv(snakemake.output[0], index=False, float_format="%.8g")
    with open(snakemake.log[0], "a") as fh:
        fh.write(onsets.to_string(index=False) + "\n")
