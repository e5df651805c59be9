# Cluster runs through snakemake-executor-plugin-slurm (pip install -e ".[slurm]").
#
#   snakemake --workflow-profile profiles/slurm --configfile profiles/paper/paper.yaml
#
# Use it as the *workflow* profile (it then replaces profiles/default/, whose mpiexec launcher
# must not be used inside SLURM jobs). Every job becomes one sbatch job; LAMMPS jobs start
# their MPI ranks with `srun` inside that allocation (stf.run.lammps.run_lammps gets
# resources.mpi as its launcher). The MPICH wheel talks to srun through PMI-2, hence
# `--mpi=pmi2` (drop it if your site sets MpiDefault=pmi2; without PMI-2 every rank would run
# as its own 1-rank LAMMPS).
#
# Partition and account: either uncomment slurm_partition / slurm_account below, or export
# SBATCH_PARTITION / SBATCH_ACCOUNT and add --slurm-no-account on the command line.
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
keep-going: false
printshellcmds: true
show-failed-logs: true
retries: 0
# The MPI launcher: `srun --mpi=pmi2` for jobs with more than one rank, none for 1-rank jobs
# (snakemake-executor-plugin-slurm refuses a job with an `mpi` resource and tasks == 1; a
# 1-rank LAMMPS runs fine without a launcher). Every LAMMPS rule sets threads = tasks = its MPI
# ranks, which is what this expression reads. A rule with threads > 1 that is NOT an MPI job
# must set mpi: "''" and its cpus_per_task under set-resources.
default-resources:
  - "mpi='srun --mpi=pmi2' if threads > 1 else ''"
  - tasks=1
  - cpus_per_task=1
  - mem_mb=2000
  - runtime=30          # minutes of wall time per job
  # - slurm_partition="compute"
  # - slurm_account="my_project"

# Per rule: runtime in minutes and mem_mb per job, sized for the paper configuration; the tiny
# and default configurations need far less. Every rule except `all` (which runs nothing) is listed
# (tests/test_workflow_dryrun.py checks it), so none falls back to default-resources' 30 minutes.
# The number of MPI ranks (resources.tasks) is NOT set here: each LAMMPS rule takes it from
# config.yaml (e.g. packing.mpi_tasks), so a local and a cluster run of the same config use the
# same rank count and give the same tables. cpus_per_task = 1 (one thread per rank) unless a
# rule's threads say otherwise below.
set-resources:
  build_plugin: {runtime: 15, mem_mb: 2000}
  make_packing: {runtime: 60, mem_mb: 4000}
  periodic_packing: {runtime: 60, mem_mb: 4000}
  periodic_packing_sized: {runtime: 120, mem_mb: 4000}  # profiles/convergence: N up to 4000
  periodic_shear: {runtime: 240, mem_mb: 8000}       # paper: 4000 particles, 20 strain, 16 ranks
  periodic_shear_stress: {runtime: 240, mem_mb: 8000}
  periodic_table: {runtime: 10, mem_mb: 2000}
  periodic_controller_stability: {runtime: 10, mem_mb: 2000}
  periodic_onset_stress: {runtime: 10, mem_mb: 2000}
  periodic_oscillatory: {runtime: 240, mem_mb: 8000}  # 500 spheres: <= 35 min a point of 12 cycles (docs/oscillatory.md)
  oscillatory_table: {runtime: 10, mem_mb: 2000}
  oscillatory_cox_merz: {runtime: 10, mem_mb: 2000}
  convergence_table: {runtime: 10, mem_mb: 2000}
  convergence_extrapolated: {runtime: 10, mem_mb: 2000}
  cone_plate_build: {runtime: 120, mem_mb: 4000}
  cone_plate_shear: {runtime: 480, mem_mb: 8000}     # paper: larger cone, all rates
  cone_plate_stress: {runtime: 480, mem_mb: 8000}
  cone_plate_table: {runtime: 10, mem_mb: 2000}
  cone_plate_consistency: {runtime: 10, mem_mb: 2000}
  couette_cell: {runtime: 10, mem_mb: 2000}
  couette_shear: {runtime: 240, mem_mb: 4000}        # gap series: <= 2600 spheres, 3 strain units, <= ~15 min at 1 rank
  couette_table: {runtime: 10, mem_mb: 2000}
  couette_wall_correction: {runtime: 10, mem_mb: 2000}
  crosscheck_packing: {runtime: 30, mem_mb: 2000}
  crosscheck_lammps_matched: {runtime: 240, mem_mb: 4000}
  crosscheck_lammps_production: {runtime: 240, mem_mb: 4000}
  crosscheck_yade:                                   # OpenMP (yade -j threads), not MPI
    mpi: "''"
    cpus_per_task: "threads"
    runtime: 720
    mem_mb: 8000
  crosscheck_table: {runtime: 10, mem_mb: 2000}
  fit_viscosity: {runtime: 20, mem_mb: 2000}
  figure_fit: {runtime: 10, mem_mb: 2000}
  fit_reference: {runtime: 20, mem_mb: 2000}
  fit_oscillatory_law: {runtime: 10, mem_mb: 2000}
  rmm_response: {runtime: 120, mem_mb: 4000}
  rmm_blast: {runtime: 120, mem_mb: 4000}
  rmm_dispersion: {runtime: 60, mem_mb: 2000}
  rmm_design_map: {runtime: 120, mem_mb: 4000}
  rmm_summary: {runtime: 10, mem_mb: 2000}
  figure_viscosity: {runtime: 10, mem_mb: 2000}
  figure_particles: {runtime: 10, mem_mb: 4000}
  figure_timeseries: {runtime: 10, mem_mb: 2000}
  figure_onset: {runtime: 10, mem_mb: 2000}
  figure_lissajous: {runtime: 10, mem_mb: 2000}
  figure_oscillatory_moduli: {runtime: 10, mem_mb: 2000}
  figure_convergence: {runtime: 10, mem_mb: 2000}
  figure_couette_profiles: {runtime: 10, mem_mb: 2000}
  figure_plate_response: {runtime: 10, mem_mb: 2000}
  figure_blast: {runtime: 10, mem_mb: 2000}
  figure_dispersion: {runtime: 10, mem_mb: 2000}
  figure_design_map: {runtime: 10, mem_mb: 2000}
