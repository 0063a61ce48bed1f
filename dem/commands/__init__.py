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


def explicit_only(args, solver_key, table, zero_ok=("alpha", "beta_visc", "start_fraction")):
    """Raise ConfigError for an option of the explicit engine given with ``--solver quasi-static``; fill its
    default for the explicit solver otherwise. table: option name -> (explicit default, what it is);
    solver_key: the config key that chose the solver, named in the message; zero_ok: options whose 0 means
    "none" (a damping of 0 is what the quasi-static solver assumes)."""
    from dem.errors import ConfigError

    for key, (default, what) in table.items():
        v = getattr(args, key)
        if args.solver == "quasi-static":
            if v is not None and not (key in zero_ok and v == 0):
                raise ConfigError(f"--{key.replace('_', '-')} = {v!r} ({what}) with {solver_key} = quasi_static "
                                  f"(--solver quasi-static): the quasi-static solver has no time; only the "
                                  f"explicit solver (--solver explicit) supports it")
        elif v is None:
            setattr(args, key, default)
