# Configuration of the default run of the shear-thickening-fluid workflow.
#
# Every key has its default, type, unit and range in one place, its schema:
# workflow/schemas/config.schema.yaml (the workflow) and rmm/plate.schema.yaml (the plate keys
# of rmm:); docs/configuration.md lists them all, generated from the two schemas. This file
# holds only what the default run sets differently, each with its reason. To change any other
# value, add its key here (or to a file passed with --configfile) and rerun
# `snakemake --cores 2`: exactly the stages that depend on it rerun. A bad value stops the run
# before any job starts, naming the key and the allowed range. Physical values are SI.

# ---- Periodic Lees-Edwards shear cell (the bulk reference) -----------------------------------
periodic:
  shear_rates_1_per_s: [10.0, 1000.0]         # the low branch and the thickened one the plate's films reach
  shear_stresses_pa: [30.0, 75.0, 180.0, 420.0, 1000.0]  # stress control through the onset (60-200 Pa at phi 0.57)
  states:                        # named variants of the force field (overrides of interactions/numerics)
    frictional: {}               # production: the sections' settings
    frictionless:                # control: mu = 0 only (same contacts and stiffness: 2.0x the steps of the former
                                 # softer control), so one rate (above the onset), rate control only
      {friction_coefficient: 0.0, shear_rates_1_per_s: [1000.0], shear_stresses_pa: []}

# ---- Oscillatory shear of the periodic cell (docs/oscillatory.md) -----------------------------
oscillatory:                     # a small set, so that the plate's films can also be run on the law of the strain
  enabled: true                  # they see (design_map.csv film_law = oscillatory): 2 runs of ~120 CPU-s at the
                                 # default 1 kHz (a cycle costs ~2e5 steps at any frequency)
  strain_amplitudes: [0.01, 0.1] # the linear regime and 10x it
  n_particles: 100               # not the 500 of the steady runs: 100 spheres cost 2.3x less per cycle
  cycles: 5                      # 4 analysed after 1 transient (2 per half: the stationarity test needs them):
                                 # a demonstration, not a converged modulus
  transient_cycles: 1            # (the profiles/oscillatory runs: 500 spheres, 10 analysed cycles)

# ---- Scaled cone-plate cell (the simulated rheometer; docs/micro-cone-plate.md) -------------
cone_plate:
  shear_stresses_pa: [40.0, 2000.0]  # a free cone driven by the torque of each stress, below and above the onset
  strain: 1.2                    # cost ~ R^3 x strain: 8-30 CPU-s per strain unit at R = 15 a
  strains: [2.4, 1.2, 1.2, 1.2]  # per rate of shear_rates_1_per_s: at 10 1/s the stress still relaxes (-10 %) over 0.5-1.2
  transient_strain: 0.5          # 0.5 + 0.5 steady fit into the 1.2-strain runs (the defaults 0.7 + 0.6 do not)
  min_steady_strain: 0.5
  numerics: {timestep_fraction_contact: 0.1}  # dt = 0.1 contact time (10 steps per contact; 0.07 costs 1.43x more)

# ---- YADE cross-check of the periodic cell (docs/yade-crosscheck.md, docs/crosscheck.md) ----
crosscheck:
  states:                        # one matched state: the lubrication branch; the study adds matched_dense and
                                 # matched_frictional, profiles/study/crosscheck.yaml an N = 400 network state
    matched_frictionless: {friction_coefficient: 0.0, shear_rates_1_per_s: [100.0]}
  production_states:             # matched state -> production periodic state compared with it (same packing)
    matched_frictionless: frictionless

# ---- Viscosity law fit (docs/viscosity-fit.md) ------------------------------------------
fit:
  stress_law:
    beta: null                   # fitted: the stress points through the onset need it (beta = 1 misses the 500 Pa point by 45 %)

# ---- Plate model: reverberation-matrix method (RMM), rmm/ package ---------------------
rmm:
  interfaces:                    # the four films between the study's five steel layers: the fitted law, 1 mm thick,
                                 # with the film's inertia at the suspension's density (1738 kg/m^3)
    - {type: stf, film_thickness_m: 1.0e-3, law: results/fit/law.json, film_density_kg_m3: suspension}
  blast:                         # a 40 ms synthesis window (256 samples: the default time step), so that the films'
                                 # whole-plate energy is reported up to 20 ms (t_e = 0.5 x window_s)
    window_s: 0.04
    time_samples: 256
    report_times_s: [1.0e-3, 5.0e-3, 2.0e-2]
