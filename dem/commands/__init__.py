"""CLI commands, one module each (see dem.cli)."""
