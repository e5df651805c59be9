"""Data of the fit stage's tests: known laws plus Gaussian noise, in the micro tables' format,
and the default run's measured periodic table."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pandas as pd

from rheology.models import evaluate, relative_viscosity, stress_of_rate

PHI = 0.57
ETA_F = 0.05

TRUTH = {
    "quadratic": {"c0": 1.992, "c1": -0.0015, "c2": 4e-5},
    "power_law": {"K": 0.5, "n": 1.4},
    "cross": {"eta0": 2.0, "eta_inf": 20.0, "gd_c": 300.0, "m": 2.5},
    "carreau_yasuda": {"eta0": 2.0, "lam": 0.01, "a": 2.0, "n": 1.8},
}
# continuous thickening with repulsion-driven thinning at low stress
STRESS_TRUTH = {
    "A": 1.0,
    "phi_0": 0.66,
    "phi_mu": 0.59,
    "sigma_star": 300.0,
    "beta": 1.0,
    "delta": 0.04,
    "sigma_r": 10.0,
}
STUDY = {"model": "quadratic", "parameters": {"c0": 1.992, "c1": -0.0015, "c2": 4e-5}}

# The default run's results/micro/periodic/viscosity.csv (one seed, frictional and frictionless,
# phi = 0.57, six rates), the columns the fit reads, in its old format (seed, no control).
DEFAULT_COLUMNS = (
    "state,phi,seed,shear_rate_1_per_s,shear_stress_pa,shear_stress_err_pa,"
    "viscosity_pa_s,viscosity_err_pa_s,relative_viscosity,relative_viscosity_err\n"
)
DEFAULT_RUN = (
    DEFAULT_COLUMNS
    + """\
frictional,0.57,20261212,3,8.847817,0.39952798,2.9492723,0.13317599,58.985446,2.6635199
frictional,0.57,20261212,10,20.830637,0.63465655,2.0830637,0.063465655,41.661274,1.2693131
frictional,0.57,20261212,30,49.262504,0.96912581,1.6420835,0.032304194,32.841669,0.64608388
frictional,0.57,20261212,100,1396.5457,223.55914,13.965457,2.2355914,279.30915,44.711827
frictional,0.57,20261212,300,8300.6786,773.93249,27.668929,2.579775,553.37857,51.5955
frictional,0.57,20261212,1000,26750.322,1379.1795,26.750322,1.3791795,535.00644,27.58359
frictionless,0.57,20261212,3,8.80342,0.11730212,2.9344733,0.039100707,58.689467,0.78201413
frictionless,0.57,20261212,10,20.016161,0.40037092,2.0016161,0.040037092,40.032323,0.80074183
frictionless,0.57,20261212,30,50.555578,1.0318973,1.6851859,0.034396576,33.703719,0.68793152
frictionless,0.57,20261212,100,145.87797,3.8282004,1.4587797,0.038282004,29.175594,0.76564009
frictionless,0.57,20261212,300,423.65244,7.2375852,1.4121748,0.024125284,28.243496,0.48250568
frictionless,0.57,20261212,1000,1492.2528,43.335667,1.4922528,0.043335667,29.845056,0.86671333
"""
)


def new_format(df: pd.DataFrame, control: str) -> pd.DataFrame:
    """Old table -> the seed-averaged format: seeds (';'-joined), n_seeds, control."""
    df = df.copy()
    df["seeds"] = df.pop("seed").astype(str)
    df["n_seeds"] = 1
    df["control"] = control
    if control == "stress":
        df["imposed_shear_stress_pa"] = df["shear_stress_pa"]
    return df


def empty_stress_table(like: pd.DataFrame) -> pd.DataFrame:
    """A stress-controlled table with the columns of a new-format table and no rows."""
    return like.iloc[0:0].assign(control="stress", imposed_shear_stress_pa=0.0)


def default_run_tables(tmp_path: Path) -> tuple[Path, Path]:
    """The default run's table in the new format and an empty stress table, written."""
    tmp_path.mkdir(parents=True, exist_ok=True)
    rate = new_format(pd.read_csv(io.StringIO(DEFAULT_RUN)), "rate")
    paths = tmp_path / "viscosity.csv", tmp_path / "flow_curve_stress.csv"
    rate.to_csv(paths[0], index=False)
    empty_stress_table(rate).to_csv(paths[1], index=False)
    return paths


def synthetic(
    model: str,
    n: int = 14,
    rel_err: float = 0.03,
    seed: int = 3,
    gd_range: tuple[float, float] = (5.0, 2000.0),
):
    """Rates, noisy viscosities and their standard errors on the one-curve law ``TRUTH[model]``."""
    rng = np.random.default_rng(seed)
    gd = np.geomspace(*gd_range, n)
    eta = evaluate(model, gd, TRUTH[model], {})
    err = rel_err * eta
    return gd, eta + err * rng.standard_normal(n), err


def _row(state, phi, control, gd, eta, err, seed=1) -> dict:
    return dict(
        engine="lammps",
        geometry="periodic",
        state=state,
        phi=phi,
        seeds=f"{seed};{seed + 1}",
        n_seeds=2,
        control=control,
        shear_rate_1_per_s=gd,
        shear_stress_pa=eta * gd,
        shear_stress_err_pa=err * gd,
        viscosity_pa_s=eta,
        viscosity_err_pa_s=err,
        relative_viscosity=eta / ETA_F,
        relative_viscosity_err=err / ETA_F,
    )


def stress_law_tables(
    truth: dict = STRESS_TRUTH,
    phis: tuple[float, ...] = (0.53, 0.55, 0.57),
    stresses: np.ndarray | None = None,
    rates: np.ndarray | None = None,
    rel_err: float = 0.03,
    seed: int = 7,
    state: str = "frictional",
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(rate table, stress table) drawn from the stress law itself with ``rel_err`` noise:
    stress rows at ``stresses`` for every phi, rate rows at ``rates`` for every phi (lower
    branch)."""
    rng = np.random.default_rng(seed)
    stresses = np.geomspace(2.0, 3e4, 9) if stresses is None else stresses
    rates = np.geomspace(3.0, 1000.0, 6) if rates is None else rates
    rate_rows, stress_rows = [], []
    for phi in phis:
        eta = ETA_F * relative_viscosity(stresses, phi, truth)
        noisy = eta * (1.0 + rel_err * rng.standard_normal(eta.size))
        for s, e in zip(stresses, noisy, strict=True):
            row = _row(state, phi, "stress", s / e, e, rel_err * e)
            row["imposed_shear_stress_pa"] = s
            stress_rows.append(row)
        eta = stress_of_rate(rates, phi, truth, ETA_F) / rates
        noisy = eta * (1.0 + rel_err * rng.standard_normal(eta.size))
        rate_rows += [
            _row(state, phi, "rate", g, e, rel_err * e) for g, e in zip(rates, noisy, strict=True)
        ]
    return pd.DataFrame(rate_rows), pd.DataFrame(stress_rows)


def write_tables(tmp_path: Path, rate: pd.DataFrame, stress: pd.DataFrame) -> tuple[Path, Path]:
    paths = tmp_path / "viscosity.csv", tmp_path / "flow_curve_stress.csv"
    rate.to_csv(paths[0], index=False)
    stress.to_csv(paths[1], index=False)
    return paths
