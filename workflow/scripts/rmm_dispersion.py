"""Rule rmm_dispersion: determinant zeros of the RMM system vs Rayleigh-Lamb roots."""

import logging
from pathlib import Path

from rmm.cli import write_table
from stf.plate.cases import dispersion_table
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")
    rows = dispersion_table(snakemake.params.cfg)
    write_table(rows, Path(snakemake.output.table))
    logging.info("%d rows", len(rows["case"]))
