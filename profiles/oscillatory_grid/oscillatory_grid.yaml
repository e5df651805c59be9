# The published oscillatory grid (docs/results/oscillatory/, docs/oscillatory.md), an overlay of
# config.yaml run with `make oscillatory-grid`, i.e.
#   python -m stf.publish --out docs/results/oscillatory --tables oscillatory -- \
#     .venv/bin/snakemake results/micro/periodic/oscillatory_cox_merz.csv \
#     results/figures/oscillatory_moduli.png results/figures/lissajous.png \
#     results/rmm/design_map.csv --cores 2 --keep-going \
#     --configfile profiles/oscillatory_grid/oscillatory_grid.yaml
# (resumable: rerun the same command). It holds only what differs from config.yaml:
# - the frictional state and the frictionless control (mu = 0, the same contacts) at phi 0.57;
# - three frequencies across the plate's band, 100 Hz, 1 kHz and 10 kHz (omega t0 = 0.266,
#   2.66 and 26.6), and six strain amplitudes log-spaced from 1e-4 to 1 (0.8 decades apart);
# - 12 cycles of which 2 are discarded (10 analysed, 5 per half for the stationarity test);
# - the 100-sphere cell of config.yaml's small set (each cycle is ~2e5 steps at any frequency:
#   24 CPU-s at gamma0 <= 0.1 and ~43 CPU-s at gamma0 = 1 on 100 spheres, 2.3x that on 500;
#   docs/oscillatory.md, Cost): 2 x 3 x 6 = 36 runs, ~3.4 CPU-h, i.e. ~1.7 h on 2 cores;
# - the steady runs and the plate stage as in config.yaml (the Cox-Merz table needs the steady
#   flow curve; the design map compares the plate's films on the steady and oscillatory laws at
#   its frequencies 300, 1000 and 3000 Hz, all inside the grid).
oscillatory:
  states: [frictional, frictionless]
  frequencies_hz: [100.0, 1000.0, 10000.0]
  strain_amplitudes: [1.0e-4, 6.31e-4, 3.98e-3, 2.51e-2, 0.158, 1.0]
  cycles: 12
  transient_cycles: 2
