# Cross-check overlay: adds a denser, larger matched state (N = 300, phi = 0.585) whose frictional
# contact network persists over the steady window in LAMMPS (Z 2.71) and nearly in YADE (Z 2.39;
# docs/crosscheck.md, "Persistent network state"); too expensive for the default stage (YADE
# ~700 CPU-s). Run it with
#   snakemake --cores 2 --configfile profiles/study/crosscheck.yaml results/crosscheck/crosscheck.csv
# It holds only the crosscheck keys it changes.
crosscheck:
  states:
    matched_network:             # the only screened state with steady-window Z >= 2.5 in LAMMPS
      solid_fraction: 0.585      # own packing (seed and relaxation of the stage)
      n_particles: 300           # 3x the stage's particles: the network no longer comes in bursts
      roughness_a: 0.03          # as matched_dense: overlaps up to 4.5 % a inside YADE's film
      contact_force_per_rate: 1000.0
      max_overlap_bound: 0.045
      shear_rates_1_per_s: [1000.0]
  # no production_states entry: the production frictional state jams on this packing at
  # 1000 1/s (overlap bound 0.05 a at strain 0.59); docs/crosscheck.md
  yade_timeout_s: 3000           # the N = 300 YADE run takes ~30 min of wall time on a loaded machine
