"""The manual's result tables, generated from the published tables in ``docs/results/``.

A page of ``docs/`` (or the README beside it) holds a block

    <!-- generated:NAME key=value ... (python -m stf.docs_numbers; do not edit) -->
    ...
    <!-- generated:end -->

whose lines ``GENERATORS[NAME](results folder, key=value ...)`` writes from the published
tables. ``python -m stf.docs_numbers docs --write`` rewrites every block of every page;
``--check`` exits 1 if a block is not what the tables give (``make docs`` and a test run it).
Numbers of runs whose tables are not published carry a provenance note instead (docs/index.md).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from rheology.models import frictionless_parameters, relative_viscosity
from stf.run.initial_rate import estimate_rate
from stf.study_summary import crosscheck_lines, law_line, plate_law_line, pm, short

BLOCK = re.compile(
    r"(?P<start><!-- generated:(?P<name>[a-z0-9-]+)(?P<args>(?: [a-z_]+=\S+)*) "
    r"\(python -m stf\.docs_numbers; do not edit\) -->\n)"
    r"(?P<body>.*?)(?P<end><!-- generated:end -->)",
    re.DOTALL,
)


def _row(cells: Sequence[object]) -> str:
    return "| " + " | ".join(str(c) for c in cells) + " |"


def _table(head: Sequence[str], rows: list[Sequence[object]]) -> list[str]:
    return [_row(head), "|" + "---|" * len(head), *map(_row, rows)]


def _yes(flag: object) -> str:
    return "yes" if str(flag).strip().lower() in ("true", "1") else "no"


def _g(x: float) -> str:
    return f"{x:g}"


# ---- periodic cell ---------------------------------------------------------------------------
def _runs(results: Path, phi: str, seed: str, control: str) -> pd.DataFrame:
    runs = pd.read_csv(results / "study" / "periodic_viscosity_runs.csv")
    keep = np.isclose(runs["phi"], float(phi)) & (runs["seed"] == int(seed))
    rows = runs[keep & (runs["control"] == control)]
    if rows.empty:
        raise ValueError(f"no {control}-controlled runs at phi = {phi}, seed {seed}")
    key = "shear_rate_1_per_s" if control == "rate" else "imposed_shear_stress_pa"
    return rows.sort_values(["state", key])


def periodic_runs(results: Path, phi: str, seed: str, control: str = "rate") -> list[str]:
    """One row per run of the study on one packing: eta_r, eta, contacts, overlap."""
    rows = _runs(results, phi, seed, control)
    if control == "rate":
        head = ["state", "gd (1/s)", "gd*", "eta_r", "eta (Pa s)"]
        lead = [
            [r.state, _g(r.shear_rate_1_per_s), f"{r.reduced_shear_rate:.3g}"]
            for r in rows.itertuples()
        ]
    else:
        head = ["state", "imposed tau (Pa)", "measured tau (Pa)", "measured gd (1/s)", "eta_r"]
        lead = [
            [
                r.state,
                _g(r.imposed_shear_stress_pa),
                pm(r.shear_stress_pa, r.shear_stress_err_pa),
                pm(r.shear_rate_1_per_s, r.shear_rate_err_1_per_s),
            ]
            for r in rows.itertuples()
        ]
    head += ["Z", "f", "max overlap", "stationary"]
    body = []
    for cells, r in zip(lead, rows.itertuples(), strict=True):
        cells.append(pm(r.relative_viscosity, r.relative_viscosity_err))
        if control == "rate":
            cells.append(f"{r.viscosity_pa_s:#.3g}")
        cells += [
            f"{r.contact_number:.2f}",
            f"{r.frictional_fraction:.2f}",
            f"{r.max_overlap:.3f} a",
            _yes(r.stationary),
        ]
        body.append(cells)
    return _table(head, body)


def _campaign_rows(results: Path, folder: str, table: str, phi: str, state: str) -> pd.DataFrame:
    """Rows of one phi and state of a published campaign's table (``folder``/``table``)."""
    frame = pd.read_csv(results / folder / table)
    rows = frame[np.isclose(frame["phi"], float(phi)) & (frame["state"] == state)]
    if rows.empty:
        raise ValueError(f"no rows of state {state} at phi = {phi} in {folder}/{table}")
    return rows


