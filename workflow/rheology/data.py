"""Data selection: read the micro tables, keep one state, validate, and hand the fit its rows.

Two kinds of input:

- one flow curve eta(gd) at one phi (:class:`FitData`) for the one-curve laws (rate rows of the
  plate's phi, or a user's reference curve);
- every row of one state across phi and both control modes (:class:`FlowRows`) for the joint
  stress-space law. Rate rows (``control = rate``, ``results/micro/periodic/viscosity.csv``)
  impose gd, stress rows (``control = stress``, ``flow_curve_stress.csv``) impose sigma; both
  tabulate the measured ``shear_stress_pa``, ``shear_rate_1_per_s``, ``viscosity_pa_s``,
  ``relative_viscosity`` and the combined standard errors ``*_err``.

A rheometer's table needs only ``shear_rate_1_per_s`` and ``viscosity_pa_s`` (or
``shear_stress_pa``): the other of the two follows from sigma = eta gd, a missing standard error
is ``relative_error * eta`` when a relative error is stated, and a table without ``phi`` or
``relative_viscosity`` is a flow curve of no stated solid fraction or fluid viscosity (enough for
the one-curve laws; the stress law asks for both).
"""

from __future__ import annotations

import hashlib
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

CONTROLS = ("rate", "stress")
PHI_TOLERANCE = 5e-4  # rows within this of a requested phi belong to it
#: half-width of a 95 % interval in standard errors of a row without coverage_factor_95
NORMAL_95 = 1.959963984540054
#: relative standard error assumed for points without one (stf-fit --relative-error; the
#: default of fit.reference_relative_error)
RELATIVE_ERROR = 0.05

# column name -> accepted aliases (reference rheometer data may use the short names)
COLUMNS = {
    "shear_rate_1_per_s": ("shear_rate_1_per_s", "gd"),
    "viscosity_pa_s": ("viscosity_pa_s", "eta"),
    "viscosity_err_pa_s": ("viscosity_err_pa_s", "eta_err"),
    "shear_stress_pa": ("shear_stress_pa", "sigma"),
    "phi": ("phi",),
    "relative_viscosity": ("relative_viscosity", "eta_r"),
    "state": ("state",),
    "source": ("source",),
}


@dataclass
class FitData:
    """One flow curve to fit: rates (1/s), viscosities and their standard errors (Pa s)."""

    gd: np.ndarray
    eta: np.ndarray
    err: np.ndarray
    phi: float | None = None
    eta_f: float | None = None
    source: str = ""
    sha256: str | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def n(self) -> int:
        return int(self.gd.size)

    @property
    def sigma(self) -> np.ndarray:
        return self.eta * self.gd


