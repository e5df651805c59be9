"""Helpers shared by the workflow's rules: paths, LAMMPS runner, units, analysis, fits."""