def onset_stress(results: Path, folder: str, phi: str, state: str) -> list[str]:
    """Seed-averaged stress-controlled rows of a published sweep (``folder``/flow_curve_stress.csv)
    at one phi and state: the rate, eta_r, contacts, and the rate's fluctuations."""
    rows = _campaign_rows(results, folder, "flow_curve_stress.csv", phi, state)
    head = ["imposed tau (Pa)", "measured tau (Pa)", "gd (1/s)", "eta_r", "Z", "f", "std/mean gd",
            "time below / above mean", "seeds", "stress held", "stationary"]  # fmt: skip
    body = [
        [
            _g(r.imposed_shear_stress_pa),
            pm(r.shear_stress_pa, r.shear_stress_err_pa),
            pm(r.shear_rate_1_per_s, r.shear_rate_err_1_per_s),
            pm(r.relative_viscosity, r.relative_viscosity_err),
            f"{r.contact_number:.2f}",
            f"{r.frictional_fraction:.2f}",
            f"{r.shear_rate_rel_std:.3f}",
            f"{r.rate_fraction_below_mean:.2f} / {r.rate_fraction_above_mean:.2f}",
            int(r.n_seeds),
            _yes(r.stress_held),
            _yes(r.stationary),
        ]
        for r in rows.sort_values("imposed_shear_stress_pa").itertuples()
    ]
    return _table(head, body)


def campaign_rates(results: Path, folder: str, phi: str, state: str) -> list[str]:
    """Seed-averaged rate-controlled rows of a published campaign (``folder``/flow_curve_rate.csv)
    at one phi and state: the measured stress, eta_r and contacts."""
    rows = _campaign_rows(results, folder, "flow_curve_rate.csv", phi, state)
    head = ["gd (1/s)", "tau (Pa)", "eta_r", "Z", "f", "seeds", "stationary"]
    body = [
        [
            _g(r.shear_rate_1_per_s),
            pm(r.shear_stress_pa, r.shear_stress_err_pa),
            pm(r.relative_viscosity, r.relative_viscosity_err),
            f"{r.contact_number:.2f}",
            f"{r.frictional_fraction:.2f}",
            int(r.n_seeds),
            _yes(r.stationary),
        ]
        for r in rows.sort_values("shear_rate_1_per_s").itertuples()
    ]
    return _table(head, body)


def controller_stability(results: Path, folder: str, phi: str, state: str) -> list[str]:
    """The loop's stability criterion per interval of a published campaign's rate-controlled
    curve (``folder``/controller_stability.csv)."""
    rows = _campaign_rows(results, folder, "controller_stability.csv", phi, state)
    head = ["gd interval (1/s)", "s = d ln eta / d ln tau", "stress falls", "gamma_r",
            "gamma_c (s - 1)", "loop holds"]  # fmt: skip
    body = [
        [
            f"{_g(r.shear_rate_low_1_per_s)}-{_g(r.shear_rate_high_1_per_s)}",
            pm(r.viscosity_slope_s, r.viscosity_slope_s_err),
            _yes(r.stress_falls),
            pm(r.relaxation_strain, r.relaxation_strain_err),
            f"{r.critical_relaxation_strain:.3g}",
            _yes(r.loop_holds),
        ]
        for r in rows.sort_values("shear_rate_low_1_per_s").itertuples()
    ]
    return _table(head, body)


def periodic_spin(results: Path, phi: str, seed: str, state: str) -> list[str]:
    """The spin ratio and the two shear-stress components of one state's rate runs."""
    rows = _runs(results, phi, seed, "rate")
    rows = rows[rows["state"] == state]
    body = []
    for r in rows.itertuples():
        gap = (r.shear_stress_xy_pa - r.shear_stress_yx_pa) / r.shear_stress_xy_err_pa
        body.append(
            [
                state,
                _g(r.shear_rate_1_per_s),
                pm(r.spin_ratio, r.spin_ratio_err),
                f"{gap:.3f}",
            ]
        )
    return _table(["state", "gd (1/s)", "spin_ratio", "(tau_xy - tau_yx) / err(tau_xy)"], body)


