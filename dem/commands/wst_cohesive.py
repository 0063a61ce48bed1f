"""The run command of the cohesive wedge-splitting and direct tension tests (thesis Chapter 4, Sections 4.3.2,
4.4, 4.5).

  python -m dem wst-cohesive --packing P.h5 [--test wst|dtt] [geometry] [materials] [--v-h V | --solver S] --out RUN.nc

The commands that read the runs (mean curve, checks, AC calibration): dem.commands.wst_cohesive_aggregate.
Every curve file holds F_h [N], delta_h [m] (and F_v [N] for the WST) along dimension ``step`` with the
attributes H, a, w_i, t, W [m] (the contract with the interface model, dem.analysis.interface_model). The
analysis is dem.analysis.wst_cohesive (curves, checks, AC calibration), dem.analysis.wst_cohesive_run (a run's
dataset). The figures: dem.commands.wst_cohesive_figures.

Materials. The asphalt concrete (AC) is given by its contact parameters (``--ac-e-cmod``, ``--ac-k-ratio``,
``--ac-sigma``, ``--ac-g-c``) or by a JSON file of them (``--ac-contact``, written by
``wst-cohesive-calibrate`` from material properties). The interface band (4.4.4): ``--int-E`` is the
band's Young's modulus E_int [Pa], converted to E_cmod with the elastic fit (eq 3.12) at the interface's
k_ratio (``--int-k-ratio``, thesis 4.4.2.1: 1); ``--int-sigma`` and ``--int-g-c`` are the contact strength
sigma_n = sigma_s [Pa] and contact energy G_c [N/m] (the thesis's "contact of interface" values of
Tables 4.1-4.4, the DEM inputs that the IM outputs are compared with).
"""
from __future__ import annotations

import math
import sys

from dem.commands import add_damping_arguments, explicit_only, require_positive

#: the options only the explicit engine has (time, rate, servo, damping, records): name -> (default, why)
EXPLICIT_ONLY = {"v_h": (1e-3, "an opening rate"), "eta": (0.5, "the servo of eq 4.15"),
                 "servo_every": (1, "the servo of eq 4.15"), "servo_k": ("active", "the servo of eq 4.15"),
                 "ramp_steps": (2000, "a ramp of the opening rate"),
                 "ramp_opening": (None, "a ramp of the opening rate"),
                 "alpha": (0.7, "velocity-dependent local damping"),
                 "beta_visc": (0.0, "velocity-dependent contact dashpots"), "max_steps": (20_000_000, "time steps"),
                 "record_every": (200, "time-step records"), "profile_bins": (0, "the crack plane's forces per record")}
#: the config keys that choose a wst-cohesive run's solver, named in its errors
SOLVER_KEYS = ("wst_interface.solver, wst_interface.dtt.solver, wst_cohesive.size_check.solver or "
               "wst_cohesive.ac_calibration.dtt_solver / wst_solver")


# ------------------------------------------------------------------------------------------------ run
def _explicit(name, text):
    """The help of an explicit-only option, its default from EXPLICIT_ONLY."""
    default = EXPLICIT_ONLY[name][0]
    return f"explicit: {text}" + ("" if default is None else f" (default {default})")


