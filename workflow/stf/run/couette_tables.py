"""The Couette stage's tables: every run's row (``results/micro/couette/runs.csv``) and the gap
series, the seed averages per (gap, rate) (``results/micro/couette/gap_series.csv``,
:data:`GAP_SERIES_COLUMNS`)."""

from __future__ import annotations

import os

import pandas as pd

from stf.io.json_files import read_row
from stf.run.seed_average import average_group

#: the gap series' values (seed means), after its keys gap_diameters and shear_rate_1_per_s
SERIES_VALUES = [
    "relative_viscosity",
    "relative_viscosity_err",
    "core_shear_rate_1_per_s",
    "core_shear_rate_err_1_per_s",
    "core_relative_viscosity",
    "core_relative_viscosity_err",
    "slip_length_diameters",
    "slip_length_err_diameters",
    "depletion_thickness_diameters",
    "phi_core",
    "gap_solid_fraction",
    "shear_stress_pa",
    "shear_stress_err_pa",
    "wall_normal_stress_pa",
    "wall_normal_stress_err_pa",
]
#: columns of one run's row kept in runs.csv
RUN_COLUMNS = [
    "state",
    "phi",
    "seed",
    "gap_nominal_diameters",
    "gap_diameters",
    "wall_thickness_diameters",
    "n_particles",
    "n_wall_particles",
    "shear_rate_1_per_s",
    *SERIES_VALUES,
    "top_pair_stress_pa",
    "top_pair_stress_err_pa",
    "bottom_pair_stress_pa",
    "bottom_pair_stress_err_pa",
    "contact_number",
    "contact_number_err",
    "max_overlap",
    "stationary",
    "strain_start",
    "strain_end",
]
#: value column -> its standard-error column (combined over the seeds)
ERROR_OF = {
    "shear_stress_pa": "shear_stress_err_pa",
    "relative_viscosity": "relative_viscosity_err",
    "core_shear_rate_1_per_s": "core_shear_rate_err_1_per_s",
    "core_relative_viscosity": "core_relative_viscosity_err",
    "slip_length_diameters": "slip_length_err_diameters",
    "wall_normal_stress_pa": "wall_normal_stress_err_pa",
    "contact_number": "contact_number_err",
}
GAP_SERIES_COLUMNS = ["gap_diameters", "shear_rate_1_per_s", *SERIES_VALUES]
GAP_SERIES_COLUMNS += ["gap_nominal_diameters", "wall_thickness_diameters", "state", "phi"]
GAP_SERIES_COLUMNS += ["stationary", "max_overlap", "n_seeds", "seeds"]


def run_rows(summaries: list[str | os.PathLike[str]]) -> pd.DataFrame:
    """Every run's row (:data:`RUN_COLUMNS`), sorted by gap, rate and seed."""
    rows = [{k: read_row(path)[k] for k in RUN_COLUMNS} for path in summaries]
    table = pd.DataFrame(rows, columns=RUN_COLUMNS)
    order = ["gap_nominal_diameters", "shear_rate_1_per_s", "seed"]
    return table.sort_values(order).reset_index(drop=True)


def gap_series(runs: pd.DataFrame) -> pd.DataFrame:
    """One row per (nominal gap, rate): the seed means, their combined errors
    (:func:`stf.run.seed_average.average_group`), ``n_seeds``."""
    keys = ["gap_nominal_diameters", "shear_rate_1_per_s"]
    value_columns = [c for c in RUN_COLUMNS if c != "seed"]
    rows = [
        average_group(group, value_columns, ERROR_OF) for _, group in runs.groupby(keys, sort=True)
    ]
    return pd.DataFrame(rows)[GAP_SERIES_COLUMNS]
