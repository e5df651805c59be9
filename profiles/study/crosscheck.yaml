# Cross-check overlay: adds a matched state whose frictional contact network persists over the
# whole steady window in both engines (docs/crosscheck.md, "Persistent network state"), too
# expensive for the default stage (YADE ~3x the N = 100 dense state). Run it with
#   snakemake --cores 2 --configfile profiles/study/crosscheck.yaml results/crosscheck/crosscheck.csv
# It holds only the crosscheck keys it changes.
crosscheck:
  states:
    matched_network:             # phi = 0.585, N = 300: steady-window Z >= 2.5 (LAMMPS screen)
      solid_fraction: 0.585      # own packing (seed and relaxation of the stage)
      n_particles: 300           # 3x the stage's particles: the network no longer comes in bursts
      roughness_a: 0.03          # as matched_dense: overlaps up to 4.5 % a inside YADE's film
      contact_force_per_rate: 1000.0
      max_overlap_bound: 0.045
      shear_rates_1_per_s: [1000.0]
  # no production_states entry: the production frictional state jams on this packing at
  # 1000 1/s (overlap bound 0.05 a at strain 0.59); docs/crosscheck.md
  yade_timeout_s: 3000           # the N = 300 YADE run takes ~30 min of wall time on a loaded machine
