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
  friction_coefficient: 0.5      # Coulomb sliding friction mu between touching surfaces (0 = frictionless; 1 gives DST, docs/periodic-cell.md)
  youngs_modulus_pa: 7.0e+10      # silica's E; reported as E a^2/F0 only: the runs scale the stiffness (numerics.target_max_overlap)
  poisson_ratio: 0.17            # silica; sets the Mindlin tangential stiffness (hertz/material)
  restitution_coefficient: 0.5   # contact damping (tsuji form) of dry collisions; lubrication dominates anyway
  tangential_damping_ratio: 1.0  # tangential / normal contact damping
  linear_tangential_stiffness_ratio: 0.5  # linear model only: k_t / k_n
  repulsion: true                # short-range repulsion F0 exp(-h/lambda) (electrostatic/steric); sets the onset stress
  repulsion_force_n: 1.5e-10     # F0 in N (150 pN; force unit, F0/a^2 = 2400 Pa): thickening onset between 30 and 100 1/s; onset rate ~ F0 (docs/periodic-cell.md)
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
  stokes_number: 0.02            # simulated St = rho_p gd a^2/eta_f (physical ~1e-9 gd); sets the reduced mass per rate
  target_max_overlap: 0.01       # stiffness chosen so the reference force gives this overlap (fraction of a)
  max_overlap_bound: 0.05        # a run whose largest overlap exceeds this (fraction of a) fails
  contact_force_floor: 1.0       # reference force at low rates, in units of F0
  contact_force_per_rate: 3000.0 # reference force grows as this x gd* (F0 units) with the stress (thickened branch)
  timestep_fraction_contact: 0.07       # dt <= this x contact time pi sqrt(m_eff/k)
  timestep_fraction_lubrication: 0.2    # dt <= this x lubrication time m h_min a_m/(6 pi eta R*^2) of the fastest pair
  timestep_fraction_drag: 0.1           # dt <= this x drag time m/(6 pi eta a)
  neighbor_skin_a: 0.3           # neighbour-list skin (fraction of a)

# ---- Periodic Lees-Edwards shear cell (the bulk reference) -----------------------------------
periodic:
  shear_rates_1_per_s: [10.0, 100.0, 1000.0]  # rate control: one LAMMPS job per rate and state ([] = none); below, at and above the onset
  shear_stresses_pa: [50.0, 500.0, 3000.0]  # stress control: imposed total shear stress (Pa), one job each, through the onset ([] = none)
  stress_control:                # the feedback loop of the stress-controlled runs (docs/periodic-cell.md)
    relaxation_strain: 0.1       # d ln gd/d strain = -(sigma - tau)/(tau x 0.1): a stress error relaxes over 0.1 strain
    interval_steps: 10           # controller update every 10 time steps
    tolerance: 0.05              # fail if the steady-window mean stress is off the imposed one by > 5 %
    relative_viscosity_guess: 50.0  # initial rate tau/(eta_f x 50) when the state has no rate runs (else interpolated from them)
    max_step_factor: 4.0         # fail if the strain needs more than 4x the steps of the initial rate
  states:                        # named variants; each key overrides interactions/numerics (or sets its own
                                 # shear_rates_1_per_s / shear_stresses_pa)
    frictional: {}               # production: the settings above
    frictionless:                # control: no friction (40x lower stress, softer contacts), two rates, rate control only
      {friction_coefficient: 0.0, contact_force_per_rate: 300.0, shear_rates_1_per_s: [10.0, 1000.0], shear_stresses_pa: []}
  solid_fractions: []            # phi values to run; [] = suspension.solid_fraction
  seeds: []                      # packing seeds; [] = packing.seed
  strain: 2.5                    # total strain of each run
  transient_strain: 1.0          # strain always discarded before the stationarity test
  min_steady_strain: 1.2         # fail if less steady strain than this remains
  samples_per_strain: 100        # time-series rows per strain unit (each an average over its interval)
  dump_interval_strain: 0.0      # particle dumps every this much strain (0 = first and last frame only)
  mpi_tasks: 1                   # MPI ranks per run
