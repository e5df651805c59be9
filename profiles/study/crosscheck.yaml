# Cross-check overlay: adds a denser, larger matched state (N = 400, phi = 0.5875) whose frictional
# contact network persists over the steady window (docs/crosscheck.md, "Persistent network
# state"); too expensive for the default stage (YADE ~1000 CPU-s). Run it with
#   snakemake --cores 2 --configfile profiles/study/crosscheck.yaml results/crosscheck/crosscheck.csv
# It holds only the crosscheck keys it changes.
crosscheck:
  states:
    matched_network:             # screened (LAMMPS matched): steady-window Z 2.94 at N 400, phi 0.5875
      solid_fraction: 0.5875     # own packing (seed and relaxation of the stage)
      n_particles: 400           # 4x the stage's particles: the network no longer comes in bursts
      roughness_a: 0.03          # as matched_dense: overlaps up to 4.5 % a inside YADE's film
      contact_force_per_rate: 1000.0
      max_overlap_bound: 0.045
      shear_rates_1_per_s: [1000.0]
  # no production_states entry: the production frictional state jams on these dense packings at
  # 1000 1/s (overlap bound 0.05 a; docs/crosscheck.md)
  yade_timeout_s: 7200           # the N = 400 YADE run takes ~1000 CPU-s, longer on a loaded machine
