"""Rule convergence_extrapolated: convergence.csv -> extrapolated.csv, per solid fraction and
rate or stress the extrapolated viscosity and the systematic error per factor
(stf.convergence.extrapolate)."""

import pandas as pd

from stf.convergence import FACTORS, extrapolate
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]
p = snakemake.params

with fail_cleanly(snakemake.log[0]):
    table = extrapolate(
        pd.read_csv(snakemake.input.table), p.factors, p.production_state, p.misfit_level
    )
    table.to_csv(snakemake.output.table, index=False, float_format="%.8g")
    with open(snakemake.log[0], "a") as fh:
        for factor, variable in FACTORS.items():
            forms = table[f"form_{factor}"].value_counts().to_dict()
            fh.write(f"{factor} (eta_r linear in {variable}): forms {forms}\n")
        fh.write(f"{len(table)} points -> {snakemake.output.table}\n")
