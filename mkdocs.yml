# The manual as a site: `make docs` (mkdocs build --strict: every warning below is an error).
site_name: stf-workflow manual
site_description: Shear-thickening fluids from particles to plates (LAMMPS, YADE, a plate model)
docs_dir: docs
site_dir: site
theme:
  name: material
  font: false                    # system fonts: the site loads nothing from the internet
  features:
    - navigation.sections
hooks:
  - workflow/stf/docs_links.py   # links to repository files outside docs/ -> repository paths
markdown_extensions:
  - tables
  - toc:
      permalink: true
validation:
  nav:
    omitted_files: warn          # every page is in the nav
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn              # a link to a missing page or file
    anchors: warn                # a link to a missing heading
    absolute_links: warn
    unrecognized_links: warn
# In the order a newcomer reads: the overview, the stages in the order data flow through them
# (micro-scale, cross-check, fit, plate), the figures, the published results, then running it.
nav:
  - Home: index.md
  - Micro-rheology:
      - The lubrication plugin: plugin.md
      - Periodic cell: periodic-cell.md
      - The repulsion: repulsion.md
      - The thickening onset: onset.md
      - Convergence matrix: convergence.md
      - Oscillatory shear: oscillatory.md
      - Drag, stress, gaps, overlaps: micro-drag-and-stress.md
      - Cone-plate cell: cone-plate-cell.md
      - What the cone-plate measures: micro-cone-plate.md
      - Couette cell with rough walls: couette-cell.md
  - Cross-check:
      - YADE cross-check: yade-crosscheck.md
      - Method, mapping, results: crosscheck.md
  - Fit:
      - Viscosity law fit: viscosity-fit.md
  - Plate:
      - Plate model: plate-model.md
      - Plate numerics: plate-numerics.md
      - Plate physics: plate-physics.md
  - Figures: figures.md
  - Published results:
      - The study: results/study/README.md
      - Cross-check with a frictional network: results/crosscheck_network/README.md
      - The stress controller on an S-curve: results/dst/README.md
      - The oscillatory grid and the plate on it: results/oscillatory/README.md
      - Oscillatory G' against contact stiffness: results/oscillatory_stiffness/README.md
  - Running:
      - Configuration: configuration.md
      - Performance: performance.md
      - On a cluster: cluster.md
      - Tests: tests.md
