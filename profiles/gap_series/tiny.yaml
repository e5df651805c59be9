# A one-minute check of the Couette stage (docs/couette-cell.md: its measured cost), an overlay of
# config.yaml run with
#   .venv/bin/snakemake results/micro/couette/gap_series.csv results/figures/couette_profiles.png \
#     --cores 2 --configfile profiles/gap_series/tiny.yaml
# Two gaps (3 and 5 diameters) at 10 1/s, 0.3 strain units, the tests' softer numerics (the Stokes
# number and contact stiffness of tests/config/tiny.yaml): two runs of ~8000 steps on 460 and
# 580 spheres.
numerics:
  stokes_number: 0.04
  max_overlap_bound: 0.1
  contact_force_per_rate: 1000.0
couette:
  enabled: true
  gaps_diameters: [3.0, 5.0]
  shear_rates_1_per_s: [10.0]
  strain: 0.3
  transient_strain: 0.1
  min_steady_strain: 0.15
  samples_per_strain: 200
