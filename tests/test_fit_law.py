"""load_law / law_from_dict: round trip, clamping, extrapolation, one warning, bad laws."""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
from fit_helpers import ETA_F, PHI, synthetic

from stf.fit import FitData, fit_model, law_dict, write_json
from stf.law import LawRangeWarning, law_from_dict, load_law

STUDY = {"model": "quadratic", "parameters": {"c0": 1.992, "c1": -0.0015, "c2": 4e-5}}


def test_inline_study_quadratic_no_range_no_clamp():
    eta = law_from_dict(STUDY)
    gd = np.array([0.0, 100.0, 1000.0, -1000.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = eta(gd)
    np.testing.assert_allclose(out, [1.992, 1.992 - 0.15 + 0.4, 1.992 - 1.5 + 40.0, 40.492])
    assert isinstance(eta(300.0), float)
    assert eta(np.ones((2, 3))).shape == (2, 3)


@pytest.mark.parametrize("model", ["quadratic", "cross", "wyart_cates"])
def test_round_trip_through_json(tmp_path, model):
    gd, eta, err = synthetic(model)
    data = FitData(gd, eta, err, phi=PHI, eta_f=ETA_F, source="synthetic", sha256="0" * 64)
    result = fit_model(data, model)
    path = tmp_path / "law.json"
    write_json(law_dict(result, data), path)
    d = json.loads(path.read_text())
    assert d["model"] == model and d["data_sha256"] == "0" * 64
    assert d["shear_rate_range_1_per_s"] == [gd.min(), gd.max()]
    assert np.array(d["covariance"]).shape == (len(d["parameter_names"]),) * 2
    law = load_law(path)
    inside = np.geomspace(gd.min(), gd.max(), 25)
    np.testing.assert_allclose(law(inside), result.predict(inside), rtol=1e-12)
    again = law_from_dict(law.to_dict())
    np.testing.assert_allclose(again(inside), law(inside), rtol=0)


def _ranged(extrapolation=None):
    d = dict(STUDY, shear_rate_range_1_per_s=[10.0, 500.0])
    if extrapolation:
        d["extrapolation"] = extrapolation
    return d


def test_clamp_is_default_and_warns_once():
    law = law_from_dict(_ranged())
    assert law.extrapolation == "clamp"
    with pytest.warns(LawRangeWarning, match=r"outside its fitted range \[10, 500\]") as rec:
        low, high = law(np.array([1.0, 2000.0]))
        law(5000.0)
        law(np.array([0.1]))
    assert len(rec) == 1
    q = law_from_dict(STUDY)
    assert low == pytest.approx(q(10.0)) and high == pytest.approx(q(500.0))
    assert law(5000.0) == pytest.approx(q(500.0))


def test_extrapolate_from_dict_and_override(tmp_path):
    q = law_from_dict(STUDY)
    law = law_from_dict(_ranged("extrapolate"))
    with pytest.warns(LawRangeWarning, match="extrapolated"):
        assert law(2000.0) == pytest.approx(q(2000.0))
    path = tmp_path / "law.json"
    path.write_text(json.dumps(_ranged("extrapolate")))
    clamped = load_law(path, extrapolation="clamp")
    with pytest.warns(LawRangeWarning):
        assert clamped(2000.0) == pytest.approx(q(500.0))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert clamped(100.0) == pytest.approx(q(100.0))  # inside: no warning


def test_wyart_cates_law_needs_phi_and_matches_branch():
    d = {"model": "wyart_cates", "parameters": {"phi_0": 0.64, "phi_mu": 0.575, "sigma_star": 50.0}}
    with pytest.raises(ValueError, match="needs 'phi'"):
        law_from_dict(d)
    law = law_from_dict(dict(d, phi=PHI, fluid_viscosity_pa_s=ETA_F))
    gd = np.geomspace(1e-4, 100.0, 60)
    eta = law(gd)
    assert np.all(np.diff(eta * gd) > 0)  # lower branch: stress rises with rate
    assert eta[0] == pytest.approx(ETA_F * (1 - PHI / 0.64) ** -2, rel=1e-3)
    upper = law_from_dict(dict(d, phi=PHI, fluid_viscosity_pa_s=ETA_F, branch="upper"))
    assert np.all(upper(gd) >= eta * (1 - 1e-12)) and np.any(upper(gd) > 10 * eta)


@pytest.mark.parametrize(
    ("d", "match"),
    [
        ({"model": "spline", "parameters": {}}, "unknown"),
        ({"model": "quadratic", "parameters": {"c0": 1.0}}, "lacks parameter"),
        ({"model": "quadratic"}, "no 'parameters'"),
        (dict(STUDY, extrapolation="linear"), "extrapolation must be"),
        (dict(STUDY, shear_rate_range_1_per_s=[5.0, 1.0]), "not 0 <= lo <= hi"),
    ],
)
def test_bad_law_dicts(d, match):
    with pytest.raises(ValueError, match=match):
        law_from_dict(d)


def test_sample_draws_from_covariance():
    gd, eta, err = synthetic("power_law")
    data = FitData(gd, eta, err)
    law = law_from_dict(law_dict(fit_model(data, "power_law"), data))
    draws = np.array([[s.parameters["K"], s.parameters["n"]] for s in law.sample(400, seed=1)])
    np.testing.assert_allclose(np.cov(draws.T), law.covariance, rtol=0.25)


def test_shear_jamming_law_warns_and_limits_stress():
    d = {
        "model": "wyart_cates",
        "parameters": {"phi_0": 0.64, "phi_mu": 0.55, "sigma_star": 50.0},
        "phi": PHI,
        "fluid_viscosity_pa_s": ETA_F,
    }
    law = law_from_dict(d)
    assert np.isfinite(law.max_flowing_rate)
    gd = np.array([law.max_flowing_rate * 0.5, law.max_flowing_rate * 2, law.max_flowing_rate * 4])
    with pytest.warns(LawRangeWarning, match="shear-jams") as rec:
        eta = law(gd)
        law(gd)
    assert len(rec) == 1
    assert eta[1] * gd[1] == pytest.approx(eta[2] * gd[2], rel=1e-9)  # stress plateau
    assert np.isinf(
        law_from_dict(dict(d, parameters={**d["parameters"], "phi_mu": 0.58})).max_flowing_rate
    )
