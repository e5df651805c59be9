"""Plate figures: loss-factor row, uncertainty bands, windowed labels, design map."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from stf import plotting  # noqa: E402


def _response(scale: float) -> pd.DataFrame:
    f = np.geomspace(100.0, 2e4, 6)
    return pd.DataFrame(
        {
            "frequency_hz": f,
            "response_per_power_m_per_w": scale / f,
            "response_per_power_m_per_w_lo": 0.9 * scale / f,
            "response_per_power_m_per_w_hi": 1.1 * scale / f,
            "dissipated_fraction_x0p5m": 1e-3 * np.ones_like(f),
            "flexural_loss_factor": 2e-4 * scale * np.ones_like(f),
            "load_amplitude_n_per_m": np.ones_like(f),
        }
    )


def test_plate_response_figure_has_loss_factor_row_bands_and_window():
    fig = plotting.plate_response_figure({"unit": {"a": _response(1.0), "b": _response(2.0)}})
    axes = fig.axes
    assert len(axes) == 3
    eta = axes[1].get_lines()[1].get_ydata()
    np.testing.assert_allclose(eta, 4e-4)
    assert len(axes[0].collections) == 2  # one band per case
    assert "|x| <= 0.5 m" in axes[2].get_ylabel()
    assert plotting.window_label("dissipated_fraction_x0p25m") == "|x| <= 0.25 m"


def test_design_map_figure_draws_sweep_optimum_and_estimate():
    c = np.geomspace(1e4, 1e10, 7)
    sweep = pd.DataFrame(
        {
            "layer_material": "steel",
            "frequency_hz": 1000.0,
            "c_pa_s_per_m": c,
            "loss_factor": 1.0 / (c / 1e7 + 1e7 / c),
            "c_impedance_estimate_pa_s_per_m": 1.4e7,
            "is_optimum": c == 1e7,
        }
    )
    table = pd.DataFrame(
        {
            "layer_material": "steel",
            "film_thickness_m": [1e-6, 1e-6, 1e-3, 1e-3],
            "fluid": ["stf", "newtonian", "stf", "newtonian"],
            "frequency_hz": 1000.0,
            "c_eq_pa_s_per_m": [1e7, 2e6, 4e3, 2e3],
            "loss_factor": [0.5, 0.2, 4e-4, 2e-4],
            "blast_absorbed_fraction": [0.5, 0.1, 3e-4, 2e-4],
            "blast_absorbed_fraction_lo": [0.4, np.nan, 2e-4, np.nan],
            "blast_absorbed_fraction_hi": [0.6, np.nan, 4e-4, np.nan],
            "blast_window_half_width_m": 0.5,
            "blast_window_s": 0.01,
        }
    )
    fig = plotting.design_map_figure(table, sweep)
    ax_c, ax_b = fig.axes
    np.testing.assert_allclose(ax_c.get_lines()[0].get_ydata(), sweep["loss_factor"])
    assert ax_c.get_lines()[1].get_xdata()[0] == 1e7  # the optimum marker
    assert ax_c.get_lines()[2].get_xdata()[0] == 1.4e7  # the impedance estimate
    assert "|x| <= 0.5 m, t <= 10 ms" in ax_b.get_ylabel()
    stf = ax_b.get_lines()[0]
    np.testing.assert_allclose(stf.get_ydata(), [0.5, 3e-4])
    band = ax_b.collections[0].get_segments()  # the STF rows' lo-hi bars
    np.testing.assert_allclose([seg[:, 1] for seg in band], [[0.4, 0.6], [2e-4, 4e-4]])
