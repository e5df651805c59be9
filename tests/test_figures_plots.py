"""Figure functions of stf.plotting on small synthetic tables with the stages' columns.

Checks what a wrong figure would get wrong (the plotted numbers, the window, the colour of a
particle) and that the same tables give byte-identical PNG and SVG files.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from workflow_helpers import comparison_law, figure_data, series

from stf import micro_figures, onset_figures, oscillatory_figures, plate_figures, plotting

ETA_F = 0.05
STUDY = comparison_law()  # the default run's rmm.workflow.comparison_law


# ---- synthetic tables (the producers' announced columns) -------------------------------------
def viscosity_table(geometry: str, factor: float = 1.0) -> pd.DataFrame:
    gd = np.array([1.0, 10.0, 100.0, 1000.0])
    eta = factor * (1.992 - 0.0015 * gd + 4e-5 * gd**2)
    return pd.DataFrame(
        {
            "engine": "lammps",
            "geometry": geometry,
            "state": "production",
            "shear_rate_1_per_s": gd,
            "viscosity_pa_s": eta,
            "viscosity_err_pa_s": 0.05 * eta,
            "strain_start": 1.0,
            "strain_end": 4.0,
        }
    )


def crosscheck_table() -> pd.DataFrame:
    return pd.DataFrame(
        {
            "state": ["frictionless", "frictionless", "frictional", "frictional"],
            "shear_rate_1_per_s": [10.0, 1000.0, 10.0, 1000.0],
            "eta_r_lammps_matched": [20.0, 21.0, 30.0, 60.0],
            "eta_r_lammps_matched_err": [1.0, 1.0, 2.0, 3.0],
            "eta_r_yade": [21.0, 20.0, 31.0, 58.0],
            "eta_r_yade_err": [1.0, 1.0, 2.0, 3.0],
        }
    )


def models_table() -> pd.DataFrame:
    rows = [
        ("quadratic", True, True, {"c0": 1.992, "c1": -0.0015, "c2": 4e-5}),
        ("power_law", True, False, {"K": 2.0, "n": 1.1}),
        ("cross", False, False, {"eta0": 1.0, "eta_inf": 1.0, "gd_c": 1.0, "m": 1.0}),
    ]
    return pd.DataFrame(
        {
            "model": [r[0] for r in rows],
            "converged": [r[1] for r in rows],
            "selected": [r[2] for r in rows],
            "parameters_json": [json.dumps(r[3]) for r in rows],
        }
    )


LAW = {
    "model": "quadratic",
    "parameters": {"c0": 1.992, "c1": -0.0015, "c2": 4e-5},
    "shear_rate_range_1_per_s": [1.0, 1000.0],
}


def rmm_table(scale: float) -> pd.DataFrame:
    f = np.geomspace(100.0, 20000.0, 12)
    return pd.DataFrame(
        {
            "frequency_hz": f,
            "uz_top_abs_m": scale * 1e-9 / f,
            "input_power_w_per_m": 1e-3 * np.ones_like(f),
            "response_per_power_m_per_w": scale * 1e-6 / f,
            "dissipated_fraction": 0.1 * scale * np.ones_like(f),
        }
    )


def blast_table(scale: float) -> pd.DataFrame:
    t = np.linspace(0.0, 5e-3, 50)
    return pd.DataFrame(
        {
            "time_s": t,
            "pressure_pa": 1e5 * np.exp(-t / 1e-3),
            "uz_top_m": scale * 1e-5 * np.sin(2e3 * t),
            "absorbed_energy_j_per_m": scale * (1 - np.exp(-t / 1e-3)),
            "input_energy_j_per_m": 2.0 * (1 - np.exp(-t / 1e-3)),
        }
    )


BLAST_SUMMARY = {
    "input_energy_j_per_m": 2.0,
    "absorbed_energy_total_j_per_m": 0.5,
    "absorbed_fraction": 0.25,
}


def series_table(mean: float) -> pd.DataFrame:
    strain = np.linspace(0.0, 4.0, 81)
    stress = mean * (1 - np.exp(-strain / 0.3)) + 0.01 * np.sin(7 * strain)
    return pd.DataFrame({"step": np.arange(81), "strain": strain, "shear_stress_pa": stress})


def stress_table() -> pd.DataFrame:
    """Two solid fractions, four imposed stresses; the denser one thickens (its rate grows less
    than the stress) and its last point is not stationary."""
    tau = np.array([30.0, 100.0, 300.0, 1000.0])
    rows = []
    for phi, slope in ((0.57, 1.0), (0.58, 0.5)):
        gd = 10.0 * (tau / 30.0) ** slope
        rows.append(pd.DataFrame({"state": "frictional", "phi": phi, "imposed_shear_stress_pa": tau,
                                  "shear_rate_1_per_s": gd, "shear_rate_err_1_per_s": 0.05 * gd,
                                  "shear_rate_rel_std": [0.05, 0.1, 0.4, 0.8],
                                  "stationary": [True, True, True, phi < 0.575]}))  # fmt: skip
    control = rows[0].assign(state="frictionless", shear_rate_1_per_s=5.0)  # another state's rows
    return pd.concat([*rows, control], ignore_index=True)


def rate_series(burst: float) -> pd.DataFrame:
    strain = np.linspace(0.0, 3.0, 60, endpoint=False)  # window from 0.99: 40 samples, 20 bursts
    return pd.DataFrame({"strain": strain, "reduced_shear_rate": 0.02 + burst * (strain > 1.99)})


def dispersion_table() -> pd.DataFrame:
    k = np.linspace(1.0, 100.0, 20)
    exact = pd.DataFrame(
        {
            "case": "bonded",
            "source": "rayleigh_lamb",
            "family": "antisymmetric",
            "wavenumber_rad_per_m": k,
            "frequency_hz": 30.0 * k**2,
        }  # fmt: skip
    )
    scan = exact.iloc[::3].copy()
    scan["source"] = "rmm_determinant"
    scan["family"] = ""
    slip = scan.copy()
    slip["case"] = "slip"
    slip["wavenumber_rad_per_m"] *= 1.5
    return pd.concat([exact, scan, slip], ignore_index=True)


def particles() -> pd.DataFrame:
    """Four spheres on the x axis, one row each (id, type, radius, x, y, z)."""
    rows = [(1, 1, 1.0, 0.0), (2, 1, 1.0, 1.99), (3, 2, 1.4, 5.0), (4, 2, 1.4, 10.0)]
    table = pd.DataFrame(rows, columns=["id", "type", "radius", "x"])
    return table.assign(y=0.0, z=[0.0, 0.0, 0.0, 0.1])


def pairs() -> pd.DataFrame:
    # 1-2 in contact (dist 1.99 < 2), 2-3 in contact (3.01 < 2.4 + 1 = 3.4... use 2.39+1),
    # 3-4 not in contact (5.0 > 2.8): only lubrication, not counted.
    return pd.DataFrame(
        {
            "id1": [1, 2, 3],
            "id2": [2, 3, 4],
            "dist": [1.99, 3.01, 5.0],
            "force": [2.0, -0.5, 7.0],
        }
    )


# ---- figures and their files ------------------------------------------------------------
def all_figures() -> dict[str, object]:
    p = particles()
    f = micro_figures.contact_force_per_particle(p, pairs())
    return {
        "viscosity": lambda: micro_figures.viscosity_figure(
            viscosity_table("periodic"),
            viscosity_table("cone_plate", 1.2),
            crosscheck_table(),
            models_table(),
            LAW,
            pd.DataFrame({"gd": [5.0, 50.0], "eta": [2.0, 2.1], "source": "rheometer"}),
            fluid_viscosity_pa_s=ETA_F,
            original=STUDY,
        ),
        "particles": lambda: micro_figures.particles_figure(
            [("before shear", p, f), ("steady shear", p, 2 * f)]
        ),
        "plate_response": lambda: plate_figures.plate_response_figure(
            {
                "unit load": {"bonded": rmm_table(1.0), "STF unit load": rmm_table(0.5)},
                "thickening load": {"bonded": rmm_table(1.0), "STF": rmm_table(0.2)},
            }
        ),
        "blast": lambda: plate_figures.blast_figure(
            {"bonded": (blast_table(0.1), BLAST_SUMMARY), "STF": (blast_table(1.0), BLAST_SUMMARY)}
        ),
        "blast_bonded_zero": lambda: plate_figures.blast_figure(
            {
                "bonded": (blast_table(0.1).assign(absorbed_energy_j_per_m=0.0), {}),
                "STF": (blast_table(1.0), BLAST_SUMMARY),
            }
        ),
        "timeseries": lambda: micro_figures.timeseries_figure(
            [
                (
                    "shear_stress_pa",
                    "shear stress (Pa)",
                    [("10 1/s", series_table(1.0), (1.0, 4.0))],
                )
            ]
        ),
        "dispersion": lambda: plate_figures.dispersion_figure(dispersion_table()),
        "onset": lambda: onset_figures.onset_figure(
            stress_table(), [(30.0, rate_series(0.0), 1.0)], state="frictional", series_label="x"
        ),
    }


@pytest.mark.parametrize("name", sorted(all_figures()))
def test_figure_files_are_byte_identical_from_the_same_tables(name: str, tmp_path: Path) -> None:
    make = all_figures()[name]
    digests = []
    for k in range(2):
        png, svg = tmp_path / f"{name}{k}.png", tmp_path / f"{name}{k}.svg"
        plotting.save_figure(make(), png, svg)
        digests.append((png.read_bytes(), svg.read_bytes()))
    assert digests[0][0] == digests[1][0], "PNG differs between two renders"
    assert digests[0][1] == digests[1][1], "SVG differs between two renders"
    svg_text = digests[0][1].decode()
    assert "<dc:date>" not in svg_text
    assert re.search(r"20\d\d-\d\d-\d\dT", svg_text) is None  # no timestamp anywhere
    assert digests[0][0][:8] == b"\x89PNG\r\n\x1a\n"
    assert len(digests[0][0]) > 5000


def test_save_figure_pdf_has_no_creation_date(tmp_path: Path) -> None:
    a, b = tmp_path / "a.pdf", tmp_path / "b.pdf"
    plotting.save_figure(all_figures()["dispersion"](), a)
    plotting.save_figure(all_figures()["dispersion"](), b)
    assert a.read_bytes() == b.read_bytes()
    assert b"CreationDate" not in a.read_bytes()


def test_viscosity_figure_draws_the_original_quadratic_and_the_fits_on_log_axes() -> None:
    data = figure_data(all_figures()["viscosity"]())
    orig = series(data, "original study: 1.992 - 0.0015 gd + 4e-5 gd$^2$", "line")
    gd, eta = orig["x"].to_numpy(), orig["y"].to_numpy()
    assert set(orig["x_scale"]) == {"log"} and set(orig["y_scale"]) == {"log"}
    np.testing.assert_allclose(eta, 1.992 - 0.0015 * gd + 4e-5 * gd**2, rtol=1e-9)
    # the selected fit (quadratic, same coefficients) lies on it; the power law is K gd^(n-1)
    sel = series(data, "fit: quadratic (selected)", "line")
    np.testing.assert_allclose(sel["y"], eta, rtol=1e-9)
    pl = series(data, "fit: power_law", "line")
    np.testing.assert_allclose(pl["y"], 2.0 * pl["x"] ** 0.1, rtol=1e-9)
    drawn = set(data["series"])
    assert not any("cross" in t for t in drawn), "a model that did not converge is drawn"
    ref = series(data, "reference data: rheometer", "errorbar")
    np.testing.assert_allclose(ref[["x", "y"]], [[5.0, 2.0], [50.0, 2.1]])
    # YADE points are eta_r * eta_f
    yade = series(data, "YADE, matched laws (frictional)", "errorbar")
    np.testing.assert_allclose(yade["y"], np.array([31.0, 58.0]) * ETA_F)
    # the x range covers every plotted rate
    assert orig["x_min"].iloc[0] <= 1.0 and orig["x_max"].iloc[0] >= 1000.0


def test_contact_force_counts_only_touching_pairs() -> None:
    f = micro_figures.contact_force_per_particle(particles(), pairs())
    # pair 1-2 touches (1.99 <= 2.0), |F| = 2; pair 2-3 touches (3.01 <= 2.4), no: 3.01 > 2.4
    np.testing.assert_allclose(f, [2.0, 2.0, 0.0, 0.0])
    g = micro_figures.contact_force_per_particle(particles(), pairs(), contact_tolerance=0.7)
    np.testing.assert_allclose(g, [2.0, 2.5, 0.5, 0.0])


def test_particles_figure_colours_circles_by_force_and_cuts_the_slab() -> None:
    p = particles()
    f = np.array([1.0, 2.0, 4.0, 8.0])
    data = figure_data(micro_figures.particles_figure([("steady", p, f)], slab_half_width=1.5))
    circles = data[(data["panel"] == 0) & (data["kind"] == "patches")]
    np.testing.assert_allclose(circles["value"], f)  # coloured by the contact force
    # all four lie within the slab (z spread 0.1): drawn at their (x, y) with the radius of
    # their cut through the mid-plane z = 0.05, sqrt(r^2 - (z - 0.05)^2)
    np.testing.assert_allclose(circles[["x", "y"]], p[["x", "y"]], atol=1e-9)
    r_cut = np.sqrt(p["radius"] ** 2 - (p["z"] - 0.05) ** 2)
    np.testing.assert_allclose((circles["y_hi"] - circles["y_lo"]) / 2, r_cut, rtol=1e-6)


def test_timeseries_figure_marks_window_and_its_mean() -> None:
    df = series_table(2.0)
    data = figure_data(
        micro_figures.timeseries_figure([("shear_stress_pa", "tau", [("run", df, (1.5, 4.0))])])
    )
    span = data[data["kind"] == "rectangle"]
    np.testing.assert_allclose(span["x"], [1.5, 4.0])  # the averaging window
    mean = data[data["kind"] == "segment"]
    inside = df[(df.strain >= 1.5) & (df.strain <= 4.0)]["shear_stress_pa"].mean()
    np.testing.assert_allclose(mean["x"], [1.5, 4.0])
    np.testing.assert_allclose(mean["y"], inside, rtol=1e-9)
    np.testing.assert_allclose(series(data, "run", "line")["y"], df["shear_stress_pa"])


def test_plate_response_and_blast_plot_the_table_values() -> None:
    data = figure_data(all_figures()["plate_response"]())
    unit = series(data, "STF unit load", "line")
    unit = unit[unit["panel"] == 0]  # the response row (the loss-factor row repeats the label)
    np.testing.assert_allclose(unit["y"], rmm_table(0.5)["response_per_power_m_per_w"])
    assert set(unit["title"]) == {"unit load"}
    # one column per load, the dissipated fraction below the response
    assert sorted(data["panel"].unique()) == [0, 1, 2, 3]
    frac = series(data, "STF", "line")
    frac = frac[frac["panel"] == 3]
    np.testing.assert_allclose(frac["y"], rmm_table(0.2)["dissipated_fraction"])
    data = figure_data(all_figures()["blast"]())
    u = series(data, "STF", "line")
    u = u[u["panel"] == 0]  # the response panel
    np.testing.assert_allclose(u["y"], blast_table(1.0)["uz_top_m"] * 1e3)  # mm
    absorbed = series(data, "absorbed: STF (0.25 of input)", "line")  # the summary's fraction
    assert set(absorbed["panel"]) != set(u["panel"])  # two panels: response, energies
    assert set(absorbed["y_scale"]) == {"log"}
    e = blast_table(1.0)["absorbed_energy_j_per_m"].to_numpy()
    np.testing.assert_allclose(absorbed["y"], np.where(e > 0, e, np.nan))
    np.testing.assert_allclose(absorbed["x"], blast_table(1.0)["time_s"] * 1e3)
    inp = series(data, "input: STF", "line")
    assert set(inp["panel"]) == set(absorbed["panel"])
    np.testing.assert_allclose(inp["y"][1:], blast_table(1.0)["input_energy_j_per_m"][1:])
    pulse = series(data, "pulse p(t) (right axis)", "line")  # MPa
    np.testing.assert_allclose(pulse["y"], blast_table(1.0)["pressure_pa"] / 1e6)


def test_blast_figure_bonded_absorbs_nothing_and_needs_the_energy_columns() -> None:
    data = figure_data(all_figures()["blast_bonded_zero"]())
    line = series(data, "absorbed: bonded (0 of input)", "line")  # fraction from the table
    assert line["y"].isna().all()  # 0 J/m: nothing on the log axis
    lo = line["y_min"].iloc[0]
    assert lo == pytest.approx(1e-4 * blast_table(1.0)["absorbed_energy_j_per_m"].iloc[-1])
    old = blast_table(1.0).drop(columns=["absorbed_energy_j_per_m", "input_energy_j_per_m"])
    with pytest.raises(ValueError, match="input_energy_j_per_m, absorbed_energy_j_per_m"):
        plate_figures.blast_figure({"STF": (old, BLAST_SUMMARY)})


def test_dispersion_figure_puts_determinant_roots_on_rayleigh_lamb() -> None:
    data = figure_data(plate_figures.dispersion_figure(dispersion_table()))
    assert set(data["series"]) == {"Rayleigh-Lamb antisymmetric", "bonded, rmm determinant",
                                   "slip, rmm determinant"}  # fmt: skip
    bonded = series(data, "bonded, rmm determinant", "line")
    np.testing.assert_allclose(bonded["x"], dispersion_table().frequency_hz[:20:3] / 1e3)


def test_missing_column_is_named() -> None:
    bad = viscosity_table("periodic").drop(columns="viscosity_err_pa_s")
    with pytest.raises(ValueError, match="viscosity_err_pa_s"):
        micro_figures.viscosity_figure(bad, fluid_viscosity_pa_s=ETA_F, original=STUDY)


def test_timeseries_figure_draws_the_reported_mean_and_error() -> None:
    df = series_table(2.0)
    run = ("run", df, (1.0, 4.0), (1.9, 0.1))
    data = figure_data(
        micro_figures.timeseries_figure([("shear_stress_pa", "tau", [run])], logy=True)
    )
    assert set(data["y_scale"]) == {"log"}
    np.testing.assert_allclose(data[data["kind"] == "segment"]["y"], 1.9)
    band = data[data["kind"] == "band"]["y"]
    assert band.min() == pytest.approx(1.8) and band.max() == pytest.approx(2.0)


def test_scaling_a_linear_response_to_another_load() -> None:
    t = rmm_table(1.0)
    t["response_per_power_m_per_w"] = t["uz_top_abs_m"] / t["input_power_w_per_m"]
    t["load_amplitude_n_per_m"] = 1.0
    s = plate_figures.scale_linear_response(t, 1e3)
    np.testing.assert_allclose(s["uz_top_abs_m"], 1e3 * t["uz_top_abs_m"])
    np.testing.assert_allclose(s["input_power_w_per_m"], 1e6 * t["input_power_w_per_m"])
    np.testing.assert_allclose(
        s["response_per_power_m_per_w"], s["uz_top_abs_m"] / s["input_power_w_per_m"], rtol=1e-12
    )
    np.testing.assert_allclose(s["dissipated_fraction"], t["dissipated_fraction"])
    assert s["load_amplitude_n_per_m"].iloc[0] == 1e3


def test_onset_figure_draws_rates_fluctuations_and_normalised_series() -> None:
    """Each solid fraction's rates of the figure's state (not the control's) against the
    imposed stress (the not-stationary point open, as its own series), its rate fluctuations,
    and each series over its window mean: a run whose rate doubles halfway through its window
    reads 2/3 and 4/3 of the mean."""
    fig = onset_figures.onset_figure(
        stress_table(),
        [(30.0, rate_series(0.0), 0.99), (1000.0, rate_series(0.02), 0.99)],
        rate_table=pd.DataFrame(
            {
                "state": ["frictional", "frictional", "frictionless"],
                "phi": 0.58,
                "shear_rate_1_per_s": [10.0, 100.0, 1000.0],
                "shear_stress_pa": [30.0, 80.0, 1500.0],
                "shear_stress_err_pa": 1.0,
            }
        ),
        state="frictional",
        series_label="phi 0.570, seed 1",
    )
    data = figure_data(fig)
    dense = series(data[data["panel"] == 0], "phi 0.580", "line")
    assert dense["y"].tolist() == pytest.approx(10.0 * (np.array([1, 10 / 3, 10, 100 / 3])) ** 0.5)
    assert len(series(data, "_0.580 not", "errorbar")) == 1
    rate_rows = series(data, "phi 0.580, rate control", "errorbar")
    assert rate_rows["x"].tolist() == [30.0, 80.0] and rate_rows["y"].tolist() == [10.0, 100.0]
    noise = data[(data["panel"] == 1) & (data["series"] == "phi 0.570")]
    assert noise["y"].tolist() == pytest.approx([0.05, 0.1, 0.4, 0.8])
    bursty = series(data, "1000 Pa", "line")
    assert bursty["y"].min() == pytest.approx(2 / 3) and bursty["y"].max() == pytest.approx(4 / 3)


def test_series_stresses_spread_over_the_sweep() -> None:
    sweep = [30.0, 42.0, 60.0, 85.0, 120.0, 170.0, 240.0, 340.0, 480.0]
    assert onset_figures.series_stresses(sweep) == [30.0, 120.0, 480.0]
    assert onset_figures.series_stresses([500.0, 50.0]) == [50.0, 500.0]


def test_lissajous_of_a_linear_viscoelastic_response_is_its_ellipse() -> None:
    # sigma = G' gamma + eta' gd: against the strain an ellipse whose half-height at gamma = 0
    # is sin(delta), tan(delta) = G'' / G'; the transient steps are not drawn
    omega, gamma0, g1, g2 = 2.0 * np.pi, 0.01, 300.0, 400.0
    t = np.linspace(0.0, 3.0, 3 * 64, endpoint=False)
    frame = pd.DataFrame(
        {
            "step": np.arange(t.size) * 10,
            "strain": gamma0 * np.sin(omega * t),
            "reduced_shear_rate": gamma0 * omega * np.cos(omega * t),
            "shear_stress_pa": 50.0 + gamma0 * (g1 * np.sin(omega * t) + g2 * np.cos(omega * t)),
        }
    )
    fig = oscillatory_figures.lissajous_figure([(gamma0, frame, 640)], state="s", frequency_hz=1.0)
    elastic = figure_data(fig)
    label = f"gamma0 {gamma0:g} ({gamma0 * np.hypot(g1, g2):.3g} Pa)"
    rows = elastic[(elastic["series"] == label) & (elastic["panel"] == 0)]
    assert len(rows) == 2 * 64  # the first cycle (steps < 640) is the transient
    x, y = rows["x"].to_numpy(), rows["y"].to_numpy()
    # on the ellipse (x, y) = (sin, sin(wt + delta)): y^2 - 2 x y cos(delta) + x^2 = sin^2(delta)
    # (to 5e-3: the stress peak falls between samples, so its largest sample is 0.1 % low)
    delta = np.arctan2(g2, g1)
    ellipse = y**2 - 2 * x * y * np.cos(delta) + x**2
    np.testing.assert_allclose(ellipse, np.sin(delta) ** 2, atol=5e-3)
    assert np.abs(ellipse - 1.0).max() > 0.3  # not the circle of a purely viscous response


def test_lissajous_amplitudes_take_the_ends_and_the_middle() -> None:
    assert oscillatory_figures.lissajous_amplitudes([1.0, 1e-3, 0.1, 1e-2, 1e-4]) == [
        1e-4,
        1e-2,
        1.0,
    ]
    assert oscillatory_figures.lissajous_amplitudes([0.01, 1.0]) == [0.01, 1.0]


def test_moduli_figure_draws_each_sweep_and_rings_the_transients() -> None:
    """One G', G'', eta' and I3/I1 series per (state, frequency) at the figure's phi, in order of
    amplitude (rows of another phi left out), and a grey ring on each panel's point of a run
    that is not stationary."""
    rows = []
    for state in ("frictional", "frictionless"):
        for f in (100.0, 1000.0):
            for g in (1.0, 0.01, 0.1):  # unsorted: the figure sorts by amplitude
                moving = state == "frictional" and f == 100.0 and g == 1.0
                rows.append({"state": state, "phi": 0.5700000000000002, "frequency_hz": f,
                             "strain_amplitude": g, "storage_modulus_pa": 100.0 * g + f / 2,
                             "storage_modulus_err_pa": 1.0, "loss_modulus_pa": 2 * f,
                             "loss_modulus_err_pa": 1.0, "dynamic_viscosity_pa_s": 3.0,
                             "dynamic_viscosity_err_pa_s": 0.1, "i3_over_i1": g / 10,
                             "stationary": not moving})  # fmt: skip
    table = pd.DataFrame(rows)
    other = table.assign(phi=0.58, storage_modulus_pa=-1.0)
    data = figure_data(oscillatory_figures.moduli_figure(pd.concat([table, other]), phi=0.57))
    for state in ("frictional", "frictionless"):
        for f in (100.0, 1000.0):
            g_prime = series(data, f"G' {state}, {f:g} Hz", "errorbar")
            assert g_prime["x"].tolist() == [0.01, 0.1, 1.0]
            assert g_prime["y"].tolist() == pytest.approx([100 * g + f / 2 for g in (0.01, 0.1, 1)])
            assert series(data, f"G'' {state}, {f:g} Hz", "errorbar")["y"].tolist() == [2 * f] * 3
            assert series(data, f"{state}, {f:g} Hz", "line")["y"].tolist() == pytest.approx(
                [0.001, 0.01, 0.1]
            )
    unlabelled = data[data["series"].str.startswith("unlabelled")]
    sizes = unlabelled.groupby(["panel", "series"])["point"].transform("size")
    rings = unlabelled[sizes == 1]  # a sweep's lines have 3 points, a ring 1
    assert sorted(zip(rings["panel"], rings["x"], rings["y"], strict=True)) == [
        (0, 1.0, 150.0),  # G' of the frictional 100 Hz run at gamma0 = 1
        (0, 1.0, 200.0),  # its G''
        (1, 1.0, 3.0),
        (2, 1.0, 0.1),
    ]


def test_moduli_figure_draws_a_negative_storage_modulus_as_its_magnitude() -> None:
    """A negative G' (noise at a tiny amplitude) cannot sit on a log axis: it is drawn as |G'|
    on its own (an x), not dropped; a phi with no rows is an error, not an empty figure."""
    row = {c: 1.0 for c in oscillatory_figures.MODULI_COLUMNS}
    row |= {"state": "frictional", "phi": 0.57, "frequency_hz": 100.0, "stationary": True}
    table = pd.DataFrame([row | {"strain_amplitude": 1e-4, "storage_modulus_pa": -5.0},
                          row | {"strain_amplitude": 1e-3, "storage_modulus_pa": 7.0}])  # fmt: skip
    data = figure_data(oscillatory_figures.moduli_figure(table, phi=0.57))
    assert series(data, "G' frictional, 100 Hz", "errorbar")["y"].tolist() == [7.0]
    single = data[data["series"].str.startswith("unlabelled") & (data["panel"] == 0)]
    assert (single["x"].tolist(), single["y"].tolist()) == ([1e-4], [5.0])
    with pytest.raises(ValueError, match="no row at phi = 0.58"):
        oscillatory_figures.moduli_figure(table, phi=0.58)
