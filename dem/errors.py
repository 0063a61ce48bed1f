"""Errors a user can act on: each names the key, the value and what is allowed."""


class ConfigError(ValueError):
    """Bad input (a config key, a CLI argument): the CLI turns it into exit code 2."""


class DivergenceError(RuntimeError):
    """An explicit run became unstable (time step too large, NaN, runaway kinetic energy)."""
