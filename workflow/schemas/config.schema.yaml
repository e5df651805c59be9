$schema: "https://json-schema.org/draft/2020-12/schema"
title: Configuration of the shear-thickening-fluid workflow
description: >
  Physical values in SI units. Each stage owns one section; unknown keys are errors. Every
  default of the workflow is written here once (config.yaml holds only the default run's
  differences); docs/configuration.md is generated from this file and rmm/plate.schema.yaml.
type: object
additionalProperties: false
properties:
  suspension:
    description: "the physical suspension: silica spheres in polyethylene glycol 200 (PEG 200)"
    type: object
    additionalProperties: false
    default: {}
    properties:
      particle_diameter_m:
        description: diameter of the small species in m (the study's nominal 500 nm); the length unit of the simulations is its radius a
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e-3
        default: 5.0e-7
      radius_ratio:
        description: "large/small radius ratio of the bidisperse mixture (bidisperse so that the dense packing does not crystallise under shear)"
        type: number
        minimum: 1.0
        maximum: 3.0
        default: 1.4
      volume_ratio:
        description: "total volume of the large spheres / total volume of the small spheres (1 = equal volumes)"
        type: number
        exclusiveMinimum: 0
        maximum: 10.0
        default: 1.0
      solid_fraction:
        description: "solid volume fraction phi (dimensionless; 0.57 is the original study's value); above ~0.64 a bidisperse packing jams, 0.74 is the close-packing limit"
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 0.64
        default: 0.57
      particle_density_kg_m3:
        description: density of the particles in kg/m^3 (amorphous silica ~2200)
        type: number
        exclusiveMinimum: 0
        maximum: 25000
        default: 2200.0
      fluid_viscosity_pa_s:
        description: Newtonian viscosity of the suspending fluid eta_f in Pa s (PEG 200 at 25 C ~ 0.05)
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 0.05
      fluid_density_kg_m3:
        description: density of the suspending fluid in kg/m^3 (PEG 200 ~ 1125)
        type: number
        exclusiveMinimum: 0
        maximum: 25000
        default: 1125.0
  packing:
    description: the dense bidisperse packing every shear run starts from
    type: object
    additionalProperties: false
    default: {}
    properties:
      n_particles:
        description: "number of suspension particles in the periodic cell"
        type: integer
        minimum: 20
        maximum: 10000000
        default: 500
      seed:
        description: random seed of the insertion (same seed, same data file)
        type: integer
        minimum: 1
        maximum: 900000000
        default: 20261212
      max_overlap:
        description: "the packing is accepted only if every overlap after relaxation is below this fraction of the small radius a"
        type: number
        exclusiveMinimum: 0
        maximum: 0.05
        default: 0.01
      mpi_tasks:
        description: MPI ranks of the packing job
        type: integer
        minimum: 1
        maximum: 4096
        default: 1
  # The sections below are owned by their stages (see docs/): interactions, numerics,
  # periodic, cone_plate, crosscheck, fit, rmm, figures.
  interactions:
    description: "the micro-scale force field every micro run uses (lammps_inputs/forcefield.in). Reduced units inside the simulations: length = small radius a, force = F0 (the repulsion's small-small far-field amplitude, interactions.repulsion_form), time = 6 pi eta_f a^2 / F0 (stf.units). Each term can be switched off for a control run"
    type: object
    additionalProperties: false
    default: {}
    properties:
      contact_model:
        description: "hertz_mindlin (Hertz normal + Mindlin tangential with Coulomb friction, as the original study) or linear (Hooke + Coulomb, YADE-matched)"
        enum: [hertz_mindlin, linear]
        default: hertz_mindlin
      friction_coefficient:
        description: "Coulomb sliding friction coefficient mu between touching surfaces (dimensionless; 0 = frictionless; 1 gives discontinuous shear thickening, docs/periodic-cell.md)"
        type: number
        minimum: 0
        maximum: 10
        default: 0.5
      youngs_modulus_pa:
        description: "Young's modulus E of the particles in Pa (silica); reported as E a^2/F0 only: the runs scale the stiffness (numerics.target_max_overlap)"
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+13
        default: 7.0e+10
      poisson_ratio:
        description: "Poisson ratio of the particles (silica); sets the Mindlin tangential stiffness (hertz/material)"
        type: number
        minimum: 0
        exclusiveMaximum: 0.5
        default: 0.17
      restitution_coefficient:
        description: "restitution coefficient of the contact damping (tsuji form) of dry collisions, dimensionless; lubrication dominates the dissipation anyway"
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.5
      tangential_damping_ratio:
        description: tangential / normal contact damping ratio x_gamma_t
        type: number
        minimum: 0
        maximum: 10
        default: 1.0
      linear_tangential_stiffness_ratio:
        description: linear contact model only, k_t / k_n
        type: number
        exclusiveMinimum: 0
        maximum: 10
        default: 0.5
      repulsion:
        description: "short-range electrostatic repulsion on/off (its form: repulsion_form); it sets the onset stress of the thickening"
        type: boolean
        default: true
      repulsion_form:
        description: "double_layer: pair double_layer/stf of the plugin, Hogg-Healy-Fuerstenau at equal constant potential, F = A kappa a* / (1 + exp(kappa h)), A = 4 pi eps_r eps_0 psi0^2, a* = a_i a_j / (a_i + a_j) (Derjaguin-scaled; physical keys debye_length_m, surface_potential_v, solvent_relative_permittivity; force unit F0 = A kappa a / 2, the small-small far-field amplitude). yukawa_colloid: LAMMPS yukawa/colloid, F0 exp(-h/lambda) for every pair whatever the radii (keys repulsion_force_n, repulsion_length_a; the form YADE's cross-check shares, kept for comparison). docs/repulsion.md"
        enum: [double_layer, yukawa_colloid]
        default: double_layer
      debye_length_m:
        description: "double_layer: Debye length lambda_D = 1/kappa of the solvent in m (5 nm: ~1 mM of monovalent ions at eps_r 20; no measurement in PEG 200, range 2-30 nm: docs/repulsion.md)"
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e-6
        default: 5.0e-9
      surface_potential_v:
        description: "double_layer: surface (~zeta) potential psi0 of the particles in V, its magnitude (50 mV: inside the 13-80 mV measured for silica in glycols and PEG, docs/repulsion.md). Refused when so large that no contact can form: its largest force at contact, the large-large pair's A kappa a_L / 4, above the force 4 pi a_L^2 sigma_max that the largest stress sigma_max the config imposes or estimates anywhere (any state, rate or stress, the cone plate) exerts on the large sphere's surface"
        type: number
        exclusiveMinimum: 0
        maximum: 0.3
        default: 0.05
      solvent_relative_permittivity:
        description: "double_layer: static relative permittivity eps_r of the solvent, dimensionless (PEG 200 ~ 20, between tri- and tetraethylene glycol: docs/repulsion.md)"
        type: number
        minimum: 1
        maximum: 200
        default: 20.0
      repulsion_force_n:
        description: "yukawa_colloid only: repulsion amplitude F0 in N, the force unit of that form (150 pN: F0/a^2 = 2400 Pa; psi0 = 52 mV of the double layer at eps_r 20 and lambda_D 5 nm gives it)"
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e-3
        default: 1.5e-10
      repulsion_length_a:
        description: "yukawa_colloid only: repulsion decay length lambda as a fraction of the small radius a (0.02: 5 nm for a = 250 nm)"
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        default: 0.02
      repulsion_cutoff_lengths:
        description: "repulsion cut-off gap in units of its decay length (lambda_D or lambda; 10: the force jumps by ~exp(-10) F0 at the cut)"
        type: number
        minimum: 1
        maximum: 50
        default: 10.0
      lubrication:
        description: "pair lubricate/stf (the plugin), 6 pi eta R*^2 v_n / max(h, h_min), on/off"
        type: boolean
        default: true
      tangential_lubrication:
        description: "add the log(1/h) tangential (shear and rotation) lubrication terms (they raise the low-rate viscosity)"
        type: boolean
        default: true
      lubrication_form:
        description: "standard (the correct R*: 6 pi eta R*^2 / h) or study (the original study's 6 pi eta R^2 / H, zero below H = 0.01 r)"
        enum: [standard, study]
        default: standard
      lubrication_min_gap_a:
        description: "lubrication regularisation gap h_min (the roughness that cuts the 1/h divergence) as a fraction of the pair mean radius a_m = (a_i + a_j)/2, as lubricate/stf applies it"
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 0.01
      lubrication_max_gap_a:
        description: "lubrication range (cut-off gap) h_max as a fraction of the pair mean radius a_m; must exceed h_min"
        type: number
        exclusiveMinimum: 0
        maximum: 2.0
        default: 0.25
      drag:
        description: "one-body Stokes drag and rotlet relative to the imposed flow and its spin (fix drag/stf; stands in for the CFD coupling) on/off"
        type: boolean
        default: true
  numerics:
    description: numerical scaling of the micro runs (inertia, stiffness, time step); results must not depend on it
    type: object
    additionalProperties: false
    default: {}
    properties:
      stokes_number:
        description: "simulated Stokes number St = rho_p gd a^2 / eta_f (dimensionless; physical ~1e-9 gd); sets the reduced mass per rate"
        type: number
        exclusiveMinimum: 0
        maximum: 1.0
        default: 0.02
      target_max_overlap:
        description: "the contact stiffness is chosen so that the reference force gives this overlap (fraction of a)"
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 0.01
      max_overlap_bound:
        description: "a run whose largest overlap exceeds this fraction of a fails"
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        default: 0.05
      contact_force_floor:
        description: reference contact force at low rates, in units of F0
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+6
        default: 1.0
      contact_force_per_rate:
        description: "reference contact force per reduced rate gd*: F_ref = max(contact_force_floor, this x gd*) in F0 units (the force grows with the stress on the thickened branch)"
        type: number
        minimum: 0
        maximum: 1.0e+8
        default: 3000.0
      timestep_fraction_contact:
        description: "time step dt <= this x the contact time pi sqrt(m_eff/k)"
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        default: 0.07
      timestep_fraction_lubrication:
        description: "time step dt <= this x the lubrication time m h_min a_m / (6 pi eta R*^2) of the fastest pair (m the lighter sphere's mass)"
        type: number
        exclusiveMinimum: 0
        maximum: 2.0
        default: 0.2
      timestep_fraction_drag:
        description: "time step dt <= this x the drag time m / (6 pi eta a)"
        type: number
        exclusiveMinimum: 0
        maximum: 2.0
        default: 0.1
      neighbor_skin_a:
        description: neighbour-list skin as a fraction of a
        type: number
        exclusiveMinimum: 0
        maximum: 3.0
        default: 0.3
  periodic:
    description: "periodic Lees-Edwards shear cell, the bulk reference: one LAMMPS job per state, solid fraction, seed and shear rate (rate control) or shear stress (stress control)"
    type: object
    additionalProperties: false
    default: {}
    properties:
      shear_rates_1_per_s:
        description: "physical shear rates in 1/s of the rate-controlled runs, one LAMMPS job per rate and state ([] = none); a state may set its own"
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
        default: [3.0, 10.0, 30.0, 100.0, 300.0, 1000.0]
      shear_stresses_pa:
        description: "imposed total shear stresses in Pa of the stress-controlled runs, one LAMMPS job per stress and state ([] = none); a state may set its own"
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
        default: []
      stress_control:
        description: "feedback loop of the stress-controlled runs (lammps_inputs/stress_control.in, docs/periodic-cell.md)"
        type: object
        additionalProperties: false
        default: {}
        properties:
          relaxation_strain:
            description: "strain over which a stress deviation relaxes: d ln gd / d strain = -(sigma - tau) / (tau x this)"
            type: number
            minimum: 0.005
            maximum: 10
            default: 0.1
          interval_steps:
            description: time steps between controller updates
            type: integer
            minimum: 1
            maximum: 10000
            default: 10
          tolerance:
            description: "a run fails (or, with off_stress: flag, its row is flagged stress_held = false and not stationary) if its steady-window mean stress is off the imposed one by more than this fraction"
            type: number
            exclusiveMinimum: 0
            maximum: 1
            default: 0.05
          initial_rate_from:
            description: "rows the initial rate of a stress run is interpolated in (log-log; it sets the run's mass, stiffness and time step): rate_runs = the state's rate-controlled runs of that phi and seed; lower_stress = those and the state's run at the next lower imposed stress (a stress ramp: the runs of one phi and seed then run one after the other; for dense sweeps where a rate-controlled run at a high rate would not hold)"
            enum: [rate_runs, lower_stress]
            default: rate_runs
          off_stress:
            description: "what a run whose steady-window mean stress is off the imposed one by more than tolerance does: fail (no row), or flag (its row is kept with the measured stress, stress_held = false and stationary = false: near a discontinuous transition such runs are the transition, and the sweep of profiles/onset keeps them)"
            enum: [fail, flag]
            default: fail
          relative_viscosity_guess:
            description: "initial rate sigma / (eta_f x this) when the state has no rate-controlled runs at that phi and seed (else the initial rate is interpolated from them)"
            type: number
            minimum: 1
            maximum: 1.0e+7
            default: 50.0
          max_step_factor:
            description: a run fails if it needs more than this many times the steps of its initial rate to reach its strain
            type: number
            minimum: 1
            maximum: 100
            default: 4.0
      states:
        description: "named variants of the force field, each run at every rate and stress of its lists: an entry maps interactions/numerics keys to override values (null or {} = the sections as they are) and may set its own shear_rates_1_per_s / shear_stresses_pa"
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_-]*$"}
        additionalProperties:
          description: "one state: its overrides of interactions and numerics keys (same ranges as there) and its own run lists"
          type: [object, "null"]
          additionalProperties: false
          properties:
            shear_rates_1_per_s:
              description: "this state's shear rates in 1/s (absent = periodic.shear_rates_1_per_s)"
              type: array
              items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
            shear_stresses_pa:
              description: "this state's imposed stresses in Pa (absent = periodic.shear_stresses_pa)"
              type: array
              items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
            n_particles: {description: "this state's number of particles in the cell (absent = packing.n_particles); another number gets packings of its own (results/micro/periodic/packings/n{N}/)", type: integer, minimum: 20, maximum: 10000000}
            strain: {description: "this state's total strain of each run (absent = periodic.strain)", type: number, exclusiveMinimum: 0, maximum: 1000}
            mpi_tasks: {description: "MPI ranks of each run of this state (absent = periodic.mpi_tasks)", type: integer, minimum: 1, maximum: 4096}
            contact_model: {description: "this state's interactions.contact_model", enum: [hertz_mindlin, linear]}
            friction_coefficient: {description: "this state's interactions.friction_coefficient", type: number, minimum: 0, maximum: 10}
            youngs_modulus_pa: {description: "this state's interactions.youngs_modulus_pa", type: number, exclusiveMinimum: 0}
            poisson_ratio: {description: "this state's interactions.poisson_ratio", type: number, minimum: 0, exclusiveMaximum: 0.5}
            restitution_coefficient: {description: "this state's interactions.restitution_coefficient", type: number, exclusiveMinimum: 0, maximum: 1}
            tangential_damping_ratio: {description: "this state's interactions.tangential_damping_ratio", type: number, minimum: 0, maximum: 10}
            linear_tangential_stiffness_ratio: {description: "this state's interactions.linear_tangential_stiffness_ratio", type: number, exclusiveMinimum: 0, maximum: 10}
            repulsion: {description: "this state's interactions.repulsion", type: boolean}
            repulsion_force_n: {description: "this state's interactions.repulsion_force_n", type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
            repulsion_length_a: {description: "this state's interactions.repulsion_length_a", type: number, exclusiveMinimum: 0, maximum: 0.5}
            repulsion_form: {description: "this state's interactions.repulsion_form", enum: [double_layer, yukawa_colloid]}
            debye_length_m: {description: "this state's interactions.debye_length_m", type: number, exclusiveMinimum: 0, maximum: 1.0e-6}
            surface_potential_v: {description: "this state's interactions.surface_potential_v", type: number, exclusiveMinimum: 0, maximum: 0.3}
            solvent_relative_permittivity: {description: "this state's interactions.solvent_relative_permittivity", type: number, minimum: 1, maximum: 200}
            repulsion_cutoff_lengths: {description: "this state's interactions.repulsion_cutoff_lengths", type: number, minimum: 1, maximum: 50}
            lubrication: {description: "this state's interactions.lubrication", type: boolean}
            tangential_lubrication: {description: "this state's interactions.tangential_lubrication", type: boolean}
            lubrication_form: {description: "this state's interactions.lubrication_form", enum: [standard, study]}
            lubrication_min_gap_a: {description: "this state's interactions.lubrication_min_gap_a", type: number, exclusiveMinimum: 0, maximum: 0.1}
            lubrication_max_gap_a: {description: "this state's interactions.lubrication_max_gap_a", type: number, exclusiveMinimum: 0, maximum: 2.0}
            drag: {description: "this state's interactions.drag", type: boolean}
            stokes_number: {description: "this state's numerics.stokes_number", type: number, exclusiveMinimum: 0, maximum: 1.0}
            target_max_overlap: {description: "this state's numerics.target_max_overlap", type: number, exclusiveMinimum: 0, maximum: 0.1}
            max_overlap_bound: {description: "this state's numerics.max_overlap_bound", type: number, exclusiveMinimum: 0, maximum: 0.5}
            contact_force_floor: {description: "this state's numerics.contact_force_floor", type: number, exclusiveMinimum: 0}
            contact_force_per_rate: {description: "this state's numerics.contact_force_per_rate", type: number, minimum: 0}
            timestep_fraction_contact: {description: "this state's numerics.timestep_fraction_contact", type: number, exclusiveMinimum: 0, maximum: 0.5}
            timestep_fraction_lubrication: {description: "this state's numerics.timestep_fraction_lubrication", type: number, exclusiveMinimum: 0, maximum: 2.0}
            timestep_fraction_drag: {description: "this state's numerics.timestep_fraction_drag", type: number, exclusiveMinimum: 0, maximum: 2.0}
            neighbor_skin_a: {description: "this state's numerics.neighbor_skin_a", type: number, exclusiveMinimum: 0, maximum: 3.0}
        default: {frictional: {}, frictionless: {friction_coefficient: 0.0}}
      solid_fractions:
        description: solid fractions phi to run ([] = suspension.solid_fraction); other values get their own packing
        type: array
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.64}
        default: []
      seeds:
        description: packing seeds ([] = packing.seed)
        type: array
        items: {type: integer, minimum: 1, maximum: 900000000}
        default: []
      strain:
        description: total strain of each run (dimensionless)
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 2.5
      transient_strain:
        description: strain always discarded as start-up before the stationarity test
        type: number
        minimum: 0
        maximum: 1000
        default: 1.0
      min_steady_strain:
        description: a run fails if less steady-state strain than this remains after the transient
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 1.2
      samples_per_strain:
        description: rows of the time series per strain unit (each the average over its interval)
        type: integer
        minimum: 10
        maximum: 100000
        default: 100
      dump_interval_strain:
        description: "strain between particle dumps for OVITO (0 = first and last frame only)"
        type: number
        minimum: 0
        maximum: 1000
        default: 0.0
      mpi_tasks:
        description: MPI ranks of each periodic run
        type: integer
        minimum: 1
        maximum: 4096
        default: 1
  oscillatory:
    description: "oscillatory shear of the periodic cell (opt-in stage, docs/oscillatory.md): imposed strain gamma0 sin(2 pi f t) by Lees-Edwards, one LAMMPS job per state, solid fraction, seed, frequency and strain amplitude (the periodic section's states, solid fractions and seeds); the first-harmonic storage and loss moduli, eta' = G''/omega and I3/I1 in results/micro/periodic/oscillatory.csv"
    type: object
    additionalProperties: false
    default: {}
    properties:
      enabled:
        description: "run the oscillatory stage (rules periodic_oscillatory and oscillatory_table) in the default target"
        type: boolean
        default: false
      states:
        description: "periodic.states run in oscillation (each must name one of periodic.states)"
        type: array
        items: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_-]*$"}
        minItems: 1
        default: [frictional]
      frequencies_hz:
        description: "oscillation frequencies f in Hz (omega = 2 pi f); one job per frequency and amplitude"
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
        minItems: 1
        default: [1000.0]
      strain_amplitudes:
        description: "strain amplitudes gamma0 (dimensionless) of gamma(t) = gamma0 sin(omega t)"
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 100}
        minItems: 1
        default: [0.01, 1.0]
      cycles:
        description: "cycles of each run, the transient ones included; must exceed transient_cycles"
        type: integer
        minimum: 2
        maximum: 100000
        default: 12
      transient_cycles:
        description: "cycles discarded as start-up before the Fourier analysis (the analysed cycles, cycles - transient_cycles, give the means and their errors over cycles)"
        type: integer
        minimum: 0
        maximum: 100000
        default: 2
      samples_per_cycle:
        description: "instantaneous stress samples per cycle (the Fourier projection's points; the period is a whole number of steps and of samples)"
        type: integer
        minimum: 8
        maximum: 100000
        default: 64
      contact_frames_per_cycle:
        description: "pair frames per cycle for the contact number and frictional fraction (at most samples_per_cycle)"
        type: integer
        minimum: 1
        maximum: 100000
        default: 8
      n_particles:
        description: "spheres in the oscillated cell (null = the state's, i.e. its periodic.states n_particles or packing.n_particles); another number gets packings of its own (results/micro/periodic/packings/n{N}/)"
        type: [integer, "null"]
        minimum: 20
        maximum: 10000000
        default: null
  convergence:
    description: "the convergence matrix of the periodic cell (profiles/convergence, docs/convergence.md): which periodic.states vary which numerical factor, one factor at a time around the production state; results/micro/periodic/convergence.csv (one row per run of these states) and extrapolated.csv (per solid fraction and rate or stress: the St -> 0, rigid, large-N and long-strain limits and the production point's systematic error per factor)"
    type: object
    additionalProperties: false
    default: {}
    properties:
      production_state:
        description: "the periodic state run at the production settings (its seed mean is the production value the systematic errors are measured from)"
        type: string
        pattern: "^[A-Za-z][A-Za-z0-9_-]*$"
        default: frictional
      factors:
        description: "factor -> the periodic.states of its series, the first at the production setting of that factor ({} = no convergence matrix); each series needs >= 2 states whose factor differs: stokes (numerics.stokes_number), stiffness (numerics.contact_force_per_rate, contact_force_floor, target_max_overlap), size (n_particles), strain (strain)"
        type: object
        additionalProperties: false
        default: {}
        properties:
          stokes: {description: "states of the Stokes-number series (eta_r linear in St, extrapolated to St = 0)", type: array, items: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_-]*$"}}
          stiffness: {description: "states of the contact-stiffness series (eta_r linear in 1/k, extrapolated to the rigid limit 1/k = 0)", type: array, items: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_-]*$"}}
          size: {description: "states of the system-size series (eta_r linear in 1/N, extrapolated to N = infinity)", type: array, items: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_-]*$"}}
          strain: {description: "states of the steady-strain series (eta_r linear in 1/(steady strain), extrapolated to an infinite window)", type: array, items: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_-]*$"}}
      misfit_level:
        description: "a series whose lack-of-fit test (the linear form against its points, F test against the seeds' scatter) has a p-value below this is flagged form = misfit"
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.05
  cone_plate:
    description: "the scaled cone-plate cell, the simulated rheometer (stf.geometry.cone_plate, docs/micro-cone-plate.md): a cone above a plate, both single layers of glued spheres (rough rigid walls that see the same contact, repulsion and lubrication forces), the apex truncated flat, and a smooth rim wall (radial force only, no torque, like a rheometer's free surface) keeping the suspension in. Rate control (the cone turns at Omega = gd I(alpha), I = integral of csc^3, the exact Newtonian relation) or stress control (a free cone under a torque). The pair torque averaged over the gap gives tau = 3T/(2 pi R^3 f) (f: truncation factor at the cell's angle), eta = tau / gd and the torque the user's rheometer would read; the velocity profile gives the core rate and the slip. Lengths in units of the small radius a"
    type: object
    additionalProperties: false
    default: {}
    properties:
      shear_rates_1_per_s:
        description: physical nominal shear rates gd = Omega / I(alpha) in 1/s (I = integral of csc^3 over the gap, the exact Newtonian cone-plate rate); one rate-controlled LAMMPS job each; the consistency table uses those the periodic table also holds
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
        default: [10.0, 30.0, 100.0, 300.0]
      shear_stresses_pa:
        description: imposed shear stresses in Pa of the stress-controlled runs (the cone a rigid body free to turn about its axis under the torque of this stress by the cell's torque-stress relation); one job each, run after the rate-controlled ones (they set each run's numerics); [] = none
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
        default: []
      state:
        description: name of the periodic.states entry whose interactions/numerics the cone-plate uses (same force field as its periodic reference)
        type: string
        pattern: "^[A-Za-z][A-Za-z0-9_-]*$"
        default: frictional
      solid_fraction:
        description: target solid fraction phi of the fill (where it is met, see solid_fraction_reference; the gap fraction is suspension volume over the volume between the wall surfaces); null = suspension.solid_fraction
        type: [number, "null"]
        exclusiveMinimum: 0
        exclusiveMaximum: 0.64
        default: null
      solid_fraction_reference:
        description: "where solid_fraction is met; core = in the core of the gap, one large-sphere diameter from the wall-sphere centre surfaces (comparable with the bulk packing: the depleted first layer at each wall is left out); gap = averaged over the whole gap"
        enum: [core, gap]
        default: core
      fill_iterations:
        description: "most fills tried to bring the core fraction to the target (secant steps on the gap fraction)"
        type: integer
        minimum: 1
        maximum: 20
        default: 5
      fill_tolerance:
        description: accepted |phi_core - target| of the fill
        type: number
        exclusiveMinimum: 0
        maximum: 0.05
        default: 0.004
      cone_radius_a:
        description: "radius R of the simulated cone (and of the smooth rim wall) in units of a; cost ~ R^3"
        type: number
        minimum: 5
        maximum: 2000
        default: 15.0
      cone_angle_rad:
        description: "angle alpha of the simulated cone in rad (the user's rheometer has 0.1; a small cone needs a large angle to hold a gap of several diameters)"
        type: number
        exclusiveMinimum: 0
        maximum: 1.0
        default: 0.7
      truncation_gap_a:
        description: "gap h_t between the sphere-centre surfaces of plate and flat truncated apex, in a (10 a = 5 small diameters; in a smaller gap chains of spheres bridged the flat centre and jammed, docs/cone-plate-cell.md); the truncation radius h_t / tan(alpha) must stay below R"
        type: number
        exclusiveMinimum: 2
        maximum: 200
        default: 10.0
      wall_particle_radius_a:
        description: radius of the glued wall spheres in a (the wall roughness)
        type: number
        minimum: 0.5
        maximum: 3.0
        default: 1.0
      wall_particle_spacing_a:
        description: "centre distance of neighbouring wall spheres in a (<= 2 radii, touching, keeps suspension spheres out of the wall)"
        type: number
        minimum: 0.5
        maximum: 6.6
        default: 2.0
      seed:
        description: seed of the wall-ring phases and of the suspension insertion (same seed, same cell)
        type: integer
        minimum: 1
        maximum: 900000000
        default: 20261212
      insertion_scale:
        description: suspension spheres are inserted at this fraction of their radii, then grown to full size
        type: number
        minimum: 0.3
        maximum: 0.95
        default: 0.7
      growth_stages:
        description: "number of growth stages of the fill (each an energy minimisation)"
        type: integer
        minimum: 1
        maximum: 200
        default: 10
      strain:
        description: "total nominal strain gd t of each run (dimensionless); the cost grows as R^3 x strain (measured: docs/micro-cone-plate.md)"
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 1.5
      strains:
        description: total nominal strain of the run at each of shear_rates_1_per_s (same length); [] = strain for every rate (the stress-controlled runs always use strain)
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1000}
        default: []
      transient_strain:
        description: strain always discarded as start-up transient before the stationarity test
        type: number
        minimum: 0
        maximum: 1000
        default: 0.7
      min_steady_strain:
        description: a run fails if less steady strain than this remains after the transient
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 0.6
      samples_per_strain:
        description: time-series rows per strain unit (each an average over its interval)
        type: integer
        minimum: 10
        maximum: 100000
        default: 100
      dump_interval_strain:
        description: particle dumps (OVITO) every this much strain; 0 = first and last frame only
        type: number
        minimum: 0
        maximum: 1000
        default: 0.0
      truncation_flow_index:
        description: local power-law index n of tau(gd) assumed over the truncated centre's rates in the torque-stress relation (1 = Newtonian)
        type: number
        minimum: 0
        maximum: 3
        default: 1.0
      profile_interval_strain:
        description: nominal strain between velocity-profile frames (suspension and cone); the frames in the steady window give the w / Omega profile across the gap, the core shear rate and the wall slip
        type: number
        exclusiveMinimum: 0
        maximum: 10
        default: 0.02
      profile_bins:
        description: bins of the gap fraction xi (0 at the plate, 1 at the cone; the exact Newtonian w / Omega) in each run's profile.csv
        type: integer
        minimum: 2
        maximum: 100
        default: 10
      profile_core_range:
        description: "[lo, hi] range of the gap fraction xi (0 <= lo < hi <= 1) over which the straight line w / Omega = a + k xi is fitted: k gd is the core shear rate, a and 1 - a - k the plate and cone slip"
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, minimum: 0, maximum: 1}
        default: [0.25, 0.75]
      stress_tolerance:
        description: a stress-controlled run fails if its steady-window mean stress is off the imposed stress by more than this fraction
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.1
      numerics:
        description: overrides of the numerics section (same keys) for the cone-plate runs, on top of those of the state
        type: object
        additionalProperties: false
        default: {}
        properties:
          stokes_number: {type: number, exclusiveMinimum: 0, maximum: 1, description: see numerics.stokes_number}
          target_max_overlap: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: see numerics.target_max_overlap}
          contact_force_floor: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, description: see numerics.contact_force_floor}
          contact_force_per_rate: {type: number, minimum: 0, maximum: 1.0e+8, description: see numerics.contact_force_per_rate}
          timestep_fraction_contact: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: see numerics.timestep_fraction_contact}
      rim_stiffness_factor:
        description: stiffness of the compliant smooth rim wall (acting once a sphere's surface crosses R) relative to the contact stiffness; it lets the sample dilate at the rim as a meniscus does; a stiff backstop (the contact stiffness) acts one radius further out
        type: number
        exclusiveMinimum: 0
        maximum: 100
        default: 0.02
      mpi_tasks:
        description: MPI ranks per cone-plate run
        type: integer
        minimum: 1
        maximum: 4096
        default: 1
      rheometer_cone_radius_m:
        description: cone radius R_c of the user's rheometer in m (the study's 25 mm cone); only converts the stress to the torque it would read, T = (2/3) pi R_c^3 tau
        type: number
        exclusiveMinimum: 0
        maximum: 1.0
        default: 0.0125
      rheometer_cone_angle_rad:
        description: cone angle of the user's rheometer in rad (the study's 0.1); gives its Omega = gd tan(alpha)
        type: number
        exclusiveMinimum: 0
        maximum: 1.0
        default: 0.1
  couette:
    description: "the planar Couette cell (opt-in; stf.geometry.couette, docs/couette-cell.md): x (flow) and z (vorticity) periodic, walls normal to y, both rough amorphous walls cut from a frozen periodic packing of the suspension (the same spheres and phi; the spheres whose centres lie in the bottom and top slabs of thickness t_w), the bottom at rest and the top moving at U = gd H (rate control; H between the mean inner surfaces of the walls). One cell per (gap, seed), one LAMMPS job per (gap, seed, rate); the wall shear stress gives the apparent viscosity, the velocity profile the core rate and the slip length, the solid-fraction profile the depletion layer (results/micro/couette/gap_series.csv). Lengths in diameters 2a of the small species unless named _a"
    type: object
    additionalProperties: false
    default: {}
    properties:
      enabled:
        description: "add the gap series (results/micro/couette/gap_series.csv and the profile figure) to the default target"
        type: boolean
        default: false
      state:
        description: name of the periodic.states entry whose interactions/numerics the Couette runs use (the same force field as its periodic bulk reference)
        type: string
        pattern: "^[A-Za-z][A-Za-z0-9_-]*$"
        default: frictional
      solid_fraction:
        description: solid fraction phi of the packing the cell is cut from (walls and sample); null = suspension.solid_fraction
        type: [number, "null"]
        exclusiveMinimum: 0
        exclusiveMaximum: 0.64
        default: null
      seeds:
        description: "packing seeds (the periodic stage's packings of packing.n_particles spheres); [] = [packing.seed]"
        type: array
        items: {type: integer, minimum: 1, maximum: 900000000}
        default: []
      gaps_diameters:
        description: "gaps H between the walls' mean inner surfaces, in small-sphere diameters 2a (the cut misses each by a fraction of a radius; the run's summary holds the measured H); at least two, each >= 3"
        type: array
        minItems: 2
        items: {type: number, minimum: 3, maximum: 1000}
        default: [5.0, 10.0]
      wall_thickness_diameters:
        description: "thickness t_w of the centre slab each wall is cut from, in diameters 2a; at least 2 and at least the interaction range (contact plus the larger of the lubrication and repulsion cut-offs of the largest pair)"
        type: number
        minimum: 2
        maximum: 20
        default: 2.5
      lateral_replicas:
        description: "periodic images of the packing side by side in x and in z (cell width = this x the packing's box edge; spheres x this^2)"
        type: integer
        minimum: 1
        maximum: 8
        default: 1
      shear_rates_1_per_s:
        description: nominal shear rates gd = U / H in 1/s, one rate-controlled LAMMPS job per gap, seed and rate
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
        default: [10.0, 1000.0]
      strain:
        description: total nominal strain gd t of each run
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 3.0
      transient_strain:
        description: strain always discarded as start-up transient before the stationarity test
        type: number
        minimum: 0
        maximum: 1000
        default: 1.0
      min_steady_strain:
        description: a run fails if less steady strain than this remains after the transient
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 1.0
      samples_per_strain:
        description: time-series rows per strain unit (each an average over its interval)
        type: integer
        minimum: 10
        maximum: 100000
        default: 100
      dump_interval_strain:
        description: particle dumps (OVITO; column role 0 suspension, 1 bottom, 2 top wall) every this much strain; 0 = first and last frame only
        type: number
        minimum: 0
        maximum: 1000
        default: 0.0
      profile_interval_strain:
        description: nominal strain between the suspension frames whose steady-window average gives the profiles across the gap
        type: number
        exclusiveMinimum: 0
        maximum: 10
        default: 0.02
      profile_bin_a:
        description: "target bin width across the gap in a (the bins tile the gap exactly: H / round(H / this))"
        type: number
        minimum: 0.05
        maximum: 5
        default: 0.5
      core_fraction:
        description: "central fraction of the gap over which the straight line v_x(y) = v0 + gd_core y is fitted (0.5 = the central half)"
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.5
      depletion_fraction:
        description: "the depletion layer at a wall is the distance from its inner surface over which the solid fraction (suspension and wall spheres) stays below this fraction of the core's"
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.9
      mpi_tasks:
        description: MPI ranks of each Couette job
        type: integer
        minimum: 1
        maximum: 4096
        default: 1
  crosscheck:
    description: "YADE cross-check of the LAMMPS periodic cell (docs/yade-crosscheck.md, docs/crosscheck.md): YADE (Debian's 2023.02a) and LAMMPS with YADE's laws (\"matched\": linear springs + Coulomb, roughness contact, no damping, no drag) shear the same small relaxed packing; the production LAMMPS states run on it too. Output: results/crosscheck/crosscheck.csv and the parity figure"
    type: object
    additionalProperties: false
    default: {}
    properties:
      enabled:
        description: run the cross-check in the default target (false drops it from FINAL_TARGETS)
        type: boolean
        default: true
      n_particles:
        description: "particles of the cross-check packing (made with the packing stage's generator and the seed below); small on purpose: YADE is far slower than LAMMPS (docs/performance.md)"
        type: integer
        minimum: 20
        maximum: 1000000
        default: 100
      seed:
        description: insertion seed of the cross-check packing
        type: integer
        minimum: 1
        maximum: 900000000
        default: 20261212
      relax_gap_a:
        description: smallest surface gap (fraction of a) of the relaxed packing both engines start from (YADE's implicit lubrication cannot start from contact)
        type: number
        exclusiveMinimum: 0
        maximum: 0.2
        default: 0.02
      shear_rates_1_per_s:
        description: "physical shear rates in 1/s of the cross-check runs (states without their own list)"
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
        default: [100.0, 1000.0]
      states:
        description: "matched states (name -> overrides: friction_coefficient, solid_fraction and n_particles (an own packing), roughness_a, shear_rates_1_per_s, stokes_number, contact_force_per_rate, max_overlap_bound); both engines run them with YADE's laws and normal lubrication only (docs/crosscheck.md)"
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_-]*$"}
        additionalProperties:
          description: "one matched state: its overrides of the stage's settings"
          type: [object, "null"]
          additionalProperties: false
          properties:
            friction_coefficient:
              description: Coulomb friction mu (absent = interactions.friction_coefficient)
              type: number
              minimum: 0
              maximum: 10
            solid_fraction:
              description: solid fraction of the state's own packing (same n_particles, seed, relax_gap_a; absent = suspension.solid_fraction)
              type: number
              exclusiveMinimum: 0
              maximum: 0.64
            n_particles:
              description: particle count of the state's own packing (same seed, relax_gap_a; absent = crosscheck.n_particles)
              type: integer
              minimum: 10
              maximum: 2000
            roughness_a:
              description: this state's YADE roughness eps (absent = crosscheck.roughness_a)
              type: number
              exclusiveMinimum: 0
              maximum: 0.1
            shear_rates_1_per_s:
              description: this state's shear rates in 1/s (absent = crosscheck.shear_rates_1_per_s)
              type: array
              minItems: 1
              items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
            stokes_number:
              description: this state's Stokes number (absent = crosscheck.stokes_number)
              type: number
              exclusiveMinimum: 0
              maximum: 1
            contact_force_per_rate:
              description: this state's reference contact force per reduced rate in F0 (absent = crosscheck.contact_force_per_rate)
              type: number
              minimum: 0
            max_overlap_bound:
              description: this state's overlap bound, fraction of a (absent = crosscheck.max_overlap_bound); keep below 1.5 roughness_a
              type: number
              exclusiveMinimum: 0
              maximum: 0.2
        default:
          matched_frictionless: {friction_coefficient: 0.0}
          matched_frictional: {}
      production_states:
        description: matched state -> periodic.states entry run by LAMMPS with the production force field on the same packing and rates (the production-vs-matched difference)
        type: object
        additionalProperties: {description: "the periodic.states entry compared with this matched state", type: string}
        default: {matched_frictionless: frictionless, matched_frictional: frictional}
      roughness_a:
        description: "YADE roughness eps (fraction of the mean radius); LAMMPS matched h_min = eps s with s = 2/(2+eps) (docs/crosscheck.md)"
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 0.01
      lubrication_max_gap_a:
        description: lubrication range h_max (fraction of the mean radius) in both engines; also the repulsion cut-off
        type: number
        exclusiveMinimum: 0
        maximum: 1.0
        default: 0.25
      restitution_coefficient:
        description: "LAMMPS contact damping of the matched states (1 = none: YADE's roughness contact has none)"
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 1.0
      linear_tangential_stiffness_ratio:
        description: k_t / k_n of the linear contacts (YADE poisson = k_t / (2 k_n))
        type: number
        exclusiveMinimum: 0
        maximum: 5
        default: 0.5
      stokes_number:
        description: "simulated Stokes number of the cross-check runs, the same in both engines (inertia is matched, not removed; larger than production: YADE's cost ~ St^-1/2)"
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.1
      target_max_overlap:
        description: stiffness chosen so the reference force gives this overlap (fraction of a); keep below roughness_a
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 0.005
      max_overlap_bound:
        description: "a run fails above this overlap (fraction of a); YADE's fluid film would vanish at 2 roughness_a"
        type: number
        exclusiveMinimum: 0
        maximum: 0.2
        default: 0.015
      contact_force_floor:
        description: reference contact force at low rates (F0 units) for the stiffness
        type: number
        exclusiveMinimum: 0
        default: 10.0
      contact_force_per_rate:
        description: reference contact force per reduced rate (F0 units) for the stiffness
        type: number
        minimum: 0
        default: 300.0
      strain:
        description: "total strain of each matched cross-check run (LAMMPS and YADE); long enough for honest block errors of both engines (docs/crosscheck.md)"
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 5.0
      production_strain:
        description: total strain of the production LAMMPS runs on the cross-check packing (compared with the matched ones)
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 2.5
      transient_strain:
        description: strain always discarded before the stationarity test (same analysis as LAMMPS)
        type: number
        minimum: 0
        maximum: 1000
        default: 0.75
      min_steady_strain:
        description: a run fails if less steady strain than this remains
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 1.0
      samples_per_strain:
        description: stress samples per strain unit (both engines)
        type: integer
        minimum: 10
        maximum: 100000
        default: 50
      yade_dt_factor:
        description: YADE time step = this x sqrt(m_min / (2 k_max)) from its own stiffest spring and lightest pair
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.2
      yade_series_stiffness_factor:
        description: "YADE's elastic spring in series with the film + asperity spring is this x the LAMMPS contact stiffness k_n (docs/yade-crosscheck.md); larger = closer to LAMMPS's contact damping, smaller YADE time step"
        type: number
        minimum: 1.5
        maximum: 1000
        default: 2.0
      yade_timeout_s:
        description: wall-clock limit of one YADE run in s (the run fails with a message, never hangs)
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+7
        default: 1800
      yade_threads:
        description: OpenMP threads of each YADE run (yade -j)
        type: integer
        minimum: 1
        maximum: 256
        default: 1
      mpi_tasks:
        description: MPI ranks of each LAMMPS cross-check run
        type: integer
        minimum: 1
        maximum: 4096
        default: 1
      agreement_tolerance:
        description: engines agree if the pair part of eta_r differs by at most this fraction (or by two combined standard errors)
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.15
      coulomb_tolerance:
        description: a contact is frictional (at the Coulomb limit) when |F_t| >= (1 - this) mu |F_n|, same test in both engines
        type: number
        minimum: 0
        maximum: 0.5
        default: 0.01
      network:
        description: thresholds of the table's frictional_network flag (both engines must reach both)
        type: object
        additionalProperties: false
        default: {contact_number: 2.5, frictional_fraction: 0.3, window_strain: 0.5}
        properties:
          contact_number:
            description: smallest contact number Z (contacts per particle)
            type: number
            minimum: 0
            maximum: 20
            default: 2.5
          frictional_fraction:
            description: smallest fraction of the contacts at the Coulomb limit
            type: number
            minimum: 0
            maximum: 1
            default: 0.3
          window_strain:
            description: strain width of the bins in which both engines are compared while both form a frictional network (table columns *_network)
            type: number
            exclusiveMinimum: 0
            maximum: 100
            default: 0.5
  fit:
    description: "fit of the viscosity law eta(gd) handed to the plate model (docs/viscosity-fit.md): quadratic, power_law, cross, carreau_yasuda (one phi, rate space) and wyart_cates_stress (stress space, every phi and both control modes of the state) fitted to the micro tables weighted by their standard errors; the chosen law in results/fit/law.json, every law's parameters, errors, scores and check in results/fit/models.csv"
    type: object
    additionalProperties: false
    default: {}
    properties:
      geometry:
        description: which micro table to fit, results/micro/<geometry>/viscosity.csv; periodic = the bulk reference (no walls), cone_plate = the simulated rheometer (includes wall effects)
        enum: [periodic, cone_plate]
        default: periodic
      state:
        description: the table's state to fit (the production state of periodic.states); other states (controls) are ignored
        type: string
        minLength: 1
        default: frictional
      solid_fraction:
        description: the plate's phi (dimensionless); the one-curve laws are fitted to its rate rows, the stress law to every phi, and the law handed on is checked against its rows; null = suspension.solid_fraction
        type: [number, "null"]
        exclusiveMinimum: 0
        exclusiveMaximum: 0.74
        default: null
      model:
        description: law handed downstream; it must follow its data (every row at solid_fraction within 25 % or its 95 % interval) or the fit fails; auto = among the converged, plausible laws that do, the lowest criterion on those rows; wyart_cates_stress = the Wyart-Cates law in stress space fitted jointly to every phi and control mode of the state, the others one curve at one phi in rate space
        enum: [auto, quadratic, power_law, cross, carreau_yasuda, wyart_cates_stress]
        default: auto
      stress_law:
        description: "wyart_cates_stress: eta_r = A (1 - phi/phi_J(sigma))^-2, phi_J = phi_0 (1-f) + phi_mu f - delta/(1 + sigma/sigma_r), f = exp(-(sigma_star/sigma)^beta)"
        type: object
        additionalProperties: false
        default: {}
        properties:
          prefactor:
            description: A (dimensionless); a number fixes it, null fits it (needs rows at two or more phi)
            type: [number, "null"]
            minimum: 0.05
            maximum: 20
            default: 1.0
          beta:
            description: "exponent beta of the frictional fraction f (dimensionless); a number fixes it, null fits it (stress points through the onset need it fitted)"
            type: [number, "null"]
            minimum: 0.2
            maximum: 5
            default: 1.0
          repulsion:
            description: "fit the low-stress term delta/(1 + sigma/sigma_r) (repulsion-driven thinning; sigma_r in Pa); false = delta 0"
            type: boolean
            default: true
          frictionless_state:
            description: "a state of periodic.states fitted jointly with the fitted state as the law's frictionless limit (f = 0, phi_J = phi_0 - delta/(1 + sigma/sigma_r)), which pins phi_0, delta and sigma_r (it needs rows at two or more phi); null = the fitted state only"
            type: [string, "null"]
            default: null
      criterion:
        description: score used by model auto (aic = chi2 + 2k, aicc = small-sample AIC, bic = chi2 + k ln n)
        enum: [aic, aicc, bic]
        default: aic
      plausibility_factor:
        description: model auto skips a law that, inside the fitted shear-rate range, leaves [min(eta_data)/F, F max(eta_data)] (e.g. a polynomial dipping far below every measured point); dimensionless F >= 1, null = no check
        type: [number, "null"]
        minimum: 1
        default: 2.0
      extrapolation:
        description: what load_law does outside the fitted shear-rate range (clamp = hold the end values, extrapolate = evaluate the formula); it warns once either way
        enum: [clamp, extrapolate]
        default: clamp
      film_law:
        description: "law of the plate's STF films in the response cases stf_unit and stf_thick: steady = the fitted steady-shear law eta(gd) at the film's rate amplitude (results/fit/law.json); oscillatory = the complex viscosity eta*(omega, gamma0) = (G'' + i G')/omega of the oscillatory stage (results/fit/oscillatory_law.json, rule fit_oscillatory_law) at the film's wall strain amplitude, C* = eta*/h (docs/plate-model.md); it needs oscillatory.enabled, fit.state among oscillatory.states, fit.solid_fraction among periodic.solid_fractions and rmm.frequencies_hz inside the oscillatory frequencies (the law is not extrapolated in frequency). The thickening load, the Newtonian and quadratic references and the blast keep the steady law; the design map holds rows of both laws whenever the oscillatory stage runs fit.state at fit.solid_fraction"
        enum: [steady, oscillatory]
        default: steady
      reference_data:
        description: optional CSV of the user's own flow curves (columns gd [1/s], eta [Pa s] or sigma [Pa], optional eta_err [Pa s], source), fitted the same way into results/fit/reference_models.csv; null = none
        type: [string, "null"]
        default: null
      reference_relative_error:
        description: relative standard error assumed for reference points without eta_err (dimensionless)
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.05
  rmm:
    description: "reverberation-matrix plate model (rmm/ package): the plate keys (layers, layer_count, interfaces, load, frequencies_hz, observation_half_width_m, numerics, stf_iteration, blast) follow rmm/plate.schema.yaml, the package's own schema with every plate default, unit and range, and are checked by rmm.config.validate_plate_config when the workflow is parsed; workflow: the workflow's plate cases (stf.plate.cases)"
    type: object
    default: {}
    properties:
      workflow:
        description: "parameters of the workflow's plate cases (stf.plate.cases), used only by the Snakemake rules (not plate settings, skipped by python -m rmm)"
        type: object
        additionalProperties: false
        default: {}
        properties:
          thickening_amplitude_n_per_m:
            description: "load amplitude F of the *_thick cases in N/m, or auto: the slip rate is linear in F at the low-rate C, so auto takes F = thickening_rate_factor x gd_onset / (slip rate per N/m at the low-rate C), gd_onset the rate where the STF law departs by 10 % from its low-rate value (the loads this gives: docs/plate-model.md)"
            anyOf:
              - {type: number, exclusiveMinimum: 0}
              - {const: auto}
            default: auto
          thickening_rate_factor: {description: "auto thickening load: target slip rate over the 10 % onset rate (dimensionless)", type: number, exclusiveMinimum: 1, exclusiveMaximum: 1.0e+6, default: 3.0}
          comparison_law:
            description: "inline law {model, parameters} of the quadratic_thick case and of the viscosity figure's comparison curve; the default is the original study's quadratic eta = c0 + c1 gd + c2 gd^2 (Pa s, gd in 1/s)"
            type: object
            default: {model: quadratic, parameters: {c0: 1.992, c1: -0.0015, c2: 4.0e-5}}
            required: [model, parameters]
            properties:
              model: {description: "law model name (rheology.law), e.g. quadratic", type: string}
              parameters: {description: "the law's parameters, name -> value", type: object, additionalProperties: {type: number}}
          dispersion:
            description: frequencies of results/rmm/dispersion.csv
            type: object
            additionalProperties: false
            default: {}
            properties:
              frequencies_hz:
                description: "frequencies in Hz (> 0): a list, or {start, stop, count, spacing: log|linear} (checked with $defs/frequencies of rmm/plate.schema.yaml)"
                default: {start: 200.0, stop: 20000.0, count: 25, spacing: log}
          design_map:
            description: "grid of results/rmm/design_map.csv (rmm.design: added mass, loss factor, blast energy dissipated by the films and peak deflection vs layer material, film thickness, fluid - stf, newtonian, polymer - and frequency); the study's full grid: profiles/study/study.yaml"
            type: object
            additionalProperties: false
            default: {}
            properties:
              materials:
                description: "layer materials of the stack (properties in rmm/design.py); the default run's map is steel only (its plate stage within 60 CPU s, docs/plate-physics.md), the study's all four"
                type: array
                minItems: 1
                items: {enum: [steel, aluminium, pmma, polyurea]}
                default: [steel]
              film_density_kg_m3:
                description: "density of the map's STF and Newtonian films in kg/m^3, for their inertia and their added mass (the polymer has its own, rmm/design.py): a number, or 'suspension' = phi rho_p + (1-phi) rho_f of the suspension section (1738 kg/m^3 for the default suspension)"
                anyOf:
                  - {type: number, exclusiveMinimum: 0}
                  - {const: suspension}
                default: suspension
              film_thickness_m: {description: "film thicknesses in m (the same for every fluid); the default: 8 from 5 um (10 diameters of the default 500 nm particles, the continuum limit's default) to 1 mm", type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, default: [5.0e-6, 1.0e-5, 2.0e-5, 5.0e-5, 1.0e-4, 2.0e-4, 5.0e-4, 1.0e-3]}
              frequencies_hz: {description: "frequencies of the loss factor in Hz", type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, default: [300.0, 1000.0, 3000.0]}
              blast_times_s: {description: "times (s) at which the films' dissipated blast energy is reported (columns blast_dissipated_energy_*_t{ms}ms_j_per_m); each <= energy_window_fraction x blast_window_s", type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, default: [0.001, 0.005]}
              load_amplitude_n_per_m: {description: "line load F of the map's STF iteration in N/m", type: number, exclusiveMinimum: 0, default: 1.0e+6}
              c_sweep_count: {description: "viscous-C values of the loss-factor sweep (1e-3 to 1e3 times the impedance estimate)", type: integer, minimum: 3, maximum: 1000, default: 9}
              blast_time_samples: {description: "samples of the map's blast synthesis (even; coarser than blast.time_samples)", type: integer, minimum: 16, multipleOf: 2, default: 32}
              blast_window_s: {description: "window T of the map's blast in s", type: number, exclusiveMinimum: 0, default: 0.01}
              contour_nodes: {description: "Gauss nodes per contour segment of the map's solves (map only)", type: integer, minimum: 8, default: 128}
              max_iterations: {description: "equivalent-linear steps per map point (map only)", type: integer, minimum: 1, default: 12}
          uncertainty:
            description: propagation of the STF law's parameter covariance to the bands (stf.plate.uncertainty)
            type: object
            additionalProperties: false
            default: {}
            properties:
              method: {description: "sampling (Monte Carlo: samples laws drawn from N(parameters, covariance), shared among the fitted laws by law_choice; *_p05/*_p50/*_p95 = 5, 50 and 95 % quantiles) | linearised (delta method, one run per law parameter; *_sd, *_p05/*_p95 = nominal -/+ 1.645 sd, *_p50 = nominal) | none (stf.plate.uncertainty; docs/plate-physics.md compares the two)", enum: [sampling, linearised, none], default: sampling}
              samples: {description: "sampling: number of laws drawn; 0 = off", type: integer, minimum: 0, maximum: 100000, default: 200}
              seed: {description: "seed of the draws (the same seed gives the same bands)", type: integer, minimum: 0, maximum: 9223372036854775807, default: 20261217}
              law_choice: {description: "sampling: share the draws among the fitted laws that follow their data (models.csv beside the law file: converged, plausible, check_passed, same points) by their criterion weights exp(-(score - min)/2); false = the selected law only", type: boolean, default: true}
              scale_points: {description: "fixed-C solves per plate of the law emulator (stf.plate.emulator: the films' viscosities scaled by s from 1/scale_span to scale_span); odd counts include the nominal", type: integer, minimum: 3, maximum: 101, default: 5}
              scale_span: {description: "largest factor between a drawn law's film viscosity and the nominal one that the emulator resolves (fixed points beyond are clamped)", type: number, exclusiveMinimum: 1, maximum: 1000, default: 6.0}
              cases: {description: "response cases given *_p05/*_p50/*_p95 bands", type: array, items: {enum: [stf_unit, stf_thick]}, default: [stf_thick]}
  figures:
    description: figures (results/figures/*.png and .svg) and the report; every figure is drawn from the stages' tables only
    type: object
    additionalProperties: false
    default: {}
    properties:
      state:
        description: periodic state whose runs the particle and time-series figures show; null = fit.state (the production state)
        type: [string, "null"]
        minLength: 1
        default: null
      particles_shear_rate_1_per_s:
        description: shear rate (1/s) of the periodic run shown in the particle figure; must be one of periodic.shear_rates_1_per_s; null = the highest
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
      slab_half_width_a:
        description: particle figure - half-width of the slab around the mid-plane z that is drawn, in units of the small radius a
        type: number
        exclusiveMinimum: 0
        maximum: 100
        default: 1.5
      dpi:
        description: resolution of the PNG files (dots per inch); the SVG files are vector graphics
        type: integer
        minimum: 50
        maximum: 1200
        default: 150
