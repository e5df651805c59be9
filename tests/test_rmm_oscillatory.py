"""The plate's STF film on an oscillatory law eta*(w, gamma0) (rheology.oscillatory_law):
the viscous and elastic limits against the plate's fixed interfaces, the wall-strain fixed
point, and the law's interpolation and refusals. Synthetic laws only (no LAMMPS)."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from rheology.oscillatory_export import oscillatory_law_dict, write_oscillatory_law
from rheology.oscillatory_law import OscillatoryLaw, load_oscillatory_law
from rmm.config import build_model, validate_plate_config
from rmm.plate import Interface, Layer, Plate
from rmm.response import Load, Numerics, StfOptions, frequency_response, harmonic_solve

STEEL = Layer(0.02, 2.0e11, 0.3, 7850.0)
H_FILM = 1.0e-4
FREQS = np.array([300.0, 1000.0, 3000.0])
AMPS = np.array([1e-4, 1e-3, 1e-2, 1e-1, 1.0])
NUMERICS = Numerics(x_points=101)


def table(storage, loss, freqs=FREQS, amps=AMPS, phi=0.57, state="frictional") -> pd.DataFrame:
    """An oscillatory table (the columns of results/micro/periodic/oscillatory.csv the law
    reads) of G'(f, gamma0) = storage(f, gamma0), G'' = loss(f, gamma0), errors 5 %."""
    rows = []
    for f in freqs:
        for a in amps:
            g1, g2 = float(storage(f, a)), float(loss(f, a))
            rows.append({"phi": phi, "state": state, "frequency_hz": f, "strain_amplitude": a,
                         "storage_modulus_pa": g1, "storage_modulus_err_pa": 0.05 * abs(g1),
                         "loss_modulus_pa": g2, "loss_modulus_err_pa": 0.05 * g2,
                         "i3_over_i1": 0.0, "stationary": True})  # fmt: skip
    return pd.DataFrame(rows)


def law(storage, loss, **kw) -> OscillatoryLaw:
    return OscillatoryLaw(oscillatory_law_dict(table(storage, loss, **kw), 0.57, "frictional"))


def plate(itf: Interface, n: int = 3) -> Plate:
    return Plate.uniform(STEEL, n, itf)


def osc_film(lw, density=None) -> Interface:
    return Interface("stf", film_thickness_m=H_FILM, law=lw, law_name="osc",
                     film_density_kg_m3=density)  # fmt: skip


LOAD = Load(amplitude_n_per_m=1.0e6)


def test_viscous_oscillatory_law_is_the_viscous_film():
    """G' = 0, eta' = 2 Pa s at every frequency and amplitude: the film is C = eta'/h exactly
    (same input power as a viscous interface of that C to 1e-9), and with the film's inertia
    the steady film of a constant eta = 2 Pa s (the same Couette impedance)."""
    eta = 2.0
    lw = law(lambda f, a: 0.0, lambda f, a: eta * 2 * np.pi * f)
    res = frequency_response(plate(osc_film(lw)), FREQS, LOAD, NUMERICS)
    ref = frequency_response(
        plate(Interface("viscous", c_eq_pa_s_per_m=eta / H_FILM)), FREQS, LOAD, NUMERICS
    )
    assert res.converged.all()
    np.testing.assert_allclose(res.input_power, ref.input_power, rtol=1e-9)
    np.testing.assert_allclose(np.real(res.c_eq), eta / H_FILM, rtol=1e-12)
    np.testing.assert_allclose(np.imag(res.c_eq), 0.0, atol=1e-9 * eta / H_FILM)
    np.testing.assert_allclose(res.eta_eq, eta, rtol=1e-12)
    rho = 1738.0
    res_i = frequency_response(plate(osc_film(lw, rho)), FREQS, LOAD, NUMERICS)
    steady = Interface("stf", film_thickness_m=H_FILM, law=lambda g: np.full(np.shape(g), eta),
                       film_density_kg_m3=rho)  # fmt: skip
    ref_i = frequency_response(plate(steady), FREQS, LOAD, NUMERICS)
    np.testing.assert_allclose(res_i.input_power, ref_i.input_power, rtol=1e-9)
    np.testing.assert_allclose(res_i.c_eq, ref_i.c_eq, rtol=1e-9)


