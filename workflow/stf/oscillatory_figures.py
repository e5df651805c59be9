"""The Lissajous figure of the oscillatory stage: the stress of the analysed cycles against the
imposed strain (elastic projection) and against the rate (viscous projection), each normalised by
its largest magnitude (Ewoldt, Hosoi & McKinley, J. Rheol. 52, 1427, 2008). A linear
viscoelastic response is an ellipse in both; a purely viscous one a line against the rate and a
circle against the strain; contacts that switch on over part of a cycle bend the curves."""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from stf.plotting import label_panel, require_columns, style

#: the series columns the figure reads
SERIES_COLUMNS = ("step", "strain", "reduced_shear_rate", "shear_stress_pa")


def normalised(values: np.ndarray) -> np.ndarray:
    """``values`` over their largest magnitude (about their mean: the cycle's offset removed)."""
    centred = values - values.mean()
    peak = float(np.abs(centred).max())
    return centred / peak if peak > 0.0 else centred


def lissajous_figure(
    runs: Sequence[tuple[float, pd.DataFrame, int]], *, state: str, frequency_hz: float
) -> Figure:
    """``runs``: (strain amplitude, the run's series, the first analysed step) per amplitude,
    drawn one colour each; the legend gives the stress amplitude in Pa."""
    with style():
        fig, (elastic, viscous) = plt.subplots(1, 2, figsize=(8.0, 3.6))
        for k, (gamma0, series, first) in enumerate(sorted(runs, key=lambda r: r[0])):
            require_columns(series, SERIES_COLUMNS, f"oscillatory series at gamma0 {gamma0:g}")
            cycles = series[series["step"] >= first]
            stress = cycles["shear_stress_pa"].to_numpy(float)
            amplitude = 0.5 * float(stress.max() - stress.min())
            label = f"gamma0 {gamma0:g} ({amplitude:.3g} Pa)"
            y = normalised(stress)
            colour = f"C{k}"
            elastic.plot(normalised(cycles["strain"].to_numpy(float)), y, color=colour, label=label)
            rate = normalised(cycles["reduced_shear_rate"].to_numpy(float))
            viscous.plot(rate, y, color=colour, label=label)
        for ax in (elastic, viscous):
            ax.set_xlim(-1.05, 1.05)
            ax.set_ylim(-1.05, 1.05)
            ax.set_aspect("equal")
        title = f"state {state}, {frequency_hz:g} Hz"
        for ax, x, kind in ((elastic, "strain", "elastic"), (viscous, "rate", "viscous")):
            label_panel(ax, f"{x} / its amplitude", "stress / its amplitude", f"{kind}: {title}",
                        fontsize="small")  # fmt: skip
        fig.tight_layout()
    return fig


def lissajous_amplitudes(amplitudes: Sequence[float], count: int = 3) -> list[float]:
    """Up to ``count`` amplitudes of the grid: its smallest, its largest and one in between."""
    ordered = sorted(set(amplitudes))
    if len(ordered) <= count:
        return ordered
    return [ordered[0], ordered[len(ordered) // 2], ordered[-1]]
