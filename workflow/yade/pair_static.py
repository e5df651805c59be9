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

import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # the sibling modules
import scene  # noqa: E402
from potential import repulsion_potential  # noqa: E402


def main():
    if len(sys.argv) < 6:
        scene.fail(2, "usage: pair_static.py PARAMS.json R1 R2 OUT.csv GAP [GAP ...]")
    try:
        with open(sys.argv[1]) as fh:
            p = json.load(fh)
        r1, r2 = float(sys.argv[2]), float(sys.argv[3])
        gaps = [float(g) for g in sys.argv[5:]]
    except (OSError, ValueError) as exc:
        scene.fail(2, str(exc))
    out_path = sys.argv[4]
    from yade import NewtonIntegrator, O, Vector3, utils

    s = p["radius_scale"]
    mat = scene.friction_material(p["kn"] / s, p["ks_over_kn"], 1.0, 0.0)
    pot = repulsion_potential(p["repulsion_amplitude"], p["repulsion_length"], p["contact_alpha"])
    law = scene.lubrication_law(pot, p["lubrication_range"], False, 1e-12, 300)
    f = scene.detection_factor(p["lubrication_range"])
    O.engines = scene.interaction_engines(law, f, p["eta"], p["roughness"]) + [
        NewtonIntegrator(damping=0.0)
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
            scene.fail(3, f"non-finite force at h = {h:g}")
        rows.append((h, ph.u, force, int(ph.contact)))
    scene.write_csv(
        out_path,
        ("gap", "fluid_gap", "normal_force", "contact"),
        [[repr(float(v)) for v in row[:3]] + [row[3]] for row in rows],
    )
    os._exit(0)


main()
