"""The Cox-Merz table (stf.run.cox_merz): oscillatory viscosities against the steady viscosity
at the peak rate, on synthetic tables with known answers (no LAMMPS)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from stf.run.cox_merz import COX_MERZ_COLUMNS, cox_merz_table, interpolate_log

K, N = 3.0, 0.4  # a power-law fluid eta = K gd^(N - 1): a straight line in (ln gd, ln eta)


def steady(rates, state="frictional", phi=0.57, rel_err=0.05) -> pd.DataFrame:
    eta = K * np.asarray(rates, float) ** (N - 1)
    return pd.DataFrame(
        {
            "state": state,
            "phi": phi,
            "shear_rate_1_per_s": rates,
            "viscosity_pa_s": eta,
            "viscosity_err_pa_s": rel_err * eta,
            "stationary": True,
            "n_particles": 500,
        }
    )


def oscillation(frequency_hz: float, gamma0: float, eta_abs: float, phase: float) -> dict:
    """A row whose |eta*| is ``eta_abs`` and whose G''/|G*| is cos(``phase``)."""
    omega = 2 * math.pi * frequency_hz
    g_abs = eta_abs * omega
    return {
        "state": "frictional",
        "phi": 0.5700000000000002,  # a packing's phi: the join rounds it
        "n_particles": 100,
        "frequency_hz": frequency_hz,
        "strain_amplitude": gamma0,
        "peak_rate_1_per_s": gamma0 * omega,
        "storage_modulus_pa": g_abs * math.sin(phase),
        "storage_modulus_err_pa": 0.0,
        "loss_modulus_pa": g_abs * math.cos(phase),
        "loss_modulus_err_pa": 0.02 * g_abs * math.cos(phase),
        "dynamic_viscosity_pa_s": eta_abs * math.cos(phase),
        "dynamic_viscosity_err_pa_s": 0.02 * eta_abs * math.cos(phase),
        "stationary": True,
    }


def test_a_fluid_that_obeys_the_rule_gives_one_and_the_bracket_is_reported() -> None:
    """|eta*| = eta(gamma0 omega) on a power law: ratio 1 to 1e-12 at a peak rate between
    steady points (log-log interpolation is exact there), eta'/eta = cos(phase); the bracketing
    rates are the neighbours; the ratio's error combines 5 % and 2 % in quadrature."""
    rates = [1.0, 10.0, 100.0, 1000.0]
    peak = 2 * math.pi * 100.0 * 0.05  # 31.4 1/s, between 10 and 100
    row = oscillation(100.0, 0.05, K * peak ** (N - 1), phase=0.3)
    table = cox_merz_table(pd.DataFrame([row]), steady(rates))
    assert list(table.columns) == COX_MERZ_COLUMNS
    r = table.iloc[0]
    assert abs(r.complex_over_steady - 1.0) < 1e-12
    assert abs(r.dynamic_over_steady - math.cos(0.3)) < 1e-12
    assert (r.steady_rate_low_1_per_s, r.steady_rate_high_1_per_s) == (10.0, 100.0)
    assert (r.n_particles, r.steady_n_particles) == (100, 500)  # both cells' sizes
    assert abs(r.steady_viscosity_err_pa_s / r.steady_viscosity_pa_s - 0.05) < 1e-12
    assert abs(r.dynamic_over_steady_err / r.dynamic_over_steady - math.hypot(0.02, 0.05)) < 1e-9


def test_no_steady_value_outside_the_steady_range_or_for_another_state() -> None:
    rates = [10.0, 100.0]
    rows = [oscillation(1000.0, 1.0, 1.0, 0.1), oscillation(1.0, 0.01, 1.0, 0.1)]  # 6283, 0.06
    table = cox_merz_table(pd.DataFrame(rows), steady(rates, state="frictionless"))
    assert table["steady_viscosity_pa_s"].isna().all()
    assert table["complex_over_steady"].isna().all()
    table = cox_merz_table(pd.DataFrame(rows), steady(rates))
    assert table["steady_viscosity_pa_s"].isna().all()  # 6283 and 0.063 1/s: outside [10, 100]


def test_stress_rows_count_only_when_held_and_stationary() -> None:
    """A stress row at 30 1/s narrows the bracket if it held its stress and is stationary; one
    that did not is ignored (its viscosity here is 10x off the curve), as is a rate row that is
    not stationary."""
    rates = steady([10.0, 35.0, 100.0]).assign(stationary=[True, False, True])
    peak = 2 * math.pi * 10.0 * 0.5  # 31.4 1/s
    stress = steady([30.0, 40.0]).assign(stress_held=[True, False], stationary=[True, True])
    stress.loc[1, "viscosity_pa_s"] *= 10.0
    table = cox_merz_table(pd.DataFrame([oscillation(10.0, 0.5, 1.0, 0.0)]), rates, stress)
    r = table.iloc[0]
    assert (r.steady_rate_low_1_per_s, r.steady_rate_high_1_per_s) == (30.0, 100.0)
    assert abs(r.steady_viscosity_pa_s / (K * peak ** (N - 1)) - 1.0) < 1e-12


def test_interpolation_is_linear_in_log_log_and_exact_at_the_points() -> None:
    rates = np.array([1.0, 100.0])
    values = np.array([2.0, 8.0])
    assert abs(interpolate_log(rates, values, 0.1 * values, 10.0)[0] - 4.0) < 1e-12  # half way
    np.testing.assert_allclose(interpolate_log(rates, values, 0.1 * values, 100.0)[:2], (8, 0.8))
    assert all(math.isnan(v) for v in interpolate_log(rates, values, values, 0.5))


def test_points_at_one_rate_are_averaged_and_a_zero_eta_prime_is_a_zero_ratio() -> None:
    """Two steady rows at 10 1/s (viscosities 1 and 3) act as one point of 2; eta' = 0 gives
    eta'/eta = 0 with the error err / eta; an unknown steady error stays unknown."""
    rates = pd.DataFrame(
        {
            "state": "frictional",
            "phi": 0.57,
            "shear_rate_1_per_s": [10.0, 10.0, 100.0],
            "viscosity_pa_s": [1.0, 3.0, 2.0],
            "viscosity_err_pa_s": [0.1, 0.1, np.nan],
            "stationary": True,
            "n_particles": 500,
        }  # fmt: skip
    )
    row = oscillation(10.0 / (2 * math.pi), 1.0, 1.0, math.pi / 2)  # peak rate 10 1/s
    row.update(dynamic_viscosity_pa_s=0.0, dynamic_viscosity_err_pa_s=0.5)
    r = cox_merz_table(pd.DataFrame([row]), rates).iloc[0]
    assert r.steady_viscosity_pa_s == 2.0 and abs(r.steady_viscosity_err_pa_s - 0.1) < 1e-12
    assert r.dynamic_over_steady == 0.0 and abs(r.dynamic_over_steady_err - 0.25) < 1e-12
    row.update(strain_amplitude=5.0, peak_rate_1_per_s=50.0)
    r = cox_merz_table(pd.DataFrame([row]), rates).iloc[0]
    assert math.isnan(r.steady_viscosity_err_pa_s) and r.steady_viscosity_pa_s > 0
