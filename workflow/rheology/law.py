"""Load a fitted viscosity law (JSON written by ``stf-fit`` / the fit rule) as a callable eta(gd).

The plate model uses exactly::

    eta = rheology.law.load_law("results/fit/law.json")          # extrapolation from the JSON
    eta = rheology.law.law_from_dict({"model": "quadratic",
                                 "parameters": {"c0": 1.992, "c1": -0.0015, "c2": 4e-5}})
    eta(np.array([10.0, 300.0]))  # Pa s, gd in 1/s (its magnitude is used)

Law JSON keys (only ``model`` and ``parameters`` are required):

- ``model``: one of ``quadratic``, ``power_law``, ``cross``, ``carreau_yasuda``,
  ``wyart_cates_stress`` (formulas in :mod:`rheology.models`);
- ``parameters``: {name: value} in SI units; ``parameter_names``: their order in ``covariance``;
- ``covariance``: parameter covariance matrix (list of lists) or null;
- ``shear_rate_range_1_per_s``: [lo, hi], the rates of the fitted data; absent or null: no range;
- ``extrapolation``: ``clamp`` (eta(gd) = eta(lo) below lo and eta(hi) above hi, the default) or
  ``extrapolate`` (evaluate the formula anywhere); either way one INFO record of the
  ``rheology.law`` logger says so, once per process for each law (model, range, mode) and side
  (below, above), however many law objects (e.g. the plate's perturbed laws) and calls meet
  it: the plate's equivalent-linear iteration starts below the range in every run;
- ``phi``, ``fluid_viscosity_pa_s``: needed by ``wyart_cates_stress`` (the law is evaluated at
  this phi); ``branch_switch_rate_1_per_s``: below it the lowest, from it on the highest stress
  root of gd(sigma) = gd (absent or null: the lower branch to its end, then the jump up);
- provenance: ``data_sha256``, ``data_file``, ``state``, ``geometry``, scores (free-form).
"""

from __future__ import annotations

import json
import logging
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from rheology.models import MODEL_NAMES, SPECS, STRESS_MODEL, evaluate

EXTRAPOLATION_MODES = ("clamp", "extrapolate")

log = logging.getLogger(__name__)
#: (model, lo, hi, extrapolation, side) of every out-of-range use said in this process
_said_outside: set[tuple[str, float, float, str, str]] = set()


