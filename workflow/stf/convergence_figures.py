"""The convergence matrix's figure: eta_r against the Stokes number, the inverse contact
stiffness and 1/N, each factor's series with its fitted line to the limit 0
(:func:`convergence_figure`; DataFrames in, Figure out, like :mod:`stf.onset_figures`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from stf.convergence import (
    TABLE_COLUMNS,
    factor_variable,
    point_key,
    series_fit,
    weighted_mean,
)
from stf.plotting import label_panel, require_columns, style

#: the panels: factor, x label, title
PANELS = (
    ("stokes", "Stokes number St", "inertia: St -> 0"),
    ("stiffness", "k_production / k", "stiffness: rigid limit 1/k -> 0"),
    ("size", "1 / N", "size: N -> infinity"),
)


def point_label(control: str, phi: float, point: float) -> str:
    """Legend text of one (phi, control, rate or stress) point."""
    unit = "1/s" if control == "rate" else "Pa"
    return f"phi {phi:.3f}, {point:g} {unit}"


def convergence_figure(table: pd.DataFrame, factors: Mapping[str, Sequence[str]]) -> Figure:
    """Three panels (:data:`PANELS`): per (phi, control, rate or stress), the state means of a
    factor's series (``factors``: factor -> its states, the convergence config) with their
    weighted errors (stf.convergence.weighted_mean) against the factor's variable (1/k over
    its production value: k scales with the rate), and the
    fitted line (stf.convergence.series_fit) drawn down to the limit 0 (open marker: the
    intercept). A factor without a series is an empty panel saying so."""
    require_columns(table, TABLE_COLUMNS, "convergence table")
    keyed = table.assign(point=point_key(table), phi=table["phi"].round(4))
    groups = list(keyed.groupby(["control", "phi", "point"], sort=True))
    with style():
        fig, axes = plt.subplots(1, len(PANELS), figsize=(12.0, 3.8))
        for ax, (factor, xlabel, title) in zip(axes, PANELS, strict=True):
            states = list(factors.get(factor) or [])
            for k, ((control, phi, point), rows) in enumerate(groups):
                own = rows[rows["state"].isin(states)]
                if own.empty:
                    continue
                colour = f"C{k % 10}"
                fit, x_production = series_fit(own, factor, states)
                # 1/k goes as 1/rate: the stiffness panel shows it over the production value
                scale = x_production if factor == "stiffness" else 1.0
                x = factor_variable(own, factor) / scale
                means = [
                    (
                        float(np.mean(x[(own["state"] == s).to_numpy()])),
                        *weighted_mean(
                            own.loc[own["state"] == s, "relative_viscosity"],
                            own.loc[own["state"] == s, "relative_viscosity_err"],
                        ),
                    )
                    for s in states
                    if (own["state"] == s).any()
                ]
                xs, ys, es = (np.array(v) for v in zip(*means, strict=True))
                label = point_label(control, phi, point)
                ax.errorbar(xs, ys, yerr=es, fmt="o", color=colour, label=label)
                if np.isfinite(fit.slope):
                    line = np.linspace(0.0, float(xs.max()), 20)
                    ax.plot(
                        line,
                        fit.at(line * scale),
                        "--",
                        color=colour,
                        lw=0.8,
                        label=f"_{label} fit",
                    )
                    ax.plot([0.0], [fit.intercept], "o", color=colour, mfc="none", label="_limit")
            if not states:
                ax.text(0.5, 0.5, "no series", transform=ax.transAxes, ha="center")
            ax.set_yscale("log")
            ax.set_xlim(left=0.0)
            ax.xaxis.set_major_locator(MaxNLocator(4))
            ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 3))
            label_panel(ax, xlabel, "relative viscosity eta_r", title, fontsize=7)
        fig.tight_layout()
    return fig
