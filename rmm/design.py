"""Design map: what each film adds (mass) and what it buys (loss factor, blast energy
dissipated, peak deflection), per layer material, film thickness, fluid and frequency.

Numerics: the configured ones with ``contour_nodes`` Gauss nodes on each contour segment and
at most ``max_iterations`` equivalent-linear steps (a map point near the damping optimum
may have several fixed points; it is then reported with converged = false). The contour
and layer matrices of a material are built once (``Numerics.plan`` of the bare stack) and
reused by every film of that material: only the interface rows change.

For each layer material (the configured stack geometry: layer thickness and count), film
thickness h_f and fluid, each of the N - 1 interfaces carries the film:

- ``stf``: the configured STF law (equivalent-linear iteration at the map's load);
- ``newtonian``: a film of that law's low-rate viscosity eta(initial_rate);
- ``polymer``: a constrained viscoelastic layer of complex shear modulus G* (``POLYMER``,
  Interface kind ``viscoelastic``, C = G* / (-i w h_f)).

``film_law`` names the STF film's law: ``steady`` (the rows above) and, given an oscillatory
law eta*(w, gamma0) (rheology.oscillatory_law), ``oscillatory`` rows of the stf fluid at
the map frequencies inside the law's frequency range (the wall-strain iteration of
rmm.response; no blast: a transient has no strain amplitude at a frequency, so their blast
columns are empty). With bands on, an oscillatory row's ``{c_eq_pa_s_per_m, loss_factor}_p05,
_p50, _p95, _sd`` propagate the law's standard errors of G' and G'' (independent of each
other, fully correlated over the grid's nodes: rheology.oscillatory_law) by the delta method
with the larger one-sided change of each (``linearised_band``). The Newtonian and polymer
films do not depend on the STF law: listed once, with film_law ``steady``.

Columns: ``added_mass_kg_m2`` = (N - 1) rho_film h_f (all films of the stack per plate
area; the STF and Newtonian films at ``design_map.film_density_kg_m3``);
``film_continuum_valid``, false for a suspension film thinner than ``min_film_diameters``
particle diameters (rmm.config.continuum_valid; the row is kept); the modal loss factor
(rmm.modal) and the decay length of the complex root (rmm.flexural) at the films' C, one
batched call of each per material; the blast's energy dissipated by the films
(``blast_energy_columns``) and the peak top-face deflection. A sweep of a plain viscous C
(``c_sweep_count`` values) gives the loss-factor curve of each material, its optimum and
the impedance estimate C_opt = E'h sqrt(m / D) / 2 (rmm.flexural.impedance_optimum).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from rmm.blast import BlastResult, BlastSpec, blast_response
from rmm.flexural import impedance_optimum
from rmm.modal import modal_wave
from rmm.plate import Interface, Layer, Plate
from rmm.response import Load, Numerics, StfOptions, frequency_response, window_tag
from rmm.schema import interface_defaults

#: (Young's modulus Pa, Poisson ratio, density kg/m^3); loss_factor 0 so that the map shows
#: the films' dissipation alone.
MATERIALS: dict[str, tuple[float, float, float]] = {
    # structural steel (the study's plate)
    "steel": (200.0e9, 0.30, 7850.0),
    # aluminium 6061-T6: ASM Handbook vol. 2 (1990), E = 68.9 GPa, nu = 0.33, 2700 kg/m^3
    "aluminium": (68.9e9, 0.33, 2700.0),
    # PMMA: dynamic modulus ~3.3 GPa at kHz, nu = 0.37, 1190 kg/m^3 (Ashby & Jones,
    # Engineering Materials 1, 4th ed. 2012, table of polymer properties)
    "pmma": (3.3e9, 0.37, 1190.0),
    # polyurea elastomer: shear modulus ~0.1 GPa at 1-10 kHz, nearly incompressible
    # (Amirkhizi et al., Phil. Mag. 86, 5847 (2006); Roland et al., Polymer 48, 574 (2007));
    # E = 0.25 GPa, nu = 0.48, 1070 kg/m^3
    "polyurea": (0.25e9, 0.48, 1070.0),
}


@dataclass(frozen=True)
class Polymer:
    """A constrained-layer damping polymer: shear storage modulus G' (Pa), loss factor
    eta = G''/G', density (kg/m^3), frequency independent over the map."""

    name: str
    shear_modulus_pa: float
    loss_factor: float
    density_kg_m3: float


