"""The workflow's plate cases (used by workflow/rules/rmm.smk and workflow/scripts/rmm_*.py).

The cases are built from the workflow's ``rmm:`` section as stf.config resolves it (cfg: its
plate keys normalised by rmm.config.validate_plate_config, its ``workflow:`` keys, the cases'
parameters, validated with workflow/schemas/config.schema.yaml):

- ``bonded``: every interface bonded, the configured load;
- ``stf_unit`` / ``stf_thick``: the configured interfaces (the fitted law) at the configured
  load amplitude and at the thickening load (``thickening_amplitude``);
- ``newtonian_unit`` / ``newtonian_thick``: each STF film replaced by a Newtonian film of
  the law's low-rate viscosity eta(initial_rate) (separates thickening from viscous slip);
- ``quadratic_thick``: the STF films with ``workflow.comparison_law`` (by default the
  original study's quadratic) at the thickening load;
- blast cases ``bonded``, ``stf``, ``newtonian``.

``oscillatory_law`` (the path of an oscillatory law JSON, rheology.oscillatory_law, or None):
with ``fit.film_law: oscillatory`` the STF films of the stf_unit and stf_thick responses read
it instead of their configured steady law (the wall-strain iteration of rmm.response); the
thickening load, the Newtonian and quadratic references and the blast keep the steady law (a
transient has no strain amplitude at a frequency). The design map adds its oscillatory rows
whenever the oscillatory stage is on.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from functools import partial
from typing import Any

import numpy as np

from rmm.config import build_model
from rmm.flexural_table import flexural_columns
from stf.plate.summary import thickening_onset
from stf.plate.uncertainty import enabled, law_ensemble, models_file, nan_bands

RESPONSE_CASES = (
    "bonded",
    "stf_unit",
    "newtonian_unit",
    "stf_thick",
    "newtonian_thick",
    "quadratic_thick",
)
BLAST_CASES = ("bonded", "stf", "newtonian")


def _newtonian_overrides(cfg: Mapping[str, Any], model: dict) -> dict[int, Any]:
    rate = cfg["stf_iteration"]["initial_rate_1_per_s"]
    out = {}
    for i, itf in enumerate(model["plate"].interfaces):
        if itf.kind == "stf":
            eta0 = float(np.asarray(itf.law(np.array([rate])))[0])
            out[i] = lambda g, e=eta0: np.full(np.shape(g), e, dtype=float)
    return out


def case_model(
    cfg: Mapping[str, Any], case: str, blast: bool = False, oscillatory_law: str | None = None
) -> dict:
    """Solver objects (rmm.config.build_model) for a workflow case; ``oscillatory_law``: the
    law file of the stf case's STF films (harmonic cases only), None: the configured law."""
    c = copy.deepcopy(dict(cfg))
    name = case
    if not blast and case.endswith("_thick"):
        c["load"]["amplitude_n_per_m"] = thickening_amplitude(cfg)["amplitude_n_per_m"]
        name = case[: -len("_thick")]
    elif not blast and case.endswith("_unit"):
        name = case[: -len("_unit")]
    if name == "bonded":
        c["interfaces"] = [{"type": "bonded"} for _ in c["interfaces"]]
        return build_model(c)
    if name == "quadratic":
        c["interfaces"] = [
            dict(itf, law=cfg["workflow"]["comparison_law"]) if itf["type"] == "stf" else itf
            for itf in c["interfaces"]
        ]
        return build_model(c)
    model = build_model(c)
    if name == "newtonian":
        model = build_model(c, laws=_newtonian_overrides(cfg, model))
    elif name != "stf":
        raise ValueError(f"unknown rmm case {case!r}")
    elif oscillatory_law is not None and not blast:
        c["interfaces"] = [
            dict(itf, law=oscillatory_law) if itf["type"] == "stf" else itf
            for itf in c["interfaces"]
        ]
        model = build_model(c)
    return model


