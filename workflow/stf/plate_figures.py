"""Figures of the plate model: response per input power, design map, blast, dispersion.

One pure function per figure (DataFrames in, Figure out), drawn in the shared style of
:mod:`stf.plotting` and written with its :func:`~stf.plotting.save_figure`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from stf.plotting import label_panel, plt, require_columns, style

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
    """Shade the ``{col}_p05`` .. ``{col}_p95`` band if the table has it."""
    if f"{col}_p05" in df.columns and f"{col}_p95" in df.columns:
        ax.fill_between(df["frequency_hz"], df[f"{col}_p05"], df[f"{col}_p95"], color=colour,
                        alpha=0.25, lw=0)  # fmt: skip


def plate_response_figure(loads: Mapping[str, Mapping[str, pd.DataFrame]]) -> Figure:
    """|u_z| / P_in vs frequency, the plate's flexural loss factor (if the tables have
    ``flexural_loss_factor``) and the fraction of P_in dissipated in the interfaces inside the
    observation window (the column ``dissipated_fraction_x<X>m``, window in the axis label).

    ``loads``: load label (e.g. "unit load 1 N/m") -> {case label -> rmm response table};
    one column of panels per load (the original study's Figure 9: bonded vs STF vs Newtonian
    film). A case label keeps its colour in every column. ``*_p05``/``*_p95`` columns (law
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
                require_columns(df, RESPONSE_COLUMNS, f"rmm table {label}")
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
                  "added_mass_kg_m2", "loss_factor", "blast_peak_deflection_top_m")  # fmt: skip
#: the map's series: (fluid, film law) -> label, marker, face filled, line style (the STF on
#: its oscillatory law: open circles, dash-dot)
DESIGN_SERIES = {("stf", "steady"): ("stf", "o", True, "-"),
                 ("stf", "oscillatory"): ("stf, oscillatory law", "o", False, "-."),
                 ("newtonian", "steady"): ("newtonian", "s", False, ":"),
                 ("polymer", "steady"): ("polymer", "D", True, "--")}  # fmt: skip


def _series_rows(tab: pd.DataFrame, fluid: str, film_law: str) -> pd.DataFrame:
    """Rows of one map series (a table without ``film_law`` is all steady)."""
    law = tab["film_law"] if "film_law" in tab.columns else pd.Series("steady", index=tab.index)
    return tab[(tab["fluid"] == fluid) & (law == film_law)]


SWEEP_COLUMNS = ("layer_material", "frequency_hz", "c_pa_s_per_m", "loss_factor",
                 "c_impedance_estimate_pa_s_per_m", "is_optimum")  # fmt: skip


def blast_energy_column(table: pd.DataFrame) -> str:
    """The design map's blast-energy column at its latest reported time."""
    cols = [
        c
        for c in table.columns
        if c.startswith("blast_dissipated_energy_") and c.endswith("ms_j_per_m")
    ]
    if not cols:
        raise ValueError("design map table: no blast_dissipated_energy_*_j_per_m column")
    return max(cols, key=lambda c: float(c.split("_t")[-1].split("ms")[0].replace("p", ".")))


def _best(tm: pd.DataFrame, col: str, largest: bool) -> pd.Series:
    """The row of ``tm`` with the best ``col`` (largest or smallest)."""
    y = tm[col].to_numpy(float)
    return tm.iloc[int(np.nanargmax(y) if largest else np.nanargmin(y))]


