"""stf.study_summary: the study's numbers in the READMEs come from its published tables."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from stf import study_summary

ROOT = Path(__file__).resolve().parents[1]
STUDY = ROOT / "docs" / "results" / "study"


def _row(state, phi, gd, eta_r, err, **extra) -> dict:
    return dict(
        state=state, phi=phi, shear_rate_1_per_s=gd, relative_viscosity=eta_r,
        relative_viscosity_err=err, n_seeds=3, **extra,
    )  # fmt: skip


def _tables(folder: Path) -> None:
    rate = [
        _row("frictional", 0.57, 10.0, 41.33, 0.584),
        _row("frictional", 0.57, 1000.0, 577.9, 50.5),
        _row("frictionless", 0.57, 10.0, 40.6, 0.47),
    ]
    stress = [
        _row("frictional", 0.57, 144.6, 402.3, 34.7, imposed_shear_stress_pa=3000.0),
        _row("frictionless", 0.57, 69.2, 28.8, 0.3, imposed_shear_stress_pa=100.0),
    ]
    pd.DataFrame(rate).to_csv(folder / "periodic_viscosity.csv", index=False)
    pd.DataFrame(stress).to_csv(folder / "periodic_flow_curve_stress.csv", index=False)
    params = {"phi_0": 0.6715, "phi_mu": 0.5922, "sigma_star": 179.0, "beta": 1.09, "A": 0.63}
    params |= {"delta": 0.0348, "sigma_r": 21.5}
    errors = {k: 0.1 * v for k, v in params.items()} | {"phi_0": 0.0043}
    models = dict(
        model="wyart_cates_stress", parameters_json=json.dumps(params),
        errors_json=json.dumps(errors), phi=0.57, check_max_deviation_percent=24.8,
        check_max_deviation_se=4.1, n_points=42, chi2_reduced=13.8,
    )  # fmt: skip
    pd.DataFrame([models]).to_csv(folder / "models.csv", index=False)


def test_summary_quotes_the_tables(tmp_path: Path) -> None:
    _tables(tmp_path)
    text = "\n".join(study_summary.summary(tmp_path))
    assert "5 points, 3 packings each" in text
    assert "| frictionless at 100 Pa: 1/s (eta_r) |" in text  # every state's stress rows
    assert "| 0.57 | 41.33 +- 0.58 / 578 +- 50 | 40.60 +- 0.47 | 145 (402) | 69.2 (28.8) |" in text
    assert "phi_0 = 0.6715 +- 0.0043" in text and "sigma_star = 179 +- 18 Pa" in text
    assert "within 25 % (4.1 standard errors)" in text


def test_readme_block_is_replaced_and_checked(tmp_path: Path) -> None:
    _tables(tmp_path)
    readme = tmp_path / "README.md"
    readme.write_text(f"# x\n{study_summary.START}\nold\n{study_summary.END}\ntail\n")
    assert study_summary.main([str(tmp_path), "--check", str(readme)]) == 1
    assert study_summary.main([str(tmp_path), "--readme", str(readme)]) == 0
    assert study_summary.main([str(tmp_path), "--check", str(readme)]) == 0
    text = readme.read_text()
    assert text.startswith("# x\n") and text.endswith("\ntail\n") and "old" not in text
    (tmp_path / "plain.md").write_text("no block\n")
    assert study_summary.main([str(tmp_path), "--check", str(tmp_path / "plain.md")]) == 2


@pytest.mark.parametrize("readme", [ROOT / "README.md", STUDY / "README.md"])
def test_published_summaries_are_current(readme: Path) -> None:
    """The READMEs' study numbers are what the published tables give."""
    if not (STUDY / "periodic_viscosity.csv").exists():
        pytest.skip("no published study tables")
    assert study_summary.main([str(STUDY), "--check", str(readme)]) == 0


def test_plate_line_names_the_window_of_its_number() -> None:
    blast = {"absorbed_fraction_x0p5m_t0p01s": 1.5e-3, "shear_rate_peak_1_per_s": [270.0, 277.0]}
    plate = {
        "blasts": {"stf": blast, "newtonian": {"absorbed_fraction_x0p5m_t0p01s": 1.8e-4}},
        "responses": {
            "stf_unit": {
                "at": [
                    {"frequency_hz": 100.0, "flexural_loss_factor": 1.4e-4},
                    {"frequency_hz": 2e4, "flexural_loss_factor": 6.0e-4},
                ]
            }
        },
    }
    line = study_summary.plate_line(plate)
    assert "within |x| <= 0.5 m, t <= 0.01 s: newtonian 0.00018, stf 0.0015" in line
    assert "up to 277 1/s" in line and "0.00014-0.0006 (100 Hz-20 kHz)" in line


def test_cone_plate_line_quotes_rates_stresses_and_slip() -> None:
    table = pd.DataFrame(
        dict(
            control=["rate", "rate", "stress"],
            shear_rate_1_per_s=[10.0, 300.0, 452.1],
            imposed_shear_stress_pa=[float("nan"), float("nan"), 2000.0],
            relative_viscosity=[16.54, 67.79, 88.24],
            relative_viscosity_err=[0.283, 7.47, 0.93],
            core_shear_rate_1_per_s=[7.5, 234.0, 367.6],
        )
    )
    line = study_summary.cone_plate_line(table)
    assert "10 1/s: 16.54 +- 0.28, 300 1/s: 67.8 +- 7.5; 2000 Pa -> 452 1/s (eta_r 88.2)" in line
    assert "core shear rate 0.75-0.78 of the nominal rate" in line