def add_run_arguments(p):
    from dem.experiments.wst_cohesive import DEFAULT_PLATE_MU, PLATE_ROTATIONS, SERVO_K, WEDGE_HALF_ANGLE
    from dem.laws.cohesive import DEFAULT_ENERGY_WIDTH, ENERGY_WIDTHS
    from dem.specimens.wst_interface import DTT_GRIPS, PLATE_CONTACTS, InterfaceGeometry

    d = InterfaceGeometry()
    p.add_argument("--packing", required=True)
    p.add_argument("--test", choices=("wst", "dtt"), default="wst")
    p.add_argument("--grip", choices=DTT_GRIPS, default="mid",
                   help="DTT loading: mid-height pins (mid), one particle per face at mid-height (point), faces")
    p.add_argument("--width", type=float, default=None, help="W [m] (default: the packing's)")
    p.add_argument("--height", type=float, default=None, help="H [m] (default: the packing's)")
    p.add_argument("--crack-length", type=float, default=d.crack_length, help="a from the top face [m]")
    p.add_argument("--w-i", type=float, default=d.w_i, help="interface half-thickness [m] (0: no interface)")
    p.add_argument("--groove-width", type=float, default=d.groove_width)
    p.add_argument("--groove-depth", type=float, default=d.groove_depth)
    p.add_argument("--support-width", type=float, default=d.support_width)
    p.add_argument("--pin-height", type=float, default=d.pin_height)
    p.add_argument("--interface-rule", choices=("both", "either"), default=d.interface_rule)
    p.add_argument("--plate-contact", choices=PLATE_CONTACTS, default=d.plate_contact,
                   help="WST plates: unbonded, pushing through frictional contacts (PFC walls), or bonded")
    p.add_argument("--plate-rotation", choices=PLATE_ROTATIONS, default="held",
                   help="WST plates: rotation held (the thesis's walls) or free about each plate's centroid (a "
                        "hinge: the plate passes a force and no couple; a diagnostic, not in the thesis)")
    p.add_argument("--ac-contact", default=None, help="JSON of the AC contact parameters (wst-cohesive-calibrate)")
    p.add_argument("--ac-elastic", default=None, help="calibration.json (python -m dem calibrate): AC E_cmod, k_ratio")
    p.add_argument("--ac-e-cmod", type=float, default=None, help="AC contact modulus [Pa]")
    p.add_argument("--ac-k-ratio", type=float, default=None)
    p.add_argument("--ac-sigma", type=float, default=None, help="AC contact strength sigma_n = sigma_s [Pa]")
    p.add_argument("--ac-g-c", type=float, default=None, help="AC contact energy release rate G_c [N/m]")
    p.add_argument("--mu", type=float, default=0.5,
                   help="friction coefficient of the cohesive contacts once ruptured (law (a)) and of the contacts "
                        "detection creates; the thesis is silent (docs/cohesive.md)")
    p.add_argument("--plate-mu", type=float, default=DEFAULT_PLATE_MU,
                   help="friction coefficient between the WST's loading plates and the specimen (default: 0, the "
                        "thesis's PFC walls; docs/cohesive.md)")
    p.add_argument("--int-mu", type=float, default=None,
                   help="the same for the interface band's contacts (default: --mu; a diagnostic)")
    p.add_argument("--int-E", type=float, default=None, help="interface Young's modulus E_int [Pa]")
    p.add_argument("--int-k-ratio", type=float, default=1.0)
    p.add_argument("--int-sigma", type=float, default=None, help="interface contact strength [Pa]")
    p.add_argument("--int-g-c", type=float, default=None, help="interface contact G_c [N/m]")
    p.add_argument("--fit", default=None, help="elastic fit.json (E/E_cmod of eq 3.12) for --int-E")
    p.add_argument("--thesis-fit", action="store_true", help="use the thesis's eq 3.12 for --int-E")
    p.add_argument("--energy-width", choices=tuple(ENERGY_WIDTHS), default=DEFAULT_ENERGY_WIDTH,
                   help="the section of eq 4.13: U_c = G_c t min(R_i, R_j) (radius, as printed) or "
                        "G_c 2 t min(R_i, R_j) (diameter, the section of eq 4.11); dem.laws.cohesive")
    p.add_argument("--v-h", type=float, default=None, help=_explicit("v_h", "opening rate [m/s]"))
    p.add_argument("--eta", type=float, default=None, help=_explicit("eta", "servo factor of eq 4.15"))
    p.add_argument("--wedge-angle-deg", type=float, default=math.degrees(2.0 * WEDGE_HALF_ANGLE),
                   help="full wedge angle phi [deg]: the servo of eq 4.15 keeps F_v / F_h = tan(phi / 2) "
                        "(config interface_model.wedge_angle_deg, which the IM reads too)")
    p.add_argument("--servo-every", type=int, default=None,
                   help=_explicit("servo_every", "steps between servo updates"))
    p.add_argument("--servo-k", choices=SERVO_K, default=None,
                   help=_explicit("servo_k", "k_n of eq 4.15: the plate's current contact stiffness (PFC's wall "
                                  "servo), one plate contact's, or the sum over its initial contacts"))
    p.add_argument("--ramp-steps", type=int, default=None,
                   help=_explicit("ramp_steps", "steps over which the opening rate ramps up"))
    p.add_argument("--ramp-opening", type=float, default=None,
                   help=_explicit("ramp_opening", "ramp up until the opening reaches this [m] (overrides "
                                  "--ramp-steps)"))
    add_damping_arguments(p)
    p.set_defaults(alpha=None, beta_visc=None)   # explicit defaults 0.7 and 0 (EXPLICIT_ONLY)
    p.add_argument("--stop-fraction", type=float, default=0.02, help="stop when F_h < this x F_h,max")
    p.add_argument("--stop-opening-factor", type=float, default=None,
                   help="stop when delta_h reaches this (> 1) x the opening at F_h,max (after a rupture)")
    p.add_argument("--window-force-fraction", type=float, default=None,
                   help="the --stop-opening-factor rule waits also until F_h <= this (0 < f < 1) x F_h,max: the "
                        "window then holds the softening branch down to that fraction of the peak")
    p.add_argument("--delta-max", type=float, default=None, help="largest opening [m] (default 5 %% of H - a)")
    p.add_argument("--max-steps", type=int, default=None, help=_explicit("max_steps", "largest number of time steps"))
    p.add_argument("--record-every", type=int, default=None, help=_explicit("record_every", "steps between records"))
    p.add_argument("--profile-bins", type=int, default=None,
                   help=_explicit("profile_bins", "record the horizontal force carried across the crack plane in "
                                  "this many bins of height, bottom face to crack tip, at every record (variable "
                                  "F_plane; 0: off)"))
    p.add_argument("--save-states-every", type=int, default=None, metavar="N",
                   help="also save the state (positions, contacts, forces, damage, broken flags) every N records "
                        "(explicit) or events (quasi-static); default: the peak and the end (python -m dem "
                        "export-vtk, docs/paraview.md)")
    p.add_argument("--solver", choices=("explicit", "quasi-static"), default="explicit", help="explicit (the "
                   "reference) or quasi-static (no time; the WST with frictionless held plates, the DTT; "
                   "docs/quasi_static.md)")
    p.add_argument("--n-teeth", type=int, default=None, help="quasi-static: saw teeth per contact (default 64)")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--out", required=True)


