"""The convergence matrix (stf.convergence, docs/convergence.md): the straight-line
extrapolation recovers a known limit at its stated coverage, a curved series is flagged by the
lack-of-fit test, a factor with one state gives NaN and a flag, and a convergence config that
varies nothing is refused naming the key."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from snakemake.utils import update_config

from stf import convergence_cost
from stf.config import ConfigError, check_config
from stf.convergence import (
    FACTORS,
    TABLE_COLUMNS,
    convergence_table,
    extrapolate,
    extrapolated_columns,
    fit_line,
)
from stf.geometry import periodic_plan
from stf.geometry.periodic import run_spec

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
PROFILE = ROOT / "profiles" / "convergence" / "convergence.yaml"


def series(x, intercept, slope, sigma, seeds, rng, curvature=0.0):
    """Runs of a synthetic factor series: ``seeds`` replicates per x, Gaussian noise sigma."""
    xs = np.repeat(np.asarray(x, dtype=float), seeds)
    ys = intercept + slope * xs + curvature * xs**2 + rng.normal(0.0, sigma, xs.size)
    groups = np.repeat([f"s{k}" for k in range(len(x))], seeds)
    return xs, ys, np.full(xs.size, sigma), groups


def test_line_recovers_intercept_and_slope_at_its_stated_rate() -> None:
    """3 Stokes numbers x 2 seeds, noise of known sigma: the intercept (the St -> 0 value) and
    slope lie within one stated error of the truth in 68.3 % of the draws or more (the Birge
    scaling only widens: <= 80 %), within two in ~95 %; the estimates are unbiased."""
    rng = np.random.default_rng(20261220)
    truth = (500.0, -8000.0)  # eta_r(St) = 500 - 8000 St: -32 % at St 0.02
    hits1, hits2, slopes, intercepts = [], [], [], []
    for _ in range(2000):
        fit = fit_line(*series([0.02, 0.01, 0.005], *truth, 20.0, 2, rng))
        z = abs(fit.intercept - truth[0]) / fit.intercept_err
        hits1.append(z < 1.0)
        hits2.append(z < 2.0)
        slopes.append(abs(fit.slope - truth[1]) / fit.slope_err < 1.0)
        intercepts.append(fit.intercept)
    assert 0.683 - 0.02 <= np.mean(hits1) <= 0.80
    assert 0.95 - 0.015 <= np.mean(hits2) <= 0.99
    assert 0.683 - 0.02 <= np.mean(slopes) <= 0.80
    assert np.mean(intercepts) == pytest.approx(truth[0], abs=3 * 20.0 / math.sqrt(2000))


def test_noise_free_line_is_exact_and_its_form_ok() -> None:
    x = np.array([0.02, 0.02, 0.01, 0.01, 0.005, 0.005])
    jitter = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])  # pure error only, symmetric
    fit = fit_line(x, 300.0 + 2000.0 * x + jitter, np.ones(6), ["a", "a", "b", "b", "c", "c"])
    assert fit.intercept == pytest.approx(300.0, abs=1e-9)
    assert fit.slope == pytest.approx(2000.0, rel=1e-9)
    assert fit.lack_of_fit_p == pytest.approx(1.0)
    assert fit.form(0.05) == "ok"


def test_a_curved_series_is_flagged_by_the_lack_of_fit_test() -> None:
    """eta_r = 500 - 8e5 St^2 (-64 % at St 0.02, -4 % at 0.005) with 1 % noise: the best line
    misses the middle state's runs by 5.1 errors each (7.3 errors of their mean); flagged
    misfit in nearly every draw, while straight series with the same noise are flagged at
    about the test's level (5 %)."""
    rng = np.random.default_rng(7)
    x = [0.02, 0.01, 0.005]
    curved = [fit_line(*series(x, 500.0, 0.0, 5.0, 2, rng, -8.0e5)).form(0.05) for _ in range(200)]
    straight = [fit_line(*series(x, 500.0, -8000.0, 5.0, 2, rng)).form(0.05) for _ in range(2000)]
    assert curved.count("misfit") >= 190
    assert 0.02 <= straight.count("misfit") / len(straight) <= 0.09