# ---- cone-plate cell -------------------------------------------------------------------------
def _cone_plate(results: Path) -> pd.DataFrame:
    return pd.read_csv(results / "study" / "cone_plate_viscosity.csv")


def cone_plate_rates(results: Path) -> list[str]:
    """The rate-controlled cone-plate rows: window, overlap, eta_r, torque shares, slip, Z."""
    table = _cone_plate(results)
    rows = table[table["control"] == "rate"].sort_values("shear_rate_1_per_s")
    body = []
    for r in rows.itertuples():
        d = r.cone_torque_reduced  # D, the torque the cone puts into the suspension
        body.append(
            [
                _g(r.shear_rate_1_per_s),
                f"{r.strain_start:.2f}-{r.strain_end:.2f}",
                _yes(r.stationary),
                f"{r.max_overlap:.4f} a",
                pm(r.relative_viscosity, r.relative_viscosity_err),
                f"{abs(r.drag_torque_reduced) / d:.2f}",
                f"{r.stress_torque_reduced / d:.2f}",
                f"{r.core_shear_rate_1_per_s / r.shear_rate_1_per_s:.2f}",
                f"{r.plate_slip_fraction:.2f} / {r.cone_slip_fraction:.2f}",
                f"{r.contact_number:.3f}",
            ]
        )
    head = [
        "gd (1/s)", "steady window (strain)", "stationary", "max overlap", "eta_r",
        "abs(T_drag) / D", "T_gap / D", "core rate / gd (k)", "slip plate / cone", "Z",
    ]  # fmt: skip
    return _table(head, body)


def cone_plate_stress(results: Path) -> list[str]:
    """The stress-controlled cone-plate rows against the rate-controlled cell at their stress
    (``estimate_rate``: log-log interpolation of the rate rows' (tau, gd))."""
    table = _cone_plate(results)
    rate = table[table["control"] == "rate"]
    rows = table[table["control"] == "stress"].sort_values("imposed_shear_stress_pa")
    body = []
    for r in rows.itertuples():
        gd = estimate_rate(r.shear_stress_pa, rate)
        eta_r = r.relative_viscosity * r.shear_rate_1_per_s / gd  # same stress, other rate
        off = 100.0 * (r.shear_stress_pa / r.imposed_shear_stress_pa - 1.0)
        body.append(
            [
                f"{_g(r.imposed_shear_stress_pa)} Pa",
                f"{pm(r.shear_stress_pa, r.shear_stress_err_pa)} Pa ({off:+.1f} %)",
                f"{short(r.shear_rate_1_per_s)} 1/s",
                pm(r.relative_viscosity, r.relative_viscosity_err),
                f"{short(gd)} 1/s, {short(eta_r)}",
                f"{short(r.core_shear_rate_1_per_s)} 1/s",
                f"{r.stress_torque_reduced / r.cone_torque_reduced:.2f}",
                _yes(r.stationary),
            ]
        )
    head = [
        "imposed sigma", "measured sigma", "measured gd", "eta_r",
        "rate cell at that sigma: gd, eta_r", "core rate", "T_gap / D", "stationary",
    ]  # fmt: skip
    return _table(head, body)


# ---- cross-check -----------------------------------------------------------------------------
def _crosscheck(results: Path, table: str) -> pd.DataFrame:
    return pd.read_csv(results / table / "crosscheck.csv").sort_values(
        ["phi", "shear_rate_1_per_s"]
    )


def _agree(flag: object, difference: float, sigmas: float) -> str:
    return f"{_yes(flag)} ({100 * difference:.0f} %, {sigmas:.1f} sigma)"


