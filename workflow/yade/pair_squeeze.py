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

import csv
import json
import math
import os
import sys
import time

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


def fail(code, message):
    sys.stderr.write("pair_squeeze.py: error: " + message + "\n")
    sys.stderr.flush()
    os._exit(code)


def main():
    if len(sys.argv) != 3:
        fail(2, f"expected 2 arguments (PARAMS.json OUT.csv), got {len(sys.argv) - 1}")
    params_path, out_path = sys.argv[1:3]
    if not os.path.isfile(params_path):
        fail(2, f"input file not found: {params_path}")
    try:
        with open(params_path) as fh:
            p = json.load(fh)
    except ValueError as exc:
        fail(2, f"cannot parse {params_path}: {exc}")
    missing = [k for k in KEYS if k not in p]
    if missing:
        fail(2, f"parameters {params_path}: missing {missing}")
    for k in KEYS:
        v = p[k]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            fail(2, f"parameter {k} = {v!r} must be a finite number")
        if k != "roughness" and v <= 0:
            fail(2, f"parameter {k} = {v!r} must be > 0")
    if not p["gap_start"] > p["gap_end"] > p["roughness"] * 0.5 * (p["r1"] + p["r2"]):
        fail(2, "need gap_start > gap_end > roughness * mean radius")

    from yade import (
        Bo1_Sphere_Aabb,
        ForceResetter,
        FrictMat,
        Ig2_Sphere_Sphere_ScGeom6D,
        InsertionSortCollider,
        InteractionLoop,
        Ip2_FrictMat_FrictMat_LubricationPhys,
        Law2_ScGeom_PotentialLubricationPhys,
        LinExponentialPotential,
        NewtonIntegrator,
        O,
        PyRunner,
        Vector3,
        utils,
    )

    r1, r2 = float(p["r1"]), float(p["r2"])
    a_m = 0.5 * (r1 + r2)
    r_star = r1 * r2 / (r1 + r2)
    # kn = 2 E R* for two equal materials (Ip2_FrictMat_FrictMat_LubricationPhys)
    mat = O.materials.append(
        FrictMat(young=p["kn"] / (2.0 * r_star), poisson=0.5, density=1.0, frictionAngle=0.0)
    )
    reach = (p["gap_start"] * 1.5) / a_m
    factor = 1.0 + 0.5 * reach
    b1 = utils.sphere(Vector3(0, 0, 0), r1, material=mat, fixed=True)
    b2 = utils.sphere(Vector3(r1 + r2 + p["gap_start"] * 1.2, 0, 0), r2, material=mat, fixed=True)
    O.bodies.append([b1, b2])
    b2.state.vel = Vector3(-p["velocity"], 0, 0)
    pot = LinExponentialPotential()
    pot.setParameters(-1.0e5, 0.02 - 1.0e5, 0.0)  # zero potential
    law = Law2_ScGeom_PotentialLubricationPhys(
        activateTangencialLubrication=False,
        activateTwistLubrication=False,
        activateRollLubrication=False,
        MaxDist=reach,
        SolutionTol=1e-12,
        MaxIter=200,
        potential=pot,
    )
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=factor)]),
        InteractionLoop(
            [Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=factor)],
            [Ip2_FrictMat_FrictMat_LubricationPhys(eta=p["eta"], eps=p["roughness"], keps=1.0)],
            [law],
        ),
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
            fail(4, "timeout after {:.0f} s".format(p["timeout_s"]))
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
            fail(3, f"non-finite force at gap {gap:g}")
        rows.append((gap, ph.u, f_lub, f_tot))

    import builtins

    builtins.record = record
    try:
        O.run(n_steps, True)
    except Exception as exc:  # noqa: BLE001
        fail(3, f"YADE stopped: {str(exc).splitlines()[0]}")
    if len(rows) < 3:
        fail(3, "fewer than 3 samples recorded")
    tmp = out_path + ".tmp"
    with open(tmp, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(
            (
                "gap",
                "fluid_gap",
                "lubrication_force",
                "normal_force",
                "r1",
                "r2",
                "a_mean",
                "r_star",
            )
        )
        for row in rows:
            w.writerow(
                [repr(float(v)) for v in row] + [repr(r1), repr(r2), repr(a_m), repr(r_star)]
            )
    os.replace(tmp, out_path)
    os._exit(0)


main()