def test_the_form_test_does_not_depend_on_underestimated_errors() -> None:
    """Seeds scattering 5x beyond their stated errors (the thickened branch's blocking errors):
    the F test compares the lack of fit with the seeds' own scatter, so a straight series is
    still flagged at about 5 %, and the Birge ratio restores the intercept's coverage."""
    rng = np.random.default_rng(11)
    flagged, hits = 0, 0
    for _ in range(2000):
        xs, ys, es, groups = series([0.02, 0.01, 0.005], 500.0, -8000.0, 25.0, 3, rng)
        fit = fit_line(xs, ys, es / 5.0, groups)
        flagged += fit.form(0.05) == "misfit"
        hits += abs(fit.intercept - 500.0) < 2.0 * fit.intercept_err
    assert 0.02 <= flagged / 2000 <= 0.09
    assert hits / 2000 >= 0.88  # Birge-scaled 2 SE with 7 dof: ~91 %


def test_one_state_is_missing_and_two_are_unchecked() -> None:
    one = fit_line([0.02, 0.02], [500.0, 510.0], [10.0, 10.0], ["a", "a"])
    assert math.isnan(one.intercept) and one.form(0.05) == "missing"
    two = fit_line([0.02, 0.02, 0.01, 0.01], [500.0, 510, 450, 440], [10.0] * 4, list("aabb"))
    assert two.intercept == pytest.approx(385.0)  # means 505 at 0.02, 445 at 0.01
    assert two.form(0.05) == "unchecked"


FACTOR_STATES = {
    "stokes": ["frictional", "st010", "st005"],
    "stiffness": ["frictional", "stiff2", "stiff4"],
    "strain": ["frictional", "strain5", "strain12"],
    "size": ["strain12", "n2000", "n4000"],
}
#: the synthetic matrix's settings per state: St, k, N, steady strain
SETTINGS = {
    "frictional": (0.02, 2.0e5, 500, 1.5),
    "st010": (0.01, 2.0e5, 500, 1.5),
    "st005": (0.005, 2.0e5, 500, 1.5),
    "stiff2": (0.02, 4.0e5, 500, 1.5),
    "stiff4": (0.02, 8.0e5, 500, 1.5),
    "strain5": (0.02, 2.0e5, 500, 3.9),
    "strain12": (0.02, 2.0e5, 500, 10.5),
    "n2000": (0.02, 2.0e5, 2000, 10.5),
    "n4000": (0.02, 2.0e5, 4000, 10.5),
}


def synthetic_table(eta_limit: float, skip: tuple[str, ...] = ()) -> pd.DataFrame:
    """An exactly additive matrix, eta = eta_limit - 4000 St + 2e7/k + 5e4/N - 30/strain, two
    seeds +-1 around it, at one point (phi 0.57, 1000 1/s)."""
    rows = []
    for state, (st, k, n, strain) in SETTINGS.items():
        if state in skip:
            continue
        eta = eta_limit - 4000.0 * st + 2.0e7 / k + 5.0e4 / n - 30.0 / strain
        for seed, noise in ((1, 1.0), (2, -1.0)):
            rows.append(
                {
                    "state": state,
                    "phi": 0.57 + 1e-5 * (seed - 1.5) * (n / 500),  # each packing's own phi
                    "control": "rate",
                    "shear_rate_1_per_s": 1000.0,
                    "imposed_shear_stress_pa": float("nan"),
                    "n_particles": n,
                    "stokes_number": st,
                    "contact_stiffness_reduced": k,
                    "overlap_max_over_a": 0.01,
                    "strain_steady": strain,
                    "relative_viscosity": eta + noise,
                    "relative_viscosity_err": 1.0,
                    "seed": seed,
                    "stationary": True,
                }
            )
    return pd.DataFrame(rows, columns=TABLE_COLUMNS)


