"""The stress loop's stability on a rate-controlled flow curve (stf.run.controller_stability):
the slope s from imposed rates, gamma_r from a series of known correlation, the criterion."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from scipy.signal import lfilter

from stf.run.controller_stability import relaxation_strain, seed_relaxation, stability_table


def _rates(stresses: list[float], rates: list[float], rel_err: float = 0.01) -> pd.DataFrame:
    return pd.DataFrame(
        {
            "state": "frictional",
            "phi": 0.57,
            "shear_rate_1_per_s": rates,
            "shear_stress_pa": stresses,
            "shear_stress_err_pa": [rel_err * s for s in stresses],
        }
    )


def _relaxation(rates: list[float], gamma_r: float) -> pd.DataFrame:
    # a run's row holds the packing's phi in full (0.5700000000000002), the table 8 digits
    return seed_relaxation(
        [
            {
                "state": "frictional",
                "phi": 0.5700000000000002,
                "shear_rate_1_per_s": g,
                "relaxation_strain": gamma_r,
            }
            for g in rates
        ]
    )


def test_the_strain_of_an_exponential_correlation_is_recovered() -> None:
    # AR(1) sampled every 0.01 strain with correlation exp(-strain / 0.1): gamma_r = 0.1
    rng = np.random.default_rng(7)
    d_gamma, gamma_r = 0.01, 0.1
    r = math.exp(-d_gamma / gamma_r)
    found = []
    for _ in range(20):
        noise = rng.normal(size=20000) * math.sqrt(1.0 - r * r)
        x = lfilter([1.0], [1.0, -r], noise)
        strain = d_gamma * np.arange(x.size)
        found.append(relaxation_strain(strain, 5.0 + x, start_strain=1.0))
    assert np.mean(found) == pytest.approx(gamma_r, rel=0.1)


def test_a_falling_stress_gives_s_above_one_and_the_criterion_decides() -> None:
    rates = [10.0, 20.0, 40.0]
    # rising, then falling by 30 % as the rate doubles: s = 1 - ln 2 / ln 0.7 = 2.94
    table = _rates([100.0, 1000.0, 700.0], rates)
    s_expected = 1.0 - math.log(2.0) / math.log(0.7)
    slow = stability_table(table, _relaxation(rates, 0.5), controller_strain=0.1)
    fast = stability_table(table, _relaxation(rates, 0.05), controller_strain=0.1)
    rising, falling = slow.iloc[0], slow.iloc[1]
    assert rising["viscosity_slope_s"] == pytest.approx(1.0 - math.log(2.0) / math.log(10.0))
    assert bool(rising["loop_holds"]) and not bool(rising["stress_falls"])
    assert falling["viscosity_slope_s"] == pytest.approx(s_expected)
    assert bool(falling["stress_falls"])
    assert falling["critical_relaxation_strain"] == pytest.approx(0.1 * (s_expected - 1.0))
    # 0.5 > 0.194: the slow network holds the falling branch; 0.05 < 0.194: the loop leaves it
    assert bool(falling["loop_holds"]) and not bool(fast.iloc[1]["loop_holds"])


def test_a_fall_within_the_errors_is_not_called_falling() -> None:
    table = _rates([100.0, 98.0], [10.0, 20.0], rel_err=0.02)  # -2 % against 2.8 % combined
    row = stability_table(table, _relaxation([10.0, 20.0], 0.1), 0.1).iloc[0]
    assert not bool(row["stress_falls"])
    # ds = ln 2 / (ln 0.98)^2 x 0.0283
    assert row["viscosity_slope_s_err"] == pytest.approx(
        math.log(2.0) / math.log(0.98) ** 2 * math.hypot(0.02, 0.02)
    )


def test_the_seed_error_of_gamma_r_is_the_standard_error_of_the_seeds() -> None:
    runs = [
        {"state": "s", "phi": 0.57, "shear_rate_1_per_s": 10.0, "relaxation_strain": g}
        for g in (0.1, 0.2, 0.3)
    ]
    out = seed_relaxation(runs).iloc[0]
    assert out["relaxation_strain"] == pytest.approx(0.2)
    assert out["relaxation_strain_err"] == pytest.approx(0.1 / math.sqrt(3.0))


def test_a_window_of_too_few_samples_is_refused() -> None:
    with pytest.raises(ValueError, match="holds 2 samples"):
        relaxation_strain(np.array([0.0, 1.0, 2.0]), np.ones(3), start_strain=1.0)


def test_seeds_whose_packings_differ_in_the_last_bits_of_phi_are_one_point() -> None:
    runs = [
        {"state": "s", "phi": phi, "shear_rate_1_per_s": g, "relaxation_strain": 0.1}
        for phi in (0.57, 0.5700000000000002)
        for g in (10.0, 20.0)
    ]
    table = _rates([100.0, 150.0], [10.0, 20.0]).assign(state="s")
    out = stability_table(table, seed_relaxation(runs), 0.1)
    assert len(out) == 1 and out.iloc[0]["relaxation_strain"] == pytest.approx(0.1)