#: An acrylic viscoelastic damping polymer of the kind sold for constrained-layer dampers
#: (3M Viscoelastic Damping Polymer 112, acrylic, 0.05-0.13 mm films: 3M Technical Data,
#: October 2012). Its complex modulus is the textbook value of such a polymer near room
#: temperature at ~1 kHz, in its transition region: G' = 1 MPa, loss factor 1.0 (Nashif,
#: Jones & Henderson, "Vibration Damping", Wiley 1985, ch. 3: G' ~ 0.5-5 MPa, eta ~ 1
#: for damping polymers at the peak of their loss curve), density 1000 kg/m^3 (acrylic
#: adhesives ~0.98-1.05 g/cm^3); not a measured curve of that product (no source stating a
#: fit or a table of its G'(f), eta(f) was at hand: docs/plate-physics.md, section 3). G' and
#: the loss factor are the plate schema's defaults of a viscoelastic interface.
POLYMER = Polymer(
    "acrylic damping polymer",
    float(interface_defaults("viscoelastic")["shear_modulus_pa"]),
    float(interface_defaults("viscoelastic")["shear_loss_factor"]),
    1000.0,
)
FLUIDS = ("stf", "newtonian", "polymer")
#: per-point columns of a design-map row, in table order (bands and blast columns follow)
ROW_KEYS = (
    "added_mass_kg_m2",
    "film_continuum_valid",
    "c_eq_pa_s_per_m",
    "loss_factor",
    "flexural_converged",
    "dissipated_fraction",
    "blast_peak_deflection_top_m",
    "converged",
)


def material_plate(
    material: str, layer_thickness: float, count: int, interface: Interface
) -> Plate:
    e, nu, rho = MATERIALS[material]
    return Plate.uniform(Layer(layer_thickness, e, nu, rho), count, interface)


def film_interface(fluid: str, h: float, law: Callable, density: float) -> Interface:
    """The interface of one map film (``law`` for the stf and newtonian fluids)."""
    if fluid == "polymer":
        return Interface(
            "viscoelastic",
            film_thickness_m=h,
            shear_modulus_pa=POLYMER.shear_modulus_pa,
            shear_loss_factor=POLYMER.loss_factor,
        )
    return Interface("stf", film_thickness_m=h, law=law, law_name=fluid, film_density_kg_m3=density)


def blast_energy_columns(bl: BlastResult, times_s: np.ndarray, tag: str) -> dict[str, float]:
    """Energy dissipated by all films over the whole plate up to each reported time (J/m;
    rmm.plate_energy, no window in x; ``bl.report_times_s`` are the map's ``times_s``: the
    work done on the films, which for the polymer also holds its stored strain energy while
    the plate still moves), ``blast_dissipated_energy_j_per_m`` at the latest of them, and
    the peak top-face deflection over 0 <= t <= t_e. ``tag`` names the window of the
    windowed film energy (|x| <= X, the former measure) kept at the latest time."""
    t = bl.time_s
    out = {}
    whole = np.nansum(bl.film_energy_at, axis=0) if bl.film_energy_at is not None else None
    for j, ti in enumerate(times_s):
        name = f"blast_dissipated_energy_t{ti * 1e3:g}ms_j_per_m".replace(".", "p")
        out[name] = float(whole[j]) if whole is not None else np.nan
    out["blast_dissipated_energy_j_per_m"] = out[name]
    i_last = int(np.searchsorted(t, times_s[-1] * (1 + 1e-9), side="right")) - 1
    out[f"blast_windowed_energy_{tag}_j_per_m"] = float(bl.absorbed_energy_t.sum(axis=0)[i_last])
    i_e = int(np.searchsorted(t, bl.energy_time_s * (1 + 1e-9), side="right"))
    out["blast_peak_deflection_top_m"] = float(np.max(np.abs(bl.uz_top[:i_e])))
    return out


