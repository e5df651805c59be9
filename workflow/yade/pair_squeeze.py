# Two spheres squeezed at constant relative velocity with YADE's implicit lubrication law.
#
#     yade -n -x workflow/yade/pair_squeeze.py PARAMS.json OUT.csv
#
# PARAMS.json: {"r1", "r2", "eta", "kn", "velocity", "gap_start", "gap_end", "roughness",
#               "samples", "timeout_s"} (any consistent units; gaps are surface gaps).
# Sphere 1 is fixed; sphere 2 approaches along x at the imposed velocity. OUT.csv holds per
# sample: the geometric gap (centre distance - r1 - r2), YADE's fluid gap u, the normal
# lubrication force and the total normal force on the pair (magnitudes, repulsive > 0).
# Law: Law2_ScGeom_PotentialLubricationPhys with a zero potential (the law the shear runs use),
# normal lubrication (3/2) pi eta a_m^2 u'/u, a_m = (r1 + r2)/2 (Chevremont et al. 2019).
# Exit codes: 0 success, 2 bad arguments, 3 numerical failure, 4 timeout. GPL-2.0-or-later.

import json
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # the sibling modules
import scene  # noqa: E402

KEYS = (
    "r1",
    "r2",
    "eta",
    "kn",
    "velocity",
    "gap_start",
    "gap_end",
    "roughness",
    "samples",
    "timeout_s",
)
COLUMNS = ("gap", "fluid_gap", "lubrication_force", "normal_force", "r1", "r2", "a_mean", "r_star")


def main():
    if len(sys.argv) != 3:
        scene.fail(2, f"expected 2 arguments (PARAMS.json OUT.csv), got {len(sys.argv) - 1}")
    params_path, out_path = sys.argv[1:3]
    if not os.path.isfile(params_path):
        scene.fail(2, f"input file not found: {params_path}")
    try:
        with open(params_path) as fh:
            p = json.load(fh)
    except ValueError as exc:
        scene.fail(2, f"cannot parse {params_path}: {exc}")
    missing = [k for k in KEYS if k not in p]
    if missing:
        scene.fail(2, f"parameters {params_path}: missing {missing}")
    for k in KEYS:
        v = p[k]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            scene.fail(2, f"parameter {k} = {v!r} must be a finite number")
        if k != "roughness" and v <= 0:
            scene.fail(2, f"parameter {k} = {v!r} must be > 0")
    if not p["gap_start"] > p["gap_end"] > p["roughness"] * 0.5 * (p["r1"] + p["r2"]):
        scene.fail(2, "need gap_start > gap_end > roughness * mean radius")

    from yade import LinExponentialPotential, NewtonIntegrator, O, PyRunner, Vector3, utils

    r1, r2 = float(p["r1"]), float(p["r2"])
    a_m = 0.5 * (r1 + r2)
    r_star = r1 * r2 / (r1 + r2)
    # kn = 2 E R* for two equal materials (Ip2_FrictMat_FrictMat_LubricationPhys)
    mat = scene.friction_material(p["kn"] / (2.0 * r_star), 0.5, 1.0, 0.0)
    reach = (p["gap_start"] * 1.5) / a_m
    factor = 1.0 + 0.5 * reach
    b1 = utils.sphere(Vector3(0, 0, 0), r1, material=mat, fixed=True)
    b2 = utils.sphere(Vector3(r1 + r2 + p["gap_start"] * 1.2, 0, 0), r2, material=mat, fixed=True)
    O.bodies.append([b1, b2])
    b2.state.vel = Vector3(-p["velocity"], 0, 0)
    pot = LinExponentialPotential()
    pot.setParameters(-1.0e5, 0.02 - 1.0e5, 0.0)  # zero potential
    law = scene.lubrication_law(pot, reach, False, 1e-12, 200)
    O.engines = scene.interaction_engines(law, factor, p["eta"], p["roughness"]) + [
        NewtonIntegrator(damping=0.0),
        PyRunner(command="record()", iterPeriod=1),
    ]
    travel = p["gap_start"] * 1.2 - p["gap_end"]
    n_steps = int(p["samples"]) * 20
    O.dt = travel / p["velocity"] / n_steps
    rows = []
    t0 = time.time()

    def record():
        if time.time() - t0 > p["timeout_s"]:
            scene.fail(4, "timeout after {:.0f} s".format(p["timeout_s"]))
        if O.iter % 20 or not O.interactions.has(0, 1) or not O.interactions[0, 1].isReal:
            return
        i = O.interactions[0, 1]
        gap = -i.geom.penetrationDepth
        if gap > p["gap_start"]:
            return
        ph = i.phys
        f_lub = ph.normalLubricationForce.norm()
        f_tot = ph.normalForce.norm()
        if not (math.isfinite(f_lub) and math.isfinite(f_tot)):
            scene.fail(3, f"non-finite force at gap {gap:g}")
        rows.append((gap, ph.u, f_lub, f_tot))

    import builtins

    builtins.record = record
    try:
        O.run(n_steps, True)
    except Exception as exc:  # noqa: BLE001
        scene.fail(3, f"YADE stopped: {str(exc).splitlines()[0]}")
    if len(rows) < 3:
        scene.fail(3, "fewer than 3 samples recorded")
    radii = [repr(r1), repr(r2), repr(a_m), repr(r_star)]
    scene.write_csv(out_path, COLUMNS, [[repr(float(v)) for v in row] + radii for row in rows])
    os._exit(0)


main()
