"""The profiles across the Couette gap: solid fraction phi(y) and mean velocity v_x(y) / U
against the gap fraction (y - y_b) / H, one curve per gap and rate (:func:`profiles_figure`;
DataFrames in, Figure out, like :mod:`stf.micro_figures`)."""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import pandas as pd
from matplotlib.figure import Figure

from stf.plotting import label_panel, require_columns, style

#: columns of a run's profiles.csv the figure reads
PROFILE_COLUMNS = ("gap_fraction", "phi_total", "velocity_ratio")


def profiles_figure(runs: Sequence[tuple[float, float, pd.DataFrame]]) -> Figure:
    """``runs``: (gap in diameters, shear rate in 1/s, profiles.csv table) of each run drawn.
    Left: phi(y) of all spheres (suspension and walls); right: v_x / U with the no-slip
    Newtonian line v_x / U = (y - y_b) / H."""
    with style():
        fig, (ax_phi, ax_v) = plt.subplots(1, 2, figsize=(10.0, 4.2))
        for gap, rate, table in runs:
            require_columns(table, PROFILE_COLUMNS, "profiles.csv")
            label = f"H = {gap:g} d, {rate:g} 1/s"
            ax_phi.plot(table["gap_fraction"], table["phi_total"], marker=".", label=label)
            ax_v.plot(table["gap_fraction"], table["velocity_ratio"], marker=".", label=label)
        ax_v.plot([0.0, 1.0], [0.0, 1.0], color="0.5", linestyle=":", label="no slip, Newtonian")
        for ax in (ax_phi, ax_v):
            ax.axvline(0.0, color="0.7", linewidth=0.8)
            ax.axvline(1.0, color="0.7", linewidth=0.8)
        label_panel(ax_phi, "(y - y_b) / H", "solid fraction phi(y)", "Solid fraction", fontsize=7)
        label_panel(ax_v, "(y - y_b) / H", "v_x / U", "Velocity", fontsize=7)
        fig.tight_layout()
    return fig
