"""Plate figures: loss-factor row, uncertainty bands, windowed labels, design map."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from workflow_helpers import figure_data, series  # noqa: E402

from stf import plate_figures  # noqa: E402


def _response(scale: float) -> pd.DataFrame:
    f = np.geomspace(100.0, 2e4, 6)
    return pd.DataFrame(
        {
            "frequency_hz": f,
            "response_per_power_m_per_w": scale / f,
            "response_per_power_m_per_w_p05": 0.9 * scale / f,
            "response_per_power_m_per_w_p95": 1.1 * scale / f,
            "dissipated_fraction_x0p5m": 1e-3 * np.ones_like(f),
            "flexural_loss_factor": 2e-4 * scale * np.ones_like(f),
            "load_amplitude_n_per_m": np.ones_like(f),
        }
    )


def test_plate_response_figure_has_loss_factor_row_bands_and_window():
    fig = plate_figures.plate_response_figure({"unit": {"a": _response(1.0), "b": _response(2.0)}})
    data = figure_data(fig)
    assert sorted(data["panel"].unique()) == [0, 1, 2]
    eta = series(data, "b", "line")
    np.testing.assert_allclose(eta[eta["panel"] == 1]["y"], 4e-4)  # the loss-factor row
    n = _response(1.0)["frequency_hz"].size
    bands = data[(data["panel"] == 0) & (data["kind"] == "band")]
    ratio = bands["y"] * bands["x"]  # the band edges are 0.9 and 1.1 x scale / f
    for scale in (1.0, 2.0):  # one lo-hi band per case
        for edge in (0.9, 1.1):
            assert np.isclose(ratio, edge * scale, rtol=1e-8).sum() >= n
    labels = set(data[data["panel"] == 2]["y_label"])
    assert labels == {"fraction of input power\ndissipated within |x| <= 0.5 m"}
    assert plate_figures.window_label("dissipated_fraction_x0p25m") == "|x| <= 0.25 m"


def test_design_map_figure_plots_against_added_mass_and_marks_the_best():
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
    energy = "blast_dissipated_energy_t5ms_j_per_m"
    table = pd.DataFrame(
        {
            "layer_material": "steel",
            "film_thickness_m": [1e-6, 1e-6, 1e-6, 1e-3, 1e-3, 1e-3],
            "fluid": ["stf", "newtonian", "polymer"] * 2,
            "frequency_hz": 1000.0,
            "added_mass_kg_m2": [0.007, 0.007, 0.004, 7.0, 7.0, 4.0],
            "c_eq_pa_s_per_m": [1e7, 2e6, 3e7, 4e3, 2e3, 3e4],
            "loss_factor": [0.5, 0.2, 0.6, 4e-4, 2e-4, 1e-2],
            "loss_factor_p05": [0.4, np.nan, np.nan, 3e-4, np.nan, np.nan],
            "loss_factor_p95": [0.6, np.nan, np.nan, 5e-4, np.nan, np.nan],
            "blast_dissipated_energy_t1ms_j_per_m": [100.0, 10.0, 300.0, 1.0, 0.1, 30.0],
            energy: [200.0, 20.0, 400.0, 2.0, 0.2, 60.0],
            "blast_peak_deflection_top_m": [5e-3, 6e-3, 3e-3, 6e-3, 6e-3, 5.9e-3],
        }
    )
    assert plate_figures.blast_energy_column(table) == energy  # the latest reported time
    data = figure_data(plate_figures.design_map_figure(table, sweep))
    loss = data[data["panel"] == 0]
    stf = loss[(loss["series"] == "steel: stf") & (loss["kind"] == "line")]
    np.testing.assert_allclose(stf[["x", "y"]], [[0.007, 0.5], [7.0, 4e-4]])  # vs mass
    bars = loss[loss["kind"] == "segment"]  # the STF rows' 5-95 % bars
    np.testing.assert_allclose(
        bars[["x", "y"]], [[0.007, 0.4], [0.007, 0.6], [7.0, 3e-4], [7.0, 5e-4]]
    )
    best = "best: steel polymer 1 um (0.004 kg/m^2)"  # most damping, energy; least deflection
    for p in (0, 1, 2):
        assert set(data[data["panel"] == p]["title"]) == {best}
    energy_line = data[(data["panel"] == 1) & (data["series"] == "steel: newtonian")]
    np.testing.assert_allclose(energy_line["y"], [20.0, 0.2])
    assert set(loss["x_label"]) == {"added mass of the films (kg/m^2)"}
    curve = series(data, "steel: viscous film", "line")
    np.testing.assert_allclose(curve["y"], sweep["loss_factor"])


def test_design_map_figure_draws_the_oscillatory_film_law_apart():
    """Rows of film_law = oscillatory (stf only, no blast columns) are their own series in the
    loss-factor panel and the C panel, not in the blast panels; the steady STF series keeps
    only the steady rows."""
    c = np.geomspace(1e4, 1e10, 3)
    sweep = pd.DataFrame({"layer_material": "steel", "frequency_hz": 1000.0, "c_pa_s_per_m": c,
                          "loss_factor": 1e-3, "c_impedance_estimate_pa_s_per_m": 1e7,
                          "is_optimum": [False, True, False]})  # fmt: skip
    energy = "blast_dissipated_energy_t5ms_j_per_m"
    table = pd.DataFrame(
        {
            "layer_material": "steel",
            "film_thickness_m": [1e-4, 1e-4, 1e-4, 1e-4],
            "fluid": ["stf", "newtonian", "polymer", "stf"],
            "film_law": ["steady", "steady", "steady", "oscillatory"],
            "frequency_hz": 1000.0,
            "added_mass_kg_m2": [0.3, 0.3, 0.2, 0.3],
            "c_eq_pa_s_per_m": [1e5, 2e4, 3e6, 5e4],
            "loss_factor": [0.02, 0.01, 0.001, 0.05],
            energy: [20.0, 2.0, 40.0, np.nan],
            "blast_peak_deflection_top_m": [5e-3, 6e-3, 3e-3, np.nan],
        }
    )
    data = figure_data(plate_figures.design_map_figure(table, sweep))
    osc = "steel: stf, oscillatory law"
    line = data[(data["panel"] == 0) & (data["series"] == osc) & (data["kind"] == "line")]
    np.testing.assert_allclose(line[["x", "y"]], [[0.3, 0.05]])
    best = "best: steel stf, oscillatory law 100 um (0.3 kg/m^2)"  # named with its law
    assert set(data[data["panel"] == 0]["title"]) == {best}
    steady = data[(data["panel"] == 0) & (data["series"] == "steel: stf")]
    np.testing.assert_allclose(steady[steady["kind"] == "line"][["x", "y"]], [[0.3, 0.02]])
    assert osc not in set(data[data["panel"].isin([1, 2])]["series"])
    marks = data[(data["panel"] == 3) & (data["series"] == osc + " films")]
    np.testing.assert_allclose(marks[["x", "y"]], [[5e4, 0.05]])