def crosscheck_engines(results: Path, table: str) -> list[str]:
    """Each engine on its own steady window, and the production state on the same packing."""
    body = []
    for _, r in _crosscheck(results, table).iterrows():
        body.append(
            [
                r["state"],
                f"{r['phi']:g}",
                _g(r["shear_rate_1_per_s"]),
                pm(r["eta_r_lammps_matched"], r["eta_r_lammps_matched_err"]),
                pm(r["eta_r_yade"], r["eta_r_yade_err"]),
                pm(r["pair_ratio"], r["pair_ratio_err"]),
                _agree(r["agree"], r["relative_difference"], r["combined_error_sigmas"]),
                f"{pm(r['contact_number_lammps'], r['contact_number_lammps_err'])} / "
                f"{pm(r['contact_number_yade'], r['contact_number_yade_err'])}",
                f"{r['frictional_fraction_lammps']:.2f} / {r['frictional_fraction_yade']:.2f}",
                "-"
                if pd.isna(r["eta_r_lammps_production"])
                else f"{pm(r['eta_r_lammps_production'], r['eta_r_lammps_production_err'])} "
                f"({r['production_state']})",
            ]
        )
    head = [
        "state", "phi", "gd (1/s)", "eta_r LAMMPS", "eta_r YADE", "pair YADE/LAMMPS",
        "agree", "Z LAMMPS / YADE", "frictional fraction L / Y", "production eta_r",
    ]  # fmt: skip
    return _table(head, body)


def crosscheck_windows(results: Path, table: str) -> list[str]:
    """Both engines on the same strain window, and on the bins where both hold a network."""
    body = []
    for _, r in _crosscheck(results, table).iterrows():
        cells = [
            r["state"],
            pm(r["pair_eta_r_lammps_fixed"], r["pair_eta_r_lammps_fixed_err"]),
            pm(r["pair_eta_r_yade_fixed"], r["pair_eta_r_yade_fixed_err"]),
            _agree(
                r["fixed_agree"], r["fixed_relative_difference"], r["fixed_combined_error_sigmas"]
            ),
            _g(r["network_strain"]),
        ]
        if r["network_strain"] > 0:
            cells += [
                pm(r["pair_eta_r_lammps_network"], r["pair_eta_r_lammps_network_err"]),
                pm(r["pair_eta_r_yade_network"], r["pair_eta_r_yade_network_err"]),
                f"{r['contact_number_lammps_network']:.2f} / "
                f"{r['contact_number_yade_network']:.2f}",
                f"{r['frictional_fraction_lammps_network']:.2f} / "
                f"{r['frictional_fraction_yade_network']:.2f}",
                _agree(
                    r["network_agree"],
                    r["network_relative_difference"],
                    r["network_combined_error_sigmas"],
                ),
            ]
        else:
            cells += ["-"] * 5
        body.append(cells)
    head = [
        "state", "pair eta_r LAMMPS, same window", "YADE, same window", "agree",
        "network strain", "pair eta_r LAMMPS, network", "YADE, network", "Z L / Y",
        "frictional fraction L / Y", "agree",
    ]  # fmt: skip
    return _table(head, body)


def crosscheck_summary(results: Path, table: str) -> list[str]:
    """One line per matched state (as in the README's results block), with the production
    state on the same packing and rate."""
    rows = _crosscheck(results, table)
    out = []
    for line, (_, r) in zip(crosscheck_lines(rows), rows.iterrows(), strict=True):
        if not pd.isna(r["eta_r_lammps_production"]):
            eta = pm(r["eta_r_lammps_production"], r["eta_r_lammps_production_err"])
            line += (
                f"; production ({r['production_state']}) eta_r {eta}, "
                f"{r['production_over_matched']:.2g}x the matched LAMMPS"
            )
        out.append(f"- {line}")
    return out


