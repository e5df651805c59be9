"""Rheology of the suspension: viscosity laws, their fit to the micro tables, the law JSON.

Modules, one job each:

- :mod:`rheology.models`: the formulas (one-curve laws eta(gd); the Wyart-Cates law
  eta_r(sigma, phi) and its inversion to a rate law);
- :mod:`rheology.law`: the law JSON as a callable eta(gd) (:func:`rheology.law.load_law`, what
  the plate model reads);
- :mod:`rheology.data`: reading and selecting the micro tables' rows;
- :mod:`rheology.setups`: internal coordinates, bounds and starts of every law;
- :mod:`rheology.fitting`: weighted least squares, covariance and scores;
- :mod:`rheology.check`: does a law follow its data; the branch of an S-shaped curve; ``auto``;
- :mod:`rheology.export`: the law JSON and the models table;
- :mod:`rheology.cli`: the pipeline and the ``stf-fit`` command.

Nothing here imports ``stf`` or knows about Snakemake.
"""
