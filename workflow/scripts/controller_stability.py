"""Rule periodic_controller_stability: the rate-controlled runs' stress series and the
seed-averaged rate table -> controller_stability.csv (stf.run.controller_stability)."""

import pandas as pd

from stf.io.json_files import read_row
from stf.run.controller_stability import relaxation_strain, seed_relaxation, stability_table
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    runs = []
    for summary, series in zip(snakemake.input.summaries, snakemake.input.series, strict=True):
        row = read_row(summary)
        data = pd.read_csv(series)
        gamma_r = relaxation_strain(
            data["strain"].to_numpy(float),
            data["shear_stress_reduced"].to_numpy(float),
            float(row["strain_start"]),
        )
        runs.append({k: row[k] for k in ("state", "phi", "shear_rate_1_per_s")})
        runs[-1]["relaxation_strain"] = gamma_r
    table = stability_table(
        pd.read_csv(snakemake.input.table),
        seed_relaxation(runs),
        float(snakemake.params.controller_strain),
    )
    table.to_csv(snakemake.output[0], index=False, float_format="%.8g")
    with open(snakemake.log[0], "a") as fh:
        fh.write(
            f"{len(table)} intervals, {int(table['stress_falls'].sum())} with a falling stress\n"
        )