def point(
    plate: Plate,
    frequency_hz: np.ndarray,
    load: Load,
    numerics: Numerics,
    stf: StfOptions,
    blast: BlastSpec,
    plans: tuple,
    times_s: np.ndarray,
) -> dict[str, np.ndarray]:
    """The films' C (``c``, (N-1, F)), their geometric-mean |C|, the windowed dissipated
    fraction (per frequency) and the blast columns of one plate; ``plans``: the
    (harmonic, blast) sweep plans of its layers. The flexural columns are added by
    ``add_flexural`` (one batched root search per material)."""
    fr = frequency_response(plate, frequency_hz, load, numerics, stf, plan=plans[0])
    bl = blast_response(plate, blast, numerics, stf, plan=plans[1])
    tag = window_tag(numerics.observation_half_width_m)
    n = frequency_hz.size
    out = {
        "c": fr.c_eq,
        "c_eq_pa_s_per_m": np.exp(np.mean(np.log(np.abs(fr.c_eq)), axis=0)),
        "dissipated_fraction": fr.dissipated_fraction,
        "converged": fr.converged & bl.converged,
        "eta_harmonic": fr.eta_eq,  # the films' viscosities (bands; not a column)
        "eta_blast": bl.viscosity_eq,
    }
    for k, v in blast_energy_columns(bl, times_s, tag).items():
        out[k] = np.full(n, v)
    return out


def harmonic_point(
    plate: Plate,
    frequency_hz: np.ndarray,
    load: Load,
    numerics: Numerics,
    stf: StfOptions,
    plan,
) -> dict[str, np.ndarray]:
    """``point`` without the blast: the films' C, their geometric-mean |C| and wall strain
    amplitude, the windowed dissipated fraction and convergence (an oscillatory film's map
    point)."""
    fr = frequency_response(plate, frequency_hz, load, numerics, stf, plan=plan)
    return {
        "c": fr.c_eq,
        "c_eq_pa_s_per_m": np.exp(np.mean(np.log(np.abs(fr.c_eq)), axis=0)),
        # the films' iterated wall strain amplitude gamma0 (geometric mean over the films)
        "film_strain_amplitude": np.exp(np.mean(np.log(fr.strain_amplitude), axis=0)),
        "dissipated_fraction": fr.dissipated_fraction,
        "converged": fr.converged,
    }


def add_flexural(plate: Plate, frequency_hz: np.ndarray, points: list[dict]) -> None:
    """Modal loss factor (rmm.modal) and flexural_converged (its real root found) of every
    point (same layers, own C) from one call over all their (C, frequency) pairs; drops ``c``.
    The map leaves out the complex root's decay length (the spatial measure of the response
    tables and ``python -m rmm flexural``): tracking it cost 41 of the default map's 50 CPU s."""
    n = frequency_hz.size
    c = np.concatenate([p["c"] for p in points], axis=1)
    f = np.tile(frequency_hz, len(points))
    mw = modal_wave(plate, f, c)
    for j, p in enumerate(points):
        part = slice(j * n, (j + 1) * n)
        p.pop("c")
        p["loss_factor"] = mw.loss_factor[part]
        p["flexural_converged"] = mw.converged[part]