def test_the_additive_matrix_extrapolates_to_its_limit() -> None:
    """Production 500 - 80 + 100 + 100 - 20 = 600; shifts -80 (St) ... sum to the limit 500;
    sys_err_<f> = |shift_f| along each factor, their sum in quadrature."""
    out = extrapolate(synthetic_table(500.0), FACTOR_STATES, "frictional")
    assert list(out.columns) == extrapolated_columns()
    row = out.iloc[0]
    assert row["relative_viscosity_production"] == pytest.approx(600.0)
    assert row["relative_viscosity_extrapolated"] == pytest.approx(500.0)
    expected = {"stokes": 80.0, "stiffness": 100.0, "size": 100.0, "strain": 30.0 / 1.5}
    for factor, shift in expected.items():
        assert row[f"sys_err_{factor}"] == pytest.approx(shift), factor
        assert row[f"form_{factor}"] == "ok", factor
    total = math.sqrt(sum(v**2 for v in expected.values()))
    assert row["relative_viscosity_sys_err"] == pytest.approx(total)
    assert 0 < row["relative_viscosity_stat_err"] < 5.0


def test_a_factor_with_one_state_gives_nan_and_a_flag() -> None:
    out = extrapolate(synthetic_table(500.0, skip=("st010", "st005")), FACTOR_STATES, "frictional")
    row = out.iloc[0]
    assert row["form_stokes"] == "missing"
    assert math.isnan(row["sys_err_stokes"])
    assert math.isnan(row["relative_viscosity_extrapolated"])
    assert math.isnan(row["relative_viscosity_sys_err"])
    assert row["sys_err_stiffness"] == pytest.approx(100.0)  # the others still reported


def test_a_factor_the_config_does_not_vary_is_not_run() -> None:
    factors = {k: v for k, v in FACTOR_STATES.items() if k != "size"}
    row = extrapolate(synthetic_table(500.0), factors, "frictional").iloc[0]
    assert row["form_size"] == "not_run" and math.isnan(row["sys_err_size"])
    assert row["relative_viscosity_extrapolated"] == pytest.approx(600.0 - 80 + 100 - 20)


def test_convergence_table_has_one_row_per_run_of_its_states() -> None:
    runs = pd.DataFrame(
        {
            "state": ["frictional", "st010", "frictionless"],
            "phi": [0.57] * 3,
            "control": ["rate"] * 3,
            "shear_rate_1_per_s": [1000.0] * 3,
            "imposed_shear_stress_pa": [float("nan")] * 3,
            "n_particles": [500] * 3,
            "stokes_number": [0.02, 0.01, 0.02],
            "contact_stiffness_reduced": [1.9e5] * 3,
            "max_overlap": [0.011, 0.012, 0.004],
            "strain_start": [1.2, 1.0, 1.0],
            "strain_end": [2.5, 2.5, 2.5],
            "relative_viscosity": [500.0, 400.0, 30.0],
            "relative_viscosity_err": [40.0, 30.0, 1.0],
            "seed": [1, 1, 1],
            "stationary": [True, True, True],
            "engine": ["lammps"] * 3,
        }
    )
    table = convergence_table(runs, ["frictional", "st010"])
    assert list(table.columns) == TABLE_COLUMNS
    assert list(table["state"]) == ["frictional", "st010"]
    assert list(table["strain_steady"]) == pytest.approx([1.3, 1.5])
    assert list(table["overlap_max_over_a"]) == [0.011, 0.012]


# ---- the configuration --------------------------------------------------------------------
@pytest.fixture(scope="module")
def profile_config() -> dict:
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    update_config(config, yaml.safe_load(PROFILE.read_text()))
    return config


def _lines(config: dict) -> list[str]:
    with pytest.raises(ConfigError) as info:
        check_config(config, SCHEMA)
    return info.value.lines


def test_the_profile_is_valid_and_sets_each_states_cell(profile_config: dict) -> None:
    config = check_config(copy.deepcopy(profile_config), SCHEMA)
    assert set(config["convergence"]["factors"]) == set(FACTORS)
    spec = run_spec(config, "strain12", 1000.0, phi=0.58, seed=20261213)
    assert spec["run"]["strain"] == 12.0
    assert run_spec(config, "frictional", 1000.0)["run"]["strain"] == 2.5
    lead = "results/packing/packing.data"
    assert periodic_plan.packing_file(config, "0.5800", "20261213", lead, "n2000") == (
        "results/micro/periodic/packings/n2000/phi0.5800_seed20261213.data"
    )
    assert periodic_plan.packing_file(config, "0.5800", "20261213", lead, "st010") == (
        "results/micro/periodic/packings/phi0.5800_seed20261213.data"
    )
    assert periodic_plan.state_value(config, "n4000", "mpi_tasks") == 2
    assert periodic_plan.state_value(config, "n2000", "mpi_tasks") == 1


