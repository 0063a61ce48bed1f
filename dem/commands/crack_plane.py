"""``python -m dem crack-plane``: the energy a straight crack along the interface WST's crack plane
releases, per unit area and in units of the contact G_c (:mod:`dem.analysis.crack_plane`), for packings.

Example: ``python -m dem crack-plane --packing results/packings/wst_interface/seed1.h5 --out cp.json
--metrics m.json``. The specimen is built exactly as for ``python -m dem wst-cohesive`` (groove, starter
crack, interface band: :func:`dem.specimens.wst_interface.build_wst_interface`).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from dem.errors import ConfigError


def add_arguments(p):
    from dem.laws.cohesive import DEFAULT_ENERGY_WIDTH, ENERGY_WIDTHS
    from dem.specimens.wst_interface import PLATE_CONTACTS, InterfaceGeometry

    d = InterfaceGeometry()
    p.add_argument("--packing", nargs="+", required=True, help="packing HDF5 files (python -m dem pack)")
    p.add_argument("--crack-length", type=float, default=d.crack_length, help="a from the top face [m]")
    p.add_argument("--w-i", type=float, default=d.w_i, help="interface half-thickness [m] (0: homogeneous)")
    p.add_argument("--groove-width", type=float, default=d.groove_width, help="[m]")
    p.add_argument("--groove-depth", type=float, default=d.groove_depth, help="[m]")
    p.add_argument("--support-width", type=float, default=d.support_width, help="[m]")
    p.add_argument("--interface-rule", choices=("both", "either"), default=d.interface_rule)
    p.add_argument("--plate-contact", choices=PLATE_CONTACTS, default=d.plate_contact,
                   help="WST plates: as for wst-cohesive (they do not cross the crack plane, so G_straight does "
                        "not depend on it; n_contacts and Z do)")
    p.add_argument("--energy-width", choices=tuple(ENERGY_WIDTHS), default=DEFAULT_ENERGY_WIDTH,
                   help="the section of eq 4.13 the contact G_c refers to (dem.laws.cohesive): each crossing "
                        "contact releases G_c t min(R_i, R_j) (radius) or twice that (diameter)")
    p.add_argument("--out", required=True, help="JSON: per packing and the mean")
    p.add_argument("--metrics", default=None, help="flat JSON of the metric wst_int.GIC_straight_over_Gc")


def main(args) -> int:
    from dem.analysis.crack_plane import crossing_contacts, straight_crack_release_ratio
    from dem.analysis.wst_cohesive import group_by_radius
    from dem.io import atomic_path
    from dem.laws.cohesive import energy_width_factor
    from dem.packing import load_packing
    from dem.provenance import provenance
    from dem.specimens.wst_interface import InterfaceGeometry, build_wst_interface

    width_factor = energy_width_factor(args.energy_width)
    rows = []
    for path in args.packing:
        if not Path(path).is_file():
            raise ConfigError(f"--packing {path}: no such file")
        pk = load_packing(path)
        p0 = pk.particles
        width = float(np.max(p0.x + p0.r) - np.min(p0.x - p0.r))
        height = float(np.max(p0.y + p0.r) - np.min(p0.y - p0.r))
        g = InterfaceGeometry(width=width, height=height, crack_length=args.crack_length, w_i=args.w_i,
                              groove_width=args.groove_width, groove_depth=args.groove_depth,
                              support_width=args.support_width, interface_rule=args.interface_rule,
                              plate_contact=args.plate_contact)
        s = build_wst_interface(p0, g)
        p = s.particles
        ci, cj = s.pairs
        cross = crossing_contacts(p.x, p.y, ci, cj, 0.5 * width, y_max=s.y_tip)
        rows.append({
            "packing": str(path), "n_particles": int(p.n), "n_contacts": int(ci.size),
            "bonded_coordination": 2.0 * ci.size / p.n, "solid_fraction": float(np.sum(math.pi * p0.r ** 2))
            / (width * height), "n_crossing": int(cross.sum()), "ligament_m": float(s.ligament),
            "n_interface_contacts": int(s.interface_contact.sum()), "mean_radius_m": float(np.mean(p.r)),
            "GIC_straight_over_Gc": width_factor * straight_crack_release_ratio(p.r, ci, cj, cross, s.ligament),
            # the most the band can dissipate: every interface contact ruptured (its U_c), per ligament area,
            # in units of G_c; an IM G_i above it is not the band's fracture (docs/cohesive.md)
            "G_band_capacity_over_Gc": width_factor * straight_crack_release_ratio(p.r, ci, cj, s.interface_contact,
                                                                                  s.ligament)})
    mean = float(np.mean([r["GIC_straight_over_Gc"] for r in rows]))
    capacity = float(np.mean([r["G_band_capacity_over_Gc"] for r in rows]))
    # packings of several mean radii (the size check of 4.3.2): the mean per nominal radius
    groups = group_by_radius(rows, lambda r: r["mean_radius_m"])
    by_radius = [{"mean_radius_m": rad, "n_packings": len(g),
                  "GIC_straight_over_Gc": float(np.mean([r["GIC_straight_over_Gc"] for r in g])),
                  "n_crossing": float(np.mean([r["n_crossing"] for r in g])),
                  "bonded_coordination": float(np.mean([r["bonded_coordination"] for r in g]))}
                 for rad, g in groups.items()]
    out = {"runs": rows, "GIC_straight_over_Gc_mean": mean, "G_band_capacity_over_Gc_mean": capacity,
           "by_radius": by_radius, "energy_width": args.energy_width,
           "provenance": provenance({k: v for k, v in vars(args).items() if not k.startswith("_")})}
    with atomic_path(args.out) as tmp:
        tmp.write_text(json.dumps(out, indent=2, sort_keys=True) + "\n")
    if args.metrics:
        with atomic_path(args.metrics) as tmp:
            tmp.write_text(json.dumps({"wst_int.GIC_straight_over_Gc": mean, "wst_int.G_band_capacity_over_Gc":
                                       capacity}, indent=2) + "\n")
    for r in rows:
        print(f"{r['packing']}: G_straight/G_c = {r['GIC_straight_over_Gc']:.3f} ({r['n_crossing']} crossing "
              f"contacts, Z = {r['bonded_coordination']:.2f}), band capacity / G_c = "
              f"{r['G_band_capacity_over_Gc']:.3f}")
    return 0