def map_settings(cfg: Mapping[str, Any], dm: Mapping[str, Any]) -> dict[str, Any]:
    """Solver objects of the map (its contour nodes, iteration cap, blast window and load)."""
    from rmm.config import build_model

    base = build_model({**cfg, "interfaces": [{"type": "bonded"}] * len(cfg["interfaces"])})
    nodes = dm["contour_nodes"]
    numerics: Numerics = replace(
        base["numerics"],
        contour=replace(base["numerics"].contour, dip_nodes=nodes, tail_nodes=nodes),
    )
    times = np.asarray(dm["blast_times_s"], dtype=float)
    blast = replace(
        base["blast"],
        time_samples=dm["blast_time_samples"],
        window_s=dm["blast_window_s"],
        report_times_s=tuple(times),
    )
    t_e = blast.times()[blast.energy_index()]
    if np.any(times > t_e * (1 + 1e-9)):
        raise ValueError(
            f"rmm.workflow.design_map.blast_times_s = {list(times)}: each must be <= the "
            f"energy window t_e = energy_window_fraction x blast_window_s = {t_e:g} s"
        )
    stf_itf = next(d for d in cfg["interfaces"] if d["type"] == "stf")
    density = dm["film_density_kg_m3"]
    return {
        "diameter": stf_itf.get("particle_diameter_m"),
        "min_diameters": cfg["min_film_diameters"],
        "numerics": numerics,
        "stf": replace(base["stf"], max_iterations=dm["max_iterations"]),
        "blast": blast,
        "times": times,
        "load": Load("line", dm["load_amplitude_n_per_m"], "bottom"),
        "frequencies": np.asarray(dm["frequencies_hz"], dtype=float),
        "density": float(density),
    }


def design_map(
    cfg: Mapping[str, Any],
    dm: Mapping[str, Any],
    stf_law,
    bands=None,
    oscillatory_law=None,
) -> tuple[dict[str, list], dict[str, list]]:
    """Rows of design_map.csv and of design_map_c_sweep.csv from a validated plate section
    ``cfg`` and the map's grid ``dm`` (materials, film_thickness_m, frequencies_hz,
    load_amplitude_n_per_m, c_sweep_count, blast_time_samples, blast_window_s, blast_times_s,
    contour_nodes, max_iterations).

    ``bands``: None, or a callable (plate, settings, plans, nominal point) -> (flexural
    points, finish) of an STF point (stf.plate.cases.design_bands): the points (dicts with
    ``c``) join the material's batched flexural search, finish() returns the band columns
    merged into the point's rows. ``oscillatory_law``: None, or an oscillatory law
    eta*(w, gamma0) whose stf rows (film_law ``oscillatory``) join the map."""
    from rmm.config import continuum_valid

    s = map_settings(cfg, dm)
    f, numerics, stf = s["frequencies"], s["numerics"], s["stf"]
    eta_low = float(np.asarray(stf_law(np.array([stf.initial_rate_1_per_s])))[0])
    laws = {"stf": stf_law, "newtonian": lambda g: np.full(np.shape(g), eta_low, dtype=float)}
    h_layer = cfg["layers"][0]["thickness_m"]
    count = cfg["layer_count"]
    records: list[dict] = []
    sweep = {k: [] for k in SWEEP_COLUMNS}
    for mat in dm["materials"]:
        bare = material_plate(mat, h_layer, count, Interface("viscous", c_eq_pa_s_per_m=1.0))
        plans = (
            numerics.plan(bare, 2 * np.pi * f),
            numerics.plan(bare, s["blast"].omegas()),
        )
        res, plates = {}, {}
        for h in dm["film_thickness_m"]:
            for fluid in FLUIDS:
                itf = film_interface(fluid, h, laws.get(fluid), s["density"])
                plates[h, fluid] = material_plate(mat, h_layer, count, itf)
                res[h, fluid] = point(
                    plates[h, fluid], f, s["load"], numerics, stf, s["blast"], plans, s["times"]
                )
                rho = POLYMER.density_kg_m3 if fluid == "polymer" else s["density"]
                res[h, fluid]["added_mass_kg_m2"] = np.full(f.size, (count - 1) * rho * h)
                # a suspension film of fewer than min_film_diameters particles is no
                # continuum: kept, flagged (the polymer is a continuum at any thickness)
                valid = fluid == "polymer" or continuum_valid(h, s["diameter"], s["min_diameters"])
                res[h, fluid]["film_continuum_valid"] = np.full(f.size, bool(valid))
        osc, f_osc = _oscillatory_points(
            mat, h_layer, count, dm, s, oscillatory_law, plans[0], banded=bands is not None
        )
        c_imp = impedance_optimum(bare)
        cs = c_imp * np.geomspace(1e-3, 1e3, dm["c_sweep_count"])
        swept = [{"c": np.full((count - 1, f.size), c)} for c in cs]
        pending = {}
        if bands is not None:
            pending = {
                h: bands(plates[h, "stf"], s, plans, res[h, "stf"]) for h in dm["film_thickness_m"]
            }
        band_points = [p for pts, _ in pending.values() for p in pts]
        add_flexural(bare, f, [*res.values(), *swept, *band_points])
        if osc:
            add_flexural(bare, f_osc, [p for pts in osc.values() for p in pts if p is not None])
        _sweep_rows(sweep, mat, f, cs, c_imp, swept)
        for (h, fluid), r in res.items():
            r.pop("eta_harmonic")
            r.pop("eta_blast")
            if fluid == "stf" and bands is not None:
                r.update(pending[h][1]())
            records += _records(mat, h, fluid, f, r, numerics, "steady")
        for h, (r, *shifted) in osc.items():
            if shifted:
                r.update(linearised_band(r, list(zip(shifted[::2], shifted[1::2], strict=True)),
                                         OSCILLATORY_BAND_KEYS))  # fmt: skip
            records += _records(mat, h, "stf", f_osc, r, numerics, "oscillatory")
    return _columns(records), sweep


