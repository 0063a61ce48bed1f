"""CLI commands, one module each (see dem.cli)."""


def require_positive(args, *keys):
    """Raise ConfigError naming the first CLI option among ``keys`` whose value is not > 0."""
    from dem.errors import ConfigError

    for key in keys:
        v = getattr(args, key)
        if not v > 0:
            raise ConfigError(f"--{key.replace('_', '-')} = {v!r}; it must be > 0")