def crosscheck_state(results: Path, table: str, state: str) -> list[str]:
    """Both engines on one matched state, quantity by quantity."""
    rows = _crosscheck(results, table)
    r = rows[rows["state"] == state].iloc[0]

    def both(lammps: str, yade: str) -> list[str]:
        return [pm(r[lammps], r[f"{lammps}_err"]), pm(r[yade], r[f"{yade}_err"])]

    def network(engine: str) -> str:
        eta = pm(r[f"pair_eta_r_{engine}_network"], r[f"pair_eta_r_{engine}_network_err"])
        return (
            f"pair eta_r {eta}, Z {r[f'contact_number_{engine}_network']:.2f}, "
            f"frictional fraction {r[f'frictional_fraction_{engine}_network']:.2f}"
        )

    agree = _agree(r["agree"], r["relative_difference"], r["combined_error_sigmas"])
    network_agree = _agree(
        r["network_agree"], r["network_relative_difference"], r["network_combined_error_sigmas"]
    )
    body = [
        ["eta_r, own steady window", *both("eta_r_lammps_matched", "eta_r_yade")],
        ["YADE/LAMMPS", f"{pm(r['ratio_yade_over_lammps'], r['ratio_err'])}; agree: {agree}", ""],
        ["Z, steady window", *both("contact_number_lammps", "contact_number_yade")],
        ["frictional fraction, steady window",
         *both("frictional_fraction_lammps", "frictional_fraction_yade")],
        ["`frictional_network` flag (both Z >= 2.5, fraction >= 0.3)",
         _yes(r["frictional_network"]), ""],
        [f"network windows ({_g(r['network_strain'])} strain in which both hold a network)",
         network("lammps"), f"{network('yade')}; agree: {network_agree}"],
    ]  # fmt: skip
    title = (
        f"{state} (N = {int(r['n_particles'])}, phi = {r['phi']:g}, "
        f"{_g(r['shear_rate_1_per_s'])} 1/s)"
    )
    return _table([title, "LAMMPS matched", "YADE"], body)


# ---- fit -------------------------------------------------------------------------------------
def _study_rows(results: Path) -> pd.DataFrame:
    rate = pd.read_csv(results / "study" / "periodic_viscosity.csv")
    stress = pd.read_csv(results / "study" / "periodic_flow_curve_stress.csv")
    return pd.concat([rate, stress], ignore_index=True)


def worst_rows(results: Path, frictionless_state: str = "frictionless") -> str:
    """Per phi, the frictional row farthest from the joint law in stress space (the law's
    eta_r at the row's measured stress over the row's); the frictionless rows' largest miss
    against the law's f = 0 limit."""
    models = pd.read_csv(results / "study" / "models.csv")
    params = json.loads(
        models.loc[models["model"] == "wyart_cates_stress", "parameters_json"].iloc[0]
    )
    rows = _study_rows(results)
    parts = []
    for state, p in (("frictional", params), (frictionless_state, frictionless_parameters(params))):
        sub = rows[rows["state"] == state]
        law = relative_viscosity(sub["shear_stress_pa"].to_numpy(), sub["phi"].to_numpy(), p)
        miss = 100.0 * (law / sub["relative_viscosity"].to_numpy() - 1.0)
        if state != "frictional":
            parts.append(f"the {state} rows are within {np.abs(miss).max():.0f} %")
            continue
        for phi in sorted(sub["phi"].unique()):
            at = np.flatnonzero(np.isclose(sub["phi"].to_numpy(), phi))
            i = at[np.argmax(np.abs(miss[at]))]
            r = sub.iloc[i]
            where = (
                f"{_g(r['imposed_shear_stress_pa'])} Pa"
                if r["control"] == "stress"
                else f"{_g(r['shear_rate_1_per_s'])} 1/s"
            )
            parts.append(f"{miss[i]:+.0f} % ({phi:.2f}, {where})")
    return (
        "Largest misses of the law in stress space (its eta_r at each row's measured stress, "
        "against the row's), per phi of the frictional rows: " + ", ".join(parts[:-1])
        + f"; {parts[-1]}"
    )  # fmt: skip


def fit_joint_law(results: Path) -> list[str]:
    """The study's joint stress law, its misses, and the law handed to the plate."""
    models = pd.read_csv(results / "study" / "models.csv")
    law = json.loads((results / "study" / "law.json").read_text())
    label = "Wyart-Cates law fitted to every phi and control mode (`models.csv`)"
    return [f"- {law_line(models, label)}", f"- {worst_rows(results)}", f"- {plate_law_line(law)}"]