@pytest.mark.parametrize(
    ("overlay", "key"),
    [
        ({"stokes": ["frictional"]}, "convergence.factors.stokes"),
        ({"size": ["frictional", "st010"]}, "convergence.factors.size"),  # same N: varies nothing
        ({"stiffness": ["frictional", "nosuch"]}, "convergence.factors.stiffness"),
    ],
)
def test_a_series_that_varies_nothing_is_refused_naming_the_key(
    profile_config: dict, overlay: dict, key: str
) -> None:
    config = copy.deepcopy(profile_config)
    config["convergence"]["factors"].update(overlay)
    lines = _lines(config)
    assert len(lines) == 1 and lines[0].startswith(f"{key} = "), lines


def test_a_series_must_start_at_the_production_setting(profile_config: dict) -> None:
    """The shift to the limit is measured from a series' first state: listed out of order, a
    series would extrapolate from the wrong point, so it is refused."""
    config = copy.deepcopy(profile_config)
    config["convergence"]["factors"]["stokes"] = ["st010", "frictional", "st005"]
    lines = _lines(config)
    assert len(lines) == 1 and lines[0].startswith("convergence.factors.stokes = "), lines
    assert "first state must have the production state's" in lines[0]


def test_a_states_strain_must_hold_the_steady_window(profile_config: dict) -> None:
    config = copy.deepcopy(profile_config)
    config["periodic"]["states"]["strain5"]["strain"] = 2.0
    lines = _lines(config)
    assert lines == [
        "periodic.transient_strain = 1.0 is invalid: must be <= periodic.states.strain5.strain - "
        "periodic.min_steady_strain = 0.8"
    ]


def test_the_cost_estimate_scales_as_its_numerics_say() -> None:
    """Contact-limited time steps (every run of the profile): steps ~ sqrt(k) (x4 stiffness: x2)
    and ~ 1/sqrt(St) (St / 4: x2); atom-steps ~ N at a fixed strain; strain 12 / 2.5."""
    costs = convergence_cost.run_costs(convergence_cost.load_config([PROFILE], ROOT))
    at = costs[(costs["control"] == "rate") & (costs["point"] == 1000.0)].set_index("state")
    base = at.loc["frictional", "steps_per_run"]
    assert at.loc["stiff4", "steps_per_run"] == pytest.approx(2.0 * base, rel=1e-4)
    assert at.loc["st005", "steps_per_run"] == pytest.approx(2.0 * base, rel=1e-4)
    assert at.loc["strain12", "steps_per_run"] == pytest.approx(12.0 / 2.5 * base, rel=1e-4)
    assert at.loc["n4000", "atom_steps"] == pytest.approx(8.0 * at.loc["strain12", "atom_steps"])
    assert costs["runs"].sum() == 100


def test_the_figure_draws_each_series_down_to_its_limit(tmp_path: Path) -> None:
    """Three panels (St, 1/k, 1/N); each with its states' means and the line's intercept at
    x = 0 (the limit along that factor: 500 + the other factors' production terms)."""
    from stf import convergence_figures, plotting

    fig = convergence_figures.convergence_figure(synthetic_table(500.0), FACTOR_STATES)
    assert len(fig.axes) == 3
    limits = [
        [ln.get_ydata()[0] for ln in ax.get_lines() if ln.get_label() == "_limit"]
        for ax in fig.axes
    ]
    # St panel: 500 + 100 (k) + 100 (N) - 20 (strain); k panel: 500 - 80 + 100 - 20;
    # N panel (at strain 10.5): 500 - 80 + 100 - 30 / 10.5
    assert limits[0] == [pytest.approx(680.0)]
    assert limits[1] == [pytest.approx(500.0)]
    assert limits[2] == [pytest.approx(520.0 - 30.0 / 10.5)]
    plotting.save_figure(fig, tmp_path / "c.png", data=str(tmp_path / "c.csv"))
    assert (tmp_path / "c.png").stat().st_size > 0
