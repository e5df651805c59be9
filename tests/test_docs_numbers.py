"""Numbers in docs/: generated from the published tables (stf.docs_numbers), or a provenance
note naming a commit of the history and how the run was made."""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from stf import docs_numbers

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
#: pages without numbers of a run (method, layout, how to run; repulsion.md: closed forms of
#: the inputs and literature values)
NO_RUN_NUMBERS = {
    "index.md",
    "figures.md",
    "cluster.md",
    "tests.md",
    "configuration.md",
    "repulsion.md",
}
NOTE = re.compile(
    r"\*Provenance(?: of [^:*]+)?:\s+commit\s+(?P<sha>[0-9a-f]{7,40}),\s+(?P<how>`[^`]+`|"
    r"command\s+not\s+recorded|the\s+(?:command|commands|calls)\s+(?:above|below|under|of|named))"
)
COMMIT = re.compile(r"\bcommits?\s+([0-9a-f]{7,40})\b")


def _block(name: str) -> str:
    start = f"<!-- generated:{name} (python -m stf.docs_numbers; do not edit) -->"
    return f"{start}\nold\n<!-- generated:end -->"


def _runs(folder: Path) -> None:
    base = dict(phi=0.57, seed=7, reduced_shear_rate=0.1, contact_number=3.04,
                frictional_fraction=0.412, max_overlap=0.0093, stationary=True)  # fmt: skip
    rows = [
        base | dict(state="frictional", control="rate", shear_rate_1_per_s=100.0,
                    imposed_shear_stress_pa=float("nan"), relative_viscosity=294.6,
                    relative_viscosity_err=36.4, viscosity_pa_s=14.73, shear_stress_pa=1473.0,
                    shear_stress_err_pa=182.0, shear_rate_err_1_per_s=0.0),
        base | dict(state="frictional", control="stress", shear_rate_1_per_s=74.21,
                    imposed_shear_stress_pa=300.0, relative_viscosity=82.2,
                    relative_viscosity_err=4.23, viscosity_pa_s=4.11, shear_stress_pa=305.0,
                    shear_stress_err_pa=13.4, shear_rate_err_1_per_s=1.98, stationary=False),
        base | dict(state="frictional", control="rate", shear_rate_1_per_s=10.0, seed=8,
                    imposed_shear_stress_pa=float("nan"), relative_viscosity=1.0,
                    relative_viscosity_err=0.1, viscosity_pa_s=0.05, shear_stress_pa=0.5,
                    shear_stress_err_pa=0.1, shear_rate_err_1_per_s=0.0),
    ]  # fmt: skip
    (folder / "study").mkdir(parents=True, exist_ok=True)
    pd.DataFrame(rows).to_csv(folder / "study" / "periodic_viscosity_runs.csv", index=False)


def test_periodic_runs_quote_one_packing_per_control(tmp_path: Path) -> None:
    _runs(tmp_path)
    rate = docs_numbers.periodic_runs(tmp_path, phi="0.57", seed="7")
    assert rate[2] == "| frictional | 100 | 0.1 | 295 +- 36 | 14.7 | 3.04 | 0.41 | 0.009 a | yes |"
    assert len(rate) == 3  # the other seed's run is left out
    stress = docs_numbers.periodic_runs(tmp_path, phi="0.57", seed="7", control="stress")
    assert stress[2] == (
        "| frictional | 300 | 305 +- 13 | 74.2 +- 2.0 | 82.2 +- 4.2 | 3.04 | 0.41 | 0.009 a | no |"
    )
    with pytest.raises(ValueError, match="no rate-controlled runs at phi = 0.5, seed 7"):
        docs_numbers.periodic_runs(tmp_path, phi="0.5", seed="7")


