"""The oscillatory stage without LAMMPS: the Fourier projection on synthetic stress signals
with known G', G'' and I3, the numerics of an oscillation (stf.units.oscillation_numerics), the
config checks and the seed average."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from stf import units
from stf.config import ConfigError, check_config
from stf.geometry import periodic, periodic_plan
from stf.run.oscillatory_analysis import cycle_moduli
from stf.run.periodic_oscillatory import OSCILLATORY_COLUMNS, oscillation_for
from stf.run.seed_average import oscillatory_seed_average

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


@pytest.fixture(scope="module")
def default_config() -> dict:
    return check_config(yaml.safe_load((ROOT / "config.yaml").read_text()), SCHEMA)


def synthetic(
    n_cycles: int, m: int, gamma0: float, g1: float, g2: float, i3: float, noise: float, seed=1
) -> np.ndarray:
    """gamma0 (G' sin + G'' cos) + I3 sin(3 theta + 0.7) + white noise, M samples per cycle."""
    theta = 2.0 * math.pi * np.arange(n_cycles * m) / m
    rng = np.random.default_rng(seed)
    signal = gamma0 * (g1 * np.sin(theta) + g2 * np.cos(theta)) + i3 * np.sin(3 * theta + 0.7)
    return signal + 0.5 * np.sin(5 * theta) + 0.2 + noise * rng.standard_normal(theta.size)


def test_fourier_projection_recovers_known_moduli_exactly() -> None:
    gamma0, g1, g2, i3 = 0.02, 3.0, 11.0, 0.004
    moduli = cycle_moduli(synthetic(10, 64, gamma0, g1, g2, i3, 0.0), gamma0, 64)
    assert moduli.n_cycles == 10
    np.testing.assert_allclose(moduli.storage, g1, rtol=1e-12)
    np.testing.assert_allclose(moduli.loss, g2, rtol=1e-12)
    np.testing.assert_allclose(moduli.i3_over_i1, i3 / (gamma0 * math.hypot(g1, g2)), rtol=1e-10)
    assert moduli.stationary
    assert moduli.mean_err(moduli.loss)[1] == pytest.approx(0.0, abs=1e-12)


def test_fourier_errors_are_the_scatter_over_cycles() -> None:
    """With white noise s the per-cycle G' has std s sqrt(2/M) / gamma0: the mean is within
    a few errors and the error is the scatter's std / sqrt(n)."""
    gamma0, m, n, s = 0.1, 64, 40, 0.05
    moduli = cycle_moduli(synthetic(n, m, gamma0, 2.0, 5.0, 0.0, s, seed=3), gamma0, m)
    expected = s * math.sqrt(2.0 / m) / gamma0 / math.sqrt(n)
    for values, true in ((moduli.storage, 2.0), (moduli.loss, 5.0)):
        mean, err = moduli.mean_err(values)
        assert 0.7 * expected < err < 1.3 * expected
        assert abs(mean - true) < 4 * err


def test_a_partial_cycle_is_dropped_and_a_drift_is_not_stationary() -> None:
    gamma0, m = 0.05, 32
    signal = synthetic(10, m, gamma0, 1.0, 4.0, 0.0, 0.0)
    assert cycle_moduli(np.append(signal, [9.0] * (m - 1)), gamma0, m).n_cycles == 10
    ramp = np.linspace(1.0, 2.0, signal.size)  # G'' grows by a factor 2 over the run
    theta = 2.0 * math.pi * np.arange(signal.size) / m
    drifting = cycle_moduli(gamma0 * 4.0 * ramp * np.cos(theta), gamma0, m)
    assert not drifting.stationary
    # the halves' mean ramps differ by 160 / 319 of samples 0..319, the mean is 1 + 159.5 / 319
    assert drifting.loss_drift == pytest.approx((160 / 319) / (1 + 159.5 / 319), rel=2e-3)
    assert cycle_moduli(signal, gamma0, m).loss_drift == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(ValueError, match="no whole cycle"):
        cycle_moduli(signal[: m - 1], gamma0, m)


def test_oscillation_numerics_follow_omega_and_the_peak_rate() -> None:
    """Density from St = rho* omega* / eta_f*, reference force at gamma0 omega*, a period of a
    whole number of samples and steps, the time step at most run_numerics' at the same omega*."""
    kw = dict(
        stokes_number=0.02,
        target_overlap=0.01,
        force_floor=1.0,
        force_per_rate=3000.0,
        h_min=0.01,
    )
    omega, gamma0, m = 2.66, 0.5, 64
    osc = units.oscillation_numerics(omega, gamma0, m, **kw)
    nm = osc.numerics
    assert nm.density == pytest.approx(0.02 * units.ETA_F_REDUCED / omega, rel=1e-12)
    assert nm.stokes_number == pytest.approx(0.02, rel=1e-12)
    assert nm.reference_force == pytest.approx(3000.0 * gamma0 * omega, rel=1e-12)
    assert osc.steps_per_cycle % m == 0
    assert osc.timestep * osc.steps_per_cycle == pytest.approx(2 * math.pi / omega, rel=1e-14)
    steady = units.run_numerics(omega, reference_rate=gamma0 * omega, **kw)
    assert steady.timestep * (1 - m * steady.timestep * omega / (2 * math.pi)) <= osc.timestep
    assert osc.timestep <= steady.timestep
    # above gamma0 = 1 the peak rate's Stokes number is held at the target instead
    large = units.oscillation_numerics(omega, 4.0, m, **kw).numerics
    assert large.density == pytest.approx(0.02 * units.ETA_F_REDUCED / (4.0 * omega), rel=1e-12)
    # below the force floor the stiffness no longer depends on the amplitude
    low = units.oscillation_numerics(omega, 1e-5, m, **kw).numerics
    assert low.reference_force == 1.0
    with pytest.raises(ValueError, match="positive"):
        units.oscillation_numerics(omega, 0.0, m, **kw)


def test_omega_and_the_physical_stokes_number_of_oscillation(default_config: dict) -> None:
    spec = periodic.oscillatory_run_spec(default_config, "frictional", 1000.0, 0.01)
    u = units.ReducedUnits.from_config(spec)
    osc = oscillation_for(spec)
    assert osc.angular_frequency == pytest.approx(2 * math.pi * 1000.0 * u.time_s, rel=1e-12)
    rho, eta, a = 2000.0, 0.05, 250e-9  # silica in PEG 200: rho omega a^2 / eta
    sus = spec["suspension"]
    assert (sus["particle_density_kg_m3"], sus["fluid_viscosity_pa_s"], u.radius_m) == (
        pytest.approx(rho, rel=0.1),
        pytest.approx(eta, rel=0.5),
        pytest.approx(a),
    )
    expected = sus["particle_density_kg_m3"] * 2 * math.pi * 1000.0 * a**2 / eta
    assert u.oscillation_stokes_number(1000.0) == pytest.approx(
        expected * eta / sus["fluid_viscosity_pa_s"], rel=1e-12
    )
    assert spec["shear_rate_1_per_s"] == pytest.approx(2 * math.pi * 1000.0 * 0.01)


@pytest.mark.parametrize(
    ("overlay", "expected"),
    [
        (
            {"strain_amplitudes": [0.0]},
            "oscillatory.strain_amplitudes[0] = 0.0 is invalid: must be a number in (0, 100]",
        ),
        (
            {"frequencies_hz": [100.0, -1.0]},
            "oscillatory.frequencies_hz[1] = -1.0 is invalid: must be a number in (0, 1e+09]",
        ),
        (
            {"cycles": 4, "transient_cycles": 4},
            "oscillatory.cycles = 4 is invalid: must be > oscillatory.transient_cycles = 4",
        ),
        (
            {"states": ["dry"]},
            "oscillatory.states[0] = 'dry' is invalid: must be one of periodic.states",
        ),
    ],
)
def test_bad_oscillatory_input_is_refused_naming_key_and_range(
    default_config: dict, overlay: dict, expected: str
) -> None:
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["oscillatory"] = overlay
    with pytest.raises(ConfigError) as info:
        check_config(config, SCHEMA)
    assert expected in str(info.value)


def test_the_default_run_has_a_small_set_and_the_profile_a_converged_cycle_count(
    default_config: dict,
) -> None:
    """config.yaml: 1 frequency x 2 amplitudes of the frictional state on 100 spheres, 4
    analysed cycles; the profile: the steady runs' packing, >= 10 analysed cycles."""
    osc = default_config["oscillatory"]
    assert osc["enabled"] is True and osc["states"] == ["frictional"]
    assert len(osc["frequencies_hz"]) == 1 and len(osc["strain_amplitudes"]) == 2
    assert periodic_plan.oscillatory_particles(default_config, "frictional") == 100
    assert periodic_plan.oscillatory_law_available(default_config)
    runs = periodic_plan.oscillatory_runs(default_config)
    assert runs == [
        "results/micro/periodic/oscillatory_runs/frictional/phi0.5700_seed20261212/f1000_g0.01",
        "results/micro/periodic/oscillatory_runs/frictional/phi0.5700_seed20261212/f1000_g0.1",
    ]
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["oscillatory"].update(  # merged key by key over config.yaml's, as Snakemake does
        yaml.safe_load((ROOT / "profiles" / "oscillatory" / "oscillatory.yaml").read_text())[
            "oscillatory"
        ]
    )
    checked = check_config(config, SCHEMA)
    runs = periodic_plan.oscillatory_runs(checked)
    assert checked["oscillatory"]["enabled"] is True
    assert checked["oscillatory"]["cycles"] - checked["oscillatory"]["transient_cycles"] >= 10
    assert periodic_plan.oscillatory_particles(checked, "frictional") == 500
    assert len(runs) == 4
    assert runs[0].endswith("frictional/phi0.5700_seed20261212/f1000_g0.01")


def test_seed_average_of_the_oscillatory_rows() -> None:
    base = {c: 1.0 for c in OSCILLATORY_COLUMNS}
    base |= {"state": "frictional", "phi": 0.57, "frequency_hz": 100.0, "strain_amplitude": 0.01}
    rows = []
    for seed, g1, stationary in ((1, 10.0, True), (2, 14.0, False)):
        row = copy.deepcopy(base)
        row |= {"seed": seed, "storage_modulus_pa": g1, "storage_modulus_err_pa": 0.1}
        row |= {"stationary": stationary, "n_cycles": 10, "max_overlap": 0.01 * seed}
        rows.append(row)
    table = oscillatory_seed_average(pd.DataFrame(rows, columns=OSCILLATORY_COLUMNS))
    assert len(table) == 1
    row = table.iloc[0]
    assert row["storage_modulus_pa"] == 12.0
    assert row["storage_modulus_err_pa"] == pytest.approx(
        np.std([10.0, 14.0], ddof=1) / math.sqrt(2)
    )
    assert (row["n_seeds"], row["seeds"], bool(row["stationary"])) == (2, "1;2", False)
    assert row["max_overlap"] == 0.02 and row["n_cycles"] == 10


def test_the_grid_profile_spans_the_plate_band_and_the_linear_regime() -> None:
    """profiles/oscillatory_grid: >= 3 frequencies over two decades of the plate's band, >= 6
    amplitudes log-spaced from 1e-4 to 1, >= 10 analysed cycles, both states: 36 runs."""
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    grid = yaml.safe_load(
        (ROOT / "profiles" / "oscillatory_grid" / "oscillatory_grid.yaml").read_text()
    )
    config["oscillatory"].update(grid["oscillatory"])
    osc = check_config(config, SCHEMA)["oscillatory"]
    f, g = np.array(osc["frequencies_hz"]), np.array(osc["strain_amplitudes"])
    assert f.size >= 3 and f.min() <= 100.0 and f.max() >= 1e4
    assert g.size >= 6 and g.min() <= 1e-4 and g.max() >= 1.0
    np.testing.assert_allclose(np.diff(np.log10(g)), 0.8, atol=0.005)  # log-spaced
    assert osc["cycles"] - osc["transient_cycles"] >= 10
    assert osc["states"] == ["frictional", "frictionless"]
    assert len(periodic_plan.oscillatory_runs(check_config(config, SCHEMA))) == 36


def test_the_stiffness_profile_changes_only_the_contact_force_scale() -> None:
    """profiles/oscillatory_stiffness: the production state and copies whose only differences
    are the contact force scale x2 and x4 (contact_force_per_rate and contact_force_floor
    together), at the grid's cycles and cell, the two largest amplitudes, no steady runs."""
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    over = yaml.safe_load(
        (ROOT / "profiles" / "oscillatory_stiffness" / "oscillatory_stiffness.yaml").read_text()
    )
    grid = yaml.safe_load(
        (ROOT / "profiles" / "oscillatory_grid" / "oscillatory_grid.yaml").read_text()
    )["oscillatory"]
    config["periodic"]["states"].update(over["periodic"]["states"])
    config["oscillatory"].update(over["oscillatory"])
    resolved = check_config(config, SCHEMA)
    states, osc = resolved["periodic"]["states"], resolved["oscillatory"]
    base = resolved["numerics"]
    for name, factor in (("stiff2", 2.0), ("stiff4", 4.0)):
        own = dict(states[name])
        assert own.pop("contact_force_per_rate") == factor * base["contact_force_per_rate"]
        assert own.pop("contact_force_floor") == factor * base["contact_force_floor"]
        assert own == {"shear_rates_1_per_s": [], "shear_stresses_pa": []}
        assert periodic_plan.rate_runs(resolved, name) == []
    assert osc["states"] == ["frictional", "stiff2", "stiff4"]
    assert (osc["cycles"], osc["transient_cycles"]) == (grid["cycles"], grid["transient_cycles"])
    assert osc["strain_amplitudes"] == grid["strain_amplitudes"][-2:]
    assert osc["n_particles"] == 100 and len(periodic_plan.oscillatory_runs(resolved)) == 6