def _ac_material(args):
    from dem.errors import ConfigError
    from dem.experiments.wst_cohesive import CohesiveMaterial
    from dem.io import read_json

    if args.ac_contact:
        d = read_json(args.ac_contact, "--ac-contact", numbers=("e_cmod", "k_ratio", "sigma_n", "sigma_s", "g_c"))
        width = d.get("energy_width", "radius")
        if width != args.energy_width:
            raise ConfigError(f"--ac-contact {args.ac_contact!r} was calibrated with energy_width = {width!r}; "
                              f"this run has --energy-width {args.energy_width!r} (the G_c of one section "
                              "read in the other would be off by 2)")
        return CohesiveMaterial(float(d["e_cmod"]), float(d["k_ratio"]), float(d["sigma_n"]), float(d["sigma_s"]),
                                float(d["g_c"]), args.mu)
    if args.ac_elastic:
        d = read_json(args.ac_elastic, "--ac-elastic (python -m dem calibrate)", numbers=("e_cmod", "k_ratio"))
        args.ac_e_cmod, args.ac_k_ratio = float(d["e_cmod"]), float(d["k_ratio"])
    missing = [k for k in ("ac_e_cmod", "ac_k_ratio", "ac_sigma", "ac_g_c") if getattr(args, k) is None]
    if missing:
        raise ConfigError(f"give --ac-contact or all of --ac-e-cmod, --ac-k-ratio, --ac-sigma, --ac-g-c "
                          f"(missing: {', '.join('--' + m.replace('_', '-') for m in missing)})")
    return CohesiveMaterial(args.ac_e_cmod, args.ac_k_ratio, args.ac_sigma, args.ac_sigma, args.ac_g_c, args.mu)


def _eq312_coefficients(args) -> dict:
    """The coefficients of eq 3.12 for --int-E: the fit.json of --fit or the thesis's (--thesis-fit)."""
    from dem.analysis.elastic import THESIS
    from dem.calibration import load_fit
    from dem.errors import ConfigError

    if args.thesis_fit:
        return THESIS
    if args.fit is not None:
        return load_fit(args.fit)
    raise ConfigError("--int-E needs --fit <fit.json> or --thesis-fit (E_int -> E_cmod by eq 3.12)")


def _interface_material(args):
    from dem.analysis.wst_cohesive import e_over_ecmod
    from dem.errors import ConfigError
    from dem.experiments.wst_cohesive import CohesiveMaterial

    if args.w_i == 0:
        return None, None
    missing = [k for k in ("int_E", "int_sigma", "int_g_c") if getattr(args, k) is None]
    if missing:
        raise ConfigError(f"--w-i > 0 needs --int-E, --int-sigma and --int-g-c (missing: "
                          f"{', '.join('--' + m.replace('_', '-') for m in missing)})")
    require_positive(args, "int_E", "int_k_ratio", "int_sigma", "int_g_c")
    ratio = e_over_ecmod(args.int_k_ratio, _eq312_coefficients(args))
    mu = args.mu if args.int_mu is None else args.int_mu
    return CohesiveMaterial(args.int_E / ratio, args.int_k_ratio, args.int_sigma, args.int_sigma, args.int_g_c,
                            mu), ratio