def test_campaign_tables_quote_one_phi_and_state_in_order(tmp_path: Path) -> None:
    """A published campaign's stress rows (with the rate's fluctuations), rate rows and the
    loop's stability rows: one phi and state, sorted, the control's rows left out."""
    folder = tmp_path / "dst"
    folder.mkdir()
    base = dict(phi=0.5700000000000002, n_seeds=2, stress_held=True, stationary=True,
                contact_number=1.84, frictional_fraction=0.251)  # fmt: skip
    stress = [
        base | dict(state="frictional", imposed_shear_stress_pa=223.0, shear_stress_pa=224.7,
                    shear_stress_err_pa=0.4, shear_rate_1_per_s=25.1, shear_rate_err_1_per_s=1.3,
                    relative_viscosity=180.0, relative_viscosity_err=12.0,
                    shear_rate_rel_std=0.372, rate_fraction_below_mean=0.55,
                    rate_fraction_above_mean=0.45),
        base | dict(state="frictional", imposed_shear_stress_pa=100.0, shear_stress_pa=100.7,
                    shear_stress_err_pa=0.7, shear_rate_1_per_s=28.1, shear_rate_err_1_per_s=1.1,
                    relative_viscosity=71.9, relative_viscosity_err=3.3,
                    shear_rate_rel_std=0.155, rate_fraction_below_mean=0.5,
                    rate_fraction_above_mean=0.5, stationary=False),
        base | dict(state="frictionless", imposed_shear_stress_pa=100.0, shear_stress_pa=1.0,
                    shear_stress_err_pa=0.1, shear_rate_1_per_s=1.0, shear_rate_err_1_per_s=0.1,
                    relative_viscosity=1.0, relative_viscosity_err=0.1, shear_rate_rel_std=0.1,
                    rate_fraction_below_mean=0.5, rate_fraction_above_mean=0.5),
    ]  # fmt: skip
    pd.DataFrame(stress).to_csv(folder / "flow_curve_stress.csv", index=False)
    rows = docs_numbers.onset_stress(tmp_path, folder="dst", phi="0.57", state="frictional")
    assert len(rows) == 4 and rows[2].startswith("| 100 | 100.70 +- 0.70 | 28.1 +- 1.1 |")
    assert rows[3] == ("| 223 | 224.70 +- 0.40 | 25.1 +- 1.3 | 180 +- 12 | 1.84 | 0.25 | 0.372 | "
                       "0.55 / 0.45 | 2 | yes | yes |")  # fmt: skip
    rate = [base | dict(state="frictional", shear_rate_1_per_s=g, shear_stress_pa=t,
                        shear_stress_err_pa=e, relative_viscosity=t / g / 0.05,
                        relative_viscosity_err=e / g / 0.05)
            for g, t, e in ((30.0, 599.0, 130.0), (24.0, 45.8, 0.9))]  # fmt: skip
    pd.DataFrame(rate).to_csv(folder / "flow_curve_rate.csv", index=False)
    rows = docs_numbers.campaign_rates(tmp_path, folder="dst", phi="0.57", state="frictional")
    assert [r.split(" | ")[0] for r in rows[2:]] == ["| 24", "| 30"]
    assert rows[3] == "| 30 | 599 +- 130 | 399 +- 87 | 1.84 | 0.25 | 2 | yes |"
    stability = [dict(state="frictional", phi=0.57, shear_rate_low_1_per_s=24.0,
                      shear_rate_high_1_per_s=30.0, viscosity_slope_s=0.91,
                      viscosity_slope_s_err=0.03, stress_falls=False, relaxation_strain=0.12,
                      relaxation_strain_err=0.02, critical_relaxation_strain=0.0,
                      loop_holds=True)]  # fmt: skip
    pd.DataFrame(stability).to_csv(folder / "controller_stability.csv", index=False)
    rows = docs_numbers.controller_stability(tmp_path, folder="dst", phi="0.57", state="frictional")
    assert rows[2] == "| 24-30 | 0.910 +- 0.030 | no | 0.120 +- 0.020 | 0 | yes |"
    with pytest.raises(ValueError, match="no rows of state frictional at phi = 0.58 in dst/"):
        docs_numbers.campaign_rates(tmp_path, folder="dst", phi="0.58", state="frictional")