def file_sha256(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def canonical(df: pd.DataFrame) -> pd.DataFrame:
    """Rename alias columns (gd, eta, eta_err, sigma, eta_r) to the micro tables' names."""
    rename = {}
    for name, aliases in COLUMNS.items():
        if name in df.columns:
            continue
        for alias in aliases[1:]:
            if alias in df.columns:
                rename[alias] = name
                break
    return df.rename(columns=rename)


def select_state(df: pd.DataFrame, state: str | None, label: str = "table") -> pd.DataFrame:
    """Rows of one state (all rows if the table has no state column); errors name the states
    the table holds."""
    if "state" not in df.columns:
        return df
    states = sorted(str(s) for s in df["state"].dropna().unique())
    if state is not None:
        df = df[df["state"].astype(str) == state]
        if df.empty:
            raise ValueError(f"{label}: no rows with state {state!r}; states present: {states}")
    elif len(states) > 1:
        raise ValueError(f"{label}: several states {states}; choose one (--state)")
    return df


def select_phi(df: pd.DataFrame, phi: float | None, label: str = "table") -> pd.DataFrame:
    """Rows of one solid fraction; a one-phi table at a slightly different phi (e.g. the
    cone-plate's measured core fraction) is kept whole, with a warning."""
    if "phi" not in df.columns or not df["phi"].notna().any():
        return df
    phis = sorted({round(float(p), 6) for p in df["phi"].dropna()})
    if len(phis) > 1:  # a phi sweep: keep the requested one
        if phi is None:
            raise ValueError(f"{label}: several solid fractions {phis}; choose one (--phi)")
        df = df[np.isclose(df["phi"].astype(float), phi, rtol=0.0, atol=PHI_TOLERANCE)]
        if df.empty:
            raise ValueError(f"{label}: no rows with phi = {phi}; phi present: {phis}")
    elif phi is not None and abs(phis[0] - phi) > PHI_TOLERANCE:
        warnings.warn(
            f"{label}: the table's phi = {phis[0]} differs from the requested {phi}; "
            "fitting the table's rows with the table's phi",
            stacklevel=2,
        )
    return df


def select_rows(
    df: pd.DataFrame, *, state: str | None = None, phi: float | None = None, label: str = "table"
) -> pd.DataFrame:
    """Rows of one state and one phi; errors name what the table holds instead."""
    return select_phi(select_state(df, state, label), phi, label)


def positive_columns(df: pd.DataFrame, columns: list[str], label: str) -> pd.DataFrame:
    """The columns as floats; raises naming the column and data rows of a NaN, infinite or
    non-positive value."""
    df = df.copy()
    for col in columns:
        values = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
        bad = np.flatnonzero(~np.isfinite(values))
        if bad.size:
            raise ValueError(
                f"{label}: column {col} has NaN/non-numeric/infinite value(s) in data row(s) "
                f"{bad[:5].tolist()}"
            )
        nonpos = np.flatnonzero(values <= 0.0)
        if nonpos.size:
            what = {"viscosity_pa_s": "negative or zero viscosity"}.get(col, "non-positive value")
            raise ValueError(
                f"{label}: {what} in column {col}, data row(s) {nonpos[:5].tolist()} "
                f"(values {values[nonpos[:5]].tolist()})"
            )
        df[col] = values
    return df


def complete_columns(
    df: pd.DataFrame, label: str, relative_error: float | None, notes: list[str]
) -> tuple[pd.DataFrame, int]:
    """The table with ``viscosity_pa_s`` = sigma / gd where missing, ``shear_stress_pa`` =
    eta gd where missing, and (``relative_error`` given) ``viscosity_err_pa_s`` =
    relative_error * eta where missing, with a note; and how many errors were so assumed.
    Raises naming the missing columns (the error column too, without ``relative_error``)."""
    df = df.copy()
    have = set(df.columns)
    missing = [] if "shear_rate_1_per_s" in have else ["shear_rate_1_per_s"]
    if not have & {"viscosity_pa_s", "shear_stress_pa"}:
        missing.append("viscosity_pa_s (or shear_stress_pa)")
    if relative_error is None and "viscosity_err_pa_s" not in have:
        missing.append("viscosity_err_pa_s")
    if missing:
        raise ValueError(
            f"{label}: missing column(s) {', '.join(missing)} "
            f"(have: {', '.join(map(str, df.columns))})"
        )
    if "shear_stress_pa" in have:  # eta = sigma / gd
        from_stress = df["shear_stress_pa"] / df["shear_rate_1_per_s"]
        df["viscosity_pa_s"] = df.get("viscosity_pa_s", from_stress).fillna(from_stress)
    else:
        df["shear_stress_pa"] = df["viscosity_pa_s"] * df["shear_rate_1_per_s"]
    if "viscosity_err_pa_s" not in have:
        df["viscosity_err_pa_s"] = np.nan
    fill = df["viscosity_err_pa_s"].isna()
    if relative_error is None or not fill.any():
        return df, 0
    df.loc[fill, "viscosity_err_pa_s"] = relative_error * df.loc[fill, "viscosity_pa_s"]
    notes.append(f"{int(fill.sum())} missing errors set to {relative_error:g} * eta")
    return df, int(fill.sum())


def table_fluid_viscosity(
    df: pd.DataFrame, eta_f: float | None, label: str, notes: list[str]
) -> float | None:
    """eta_f = median viscosity / relative_viscosity of the table; a differing ``eta_f`` given
    by the caller wins, with a note."""
    if "relative_viscosity" not in df.columns:
        return eta_f
    ratio = df["viscosity_pa_s"] / pd.to_numeric(df["relative_viscosity"], errors="coerce")
    ratio = ratio[np.isfinite(ratio) & (ratio > 0)]
    if ratio.empty:
        return eta_f
    table_eta_f = float(ratio.median())
    if eta_f is None:
        return table_eta_f
    if abs(table_eta_f / eta_f - 1.0) > 0.01:
        msg = (
            f"{label}: viscosity / relative_viscosity = {table_eta_f:.6g} Pa s differs "
            f"from the fluid viscosity {eta_f:.6g} Pa s used for the stress law"
        )
        notes.append(msg)
        warnings.warn(msg, stacklevel=2)
    return eta_f


def prepare_data(
    df: pd.DataFrame,
    *,
    label: str = "table",
    phi: float | None = None,
    eta_f: float | None = None,
    relative_error: float | None = None,
) -> FitData:
    """Check a table (already restricted to one state and phi) and turn it into :class:`FitData`.

    Required: ``shear_rate_1_per_s``, and ``viscosity_pa_s`` or ``shear_stress_pa``, and
    ``viscosity_err_pa_s`` (or ``relative_error`` given: then s_i = relative_error * eta_i where
    the error is missing). Raises ``ValueError`` naming the column and row of any bad value.
    """
    df = canonical(df).reset_index(drop=True)
    notes: list[str] = []
    df, _ = complete_columns(df, label, relative_error, notes)
    if df.empty:
        raise ValueError(f"{label}: no data rows")
    df = positive_columns(df, ["shear_rate_1_per_s", "viscosity_pa_s", "viscosity_err_pa_s"], label)
    if "phi" in df.columns and df["phi"].notna().any():  # the table's own phi wins
        phi = float(df["phi"].astype(float).median())
    eta_f = table_fluid_viscosity(df, eta_f, label, notes)
    if "stationary" in df.columns:
        moving = df["stationary"].astype(str).str.lower().isin(["false", "0"])
        if moving.any():
            notes.append(
                f"{int(moving.sum())} point(s) flagged non-stationary by the micro stage "
                f"(rates {df.loc[moving, 'shear_rate_1_per_s'].tolist()}); fitted with their errors"
            )
    order = np.argsort(df["shear_rate_1_per_s"].to_numpy(), kind="stable")
    return FitData(
        gd=df["shear_rate_1_per_s"].to_numpy()[order],
        eta=df["viscosity_pa_s"].to_numpy()[order],
        err=df["viscosity_err_pa_s"].to_numpy()[order],
        phi=phi,
        eta_f=eta_f,
        source=label,
        notes=notes,
    )


def read_table(
    path: str | Path,
    *,
    state: str | None = None,
    phi: float | None = None,
    eta_f: float | None = None,
    relative_error: float | None = None,
) -> FitData:
    """Read a micro-stage CSV, keep one state and phi, validate, and hash the file."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"viscosity table {path} does not exist")
    df = canonical(pd.read_csv(path))
    df = select_rows(df, state=state, phi=phi, label=str(path))
    data = prepare_data(df, label=str(path), phi=phi, eta_f=eta_f, relative_error=relative_error)
    data.sha256 = file_sha256(path)
    return data


# ------------------------------------------------------- every row of one state -------------

FLOW_COLUMNS = [
    "phi",
    "shear_rate_1_per_s",
    "shear_stress_pa",
    "viscosity_pa_s",
    "viscosity_err_pa_s",
]


@dataclass
class FlowRows:
    """Every row of one state: solid fraction (NaN: a table of no stated phi), control mode,
    measured stress (Pa), rate (1/s), viscosity and its combined standard error (Pa s), sorted
    by (phi, control, stress); the fluid viscosity (None: not known) and the relative error
    assumed for the ``n_assumed_errors`` rows that came without an error."""

    phi: np.ndarray
    control: np.ndarray
    sigma: np.ndarray
    gd: np.ndarray
    eta: np.ndarray
    err: np.ndarray
    eta_f: float | None
    state: str | None = None
    #: standard error of the measured rate (1/s): 0 for rate-controlled rows (imposed) and for
    #: tables without a shear_rate_err_1_per_s column
    gd_err: np.ndarray | None = None
    #: half-width of each row's 95 % interval in standard errors (the tables'
    #: coverage_factor_95: Student's t of its seeds; None: NORMAL_95 for every row)
    coverage_factor: np.ndarray | None = None
    sources: dict[str, str | None] = field(default_factory=dict)  # file -> sha256
    notes: list[str] = field(default_factory=list)
    relative_error: float | None = None
    n_assumed_errors: int = 0

    @property
    def n(self) -> int:
        return int(self.gd.size)

    @property
    def phis(self) -> list[float]:
        """The stated solid fractions ([] for a table without phi)."""
        return sorted({round(float(p), 6) for p in self.phi if np.isfinite(p)})

    def at_phi(self, phi: float | None) -> np.ndarray:
        """Mask of the rows at solid fraction ``phi`` (None: the rows of no stated phi)."""
        if phi is None:
            return np.isnan(self.phi)
        return np.isclose(self.phi, phi, rtol=0.0, atol=PHI_TOLERANCE)

    def weighting(self) -> dict[str, Any]:
        """How the rows are weighted (1/s_i^2): s_i from the tables, or for ``n_assumed`` rows
        that came without one, ``relative_error`` * eta_i."""
        return {
            "standard_errors": "assumed" if self.n_assumed_errors else "table",
            "relative_error": self.relative_error if self.n_assumed_errors else None,
            "n_assumed": self.n_assumed_errors,
            "n_rows": self.n,
        }

    @classmethod
    def from_curve(cls, data: FitData, phi: float | None) -> FlowRows:
        """One rate-controlled flow curve (e.g. a user's reference data) as rows at ``phi``."""
        return cls(
            phi=np.full(data.n, np.nan if phi is None else phi),
            control=np.full(data.n, "rate"),
            sigma=data.sigma,
            gd=data.gd,
            eta=data.eta,
            err=data.err,
            eta_f=data.eta_f,
            sources={data.source: data.sha256},
            notes=list(data.notes),
        )

    def curve(self, phi: float | None, control: str | None = "rate") -> FitData:
        """The rows of one phi and control mode (``None``: both, a stress row at its measured
        rate) as one flow curve eta(gd)."""
        m = self.at_phi(phi) & (True if control is None else self.control == control)
        if not m.any():
            mode = "" if control is None else f"{control}-controlled "
            raise ValueError(f"no {mode}rows at phi = {phi}; phi present: {self.phis}")
        order = np.argsort(self.gd[m], kind="stable")
        return FitData(
            gd=self.gd[m][order],
            eta=self.eta[m][order],
            err=self.err[m][order],
            phi=phi,
            eta_f=self.eta_f,
            source=", ".join(self.sources),
            sha256=next(iter(self.sources.values()), None),
            notes=list(self.notes),
        )


def _control_rows(
    path: Path,
    control: str,
    state: str | None,
    phi: float | None,
    relative_error: float | None,
    notes: list[str],
) -> tuple[pd.DataFrame, int]:
    """One table's rows of ``state`` with its control mode checked (or set, if the table has no
    ``control`` column), its missing columns completed (:func:`complete_columns`; a table
    without ``phi`` at ``phi``, NaN if None), and the number of assumed errors; an empty table
    is allowed."""
    df = canonical(pd.read_csv(path))
    if "control" in df.columns:
        bad = sorted({str(c) for c in df["control"].dropna()} - {control})
        if bad:
            raise ValueError(f"{path}: column control has {bad}; this table holds {control!r} rows")
    df["control"] = control
    if control == "stress" and state is not None and "state" in df.columns:
        df = df[df["state"].astype(str) == state]  # stress runs of some states only: allowed
    if df.empty:
        return df, 0
    df = select_state(df, state, str(path))
    df, n_assumed = complete_columns(df, str(path), relative_error, notes)
    checked = FLOW_COLUMNS
    if "phi" not in df.columns:
        df["phi"] = np.nan if phi is None else phi
        checked = FLOW_COLUMNS if phi is not None else FLOW_COLUMNS[1:]
    return positive_columns(df.reset_index(drop=True), checked, str(path)), n_assumed


def _rate_errors(df: pd.DataFrame) -> np.ndarray:
    """The measured rates' standard errors: the stress rows' shear_rate_err_1_per_s (NaN or
    absent: 0), 0 for the rate rows, whose rate is imposed."""
    err = pd.to_numeric(df.get("shear_rate_err_1_per_s", 0.0), errors="coerce")
    err = np.nan_to_num(np.broadcast_to(np.asarray(err, dtype=float), (len(df),)), nan=0.0)
    return np.where(df["control"].to_numpy(dtype=str) == "stress", np.maximum(err, 0.0), 0.0)


def _coverage_factors(df: pd.DataFrame) -> np.ndarray:
    """Each row's coverage_factor_95 (absent, NaN or non-positive: the normal quantile)."""
    factor = pd.to_numeric(df.get("coverage_factor_95", np.nan), errors="coerce")
    factor = np.broadcast_to(np.asarray(factor, dtype=float), (len(df),))
    return np.where(np.isfinite(factor) & (factor > 0), factor, NORMAL_95)


def read_flow_rows(
    rate_table: str | Path,
    stress_table: str | Path | None = None,
    *,
    state: str | None = None,
    eta_f: float | None = None,
    phi: float | None = None,
    relative_error: float | None = None,
) -> FlowRows:
    """Rows of one state from the rate-controlled table and (if given) the stress-controlled one,
    validated; the rate table must have rows of the state, the stress table may have none.

    ``eta_f``: the fluid viscosity (default: the tables' viscosity / relative_viscosity; None
    if they have no relative_viscosity); ``phi``: the solid fraction of a table without a phi
    column; ``relative_error``: s_i = relative_error * eta_i for rows without an error
    (None: a missing error column is an error)."""
    frames, sources, notes, n_assumed = [], {}, [], 0
    for path, control in ((rate_table, "rate"), (stress_table, "stress")):
        if path is None:
            continue
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"viscosity table {path} does not exist")
        frame, n = _control_rows(path, control, state, phi, relative_error, notes)
        frames.append(frame)
        n_assumed += n
        sources[str(path)] = file_sha256(path)
    if frames[0].empty:
        raise ValueError(f"{rate_table}: no rate-controlled rows")
    df = pd.concat([f for f in frames if not f.empty], ignore_index=True)
    eta_f = table_fluid_viscosity(df, eta_f, str(rate_table), notes)
    df = df.sort_values(["phi", "control", "shear_stress_pa"], kind="stable")
    return FlowRows(
        phi=df["phi"].to_numpy(dtype=float),
        control=df["control"].to_numpy(dtype=str),
        sigma=df["shear_stress_pa"].to_numpy(dtype=float),
        gd=df["shear_rate_1_per_s"].to_numpy(dtype=float),
        eta=df["viscosity_pa_s"].to_numpy(dtype=float),
        err=df["viscosity_err_pa_s"].to_numpy(dtype=float),
        eta_f=None if eta_f is None else float(eta_f),
        state=state,
        gd_err=_rate_errors(df),
        coverage_factor=_coverage_factors(df),
        sources=sources,
        notes=notes,
        relative_error=relative_error,
        n_assumed_errors=n_assumed,
    )
