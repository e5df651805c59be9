"""A run's result files read together: its summary row (``summary.json``) and its series."""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

import pandas as pd

from stf.io.json_files import read_row


def rows_and_series(
    series: Sequence[str | os.PathLike[str]], summaries: Sequence[str | os.PathLike[str]]
) -> list[tuple[dict[str, Any], pd.DataFrame]]:
    """(summary row, series table) of each run, ``series[k]`` and ``summaries[k]`` one run's."""
    return [(read_row(m), pd.read_csv(s)) for s, m in zip(series, summaries, strict=True)]
