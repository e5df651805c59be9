"""The LAMMPS-matched -> YADE parameter mapping, the packing preparation and the table."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
import yaml
from crosscheck_helpers import ROOT, random_packing


@pytest.fixture(scope="module")
def config() -> dict:
    from stf.config import check_config

    return check_config(
        yaml.safe_load((ROOT / "config.yaml").read_text()),
        ROOT / "workflow" / "schemas" / "config.schema.yaml",
    )


def _with_states(states: dict) -> dict:
    """The resolved default config with these matched states only (no production runs)."""
    from stf.config import check_config

    raw = yaml.safe_load((ROOT / "config.yaml").read_text())
    raw["crosscheck"].update(states=states, production_states={})
    return check_config(raw, ROOT / "workflow" / "schemas" / "config.schema.yaml")


def test_surface_shift_puts_yade_contact_at_lammps_contact():
    from stf.crosscheck.matched import surface_scale

    for eps in (0.002, 0.01, 0.05):
        s = surface_scale(eps)
        for r1, r2 in ((1.0, 1.0), (1.0, 1.4), (1.4, 1.4)):
            # YADE gap at LAMMPS contact (centre distance r1 + r2) = eps * YADE mean radius
            assert (r1 + r2) * (1 - s) == pytest.approx(eps * s * 0.5 * (r1 + r2), rel=1e-12)


def test_yade_parameters_reproduce_the_matched_lammps_numbers(config):
    from stf import units
    from stf.crosscheck import matched as xc_matched
    from stf.run.forcefield import forcefield_variables, numerics_for

    cc_cfg = config["crosscheck"]
    for state in cc_cfg["states"]:
        spec = xc_matched.matched_spec(config, state, 1000.0)
        inter = spec["interactions"]
        assert inter["contact_model"] == "linear" and not inter["drag"]
        assert not inter["tangential_lubrication"] and inter["restitution_coefficient"] == 1.0
        nm = numerics_for(spec)
        ff = forcefield_variables(spec, nm)
        y = xc_matched.yade_parameters(spec, cc_cfg)
        s = y["radius_scale"]
        # static contact stiffness of YADE's series springs = LAMMPS Hooke k_n
        k_eff = y["kn"] * y["contact_alpha"] / (1 + y["contact_alpha"])
        assert k_eff == pytest.approx(ff["ff_kn"], rel=1e-12)
        assert y["ks_over_kn"] * y["kn"] == pytest.approx(ff["ff_kt"], rel=1e-12)
        # same masses, same equal-sphere squeeze coefficient, same rate
        assert y["density"] * s**3 == pytest.approx(nm.density, rel=1e-12)
        assert 1.5 * math.pi * y["eta"] * s**2 == pytest.approx(
            6 * math.pi * units.ETA_F_REDUCED * 0.25, rel=1e-12
        )
        assert y["shear_rate"] == pytest.approx(nm.reduced_rate, rel=1e-12)
        # regularisation where YADE's contact starts; same cut-off in LAMMPS gap terms
        assert ff["ff_hmin"] == pytest.approx(y["roughness"] * s, rel=1e-12)
        assert (y["lubrication_range"] - y["roughness"]) * s == pytest.approx(ff["ff_hmax"])
        # repulsion: amplitude undoes the film offset u = h + eps s a_m, decay lambda
        lam = 1.0 / ff["ff_kappa"]
        assert y["repulsion_length"] * s == pytest.approx(lam, rel=1e-12)
        assert y["repulsion_amplitude"] * math.exp(-y["roughness"] * s / lam) == pytest.approx(1)
        assert y["friction"] == ff["ff_mu"]


def test_relaxed_packing_keeps_phi_and_opens_every_gap():
    from stf.crosscheck import packing as xc_packing

    p = random_packing(60, 0.55, seed=7, gap=0.03)
    assert xc_packing.min_gap(p) >= 0.9 * 0.03
    assert p.solid_fraction == pytest.approx(0.55, rel=1e-12)
    with pytest.raises(ValueError, match="could not relax"):
        xc_packing.relax_packing(random_packing(40, 0.55, seed=1, gap=0.01), 0.4)


def test_packing_files_round_trip(tmp_path):
    from stf.crosscheck import packing as xc_packing
    from stf.geometry.packing import read_sphere_data

    p = random_packing(30, 0.4, seed=2, gap=0.02)
    xc_packing.write_packing_csv(tmp_path / "p.csv", p)
    xc_packing.write_lammps_data(tmp_path / "p.data", p)
    q = xc_packing.read_packing_csv(tmp_path / "p.csv")
    d = xc_packing.from_sphere_data(read_sphere_data(tmp_path / "p.data"))
    for other in (q, d):
        np.testing.assert_array_equal(other.positions, p.positions)
        np.testing.assert_array_equal(other.radii, p.radii)
        np.testing.assert_array_equal(other.box, p.box)


def _row(state, rate, eta_r, err, pair, aps, engine):
    return {
        "state": state,
        "shear_rate_1_per_s": rate,
        "reduced_shear_rate": rate / 2546.0,
        "relative_viscosity": eta_r,
        "relative_viscosity_err": err,
        "pair_relative_viscosity": pair,
        "contact_number": 1.0,
        "contact_number_err": 0.1,
        "frictional_fraction": 0.2,
        "frictional_fraction_err": 0.02,
        "atom_steps_per_s": aps,
        "wall_time_s": 1e6 / aps,
        "n_particles": 100,
        "phi": 0.57,
        "strain_start": 0.75,
        "strain_end": 2.5,
        "engine": engine,
    }


def test_agreement_table_and_deterministic_figure(tmp_path):
    from stf.crosscheck import table as xc_table

    lam = [
        _row("m_a", 100.0, 10.0, 0.5, 7.6, 5e5, "lammps"),
        _row("m_b", 100.0, 30.0, 1.0, 27.6, 5e5, "lammps"),
    ]
    yade = [
        _row("m_a", 100.0, 11.0, 0.5, 8.6, 2e4, "yade"),  # 13 % apart: agrees
        _row("m_b", 100.0, 45.0, 1.0, 42.6, 2e4, "yade"),
    ]  # 54 %, 10.6 sigma: does not
    lam[1] |= {"contact_number": 3.0, "frictional_fraction": 0.4}
    yade[1] |= {"contact_number": 2.6, "frictional_fraction": 0.31, "contact_number_err": 0.2}
    prod = [
        _row("prod", 100.0, 20.0, 1.0, 17.6, 4e5, "lammps"),
        _row("prod", 100.0, 99.0, 1.0, 96.6, 4e5, "lammps") | {"phi": 0.585},  # other packing
    ]
    network = {"contact_number": 2.5, "frictional_fraction": 0.3}
    t = xc_table.build_table(lam, yade, prod, {"m_a": "prod"}, 0.15, network)
    a, b = t.iloc[0], t.iloc[1]
    assert bool(a["agree"]) and not bool(b["agree"])
    # the network flag needs both engines above both thresholds
    assert not bool(a["frictional_network"]) and bool(b["frictional_network"])
    assert b["contact_number_yade"] == 2.6 and b["contact_number_yade_err"] == 0.2
    assert b["frictional_fraction_lammps"] == 0.4 and a["frictional_fraction_yade_err"] == 0.02
    yade[1]["frictional_fraction"] = 0.29
    t2 = xc_table.build_table(lam, yade, prod, {"m_a": "prod"}, 0.15, network)
    assert not t2["frictional_network"].any()
    assert t2["network_strain"].isna().all()  # no series given: no window columns
    assert a["pair_ratio"] == pytest.approx(8.6 / 7.6)
    assert b["combined_error_sigmas"] == pytest.approx(15.0 / math.hypot(1.0, 1.0))
    assert a["production_over_matched"] == pytest.approx(2.0)
    assert math.isnan(b["production_over_matched"])
    assert "yade_slowdown" not in t.columns  # timings live in benchmarks/, not in the table
    timings = xc_table.timing_table(lam, yade)
    assert timings["yade_slowdown"].tolist() == pytest.approx([25.0, 25.0])
    outs = []
    for k in range(2):
        png, svg = tmp_path / f"f{k}.png", tmp_path / f"f{k}.svg"
        xc_table.parity_figure(pd.DataFrame(t), png, svg, 0.15)
        outs.append((png.read_bytes(), svg.read_bytes()))
    assert outs[0] == outs[1]
    assert b"Date" not in outs[0][1]


def test_state_settings_override_the_stage_values(config):
    from stf.crosscheck import matched as xc_matched
    from stf.run.forcefield import forcefield_variables, numerics_for

    cfg = _with_states(
        {
            "plain": {},
            "dense": {
                "solid_fraction": 0.585,
                "roughness_a": 0.03,
                "shear_rates_1_per_s": [1000.0],
            },
        }
    )
    xc = cfg["crosscheck"]
    assert xc_matched.state_rates(xc, "plain") == [float(r) for r in xc["shear_rates_1_per_s"]]
    assert xc_matched.state_rates(xc, "dense") == [1000.0]
    assert xc_matched.state_solid_fraction(cfg, "plain") == config["suspension"]["solid_fraction"]
    assert xc_matched.state_solid_fraction(cfg, "dense") == 0.585
    assert (
        xc_matched.packing_label(0.585) == "phi0.585"
        and xc_matched.packing_label(0.57) == "phi0.57"
    )
    for state, eps in (("plain", xc["roughness_a"]), ("dense", 0.03)):
        spec = xc_matched.matched_spec(cfg, state, 1000.0)
        assert not set(xc_matched.STATE_SETTINGS) & (
            set(spec["interactions"]) | set(spec["numerics"])
        )
        ff = forcefield_variables(spec, numerics_for(spec))
        y = xc_matched.yade_parameters(spec, xc)
        assert y["roughness"] == eps and y["radius_scale"] == xc_matched.surface_scale(eps)
        assert ff["ff_hmin"] == pytest.approx(eps * xc_matched.surface_scale(eps), rel=1e-12)
    with pytest.raises(ValueError, match="unknown crosscheck state 'nope'"):
        xc_matched.state_rates(xc, "nope")


def test_state_particle_count_gets_its_own_packing(config):
    """A state's own n_particles names its own packing file; the stage's count keeps the
    short label, so the default states' files are unchanged."""
    from stf.crosscheck import matched as xc_matched

    n = int(config["crosscheck"]["n_particles"])
    cfg = _with_states(
        {
            "plain": {},
            "same_n": {"solid_fraction": 0.58, "n_particles": n},
            "big": {"solid_fraction": 0.58, "n_particles": 3 * n},
        }
    )
    phi0 = float(config["suspension"]["solid_fraction"])
    assert xc_matched.state_packing(cfg, "plain") == (xc_matched.packing_label(phi0), phi0, n)
    assert xc_matched.state_packing(cfg, "same_n") == ("phi0.58", 0.58, n)
    assert xc_matched.state_packing(cfg, "big") == (f"phi0.58_n{3 * n}", 0.58, 3 * n)
    spec = xc_matched.matched_spec(cfg, "big", 1000.0)
    assert "n_particles" not in spec["interactions"] and "n_particles" not in spec["numerics"]