# ---- Scaled cone-plate cell (the simulated rheometer; docs/micro-cone-plate.md)
# A cone above a plate, both single layers of glued spheres (rough, rigid walls that see
# the same contact, repulsion and lubrication forces), the apex truncated flat, a smooth rim wall
# (radial force only, no torque: like a rheometer's free surface) keeping the suspension in.
# Rate control (shear_rates_1_per_s: the cone turns at Omega = gd I(alpha), I = int csc^3, the
# exact Newtonian relation) or stress control (shear_stresses_pa: a free cone under a torque).
# Lengths in units of the small radius a. The pair torque averaged over the gap gives
# tau = 3T/(2 pi R^3 f) (f: truncation factor at the cell's angle), eta = tau / gd, and the
# torque the user's rheometer would read; the velocity profile gives the core rate and the slip.
cone_plate:
  shear_rates_1_per_s: [10.0, 30.0, 100.0, 300.0]  # nominal gd = Omega / I(alpha) (exact Newtonian rate), 1/s; one rate-controlled job each, across the onset (30-100 1/s)
  shear_stresses_pa: [40.0, 2000.0]  # stress-controlled runs (free cone driven by the torque of this stress), Pa; one job each; [] = none
  state: frictional              # periodic.states entry whose force field / numerics the cone-plate uses
  solid_fraction: null           # target phi of the fill; null = suspension.solid_fraction
  solid_fraction_reference: core # core: phi met in the gap's core (as the bulk packing), gap: averaged over the whole gap
  fill_iterations: 5             # fills tried to bring the core fraction to the target
  fill_tolerance: 0.004          # accepted |phi_core - target|
  cone_radius_a: 15.0            # simulated cone radius R (= rim wall radius), in a; cost ~ R^3
  cone_angle_rad: 0.7            # simulated cone angle (a small cone needs a large angle to hold a gap of several diameters)
  truncation_gap_a: 10.0         # plate-to-flat-apex gap between sphere centres, in a (5 small diameters; at 8 a, chains of 2-3 spheres bridged the flat centre and jammed at 100 1/s); truncation radius = gap / tan(angle)
  wall_particle_radius_a: 1.0    # glued wall spheres' radius in a (wall roughness)
  wall_particle_spacing_a: 2.0   # their centre distance in a (touching: no suspension sphere fits through)
  seed: 20261212                 # wall-ring phases and suspension insertion
  insertion_scale: 0.7           # fill: insert at 0.7 x radius, then grow to full size
  growth_stages: 10              # fill: growth stages (each an energy minimisation)
  strain: 1.2                    # nominal strain of each run (cost ~ R^3 x strain: 8-30 CPU-s per strain unit at R = 15 a, load-dependent)
  strains: [2.4, 1.2, 1.2, 1.2]  # per rate of shear_rates_1_per_s ([] = strain for all): at 10 1/s the stress still relaxes (-10 %) over 0.5-1.2
  transient_strain: 0.5          # strain always discarded before the stationarity test
  min_steady_strain: 0.5         # fail if less steady strain than this remains
  samples_per_strain: 100        # time-series rows per strain unit
  dump_interval_strain: 0.0      # OVITO dumps every this much strain (0 = first and last frame only)
  truncation_flow_index: 1.0     # power-law index assumed over the truncated centre (1 = Newtonian)
  profile_interval_strain: 0.02  # velocity-profile frames (suspension + cone) every this much strain; those in the steady window give the slip
  profile_bins: 10               # bins of the gap fraction xi (0 plate, 1 cone) in profile.csv
  profile_core_range: [0.25, 0.75]  # xi range of the core whose slope gives the core shear rate
  stress_tolerance: 0.1          # a stress-controlled run fails if its steady-window stress is off the imposed one by more than this fraction
  numerics: {timestep_fraction_contact: 0.1}  # overrides of the numerics section for the cone-plate runs: dt = 0.1 contact time (10 steps per contact; 0.07 costs 1.43x more)
  rim_stiffness_factor: 0.02     # compliant rim / contact stiffness: the sample may dilate at the rim like a meniscus (stiff backstop 1 a further out)
  mpi_tasks: 1                   # MPI ranks per run
  rheometer_cone_radius_m: 0.0125   # the user's rheometer: R_c (25 mm diameter cone) -> torque it would read
  rheometer_cone_angle_rad: 0.1     # the user's rheometer: cone angle -> its Omega = gd tan(alpha)
