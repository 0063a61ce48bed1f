"""``python -m dem pack``: generate a seeded packing (thesis Section 3.3) and write it to HDF5.

Example: ``python -m dem pack --width 0.04 --height 0.04 --rmean 0.001 --seed 1 --out p.h5``.
Any generation key of :data:`dem.packing.DEFAULTS` can be given with ``--set KEY=VALUE`` (repeatable);
an unknown key, a bad value or a box too small for the particles ends with exit code 2 and no file.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

from dem.errors import ConfigError


def add_arguments(parser):
    parser.add_argument("--width", type=float, required=True, help="box width [m]")
    parser.add_argument("--height", type=float, required=True, help="box height [m]")
    parser.add_argument("--rmean", type=float, required=True, help="mean particle radius [m]")
    parser.add_argument("--seed", type=int, required=True, help="random seed (integer >= 0)")
    parser.add_argument("--out", required=True, help="output HDF5 file")
    parser.add_argument("--ratio", type=float, default=None, help="R_max / R_min (default 1.6)")
    parser.add_argument("--target-overlap", type=float, default=None, help="target h_r (default 1e-9)")
    parser.add_argument("--eta", type=float, default=None, help="eq 3.7 factor (default 0.1)")
    parser.add_argument("--tolerance", type=float, default=None, help="eq 3.8 tolerance (default 0.2)")
    parser.add_argument("--thickness", type=float, default=None, help="disk thickness [m] (default 1)")
    parser.add_argument("--rho", type=float, default=None, help="density [kg/m^3] (default 2400)")
    parser.add_argument("--solid-fraction", type=float, default=None,
                        help="initial solid fraction that sets N (default 0.86)")
    parser.add_argument("--n-particles", type=int, default=None, help="number of particles (overrides "
                                                                       "--solid-fraction)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="any other generation key (JSON value), e.g. --set count_wall_contacts=false")
    parser.add_argument("--quiet", action="store_true", help="no progress bar, no summary")


_FLAGS = {"width": "--width", "height": "--height", "r_mean": "--rmean", "seed": "--seed", "ratio": "--ratio",
          "target_overlap": "--target-overlap", "eta": "--eta", "tolerance": "--tolerance",
          "thickness": "--thickness", "rho": "--rho", "solid_fraction": "--solid-fraction",
          "n_particles": "--n-particles", "box": "--width/--height"}


def _parse_set(items) -> dict:
    from dem.packing import DEFAULTS

    out = {}
    for item in items:
        if "=" not in item:
            raise ConfigError(f"--set {item!r}: expected KEY=VALUE")
        key, text = item.split("=", 1)
        key = key.strip().replace("-", "_")
        if key not in DEFAULTS:
            raise ConfigError(f"--set {key}={text}: unknown packing key {key!r}; allowed keys: "
                              f"{', '.join(sorted(DEFAULTS))}")
        try:
            value = json.loads(text)
        except json.JSONDecodeError:
            raise ConfigError(f"--set {key}={text}: value must be JSON (a number, true, false, null)") from None
        out[key] = value
    return out


def main(args) -> int:
    from dem.packing import generate_packing, save_packing

    options = _parse_set(args.set)
    for flag, key in (("ratio", "ratio"), ("target_overlap", "target_overlap"), ("eta", "eta"),
                      ("tolerance", "tolerance"), ("thickness", "thickness"), ("rho", "rho"),
                      ("solid_fraction", "solid_fraction"), ("n_particles", "n_particles")):
        v = getattr(args, flag)
        if v is not None:
            options[key] = v
    out = Path(args.out)
    if out.exists() and out.is_dir():
        raise ConfigError(f"--out {args.out!r} is a directory; give a file name")
    try:
        packing = generate_packing(args.width, args.height, args.rmean, args.seed,
                                   progress=False if args.quiet else None, **options)
    except ConfigError as e:
        msg = str(e)
        key = msg.split(" ", 1)[0]
        if key in _FLAGS:  # name the command-line flag as well as the key
            msg = f"{_FLAGS[key]}: {msg}"
        raise ConfigError(msg) from None
    save_packing(packing, out)
    if not args.quiet:
        s = packing.stats
        print(f"wrote {out}: {s['n_particles']} particles, h_r = {s['overlap_ratio']:.3e}, "
              f"{s['n_floaters']} floaters, porosity {s['porosity']:.4f}, coordination "
              f"{s['mean_coordination']:.3f}, {s['wall_time_s']:.1f} s", file=sys.stderr)
    return 0
