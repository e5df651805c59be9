"""Rule rmm_blast: Friedlander blast response (time series with the cumulative input and
absorbed energies; JSON summary with their totals = the table's last row)."""

import logging
import time
from pathlib import Path

from rule_log import logged

from rmm.cli import write_table
from stf.plate.cases import blast_summary, run_blast_case
from stf.plate.summary import write_summary

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    t0 = time.perf_counter()
    res = run_blast_case(snakemake.params.cfg, snakemake.params.case)
    summary = blast_summary(snakemake.params.cfg, snakemake.params.case, res)
    write_table(res.table(), Path(snakemake.output.table))
    write_summary(summary, snakemake.output.summary)
    logging.info("blast %s: %s (%.1f s)", snakemake.params.case, summary, time.perf_counter() - t0)
