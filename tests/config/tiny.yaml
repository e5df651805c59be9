# Configuration of the shear-thickening-fluid workflow.
# Physical values are SI. Edit a value and rerun `snakemake --cores 2`: exactly the
# stages that depend on it rerun. The schema (workflow/schemas/config.schema.yaml)
# gives every key's range; a bad value stops the run before any job starts.

# ---- The suspension: 500 nm silica spheres in polyethylene glycol 200 -----------------
suspension:
  particle_diameter_m: 5.0e-7     # small-species diameter (the study's nominal 500 nm); length unit a = radius
  radius_ratio: 1.4               # large/small radius; bidisperse so the dense packing does not crystallise
  volume_ratio: 1.0               # total large-sphere volume / total small-sphere volume (equal volumes)
  solid_fraction: 0.57            # phi, the original study's value
  particle_density_kg_m3: 2200.0  # amorphous silica
  fluid_viscosity_pa_s: 0.05      # PEG 200 at 25 C
  fluid_density_kg_m3: 1125.0     # PEG 200

# ---- The packing every shear run starts from ---------------------------------------------
packing:
  n_particles: 500                # suspension particles in the periodic cell
  seed: 20261212                  # insertion seed: same seed, same data file
  max_overlap: 0.01               # accept the packing only if every overlap < 1 % of a
  mpi_tasks: 1                    # MPI ranks for the packing job

# ---- Particle interactions (the force field every micro run uses: lammps_inputs/forcefield.in)
# Reduced units inside the simulations: length = small radius a, force = F0, time =
# 6 pi eta_f a^2 / F0 (stf.units). Each term can be switched off for a control run.
interactions:
  contact_model: hertz_mindlin   # hertz_mindlin (Hertz + Mindlin friction, as the study) | linear (Hooke + Coulomb, YADE-matched)
  friction_coefficient: 0.5      # Coulomb sliding friction mu between touching surfaces (0 = frictionless; 1 gives DST, README)
  youngs_modulus_pa: 7.0e+10      # silica's E; reported as E a^2/F0 only: the runs scale the stiffness (numerics.target_max_overlap)
  poisson_ratio: 0.17            # silica; sets the Mindlin tangential stiffness (hertz/material)
  restitution_coefficient: 0.5   # contact damping (tsuji form) of dry collisions; lubrication dominates anyway
  tangential_damping_ratio: 1.0  # tangential / normal contact damping
  linear_tangential_stiffness_ratio: 0.5  # linear model only: k_t / k_n
  repulsion: true                # short-range repulsion F0 exp(-h/lambda) (electrostatic/steric); sets the onset stress
  repulsion_force_n: 1.5e-10     # F0 in N (150 pN; force unit, F0/a^2 = 2400 Pa): thickening onset between 30 and 100 1/s; onset rate ~ F0 (README)
  repulsion_length_a: 0.02       # lambda / a (5 nm for a = 250 nm)
  repulsion_cutoff_lengths: 10.0 # repulsion cut at h = 10 lambda (force jump exp(-10) F0)
  lubrication: true              # pair lubricate/stf (the plugin): 6 pi eta R*^2 v_n / max(h, h_min)
  tangential_lubrication: true   # add the log(1/h) shear/rotation lubrication terms (raise the low-rate viscosity)
  lubrication_form: standard     # standard (correct R*) | study (the study's 6 pi eta R^2/H, cut below H = 0.01 r)
  lubrication_min_gap_a: 0.01    # h_min / a_m: regularisation (roughness) of the 1/h divergence (a_m = (a_i + a_j)/2, the pair's mean radius)
  lubrication_max_gap_a: 0.25    # h_max / a_m: lubrication range (fraction of the pair's mean radius)
  drag: true                     # one-body Stokes drag and rotlet relative to the imposed flow and its spin (fix drag/stf; stands in for the CFD coupling)

