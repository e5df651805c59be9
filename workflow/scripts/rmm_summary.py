"""Rule rmm_summary: the numbers of the RMM tables quoted in the README."""

import logging

from stf.plate.summary import case_paths, summarise, write_summary
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")
    logging.captureWarnings(True)
    s = summarise(
        snakemake.params.cfg,
        case_paths(snakemake.input.responses, snakemake.params.cases),
        case_paths(snakemake.input.blasts, snakemake.params.blast_cases),
    )
    write_summary(s, snakemake.output.summary)
    logging.info("%s", s.get("thickening"))