def test_cone_plate_stress_row_against_the_rate_cell_at_its_stress(tmp_path: Path) -> None:
    """The rate cell's rate at the measured stress is the log-log interpolation of its rows;
    its eta_r there is the stress row's eta_r times gd(stress row) / gd(rate cell)."""
    common = dict(cone_torque_reduced=100.0, stress_torque_reduced=108.0, stationary=False)
    rows = [
        common | dict(control="rate", shear_rate_1_per_s=10.0, shear_stress_pa=10.0,
                      viscosity_pa_s=1.0),
        common | dict(control="rate", shear_rate_1_per_s=1000.0, shear_stress_pa=1000.0,
                      viscosity_pa_s=1.0),
        common | dict(control="stress", imposed_shear_stress_pa=40.0, shear_stress_pa=42.0,
                      shear_stress_err_pa=0.5, shear_rate_1_per_s=50.0, relative_viscosity=16.8,
                      relative_viscosity_err=0.2, core_shear_rate_1_per_s=44.2),
    ]  # fmt: skip
    (tmp_path / "study").mkdir()
    pd.DataFrame(rows).to_csv(tmp_path / "study" / "cone_plate_viscosity.csv", index=False)
    line = docs_numbers.cone_plate_stress(tmp_path)[2]
    # sigma = gd on the rate rows: at 42 Pa the rate cell runs at 42 1/s, eta_r 16.8 x 50/42
    assert line == (
        "| 40 Pa | 42.00 +- 0.50 Pa (+5.0 %) | 50 1/s | 16.80 +- 0.20 | 42 1/s, 20 | 44.2 1/s "
        "| 1.08 | no |"
    )


def _crosscheck(folder: Path) -> None:
    row = dict(state="matched_dense", phi=0.58, shear_rate_1_per_s=1000.0,
               pair_eta_r_lammps_fixed=77.6, pair_eta_r_lammps_fixed_err=21.0,
               pair_eta_r_yade_fixed=78.9, pair_eta_r_yade_fixed_err=27.3, fixed_agree=True,
               fixed_relative_difference=0.0167, fixed_combined_error_sigmas=0.0375,
               network_strain=0.5, pair_eta_r_lammps_network=201.7,
               pair_eta_r_lammps_network_err=58.9, pair_eta_r_yade_network=310.1,
               pair_eta_r_yade_network_err=87.6, contact_number_lammps_network=2.8616,
               contact_number_yade_network=2.82, frictional_fraction_lammps_network=0.356,
               frictional_fraction_yade_network=0.3557, network_agree=True,
               network_relative_difference=0.537, network_combined_error_sigmas=1.026)  # fmt: skip
    quiet = row | dict(state="matched_frictionless", phi=0.57, shear_rate_1_per_s=100.0,
                       network_strain=0.0, network_agree=False)  # fmt: skip
    (folder / "study").mkdir(parents=True, exist_ok=True)
    pd.DataFrame([row, quiet]).to_csv(folder / "study" / "crosscheck.csv", index=False)


def test_crosscheck_windows_show_the_network_bins_only_where_both_engines_hold_one(
    tmp_path: Path,
) -> None:
    _crosscheck(tmp_path)
    lines = docs_numbers.crosscheck_windows(tmp_path, table="study")
    assert lines[2].startswith("| matched_frictionless |") and lines[2].endswith(
        "| 0 | - | - | - | - | - |"
    )  # lower phi first
    assert lines[3] == (
        "| matched_dense | 78 +- 21 | 79 +- 27 | yes (2 %, 0.0 sigma) | 0.5 | 202 +- 59 | "
        "310 +- 88 | 2.86 / 2.82 | 0.36 / 0.36 | yes (54 %, 1.0 sigma) |"
    )


