# Rules of the cone_plate stage.