def test_elastic_oscillatory_law_is_the_viscoelastic_layer():
    """G' = 1 MPa, G'' = 0.3 MPa at every frequency and amplitude (eta* = (G'' + i G')/w, so
    Im C* > 0): the plate of the viscoelastic interface G' (1 - 0.3 i), C = G* / (-i w h), to
    1e-9 in the input power and C; and with G'' -> 0 (a spring layer: 1e-9 G'), the lossless
    viscoelastic layer, which dissipates nothing."""
    g1 = 1.0e6
    for tan_delta in (0.3, 1e-9):
        lw = law(lambda f, a: g1, lambda f, a, t=tan_delta: t * g1)
        res = frequency_response(plate(osc_film(lw)), FREQS, LOAD, NUMERICS)
        ve = Interface("viscoelastic", film_thickness_m=H_FILM, shear_modulus_pa=g1,
                       shear_loss_factor=tan_delta)  # fmt: skip
        ref = frequency_response(plate(ve), FREQS, LOAD, NUMERICS)
        assert res.converged.all()
        c_ref = ve.c_at(2 * np.pi * FREQS)
        assert np.all(c_ref.imag > 0)
        np.testing.assert_allclose(res.c_eq, np.broadcast_to(c_ref, res.c_eq.shape), rtol=1e-9)
        np.testing.assert_allclose(res.input_power, ref.input_power, rtol=1e-9)
        np.testing.assert_allclose(res.dissipated_power, ref.dissipated_power, rtol=1e-8,
                                   atol=1e-12 * np.max(ref.input_power))  # fmt: skip


def _thickening(f, a):
    """G'' = w eta'(gamma0), eta' = 1 Pa s (1 + (gamma0 / 1e-3)): thickening with strain."""
    return 2 * np.pi * f * 1.0 * (1.0 + a / 1e-3)


@pytest.mark.parametrize("statistic", ["max", "energy_equivalent"])
def test_wall_strain_iteration_converges_to_its_fixed_point(statistic):
    """A strain-thickening law (eta' x 11 from gamma0 = 1e-4 to 1e-2, G' = G''/2) at a load
    that takes the film into it: the iteration converges, and at the returned C* a fixed-C
    solve of the plate gives back the strain: gamma0 = (statistic of |Delta v(x)|) / (w h)
    within the tolerance, and C* = eta*(w, gamma0) / h at that gamma0."""
    lw = law(lambda f, a: 0.5 * _thickening(f, a), _thickening)
    itf = osc_film(lw)
    pl = plate(itf)
    stf = StfOptions(effective_rate=statistic, tolerance=1e-6, max_iterations=60)
    load = Load(amplitude_n_per_m=1.0e4)
    res = frequency_response(pl, FREQS, load, NUMERICS, stf)
    assert res.converged.all() and np.all(res.iterations > 2)
    gamma = res.strain_amplitude
    assert np.all((gamma > 1e-3) & (gamma < 5e-2))  # inside the grid, where eta* varies
    om = 2 * np.pi * FREQS
    np.testing.assert_allclose(res.c_eq, lw.complex_viscosity(om, gamma) / H_FILM, rtol=1e-12)
    fixed = harmonic_solve(pl, FREQS, load, res.c_eq, NUMERICS)
    slip_rate = om[:, None, None] * np.abs(fixed.slip)  # |Delta v(x)| (F, N-1, X)
    if statistic == "max":
        stat = slip_rate.max(axis=-1)
    else:  # dissipation weighted
        x = fixed.x
        stat = np.trapezoid(slip_rate**3, x, axis=-1) / np.trapezoid(slip_rate**2, x, axis=-1)
    gamma_back = stat.T / (om * H_FILM)
    np.testing.assert_allclose(gamma_back, gamma, rtol=1e-5)
    np.testing.assert_allclose(res.strain_eff, gamma, rtol=1e-5)


def test_interpolation_is_log_log_exact_for_power_laws_and_clamps_the_amplitude():
    """log|G*| and the loss angle bilinear in (log w, log gamma0): G' ~ f^0.5 gamma0^-0.2 and
    G'' ~ f gamma0^-0.2 (loss angle varying) are recovered between the nodes to 1e-12 where
    the angle is constant along the segment; gamma0 below and above the grid takes the end
    values; the error interpolates the nodes' 5 %."""
    lw = law(lambda f, a: 1e3 * f**0.5 * a**-0.2, lambda f, a: 2e3 * f**0.5 * a**-0.2)
    om = 2 * np.pi * np.array([500.0, 2000.0])
    gam = np.array([3e-3, 0.3])
    g1, g2 = lw.moduli(om, gam)
    f = om / (2 * np.pi)
    np.testing.assert_allclose(g1, 1e3 * f**0.5 * gam**-0.2, rtol=1e-12)
    np.testing.assert_allclose(g2, 2e3 * f**0.5 * gam**-0.2, rtol=1e-12)
    eta = lw.complex_viscosity(om, gam)
    np.testing.assert_allclose(eta, (g2 + 1j * g1) / om, rtol=1e-14)
    low = lw.complex_viscosity(om, 1e-9)
    np.testing.assert_allclose(low, lw.complex_viscosity(om, AMPS[0]), rtol=1e-14)
    high = lw.complex_viscosity(om, 50.0)
    np.testing.assert_allclose(high, lw.complex_viscosity(om, AMPS[-1]), rtol=1e-14)
    err_re, err_im = lw.complex_viscosity_error(2 * np.pi * 1000.0, 1e-2)
    assert err_re == pytest.approx(0.05 * eta_at(lw, 1000.0, 1e-2).real, rel=1e-12)
    assert err_im == pytest.approx(0.05 * eta_at(lw, 1000.0, 1e-2).imag, rel=1e-12)


