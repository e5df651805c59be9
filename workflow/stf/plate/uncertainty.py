"""Propagation of the viscosity law's uncertainty to plate outputs.

Methods (``workflow.uncertainty.method``):

- ``sampling`` (default; Monte Carlo): ``samples`` laws (seeded, reproducible). With
  ``law_choice`` the draws are shared among the fitted laws that follow their data (rows
  of the fit's models.csv, beside the law file, with converged, plausible and
  check_passed, fitted to the same points as the selected law) by their Akaike-type
  weights w_m = exp(-(score_m - min score) / 2) of the fit's criterion (aic, aicc or bic;
  Burnham & Anderson, Model Selection and Multimodel Inference, 2002, ch. 2.9), a
  multinomial split of the draws; each law's draws come from N(parameters, covariance):
  the selected law's full covariance (its law file), the others' diagonal of their
  standard errors (models.csv holds no correlations). Without law_choice (or without
  models.csv) all draws are of the selected law. ``{key}_p05``, ``{key}_p50``,
  ``{key}_p95``: the 5, 50 and 95 % quantiles over the draws.
- ``linearised`` (delta method): each output y is differenced once per parameter,
  J_k = (y(p + h_k e_k) - y(p)) / h_k, h_k = sqrt(S_kk) (-h_k if p + h_k gives an invalid
  law), var y = J S J^T; ``{key}_sd`` = sqrt(var y), ``{key}_p05``/``_p95`` =
  y -/+ 1.645 sd (a Gaussian output), ``{key}_p50`` = y. A zero covariance gives a zero
  width. The selected law only.
- ``none``: no bands.

Every law runs through stf.plate.emulator (a few fixed-C solves per plate that reuse the
sweep's contour and layer matrices, then one law evaluation per draw), so 200 draws cost
about as much as two nominal solves (docs/plate-physics.md).
"""

from __future__ import annotations

import json
import math
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from rmm.design import Z95

QUANTILES = (0.05, 0.50, 0.95)
SUFFIXES = ("p05", "p50", "p95")
METHODS = ("sampling", "linearised", "none")


def has_covariance(law, field_name: str) -> bool:
    """True if ``law`` carries a parameter covariance; else False with a RuntimeWarning
    naming ``field_name`` (an inline law, or a fit without covariance: the bands are NaN)."""
    if hasattr(law, "sample") and getattr(law, "covariance", None) is not None:
        return True
    warnings.warn(
        f"{field_name}: the law has no parameter covariance; the uncertainty bands are NaN "
        "(rmm.workflow.uncertainty.method: none turns them off)",
        RuntimeWarning,
        stacklevel=3,
    )
    return False


def enabled(unc: Mapping) -> bool:
    """Whether workflow.uncertainty asks for bands."""
    return unc["method"] == "linearised" or (unc["method"] == "sampling" and unc["samples"] > 0)


def band_names(key: str, method: str) -> list[str]:
    names = [f"{key}_{s}" for s in SUFFIXES]
    return names + [f"{key}_sd"] if method == "linearised" else names


def nan_bands(template: Mapping[str, np.ndarray], keys: Sequence[str], method: str) -> dict:
    """NaN band columns of ``method`` shaped like ``template[key]``."""
    return {
        name: np.full(np.shape(template[key]), np.nan)
        for key in keys
        for name in band_names(key, method)
    }


def perturbed_laws(law) -> tuple[list, np.ndarray, np.ndarray]:
    """One law per parameter with S_kk > 0, parameter k moved by h_k = sqrt(S_kk) (by -h_k
    if +h_k gives an invalid law); returns (laws, steps, S over those parameters)."""
    cov = np.asarray(law.covariance, dtype=float)
    laws, steps, kept = [], [], []
    for k, name in enumerate(law.parameter_names):
        if not cov[k, k] > 0:
            continue
        for h in (np.sqrt(cov[k, k]), -np.sqrt(cov[k, k])):
            d = law.to_dict()
            d["parameters"] = {**d["parameters"], name: law.parameters[name] + h}
            try:
                varied = type(law)(d, law.extrapolation)
                lo, hi = law.shear_rate_range or (1.0, 1.0)
                varied.formula(np.array([max(lo, 1e-12), hi]))
            except ValueError:
                continue
            laws.append(varied)
            steps.append(h)
            kept.append(k)
            break
        else:
            raise ValueError(f"law parameter {name!r}: no valid step of one standard error")
    return laws, np.array(steps), cov[np.ix_(kept, kept)]


def model_weights(models_csv: Path, law) -> dict[str, float]:
    """Akaike-type weights (module docstring) of the laws in ``models_csv`` that follow
    their data and were fitted to the selected law's points; the selected law's model
    always takes part."""
    import pandas as pd

    df = pd.read_csv(models_csv)
    crit = str(df["criterion"].iloc[0]) if "criterion" in df.columns else "aic"
    ok = np.ones(len(df), dtype=bool)
    for col in ("converged", "plausible", "check_passed"):
        ok &= df[col].astype(str).str.lower() == "true"
    sel = df["model"] == law.model
    if sel.any():
        ok &= df["n_points"] == int(df.loc[sel, "n_points"].iloc[0])
    ok |= sel
    rows = df[ok & np.isfinite(df[crit].astype(float))]
    score = rows[crit].astype(float).to_numpy()
    w = np.exp(-(score - score.min()) / 2.0)
    return dict(zip(rows["model"], w / w.sum(), strict=True))


