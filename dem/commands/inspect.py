"""``python -m dem inspect FILE [--json]``: statistics of a packing file, computed from its arrays.

Contacts, coordination, h_r (eq 3.6), floaters and porosity are recomputed from x, y, r and the box;
the seed and the generation parameters are read from the attributes.
"""
from __future__ import annotations

import json
from pathlib import Path

from dem.errors import ConfigError


def add_arguments(parser):
    parser.add_argument("path", help="packing HDF5 file (from `python -m dem pack`)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def inspect_packing(path) -> dict:
    """Statistics of the packing file at ``path`` recomputed from its arrays (see packing_statistics)."""
    from dem.packing import load_packing, packing_statistics

    if not Path(path).is_file():
        raise ConfigError(f"packing file {str(path)!r} does not exist")
    pk = load_packing(path)
    prm = pk.params
    p = pk.particles
    stats = packing_statistics(p.x, p.y, p.r, pk.width, pk.height, thickness=p.thickness,
                               count_wall_contacts=bool(prm.get("count_wall_contacts", True)),
                               min_contacts=int(prm.get("min_contacts", 3)))
    stats["seed"] = pk.stats.get("seed", prm.get("seed"))
    stats["width"] = pk.width
    stats["height"] = pk.height
    stats["file"] = str(path)
    return stats


def main(args) -> int:
    stats = inspect_packing(args.path)
    if args.json:
        print(json.dumps(stats, sort_keys=True))
    else:
        for k in sorted(stats):
            print(f"{k:20s} {stats[k]}")
    return 0
