"""Rule rmm_design_map: plate loss factor and blast absorption against film thickness,
layer material, fluid and the STF film's law (rmm.design), and the viscous-C sweep with its
optimum."""

import logging
import time
from pathlib import Path

import numpy as np
from rule_log import logged

from rmm.cli import write_table
from stf.plate.cases import run_design_map

snakemake = globals()["snakemake"]

with logged(snakemake.log[0]):
    t0 = time.perf_counter()
    rows, sweep = run_design_map(snakemake.params.cfg, snakemake.params.oscillatory_law)
    write_table({k: np.asarray(v) for k, v in rows.items()}, Path(snakemake.output.table))
    write_table({k: np.asarray(v) for k, v in sweep.items()}, Path(snakemake.output.sweep))
    logging.info("design map: %d rows, %.1f s", len(rows["fluid"]), time.perf_counter() - t0)