def test_worst_rows_in_stress_space(tmp_path: Path) -> None:
    """A law with eta_r = A (1 - phi/phi_0)^-2 at every stress (sigma_star tiny: f = 1 with
    phi_mu = phi_0, no repulsion): rows 10 % above it miss by -9 %."""
    params = dict(A=1.0, phi_0=0.64, phi_mu=0.64, sigma_star=1e-9, beta=1.0, delta=0.0,
                  sigma_r=1.0)  # fmt: skip
    (tmp_path / "study").mkdir()
    pd.DataFrame([dict(model="wyart_cates_stress", parameters_json=json.dumps(params))]).to_csv(
        tmp_path / "study" / "models.csv", index=False
    )
    eta = (1 - 0.57 / 0.64) ** -2
    rows = [
        dict(state="frictional", phi=0.57, control="rate", shear_rate_1_per_s=100.0,
             shear_stress_pa=50.0, relative_viscosity=1.1 * eta),
        dict(state="frictionless", phi=0.57, control="stress", shear_rate_1_per_s=10.0,
             imposed_shear_stress_pa=5.0, shear_stress_pa=5.0, relative_viscosity=0.8 * eta),
    ]  # fmt: skip
    pd.DataFrame(rows[:1]).to_csv(tmp_path / "study" / "periodic_viscosity.csv", index=False)
    pd.DataFrame(rows[1:]).to_csv(
        tmp_path / "study" / "periodic_flow_curve_stress.csv", index=False
    )
    line = docs_numbers.worst_rows(tmp_path)
    assert line.endswith(
        "frictional rows: -9 % (0.57, 100 1/s); the frictionless rows are within 25 %"
    )


def test_blocks_are_rewritten_and_checked(tmp_path: Path) -> None:
    _runs(tmp_path / "results")
    page = tmp_path / "page.md"
    page.write_text(f"# p\n\n{_block('periodic-runs phi=0.57 seed=7')}\n\ntail\n")
    assert docs_numbers.main([str(tmp_path), "--check"]) == 1
    assert docs_numbers.main([str(tmp_path), "--write"]) == 0
    assert docs_numbers.main([str(tmp_path), "--check"]) == 0
    text = page.read_text()
    assert "| frictional | 100 |" in text and "old" not in text and text.endswith("\n\ntail\n")
    page.write_text(_block("no-such-table"))
    assert docs_numbers.main([str(tmp_path), "--check"]) == 2


def test_the_manual_s_generated_numbers_are_current() -> None:
    """Every generated block of docs/ is what the published tables give."""
    assert docs_numbers.main([str(DOCS), "--check"]) == 0


def _pages() -> list[Path]:
    return sorted(DOCS.rglob("*.md"))


def _history() -> set[str] | None:
    """Every commit of HEAD's history (None outside a full git checkout)."""
    git = ["git", "-C", str(ROOT)]
    shallow = subprocess.run(
        [*git, "rev-parse", "--is-shallow-repository"], capture_output=True, text=True
    )
    if shallow.returncode != 0 or shallow.stdout.strip() != "false":
        return None
    log = subprocess.run([*git, "rev-list", "HEAD"], capture_output=True, text=True, check=True)
    return set(log.stdout.split())


def test_every_commit_the_docs_name_is_in_the_history() -> None:
    history = _history()
    if history is None:
        pytest.skip("not a full git checkout")
    for page in [*_pages(), ROOT / "README.md"]:
        for sha in COMMIT.findall(page.read_text()):
            assert any(c.startswith(sha) for c in history), (page.name, sha)


def test_provenance_notes_name_a_commit_and_how_the_run_was_made() -> None:
    notes = 0
    for page in _pages():
        text = page.read_text()
        starts = [m.start() for m in re.finditer(r"\*Provenance", text)]
        found = [m.start() for m in NOTE.finditer(text)]
        assert starts == found, (page.name, [text[s : s + 120] for s in starts if s not in found])
        notes += len(found)
    assert notes > 20


