"""The repository's input files, passed by the tests to the library as the rules pass their
declared inputs: the LAMMPS templates, the plugin sources and the workflow's config schema."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LMP_INPUTS = ROOT / "lammps_inputs"
CONFIG_SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
PLUGIN_SOURCES = ROOT / "plugins" / "lubricate_stf"
FORCEFIELD = LMP_INPUTS / "forcefield.in"
#: the template inputs of stf.run.periodic_shear.run_periodic_shear (keyword arguments)
PERIODIC_INPUTS = {
    "template": LMP_INPUTS / "periodic_shear.in",
    "forcefield": FORCEFIELD,
    "stress_control": [LMP_INPUTS / "stress_control.in", LMP_INPUTS / "stress_control_final.in"],
}
#: the template inputs of stf.run.cone_plate_shear.run_cone_plate (keyword arguments)
CONE_PLATE_INPUTS = {"template": LMP_INPUTS / "cone_plate.in", "forcefield": FORCEFIELD}
CONE_PLATE_FILL = LMP_INPUTS / "cone_plate_fill.in"
#: the template inputs of stf.run.couette_shear.run_couette (keyword arguments)
COUETTE_INPUTS = {"template": LMP_INPUTS / "couette.in", "forcefield": FORCEFIELD}