def _series(strain, burst, eta, eta_burst, z_burst):
    in_burst = (strain >= burst[0]) & (strain < burst[1])
    return pd.DataFrame(
        {
            "strain": strain,
            "pair_eta_r": np.where(in_burst, eta_burst, eta),
            "contact_number": np.where(in_burst, z_burst, 1.0),
            "frictional_fraction": np.full(strain.size, 0.4),
        }
    )


def test_same_window_and_network_window_comparison():
    """Both engines on the same strain windows: all of [start, end), and only the bins where
    both form a frictional network (a jamming burst at the same strain in both)."""
    from stf.crosscheck import table as xc_table

    strain = np.arange(0.0, 5.0, 0.01)
    lam = _series(strain, (2.0, 2.5), 10.0, 100.0, 3.0)
    yade = _series(strain, (2.0, 2.5), 11.0, 110.0, 2.8)
    net = {"contact_number": 2.5, "frictional_fraction": 0.3}
    out = xc_table.window_comparison(lam, yade, 0.75, 5.0, 0.5, net, 0.15)
    assert out["network_strain"] == pytest.approx(0.5)
    assert out["pair_eta_r_lammps_network"] == pytest.approx(100.0)
    assert out["pair_eta_r_yade_network"] == pytest.approx(110.0)
    assert out["contact_number_yade_network"] == pytest.approx(2.8)
    assert out["network_relative_difference"] == pytest.approx(0.1) and out["network_agree"]
    fixed = (10.0 * 3.75 + 100.0 * 0.5) / 4.25
    assert out["pair_eta_r_lammps_fixed"] == pytest.approx(fixed, rel=1e-9)
    assert out["pair_eta_r_yade_fixed"] == pytest.approx(1.1 * fixed, rel=1e-9)
    # a burst in one engine only is not a network window
    yade_flowing = _series(strain, (2.0, 2.5), 11.0, 11.0, 1.0)
    out = xc_table.window_comparison(lam, yade_flowing, 0.75, 5.0, 0.5, net, 0.15)
    assert out["network_strain"] == 0.0 and not out["network_agree"]
    assert math.isnan(out["pair_eta_r_yade_network"])


