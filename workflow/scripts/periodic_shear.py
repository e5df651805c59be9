"""Rule periodic_shear(_stress): one Lees-Edwards shear run of the periodic cell (stf.periodic)."""

from stf.lammps_run import fail_cleanly
from stf.periodic import rate_rows, run_periodic_shear, with_estimated_rate
from stf.runs import rule_run_arguments

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    spec = snakemake.params.spec
    if spec["control"] == "stress":
        spec = with_estimated_rate(spec, rate_rows(list(snakemake.input.rate_runs)))
    run_periodic_shear(
        spec,
        snakemake.input.packing,
        **rule_run_arguments(snakemake),
        template=snakemake.input.template,
        forcefield=snakemake.input.forcefield,
    )
