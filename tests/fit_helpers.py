"""Synthetic flow curves for the fit stage's tests (known laws plus Gaussian noise)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from stf.viscosity_models import evaluate

PHI = 0.57
ETA_F = 0.05
CONTEXT = {"phi": PHI, "fluid_viscosity_pa_s": ETA_F}

TRUTH = {
    "quadratic": {"c0": 1.992, "c1": -0.0015, "c2": 4e-5},
    "power_law": {"K": 0.5, "n": 1.4},
    "cross": {"eta0": 2.0, "eta_inf": 20.0, "gd_c": 300.0, "m": 2.5},
    "carreau_yasuda": {"eta0": 2.0, "lam": 0.01, "a": 2.0, "n": 1.8},
    "wyart_cates": {"phi_0": 0.64, "phi_mu": 0.58, "sigma_star": 200.0},
}


def synthetic(
    model: str,
    n: int = 14,
    rel_err: float = 0.03,
    seed: int = 3,
    gd_range: tuple[float, float] = (5.0, 2000.0),
):
    """Rates, noisy viscosities and their standard errors on the law ``TRUTH[model]``."""
    rng = np.random.default_rng(seed)
    gd = np.geomspace(*gd_range, n)
    eta = evaluate(model, gd, TRUTH[model], CONTEXT)
    err = rel_err * eta
    return gd, eta + err * rng.standard_normal(n), err


def micro_table(model: str = "wyart_cates", **kw) -> pd.DataFrame:
    """Micro-stage columns: a frictional flow curve and a frictionless control."""
    gd, eta, err = synthetic(model, **kw)
    rows = []
    for state, factor in (("frictional", 1.0), ("frictionless", 0.0)):
        e = eta if factor else np.full_like(eta, 3.0)
        s = err if factor else np.full_like(err, 0.05)
        for g, v, dv in zip(gd, e, s, strict=True):
            rows.append(
                dict(
                    engine="lammps",
                    geometry="periodic",
                    state=state,
                    phi=PHI,
                    seed=1,
                    shear_rate_1_per_s=g,
                    reduced_shear_rate=1e-4 * g,
                    shear_stress_pa=v * g,
                    shear_stress_err_pa=dv * g,
                    viscosity_pa_s=v,
                    viscosity_err_pa_s=dv,
                    relative_viscosity=v / ETA_F,
                    relative_viscosity_err=dv / ETA_F,
                    stokes_number=0.01,
                    max_overlap=0.005,
                )
            )
    return pd.DataFrame(rows)