def thickening_amplitude(cfg: Mapping[str, Any]) -> dict[str, Any]:
    """Load amplitude of the *_thick cases.

    ``workflow.thickening_amplitude_n_per_m`` if a number; ``auto``: the slip rate is linear
    in the load while C stays at its low-rate value, so with gd_1 = the smallest effective
    rate per N/m over 5 frequencies of the sweep (a Newtonian film of eta(initial rate))
    and gd_on = the rate where the configured STF law departs by 10 % from that value,
    F = thickening_rate_factor * gd_on / gd_1 (the sampled frequencies then see
    gd_eff >= factor * gd_on at the low-rate C; gd_1 varies by ~20 % over 100 Hz-20 kHz).
    """
    from rmm.response import frequency_response

    wf = cfg["workflow"]
    if wf["thickening_amplitude_n_per_m"] != "auto":
        return {"amplitude_n_per_m": float(wf["thickening_amplitude_n_per_m"]), "mode": "fixed"}
    c = copy.deepcopy(dict(cfg))
    f = np.asarray(cfg["frequencies_hz"])
    c["frequencies_hz"] = list(np.geomspace(f.min(), f.max(), min(5, f.size)))
    c["load"]["amplitude_n_per_m"] = 1.0
    model = build_model(c)
    stf = [i for i, itf in enumerate(model["plate"].interfaces) if itf.kind == "stf"]
    if not stf:
        raise ValueError(
            "rmm.workflow.thickening_amplitude_n_per_m = 'auto' needs an stf interface"
        )
    law = model["plate"].interfaces[stf[0]].law
    rate0 = cfg["stf_iteration"]["initial_rate_1_per_s"]
    eta_low = float(np.asarray(law(np.array([rate0])))[0])
    onset = thickening_onset(law, eta_low)
    if not np.isfinite(onset):
        raise ValueError(
            "rmm.workflow.thickening_amplitude_n_per_m = 'auto': the STF law never departs by "
            "10 % from its low-rate value below 1e7 1/s; give a number"
        )
    newt = case_model(c, "newtonian_unit")
    res = frequency_response(
        newt["plate"], newt["frequencies"], newt["load"], newt["numerics"], newt["stf"]
    )
    g1 = float(np.nanmin(res.effective_rate[stf]))
    amp = float(wf["thickening_rate_factor"] * onset / g1)
    return {
        "amplitude_n_per_m": amp,
        "mode": "auto",
        "onset_rate_1_per_s": onset,
        "rate_per_unit_load": g1,
        "eta_low_pa_s": eta_low,
    }


def _ensemble(cfg: Mapping[str, Any], plate) -> tuple[Any, list[int]]:
    """(LawEnsemble or None, the STF interfaces sharing the first STF interface's law): the
    laws of workflow.uncertainty (stf.plate.uncertainty) for that law."""
    itfs = plate.interfaces
    first = next(i for i, itf in enumerate(itfs) if itf.kind == "stf")
    law = itfs[first].law
    shared = [i for i, itf in enumerate(itfs) if itf.kind == "stf" and itf.law is law]
    path = cfg["interfaces"][first].get("law")
    ens = law_ensemble(
        law, cfg["workflow"]["uncertainty"], f"rmm.interfaces[{first}].law", models_file(path)
    )
    return ens, shared


def _scale_grid_s(cfg: Mapping[str, Any]) -> np.ndarray:
    from stf.plate.emulator import scales

    unc = cfg["workflow"]["uncertainty"]
    return scales(unc["scale_points"], unc["scale_span"])


#: response columns given a band, and the emulator output each is read from
BAND_COLUMNS = {"response_per_power_m_per_w": "response_per_power_m_per_w",
                "flexural_loss_factor": "loss_factor"}  # fmt: skip


def run_response_case(
    cfg: Mapping[str, Any], case: str, oscillatory_law: str | None = None
) -> dict[str, np.ndarray]:
    """Response table of a case; STF cases listed in workflow.uncertainty.cases get the law
    uncertainty band of BAND_COLUMNS (stf.plate.uncertainty: ``_p05``/``_p50``/``_p95``, and
    ``_sd`` for the linearised method), through stf.plate.emulator on the sweep's plan (NaN
    bands for films on an oscillatory law: it carries no parameter covariance)."""
    from rmm.response import frequency_response
    from stf.plate.emulator import harmonic_grid

    m = case_model(cfg, case, oscillatory_law=oscillatory_law)
    f, plate = m["frequencies"], m["plate"]
    plan = m["numerics"].plan(plate, 2 * np.pi * f)
    res = frequency_response(plate, f, m["load"], m["numerics"], m["stf"], plan=plan)
    cols = res.table()
    unc = cfg["workflow"]["uncertainty"]
    ens = None
    banded = case in unc["cases"] and enabled(unc)
    if banded:
        ens, _ = _ensemble(cfg, plate)
    if ens is None:
        cols.update(flexural_columns(plate, res.frequency_hz, res.c_eq))
        if banded:
            cols.update(nan_bands(cols, list(BAND_COLUMNS), unc["method"]))
    else:  # one flexural root search for the nominal C and the emulator's grid
        grid = harmonic_grid(plate, f, m["load"], m["numerics"], m["stf"], res.plan, res.eta_eq,
                             _scale_grid_s(cfg))  # fmt: skip
        c_all = np.concatenate([np.asarray(res.c_eq).reshape(-1, f.size), *grid.c], axis=1)
        fl = flexural_columns(plate, np.tile(f, 1 + grid.s.size), c_all)
        cols.update({k: v[: f.size] for k, v in fl.items()})
        grid.outputs["loss_factor"] = fl["flexural_loss_factor"][f.size :].reshape(-1, f.size)
        vals, _ = grid.evaluate(ens.laws)
        values = {col: vals[key] for col, key in BAND_COLUMNS.items()}
        cols.update(ens.summarise(cols, values, list(BAND_COLUMNS)))
    cols["load_amplitude_n_per_m"] = np.full(len(cols["frequency_hz"]), m["load"].amplitude_n_per_m)
    return cols


