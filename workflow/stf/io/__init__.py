"""Reading and writing LAMMPS files: data files, ``dump custom``/``dump local`` frames,
``fix ave/time`` series (``stf.io.lammps``)."""
