"""Running LAMMPS: the launcher and its one-line errors (``lammps``), the venv's executables
(``paths``), and the run logic every shear geometry shares (``shared``: contact statistics,
sampling, scratch-then-rename output folders, the initial rate of a stress-controlled run)."""
