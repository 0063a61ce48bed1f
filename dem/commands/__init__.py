"""CLI commands, one module each (see dem.cli)."""


def add_damping_arguments(p):
    """--alpha and --beta-visc of every explicit rupture command (thesis Section 3.2, Appendix A.2)."""
    p.add_argument("--alpha", type=float, default=0.7, help="local damping [-] (thesis: 0.7)")
    p.add_argument("--beta-visc", type=float, default=0.0,
                   help="critical damping ratio of the contact dashpots [-] (thesis eq 3.1-3.2: 0.003; the "
                        "workflow passes engine.beta_visc; default 0: none)")


def require_positive(args, *keys):
    """Raise ConfigError naming the first CLI option among ``keys`` whose value is not > 0."""
    from dem.errors import ConfigError

    for key in keys:
        v = getattr(args, key)
        if not v > 0:
            raise ConfigError(f"--{key.replace('_', '-')} = {v!r}; it must be > 0")
