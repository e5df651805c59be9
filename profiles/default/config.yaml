# Local runs: `snakemake --cores 2` picks this profile up automatically.
cores: 2
printshellcmds: true
keep-going: false
rerun-incomplete: true
show-failed-logs: true
latency-wait: 5
default-resources:
  - mpi="mpiexec"
  - tasks=1
  - mem_mb=2000
  - runtime=60
