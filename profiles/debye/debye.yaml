# How the onset stress scales with the Debye length: the stress-controlled flow curve of the
# periodic cell at phi 0.57 for lambda_D = 2.5, 5 (the default) and 10 nm, an overlay of
# config.yaml run with `make debye`, i.e.
#   python -m stf.publish --out docs/results/debye --tables periodic -- .venv/bin/snakemake \
#     results/micro/periodic/onset_stress.csv --cores 2 --keep-going \
#     --configfile profiles/debye/debye.yaml
# (resumable: rerun the same command). The double layer's force unit F0 = 2 pi eps_r eps_0
# psi0^2 a / lambda_D moves every stress as psi0^2 exactly (tests/test_units.py); lambda_D enters
# twice, through F0 ~ 1 / lambda_D and through the force's range, which sets the gap at which
# contacts open: only runs give the second part. It holds only what differs from config.yaml:
# - three states of friction coefficient 0.5 that differ only in debye_length_m (each state's
#   stresses are in Pa; its stress unit F0/a^2 is in every row as repulsion_force_n);
# - 11 imposed stresses, 4 per decade from 15 Pa to 4.74 kPa (the onset moves by ~2x either way
#   if sigma* ~ F0), as a stress ramp from the 10 1/s run;
# - one packing, 4 strain units per run: 3 x (11 + 1) = 36 LAMMPS runs of 500 spheres (~2 CPU-min
#   each: ~40 min on 2 cores), plus the frictionless control of config.yaml at 1000 1/s.
periodic:
  strain: 4.0
  shear_rates_1_per_s: [10.0]
  shear_stresses_pa: [15.0, 26.7, 47.4, 84.3, 150.0, 267.0, 474.0, 843.0, 1500.0, 2670.0, 4740.0]
  stress_control: {off_stress: flag, initial_rate_from: lower_stress}
  states:
    debye_2p5nm: {debye_length_m: 2.5e-9}
    debye_10nm: {debye_length_m: 1.0e-8}
