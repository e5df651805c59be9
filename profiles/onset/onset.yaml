# Onset sweep: the stress-controlled flow curve of the periodic cell through the thickening onset
# at three solid fractions, an overlay of config.yaml run with `make onset`, i.e.
#   python -m stf.publish --out docs/results/onset --tables periodic -- .venv/bin/snakemake \
#     results/micro/periodic/flow_curve_stress.csv results/figures/onset.png \
#     --cores 2 --keep-going --configfile profiles/onset/onset.yaml
# (resumable: rerun the same command). It holds only what differs from config.yaml:
# - frictional state: 19 imposed stresses, 8 per decade from 23.7 Pa to 4.22 kPa (about 0.3 to
#   50 sigma*: a first coarse sweep at phi 0.57 put the onset between 60 and 200 Pa,
#   docs/onset.md), run as a stress ramp: each run's initial rate (hence its mass, stiffness
#   and time step) is interpolated in the 10 1/s run and the run at the next lower stress
#   (a rate-controlled run at 100 1/s does not hold at phi 0.59: it stops on the overlap bound);
# - the frictionless control (mu = 0, the same contacts) at 10 1/s (the frictional run's rate:
#   the same stiffness, below the onset) and 1000 1/s (far above it: no thickening);
# - three solid fractions, two independent packings each:
#   3 x 2 x (19 + 1 + 2) = 132 LAMMPS runs of 500 spheres (~130 CPU-s each: ~2.5 h on 2 cores;
#   the six ramps run side by side);
# - 5 strain units per run (4 after the 1.0 transient): near the onset the controlled rate
#   decorrelates over 0.06-0.19 strain, so the default 2.5-strain runs hold only 8-25 independent
#   rate samples and the two-halves stationarity test (z = 3) flags a stationary series in up to
#   a quarter of the runs (docs/onset.md);
# - a run whose stress control misses the imposed stress by more than the tolerance is kept,
#   flagged (stress_held = false, not stationary): near a discontinuous transition such runs
#   are the transition.
periodic:
  solid_fractions: [0.57, 0.58, 0.59]
  seeds: [20261212, 20261213]
  strain: 5.0
  shear_rates_1_per_s: [10.0]
  shear_stresses_pa: [23.7, 31.6, 42.2, 56.2, 75.0, 100.0, 133.0, 178.0, 237.0, 316.0, 422.0,
                      562.0, 750.0, 1000.0, 1330.0, 1780.0, 2370.0, 3160.0, 4220.0]
  stress_control: {off_stress: flag, initial_rate_from: lower_stress}
  states:
    frictionless: {shear_rates_1_per_s: [10.0, 1000.0]}