# ---- oscillatory cell and the plate's films on it ------------------------------------------
def log_slope(x: np.ndarray, y: np.ndarray, err: np.ndarray) -> tuple[float, float]:
    """Weighted least-squares slope of ln y on ln x (sigma of ln y = err / y) and its standard
    error from the weights (not rescaled by the scatter); NaN unless every y > 0, every error
    is finite and > 0, and there are two x."""
    x, y, err = (np.asarray(v, dtype=float) for v in (x, y, err))
    if np.any(y <= 0) or not np.all(np.isfinite(err) & (err > 0)) or np.unique(x).size < 2:
        return float("nan"), float("nan")
    w = (y / err) ** 2
    lx, ly = np.log(x), np.log(y)
    xm = np.sum(w * lx) / np.sum(w)
    sxx = np.sum(w * (lx - xm) ** 2)
    slope = np.sum(w * (lx - xm) * ly) / sxx
    return float(slope), float(1.0 / np.sqrt(sxx))


def _moduli(r) -> list[str]:
    """G', G'' and eta' of an oscillatory row, each with its error."""
    return [
        pm(r.storage_modulus_pa, r.storage_modulus_err_pa),
        pm(r.loss_modulus_pa, r.loss_modulus_err_pa),
        pm(r.dynamic_viscosity_pa_s, r.dynamic_viscosity_err_pa_s),
    ]


def oscillatory_stiffness(results: Path, folder: str, factors: str, phi: str = "0.57") -> list[str]:
    """A published stiffness series (``folder``/oscillatory.csv at ``phi``; ``factors`` =
    state:factor,... the contact force scale of each state relative to production): per
    frequency and amplitude the moduli at each stiffness, and d ln G / d ln k."""
    scale = {s: float(v) for s, v in (kv.split(":") for kv in factors.split(","))}
    frame = pd.read_csv(results / folder / "oscillatory.csv")
    frame = frame[frame["state"].isin(scale) & np.isclose(frame["phi"], float(phi))]
    frame = frame.assign(k=frame["state"].map(scale))
    if frame.empty:
        raise ValueError(f"no rows of states {', '.join(scale)} in {folder}/oscillatory.csv")
    head = ["f (Hz)", "gamma0", "k / k_prod", "max overlap", "G' (Pa)", "G'' (Pa)",
            "eta' (Pa s)", "I3/I1", "Z", "f_fric", "stationary"]  # fmt: skip
    body, notes = [], []
    for (f, g), sub in frame.groupby(["frequency_hz", "strain_amplitude"]):
        sub = sub.sort_values("k")
        body += [
            [
                _g(f),
                _g(g),
                _g(r.k),
                f"{r.max_overlap:.4f} a",
                *_moduli(r),
                f"{r.i3_over_i1:.2f}",
                f"{r.contact_number:.2f}",
                f"{r.frictional_fraction:.2f}",
                _yes(r.stationary),
            ]
            for r in sub.itertuples()
        ]
        parts = []
        for name, col in (("G'", "storage_modulus"), ("G''", "loss_modulus")):
            s, e = log_slope(sub["k"], sub[f"{col}_pa"], sub[f"{col}_err_pa"])
            parts.append(f"d ln {name} / d ln k = {pm(s, e)}")
        notes.append(f"- {_g(f)} Hz, gamma0 = {_g(g)}: " + ", ".join(parts))
    return [*_table(head, body), "", *notes]


def oscillatory_grid(results: Path, folder: str, state: str, phi: str = "0.57") -> list[str]:
    """A published oscillatory grid (``folder``/oscillatory.csv) of one state and phi: per
    frequency and amplitude the moduli, eta', I3/I1, contacts, stationarity and the cost (steps
    and wall seconds of a cycle: an upper bound of its CPU seconds on shared cores)."""
    rows = _campaign_rows(results, folder, "oscillatory.csv", phi, state)
    head = ["f (Hz)", "gamma0", "G' (Pa)", "G'' (Pa)", "eta' (Pa s)", "I3/I1", "Z", "f_fric",
            "cycles", "stationary", "steps / cycle", "wall s / cycle"]  # fmt: skip
    body = [
        [
            _g(r.frequency_hz),
            _g(r.strain_amplitude),
            *_moduli(r),
            pm(r.i3_over_i1, r.i3_over_i1_err),
            f"{r.contact_number:.2f}",
            f"{r.frictional_fraction:.2f}",
            int(r.n_cycles),
            _yes(r.stationary),
            int(r.steps_per_cycle),
            f"{r.wall_time_per_cycle_s:.0f}",
        ]
        for r in rows.sort_values(["frequency_hz", "strain_amplitude"]).itertuples()
    ]
    return _table(head, body)