# ---- Numerical scaling of the micro runs (results must not depend on these) ---------------
numerics:
  stokes_number: 0.04            # tiny: twice the default St (half the steps); tests check St invariance
  target_max_overlap: 0.01       # stiffness chosen so the reference force gives this overlap (fraction of a)
  max_overlap_bound: 0.1         # tiny: loose bound (the production bound is 0.05)
  contact_force_floor: 1.0       # reference force at low rates, in units of F0
  contact_force_per_rate: 1000.0 # tiny: softer contacts (larger overlaps allowed) to stay fast
  timestep_fraction_contact: 0.07       # dt <= this x contact time pi sqrt(m_eff/k)
  timestep_fraction_lubrication: 0.2    # dt <= this x lubrication time m h_min a_m/(6 pi eta R*^2) of the fastest pair
  timestep_fraction_drag: 0.1           # dt <= this x drag time m/(6 pi eta a)
  neighbor_skin_a: 0.3           # neighbour-list skin (fraction of a)

# ---- Periodic Lees-Edwards shear cell (tiny: 2 rates, short strain) --------------------------
periodic:
  shear_rates_1_per_s: [10.0, 1000.0]  # one LAMMPS job per rate and state
  shear_stresses_pa: [20.0]      # tiny: one stress-controlled run (frictional, low branch)
  states:                        # (merged key by key over config.yaml's states: lists set here)
    frictional: {}
    frictionless: {friction_coefficient: 0.0, contact_force_per_rate: 300.0, shear_rates_1_per_s: [10.0, 1000.0], shear_stresses_pa: []}
  solid_fractions: []
  seeds: []
  strain: 1.2                    # total strain of each run
  transient_strain: 0.4          # strain always discarded before the stationarity test
  min_steady_strain: 0.6         # fail if less steady strain than this remains
  samples_per_strain: 60         # time-series rows per strain unit
  dump_interval_strain: 0.0      # particle dumps: first and last frame only
  mpi_tasks: 1

cone_plate:                      # tiny: a 12 a cone, two rates, 0.3 strain
  shear_rates_1_per_s: [10.0, 1000.0]
  shear_stresses_pa: []          # the stress-controlled cone has its own tiny test
  strains: []
  state: frictional
  solid_fraction: 0.5
  solid_fraction_reference: core
  fill_tolerance: 0.01
  cone_radius_a: 12.0
  cone_angle_rad: 0.7
  truncation_gap_a: 8.0
  strain: 0.3
  transient_strain: 0.1
  min_steady_strain: 0.15
  samples_per_strain: 200
crosscheck:                      # tiny: one matched state, one rate, 40 particles, 1 strain unit
  n_particles: 40
  shear_rates_1_per_s: [300.0]
  states:
    matched_frictionless: {friction_coefficient: 0.0}
  production_states: {matched_frictionless: frictionless}
  strain: 1.0
  production_strain: 1.0
  transient_strain: 0.2
  min_steady_strain: 0.5
  samples_per_strain: 40
  yade_timeout_s: 300
fit:                             # tiny: same fit on the tiny table (models with more parameters than points are skipped)
  geometry: periodic
  state: frictional
  model: auto
  extrapolation: clamp
rmm:                             # tiny: 3 frequencies, a coarse contour, a short blast (fitted law as usual)
  frequencies_hz: [200.0, 2000.0, 12000.0]
  observation_half_width_m: 0.2
  numerics: {dip_nodes: 64, tail_nodes: 32, x_points: 41}
  blast: {time_samples: 32, window_s: 0.01}
  workflow:
    dispersion: {frequencies_hz: [1000.0, 10000.0]}
    design_map: {materials: [steel], film_thickness_m: [3.0e-5, 1.0e-3], frequencies_hz: [1000.0],
                 c_sweep_count: 5, blast_time_samples: 16, blast_window_s: 0.005, contour_nodes: 48,
                 max_iterations: 6}
    uncertainty: {method: linearised}
figures: {}
