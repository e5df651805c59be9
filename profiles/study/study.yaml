# Study configuration: the workstation-grade result, an overlay of config.yaml run as
#   snakemake --cores 2 --configfile profiles/study/study.yaml
# (resumable like every Snakemake run; measured wall time, commit and the published tables:
# docs/results/study/README.md). It holds only what differs from config.yaml:
# - periodic cell: five solid fractions, three independent packings (seeds) per point,
#   frictional (3 rates + 3 stresses across the onset) and the frictionless control
#   (2 rates + 1 stress), i.e. 5 x 3 x (6 + 3) = 135 LAMMPS runs of 500 spheres;
# - the fit: the joint Wyart-Cates law across all solid fractions and both control modes;
# - the plate model: the full design-map grid (4 layer materials x 12 film thicknesses from
#   the continuum limit, 5 um, to 1 mm x 3 fluids x 4 frequencies; cost in docs/plate-physics.md).
# - the cross-check: the dense state at phi = 0.58 (bursts of a frictional network) and the matched
#   frictional state at phi = 0.57 besides the default's lubricated one (the larger network state
#   is the separate overlay profiles/study/crosscheck.yaml).
# The cone-plate stage runs as in config.yaml.
periodic:
  solid_fractions: [0.50, 0.54, 0.56, 0.57, 0.58]
  seeds: [20261212, 20261213, 20261214]
  shear_stresses_pa: [30.0, 300.0, 3000.0]  # the rates: config.yaml's
  states:                        # merged key by key over config.yaml's
    frictionless: {shear_stresses_pa: [100.0]}
fit:
  stress_law:
    prefactor: null              # A fitted: five solid fractions resolve it (one phi cannot)
    frictionless_state: frictionless  # its rows (f = 0) pin phi_0, delta and sigma_r
crosscheck:
  states:
    matched_frictional: {shear_rates_1_per_s: [1000.0]}  # mu = interactions.friction_coefficient, few contacts
    matched_dense:               # thickening: frictional contacts under load in both engines (docs/crosscheck.md)
      solid_fraction: 0.58       # own, denser packing (same N, seed and relaxation)
      roughness_a: 0.03          # overlaps up to 4.5 % a stay inside YADE's film (bound 1.5 eps)
      contact_force_per_rate: 1000.0  # stiffer contacts: jamming bursts stay below the bound
      max_overlap_bound: 0.045
      shear_rates_1_per_s: [1000.0]
  production_states:
    matched_frictional: frictional
    matched_dense: frictional
rmm:
  numerics:
    x_points: 301                   # slip synthesis: the map's 10 kHz needs dx <= pi/(4 K1) over |x| <= 0.5 m
  workflow:
    design_map:
      materials: [steel, aluminium, pmma, polyurea]
      film_thickness_m: [5.0e-6, 7.5e-6, 1.0e-5, 1.5e-5, 2.0e-5, 3.0e-5, 5.0e-5, 7.5e-5, 1.0e-4, 2.0e-4, 5.0e-4, 1.0e-3]
      frequencies_hz: [300.0, 1000.0, 3000.0, 10000.0]
      c_sweep_count: 25

oscillatory:
  enabled: false                 # the study's tables are the steady ones; the oscillatory runs are the campaign
                                 # of profiles/oscillatory_grid (config.yaml's small set is a demonstration)
