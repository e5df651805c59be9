# The `paper` configuration: production settings for a cluster. Merged over config.yaml
# (Snakemake updates the config key by key; lists are replaced):
#
#   snakemake -n --profile profiles/paper                        # dry run (= --configfile profiles/paper/paper.yaml)
#   snakemake --profile profiles/paper --workflow-profile profiles/slurm   # SLURM
#
# Periodic stage: 4000 particles, h_min = 1e-3 a_m, 20 strain units (10 averaged), three seeds,
# a phi sweep 0.50-0.58 over 8 shear rates, 16 MPI ranks per run:
# 3 states x 6 phi x 3 seeds x 8 rates = 432 runs. Cost estimate (docs/periodic-cell.md): with
# h_min = 1e-3 a_m the lubrication time step is 10x shorter (~3e5 steps per strain unit at
# St = 0.02), so one run is 4000 x 20 x 3e5 = 2.4e10 atom-steps ~ 1-2 h on 16 cores.
# Other stages may add their paper settings (cone-plate radius, YADE size) below.

packing:
  n_particles: 4000              # suspension particles per periodic cell

interactions:
  lubrication_min_gap_a: 1.0e-3  # h_min = 1e-3 a_m (fraction of the pair mean radius a_m; the default 1e-2 is a speed compromise)

numerics:
  stokes_number: 0.01            # closer to the overdamped limit than the default 0.02

periodic:
  shear_rates_1_per_s: [1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0]
  shear_stresses_pa: []
  states:                        # merged key by key over config.yaml's
    frictionless: {shear_rates_1_per_s: [1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0]}
    no_tangential_lubrication: {tangential_lubrication: false}
  solid_fractions: [0.50, 0.52, 0.54, 0.56, 0.57, 0.58]
  seeds: [20261212, 20261213, 20261214]
  strain: 20.0
  transient_strain: 2.0
  min_steady_strain: 10.0
  samples_per_strain: 50
  dump_interval_strain: 1.0
  mpi_tasks: 16

# Cone-plate stage: a 100 a cone (200 small diameters) at the smaller angle 0.3 rad with a
# truncation gap of 12 a (6 diameters; truncation radius 39 a, torque correction 1.5 %), about
# 5e4 suspension + 2e4 wall spheres, every periodic rate, 6 strain units (3 averaged), 16 MPI
# ranks per run: ~7e4 atoms x 6 x 3e5 steps ~ 1.3e11 atom-steps, ~2-3 h per rate on 16 cores.
cone_plate:
  shear_rates_1_per_s: [1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0]
  cone_radius_a: 100.0
  cone_angle_rad: 0.3
  truncation_gap_a: 12.0
  strain: 6.0
  strains: []                    # one strain (above) for every rate
  transient_strain: 2.0
  min_steady_strain: 3.0
  samples_per_strain: 50
  dump_interval_strain: 1.0
  mpi_tasks: 16

# YADE cross-check (docs/yade-crosscheck.md): 1000 particles, 4 rates through the onset, 10 strain
# units (6 averaged), both matched states, St = 0.05. YADE at ~1e5 atom-steps/s per core and
# ~3e4 steps per strain unit: 1000 x 10 x 3e4 = 3e8 atom-steps ~ 0.5-1 h per run on 4 threads.
crosscheck:
  n_particles: 1000
  shear_rates_1_per_s: [10.0, 100.0, 300.0, 1000.0]
  states:                        # the phi = 0.57 states at all four rates (config.yaml: one rate each)
    matched_frictionless: {shear_rates_1_per_s: [10.0, 100.0, 300.0, 1000.0]}
    matched_frictional: {shear_rates_1_per_s: [10.0, 100.0, 300.0, 1000.0]}
  stokes_number: 0.05
  strain: 10.0
  production_strain: 10.0
  transient_strain: 2.0
  min_steady_strain: 6.0
  yade_threads: 4
  yade_timeout_s: 36000
  mpi_tasks: 4

oscillatory:
  enabled: false                 # config.yaml's small oscillatory set (100 spheres, 4 analysed cycles) is a demonstration;
                                 # the oscillatory grid is profiles/oscillatory_grid's, run on its own
