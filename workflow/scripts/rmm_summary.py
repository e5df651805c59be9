"""Rule rmm_summary: the numbers of the RMM tables quoted in the README."""

import logging

from rule_log import logged

from stf.plate.summary import case_paths, summarise, write_summary

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    s = summarise(
        snakemake.params.cfg,
        case_paths(snakemake.input.responses, snakemake.params.cases),
        case_paths(snakemake.input.blasts, snakemake.params.blast_cases),
    )
    write_summary(s, snakemake.output.summary)
    logging.info("%s", s.get("thickening"))
