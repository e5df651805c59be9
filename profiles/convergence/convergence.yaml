periodic:
  solid_fractions: [0.57, 0.58]
  seeds: [20261212, 20261213]
  shear_rates_1_per_s: [10.0, 1000.0]
  shear_stresses_pa: [1000.0]
  states:
    frictional: {}
    st010: {stokes_number: 0.01}
    st005: {stokes_number: 0.005}
    stiff2: {contact_force_per_rate: 6000.0, contact_force_floor: 2.0}
    stiff4: {contact_force_per_rate: 12000.0, contact_force_floor: 4.0}
    strain5: {strain: 5.0}
    strain12: {strain: 12.0}
    n2000: {n_particles: 2000, strain: 12.0}
    n4000: {n_particles: 4000, strain: 12.0, mpi_tasks: 2, shear_rates_1_per_s: [1000.0],
            shear_stresses_pa: []}
convergence:
  production_state: frictional
  factors:
    stokes: [frictional, st010, st005]
    stiffness: [frictional, stiff2, stiff4]
    strain: [frictional, strain5, strain12]
    size: [strain12, n2000, n4000]
