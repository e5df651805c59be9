"""Rule rmm_blast: Friedlander blast response (time series with the cumulative input and
absorbed energies; JSON summary with their totals = the table's last row)."""

import json
import logging
import time
from pathlib import Path

from rmm.cli import json_safe, write_table
from stf.plate.cases import blast_summary, run_blast_case
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]

with fail_cleanly(snakemake.log[0]):
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")
    logging.captureWarnings(True)
    t0 = time.perf_counter()
    res = run_blast_case(snakemake.params.cfg, snakemake.params.case)
    summary = blast_summary(snakemake.params.cfg, snakemake.params.case, res)
    write_table(res.table(), Path(snakemake.output.table))
    tmp = Path(snakemake.output.summary + ".tmp")
    tmp.write_text(json.dumps(json_safe(summary), indent=2, allow_nan=False) + "\n")
    tmp.replace(snakemake.output.summary)
    logging.info("blast %s: %s (%.1f s)", snakemake.params.case, summary, time.perf_counter() - t0)
