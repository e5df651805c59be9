# Rules of the crosscheck stage.
