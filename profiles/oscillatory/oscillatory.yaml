# Oscillatory shear of the periodic cell (docs/oscillatory.md), an overlay of config.yaml:
#   .venv/bin/snakemake results/micro/periodic/oscillatory.csv --cores 2 \
#     --configfile profiles/oscillatory/oscillatory.yaml
# It replaces config.yaml's small set (100 spheres, 4 analysed cycles) by a small grid on the
# steady runs' 500 spheres: phi 0.57 (the default packing), the frictional and frictionless
# states, 1 kHz, strain amplitudes 0.01 and 1, 12 cycles of which 2 are discarded (10 analysed).
# Each cycle of the 500-sphere cell is ~2e5 time steps at any frequency (the squeeze-film time
# step scales with the mass, set from omega), 4e5 at gamma0 = 1 (stiffer contacts at the peak
# rate): 2 x 2 = 4 runs of 12 cycles each.
oscillatory:                     # enabled in config.yaml
  states: [frictional, frictionless]
  strain_amplitudes: [0.01, 1.0]
  n_particles: null              # the steady runs' 500 spheres (config.yaml's small set has 100)
  cycles: 12
  transient_cycles: 2
