# Gap series of the planar Couette cell: how much of what a wall-bounded gap reads is the wall,
# an overlay of config.yaml run with `make gap-series`, i.e.
#   python -m stf.publish --out docs/results/gap_series --tables gap_series -- \
#     .venv/bin/snakemake results/micro/couette/wall_correction.csv \
#     results/figures/couette_profiles.png --cores 2 --keep-going \
#     --configfile profiles/gap_series/gap_series.yaml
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
# Cost, measured with the default numerics (~65 000 steps per strain unit at either rate, 1 rank,
# on a machine at load 8-10 on 2 cores, docs/couette-cell.md): 2.0e6 atom-steps/s for the 5 d
# cell (295 + 283 spheres), 1.1e6 for 10 d (865 spheres), 0.7e6 for 20 d (1425 spheres). The
# four cells hold ~580, 870, 1430 and 2570 spheres, so 3 strain units per run cost ~1, 2.5, 6
# and ~14 CPU-min (40 d extrapolated at 0.6e6): ~24 CPU-min per (rate, seed) set, 16 runs
# ~95 CPU-min (~50 min on 2 cores; ~35 CPU-min on an idle machine at 2e6 atom-steps/s). At
# 1000 1/s the 5-diameter gap jammed in a 0.3-strain trial (the wall stress grew without bound
# until an overlap reached numerics.max_overlap_bound at strain
# 0.29): such a run fails with that one line and --keep-going runs the rest. The wall
# correction's bulk reference is the default run's periodic stage (its rate and stress runs,
# the same force field and numerics), which the correction's rule pulls in.
couette:
  enabled: true
  gaps_diameters: [5.0, 10.0, 20.0, 40.0]
  shear_rates_1_per_s: [10.0, 1000.0]
  seeds: [20261212, 20261213]
