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


#: the oscillatory table's columns the moduli figure reads
MODULI_COLUMNS = (
    "state",
    "phi",
    "frequency_hz",
    "strain_amplitude",
    "storage_modulus_pa",
    "storage_modulus_err_pa",
    "loss_modulus_pa",
    "loss_modulus_err_pa",
    "dynamic_viscosity_pa_s",
    "dynamic_viscosity_err_pa_s",
    "i3_over_i1",
    "stationary",
)


def moduli_figure(table: pd.DataFrame, *, phi: float) -> Figure:
    """The amplitude sweeps of the table at ``phi``: G' (filled) and G'' (open) against gamma0,
    eta' = G''/omega and I3/I1, one colour per frequency, one line style per state (solid: the
    first state of the table, dashed: the next); a run that is not stationary gets a grey ring
    (its moduli are those of a transient), a negative G' (possible at tiny amplitudes, where
    noise dominates) is drawn as |G'| with an x."""
    require_columns(table, MODULI_COLUMNS, "oscillatory table")
    rows = table[np.isclose(table["phi"], phi, atol=5e-5)]
    if rows.empty:
        raise ValueError(f"the oscillatory table has no row at phi = {phi:g}")
    states = list(dict.fromkeys(rows["state"]))
    frequencies = sorted(set(rows["frequency_hz"]))
    with style():
        fig, (moduli, viscosity, nonlinear) = plt.subplots(1, 3, figsize=(11.0, 3.4))
        for (state, f), sweep in rows.groupby(["state", "frequency_hz"], sort=False):
            sweep = sweep.sort_values("strain_amplitude")
            colour = f"C{frequencies.index(f) % 10}"
            ls = ("-", "--", ":", "-.")[states.index(state) % 4]
            g0 = sweep["strain_amplitude"].to_numpy(float)
            moving = ~sweep["stationary"].to_numpy(bool)
            tag = f"{state}, {f:g} Hz"
            for ax, col, filled, name in (
                (moduli, "storage_modulus_pa", True, "G'"),
                (moduli, "loss_modulus_pa", False, "G''"),
                (viscosity, "dynamic_viscosity_pa_s", True, "eta'"),
            ):
                y = sweep[col].to_numpy(float)
                err = sweep[col.replace("_pa", "_err_pa")].to_numpy(float)
                pos = y > 0  # a log axis: a negative modulus is drawn as |value| with an x
                ax.errorbar(g0[pos], y[pos], yerr=err[pos], color=colour, ls=ls, lw=0.8,
                            marker="o", ms=4, mfc=colour if filled else "none",
                            label=f"{name} {tag}")  # fmt: skip
                if (~pos).any():
                    ax.plot(g0[~pos], -y[~pos], "x", color=colour, ms=6, label="_")
                ring = moving & pos
                if ring.any():  # a grey ring: the run's moduli are those of a transient
                    ax.plot(g0[ring], y[ring], "o", ms=8, mfc="none", mec="0.5", label="_")
            i3 = sweep["i3_over_i1"].to_numpy(float)
            nonlinear.plot(g0, i3, marker="o", ls=ls, color=colour, mfc="none", lw=0.8, label=tag)
            if moving.any():
                nonlinear.plot(g0[moving], i3[moving], "o", ms=8, mfc="none", mec="0.5", label="_")
        for ax in (moduli, viscosity, nonlinear):
            ax.set_xscale("log")
            ax.set_yscale("log")
        label_panel(moduli, "strain amplitude gamma0", "modulus (Pa)",
                    f"G' (filled), G'' (open), phi {phi:.3f}", fontsize="x-small")  # fmt: skip
        label_panel(viscosity, "strain amplitude gamma0", "eta' = G'' / omega (Pa s)",
                    "dynamic viscosity", fontsize="x-small")  # fmt: skip
        label_panel(nonlinear, "strain amplitude gamma0", "I3 / I1",
                    "third harmonic (grey ring: not stationary)", fontsize="x-small")  # fmt: skip
        fig.tight_layout()
    return fig