def pulse_peak_frequency(spec) -> float:
    """Frequency (Hz) where the pulse's energy per logarithmic band, f |P(f)|^2, peaks (scan
    1 Hz - 100 kHz; |P| itself peaks at f = 0 for a pulse with a net impulse)."""
    f = np.geomspace(1.0, 1.0e5, 4001)
    return float(f[np.argmax(f * np.abs(spec.pressure_spectrum(2 * np.pi * f)) ** 2)])


def run_blast_case(cfg: Mapping[str, Any], case: str):
    from rmm.blast import blast_response

    m = case_model(cfg, case, blast=True)
    return blast_response(m["plate"], m["blast"], m["numerics"], m["stf"])


def blast_summary(cfg: Mapping[str, Any], case: str, res) -> dict[str, Any]:
    """The blast's JSON summary with its window named, plus the intrinsic half-absorption
    distance and time of the flexural wave at the pulse's peak frequency (the blast's C)."""
    from rmm.blast import film_impedance
    from rmm.response import window_tag

    m = case_model(cfg, case, blast=True)
    spec = m["blast"]
    x = m["numerics"].observation_half_width_m
    # the totals are taken at energy_time_s (= energy_window_fraction x window_s)
    tag = f"{window_tag(x)}_t{f'{res.energy_time_s:g}'.replace('.', 'p')}s"
    out = {"case": case, **res.summary()}
    out["window_half_width_m"] = x
    out["window_s"] = spec.window_s
    out[f"absorbed_fraction_{tag}"] = out.pop("absorbed_fraction")
    f_peak = pulse_peak_frequency(spec)
    c_peak = film_impedance(m["plate"], res.viscosity_eq, np.array([2 * np.pi * f_peak]))
    fl = flexural_columns(m["plate"], np.array([f_peak]), c_peak)
    out["pulse_peak_frequency_hz"] = f_peak
    for key in ("flexural_loss_factor", "half_absorption_distance_m", "half_absorption_time_s"):
        out[f"{key}_at_peak"] = float(fl[key][0])
    return out


def run_design_map(
    cfg: Mapping[str, Any], oscillatory_law: str | None = None
) -> tuple[dict[str, list], dict[str, list]]:
    """design_map.csv and design_map_c_sweep.csv rows (rmm.design) for the configured STF law;
    the law's uncertainty (workflow.uncertainty) bands the STF rows (design_bands); with
    ``oscillatory_law`` (a law file) also the rows of the STF film on it (film_law
    ``oscillatory``)."""
    from rmm.config import law_callable
    from rmm.design import design_map

    stf_i = next(i for i, d in enumerate(cfg["interfaces"]) if d["type"] == "stf")
    law = case_model(cfg, "stf_unit")["plate"].interfaces[stf_i].law
    unc = cfg["workflow"]["uncertainty"]
    bands = None
    if enabled(unc):
        ens, _ = _ensemble(cfg, case_model(cfg, "stf_unit")["plate"])
        bands = partial(design_bands, ens, _scale_grid_s(cfg), unc["method"])
    osc = None if oscillatory_law is None else law_callable(oscillatory_law, "oscillatory law")
    return design_map(cfg, cfg["workflow"]["design_map"], law, bands, osc)


#: design-map columns given a band (the blast's energy columns follow)
DESIGN_BAND_KEYS = ("c_eq_pa_s_per_m", "loss_factor", "blast_peak_deflection_top_m")