# ---- YADE cross-check of the periodic cell (docs/yade-crosscheck.md, docs/crosscheck.md) ----
# YADE (Debian's 2023.02a) and LAMMPS with YADE's laws ("matched": linear springs + Coulomb,
# roughness contact, no damping, no drag) shear the same small relaxed packing; the production
# LAMMPS states run on it too. Output: results/crosscheck/crosscheck.csv + parity figure.
crosscheck:
  enabled: true                  # false: leave the cross-check out of the default target
  n_particles: 100               # small on purpose: YADE is ~20x slower (its share of the default run <= 5 min)
  seed: 20261212                 # insertion seed of the cross-check packing
  relax_gap_a: 0.02              # both engines start from this smallest surface gap (fraction of a)
  shear_rates_1_per_s: [100.0, 1000.0]  # at and above the thickening onset (~100 1/s); a state may set its own
  states:                        # matched states (normal lubrication only, docs/crosscheck.md): overrides of
                                 # friction, numerics, roughness_a, solid_fraction and n_particles (own
                                 # packing), shear_rates_1_per_s; the study adds matched_dense and
                                 # matched_frictional, profiles/study/crosscheck.yaml an N = 400 network state
    matched_frictionless: {friction_coefficient: 0.0, shear_rates_1_per_s: [100.0]}  # lubrication branch
  production_states:             # matched state -> production periodic state compared with it (same packing)
    matched_frictionless: frictionless
  roughness_a: 0.01              # YADE roughness eps; LAMMPS matched h_min = eps*2/(2+eps) (docs/crosscheck.md)
  lubrication_max_gap_a: 0.25    # lubrication range h_max / a_mean in both engines (also the repulsion cut)
  restitution_coefficient: 1.0   # no contact damping in the matched LAMMPS (YADE has none)
  linear_tangential_stiffness_ratio: 0.5  # k_t / k_n (YADE: poisson = k_t / (2 k_n))
  stokes_number: 0.1             # same simulated St in both engines (larger than production: YADE's cost ~ St^-1/2)
  target_max_overlap: 0.005      # stiffness: the reference force gives this overlap (keep < roughness_a)
  max_overlap_bound: 0.015       # fail above this overlap (YADE's film would vanish at 2 x roughness_a)
  contact_force_floor: 10.0      # reference force at low rates (F0)
  contact_force_per_rate: 300.0  # reference force per reduced rate (F0)
  strain: 5.0                    # total strain per matched run (LAMMPS and YADE); 2.5 left the
                                 # block errors underestimated (one state 2.4 sigma apart)
  production_strain: 2.5         # total strain of the production LAMMPS runs compared with them
  transient_strain: 0.75         # always discarded (same steady-state analysis as the periodic runs)
  min_steady_strain: 1.0         # fail with less steady strain than this
  samples_per_strain: 50         # stress samples per strain unit
  yade_dt_factor: 0.2            # YADE dt = 0.2 sqrt(m_min / (2 k_max)) from its own stiffness
  yade_series_stiffness_factor: 2.0  # YADE's elastic spring = 2 x k_n in series with film + asperity spring (docs/yade-crosscheck.md)
  yade_timeout_s: 1800           # a YADE run is stopped with a message after this wall time (s)
  yade_threads: 1                # OpenMP threads per YADE run
  mpi_tasks: 1                   # MPI ranks per LAMMPS cross-check run
  agreement_tolerance: 0.15      # agree if within 15 % or two combined standard errors
  coulomb_tolerance: 0.01        # frictional contact: |F_t| >= (1 - 0.01) mu |F_n| (both engines)
  network:                       # "frictional contact network" flag of the table and figure (both engines)
    contact_number: 2.5          # contacts per particle Z >= this
    frictional_fraction: 0.3     # and this fraction of the contacts at the Coulomb limit
    window_strain: 0.5           # strain bins of the table's network-window comparison