def _finite(value, fallback):
    """``value`` as a float if it is a finite number, else ``fallback``."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        return fallback
    return x if math.isfinite(x) else fallback


def _model_law(models_csv: Path, model: str, like):
    """The fitted law ``model`` of models.csv with the diagonal covariance of its standard
    errors (None if an error is not finite)."""
    import pandas as pd

    row = pd.read_csv(models_csv).set_index("model").loc[model]
    params = json.loads(row["parameters_json"])
    errors = json.loads(row["errors_json"])
    names = [n for n in str(row["free_parameters"]).split(";") if n]
    err = np.array([float(errors.get(n, np.nan)) for n in names])
    if not np.all(np.isfinite(err)):
        return None
    d = {
        "model": model,
        "parameters": params,
        "parameter_names": names,
        "covariance": np.diag(err**2).tolist(),
        "shear_rate_range_1_per_s": [float(row["gd_min_1_per_s"]), float(row["gd_max_1_per_s"])],
        # the row's own phi and fluid viscosity (a stress-space law needs them even when the
        # selected law is a one-curve law without them), else the selected law's; the row's
        # own branch switch (another model's would be wrong)
        "phi": _finite(row.get("phi"), like.context.get("phi")),
        "fluid_viscosity_pa_s": _finite(
            row.get("fluid_viscosity_pa_s"), like.context.get("fluid_viscosity_pa_s")
        ),
        "branch_switch_rate_1_per_s": _finite(row.get("branch_switch_rate_1_per_s"), None),
    }
    return type(like)(d, like.extrapolation)


@dataclass
class LawEnsemble:
    """Laws to run besides the nominal one, and how their outputs make a band."""

    method: str
    laws: list
    steps: np.ndarray | None = None  # linearised: h_k per varied parameter
    covariance: np.ndarray | None = None  # linearised: S over the varied parameters
    weights: dict[str, float] = field(default_factory=dict)  # sampling: model -> weight
    counts: dict[str, int] = field(default_factory=dict)  # sampling: model -> draws

    def summarise(
        self,
        nominal: Mapping[str, np.ndarray],
        values: Mapping[str, np.ndarray],
        keys: Sequence[str],
    ) -> dict[str, np.ndarray]:
        """Band columns of ``keys`` from the laws' outputs ``values[key]`` (n_laws, ...)."""
        out: dict[str, np.ndarray] = {}
        for key in keys:
            y = np.asarray(values[key], dtype=float)
            if self.method == "sampling":
                q = np.nanquantile(y, QUANTILES, axis=0)
                for s, v in zip(SUFFIXES, q, strict=True):
                    out[f"{key}_{s}"] = v
                continue
            y0 = np.asarray(nominal[key], dtype=float)
            var = np.zeros_like(y0)
            if len(self.laws):
                jac = (y - y0[None]) / self.steps.reshape((-1,) + (1,) * y0.ndim)
                var = np.einsum("k...,kl,l...->...", jac, self.covariance, jac)
            sd = np.sqrt(np.maximum(var, 0.0))
            out[f"{key}_p05"], out[f"{key}_p50"] = y0 - Z95 * sd, y0.copy()
            out[f"{key}_p95"], out[f"{key}_sd"] = y0 + Z95 * sd, sd
        return out


def law_ensemble(
    law, unc: Mapping, field_name: str, models_csv: Path | None = None
) -> LawEnsemble | None:
    """The laws ``unc`` (workflow.uncertainty) asks for; None (with a RuntimeWarning naming
    ``field_name``) if the law carries no covariance."""
    if not has_covariance(law, field_name):
        return None
    if unc["method"] == "linearised":
        laws, steps, cov = perturbed_laws(law)
        return LawEnsemble("linearised", laws, steps, cov)
    weights = {law.model: 1.0}
    if unc["law_choice"] and models_csv is not None and Path(models_csv).is_file():
        weights = model_weights(Path(models_csv), law)
    models = {m: law if m == law.model else _model_law(models_csv, m, law) for m in weights}
    models = {m: v for m, v in models.items() if v is not None}
    total = sum(weights[m] for m in models)
    names = list(models)
    rng = np.random.default_rng(unc["seed"])
    n = rng.multinomial(unc["samples"], [weights[m] / total for m in names])
    laws: list = []
    for j, m in enumerate(names):
        laws += models[m].sample(int(n[j]), seed=unc["seed"] + j) if n[j] else []
    return LawEnsemble(
        "sampling",
        laws,
        weights={m: weights[m] / total for m in names},
        counts=dict(zip(names, (int(v) for v in n), strict=True)),
    )


def models_file(law_path: str | None) -> Path | None:
    """The fit's models.csv beside a law file (None for an inline law)."""
    return None if not isinstance(law_path, str) else Path(law_path).with_name("models.csv")