def _oscillatory_points(
    mat, h_layer, count, dm, s, law, plan, banded: bool
) -> tuple[dict, np.ndarray]:
    """The stf film on an oscillatory ``law`` at each map film thickness, at the map
    frequencies inside the law's range ({} without a law or without such a frequency):
    h -> [nominal point, and if ``banded`` the points of the law's shifted_laws(), flattened
    (G' +, G' -, G'' +, G'' -; None for a law that does not exist)]."""
    from rmm.config import continuum_valid

    f = s["frequencies"]
    inside = np.flatnonzero(law.covers(f)) if law is not None else np.array([], dtype=int)
    out = {}
    if not inside.size:
        return out, f[inside]
    laws = [law, *(lw for pair in law.shifted_laws() for lw in pair)] if banded else [law]
    sub = plan.subset(inside)
    for h in dm["film_thickness_m"]:
        pts = []
        for lw in laws:
            if lw is None:
                pts.append(None)
                continue
            itf = Interface("stf", film_thickness_m=h, law=lw, law_name="oscillatory",
                            film_density_kg_m3=s["density"])  # fmt: skip
            plate = material_plate(mat, h_layer, count, itf)
            pts.append(harmonic_point(plate, f[inside], s["load"], s["numerics"], s["stf"], sub))
        r = pts[0]
        r["added_mass_kg_m2"] = np.full(inside.size, (count - 1) * s["density"] * h)
        valid = continuum_valid(h, s["diameter"], s["min_diameters"])
        r["film_continuum_valid"] = np.full(inside.size, bool(valid))
        out[h] = pts
    return out, f[inside]


#: band columns of the oscillatory rows (no blast: their blast columns are empty)
OSCILLATORY_BAND_KEYS = ("c_eq_pa_s_per_m", "loss_factor")
#: standard normal quantile of 0.95: y -/+ Z95 sd is the linearised 5-95 % interval
Z95 = 1.6448536269514722