def test_every_page_with_numbers_of_a_run_says_where_they_come_from() -> None:
    for page in _pages():
        name = page.relative_to(DOCS).as_posix()
        text = page.read_text()
        sourced = "<!-- generated:" in text or "study-summary:start" in text or NOTE.search(text)
        assert sourced or name in NO_RUN_NUMBERS, name


def _study(name: str) -> pd.DataFrame:
    return pd.read_csv(DOCS / "results" / "study" / name)


def _default_packing_run(state: str, rate: float) -> pd.Series:
    runs = _study("periodic_viscosity_runs.csv")
    pick = (runs["phi"] == 0.57) & (runs["seed"] == 20261212) & (runs["control"] == "rate")
    return runs[pick & (runs["state"] == state) & (runs["shear_rate_1_per_s"] == rate)].iloc[0]


def _cone_plate_rate(rate: float) -> pd.Series:
    table = _study("cone_plate_viscosity.csv")
    return table[(table["control"] == "rate") & (table["shear_rate_1_per_s"] == rate)].iloc[0]


def _quotes() -> list[tuple[str, str]]:
    """(page, text) of the published numbers the prose quotes beside a generated block."""
    run = _default_packing_run("frictional", 10.0)
    cone = _cone_plate_rate(10.0)
    matched = _study("crosscheck.csv").set_index("state").loc["matched_frictionless"]
    pm = docs_numbers.pm
    return [
        ("periodic-cell.md", f"eta = {pm(run['viscosity_pa_s'], run['viscosity_err_pa_s'])} Pa s "
         f"(eta_r = {run['relative_viscosity']:.1f}, the first table above)"),
        ("micro-cone-plate.md", "at 10 1/s T_gap = "
         f"{cone['stress_torque_reduced'] / cone['cone_torque_reduced']:.2f} D"),
        ("micro-cone-plate.md", f"phi_core = {cone['phi_core']:.3f} (gap average "
         f"{cone['phi_gap']:.3f}); the cell holds {cone['n_particles']} suspension and "
         f"{cone['n_wall_particles']} wall spheres"),
        ("crosscheck.md", "the frictionless 100 1/s point reproduces "
         f"{pm(matched['eta_r_lammps_matched'], matched['eta_r_lammps_matched_err'])}"),
    ]  # fmt: skip


@pytest.mark.parametrize("index", range(4))
def test_quoted_published_numbers_are_the_tables(index: int) -> None:
    page, quote = _quotes()[index]
    text = " ".join((DOCS / page).read_text().split())  # quotes may wrap
    assert quote in text, (page, quote)


def test_log_slope_recovers_a_power_law_and_refuses_a_non_positive_modulus() -> None:
    k = np.array([1.0, 2.0, 4.0])
    slope, err = docs_numbers.log_slope(k, 300.0 * k**0.5, 0.05 * 300.0 * k**0.5)
    assert slope == pytest.approx(0.5, rel=1e-12)
    # sigma(ln y) = 0.05 at every point: the slope's error is 0.05 / sqrt(sum (ln k - mean)^2)
    lk = np.log(k)
    assert err == pytest.approx(0.05 / np.sqrt(np.sum((lk - lk.mean()) ** 2)), rel=1e-12)
    # the weights: y = 1, 2, 2 with the last point 1e5x less certain is the line through the
    # first two (slope 1), not the unweighted fit (0.5)
    y = np.array([1.0, 2.0, 2.0])
    slope, _ = docs_numbers.log_slope(k, y, np.array([1e-4, 2e-4, 20.0]))
    assert slope == pytest.approx(1.0, abs=1e-6)
    assert np.polyfit(lk, np.log(y), 1)[0] == pytest.approx(0.5, rel=1e-12)
    for bad_y, bad_err in (([1.0, -1.0, 2.0], k), (y, [0.1, 0.0, 0.1]), (y, [0.1, np.nan, 0.1])):
        assert all(map(np.isnan, docs_numbers.log_slope(k, np.array(bad_y), np.array(bad_err))))


