"""The onset stress of a stress-controlled flow curve, defined without a fitted law.

The midpoint onset sigma_mid of one (state, phi) curve is the imposed stress at which
ln eta_r first reaches the mean of its values at the lowest and the highest imposed stress
(linear interpolation in ln sigma between the neighbouring rows): the stress where half the
thickening, in the logarithm, has happened. It is measured in Pa and in the row's stress unit
F0 / a^2 (the ``reduced_stress`` column), so curves of different repulsions compare directly:
if the onset is set by the force scale alone (sigma* ~ F0 / a^2, Mari, Seto, Morris & Denn,
J. Rheol. 58, 1693, 2014) the reduced midpoint onsets coincide.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

#: columns of :func:`midpoint_onsets`
ONSET_COLUMNS = [
    "state",
    "phi",
    "onset_stress_pa",
    "onset_reduced_stress",
    "relative_viscosity_low",
    "relative_viscosity_high",
    "repulsion_force_n",
    "repulsion_length_m",
    "n_stresses",
]


def midpoint_crossing(stress: np.ndarray, eta: np.ndarray) -> float:
    """The stress at which ln ``eta`` first reaches the mean of its first and last values
    (``stress`` increasing); NaN if the curve does not thicken (last <= first) or holds a
    non-finite value."""
    if not (np.all(np.isfinite(eta)) and np.all(eta > 0.0)):
        return math.nan
    ln_s, ln_e = np.log(stress), np.log(eta)
    target = 0.5 * (ln_e[0] + ln_e[-1])
    if ln_e[-1] <= ln_e[0]:
        return math.nan
    k = int(np.argmax(ln_e >= target))  # first row at or above the target (k >= 1)
    t = (target - ln_e[k - 1]) / (ln_e[k] - ln_e[k - 1])
    return float(math.exp(ln_s[k - 1] + t * (ln_s[k] - ln_s[k - 1])))


def midpoint_onsets(table: pd.DataFrame) -> pd.DataFrame:
    """One row per (state, phi) of a seed-averaged stress-controlled table (every row, flagged
    or not: near the onset the flagged rows are the transition)."""
    rows = []
    for (state, phi), group in table.groupby(["state", "phi"], sort=True):
        group = group.sort_values("imposed_shear_stress_pa")
        if len(group) < 3:
            raise ValueError(
                f"state {state} at phi {phi:g} has {len(group)} stress rows: the midpoint onset "
                "needs at least 3"
            )
        eta = group["relative_viscosity"].to_numpy(float)
        onset = midpoint_crossing(group["imposed_shear_stress_pa"].to_numpy(float), eta)
        unit = float((group["shear_stress_pa"] / group["reduced_stress"]).median())  # F0 / a^2
        rows.append(
            {
                "state": state,
                "phi": phi,
                "onset_stress_pa": onset,
                "onset_reduced_stress": onset / unit,
                "relative_viscosity_low": eta[0],
                "relative_viscosity_high": eta[-1],
                "repulsion_force_n": float(group["repulsion_force_n"].iloc[0]),
                "repulsion_length_m": float(group["repulsion_length_m"].iloc[0]),
                "n_stresses": len(group),
            }
        )
    return pd.DataFrame(rows, columns=ONSET_COLUMNS)