def oscillatory_cox_merz(results: Path, folder: str, state: str, phi: str = "0.57") -> list[str]:
    """A published Cox-Merz table (``folder``/oscillatory_cox_merz.csv) of one state and phi:
    |eta*| and eta' against the steady viscosity at the peak rate, where it is bracketed."""
    rows = _campaign_rows(results, folder, "oscillatory_cox_merz.csv", phi, state)
    rows = rows[np.isfinite(rows["steady_viscosity_pa_s"])]
    head = ["f (Hz)", "gamma0", "peak rate (1/s)", "\\|eta*\\| (Pa s)", "steady eta (Pa s)",
            "bracket (1/s)", "\\|eta*\\| / eta", "eta' / eta", "stationary"]  # fmt: skip
    body = [
        [
            _g(r.frequency_hz),
            _g(r.strain_amplitude),
            f"{r.peak_rate_1_per_s:.3g}",
            pm(r.complex_viscosity_pa_s, r.complex_viscosity_err_pa_s),
            pm(r.steady_viscosity_pa_s, r.steady_viscosity_err_pa_s),
            f"{r.steady_rate_low_1_per_s:.4g}-{r.steady_rate_high_1_per_s:.4g}",
            pm(r.complex_over_steady, r.complex_over_steady_err),
            pm(r.dynamic_over_steady, r.dynamic_over_steady_err),
            _yes(r.stationary),
        ]  # fmt: skip
        for r in rows.sort_values(["frequency_hz", "strain_amplitude"]).itertuples()
    ]
    return _table(head, body)


def _map_rows(results: Path, folder: str, material: str, frequency: str) -> pd.DataFrame:
    frame = pd.read_csv(results / folder / "design_map.csv")
    rows = frame[(frame["layer_material"] == material)
                 & np.isclose(frame["frequency_hz"], float(frequency))]  # fmt: skip
    if not (rows["film_law"] == "oscillatory").any():
        raise ValueError(f"{folder}/design_map.csv has no oscillatory rows of {material} at "
                         f"{frequency} Hz")  # fmt: skip
    return rows


def _band(r) -> str:
    lo, hi = r.get("loss_factor_p05", np.nan), r.get("loss_factor_p95", np.nan)
    inner = f" ({lo:.3g}-{hi:.3g})" if np.isfinite(lo) and np.isfinite(hi) else ""
    return f"{r['loss_factor']:.3g}{inner}"


def _advantages(rows: pd.DataFrame) -> list[tuple]:
    """Per film thickness: (h, steady stf row, oscillatory stf row, newtonian row)."""
    out = []
    wanted = (("stf", "steady"), ("stf", "oscillatory"), ("newtonian", "steady"))
    for h, sub in rows.groupby("film_thickness_m"):
        pick = {}
        for _, r in sub.iterrows():
            key = (r["fluid"], r["film_law"])
            if key in pick:
                raise ValueError(f"design map: two {key[0]} rows of film_law {key[1]} at {h:g} m")
            pick[key] = r
        missing = [f"{a} ({b})" for a, b in wanted if (a, b) not in pick]
        if missing:
            raise ValueError(f"design map: no {', '.join(missing)} row at {h:g} m")
        out.append((h, *(pick[k] for k in wanted)))
    return out


def _ratio(stf, newt) -> str:
    lo = stf.get("loss_factor_p05", np.nan) / newt["loss_factor"]
    hi = stf.get("loss_factor_p95", np.nan) / newt["loss_factor"]
    inner = f" ({lo:.2g}-{hi:.2g})" if np.isfinite(lo) and np.isfinite(hi) else ""
    return f"{stf['loss_factor'] / newt['loss_factor']:.2g}x{inner}"


