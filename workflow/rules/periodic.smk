# Rules of the periodic stage.
