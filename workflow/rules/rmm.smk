# Rules of the rmm stage.