def design_map_laws(results: Path, folder: str, material: str, frequency: str) -> list[str]:
    """The design map's loss factor of one material and frequency (``folder``/design_map.csv):
    per film thickness the STF film on the steady and on the oscillatory law (5-95 % bands),
    the Newtonian film, and the STF's advantage over it under each law."""
    rows = _map_rows(results, folder, material, frequency)
    head = ["film (m)", "STF, steady law", "STF, oscillatory law", "Newtonian",
            "STF / Newtonian, steady", "STF / Newtonian, oscillatory"]  # fmt: skip
    body = [[_g(h), _band(s), _band(o), f"{n['loss_factor']:.3g}", _ratio(s, n), _ratio(o, n)]
            for h, s, o, n in _advantages(rows)]  # fmt: skip
    return _table(head, body)


def design_map_advantage(results: Path, folder: str, material: str, frequency: str) -> list[str]:
    """One line (the README's): the STF's loss-factor advantage over the Newtonian film under
    each law, at each film thickness of one material and frequency."""
    rows = _map_rows(results, folder, material, frequency)
    parts = [f"{_g(h * 1e6)} um: {_ratio(s, n)} on the steady law, {_ratio(o, n)} on the "
             "oscillatory law" for h, s, o, n in _advantages(rows)]  # fmt: skip
    return [
        f"- Design map, {material} at {_g(float(frequency))} Hz (`{folder}/design_map.csv`): "
        "loss factor of the STF films over the Newtonian films' (5-95 % band of the STF's), "
        + "; ".join(parts)
    ]


GENERATORS: dict[str, Callable[..., list[str]]] = {
    "periodic-runs": periodic_runs,
    "periodic-spin": periodic_spin,
    "onset-stress": onset_stress,
    "campaign-rates": campaign_rates,
    "controller-stability": controller_stability,
    "cone-plate-rates": cone_plate_rates,
    "cone-plate-stress": cone_plate_stress,
    "crosscheck-engines": crosscheck_engines,
    "crosscheck-windows": crosscheck_windows,
    "crosscheck-summary": crosscheck_summary,
    "crosscheck-state": crosscheck_state,
    "fit-joint-law": fit_joint_law,
    "oscillatory-grid": oscillatory_grid,
    "oscillatory-cox-merz": oscillatory_cox_merz,
    "oscillatory-stiffness": oscillatory_stiffness,
    "design-map-laws": design_map_laws,
    "design-map-advantage": design_map_advantage,
}


def render(text: str, results: Path) -> str:
    """``text`` with every generated block filled from the tables in ``results``."""

    def fill(match: re.Match) -> str:
        name = match["name"]
        if name not in GENERATORS:
            raise ValueError(f"unknown generated block {name!r}; known: {', '.join(GENERATORS)}")
        args = dict(a.split("=", 1) for a in match["args"].split())
        lines = GENERATORS[name](results, **args)
        return match["start"] + "\n".join(lines) + "\n" + match["end"]

    return BLOCK.sub(fill, text)


def pages(docs: Path) -> list[Path]:
    """The manual's pages and the repository's README (beside ``docs``) that hold a block."""
    found = [*docs.rglob("*.md"), docs.parent / "README.md"]
    return sorted(p for p in found if p.is_file() and "<!-- generated:" in p.read_text())


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("docs", type=Path, help="the manual's folder (its results/ is read)")
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true", help="rewrite every generated block")
    mode.add_argument("--check", action="store_true", help="exit 1 if a block is stale")
    args = parser.parse_args(argv)
    stale = []
    try:
        for page in pages(args.docs):
            text = page.read_text()
            new = render(text, args.docs / "results")
            if new != text:
                stale.append(page)
                if args.write:
                    page.write_text(new)
                    print(f"{page}: generated numbers rewritten; reread the text around them")
    except (OSError, ValueError, KeyError, IndexError, TypeError) as exc:
        print(f"docs_numbers: error: {exc}", file=sys.stderr)
        return 2
    if args.check and stale:
        for page in stale:
            print(f"{page}: generated numbers are stale; run with --write", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
