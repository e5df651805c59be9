"""Rule rmm_response: one frequency-response table of the plate (stf.plate.cases case)."""

import logging
import time
from pathlib import Path

from rule_log import logged

from rmm.cli import write_table
from stf.plate.cases import run_response_case

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    t0 = time.perf_counter()
    cols = run_response_case(
        snakemake.params.cfg, snakemake.params.case, snakemake.params.oscillatory_law
    )
    write_table(cols, Path(snakemake.output.table))
    logging.info(
        "case %s: %d frequencies, %d not converged, %.1f s",
        snakemake.params.case,
        len(cols["frequency_hz"]),
        int((~cols["converged"]).sum()),
        time.perf_counter() - t0,
    )