class ViscosityLaw:
    """Callable eta(gd) (Pa s, gd in 1/s) built from a law dictionary; see the module docstring."""

    def __init__(self, d: Mapping[str, Any], extrapolation: str | None = None) -> None:
        if not isinstance(d, Mapping):
            raise ValueError(f"a viscosity law must be a mapping, got {type(d).__name__}")
        model = d.get("model")
        if model not in SPECS:
            raise ValueError(f"law model {model!r} is unknown; known: {', '.join(MODEL_NAMES)}")
        params = d.get("parameters")
        if not isinstance(params, Mapping):
            raise ValueError("law has no 'parameters' mapping")
        names = SPECS[model].parameter_names
        missing = [n for n in names if n not in params]
        if missing:
            raise ValueError(f"law {model!r} lacks parameter(s): {', '.join(missing)}")
        self.model: str = model
        self.parameters: dict[str, float] = {n: float(params[n]) for n in names}
        bad = [n for n, v in self.parameters.items() if not np.isfinite(v)]
        if bad:
            raise ValueError(f"law {model!r} has non-finite parameter(s): {', '.join(bad)}")
        self.parameter_names: list[str] = list(d.get("parameter_names") or names)
        cov = d.get("covariance")
        self.covariance: np.ndarray | None = None if cov is None else np.asarray(cov, dtype=float)
        rng = d.get("shear_rate_range_1_per_s")
        if rng is not None:
            lo, hi = (float(rng[0]), float(rng[1]))
            if not (0.0 <= lo <= hi):
                raise ValueError(f"law shear_rate_range_1_per_s = {list(rng)} is not 0 <= lo <= hi")
            self.shear_rate_range: tuple[float, float] | None = (lo, hi)
        else:
            self.shear_rate_range = None
        mode = extrapolation or d.get("extrapolation") or "clamp"
        if mode not in EXTRAPOLATION_MODES:
            raise ValueError(f"extrapolation must be one of {EXTRAPOLATION_MODES}, got {mode!r}")
        self.extrapolation: str = mode
        switch = d.get("branch_switch_rate_1_per_s")
        self.context: dict[str, Any] = {
            "phi": d.get("phi"),
            "fluid_viscosity_pa_s": d.get("fluid_viscosity_pa_s"),
            "branch_switch_rate_1_per_s": None if switch is None else float(switch),
        }
        if model == STRESS_MODEL:
            for key in ("phi", "fluid_viscosity_pa_s"):
                if self.context[key] is None:
                    raise ValueError(f"law {STRESS_MODEL!r} needs {key!r}")
            p = self.parameters
            if min(p["A"], p["sigma_star"], p["beta"], p["sigma_r"]) <= 0 or p["delta"] < 0:
                raise ValueError(
                    f"law {STRESS_MODEL!r} needs A, sigma_star, beta, sigma_r > 0 and delta >= 0"
                )
        self.metadata: dict[str, Any] = dict(d)

    def formula(self, gd: np.ndarray) -> np.ndarray:
        """The bare formula, no range handling."""
        return evaluate(self.model, gd, self.parameters, self.context)

    def __call__(self, gd: Any) -> Any:
        """eta(|gd|) in Pa s; a float for a scalar, an array of the same shape otherwise."""
        arr = np.abs(np.asarray(gd, dtype=float))
        if np.any(np.isnan(arr)):
            raise ValueError("shear rate contains NaN")
        if self.shear_rate_range is not None:
            lo, hi = self.shear_rate_range
            self._say_outside(arr[arr < lo], "below")
            self._say_outside(arr[arr > hi], "above")
            if self.extrapolation == "clamp":
                arr = np.clip(arr, lo, hi)
        eta = self.formula(arr)
        return float(eta) if np.ndim(eta) == 0 else eta

    def _say_outside(self, rates: np.ndarray, side: str) -> None:
        """Log (INFO, once per process for this model, range, mode and side) that ``rates``
        lie ``side`` the fitted range."""
        lo, hi = self.shear_rate_range
        key = (self.model, lo, hi, self.extrapolation, side)
        if rates.size == 0 or key in _said_outside:
            return
        _said_outside.add(key)
        what = (
            f"eta at {lo if side == 'below' else hi:g} 1/s used there"
            if self.extrapolation == "clamp"
            else "the formula extrapolated"
        )
        log.info(
            "viscosity law %r evaluated %s its fitted range [%g, %g] 1/s (e.g. %g 1/s): %s "
            "(said once)",
            self.model,
            side,
            lo,
            hi,
            float(rates.flat[0]),
            what,
        )

    def to_dict(self) -> dict[str, Any]:
        """The law as a JSON-ready dictionary (round-trips through :func:`law_from_dict`)."""
        d = dict(self.metadata)
        d.update(
            model=self.model,
            parameters=dict(self.parameters),
            parameter_names=list(self.parameter_names),
            covariance=None if self.covariance is None else self.covariance.tolist(),
            shear_rate_range_1_per_s=None
            if self.shear_rate_range is None
            else list(self.shear_rate_range),
            extrapolation=self.extrapolation,
        )
        return d

    def sample(self, n: int, seed: int = 0, extrapolation: str | None = None) -> list[ViscosityLaw]:
        """``n`` laws with parameters drawn from N(parameters, covariance), for error bands.

        Draws whose formula is invalid (for example phi >= phi_0) are redrawn, up to 100 n tries.
        """
        if self.covariance is None:
            raise ValueError("law has no covariance to sample from")
        rng = np.random.default_rng(seed)
        names = self.parameter_names
        mean = np.array([self.parameters[k] for k in names])
        laws: list[ViscosityLaw] = []
        for _ in range(100 * n):
            if len(laws) == n:
                break
            draw = rng.multivariate_normal(mean, self.covariance, method="eigh")
            d = self.to_dict()
            d["parameters"] = {**self.parameters, **dict(zip(names, draw.tolist(), strict=True))}
            try:
                law = ViscosityLaw(d, extrapolation)
                lo, hi = self.shear_rate_range or (1.0, 1.0)
                law.formula(np.array([max(lo, 1e-12), hi]))
            except ValueError:
                continue
            laws.append(law)
        return laws

    def __repr__(self) -> str:
        p = ", ".join(f"{k}={v:.6g}" for k, v in self.parameters.items())
        return (
            f"ViscosityLaw({self.model}: {p}; range={self.shear_rate_range}, {self.extrapolation})"
        )


def law_from_dict(d: Mapping[str, Any], extrapolation: str | None = None) -> ViscosityLaw:
    """Callable eta(gd) from a law dictionary (an inline dict may omit range and covariance)."""
    return ViscosityLaw(d, extrapolation)


def read_law_json(path: str | Path, build: Callable[[Any], Any]) -> Any:
    """``build(d)`` of the dictionary a law JSON file holds; ValueError naming the file."""
    path = Path(path)
    try:
        d = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not a JSON law file ({exc})") from exc
    try:
        return build(d)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from exc


def load_law(path: str | Path, extrapolation: str | None = None) -> ViscosityLaw:
    """Callable eta(gd) from a law JSON file; ``extrapolation`` overrides the file's mode."""
    return read_law_json(path, lambda d: ViscosityLaw(d, extrapolation))