def eta_at(lw, f, a):
    return complex(lw.complex_viscosity(2 * np.pi * f, a))


def test_law_refuses_frequencies_outside_its_range_and_missing_keys(tmp_path):
    """A frequency outside the grid is refused (no extrapolation in w); a law JSON without a
    frequency range, a table without a grid point, or one with G'' <= 0, with one line."""
    lw = law(lambda f, a: 1.0, lambda f, a: 1.0)
    with pytest.raises(ValueError, match=r"outside its frequency_range_hz \[300, 3000\]"):
        lw.complex_viscosity(2 * np.pi * 100.0, 1e-3)
    d = oscillatory_law_dict(table(lambda f, a: 1.0, lambda f, a: 1.0), 0.57, "frictional")
    del d["laws"][0]["frequency_range_hz"]
    path = tmp_path / "law.json"
    path.write_text(json.dumps(d))
    with pytest.raises(ValueError) as exc:
        load_oscillatory_law(path)
    msg = str(exc.value)
    assert "\n" not in msg and "no 'frequency_range_hz' [lo, hi]" in msg and str(path) in msg
    gap = table(lambda f, a: 1.0, lambda f, a: 1.0).iloc[1:]
    with pytest.raises(ValueError, match=r"no row at 300 Hz, strain amplitude 0.0001"):
        oscillatory_law_dict(gap, 0.57, "frictional")
    with pytest.raises(ValueError, match=r"loss_modulus_pa <= 0"):
        law(lambda f, a: 1.0, lambda f, a: 0.0)
    with pytest.raises(ValueError, match=r"no entry for phi = 0.5, state = 'frictional'"):
        oscillatory_law_dict(table(lambda f, a: 1.0, lambda f, a: 1.0), 0.5, "frictional")


def test_plate_file_reads_an_oscillatory_law_json_and_the_blast_refuses_it(tmp_path):
    """A plate section whose stf ``law`` names an oscillatory law JSON gets the oscillatory
    film (rmm.config.law_callable); a blast, which needs a steady eta(gd), refuses it."""
    from rmm.blast import BlastSpec, blast_response

    csv = tmp_path / "oscillatory.csv"
    table(lambda f, a: 0.0, lambda f, a: 2 * np.pi * f).to_csv(csv, index=False)
    out = tmp_path / "oscillatory_law.json"
    write_oscillatory_law(csv, out, 0.57, "frictional")
    cfg = validate_plate_config(
        {"layer_count": 2, "frequencies_hz": [1000.0],
         "interfaces": [{"type": "stf", "film_thickness_m": H_FILM, "law": str(out)}]}
    )  # fmt: skip
    model = build_model(cfg)
    itf = model["plate"].interfaces[0]
    assert itf.oscillatory
    res = frequency_response(model["plate"], model["frequencies"], LOAD, NUMERICS)
    assert res.c_eq[0, 0] == pytest.approx(1.0 / H_FILM, rel=1e-12)
    with pytest.raises(ValueError, match="oscillatory law"):
        blast_response(model["plate"], BlastSpec(time_samples=16), NUMERICS)


POWER_LAW = {"model": "power_law", "parameters": {"K": 0.5, "n": 1.6},
             "shear_rate_range_1_per_s": [10.0, 1000.0]}  # fmt: skip
ETA_LOW = 0.5 * 10.0**0.6  # the power law clamped at its lowest fitted rate
#: a small design map (one material, film and frequency) and plate section for the map's tests
MAP_GRID = {"materials": ["steel"], "film_thickness_m": [1e-4], "frequencies_hz": [1000.0],
            "load_amplitude_n_per_m": 1e5, "c_sweep_count": 3, "blast_time_samples": 16,
            "blast_window_s": 0.005, "blast_times_s": [0.001], "contour_nodes": 48,
            "max_iterations": 6}  # fmt: skip
