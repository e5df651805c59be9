"""The midpoint onset of a stress-controlled flow curve (stf.onset_stress)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from stf.onset_stress import midpoint_crossing, midpoint_onsets


def _curve(state: str, unit_pa: float, sigma_star_pa: float) -> pd.DataFrame:
    # Wyart-Cates-like: eta rises from 40 to 400 with f = 1 - exp(-sigma / sigma*)
    stress = np.geomspace(10.0, 1.0e4, 25) * unit_pa / 2000.0  # the same grid in F0/a^2
    eta = 40.0 * np.exp(math.log(10.0) * (1.0 - np.exp(-stress / sigma_star_pa)))
    return pd.DataFrame(
        {
            "state": state,
            "phi": 0.57,
            "imposed_shear_stress_pa": stress,
            "shear_stress_pa": stress,
            "reduced_stress": stress / unit_pa,
            "relative_viscosity": eta,
            "repulsion_force_n": unit_pa * 1e-14,
            "repulsion_length_m": 5e-9,
        }
    )


def test_the_crossing_of_a_known_curve() -> None:
    # ln eta linear in ln sigma from ln 10 to ln 1000: the midpoint of ln eta is at 100 Pa
    stress = np.array([10.0, 50.0, 200.0, 1000.0])
    eta = stress / 10.0
    assert midpoint_crossing(stress, eta) == pytest.approx(100.0)
    assert math.isnan(midpoint_crossing(stress, eta[::-1]))  # thinning: no onset


def test_onsets_set_by_the_force_scale_coincide_in_reduced_units() -> None:
    # two repulsions, the second twice as strong, sigma* = 0.05 F0/a^2 in both
    table = pd.concat([_curve("weak", 2000.0, 100.0), _curve("strong", 4000.0, 200.0)])
    out = midpoint_onsets(table).set_index("state")
    # the midpoint of ln eta is reached where f is the mean of f at 10 Pa and at 10 kPa
    f_mid = 0.5 * ((1.0 - math.exp(-0.1)) + (1.0 - math.exp(-100.0)))
    expected = -math.log(1.0 - f_mid) * 100.0  # 79.4 Pa
    assert out.loc["weak", "onset_stress_pa"] == pytest.approx(expected, rel=0.01)
    assert out.loc["strong", "onset_stress_pa"] == pytest.approx(
        2 * out.loc["weak", "onset_stress_pa"]
    )
    assert out.loc["strong", "onset_reduced_stress"] == pytest.approx(
        out.loc["weak", "onset_reduced_stress"]
    )


def test_a_curve_of_two_stresses_is_refused() -> None:
    with pytest.raises(ValueError, match="has 2 stress rows"):
        midpoint_onsets(_curve("s", 2000.0, 100.0).iloc[:2])


def test_a_curve_with_a_missing_viscosity_has_no_onset() -> None:
    stress = np.array([10.0, 50.0, 200.0, 1000.0])
    assert math.isnan(midpoint_crossing(stress, np.array([1.0, np.nan, 20.0, 100.0])))
