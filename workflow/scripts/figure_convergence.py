"""Rule figure_convergence: eta_r against St, 1/k and 1/N with each series' fitted line."""

import pandas as pd

from stf import convergence_figures, plotting
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]
p = snakemake.params

with fail_cleanly(snakemake.log[0]):
    fig = convergence_figures.convergence_figure(pd.read_csv(snakemake.input.table), p.factors)
    plotting.save_figure(
        fig, snakemake.output.png, snakemake.output.svg, dpi=p.dpi, data=snakemake.output.csv
    )