def test_oscillatory_stiffness_rows_and_exponents(tmp_path: Path) -> None:
    folder = tmp_path / "osc_k"
    folder.mkdir()
    base = dict(phi=0.57, frequency_hz=1000.0, i3_over_i1=0.2, contact_number=2.0,
                frictional_fraction=0.3, stationary=True, dynamic_viscosity_pa_s=1.0,
                dynamic_viscosity_err_pa_s=0.1)  # fmt: skip
    rows = [
        base | dict(state=s, strain_amplitude=1.0, max_overlap=0.01 / k, storage_modulus_pa=g1,
                    storage_modulus_err_pa=0.1 * g1, loss_modulus_pa=5000.0,
                    loss_modulus_err_pa=500.0)
        for s, k, g1 in (("frictional", 1, 100.0), ("stiff2", 2, 200.0), ("stiff4", 4, 400.0))
    ] + [base | dict(state="frictionless", strain_amplitude=1.0, max_overlap=0.0,
                     storage_modulus_pa=1.0, storage_modulus_err_pa=0.1, loss_modulus_pa=1.0,
                     loss_modulus_err_pa=0.1)]  # fmt: skip
    pd.DataFrame(rows).to_csv(folder / "oscillatory.csv", index=False)
    lines = docs_numbers.oscillatory_stiffness(tmp_path, "osc_k", "frictional:1,stiff2:2,stiff4:4")
    table = [ln for ln in lines if ln.startswith("| 1000 |")]
    assert [ln.split(" | ")[2] for ln in table] == ["1", "2", "4"]  # the frictionless row is out
    assert "| 100 +- 10 |" in table[0] and "| 400 +- 40 |" in table[2]
    assert lines[-1].startswith("- 1000 Hz, gamma0 = 1: d ln G' / d ln k = 1.00 +- 0.10")
    assert "d ln G'' / d ln k = 0.00 +- 0.10" in lines[-1]
    with pytest.raises(ValueError, match="no rows of states"):
        docs_numbers.oscillatory_stiffness(tmp_path, "osc_k", "stiff8:8")


def _design_map(folder: Path) -> None:
    base = dict(layer_material="steel", frequency_hz=1000.0)
    nan = float("nan")
    rows = []
    points = {5e-6: (0.3, 0.015, 0.025), 1e-3: (0.002, 0.0002, 0.0002)}
    for h, (steady, osc, newt) in points.items():
        rows += [
            base | dict(film_thickness_m=h, fluid="stf", film_law="steady", loss_factor=steady,
                        loss_factor_p05=0.9 * steady, loss_factor_p95=1.1 * steady),
            base | dict(film_thickness_m=h, fluid="stf", film_law="oscillatory", loss_factor=osc,
                        loss_factor_p05=0.5 * osc, loss_factor_p95=1.5 * osc),
            base | dict(film_thickness_m=h, fluid="newtonian", film_law="steady",
                        loss_factor=newt, loss_factor_p05=nan, loss_factor_p95=nan),
            base | dict(film_thickness_m=h, fluid="stf", film_law="steady", loss_factor=9.0,
                        frequency_hz=300.0),
        ]  # fmt: skip
    folder.mkdir(parents=True)
    pd.DataFrame(rows).to_csv(folder / "design_map.csv", index=False)


def test_design_map_laws_and_the_readme_line_state_the_advantage_under_each_law(
    tmp_path: Path,
) -> None:
    _design_map(tmp_path / "osc")
    table = docs_numbers.design_map_laws(tmp_path, "osc", "steel", "1000")
    assert (
        table[2] == "| 5e-06 | 0.3 (0.27-0.33) | 0.015 (0.0075-0.0225) | 0.025 | 12x (11-13) "
        "| 0.6x (0.3-0.9) |"
    )
    line = docs_numbers.design_map_advantage(tmp_path, "osc", "steel", "1000")
    assert (
        len(line) == 1
        and "5 um: 12x (11-13) on the steady law, 0.6x (0.3-0.9) on the "
        "oscillatory law; 1000 um: 10x (9-11)"
        in line[0]
    )
    with pytest.raises(ValueError, match="no oscillatory rows"):
        docs_numbers.design_map_laws(tmp_path, "osc", "steel", "300")