def test_one_steady_window_for_both_engines():
    """The comparison on one window: from the later of the two detected steady starts to the
    earlier end; a stress step before the later start (one engine's transient) is left out of
    both engines' means, so equal steady stresses compare equal."""
    from stf.crosscheck import table as xc_table

    strain = np.arange(0.0, 5.0, 0.01)
    lam = _series(strain, (0.0, 2.0), 10.0, 30.0, 1.0)  # 30 until strain 2, then 10
    yade = _series(strain, (0.0, 2.0), 10.0, 5.0, 1.0)
    start, end = xc_table.steady_window(
        {"strain_start": 0.8, "strain_end": 4.99}, {"strain_start": 2.0, "strain_end": 4.9}
    )
    assert (start, end) == (2.0, 4.9)
    out = xc_table.steady_comparison(lam, yade, start, end, 0.15)
    assert out["pair_eta_r_lammps_steady"] == pytest.approx(10.0)
    assert out["pair_eta_r_yade_steady"] == pytest.approx(10.0)
    assert out["steady_pair_ratio"] == pytest.approx(1.0) and out["steady_agree"]
    assert (out["steady_strain_start"], out["steady_strain_end"]) == (2.0, 4.9)
    # the same series on LAMMPS's own (earlier) window would include its transient: the means
    # differ by far more than the tolerance, and the window is not stationary (its error, from
    # batch means of a window holding a step, is large enough that "agree within 2 errors"
    # would hide it: the common window is what compares)
    from stf import analysis

    own = xc_table.steady_comparison(lam, yade, 0.8, 4.9, 0.15)
    assert own["pair_eta_r_lammps_steady"] == pytest.approx(
        (30.0 * 1.2 + 10.0 * 2.91) / 4.11, rel=1e-2
    )
    assert own["steady_relative_difference"] > 0.4
    early = lam[(lam["strain"] >= 0.8) & (lam["strain"] <= 4.9)]["pair_eta_r"].to_numpy()
    assert not analysis.two_halves_consistent(early)