MAP_PLATE = {"layer_count": 3, "observation_half_width_m": 0.2, "frequencies_hz": [1000.0],
             "numerics": {"dip_nodes": 64, "tail_nodes": 48, "x_points": 41},
             "interfaces": [{"type": "stf", "film_thickness_m": 1e-4,
                             "law": POWER_LAW}]}  # fmt: skip


def test_design_map_has_both_film_laws_and_the_viscous_limit_is_the_newtonian_film(tmp_path):
    """With an oscillatory law the map gains film_law = oscillatory stf rows at the map
    frequencies inside the law's range (1000 Hz of 1000 and 3000 Hz: the law spans 300-1000
    Hz), with empty blast columns; every other row is film_law = steady and as without the
    law. A viscous oscillatory law of eta' = the Newtonian film's viscosity gives that film's
    C, loss factor and dissipated fraction (to 1e-9)."""
    from workflow_helpers import plate_cfg

    from stf.plate.cases import run_design_map

    csv = tmp_path / "oscillatory.csv"
    table(lambda f, a: 0.0, lambda f, a: ETA_LOW * 2 * np.pi * f, freqs=np.array([300.0, 1000.0])
          ).to_csv(csv, index=False)  # fmt: skip
    law_file = tmp_path / "oscillatory_law.json"
    write_oscillatory_law(csv, law_file, 0.57, "frictional")
    dm = {**MAP_GRID, "frequencies_hz": [1000.0, 3000.0]}
    cfg = plate_cfg(MAP_PLATE, design_map=dm, uncertainty={"method": "none"})
    rows, _ = run_design_map(cfg, str(law_file))
    plain, _ = run_design_map(cfg)
    film_law = np.array(rows["film_law"])
    assert set(plain["film_law"]) == {"steady"} and len(plain["fluid"]) == 3 * 2
    osc = film_law == "oscillatory"
    assert osc.sum() == 1 and np.array(rows["fluid"])[osc] == ["stf"]
    assert np.array(rows["frequency_hz"])[osc] == [1000.0]
    steady = ~osc
    for key, col in plain.items():
        got = np.array(rows[key])[steady]
        if got.dtype.kind == "f":
            np.testing.assert_array_equal(got, np.array(col, dtype=float), err_msg=key)
        else:
            np.testing.assert_array_equal(got, np.array(col), err_msg=key)
    assert np.isnan(np.array(rows["blast_dissipated_energy_j_per_m"], float)[osc]).all()
    newt = (np.array(rows["fluid"]) == "newtonian") & (np.array(rows["frequency_hz"]) == 1000.0)
    for key in ("c_eq_pa_s_per_m", "loss_factor", "dissipated_fraction_x0p2m"):
        col = np.array(rows[key], float)
        assert col[osc][0] == pytest.approx(col[newt][0], rel=1e-9), key
    # the films' wall strain amplitude: on the oscillatory rows only, and for a viscous
    # (linear) film proportional to the load at an unchanged loss factor
    strain = np.array(rows["film_strain_amplitude"], float)
    assert np.isnan(strain[steady]).all() and strain[osc][0] > 0
    double = plate_cfg(MAP_PLATE, design_map={**dm, "load_amplitude_n_per_m": 2e5},
                       uncertainty={"method": "none"})  # fmt: skip
    rows2, _ = run_design_map(double, str(law_file))
    osc2 = np.array(rows2["film_law"]) == "oscillatory"
    assert np.array(rows2["film_strain_amplitude"], float)[osc2][0] == pytest.approx(
        2.0 * strain[osc][0], rel=1e-9
    )
    assert np.array(rows2["loss_factor"], float)[osc2][0] == pytest.approx(
        np.array(rows["loss_factor"], float)[osc][0], rel=1e-9
    )


def _config(**overlays) -> dict:
    import yaml

    from stf.config import check_config

    root = __import__("pathlib").Path(__file__).resolve().parents[1]
    config = yaml.safe_load((root / "config.yaml").read_text())
    for key, value in overlays.items():
        config[key] = {**config.get(key, {}), **value}
    return check_config(config, root / "workflow" / "schemas" / "config.schema.yaml")


