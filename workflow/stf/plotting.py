"""Figures of the workflow: one pure function per figure (DataFrames in, Figure out).

Every figure function takes tables (pandas DataFrames, as read from the stages' CSV files) and
returns a :class:`matplotlib.figure.Figure`; :func:`save_figure` writes it as PNG and SVG with
a fixed style and no timestamps, so the same tables give byte-identical files:

- Agg backend, a fixed rc style (:data:`STYLE`), ``svg.hashsalt`` fixed (the SVG element ids
  are otherwise random), text in SVG as paths (no font-dependent ``<text>``);
- PNG metadata ``Software`` fixed, SVG/PDF ``Date`` removed, ``Creator`` fixed.

The thin rule scripts (``workflow/scripts/figure_*.py``) read the CSV files named as their
inputs, call one function here and :func:`save_figure`.
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

CREATOR = "stf-workflow"

#: the shared rc style of every figure
STYLE: dict[str, Any] = {
    "svg.hashsalt": "stf-workflow-figures",
    "svg.fonttype": "path",
    "pdf.fonttype": 42,
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 7,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.2,
    "lines.markersize": 4,
    "errorbar.capsize": 2,
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "image.cmap": "viridis",
    "axes.prop_cycle": matplotlib.cycler(
        color=["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"]
    ),
}


@contextmanager
def style() -> Iterator[None]:
    """The shared figure style (use around figure creation)."""
    with matplotlib.rc_context(STYLE):
        yield


#: the plotted-data CSV: per point its panel (axes index) and that axes' title, labels, scales
#: and limits, the series (legend label), the kind of artist, and the numbers
DATA_COLUMNS = (
    "panel", "title", "x_label", "y_label", "x_scale", "y_scale", "x_min", "x_max", "y_min",
    "y_max", "series", "kind", "point", "x", "y", "y_lo", "y_hi", "value",
)  # fmt: skip


def _series(label: str, k: int) -> str:
    return label if label and not label.startswith("_") else f"unlabelled {k}"


def _axes_rows(ax, panel: int) -> list[dict[str, Any]]:
    """The numbers drawn in one axes: lines (x, y), error bars (y_lo, y_hi), segments
    (hlines/vlines: their end points), bands (fill_between: the polygon's vertices), patch
    collections (centre x, y; y_lo, y_hi = y -/+ radius; colour value) and rectangles
    (axvspan, bars: two opposite corners)."""
    from matplotlib.collections import LineCollection, PatchCollection, PolyCollection
    from matplotlib.container import ErrorbarContainer
    from matplotlib.patches import Rectangle

    rows: list[dict[str, Any]] = []
    (x_min, x_max), (y_min, y_max) = ax.get_xlim(), ax.get_ylim()
    axes = {"panel": panel, "title": ax.get_title(), "x_label": ax.get_xlabel(),
            "y_label": ax.get_ylabel(), "x_scale": ax.get_xscale(), "y_scale": ax.get_yscale(),
            "x_min": x_min, "x_max": x_max, "y_min": y_min, "y_max": y_max}  # fmt: skip

    def add(series: str, kind: str, x, y, lo=None, hi=None, value=None) -> None:
        for i in range(len(x)):
            rows.append({**axes, "series": series, "kind": kind,
                         "point": i, "x": float(x[i]), "y": float(y[i]),
                         "y_lo": np.nan if lo is None else float(lo[i]),
                         "y_hi": np.nan if hi is None else float(hi[i]),
                         "value": np.nan if value is None else float(value[i])})  # fmt: skip

    in_containers = set()
    for c in ax.containers:
        if isinstance(c, ErrorbarContainer):
            data_line, _, bars = c.lines
            in_containers.add(data_line)
            x, y = (np.asarray(v, float) for v in data_line.get_data())
            lo = hi = None
            if bars:
                seg = np.array([s for s in bars[0].get_segments()], float)
                lo, hi = seg[:, :, 1].min(axis=1), seg[:, :, 1].max(axis=1)
            add(c.get_label(), "errorbar", x, y, lo, hi)
    for k, line in enumerate(ax.get_lines()):
        if line in in_containers or any(line in c.lines[1] for c in ax.containers
                                        if isinstance(c, ErrorbarContainer)):  # fmt: skip
            continue
        x, y = (np.asarray(v, float) for v in line.get_data())
        add(_series(line.get_label(), k), "line", x, y)
    bars = {b for c in ax.containers if isinstance(c, ErrorbarContainer) for b in c.lines[2]}
    for k, coll in enumerate(ax.collections):
        if isinstance(coll, LineCollection):
            if coll not in bars:  # error bars are in their container's rows
                for seg in coll.get_segments():
                    seg = np.asarray(seg, float)
                    add(_series(coll.get_label(), k), "segment", seg[:, 0], seg[:, 1])
            continue
        if isinstance(coll, PatchCollection):
            ext = np.array([p.get_extents().get_points() for p in coll.get_paths()], float)
            centre = ext.mean(axis=1)
            radius = (ext[:, 1, 1] - ext[:, 0, 1]) / 2
            vals = coll.get_array()
            add(_series(coll.get_label(), k), "patches", centre[:, 0], centre[:, 1],
                centre[:, 1] - radius, centre[:, 1] + radius,
                None if vals is None else np.asarray(vals, float))  # fmt: skip
        elif isinstance(coll, PolyCollection):
            for path in coll.get_paths():
                v = np.asarray(path.vertices, float)
                add(_series(coll.get_label(), k), "band", v[:, 0], v[:, 1])
    for k, patch in enumerate(ax.patches):
        if isinstance(patch, Rectangle):  # spans and bars: two opposite corners
            x0, y0 = patch.get_x(), patch.get_y()
            x1, y1 = x0 + patch.get_width(), y0 + patch.get_height()
            add(_series(patch.get_label(), k), "rectangle", [x0, x1], [y0, y1])
    return rows


def plotted_data(fig: Figure) -> pd.DataFrame:
    """Every number ``fig`` draws, one row per point (DATA_COLUMNS): the figure's data file,
    read by the tests instead of matplotlib objects."""
    rows = [r for i, ax in enumerate(fig.axes) for r in _axes_rows(ax, i)]
    return pd.DataFrame(rows, columns=list(DATA_COLUMNS))


def save_figure(
    fig: Figure, *paths: str | os.PathLike[str], dpi: int = 150, data: str | None = None
) -> None:
    """Write ``fig`` to each path (format from the suffix: png, svg, pdf), deterministically;
    ``data``: also the CSV of the plotted numbers (:func:`plotted_data`)."""
    if data is not None:
        Path(data).parent.mkdir(parents=True, exist_ok=True)
        plotted_data(fig).to_csv(data, index=False, float_format="%.10g")
    with style():
        for path in paths:
            path = Path(path)
            fmt = path.suffix.lstrip(".").lower()
            if fmt == "png":
                metadata: dict[str, Any] = {"Software": CREATOR}
            elif fmt == "svg":
                metadata = {"Date": None, "Creator": CREATOR}
            elif fmt == "pdf":
                metadata = {"CreationDate": None, "ModDate": None, "Creator": CREATOR,
                            "Producer": CREATOR}  # fmt: skip
            else:
                raise ValueError(f"{path}: unsupported figure format {fmt!r} (png, svg, pdf)")
            path.parent.mkdir(parents=True, exist_ok=True)
            fig.savefig(path, format=fmt, metadata=metadata, dpi=dpi)
    plt.close(fig)


def read_table(path: str | os.PathLike[str] | None) -> pd.DataFrame | None:
    """A CSV table, or ``None`` for a missing optional input (``None`` or an empty path)."""
    if path is None or str(path) == "":
        return None
    return pd.read_csv(path)


def _label(ax, xlabel: str, ylabel: str, title: str, **legend: Any) -> None:
    """Axis labels, title and the legend (``legend``: its keywords) of one panel."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(**legend)


def _require(df: pd.DataFrame, columns: Sequence[str], what: str) -> None:
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise ValueError(
            f"{what}: missing column(s) {', '.join(missing)} "
            f"(have: {', '.join(map(str, df.columns))})"
        )


def _positive(values: Any) -> np.ndarray:
    v = np.asarray(values, dtype=float)
    return v[np.isfinite(v) & (v > 0)]


def law_label(law: Mapping[str, Any]) -> str:
    """Formula of an inline law: 'c0 - c1 gd + c2 gd^2' for a quadratic, else its model."""
    p = law["parameters"]
    if law["model"] != "quadratic":
        return law["model"]
    num = lambda v: f"{abs(v):g}".replace("e-0", "e-")  # noqa: E731  (4e-5, not 4e-05)
    sign = lambda v: "-" if v < 0 else "+"  # noqa: E731
    c0, c1, c2 = p["c0"], p["c1"], p["c2"]
    return f"{c0:g} {sign(c1)} {num(c1)} gd {sign(c2)} {num(c2)} gd$^2$"


# ---- 1. eta(gd) --------------------------------------------------------------------------
VISCOSITY_COLUMNS = ("shear_rate_1_per_s", "viscosity_pa_s", "viscosity_err_pa_s")


def _errorbar_points(ax, df: pd.DataFrame, label: str, marker: str, color: str, **kw) -> None:
    """Points with error bars, one series per state (and per phi if the table has several)."""
    _require(df, VISCOSITY_COLUMNS, label)
    keys = [k for k in ("state", "phi") if k in df.columns and df[k].nunique() > 1]
    groups = list(df.groupby(keys, sort=True)) if keys else [((), df)]
    markers = [marker, "v", "P", "X", "h", "<", ">"]
    for i, (key, grp) in enumerate(groups):
        key = key if isinstance(key, tuple) else (key,)
        parts = [f"{k} {v:.3g}" if k == "phi" else str(v) for k, v in zip(keys, key, strict=True)]
        name = label if not parts else f"{label}: {', '.join(parts)}"
        grp = grp.sort_values("shear_rate_1_per_s")
        ax.errorbar(
            grp["shear_rate_1_per_s"], grp["viscosity_pa_s"], yerr=grp["viscosity_err_pa_s"],
            fmt=markers[i % len(markers)] + "-", lw=0.6, color=color,
            alpha=1.0 if i == 0 else 0.55, label=name, **kw,
        )  # fmt: skip


def viscosity_figure(
    periodic: pd.DataFrame | None = None,
    cone_plate: pd.DataFrame | None = None,
    crosscheck: pd.DataFrame | None = None,
    models: pd.DataFrame | None = None,
    law: Mapping[str, Any] | None = None,
    reference: pd.DataFrame | None = None,
    *,
    fluid_viscosity_pa_s: float,
    original: Mapping[str, Any],
    reference_label: str = "reference data",
) -> Figure:
    """eta vs gd on log axes (the original study's Figure 7, extended).

    ``periodic``/``cone_plate``: micro tables (``shear_rate_1_per_s``, ``viscosity_pa_s``,
    ``viscosity_err_pa_s``, optional ``state``); ``crosscheck``: the YADE agreement table
    (``shear_rate_1_per_s``, ``eta_r_yade``, ``eta_r_yade_err``, optional
    ``eta_r_lammps_matched``, ``state``), converted with eta = eta_r eta_f; ``models``: the fit
    stage's models.csv (``model``, ``converged``, ``selected``, ``parameters_json``); ``law``:
    the selected law's dict (law.json; gives the fitted range and Wyart-Cates context);
    ``reference``: user data (``shear_rate_1_per_s``/``gd``, ``viscosity_pa_s``/``eta``,
    optional errors and ``source``); ``original``: the original study's law as an inline law
    (config rmm.workflow.comparison_law), drawn dotted.
    """
    from rheology.law import law_from_dict

    rates: list[np.ndarray] = []
    with style():
        fig, ax = plt.subplots(figsize=(5.6, 4.2))
        if periodic is not None and len(periodic):
            _errorbar_points(ax, periodic, "LAMMPS periodic", "o", "C0")
            rates.append(_positive(periodic["shear_rate_1_per_s"]))
        if cone_plate is not None and len(cone_plate):
            _errorbar_points(ax, cone_plate, "LAMMPS cone-plate", "s", "C1", mfc="none")
            rates.append(_positive(cone_plate["shear_rate_1_per_s"]))
        if crosscheck is not None and len(crosscheck):
            _require(crosscheck, ("shear_rate_1_per_s", "eta_r_yade", "eta_r_yade_err"),
                     "crosscheck table")  # fmt: skip
            cc = crosscheck.sort_values(["shear_rate_1_per_s"])
            states = sorted(cc["state"].unique()) if "state" in cc.columns else [None]
            for j, state in enumerate(states):
                grp = cc if state is None else cc[cc["state"] == state]
                tag = "" if state is None else f" ({state})"
                ax.errorbar(
                    grp["shear_rate_1_per_s"], grp["eta_r_yade"] * fluid_viscosity_pa_s,
                    yerr=grp["eta_r_yade_err"] * fluid_viscosity_pa_s, fmt="^D"[j % 2],
                    color="C2", label=f"YADE, matched laws{tag}",
                )  # fmt: skip
                if "eta_r_lammps_matched" in grp.columns:
                    ax.errorbar(
                        grp["shear_rate_1_per_s"],
                        grp["eta_r_lammps_matched"] * fluid_viscosity_pa_s,
                        yerr=grp.get("eta_r_lammps_matched_err", 0.0) * fluid_viscosity_pa_s,
                        fmt="^D"[j % 2], mfc="none", color="C4",
                        label=f"LAMMPS, matched laws{tag}",
                    )  # fmt: skip
            rates.append(_positive(cc["shear_rate_1_per_s"]))
        if reference is not None and len(reference):
            ref = reference.rename(
                columns={
                    "gd": "shear_rate_1_per_s",
                    "eta": "viscosity_pa_s",
                    "eta_err": "viscosity_err_pa_s",
                }  # fmt: skip
            )
            _require(ref, ("shear_rate_1_per_s", "viscosity_pa_s"), reference_label)
            yerr = ref["viscosity_err_pa_s"] if "viscosity_err_pa_s" in ref.columns else None
            label = reference_label
            if "source" in ref.columns and ref["source"].nunique() == 1:
                label = f"{reference_label}: {ref['source'].iloc[0]}"
            ax.errorbar(ref["shear_rate_1_per_s"], ref["viscosity_pa_s"], yerr=yerr, fmt="x",
                        color="k", label=label)  # fmt: skip
            rates.append(_positive(ref["shear_rate_1_per_s"]))

        allrates = np.concatenate(rates) if rates else np.array([1.0, 1000.0])
        lo, hi = allrates.min() / 2.0, allrates.max() * 2.0
        gd = np.geomspace(lo, hi, 200)
        context = {}
        if law is not None:
            keys = ("phi", "fluid_viscosity_pa_s", "branch_switch_rate_1_per_s")
            context = {k: law[k] for k in keys if k in law}
        if models is not None and len(models):
            import json

            _require(models, ("model", "converged", "parameters_json"), "fit models table")
            for k, (_, m) in enumerate(models.sort_values("model").iterrows()):
                if not bool(m["converged"]):
                    continue
                selected = bool(m.get("selected", False))
                try:
                    f = law_from_dict(
                        {"model": m["model"], "parameters": json.loads(m["parameters_json"]),
                         **context}, extrapolation="extrapolate",
                    )  # fmt: skip
                    with np.errstate(all="ignore"):
                        import warnings

                        with warnings.catch_warnings():
                            warnings.simplefilter("ignore")
                            eta = np.asarray(f(gd), dtype=float)
                except (ValueError, KeyError):
                    continue
                ax.plot(
                    gd, np.where(eta > 0, eta, np.nan),
                    ls="-" if selected else "--", lw=1.8 if selected else 0.9,
                    color="k" if selected else f"C{(k + 3) % 7}",
                    label=f"fit: {m['model']}" + (" (selected)" if selected else ""),
                )  # fmt: skip
        if law is not None and law.get("shear_rate_range_1_per_s"):
            r0, r1 = law["shear_rate_range_1_per_s"]
            ax.axvspan(r0, r1, color="0.92", zorder=0, lw=0, label="fitted range")
        q = np.asarray(law_from_dict(dict(original), extrapolation="extrapolate")(gd), float)
        ax.plot(gd, np.where(q > 0, q, np.nan), ":", color="0.3", lw=1.5,
                label=f"original study: {law_label(original)}")  # fmt: skip
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(lo, hi)
        _label(ax, r"shear rate $\dot\gamma$ (1/s)", r"viscosity $\eta$ (Pa s)",
               "Viscosity of the suspension vs shear rate", loc="best", ncol=1,
               framealpha=0.85)  # fmt: skip
        fig.tight_layout()
    return fig


# ---- 2. particle configuration --------------------------------------------------------------
PARTICLE_COLUMNS = ("id", "type", "radius", "x", "y", "z")


def contact_force_per_particle(
    particles: pd.DataFrame, pairs: pd.DataFrame, *, contact_tolerance: float = 0.0
) -> np.ndarray:
    """Sum over each particle's contacts of the pair force magnitude (same order as ``particles``).

    ``pairs`` has the columns ``id1, id2, dist, force`` (``dump local`` of ``property/local
    patom1 patom2`` and ``pair/local dist force``); a pair is a contact when
    dist <= r_1 + r_2 + contact_tolerance.
    """
    _require(particles, ("id", "radius"), "particles")
    _require(pairs, ("id1", "id2", "dist", "force"), "pairs")
    index = pd.Series(np.arange(len(particles)), index=particles["id"].to_numpy())
    radius = particles["radius"].to_numpy(float)
    i1 = index.reindex(pairs["id1"].to_numpy()).to_numpy()
    i2 = index.reindex(pairs["id2"].to_numpy()).to_numpy()
    ok = ~(np.isnan(i1) | np.isnan(i2))
    i1, i2 = i1[ok].astype(int), i2[ok].astype(int)
    dist = pairs["dist"].to_numpy(float)[ok]
    force = np.abs(pairs["force"].to_numpy(float)[ok])
    contact = dist <= radius[i1] + radius[i2] + contact_tolerance
    total = np.zeros(len(particles))
    np.add.at(total, i1[contact], force[contact])
    np.add.at(total, i2[contact], force[contact])
    return total


def particles_figure(
    frames: Sequence[tuple[str, pd.DataFrame, np.ndarray]],
    *,
    slab_half_width: float = 1.5,
    force_label: str = "sum of contact forces on the particle (reduced units, F$_0$)",
    suptitle: str | None = None,
) -> Figure:
    """Particle configurations (a slab |z - z_mid| < w, in the x-y shear plane) coloured by force.

    ``frames``: (title, particles with ``x, y, z, radius``, per-particle force) per panel; all
    panels share one logarithmic colour scale; particles without a contact are light grey;
    circles are drawn at their radius where they cut the mid-plane, so positions and sizes are
    to scale.
    """
    from matplotlib.collections import PatchCollection
    from matplotlib.colors import LogNorm
    from matplotlib.patches import Circle

    forces = np.concatenate([np.asarray(f, float) for _, _, f in frames]) if frames else []
    pos = _positive(forces)
    vmin, vmax = (pos.min(), pos.max()) if pos.size else (1e-3, 1.0)
    if vmax <= vmin:
        vmax = vmin * 10.0
    norm = LogNorm(vmin=max(vmin, vmax * 1e-4), vmax=vmax)
    cmap = plt.get_cmap("viridis").with_extremes(bad="0.85")
    with style():
        fig, axes = plt.subplots(1, len(frames), figsize=(3.4 * len(frames) + 0.8, 3.6),
                                 squeeze=False, constrained_layout=True)  # fmt: skip
        collection = None
        for ax, (title, parts, force) in zip(axes[0], frames, strict=True):
            _require(parts, ("x", "y", "z", "radius"), title)
            z = parts["z"].to_numpy(float)
            zmid = 0.5 * (z.min() + z.max())
            dz = z - zmid
            keep = np.abs(dz) < np.minimum(slab_half_width, parts["radius"].to_numpy(float))
            sub = parts[keep]
            r_cut = np.sqrt(np.maximum(sub["radius"].to_numpy(float) ** 2 - dz[keep] ** 2, 0))
            f = np.asarray(force, float)[keep]
            f = np.where(f > 0, np.maximum(f, norm.vmin), np.nan)  # no contact: grey
            circles = [Circle((x, y), r) for x, y, r in zip(sub["x"], sub["y"], r_cut, strict=True)]
            collection = PatchCollection(circles, cmap=cmap, norm=norm, edgecolor="0.2",
                                         linewidth=0.3)  # fmt: skip
            collection.set_array(f)
            ax.add_collection(collection)
            ax.set_xlim(parts["x"].min() - 1.5, parts["x"].max() + 1.5)
            ax.set_ylim(parts["y"].min() - 1.5, parts["y"].max() + 1.5)
            ax.set_aspect("equal")
            ax.grid(False)
            ax.set_xlabel("x / a (flow)")
            ax.set_ylabel("y / a (gradient)")
            ax.set_title(title)
        if collection is not None:
            fig.colorbar(collection, ax=axes[0].tolist(), label=force_label, shrink=0.9)
        if suptitle:
            fig.suptitle(suptitle)
    return fig


# ---- 3. plate response per input power --------------------------------------------------------
RESPONSE_COLUMNS = ("frequency_hz", "response_per_power_m_per_w")


def dissipated_fraction_column(table: pd.DataFrame) -> str:
    """The windowed dissipated-fraction column (``dissipated_fraction_x<X>m``; older tables:
    ``dissipated_fraction``)."""
    cols = [c for c in table.columns if c.startswith("dissipated_fraction")]
    if not cols:
        raise ValueError("rmm table lacks a dissipated_fraction column")
    return cols[0]


def window_label(column: str) -> str:
    """'|x| <= 0.5 m' from a column tagged ``..._x0p5m``; '' if untagged."""
    tag = column.rsplit("_x", 1)[-1] if "_x" in column else ""
    if not tag.endswith("m"):
        return ""
    return "|x| <= " + tag[:-1].replace("p", ".").replace("em", "e-") + " m"


def scale_linear_response(table: pd.DataFrame, ratio: float) -> pd.DataFrame:
    """A linear plate's response table at ``ratio`` times its load: |u_z| x r, P_in x r^2,
    |u_z|/P_in / r, dissipated power x r^2 (the dissipated fraction is unchanged)."""
    out = table.copy()
    for col in out.columns:
        if col in ("uz_top_abs_m", "load_amplitude_n_per_m"):
            out[col] = out[col] * ratio
        elif col == "input_power_w_per_m" or col.startswith("dissipated_power_"):
            out[col] = out[col] * ratio**2
        elif col.startswith("response_per_power_m_per_w"):
            out[col] = out[col] / ratio
    return out


def _band(ax, df: pd.DataFrame, col: str, colour: str) -> None:
    """Shade the ``{col}_lo`` .. ``{col}_hi`` band if the table has it."""
    if f"{col}_lo" in df.columns and f"{col}_hi" in df.columns:
        ax.fill_between(df["frequency_hz"], df[f"{col}_lo"], df[f"{col}_hi"], color=colour,
                        alpha=0.25, lw=0)  # fmt: skip


def plate_response_figure(loads: Mapping[str, Mapping[str, pd.DataFrame]]) -> Figure:
    """|u_z| / P_in vs frequency, the plate's flexural loss factor (if the tables have
    ``flexural_loss_factor``) and the fraction of P_in dissipated in the interfaces inside the
    observation window (the column ``dissipated_fraction_x<X>m``, window in the axis label).

    ``loads``: load label (e.g. "unit load 1 N/m") -> {case label -> rmm response table};
    one column of panels per load (the original study's Figure 9: bonded vs STF vs Newtonian
    film). A case label keeps its colour in every column. ``*_lo``/``*_hi`` columns (law
    uncertainty) are drawn as shaded bands.
    """
    styles = ["-", "--", "-.", ":", (0, (5, 1, 1, 1)), (0, (1, 1))]
    labels: list[str] = []
    for cases in loads.values():
        labels += [c for c in cases if c not in labels]
    tables = [df for cases in loads.values() for df in cases.values()]
    with_loss = any("flexural_loss_factor" in df.columns for df in tables)
    rows = 3 if with_loss else 2
    window = ""
    with style():
        ncol = max(len(loads), 1)
        fig, axes = plt.subplots(rows, ncol, figsize=(3.6 * ncol + 0.6, 2.9 * rows),
                                 sharex=True, sharey="row", squeeze=False)  # fmt: skip
        for j, (load, cases) in enumerate(loads.items()):
            a1, a_frac = axes[0, j], axes[rows - 1, j]
            for label, df in cases.items():
                _require(df, RESPONSE_COLUMNS, f"rmm table {label}")
                df = df.sort_values("frequency_hz")
                k = labels.index(label)
                ls, colour = styles[k % len(styles)], f"C{k % 7}"
                a1.plot(df["frequency_hz"], df["response_per_power_m_per_w"], ls=ls,
                        color=colour, label=label)  # fmt: skip
                _band(a1, df, "response_per_power_m_per_w", colour)
                if with_loss and "flexural_loss_factor" in df.columns:
                    eta = df["flexural_loss_factor"].to_numpy(float)
                    axes[1, j].plot(df["frequency_hz"], np.where(eta > 0, eta, np.nan), ls=ls,
                                    color=colour, label=label)  # fmt: skip
                    _band(axes[1, j], df, "flexural_loss_factor", colour)
                col = dissipated_fraction_column(df)
                window = window or window_label(col)
                frac = df[col].to_numpy(float)
                a_frac.plot(df["frequency_hz"], np.where(frac > 0, frac, np.nan), ls=ls,
                            color=colour, label=label)  # fmt: skip
            a1.set_xscale("log")
            a1.set_yscale("log")
            a1.set_title(load)
            for r in range(1, rows):
                axes[r, j].set_yscale("log")
            a_frac.set_xlabel("frequency (Hz)")
            a1.legend(loc="best")
        axes[0, 0].set_ylabel("$|u_z|$ (top, x = 0) / input power\n(m per W/m)")
        if with_loss:
            axes[1, 0].set_ylabel("flexural loss factor\n(plate property)")
        where = f" within {window}" if window else ""
        axes[rows - 1, 0].set_ylabel(f"fraction of input power\ndissipated{where}")
        fig.tight_layout()
    return fig


DESIGN_COLUMNS = ("layer_material", "film_thickness_m", "fluid", "frequency_hz",
                  "c_eq_pa_s_per_m", "loss_factor", "blast_absorbed_fraction")  # fmt: skip


SWEEP_COLUMNS = ("layer_material", "frequency_hz", "c_pa_s_per_m", "loss_factor",
                 "c_impedance_estimate_pa_s_per_m", "is_optimum")  # fmt: skip


def design_map_figure(table: pd.DataFrame, sweep: pd.DataFrame) -> Figure:
    """Design map: (left) flexural loss factor vs film C for each layer material - the
    viscous-C sweep as lines, the map's STF (filled) and Newtonian (open) films as markers,
    the sweep's optimum (triangle) and the impedance estimate (dashed vertical); (right) the
    blast's absorbed fraction (window in the axis label) vs film thickness per material and
    fluid, with the law-uncertainty band of the STF rows as vertical bars if present."""
    _require(table, DESIGN_COLUMNS, "design map table")
    _require(sweep, SWEEP_COLUMNS, "design map sweep")
    mats = list(dict.fromkeys(table["layer_material"]))
    freqs = sorted(set(table["frequency_hz"]))
    f_show = freqs[len(freqs) // 2]
    with style():
        fig, (ax_c, ax_b) = plt.subplots(1, 2, figsize=(10.0, 4.4))
        for k, mat in enumerate(mats):
            colour = f"C{k % 7}"
            sw = sweep[(sweep["layer_material"] == mat) & (sweep["frequency_hz"] == f_show)]
            sw = sw.sort_values("c_pa_s_per_m")
            ax_c.plot(sw["c_pa_s_per_m"], sw["loss_factor"], color=colour,
                      label=f"{mat}: viscous film")  # fmt: skip
            best = sw[sw["is_optimum"].astype(str).str.lower() == "true"]
            ax_c.plot(best["c_pa_s_per_m"], best["loss_factor"], "^", color=colour, ms=8)
            ax_c.axvline(float(sw["c_impedance_estimate_pa_s_per_m"].iloc[0]), color=colour,
                         ls="--", lw=0.9)  # fmt: skip
            tm = table[(table["layer_material"] == mat) & (table["frequency_hz"] == f_show)]
            for fluid, marker, face in (("stf", "o", colour), ("newtonian", "s", "none")):
                tf = tm[tm["fluid"] == fluid]
                ax_c.plot(tf["c_eq_pa_s_per_m"], tf["loss_factor"], marker, ls="none",
                          mec=colour, mfc=face, label=f"{mat}: {fluid} films")  # fmt: skip
            bl = table[table["layer_material"] == mat].drop_duplicates(
                ["film_thickness_m", "fluid"]
            )
            for fluid, ls, marker in (("stf", "-", "o"), ("newtonian", ":", "s")):
                tf = bl[bl["fluid"] == fluid].sort_values("film_thickness_m")
                y = tf["blast_absorbed_fraction"].to_numpy(float)
                ax_b.plot(tf["film_thickness_m"], y, ls=ls, marker=marker, color=colour,
                          mfc=colour if fluid == "stf" else "none",
                          label=f"{mat}: {fluid}")  # fmt: skip
                if "blast_absorbed_fraction_lo" in tf.columns and fluid == "stf":
                    lo = tf["blast_absorbed_fraction_lo"].to_numpy(float)
                    hi = tf["blast_absorbed_fraction_hi"].to_numpy(float)
                    ok = np.isfinite(lo) & np.isfinite(hi)  # the nominal need not lie inside
                    ax_b.vlines(tf["film_thickness_m"].to_numpy(float)[ok], lo[ok], hi[ok],
                                color=colour, lw=3, alpha=0.5)  # fmt: skip
        ax_c.set_xscale("log")
        ax_c.set_yscale("log")
        _label(ax_c, "film |C| = |traction / slip velocity| (Pa s/m)",
               "flexural loss factor (plate property)",
               f"Loss factor at {f_show:g} Hz; dashed: C_opt estimate", loc="lower center",
               fontsize="x-small", ncol=2)  # fmt: skip
        x = float(table["blast_window_half_width_m"].iloc[0])
        t = float(table["blast_window_s"].iloc[0])
        ax_b.set_xscale("log")
        ax_b.set_yscale("log")
        _label(ax_b, "film thickness (m)",
               f"blast energy absorbed\nwithin |x| <= {x:g} m, t <= {t * 1e3:g} ms",
               "Blast absorbed fraction", loc="best", fontsize="x-small")  # fmt: skip
        fig.tight_layout()
    return fig


# ---- 4. blast --------------------------------------------------------------------------------
def _share(frac: float) -> str:
    if not np.isfinite(frac):
        return "n/a"
    if frac == 0:
        return "0"
    return f"{frac:.2g}" if frac >= 0.01 else f"{frac:.1e}"


def blast_figure(
    cases: Mapping[str, tuple[pd.DataFrame, Mapping[str, Any]]],
    *,
    time_col: str = "time_s",
    displacement_col: str = "uz_top_m",
    pressure_col: str = "pressure_pa",
    absorbed_col: str = "absorbed_energy_j_per_m",
    input_col: str = "input_energy_j_per_m",
) -> Figure:
    """Blast response and energy absorbed over time, in two panels.

    ``cases``: label -> (rmm blast table with ``time_s``, ``uz_top_m`` and the cumulative
    energies ``input_energy_j_per_m``, ``absorbed_energy_j_per_m`` (J/m; optional
    ``pressure_pa``); the case's rmm blast summary dict, may be empty).
    Top: u_z on the top face at x = 0 (mm) per case, the pulse p(t) of the first table with
    one on a right-hand axis (MPa, grey). Bottom (log axis): cumulative energy absorbed by the
    interfaces (solid) and work done by the pulse (dotted) per case; non-positive values are
    not drawn (a bonded plate absorbs 0). Each absorbed label gives its share of the input at
    the end of the record (the summary's ``absorbed_fraction`` if present, else the last row).
    """
    with style():
        fig, (ax_u, ax_e) = plt.subplots(2, 1, figsize=(5.6, 5.8), sharex=True)
        ax_p = None
        finals: list[float] = []
        top = 0.0
        for k, (label, (df, summary)) in enumerate(cases.items()):
            cols = (time_col, displacement_col, input_col, absorbed_col)
            _require(df, cols, f"blast table {label}")
            colour = f"C{k % 7}"
            t_ms = df[time_col].to_numpy(float) * 1e3
            if ax_p is None and pressure_col in df.columns:
                ax_p = ax_u.twinx()
                ax_p.plot(t_ms, df[pressure_col].to_numpy(float) / 1e6, color="0.55", lw=0.8,
                          label="pulse p(t) (right axis)")  # fmt: skip
                ax_p.set_ylabel("pressure (MPa)", color="0.4")
                ax_p.grid(False)
            ax_u.plot(t_ms, df[displacement_col].to_numpy(float) * 1e3, color=colour, label=label)
            absorbed = df[absorbed_col].to_numpy(float)
            work = df[input_col].to_numpy(float)
            keys = [k for k in (summary or {}) if k.startswith("absorbed_fraction")]
            frac = summary[keys[0]] if keys else None
            if frac is None:
                frac = absorbed[-1] / work[-1] if work[-1] > 0 else np.nan
            ax_e.plot(t_ms, np.where(absorbed > 0, absorbed, np.nan), color=colour,
                      label=f"absorbed: {label} ({_share(float(frac))} of input)")  # fmt: skip
            ax_e.plot(t_ms, np.where(work > 0, work, np.nan), ":", color=colour,
                      label=f"input: {label}")  # fmt: skip
            if absorbed[-1] > 0:
                finals.append(float(absorbed[-1]))
            top = max(top, float(np.nanmax(np.r_[absorbed, work, 0.0])))
        ax_u.set_ylabel("$u_z$ top face, x = 0 (mm)")
        ax_u.set_title("Blast response of the plate")
        handles, labels = ax_u.get_legend_handles_labels()
        if ax_p is not None:
            h, lab = ax_p.get_legend_handles_labels()
            handles, labels = handles + h, labels + lab
        ax_u.legend(handles, labels, loc="best")
        ax_e.set_yscale("log")
        if top > 0:
            lo = 1e-4 * min(finals) if finals else 1e-6 * top  # room for the legend below
            ax_e.set_ylim(min(lo, 0.5 * top), 3.0 * top)
        _label(ax_e, "time (ms)", "cumulative energy (J/m)",
               "Energy absorbed by the interfaces (solid) and input work (dotted)",
               loc="lower right")  # fmt: skip
        fig.tight_layout()
    return fig


# ---- 5. time series with averaging window ------------------------------------------------------
def timeseries_figure(
    panels: Sequence[tuple[str, str, Sequence[tuple[str, pd.DataFrame, tuple[float, float]]]]],
    *,
    x_col: str = "strain",
    x_label: str = "strain",
    logy: bool = False,
) -> Figure:
    """Time series with the averaging window shaded, one panel per quantity.

    ``panels``: (y column, y label, [(run label, series table, (start, end) of the averaging
    window in ``x_col`` units[, (mean, standard error) as reported by the run]), ...]) per panel.
    The dashed line is the reported mean (with its error band) or, without it, the mean of the
    samples inside the window. With ``logy`` the y axes are logarithmic
    (runs over decades of shear rate) and non-positive samples are not drawn.
    """
    with style():
        fig, axes = plt.subplots(len(panels), 1, figsize=(5.6, 2.6 * len(panels)), squeeze=False)
        for ax, (ycol, ylabel, runs) in zip(axes[:, 0], panels, strict=True):
            shaded: set[tuple[float, float]] = set()
            for k, run in enumerate(runs):
                label, df, (w0, w1) = run[:3]
                _require(df, (x_col, ycol), f"series {label}")
                y = df[ycol].to_numpy(float)
                if logy:
                    y = np.where(y > 0, y, np.nan)
                ax.plot(df[x_col], y, color=f"C{k % 7}", lw=0.8, label=label)
                if len(run) > 3 and run[3] is not None:
                    mean, err = run[3]
                    ax.hlines(mean, w0, w1, colors=f"C{k % 7}", linestyles="--", lw=1.0)
                    if err and np.isfinite(err):
                        ax.fill_between([w0, w1], mean - err, mean + err, color=f"C{k % 7}",
                                        alpha=0.25, lw=0)  # fmt: skip
                else:
                    inside = (df[x_col] >= w0) & (df[x_col] <= w1)
                    if inside.any():
                        mean = float(df.loc[inside, ycol].mean())
                        ax.hlines(mean, w0, w1, colors=f"C{k % 7}", linestyles="--", lw=1.0)
                if (w0, w1) not in shaded:  # one grey band per distinct window
                    ax.axvspan(w0, w1, color="0.5", alpha=0.12, lw=0)
                    shaded.add((w0, w1))
            if logy:
                ax.set_yscale("log")
            ax.set_ylabel(ylabel)
            ax.set_xlabel(x_label)
            ax.legend(loc="best", ncol=2)
        axes[0, 0].set_title("Time series; shaded: averaging window, dashed: the mean over it")
        fig.tight_layout()
    return fig


# ---- 6. dispersion (RMM validation) -----------------------------------------------------------
def dispersion_figure(
    table: pd.DataFrame,
    *,
    frequency_col: str = "frequency_hz",
    wavenumber_col: str = "wavenumber_rad_per_m",
    exact_source: str = "rayleigh_lamb",
) -> Figure:
    """Dispersion: roots of the RMM determinant vs the Rayleigh-Lamb roots of the whole plate.

    ``table``: one row per root with ``case`` (bonded, slip, ...), ``source`` (``rayleigh_lamb``
    or the determinant scan), ``family`` (symmetric/antisymmetric for Rayleigh-Lamb),
    frequency and wavenumber. Rayleigh-Lamb roots: large open markers; determinant roots: dots
    per case (the bonded stack must sit on the Rayleigh-Lamb roots of one plate of the same
    total thickness).
    """
    _require(table, (frequency_col, wavenumber_col, "source"), "dispersion table")
    with style():
        fig, ax = plt.subplots(figsize=(5.2, 4.2))
        exact = table[table["source"] == exact_source]
        fam_col = "family" if "family" in exact.columns else None
        groups = list(exact.groupby(fam_col, sort=True)) if fam_col else [("", exact)]
        for (fam, grp), marker in zip(groups, ["o", "s", "D", "^"], strict=False):
            ax.plot(grp[frequency_col] / 1e3, grp[wavenumber_col], marker, mfc="none", ms=7,
                    color="0.35", ls="none",
                    label=f"Rayleigh-Lamb {fam}".strip())  # fmt: skip
        scan = table[table["source"] != exact_source]
        keys = ["case", "source"] if "case" in scan.columns else ["source"]
        for k, (key, grp) in enumerate(scan.groupby(keys, sort=True)):
            key = key if isinstance(key, tuple) else (key,)
            label = ", ".join(str(v).replace("_", " ") for v in key)
            ax.plot(grp[frequency_col] / 1e3, grp[wavenumber_col], ".", ms=5,
                    color=f"C{k % 7}", ls="none", label=label)  # fmt: skip
        ax.set_yscale("log")
        _label(ax, "frequency (kHz)", "wavenumber k (rad/m)",
               "RMM validation: free waves of the plate", loc="best")  # fmt: skip
        fig.tight_layout()
    return fig
