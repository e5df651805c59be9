# Static normal force of a pair in YADE with the parameters of a shear run (mapping check).
#
#     yade -n -x workflow/yade/pair_static.py PARAMS.json R1 R2 OUT.csv GAP [GAP ...]
#
# PARAMS.json is a shear_periodic.py parameter file (stf.crosscheck.matched.yade_parameters). Two
# spheres of packing radii R1, R2 (shrunk by radius_scale as in the shear runs) are held at
# each LAMMPS-equivalent surface gap h (centre distance - R1 - R2) until the film is at rest;
# OUT.csv lists h, YADE's film gap u, the repulsive normal force and the contact flag. The
# matched LAMMPS pair gives k_n max(-h, 0) + F0 exp(-h / lambda) for small spheres.
# Exit codes: 0 success, 2 bad arguments, 3 numerical failure. GPL-2.0-or-later.

import csv
import json
import math
import os
import sys


def fail(code, message):
    sys.stderr.write("pair_static.py: error: " + message + "\n")
    sys.stderr.flush()
    os._exit(code)


def main():
    if len(sys.argv) < 6:
        fail(2, "usage: pair_static.py PARAMS.json R1 R2 OUT.csv GAP [GAP ...]")
    try:
        with open(sys.argv[1]) as fh:
            p = json.load(fh)
        r1, r2 = float(sys.argv[2]), float(sys.argv[3])
        gaps = [float(g) for g in sys.argv[5:]]
    except (OSError, ValueError) as exc:
        fail(2, str(exc))
    out_path = sys.argv[4]
    sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
    from potential import repulsion_potential
    from yade import (
        Bo1_Sphere_Aabb,
        ForceResetter,
        FrictMat,
        Ig2_Sphere_Sphere_ScGeom6D,
        InsertionSortCollider,
        InteractionLoop,
        Ip2_FrictMat_FrictMat_LubricationPhys,
        Law2_ScGeom_PotentialLubricationPhys,
        NewtonIntegrator,
        O,
        Vector3,
        utils,
    )

    s = p["radius_scale"]
    mat = O.materials.append(
        FrictMat(young=p["kn"] / s, poisson=p["ks_over_kn"], density=1.0, frictionAngle=0.0)
    )
    pot = repulsion_potential(p["repulsion_amplitude"], p["repulsion_length"], p["contact_alpha"])
    law = Law2_ScGeom_PotentialLubricationPhys(
        activateTangencialLubrication=False,
        activateTwistLubrication=False,
        activateRollLubrication=False,
        MaxDist=p["lubrication_range"],
        SolutionTol=1e-12,
        MaxIter=300,
        potential=pot,
    )
    f = 1.0 + 0.5 * p["lubrication_range"] * 1.01
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=f)]),
        InteractionLoop(
            [Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=f)],
            [Ip2_FrictMat_FrictMat_LubricationPhys(eta=p["eta"], eps=p["roughness"], keps=1.0)],
            [law],
        ),
        NewtonIntegrator(damping=0.0),
    ]
    b1 = utils.sphere((0, 0, 0), r1 * s, material=mat, fixed=True)
    b2 = utils.sphere(
        (r1 + r2 + 0.5 * p["lubrication_range"], 0, 0), r2 * s, material=mat, fixed=True
    )
    O.bodies.append([b1, b2])
    O.dt = 1.0e-4
    O.run(5, True)
    rows = []
    for h in gaps:
        b2.state.pos = Vector3(r1 + r2 + h, 0, 0)
        O.run(20000, True)  # the film relaxes (time scale 3/2 nun / (kn u) << 2 time units)
        if not O.interactions.has(0, 1):
            rows.append((h, float("nan"), 0.0, 0))
            continue
        ph = O.interactions[0, 1].phys
        force = -ph.normalForce[0]  # force on sphere 1 along -x: repulsive > 0
        if not math.isfinite(force):
            fail(3, f"non-finite force at h = {h:g}")
        rows.append((h, ph.u, force, int(ph.contact)))
    with open(out_path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(("gap", "fluid_gap", "normal_force", "contact"))
        for row in rows:
            w.writerow([repr(float(v)) for v in row[:3]] + [row[3]])
    os._exit(0)


main()
