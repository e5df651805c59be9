"""The oscillatory table (results/micro/periodic/oscillatory.csv) -> the oscillatory law JSON
the plate reads (results/fit/oscillatory_law.json; the reader and its conventions:
rheology.oscillatory_law).

One law entry per (phi, state) of the table, each a full grid of its frequencies x strain
amplitudes (a missing point is refused: the bilinear interpolation needs every node). The
``selected`` entry is the fit's solid fraction and state (the plate's film).
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from rheology.oscillatory_law import GRID_KEYS, MODEL, OscillatoryLaw

REQUIRED_COLUMNS = ("phi", "state", "frequency_hz", "strain_amplitude", *GRID_KEYS,
                    "i3_over_i1", "stationary")  # fmt: skip


def _grid(group: pd.DataFrame, column: str, f: np.ndarray, a: np.ndarray) -> list[list[Any]]:
    table = group.pivot(index="frequency_hz", columns="strain_amplitude", values=column)
    return table.reindex(index=f, columns=a).to_numpy().tolist()


def law_entry(group: pd.DataFrame) -> dict[str, Any]:
    """The law entry of one (phi, state) group of table rows."""
    phi, state = float(group["phi"].iloc[0]), str(group["state"].iloc[0])
    f = np.sort(group["frequency_hz"].unique())
    a = np.sort(group["strain_amplitude"].unique())
    have = set(zip(group["frequency_hz"], group["strain_amplitude"], strict=True))
    missing = [(fi, ai) for fi in f for ai in a if (fi, ai) not in have]
    if missing:
        fi, ai = missing[0]
        raise ValueError(
            f"oscillatory table (phi {phi:g}, {state}) has no row at {fi:g} Hz, strain "
            f"amplitude {ai:g}: the law needs every frequency at every amplitude"
        )
    if group.duplicated(["frequency_hz", "strain_amplitude"]).any():
        raise ValueError(f"oscillatory table (phi {phi:g}, {state}) repeats a grid point")
    entry: dict[str, Any] = {
        "phi": phi,
        "state": state,
        "frequencies_hz": f.tolist(),
        "strain_amplitudes": a.tolist(),
        "frequency_range_hz": [float(f[0]), float(f[-1])],
        "strain_amplitude_range": [float(a[0]), float(a[-1])],
    }
    if "n_particles" in group:  # the cell the moduli come from
        entry["n_particles"] = sorted({int(n) for n in group["n_particles"]})
    for key in (*GRID_KEYS, "i3_over_i1"):
        entry[key] = _grid(group, key, f, a)
    stationary = group["stationary"].astype(str).str.lower() == "true"
    entry["stationary"] = _grid(group.assign(stationary=stationary), "stationary", f, a)
    return entry


def oscillatory_law_dict(
    table: pd.DataFrame, phi: float, state: str, data_file: str = "", data_sha256: str = ""
) -> dict[str, Any]:
    """The law JSON's dictionary; ValueError if a column, a grid point or the selected
    (phi, state) is missing, or if an entry is not a valid law (rheology.oscillatory_law)."""
    absent = [c for c in REQUIRED_COLUMNS if c not in table.columns]
    if absent:
        raise ValueError(f"oscillatory table lacks column(s): {', '.join(absent)}")
    keys = [table["state"], table["phi"].round(4)]
    laws = [law_entry(group) for _, group in table.groupby(keys, sort=True)]
    d = {
        "model": MODEL,
        "selected": {"phi": float(phi), "state": state},
        "sign_convention": "exp(-i w t): G* = G' - i G'', eta* = (G'' + i G') / w, C* = eta* / h",
        "interpolation": "log|G*| and atan2(G'', G') bilinear in (log w, log gamma0)",
        "extrapolation": "gamma0 clamped to strain_amplitude_range; frequency refused outside",
        "uncertainty": "standard errors of G', G'' per node, bilinear weights, divided by w",
        "laws": laws,
        "data_file": data_file,
        "data_sha256": data_sha256,
    }
    for entry in laws:
        OscillatoryLaw(d, entry["phi"], entry["state"])
    OscillatoryLaw(d)  # the selected entry exists
    return d


def write_oscillatory_law(table_path: str | Path, out: str | Path, phi: float, state: str) -> dict:
    """Read the table, write the law JSON (sorted keys, 2-space indent); returns the dict."""
    table_path = Path(table_path)
    raw = table_path.read_bytes()
    d = oscillatory_law_dict(
        pd.read_csv(table_path), phi, state, str(table_path), hashlib.sha256(raw).hexdigest()
    )
    Path(out).write_text(json.dumps(d, indent=2, sort_keys=True) + "\n")
    return d
