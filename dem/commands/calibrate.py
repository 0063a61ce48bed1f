"""``python -m dem calibrate --E PA --nu NU [--tensile-strength PA --G-IC N_PER_M] [--fit F | --thesis]
[--ac-fit A] [--out calibration.json] [--json]``.

Maps material properties to contact parameters (:mod:`dem.calibration`): (E [Pa], nu [-]) -> (E_cmod [Pa],
k_ratio [-]) by inverting eq 3.11-3.12 with our fit (default ``results/elastic/fit.json``, written by the
elastic campaign) or the thesis's coefficients; with ``--tensile-strength`` and ``--G-IC`` also
(Sigma^t [Pa], G_IC [N/m]) -> (sigma_n = sigma_s [Pa], G_c [N/m]) by the ratios of the AC calibration of
thesis 4.4.2.1 (default ``results/wst_cohesive/ac_contact.json``, written by ``wst-cohesive-calibrate``).
The output file is one a cohesive run reads (``python -m dem wst-cohesive --ac-contact``).

A value outside its reach (a negative E, nu >= 0.5, a nu or a Sigma^t beyond the fits' reach) ends with
a message naming it and the reachable range, exit code 2, and no file written. Within the 5 % extension
of the elastic fit's k_ratio range the result is written and flagged ``extrapolated``.
"""
from __future__ import annotations

import json
import sys

from dem.calibration import DEFAULT_AC_REACH, DEFAULT_MAX_EXTRAPOLATION, calibrate, calibrate_material
from dem.errors import ConfigError

DEFAULT_FIT = "results/elastic/fit.json"
DEFAULT_AC_FIT = "results/wst_cohesive/ac_contact.json"


def add_arguments(parser):
    parser.add_argument("--E", type=float, required=True, dest="E", help="target Young's modulus [Pa]")
    parser.add_argument("--nu", type=float, required=True, help="target Poisson's ratio [-]")
    parser.add_argument("--tensile-strength", type=float, default=None, dest="tensile_strength",
                        help="target tensile strength Sigma^t [Pa] (with --G-IC)")
    parser.add_argument("--G-IC", type=float, default=None, dest="G_IC",
                        help="target energy release rate G_IC [N/m] (with --tensile-strength)")
    src = parser.add_mutually_exclusive_group()
    src.add_argument("--fit", default=None, help=f"fit.json of python -m dem elastic-fit (default {DEFAULT_FIT})")
    src.add_argument("--thesis", action="store_true", help="use the thesis's coefficients (eq 3.11-3.12)")
    parser.add_argument("--ac-fit", default=DEFAULT_AC_FIT,
                        help=f"ac_contact.json of python -m dem wst-cohesive-calibrate (default {DEFAULT_AC_FIT})")
    parser.add_argument("--max-extrapolation", type=float, default=DEFAULT_MAX_EXTRAPOLATION,
                        help="relative extension allowed beyond the fitted k_ratio range (default 0.05)")
    parser.add_argument("--ac-reach", type=float, default=DEFAULT_AC_REACH,
                        help="allowed factor beyond the contact brittleness E_cmod G_c/sigma^2 span of the AC "
                             "calibration, its reference to its own target (default 2)")
    parser.add_argument("--out", default=None, help="write the contact parameters and provenance (JSON)")
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def main(args) -> int:
    from dem.io import write_json
    from dem.provenance import provenance

    fit = None if args.thesis else (args.fit or DEFAULT_FIT)
    strength = (args.tensile_strength, args.G_IC)
    if (strength[0] is None) != (strength[1] is None):
        missing = "--G-IC" if strength[1] is None else "--tensile-strength"
        raise ConfigError(f"--tensile-strength and --G-IC go together (missing: {missing})")
    if strength[0] is None:
        out = calibrate(args.E, args.nu, fit, thesis=args.thesis,
                        max_extrapolation=args.max_extrapolation).to_dict()
    else:
        out = calibrate_material(args.E, args.nu, *strength, fit, args.ac_fit, thesis=args.thesis,
                                 max_extrapolation=args.max_extrapolation, ac_reach=args.ac_reach)
    if out["extrapolated"]:
        print(f"warning: k_ratio = {out['k_ratio']:.4g} lies outside the fitted range "
              f"{out['k_ratio_range'][0]:g}-{out['k_ratio_range'][1]:g} (extrapolated)", file=sys.stderr)
    if args.out:
        cfg = {k: v for k, v in vars(args).items() if not k.startswith("_")}
        write_json(args.out, {**out, "provenance": provenance(cfg)})
    if args.json:
        print(json.dumps(out, sort_keys=True))
    elif not args.out:
        text = f"E_cmod = {out['e_cmod']:.6g} Pa, k_ratio = {out['k_ratio']:.6g}"
        if "g_c" in out:
            text += f", sigma = {out['sigma_n']:.6g} Pa, G_c = {out['g_c']:.6g} N/m"
        print(f"{text}  (E = {args.E:g} Pa, nu = {args.nu:g}; {out['source']})")
    return 0