# ---- Viscosity law fit (docs/viscosity-fit.md) ------------------------------------------
# Fits quadratic, power_law, cross, carreau_yasuda (one phi, rate space) and wyart_cates_stress
# (stress space, every phi and both control modes of the state) to the micro tables, weighted by
# their standard errors, and hands one law that follows its data to the plate model
# (results/fit/law.json; every law's parameters/errors/scores/check in results/fit/models.csv).
fit:
  geometry: periodic             # table to fit: periodic (bulk reference, no walls) | cone_plate (simulated rheometer)
  state: frictional              # the production state of periodic.states; controls are not fitted
  solid_fraction: null           # the plate's phi (one-curve fits, the check; the stress law takes every phi); null = suspension.solid_fraction
  # law handed to the plate; it must follow its data (each row at solid_fraction within 25 % or 2
  # standard errors) or the stage fails: auto (lowest criterion among the laws that do) |
  # wyart_cates_stress (joint fit over every phi and control mode) | quadratic | power_law | cross | carreau_yasuda
  model: auto
  stress_law:                    # wyart_cates_stress: eta_r = A (1 - phi/phi_J)^-2, phi_J = phi_0 (1-f) + phi_mu f - delta/(1 + sigma/sigma_r), f = exp(-(sigma_star/sigma)^beta)
    prefactor: 1.0               # A (dimensionless): a number fixes it; null fits it (needs two or more phi)
    beta: null                   # exponent of f (dimensionless): a number fixes it; null fits it (the stress points through the onset need it: beta = 1 misses the 500 Pa point by 45 %)
    repulsion: true              # fit the low-stress (repulsion) term delta, sigma_r [Pa]; false: delta = 0
    frictionless_state: null     # a state fitted jointly as the law's frictionless limit f = 0 (pins phi_0, delta, sigma_r; the study sets frictionless: it needs two or more phi); null = off
  criterion: aic                 # auto's score: aic | aicc (small-sample) | bic
  plausibility_factor: 2.0       # auto skips laws leaving [min eta / 2, 2 max eta] between the data points; null = off
  extrapolation: clamp           # outside the fitted rates: clamp (hold end values) | extrapolate (formula); warns once
  reference_data: null           # optional CSV of your rheometer data: gd [1/s], eta [Pa s] or sigma [Pa], eta_err, source
  reference_relative_error: 0.05 # relative error assumed for reference points without eta_err
