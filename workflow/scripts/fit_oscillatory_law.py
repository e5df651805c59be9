"""Rule fit_oscillatory_law: results/micro/periodic/oscillatory.csv -> the oscillatory film
law results/fit/oscillatory_law.json (rheology.oscillatory_export)."""

from rheology.oscillatory_export import write_oscillatory_law
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]
p = snakemake.params

with fail_cleanly(snakemake.log[0]):
    law = write_oscillatory_law(snakemake.input.table, snakemake.output.law, p.phi, p.state)
    with open(snakemake.log[0], "a") as fh:
        for entry in law["laws"]:
            moving = sum(not s for row in entry["stationary"] for s in row)
            fh.write(
                f"phi {entry['phi']:g} {entry['state']}: {len(entry['frequencies_hz'])} "
                f"frequencies x {len(entry['strain_amplitudes'])} amplitudes, {moving} grid "
                "point(s) not stationary (kept, flagged in the law's 'stationary')\n"
            )
        fh.write(f"selected: {law['selected']} -> {snakemake.output.law}\n")
