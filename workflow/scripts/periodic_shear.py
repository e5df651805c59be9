"""Rules periodic_shear(_stress): one Lees-Edwards run of the periodic cell
(stf.geometry.periodic)."""

from rule_io import run_arguments

from stf.geometry.periodic import rate_rows, run_periodic_shear, with_estimated_rate
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    spec = snakemake.params.spec
    if spec["control"] == "stress":
        spec = with_estimated_rate(spec, rate_rows(list(snakemake.input.rate_runs)))
    run_periodic_shear(
        spec,
        snakemake.input.packing,
        **run_arguments(snakemake),
        template=snakemake.input.template,
        forcefield=snakemake.input.forcefield,
    )
