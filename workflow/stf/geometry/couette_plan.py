"""Which Couette cells and runs a config asks for (section ``couette``), as the file names of
the rules in workflow/rules/couette.smk, and the spec of one cell and of one run.

One cell per (solid fraction, seed, gap) cut from the periodic stage's packing of that phi and
seed; one rate-controlled run per cell and shear rate. The run spec is the periodic cell's
(:func:`stf.geometry.periodic.run_spec` of ``couette.state``: the same force field and numerics)
with the Couette sampling and cell in place of the periodic ones.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from stf.geometry.periodic import run_spec as periodic_run_spec
from stf.geometry.periodic_plan import label

CELL = "results/micro/couette/cells/phi{phi}_seed{seed}/H{gap}"
RUN = "results/micro/couette/runs/phi{phi}_seed{seed}/H{gap}_gd{rate}"
#: the run keys of section couette that a run spec carries
RUN_KEYS = (
    "strain transient_strain min_steady_strain samples_per_strain dump_interval_strain "
    "profile_interval_strain profile_bin_a core_fraction depletion_fraction"
).split()


def phi_label(config: Mapping[str, Any]) -> str:
    """The solid fraction of the cells, as wildcard text (four decimals, as the packings')."""
    return f"{config['couette']['solid_fraction']:.4f}"


def cell_spec(config: Mapping[str, Any], gap_diameters: float) -> dict[str, Any]:
    """What cutting one cell depends on (lengths in a)."""
    cw = config["couette"]
    return {
        "gap_a": 2.0 * float(gap_diameters),
        "wall_thickness_a": 2.0 * float(cw["wall_thickness_diameters"]),
        "lateral_replicas": int(cw["lateral_replicas"]),
    }


def run_spec(
    config: Mapping[str, Any], gap_diameters: float, shear_rate_1_per_s: float, seed: int
) -> dict[str, Any]:
    """Everything one Couette run depends on (Snakemake ``params:``)."""
    cw = config["couette"]
    spec = periodic_run_spec(
        config, cw["state"], shear_rate_1_per_s, phi=cw["solid_fraction"], seed=seed
    )
    spec["geometry"] = "couette"
    spec["gap_diameters"] = float(gap_diameters)
    spec["run"] = {k: cw[k] for k in RUN_KEYS}
    return spec


def runs(config: Mapping[str, Any], *, first_seed: bool = False) -> list[str]:
    """Folders of every Couette run: each seed (``first_seed``: the first only), gap and rate."""
    cw = config["couette"]
    seeds = cw["seeds"][:1] if first_seed else cw["seeds"]
    return [
        RUN.format(phi=phi_label(config), seed=seed, gap=label(gap), rate=label(rate))
        for seed in seeds
        for gap in cw["gaps_diameters"]
        for rate in cw["shear_rates_1_per_s"]
    ]