def test_study_overlay_adds_its_state_on_its_own_packing(config):
    """profiles/study/crosscheck.yaml, merged as snakemake --configfile merges it, validates,
    keeps the default states and packings and puts its state on an N = 300 packing; an
    out-of-range per-state n_particles is rejected naming the key."""
    import copy

    from snakemake.utils import update_config

    from stf.config import check_config
    from stf.crosscheck import matched as xc_matched

    schema = ROOT / "workflow" / "schemas" / "config.schema.yaml"
    raw = yaml.safe_load((ROOT / "config.yaml").read_text())
    overlay = yaml.safe_load((ROOT / "profiles" / "study" / "crosscheck.yaml").read_text())
    assert set(overlay) == {"crosscheck"}
    merged = copy.deepcopy(raw)
    update_config(merged, overlay)
    cfg = check_config(merged, schema)
    assert set(config["crosscheck"]["states"]) < set(cfg["crosscheck"]["states"])
    for state in config["crosscheck"]["states"]:
        assert xc_matched.state_packing(cfg, state) == xc_matched.state_packing(config, state)
    assert xc_matched.state_packing(cfg, "matched_network") == ("phi0.5875_n400", 0.5875, 400)
    bad = copy.deepcopy(merged)
    bad["crosscheck"]["states"]["matched_network"]["n_particles"] = 5
    with pytest.raises(
        ValueError, match=r"crosscheck.states.matched_network.n_particles = 5 .*\[10, 2000\]"
    ):
        check_config(bad, schema)
