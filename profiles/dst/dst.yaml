# The controller on a known S-curve: friction coefficient 1 at phi 0.57 (the default), where
# the rate-controlled flow curve of the periodic cell rises 75x in stress for 3x in rate (eta_r 42
# at 10 1/s, 1062 at 30 1/s: docs/onset.md), rate-controlled and stress-controlled runs of the
# same packings side by side. An overlay of config.yaml run with `make dst`, i.e.
#   python -m stf.publish --out docs/results/dst --tables periodic -- .venv/bin/snakemake \
#     results/micro/periodic/flow_curve_stress.csv results/figures/onset.png \
#     results/micro/periodic/controller_stability.csv \
#     --cores 2 --keep-going --configfile profiles/dst/dst.yaml
# (resumable: rerun the same command). It holds only what differs from config.yaml:
# - friction coefficient 1 for the frictional state (the frictionless control stays mu = 0);
# - rate control at 9 rates from 8 to 40 1/s (the jump lies between 10 and 30 1/s) and stress
#   control at 12 stresses, 6 per decade from 30 Pa to 2.48 kPa, run as a stress ramp (each run
#   starts at the rate of the run at the next lower stress);
# - contacts 3.3x stiffer than the default (contact_force_per_rate 10000): at mu = 1 the stress
#   per rate is ~25x that of the low branch, and the default stiffness let runs at 100 1/s and
#   above stop on the 5 % overlap bound;
# - 4 strain units per run, two packings: 2 x (9 + 12 + 1) = 44 LAMMPS runs of 500 spheres
#   (~3 CPU-min each: ~1.1 h on 2 cores);
# - runs whose stress control misses the imposed stress are kept and flagged (stress_held = false,
#   not stationary): on the unstable branch of an S-curve they are the measurement;
# - controller_stability.csv says, between neighbouring rates, whether the loop can hold the
#   curve there (the slope s against the network's measured relaxation strain).
periodic:
  seeds: [20261212, 20261213]
  strain: 4.0
  shear_rates_1_per_s: [8.0, 10.0, 12.0, 14.0, 17.0, 20.0, 24.0, 30.0, 40.0]
  shear_stresses_pa: [30.0, 44.8, 66.9, 100.0, 149.0, 223.0, 334.0, 499.0, 745.0, 1110.0, 1660.0,
                      2480.0]
  stress_control: {off_stress: flag, initial_rate_from: lower_stress}
  states:
    frictionless: {shear_rates_1_per_s: [10.0]}
interactions:
  friction_coefficient: 1.0
numerics:
  contact_force_per_rate: 10000.0
