"""Rule figure_lissajous: the stress of the analysed cycles against strain and rate at up to
three strain amplitudes (stf.oscillatory_figures)."""

from stf import oscillatory_figures, plotting
from stf.io.run_files import rows_and_series
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]
p = snakemake.params

with fail_cleanly(snakemake.log[0]):
    runs = []
    for row, frame in rows_and_series(snakemake.input.series, snakemake.input.summaries):
        run = row["spec"]["run"]
        first = int(row["n_steps"]) // int(run["cycles"]) * int(run["transient_cycles"])
        runs.append((float(row["strain_amplitude"]), frame, first))
    fig = oscillatory_figures.lissajous_figure(runs, state=p.state, frequency_hz=p.frequency)
    plotting.save_figure(
        fig, snakemake.output.png, snakemake.output.svg, dpi=p.dpi, data=snakemake.output.csv
    )
