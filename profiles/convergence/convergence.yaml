# Convergence matrix: how far the production numerics (Stokes number 0.02, contact stiffness at
# contact_force_per_rate 3000, N = 500, 2.5-strain runs) put the periodic cell's viscosity from
# the St -> 0, rigid-contact, large-N and long-strain limits, at phi 0.57 and 0.58, frictional,
# on the low branch (10 1/s), the thickened branch (1000 1/s) and past the onset under stress
# control (1 kPa). An overlay of config.yaml run with `make convergence`, i.e.
#   python -m stf.publish --out docs/results/convergence --tables convergence -- \
#     .venv/bin/snakemake results/micro/periodic/extrapolated.csv \
#     results/figures/convergence.png --cores 2 --keep-going \
#     --configfile profiles/convergence/convergence.yaml
# (resumable: rerun the same command; docs/convergence.md). It holds only what differs from
# config.yaml:
# - one factor at a time around the production state `frictional` (not the full product: 9
#   states instead of 3 x 3 x 3 x 3 = 81 settings; the extrapolation adds the factors' shifts,
#   i.e. assumes they do not interact, to first order):
#   St 0.02 (frictional), 0.01, 0.005; stiffness x1, x2, x4 (contact_force_per_rate and
#   contact_force_floor together, so k scales at every rate: 1.9e5 -> 7.6e5 F0/a at 1000 1/s);
#   strain 2.5, 5, 12 at N = 500; N = 500, 2000, 4000 at strain 12 (the size series holds the
#   strain at 12, 11 steady units, so that N does not move with the window; N = 4000 at
#   1000 1/s only, on 2 MPI ranks, with no stress run);
# - two solid fractions and two packings each (every state of a phi shares the packing seeds;
#   N = 2000 and 4000 get packings of their own): 100 LAMMPS runs;
# - cost, computed beforehand from each run's steps (stf.units.run_numerics: dt is set by the
#   contact time in every run here, so steps go as 1/sqrt(St) and sqrt(k); the lubrication
#   time takes over just below St 0.005, and steps then go as 1/St) times N times the measured
#   0.6-1.3e6 atom-steps/s per core (docs/performance.md: loaded / quiet, 500 and 4000 spheres
#   alike): 4.5e10 atom-steps, 10-21 CPU-h (5-10 h on 2 cores); by state: frictional 2 %,
#   st010 3 %, st005 4 %, stiff2 3 %, stiff4 4 %, strain5 4 %, strain12 10 %, n2000 41 %,
#   n4000 27 %. The frictional runs are those of the onset and study profiles at the same
#   paths (reused if present). A stress run may take up to stress_control.max_step_factor x
#   its estimated steps. The 2-rank N = 4000 runs gain 1.8-1.9x on quiet cores and lose on
#   loaded ones (docs/performance.md): set `mpi_tasks: 1` in state n4000 when sharing cores.
periodic:
  solid_fractions: [0.57, 0.58]
  seeds: [20261212, 20261213]
  shear_stresses_pa: [1000.0]    # config.yaml keeps its rates, 10 and 1000 1/s
  states:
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
  factors:                       # each series' first state is at the production setting
    stokes: [frictional, st010, st005]
    stiffness: [frictional, stiff2, stiff4]
    strain: [frictional, strain5, strain12]
    size: [strain12, n2000, n4000]
