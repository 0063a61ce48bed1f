"""``python -m dem calibrate --E 11e9 --nu 0.34 [--fit fit.json | --thesis] [--json]``.

Maps target material properties (E [Pa], nu [-]) to contact parameters (E_cmod [Pa], k_ratio [-]) by
inverting eq 3.11-3.12 with our fit (default ``results/elastic/fit.json``) or the thesis's coefficients
(:mod:`dem.calibration`). A nu outside the fit's reach ends with exit code 2 and the reachable range.
"""
from __future__ import annotations

import json
import sys

from dem.calibration import DEFAULT_MAX_EXTRAPOLATION, calibrate

DEFAULT_FIT = "results/elastic/fit.json"


def add_arguments(parser):
    parser.add_argument("--E", type=float, required=True, dest="E", help="target Young's modulus [Pa]")
    parser.add_argument("--nu", type=float, required=True, help="target Poisson's ratio [-]")
    src = parser.add_mutually_exclusive_group()
    src.add_argument("--fit", default=None, help=f"fit.json of python -m dem elastic-fit (default {DEFAULT_FIT})")
    src.add_argument("--thesis", action="store_true", help="use the thesis's coefficients (eq 3.11-3.12)")
    parser.add_argument("--max-extrapolation", type=float, default=DEFAULT_MAX_EXTRAPOLATION,
                        help="relative extension allowed beyond the fitted k_ratio range (default 0.05)")
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def main(args) -> int:
    fit = None if args.thesis else (args.fit or DEFAULT_FIT)
    cal = calibrate(args.E, args.nu, fit, thesis=args.thesis, max_extrapolation=args.max_extrapolation)
    if cal.extrapolated:
        print(f"warning: k_ratio = {cal.k_ratio:.4g} lies outside the fitted range {cal.k_ratio_range[0]:g}-"
              f"{cal.k_ratio_range[1]:g} (extrapolated)", file=sys.stderr)
    if args.json:
        print(json.dumps(cal.to_dict(), sort_keys=True))
    else:
        print(f"E_cmod = {cal.e_cmod:.6g} Pa, k_ratio = {cal.k_ratio:.6g}  (E = {cal.E:g} Pa, nu = {cal.nu:g}; "
              f"{cal.source})")
    return 0
