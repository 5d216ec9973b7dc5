"""Root conftest: the litproof pytest plugin is loaded through its entry point."""
