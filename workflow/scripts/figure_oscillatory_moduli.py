"""Rule figure_oscillatory_moduli: G', G'', eta' and I3/I1 against the strain amplitude from
results/micro/periodic/oscillatory.csv (stf.oscillatory_figures.moduli_figure)."""

import pandas as pd

from stf import oscillatory_figures, plotting
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]
p = snakemake.params

with fail_cleanly(snakemake.log[0]):
    table = pd.read_csv(snakemake.input.table)
    fig = oscillatory_figures.moduli_figure(table, phi=p.phi)
    plotting.save_figure(
        fig, snakemake.output.png, snakemake.output.svg, dpi=p.dpi, data=snakemake.output.csv
    )