def design_map_figure(table: pd.DataFrame, sweep: pd.DataFrame) -> Figure:
    """Design map against the films' added mass (kg/m^2, not divided by it): (a) flexural
    loss factor at the middle map frequency, (b) blast energy dissipated by the films at
    the latest reported time, (c) peak top-face deflection; one colour per layer material,
    one marker and line per fluid (STF filled circles, Newtonian open squares, polymer
    diamonds; the STF film on its oscillatory law, film_law = oscillatory, open circles and
    dash-dot, absent from the blast panels), 5-95 % bars of the STF rows where the table has
    ``*_p05``/``*_p95``, and a star on the best row of each panel, named in its title;
    (d) loss factor vs film C: the viscous-C sweep as lines, the map's films as markers, the
    optimum (triangle) and the impedance estimate (dashed vertical)."""
    require_columns(table, DESIGN_COLUMNS, "design map table")
    require_columns(sweep, SWEEP_COLUMNS, "design map sweep")
    energy = blast_energy_column(table)
    mats = list(dict.fromkeys(table["layer_material"]))
    freqs = sorted(set(table["frequency_hz"]))
    f_show = freqs[len(freqs) // 2]
    at_f = table[table["frequency_hz"] == f_show]
    keys = ["layer_material", "film_thickness_m", "fluid"]
    once = table.drop_duplicates(keys + (["film_law"] if "film_law" in table.columns else []))
    panels = (
        (at_f, "loss_factor", True, f"flexural loss factor at {f_show:g} Hz"),
        (once, energy, True, "blast energy dissipated\nby the films (J/m)"),
        (once, "blast_peak_deflection_top_m", False, "blast peak deflection\n(top face, m)"),
    )
    with style():
        fig, axes = plt.subplots(2, 2, figsize=(10.5, 8.0))
        ax_list = [axes[0, 0], axes[0, 1], axes[1, 0]]
        for ax, (tab, col, largest, ylabel) in zip(ax_list, panels, strict=True):
            for k, mat in enumerate(mats):
                colour = f"C{k % 7}"
                for (fluid, law), (name, marker, filled, ls) in DESIGN_SERIES.items():
                    tf = _series_rows(tab[tab["layer_material"] == mat], fluid, law)
                    tf = tf.sort_values("added_mass_kg_m2")
                    if tf.empty or not np.isfinite(tf[col].to_numpy(float)).any():
                        continue
                    x = tf["added_mass_kg_m2"].to_numpy(float)
                    ax.plot(x, tf[col].to_numpy(float), ls=ls, marker=marker, color=colour,
                            mfc=colour if filled else "none", label=f"{mat}: {name}")  # fmt: skip
                    if f"{col}_p05" in tf.columns:
                        lo = tf[f"{col}_p05"].to_numpy(float)
                        hi = tf[f"{col}_p95"].to_numpy(float)
                        ok = np.isfinite(lo) & np.isfinite(hi)
                        ax.vlines(x[ok], lo[ok], hi[ok], color=colour, lw=3, alpha=0.4)
            best = _best(tab, col, largest)
            ax.plot([best["added_mass_kg_m2"]], [best[col]], "*", color="k", ms=14, mfc="none")
            h_um, mass = best["film_thickness_m"] * 1e6, best["added_mass_kg_m2"]
            law = ", oscillatory law" if best.get("film_law") == "oscillatory" else ""
            title = (
                f"best: {best['layer_material']} {best['fluid']}{law} {h_um:.3g} um "
                f"({mass:.3g} kg/m^2)"
            )
            ax.set_xscale("log")
            ax.set_yscale("log")
            label_panel(ax, "added mass of the films (kg/m^2)", ylabel, title,
                        loc="best", fontsize="x-small", ncol=2)  # fmt: skip
        ax_c = axes[1, 1]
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
            if "c_eq_pa_s_per_m" in at_f.columns:
                tm = at_f[at_f["layer_material"] == mat]
                for (fluid, law), (name, marker, filled, _) in DESIGN_SERIES.items():
                    tf = _series_rows(tm, fluid, law)
                    if tf.empty:
                        continue
                    ax_c.plot(tf["c_eq_pa_s_per_m"], tf["loss_factor"], marker, ls="none",
                              mec=colour, mfc=colour if filled else "none",
                              label=f"{mat}: {name} films")  # fmt: skip
        ax_c.set_xscale("log")
        ax_c.set_yscale("log")
        label_panel(ax_c, "film |C| = |traction / slip velocity| (Pa s/m)",
                    "flexural loss factor",
                    f"Loss factor vs C at {f_show:g} Hz; dashed: C_opt estimate",
                    loc="lower center", fontsize="x-small", ncol=2)  # fmt: skip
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
    whole_col: str = "film_energy_j_per_m",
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
    Where the table has ``film_energy_j_per_m`` (the films' energy over the whole plate,
    rmm.plate_energy) it is drawn thick (dash-dot) with markers at the summary's
    ``report_times_s``, labelled with its share of the input at the last of them; the windowed
    ``absorbed`` curve then is the named extra.
    """
    with style():
        fig, (ax_u, ax_e) = plt.subplots(2, 1, figsize=(5.6, 5.8), sharex=True)
        ax_p = None
        finals: list[float] = []
        top = 0.0
        for k, (label, (df, summary)) in enumerate(cases.items()):
            cols = (time_col, displacement_col, input_col, absorbed_col)
            require_columns(df, cols, f"blast table {label}")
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
            if whole_col in df.columns:
                _whole_plate_curve(
                    ax_e, t_ms, df[whole_col].to_numpy(float), summary, label, colour
                )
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
        label_panel(ax_e, "time (ms)", "cumulative energy (J/m)",
               "Energy absorbed by the interfaces (solid) and input work (dotted)",
               loc="lower right")  # fmt: skip
        fig.tight_layout()
    return fig


def _whole_plate_curve(ax, t_ms, energy, summary, label: str, colour: str) -> None:
    """The whole-plate film energy over time with its values at the report times."""
    times = np.asarray((summary or {}).get("report_times_s", []), dtype=float)
    values = np.asarray((summary or {}).get("film_energy_j_per_m", []), dtype=float)
    fracs = [f for f in (summary or {}).get("film_energy_fraction", []) if f is not None]
    share = (
        f" ({_share(float(fracs[-1]))} of input at {times[len(fracs) - 1] * 1e3:g} ms)"
        if fracs
        else ""
    )
    ax.plot(t_ms, np.where(energy > 0, energy, np.nan), "-.", lw=2.0, color=colour,
            label=f"films, whole plate: {label}{share}")  # fmt: skip
    ok = np.isfinite(values) & (values > 0) if values.size == times.size else np.zeros(0, bool)
    if np.any(ok):
        ax.plot(times[ok] * 1e3, values[ok], "o", color=colour, ms=4, ls="none",
                label=f"report times: {label}")  # fmt: skip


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
    require_columns(table, (frequency_col, wavenumber_col, "source"), "dispersion table")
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
        label_panel(ax, "frequency (kHz)", "wavenumber k (rad/m)",
               "RMM validation: free waves of the plate", loc="best")  # fmt: skip
        fig.tight_layout()
    return fig
