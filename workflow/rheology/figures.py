"""The fit stage's figures and the numbers they plot (the CSV beside each figure).

- :func:`stress_space_table` / :func:`plot_stress_space`: eta_r against sigma for every phi,
  state and control mode (data with error bars), the fitted stress law (from the models CSV,
  whichever law the plate got) at each phi of its state and of its frictionless limit, and
  phi_J(sigma);
- :func:`flow_curve_table` / :func:`plot_flow_curve`: eta(gd) at the plate's phi, the rows
  and the law handed to the plate (through :func:`rheology.law.load_law`), and the comparison
  law.

Every table is long-format with a ``kind`` column (data, law, phi_J, comparison).
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from rheology.data import read_flow_rows
from rheology.law import ViscosityLaw, law_from_dict
from rheology.models import (
    STRESS_MODEL,
    frictionless_parameters,
    jamming_fraction,
    relative_viscosity,
)

LINE_STYLES = ("-", "--", ":")  # the law of each state (fitted state first, alphabetically)


def _states(rate_table: Path, stress_table: Path | None) -> list[str | None]:
    states: set[str] = set()
    for path in (rate_table, stress_table):
        if path is not None and Path(path).is_file():
            df = pd.read_csv(path)
            if "state" in df.columns:
                states |= {str(s) for s in df["state"].dropna()}
    return sorted(states) or [None]


@dataclass(frozen=True)
class StressLaw:
    """The fitted stress law drawn over the data, whichever law the plate was handed: its
    parameters, the state it was fitted to and the state fitted as its frictionless limit."""

    parameters: dict[str, float]
    state: str | None
    frictionless_state: str | None = None

    def for_state(self, state: str | None) -> dict[str, float] | None:
        """Parameters for ``state``: the fitted ones, their frictionless limit, or None."""
        if state == self.state:
            return dict(self.parameters)
        if state is not None and state == self.frictionless_state:
            return frictionless_parameters(self.parameters)
        return None


def stress_law_from_models(
    models_csv: str | Path, state: str | None, frictionless_state: str | None = None
) -> StressLaw | None:
    """The ``wyart_cates_stress`` row of a models CSV as a :class:`StressLaw` (None if the
    stress law was not fitted or did not converge)."""
    models = pd.read_csv(models_csv)
    row = models[(models["model"] == STRESS_MODEL) & models["converged"].astype(bool)]
    if row.empty:
        return None
    return StressLaw(json.loads(row.iloc[0]["parameters_json"]), state, frictionless_state)


def _law_frames(
    state: str | None, phis: list[float], grid: np.ndarray, params: dict[str, float]
) -> list[pd.DataFrame]:
    """eta_r(sigma) of the law at every phi of a state and its phi_J(sigma)."""
    frames = [
        pd.DataFrame(
            dict(
                kind="law",
                state=state,
                control="",
                phi=phi,
                sigma_pa=grid,
                eta_r=relative_viscosity(grid, phi, params),
                eta_r_err=0.0,
            )
        )
        for phi in phis
    ]
    phi_j = jamming_fraction(grid, params)
    frames.append(
        pd.DataFrame(
            dict(
                kind="phi_J",
                state=state,
                control="",
                phi=np.nan,
                sigma_pa=grid,
                eta_r=phi_j,
                eta_r_err=0.0,
            )
        )  # fmt: skip
    )
    return frames


def stress_space_table(
    rate_table: str | Path,
    stress_table: str | Path | None,
    law: StressLaw | None,
    n: int = 120,
) -> pd.DataFrame:
    """Data rows of every state, and (for a stress law) eta_r(sigma) and phi_J(sigma) at every
    phi of the law's state over the data's stresses."""
    frames, sigma_all = [], []
    for state in _states(Path(rate_table), None if stress_table is None else Path(stress_table)):
        rows = read_flow_rows(rate_table, stress_table, state=state)
        sigma_all.append(rows.sigma)
        frames.append(
            pd.DataFrame(
                dict(
                    kind="data",
                    state=state,
                    control=rows.control,
                    phi=rows.phi,
                    sigma_pa=rows.sigma,
                    eta_r=rows.eta / rows.eta_f,
                    eta_r_err=rows.err / rows.eta_f,
                )
            )
        )
        params = None if law is None else law.for_state(state)
        if params is not None:
            sig = np.concatenate(sigma_all)
            grid = np.geomspace(sig.min() / 3.0, sig.max() * 3.0, n)
            frames += _law_frames(state, rows.phis, grid, params)
    return pd.concat(frames, ignore_index=True)


def flow_curve_table(
    rate_table: str | Path,
    stress_table: str | Path | None,
    law: ViscosityLaw,
    comparison_law: dict | None = None,
    n: int = 160,
) -> pd.DataFrame:
    """Rows at the plate's phi (the law's phi, or the tables' only one) and the plate's law
    eta(gd) (and the comparison law) over their rates."""
    rows = read_flow_rows(rate_table, stress_table, state=law.metadata.get("state"))
    phi = law.metadata.get("phi") or rows.phis[0]
    m = rows.at_phi(phi)
    frames = [
        pd.DataFrame(
            dict(
                kind="data",
                control=rows.control[m],
                phi=phi,
                shear_rate_1_per_s=rows.gd[m],
                viscosity_pa_s=rows.eta[m],
                viscosity_err_pa_s=rows.err[m],
            )
        )  # fmt: skip
    ]
    lo, hi = law.shear_rate_range or (rows.gd[m].min(), rows.gd[m].max())
    grid = np.geomspace(lo, hi, n)
    laws = [("law", law)] + (
        [("comparison", law_from_dict(comparison_law))] if comparison_law else []
    )
    for kind, f in laws:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            eta = f(grid)
        frames.append(
            pd.DataFrame(
                dict(
                    kind=kind,
                    control="",
                    phi=phi,
                    shear_rate_1_per_s=grid,
                    viscosity_pa_s=eta,
                    viscosity_err_pa_s=0.0,
                )
            )  # fmt: skip
        )
    return pd.concat(frames, ignore_index=True)


def _points(ax, d: pd.DataFrame, x: str, y: str, err: str) -> None:
    """Error bars of the data rows, one colour per phi, filled = rate, open = stress control,
    circle / triangle per state."""
    phis = sorted(d["phi"].unique())
    states = sorted(d["state"].astype(str).unique()) if "state" in d.columns else ["None"]
    for (phi, ctrl, state), g in d.groupby(
        ["phi", "control", d.get("state", pd.Series("None", index=d.index)).astype(str)]
    ):
        ax.errorbar(
            g[x], g[y], yerr=g[err], fmt="o^sv"[states.index(state) % 4], ms=4,
            color=f"C{phis.index(phi) % 10}", mfc="none" if ctrl == "stress" else None,
            label=f"phi={phi:g} {ctrl} {'' if state == 'None' else state}".strip(),
        )  # fmt: skip


def plot_stress_space(table: pd.DataFrame) -> Figure:
    """eta_r(sigma) (left) and phi_J(sigma) (right)."""
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10.0, 5.6))
    data = table[table["kind"] == "data"]
    _points(ax, data, "sigma_pa", "eta_r", "eta_r_err")
    phis = sorted(data["phi"].unique())
    laws = table[table["kind"] != "data"].assign(state=lambda t: t["state"].astype(str))
    states = sorted(laws["state"].unique())
    styles = {s: LINE_STYLES[i % len(LINE_STYLES)] for i, s in enumerate(states)}
    for (phi, state), g in laws[laws["kind"] == "law"].groupby(["phi", "state"]):
        c = f"C{phis.index(phi) % 10}" if phi in phis else "k"
        ax.plot(g["sigma_pa"], g["eta_r"], styles[state], color=c, lw=1)
    for state, g in laws[laws["kind"] == "phi_J"].groupby("state"):
        bx.plot(g["sigma_pa"], g["eta_r"], "k" + styles[state], label=f"law, {state}")
    ax.set(xscale="log", yscale="log", xlabel="shear stress sigma [Pa]", ylabel="eta_r")
    bx.set(xscale="log", xlabel="shear stress sigma [Pa]", ylabel="phi_J(sigma)")
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=6, frameon=False)
    if len(laws):
        bx.legend(fontsize=7)
    fig.tight_layout(rect=(0.0, 0.2, 1.0, 1.0))
    return fig


def plot_flow_curve(table: pd.DataFrame) -> Figure:
    """eta(gd) at the plate's phi: rows, the plate's law, the comparison law."""
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    d = table[table["kind"] == "data"].assign(state="None")
    _points(ax, d, "shear_rate_1_per_s", "viscosity_pa_s", "viscosity_err_pa_s")
    for kind, style in (("law", "k-"), ("comparison", "k--")):
        g = table[table["kind"] == kind]
        if len(g):
            ax.plot(g["shear_rate_1_per_s"], g["viscosity_pa_s"], style, label=kind)
    ax.set(xscale="log", yscale="log", xlabel="shear rate [1/s]", ylabel="eta [Pa s]")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def save(fig: Figure, table: pd.DataFrame, png: str | Path, svg: str | Path, csv: str | Path):
    """The figure as PNG and SVG and its numbers as CSV, byte for byte the same on a rerun (a
    fixed SVG id salt, no date in the metadata)."""
    with plt.rc_context({"svg.hashsalt": "rheology-figures"}):
        fig.savefig(png, dpi=150, metadata={"Software": "rheology"})
        fig.savefig(svg, metadata={"Date": None, "Creator": "rheology"})
    plt.close(fig)
    table.to_csv(csv, index=False, float_format="%.10g")