@pytest.mark.parametrize(
    ("overlays", "expected"),
    [
        ({"fit": {"film_law": "oscillatory"}, "oscillatory": {"enabled": False}},
         "fit.film_law = 'oscillatory' is invalid: needs oscillatory.enabled = true"),
        ({"fit": {"film_law": "oscillatory"}, "oscillatory": {"enabled": True}},
         "rmm.frequencies_hz = 100 is invalid: with fit.film_law = 'oscillatory' each must "
         "lie in [1000, 1000] Hz"),
        ({"fit": {"film_law": "oscillatory"}, "rmm": {"frequencies_hz": [1000.0]},
          "oscillatory": {"enabled": True, "states": ["frictionless"]}},
         "oscillatory.states = ['frictionless'] is invalid: must include fit.state = "
         "'frictional'"),
    ],
)  # fmt: skip
def test_film_law_oscillatory_without_its_law_is_refused_before_any_job(overlays, expected):
    """One line naming the key, before any job (stf.config_checks)."""
    from stf.config import ConfigError

    with pytest.raises(ConfigError) as info:
        _config(**overlays)
    assert len(info.value.lines) == 1 and info.value.lines[0].startswith(expected)


def test_film_law_defaults_to_steady_and_oscillatory_is_accepted_inside_the_band():
    from stf.geometry.periodic_plan import oscillatory_law_available

    assert _config()["fit"]["film_law"] == "steady"
    # a stage of another state only: accepted, and it makes no oscillatory film law
    other = _config(oscillatory={"enabled": True, "states": ["frictionless"]})
    assert not oscillatory_law_available(other)
    assert oscillatory_law_available(_config(oscillatory={"enabled": True}))
    ok = _config(fit={"film_law": "oscillatory"}, oscillatory={"enabled": True},
                 rmm={"frequencies_hz": [1000.0]})  # fmt: skip
    assert ok["fit"]["film_law"] == "oscillatory"


def test_oscillatory_rows_band_is_the_loss_factor_of_the_law_moved_by_its_errors(tmp_path):
    """With bands on, an oscillatory row's band is the delta method over the two errors: for a
    law with G' = 3 G'' (both with 5 % errors) the sd of the loss factor and of C is
    sqrt(d_G'^2 + d_G''^2), d the larger change of two unbanded maps on the law with that
    modulus moved by +-5 %, to 1e-9; p05/p95 are the value -/+ 1.645 sd; a negative error is
    refused."""
    import warnings

    from workflow_helpers import plate_cfg

    from stf.plate.cases import run_design_map

    freqs = np.array([300.0, 1000.0])

    def law_file(name: str, s1: float, s2: float):
        csv = tmp_path / f"{name}.csv"
        table(lambda f, a: s1 * 3.0 * 3.0 * 2 * np.pi * f, lambda f, a: s2 * 3.0 * 2 * np.pi * f,
              freqs=freqs).to_csv(csv, index=False)  # fmt: skip
        out = tmp_path / f"{name}_law.json"
        write_oscillatory_law(csv, out, 0.57, "frictional")
        return out

    def osc_row(method: str, path) -> dict:
        cfg = plate_cfg(MAP_PLATE, design_map=MAP_GRID, uncertainty={"method": method})
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # the inline steady law: NaN bands
            rows, _ = run_design_map(cfg, str(path))
        j = list(rows["film_law"]).index("oscillatory")
        return {k: v[j] for k, v in rows.items()}

    banded = osc_row("linearised", law_file("nominal", 1.0, 1.0))
    plain = osc_row("none", law_file("nominal", 1.0, 1.0))
    assert np.isnan(plain.get("loss_factor_sd", np.nan))
    moved = {(m, s): osc_row("none", law_file(f"{m}{s}", *((s, 1.0) if m == 1 else (1.0, s))))
             for m in (1, 2) for s in (1.05, 0.95)}  # fmt: skip
    for key in ("loss_factor", "c_eq_pa_s_per_m"):
        y0 = plain[key]
        assert banded[key] == pytest.approx(y0, rel=1e-12)
        d = [max(abs(moved[m, 1.05][key] - y0), abs(moved[m, 0.95][key] - y0)) for m in (1, 2)]
        # both moduli move the point (G' barely moves the loss factor of a film far below the
        # damping optimum, 2e-4 of it, but enough that leaving it out fails by 7e-6)
        assert min(d) > 1e-4 * abs(y0)
        sd = np.hypot(*d)
        assert banded[f"{key}_sd"] == pytest.approx(sd, rel=1e-9), key
        assert banded[f"{key}_p95"] - y0 == pytest.approx(1.6448536269514722 * sd, rel=1e-9)
        assert y0 - banded[f"{key}_p05"] == pytest.approx(1.6448536269514722 * sd, rel=1e-9)
        assert banded[f"{key}_p50"] == pytest.approx(y0, rel=1e-12)
    d = json.loads(law_file("neg", 1.0, 1.0).read_text())
    d["laws"][0]["loss_modulus_err_pa"][0][0] = -1.0
    with pytest.raises(ValueError, match="loss_modulus_err_pa < 0"):
        OscillatoryLaw(d)
