# Rules of the plugin stage.
