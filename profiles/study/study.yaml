# Study configuration: an overlay of config.yaml for the full, slower runs, used as
#   snakemake --cores 2 --configfile profiles/study/study.yaml
# It holds only what differs from config.yaml. For now: the full design-map grid of the plate
# model (4 layer materials x 9 film thicknesses from 0.1 um to 1 mm x 3 frequencies; measured
# cost in docs/plate-physics.md). Other stages' study settings are to be added here.
rmm:
  numerics:
    x_points: 301                   # slip synthesis: the map's 10 kHz needs dx <= pi/(4 K1) over |x| <= 0.5 m
  workflow:
    design_map:
      materials: [steel, aluminium, pmma, polyurea]
      film_thickness_m: [1.0e-7, 1.0e-6, 3.0e-6, 1.0e-5, 3.0e-5, 1.0e-4, 3.0e-4, 1.0e-3]
      frequencies_hz: [300.0, 3000.0, 10000.0]
      c_sweep_count: 25
    uncertainty:
      method: linearised            # delta method: one run per law parameter (the default)
