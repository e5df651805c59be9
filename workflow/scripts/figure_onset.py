"""Rule figure_onset: the stress-controlled flow curve, its rate fluctuations and rate series."""

import pandas as pd

from stf import onset_figures, plotting
from stf.io.run_files import rows_and_series
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]
p = snakemake.params

with fail_cleanly(snakemake.log[0]):
    series = [
        (row["imposed_shear_stress_pa"], frame, row["strain_start"])
        for row, frame in rows_and_series(snakemake.input.series, snakemake.input.summaries)
    ]
    fig = onset_figures.onset_figure(
        pd.read_csv(snakemake.input.table),
        series,
        rate_table=pd.read_csv(snakemake.input.rate_table),
        state=p.state,
        series_label=f"phi {float(p.phi):.3f}, seed {p.seed}",
    )
    plotting.save_figure(
        fig, snakemake.output.png, snakemake.output.svg, dpi=p.dpi, data=snakemake.output.csv
    )