def linearised_band(nominal: Mapping, moved: list[tuple], keys) -> dict[str, np.ndarray]:
    """``{key}_p05``, ``_p50``, ``_p95``, ``_sd`` of a point whose inputs have independent
    errors: ``moved`` holds per input the (plus, minus) points of that input moved by + and -
    one error (minus None: one-sided). Delta method with the larger one-sided change,
    d_k = max(|y_k+ - y|, |y_k- - y|) (near an extremum of y, e.g. the damping optimum of the
    loss factor, a central difference vanishes; the larger side does not),
    sd = sqrt(sum_k d_k^2), y -/+ Z95 sd (a Gaussian output). NaN where a moved point's
    equivalent-linear or flexural solve did not converge."""
    out = {}
    points = [p for pair in moved for p in pair if p is not None]
    ok = np.logical_and.reduce(
        [
            np.asarray(p.get(k, True), dtype=bool)
            for p in points
            for k in ("converged", "flexural_converged")
        ]
    )
    for key in keys:
        y0 = np.asarray(nominal[key], dtype=float)
        var = np.zeros_like(y0)
        for pair in moved:
            d = [np.abs(np.asarray(p[key], dtype=float) - y0) for p in pair if p is not None]
            var += np.max(d, axis=0) ** 2
        sd = np.where(ok, np.sqrt(var), np.nan)
        out[f"{key}_p05"], out[f"{key}_p50"] = y0 - Z95 * sd, y0.copy()
        out[f"{key}_p95"], out[f"{key}_sd"] = y0 + Z95 * sd, sd
    return out


def _records(mat, h, fluid, f, res, numerics, film_law: str) -> list[dict]:
    """One row per map frequency."""
    tag = window_tag(numerics.observation_half_width_m)
    fixed = {
        "layer_material": mat,
        "film_thickness_m": h,
        "fluid": fluid,
        "film_law": film_law,
        "blast_window_half_width_m": numerics.observation_half_width_m,
    }
    out = []
    for j, fj in enumerate(f):
        row = dict(fixed, frequency_hz=float(fj))
        ordered = [k for k in ROW_KEYS if k in res] + [k for k in res if k not in ROW_KEYS]
        for key, val in ((k, res[k]) for k in ordered):
            name = f"dissipated_fraction_{tag}" if key == "dissipated_fraction" else key
            row[name] = np.asarray(val)[j].item()
        out.append(row)
    return out


def _columns(records: list[dict]) -> dict[str, list]:
    """Rows -> columns (union of keys, NaN where a row lacks one)."""
    keys: list[str] = []
    for r in records:
        keys += [k for k in r if k not in keys]
    return {k: [r.get(k, np.nan) for r in records] for k in keys}


#: columns of design_map_c_sweep.csv
SWEEP_COLUMNS = (
    "layer_material",
    "frequency_hz",
    "c_pa_s_per_m",
    "loss_factor",
    "converged",
    "c_impedance_estimate_pa_s_per_m",
    "is_optimum",
)


def _sweep_rows(
    out: dict[str, list], mat: str, f: np.ndarray, cs: np.ndarray, c_imp: float, swept: list
) -> None:
    """Rows of the loss-factor sweep of one material (plain viscous films of C from 1e-3 to
    1e3 times the impedance estimate); the numerical optimum per frequency is marked."""
    eta = np.array([p["loss_factor"] for p in swept])  # NaN where the modal wave is not found
    for j in range(f.size):
        col = eta[:, j]
        best = int(np.nanargmax(col)) if np.any(np.isfinite(col)) else -1
        for i, c in enumerate(cs):
            out["layer_material"].append(mat)
            out["frequency_hz"].append(float(f[j]))
            out["c_pa_s_per_m"].append(float(c))
            out["loss_factor"].append(float(col[i]))
            out["converged"].append(bool(np.isfinite(col[i])))
            out["c_impedance_estimate_pa_s_per_m"].append(float(c_imp))
            out["is_optimum"].append(i == best)