def test_the_readme_s_generated_lines_are_checked_with_the_manual(tmp_path: Path) -> None:
    docs = tmp_path / "docs"
    _design_map(docs / "results" / "osc")
    readme = tmp_path / "README.md"
    block = _block("design-map-advantage folder=osc material=steel frequency=1000")
    readme.write_text(f"# r\n{block}\n")
    assert docs_numbers.main([str(docs), "--check"]) == 1
    assert docs_numbers.main([str(docs), "--write"]) == 0
    assert "12x (11-13)" in readme.read_text()


def test_oscillatory_grid_and_cox_merz_tables_of_one_state(tmp_path: Path) -> None:
    folder = tmp_path / "og"
    folder.mkdir()
    base = dict(phi=0.57, storage_modulus_err_pa=65.0, loss_modulus_pa=6874.0,
                loss_modulus_err_pa=238.0, dynamic_viscosity_pa_s=1.094,
                dynamic_viscosity_err_pa_s=0.038, i3_over_i1=0.0158, i3_over_i1_err=0.0051,
                contact_number=0.11, frictional_fraction=0.01, n_cycles=10,
                stationary=True, steps_per_cycle=200448, wall_time_per_cycle_s=24.4)  # fmt: skip
    rows = [base | dict(state=s, frequency_hz=f, strain_amplitude=g, storage_modulus_pa=g1)
            for s, f, g, g1 in (("frictional", 1000.0, 0.1, 2474.0),
                                ("frictional", 100.0, 0.01, 841.0),
                                ("frictional", 1000.0, 0.01, 842.0),
                                ("frictionless", 1000.0, 0.01, 1.0))]  # fmt: skip
    pd.DataFrame(rows).to_csv(folder / "oscillatory.csv", index=False)
    table = docs_numbers.oscillatory_grid(tmp_path, "og", "frictional")
    assert [ln.split(" | ")[:3] for ln in table[2:]] == [
        ["| 100", "0.01", "841 +- 65"], ["| 1000", "0.01", "842 +- 65"],
        ["| 1000", "0.1", "2474 +- 65"]]  # fmt: skip
    assert table[2].endswith("| 10 | yes | 200448 | 24 |")
    cm = dict(state="frictional", phi=0.57, strain_amplitude=0.01, peak_rate_1_per_s=62.83,
              complex_viscosity_pa_s=1.102, complex_viscosity_err_pa_s=0.038,
              steady_viscosity_err_pa_s=4.2, steady_rate_low_1_per_s=53.378,
              steady_rate_high_1_per_s=1000.0, complex_over_steady=0.057,
              complex_over_steady_err=0.013, dynamic_over_steady=0.056,
              dynamic_over_steady_err=0.013, stationary=False)  # fmt: skip
    pd.DataFrame([cm | dict(frequency_hz=1000.0, steady_viscosity_pa_s=19.4),
                  cm | dict(frequency_hz=100.0, steady_viscosity_pa_s=float("nan"))]
                 ).to_csv(folder / "oscillatory_cox_merz.csv", index=False)  # fmt: skip
    lines = docs_numbers.oscillatory_cox_merz(tmp_path, "og", "frictional")
    assert lines[0].count(" | ") == 8  # the escaped |eta*| does not split a column
    assert lines[2:] == [
        "| 1000 | 0.01 | 62.8 | 1.102 +- 0.038 | 19.4 +- 4.2 | 53.38-1000 "
        "| 0.057 +- 0.013 | 0.056 +- 0.013 | no |"
    ]  # the unbracketed row is out