def _finish(args, pk, ds):
    """Provenance (the run's arguments, the packing's seed) and the atomic write of the run's dataset."""
    from dem.io import write_netcdf
    from dem.provenance import provenance

    seed = int(pk.params.get("seed", pk.stats.get("seed", -1)))
    cfg = {k: v for k, v in vars(args).items() if not k.startswith("_")}
    ds.attrs.update(provenance(cfg, seed=seed))
    write_netcdf(ds, args.out)


def run_main(args) -> int:
    from dem.analysis.wst_cohesive_run import run_dataset
    from dem.errors import ConfigError
    from dem.experiments.wst_cohesive import run_cohesive
    from dem.packing import load_packing
    from dem.specimens.wst_interface import InterfaceGeometry, build_dtt, build_wst_interface

    explicit_only(args, SOLVER_KEYS, EXPLICIT_ONLY, zero_ok=("alpha", "beta_visc", "profile_bins"))
    if args.solver == "explicit":
        require_positive(args, "v_h", "eta", "record_every", "max_steps")
    if args.w_i < 0:
        raise ConfigError(f"--w-i = {args.w_i!r} m; it must be >= 0")
    if not 0 < args.wedge_angle_deg < 180:
        raise ConfigError(f"--wedge-angle-deg = {args.wedge_angle_deg!r}; allowed: 0 < phi < 180 deg")
    ac = _ac_material(args)
    itf, ratio = _interface_material(args)
    pk = load_packing(args.packing)
    g = InterfaceGeometry(width=args.width or pk.width, height=args.height or pk.height,
                          crack_length=args.crack_length, w_i=args.w_i, groove_width=args.groove_width,
                          groove_depth=args.groove_depth, support_width=args.support_width,
                          interface_rule=args.interface_rule, pin_height=args.pin_height,
                          plate_contact=args.plate_contact)
    spec = build_wst_interface(pk.particles, g) if args.test == "wst" else build_dtt(pk.particles, g, grip=args.grip)
    half = 0.5 * math.radians(args.wedge_angle_deg)
    if args.solver == "quasi-static":
        from dem.analysis.wst_cohesive_run_quasi_static import quasi_static_run

        ds, s = quasi_static_run(spec, g, ac, itf, ratio, test=args.test, grip=args.grip,
                                 stop_fraction=args.stop_fraction,
                                 delta_max=args.delta_max, energy_width=args.energy_width, wedge_half_angle=half,
                                 plate_rotation=args.plate_rotation, plate_mu=args.plate_mu, n_teeth=args.n_teeth,
                                 int_E=args.int_E, stop_opening_factor=args.stop_opening_factor,
                                 window_force_fraction=args.window_force_fraction,
                                 save_states_every=args.save_states_every)
        _finish(args, pk, ds)
        print(f"{args.test} (quasi-static): F_max = {s['f_max']:.4g} N  G_IC = {s['G_IC']:.4g} N/m  events = "
              f"{ds.attrs['n_events']}", file=sys.stderr)
        return 0
    res = run_cohesive(spec, ac, itf, test=args.test, v_h=args.v_h, eta=args.eta, servo_every=args.servo_every,
                       servo_k=args.servo_k, ramp_steps=args.ramp_steps, ramp_opening=args.ramp_opening,
                       alpha=args.alpha, beta_visc=args.beta_visc, record_every=args.record_every,
                       stop_fraction=args.stop_fraction, stop_opening_factor=args.stop_opening_factor,
                       window_force_fraction=args.window_force_fraction, delta_max=args.delta_max,
                       max_steps=args.max_steps, progress=False if args.quiet else None,
                       energy_width=args.energy_width, profile_bins=args.profile_bins,
                       plate_rotation=args.plate_rotation, plate_mu=args.plate_mu,
                       save_states_every=args.save_states_every, wedge_half_angle=half)
    ds, s = run_dataset(res, spec, g, ac, itf, ratio, test=args.test, grip=args.grip, v_h=args.v_h,
                        servo_k=args.servo_k, plate_rotation=args.plate_rotation, energy_width=args.energy_width,
                        int_E=args.int_E)
    ds.attrs["solver"] = "explicit"
    _finish(args, pk, ds)
    print(f"{args.test}: F_max = {s['f_max']:.4g} N  G_IC = {s['G_IC']:.4g} N/m  Fv/Fh in [{s['fv_over_fh_min']:.4f}, "
          f"{s['fv_over_fh_max']:.4f}]  steps = {res.n_steps}  wall = {res.wall_s:.1f} s", file=sys.stderr)
    return 0
