"""Rule crosscheck_lammps: one periodic LAMMPS run (matched or production state) on the
cross-check packing, through the periodic stage's entry point
stf.geometry.periodic.run_periodic_shear.

Matched runs (params.coulomb_tolerance set) use periodic_shear.in with the cross-check contact
block (stf.crosscheck.contacts.run_matched_lammps) and add the contact number and frictional
fraction.
"""

from pathlib import Path

from rule_io import launch

from stf.crosscheck import contacts as xc_contacts
from stf.geometry.periodic import run_periodic_shear
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]
p = snakemake.params

with fail_cleanly(snakemake.log[0]):
    Path(snakemake.log[0]).unlink(missing_ok=True)
    args = (p.spec, snakemake.input.packing, Path(snakemake.output.summary).parent)
    if p.coulomb_tolerance is None:
        run_periodic_shear(*args, launch(snakemake), log_file=snakemake.log[0])
    else:
        xc_contacts.run_matched_lammps(
            *args, launch(snakemake), p.coulomb_tolerance, log_file=snakemake.log[0]
        )
