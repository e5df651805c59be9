"""Rule figure_couette_profiles: phi(y) and v_x(y) / U across the Couette gap."""

import pandas as pd

from stf import couette_figures, plotting
from stf.io.json_files import read_row
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    runs = []
    for path, summary in zip(snakemake.input.profiles, snakemake.input.summaries, strict=True):
        row = read_row(summary)
        runs.append((row["gap_nominal_diameters"], row["shear_rate_1_per_s"], pd.read_csv(path)))
    out = snakemake.output
    fig = couette_figures.profiles_figure(runs)
    plotting.save_figure(fig, out.png, out.svg, dpi=snakemake.params.dpi, data=out.csv)
