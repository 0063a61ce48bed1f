"""Command-line text of a run's arguments and the number tags of its file names (shared by the run matrices)."""
from __future__ import annotations

import shlex


def number_tag(x) -> str:
    """Stable, readable text of a number for file names: 1.0e10 -> '1e+10', 2.5 -> '2.5', 0.003 -> '0.003'."""
    return f"{float(x):g}"


def cli_args(mapping: dict) -> str:
    """{'e_cmod': 1e10, 'k_ratio': 1.5, 'quiet': True} -> '--e-cmod 10000000000.0 --k-ratio 1.5 --quiet'.

    Keys become flags (underscores as dashes) in the mapping's order; floats are written with repr (round-trip
    exact), True gives a bare flag, False and None are omitted, anything else is shell-quoted text.
    """
    out = []
    for key, value in mapping.items():
        flag = "--" + key.replace("_", "-")
        if value is None or value is False:
            continue
        if value is True:
            out.append(flag)
        else:
            out.append(f"{flag} {shlex.quote(repr(value) if isinstance(value, float) else str(value))}")
    return " ".join(out)


def packing_path(config: dict, name: str, seed) -> str:
    """results/packings/{name}/seed{seed}.h5 of the packing ``name`` (a key of the config section packings)."""
    from dem.errors import ConfigError

    if name not in config["packings"]:
        raise ConfigError(f"no packing named {name!r} in config key packings (known: {', '.join(config['packings'])})")
    return f"results/packings/{name}/seed{seed}.h5"
