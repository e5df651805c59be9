"""The simulated cells: the packing (``packing``), the periodic Lees-Edwards cell (``periodic``,
``periodic_plan``) and the cone-plate rheometer (``cone_plate`` geometry, ``cone_plate_run``)."""