def design_bands(ens, s: np.ndarray, method: str, plate, st: Mapping, plans, nominal):
    """Band columns of one STF map point (rmm.design.design_map's ``bands``): the harmonic
    and blast emulators (stf.plate.emulator) at the point's nominal viscosities. Returns
    (flexural points, finish): the points (dicts with the grid's C) join the material's
    batched flexural root search, then finish() gives the columns."""
    from rmm.design import blast_energy_columns
    from rmm.response import window_tag
    from stf.plate.emulator import blast_grid, harmonic_grid

    energy = [k for k in nominal if k.startswith("blast_dissipated_energy_")]
    keys = [*DESIGN_BAND_KEYS, *energy]
    if ens is None:
        return [], lambda: nan_bands(nominal, keys, method)
    num, stf, f = st["numerics"], st["stf"], st["frequencies"]
    tag = window_tag(num.observation_half_width_m)
    hg = harmonic_grid(plate, f, st["load"], num, stf, plans[0], nominal["eta_harmonic"], s)
    bg = blast_grid(plate, st["blast"], num, stf, plans[1], nominal["eta_blast"], s,
                    lambda r: blast_energy_columns(r, st["times"], tag))  # fmt: skip
    points = [{"c": c} for c in hg.c]

    def finish() -> dict:
        hg.outputs["loss_factor"] = np.array([p["loss_factor"] for p in points])
        hv, _ = hg.evaluate(ens.laws)
        bv, _ = bg.evaluate(ens.laws)
        values = {k: hv[k] for k in ("c_eq_pa_s_per_m", "loss_factor")}
        values.update({k: np.repeat(bv[k][:, None], f.size, axis=1) for k in bv})
        return ens.summarise({**nominal, "loss_factor": hg_nominal(hg)}, values, keys)

    return points, finish


def hg_nominal(grid) -> np.ndarray:
    """The loss factor of the harmonic grid at s = 1 (the nominal films: the delta method's
    reference, consistent with its perturbed runs)."""
    j = int(np.argmin(np.abs(np.log(grid.s))))
    return grid.outputs["loss_factor"][j]


def dispersion_table(cfg: Mapping[str, Any]) -> dict[str, list]:
    """Rows (case, source, family, frequency_hz, wavenumber_rad_per_m, phase_velocity_m_per_s,
    rl_relative_difference) for the bonded and the fully slipping stack; the Rayleigh-Lamb
    roots are those of one layer of the total thickness (meaningful for identical layers)."""
    from rmm.dispersion import determinant_roots, rayleigh_lamb_roots
    from rmm.plate import Interface, Layer, Plate

    base = build_model({**cfg, "interfaces": [{"type": "bonded"}] * len(cfg["interfaces"])})
    layers = base["plate"].layers
    lay0 = layers[0]
    identical = all(lay.key()[1:] == lay0.key()[1:] for lay in layers)
    thick = Layer(base["plate"].thickness, *lay0.key()[1:])
    rows: dict[str, list] = {
        k: []
        for k in (
            "case",
            "source",
            "family",
            "frequency_hz",
            "wavenumber_rad_per_m",
            "phase_velocity_m_per_s",
            "rl_relative_difference",
        )
    }

    def add(case, source, family, f, k, diff):
        rows["case"].append(case)
        rows["source"].append(source)
        rows["family"].append(family)
        rows["frequency_hz"].append(f)
        rows["wavenumber_rad_per_m"].append(k)
        rows["phase_velocity_m_per_s"].append(2 * np.pi * f / k)
        rows["rl_relative_difference"].append(diff)

    plates = {
        "bonded": base["plate"],
        "slip": Plate.from_lists(layers, [Interface("slip")] * (len(layers) - 1)),
    }
    cmin = 0.8 * min(lay.cs for lay in layers)
    for f in cfg["workflow"]["dispersion"]["frequencies_hz"]:
        om = 2 * np.pi * f
        kflex = base["plate"].mass_per_area * om**2 / base["plate"].bending_stiffness_slipping()
        k_max = 1.3 * max(om / cmin, kflex**0.25)
        rl = rayleigh_lamb_roots(om, thick, thick.thickness_m, k_max) if identical else []
        for k, fam in rl:
            add("bonded", "rayleigh_lamb", fam, f, k, 0.0)
        for case, plate in plates.items():
            for k in determinant_roots(plate, om, k_max):
                diff = np.nan
                if case == "bonded" and rl:
                    diff = float(min(abs(k / r - 1) for r, _ in rl))
                add(case, "rmm_determinant", "", f, k, diff)
    return rows
