"""The workflow's side of the plate model: the run cases built from the config (``cases``),
the law-uncertainty bands (``uncertainty``) and the summary the README quotes (``summary``);
the solver itself is the standalone ``rmm`` package."""
