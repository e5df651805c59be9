# Gap series of the planar Couette cell: how much of what a wall-bounded gap reads is the wall,
# an overlay of config.yaml run with
#   .venv/bin/snakemake results/micro/couette/gap_series.csv results/figures/couette_profiles.png \
#     --cores 2 --keep-going --configfile profiles/gap_series/gap_series.yaml
# (resumable: rerun the same command). Why: the cone-plate cell reads a thinner suspension than
# the periodic bulk because its ordered walls deplete and order the layers next to them across a
# gap of ~5 diameters; rough amorphous walls cut from the suspension itself and gaps up to 40
# diameters measure the apparent viscosity, the core viscosity, the slip length and the depletion
# layer as functions of the gap H, from which the wall correction eta_app = eta_bulk / (1 + 2 b / H)
# is fitted and checked against the periodic bulk at the largest gap (docs/couette-cell.md).
# It holds only what differs from config.yaml:
# - gaps 5, 10, 20, 40 diameters (a factor 8) at phi 0.57 (suspension.solid_fraction), walls
#   2.5 diameters thick, the 500-sphere packing's width (17.5 a) in x and z;
# - the two branches the plate's films reach, 10 and 1000 1/s (nominal rate U / H);
# - two independent packings (seeds).
# Cost, from a measured tiny run (gap 5 d: 295 suspension + 283 wall spheres, 1 rank:
# 2.0e6 atom-steps/s, ~65 000 steps per strain unit at either rate, docs/couette-cell.md): the
# four cells hold ~580, 860, 1430 and 2570 spheres, so 3 strain units per run cost ~8.5 min of
# CPU per (rate, seed) set of four gaps, 16 runs ~35 CPU-min (~20 min on 2 cores) if the
# throughput holds at 2570 spheres. At 1000 1/s the 5-diameter gap jammed in the tiny run (the
# wall stress grew without bound until an overlap reached numerics.max_overlap_bound at strain
# 0.29): such a run fails with that one line and --keep-going runs the rest.
couette:
  enabled: true
  gaps_diameters: [5.0, 10.0, 20.0, 40.0]
  shear_rates_1_per_s: [10.0, 1000.0]
  seeds: [20261212, 20261213]
