"""YADE cross-check helpers: neutral packing files, parameter files, pair law, agreement table.

The YADE scripts in ``workflow/yade/`` run on Debian's system Python and may only read
plain CSV/JSON; this module (project environment) writes those files from the packing
stage's LAMMPS data file and from the validated config, and turns the results of both
engines into ``results/crosscheck/crosscheck.csv``.

YADE's implicit lubrication law (Chevremont, Chareyre & Bodiguel, Phys. Rev. Fluids 4,
064302, 2019) needs a strictly positive gap for every pair it starts with; the LAMMPS
packing has touching pairs (gap ~ 0), so :func:`relax_packing` pushes every surface pair
to a gap of at least ``min_gap`` while the radii, the box and hence phi stay unchanged.
"""
