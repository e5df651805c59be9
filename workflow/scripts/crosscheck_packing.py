"""Rule crosscheck_packing: a small packing for both engines, relaxed for YADE.

Made with the packing stage's generator (stf.packing.make_packing, lammps_inputs/packing.in)
at crosscheck.n_particles, then relaxed (stf.crosscheck.relax_packing) so every surface gap
is >= crosscheck.relax_gap_a: YADE's implicit lubrication cannot start from touching pairs.
Outputs the same spheres as a LAMMPS data file (matched and production LAMMPS runs) and as a
neutral CSV (YADE, system Python).
"""

import json
import tempfile
from pathlib import Path

from stf import crosscheck as cc
from stf.lammps_run import fail_cleanly
from stf.packing import make_packing_for_rule, read_sphere_data

snakemake = globals()["snakemake"]
p = snakemake.params
out = snakemake.output

with fail_cleanly(snakemake.log[0]):
    with tempfile.TemporaryDirectory(dir=Path(out.data).parent) as tmp:
        raw = Path(tmp) / "raw.data"
        summary = make_packing_for_rule(snakemake, raw)
        packing = cc.from_sphere_data(read_sphere_data(raw))
    gap_before = cc.min_gap(packing)
    relaxed = cc.relax_packing(packing, p.relax_gap)
    tmp_data = Path(out.data + ".tmp")
    cc.write_lammps_data(tmp_data, relaxed)
    cc.write_packing_csv(out.csv + ".tmp", relaxed)
    summary.update(
        {
            "min_gap_generated": gap_before,
            "min_gap_relaxed": cc.min_gap(relaxed),
            "relax_gap": p.relax_gap,
            "solid_fraction": relaxed.solid_fraction,
            "max_displacement": float(
                abs(
                    (relaxed.positions - packing.positions + relaxed.box / 2) % relaxed.box
                    - relaxed.box / 2
                ).max()
            ),
        }
    )
    Path(out.csv + ".tmp").replace(out.csv)
    tmp_data.replace(out.data)
    with open(out.summary, "w") as fh:
        json.dump(summary, fh, indent=2, sort_keys=True)
        fh.write("\n")