# ---- Plate model: reverberation-matrix method (RMM), rmm/ package ---------------------
# An infinitely wide plate of N elastic layers (plane strain), bottom to top, with a load on
# one face; the interfaces are bonded, slipping, viscous or filled with the shear-thickening
# fluid (STF). `python -m rmm response PLATE.yaml --out t.csv` takes a file with exactly
# these keys. Checked by rmm.config.validate_plate_config (errors name the key).
rmm:
  layers:                         # bottom to top; the original study: 5 steel layers of 0.02 m
    - {thickness_m: 0.02, youngs_modulus_pa: 2.0e+11, poisson_ratio: 0.30, density_kg_m3: 7850.0, loss_factor: 0.0}
  layer_count: 5                  # repeat the single listed layer; omit to use the list as is
  interfaces:                     # one entry for all interfaces, or one per interface (N-1)
    # type bonded | slip (frictionless) | viscous (c_eq_pa_s_per_m, Pa s/m) |
    # stf: C_eq = eta(gd_eff) / film_thickness_m; law = a law JSON path or an inline law.
    # Film 1 mm: the thickness of a thin STF-filled gap between plates (C_eq ~ 2e3 Pa s/m).
    # film_density_kg_m3 (stf only): the film's inertia, C = eta q coth(q h_f) with
    # q = sqrt(-i w rho/eta) (oscillating Couette layer, docs/plate-physics.md); a number in
    # kg/m^3, `suspension` = phi rho_p + (1-phi) rho_f of the suspension section (1738 kg/m^3),
    # or null (no inertia, C = eta/h_f). A 1 mm film's penetration depth falls below h_f above ~420 Hz.
    - {type: stf, film_thickness_m: 1.0e-3, law: results/fit/law.json, film_density_kg_m3: suspension}
  load:                           # normal load pushing into the plate on `face`
    type: line                    # line (F delta(x)) or strip (F/width_m over |x| < width_m/2)
    amplitude_n_per_m: 1.0        # total force per unit length F (N/m); the study's unit load
    face: bottom                  # bottom (response read on the opposite, top face) or top (strip only)
  # 100 Hz - 20 kHz: above ~50 Hz the P/SV potentials are not degenerate for 0.1 m of steel,
  # and 20 kHz (first thickness resonances ~16 kHz) covers the study's Figure 9 range.
  frequencies_hz: {start: 100.0, stop: 20000.0, count: 40, spacing: log}
  # window |x| <= X of the dissipated power/fraction (a property of X, not of the plate: the
  # columns are named e.g. dissipated_fraction_x0p5m) and of the slip-rate statistics
  observation_half_width_m: 0.5
  numerics:
    dip_nodes: 320                # Gauss nodes on the dipped contour k = t - i delta sin(pi t/K1)
    tail_nodes: 320               # real-axis nodes on [K1, K2] (more if needed to resolve x <= X)
    delta_per_thickness: 0.2      # contour depth delta * H (capped at K1/(2 pi))
    k1_factor: 1.5                # K1 / max(w/(0.8 c_s), flexural k of the slipping stack)
    k2_factor: 20.0               # K2 * (thinnest layer): the near field has decayed by e^-20
    x_points: 201                 # x samples on [0, X] for the slip synthesis
    chunk_systems: 4096           # (w, k) systems per batched solve (memory ~ 60 MB)
    dip_node_factor: 0.65         # dip nodes >= 0.65 (K1 H)(K1/delta): grow with frequency (320 up to ~20 kHz)
    max_dip_growth: 2.0           # delta * observation_half_width_m <= 2 (dip amplifies errors like e^(delta X))
    solver: compiled              # compiled: O(N) layer recursion, numba kernel; recursion: the same in numpy; dense: batched dense LU (reference)
    memory_limit_bytes: 2.0e+9    # refuse a run estimated above 2 GB (bytes) before solving
  stf_iteration:                  # equivalent-linear iteration of the STF films
    # energy_equivalent: eta_eq = <eta(gd) gd^2> / <gd^2> over the cycle (gd_a |cos wt|) and |x| <= X,
    # the linear film dissipating the same mean power; or eta(gd_eff) with gd_eff of the rate
    # amplitude: dissipation_weighted (int gd^3 dx / int gd^2 dx) | max | rms (the former model)
    effective_rate: energy_equivalent
    relaxation: 1.0               # log C <- log C + r (log C_target - log C); r halves on oscillation
    tolerance: 1.0e-4             # converged when |C_target / C - 1| < tolerance
    max_iterations: 40            # cap; then converged = false in the tables
    initial_rate_1_per_s: 1.0e-3  # start from eta at this (low) rate; also the Newtonian film's rate
    # strain amplitude |Delta u_x|/h_f below which the film stays on its low-rate branch
    # eta(initial_rate) (a suspension needs strain to thicken); null = off
    threshold_strain: null
  blast:                          # Friedlander pulse P_s (1 - t/t*) exp(-b t/t*) on |x| < width/2
    peak_pressure_pa: 1.0e+7      # P_s: a close-in blast (10 MPa; steel stays elastic) ...
    positive_duration_s: 1.0e-3   # t*
    decay: 1.0                    # b
    width_m: 0.5                  # ... over 0.5 m: peak force 5e6 N/m, slip rates ~150-300 1/s (the fluid thickens)
    window_s: 0.02                # synthesis window T (energy series over [0, T), totals at energy_window_fraction T)
    time_samples: 128             # samples in T (Nyquist 3.2 kHz; the pulse spectrum is ~1/w there)
    shift_factor: 3.0             # complex-frequency shift eps = 3 / T
    energy_window_fraction: 0.5   # energy totals at t = 0.5 T (the end of the window carries ringing x e^(2 eps t))
  workflow:                       # used only by the Snakemake rules (ignored by the CLI)
    # load F of the *_thick cases (N/m), or auto: the slip rate is linear in F at the low-rate
    # C (~2e-4 1/s per N/m for this plate), so auto takes F = factor x gd_onset / (rate per N/m)
    # with gd_onset the rate where the fitted eta(gd) departs by 10 % from its low-rate value
    # (study quadratic: 92 1/s -> F ~ 1.3e6 N/m); thickening needs loads of order 1e4-1e6 N/m
    thickening_amplitude_n_per_m: auto
    thickening_rate_factor: 3.0   # auto: aim at 3x the onset rate
    comparison_law:               # the original study's quadratic eta = c0 + c1 gd + c2 gd^2
      model: quadratic
      parameters: {c0: 1.992, c1: -0.0015, c2: 4.0e-5}
    dispersion:                   # frequencies of results/rmm/dispersion.csv
      frequencies_hz: {start: 200.0, stop: 20000.0, count: 25, spacing: log}
    design_map:                   # results/rmm/design_map.csv (rmm.design); full grid: profiles/study/study.yaml
      materials: [steel, polyurea]          # of steel, aluminium, pmma, polyurea (rmm/design.py)
      film_thickness_m: [1.0e-6, 3.0e-5, 1.0e-3]
      frequencies_hz: [1000.0]
      load_amplitude_n_per_m: 1.0e+6        # line load of the map's STF iteration (N/m)
      c_sweep_count: 9                      # viscous-C sweep, 1e-3..1e3 x the impedance estimate
      blast_time_samples: 32                # the map's blast synthesis (coarser than blast:)
      blast_window_s: 0.01
      contour_nodes: 128                    # Gauss nodes per contour segment (map only)
      max_iterations: 12                    # equivalent-linear steps per map point (map only)
    uncertainty:                  # the law's parameter covariance propagated to *_lo/*_hi bands
      method: linearised          # linearised (delta method: one run per law parameter, adds *_sd) | sampling | none
      samples: 8                  # sampling only: laws drawn from N(parameters, covariance) (5-95 % quantiles)
      seed: 20261217
      cases: [stf_thick]          # response cases with *_lo/*_hi bands (5-95 %); the design map's STF rows too

# ---- Figures and report (results/figures/, `snakemake --report results/report.html`) --------
figures:
  state: null                    # periodic state shown in the particle and time-series figures; null = fit.state
  particles_shear_rate_1_per_s: null  # periodic run shown as particles (one of periodic.shear_rates_1_per_s); null = highest
  slab_half_width_a: 1.5         # particle figure: slab |z - z_mid| < this (units of a) drawn in the x-y shear plane
  dpi: 150                       # PNG resolution; the SVG files are vector graphics
