"""Cohesive wedge-splitting and direct tension tests (thesis Chapter 4, Sections 4.3.2, 4.4, 4.5).

  python -m dem wst-cohesive --packing P.h5 [--test wst|dtt] [--grip mid|point|edges] [geometry] [materials]
                             [--v-h V] --out RUN.nc
  python -m dem wst-cohesive-mean --out mean_curve.nc --metrics point.json RUN.nc ...
  python -m dem wst-cohesive-checks --rate RUN.nc ... --size RUN.nc ... --out checks.nc --metrics m.json
  python -m dem wst-cohesive-calibrate --dtt RUN.nc ... --wst RUN.nc ... --target-sigma S --target-gic G
                                       --out ac_contact.json
  python -m dem wst-cohesive-figures --outdir DIR [--rate ...] [--size ...] [--curves ...] [--dtt ...]

Every curve file holds F_h [N], delta_h [m] (and F_v [N] for the WST) along dimension ``step`` with the
attributes H, a, w_i, t, W [m] (the contract with the interface model, dem.analysis.interface_model).

Materials. The asphalt concrete (AC) is given by its contact parameters (``--ac-e-cmod``, ``--ac-k-ratio``,
``--ac-sigma``, ``--ac-g-c``) or by a JSON file of them (``--ac-contact``, written by
``wst-cohesive-calibrate`` from material properties). The interface band (4.4.4): ``--int-E`` is the
band's Young's modulus E_int [Pa], converted to E_cmod with the elastic fit (eq 3.12) at the interface's
k_ratio (``--int-k-ratio``, thesis 4.4.2.1: 1); ``--int-sigma`` and ``--int-g-c`` are the contact strength
sigma_n = sigma_s [Pa] and contact energy G_c [N/m] (the thesis's "contact of interface" values of
Tables 4.1-4.4, the DEM inputs that the IM outputs are compared with).
"""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np

from dem.commands import add_damping_arguments, require_positive

TAN7 = math.tan(math.radians(7.0))
#: records with F_h below this fraction of F_h,max are left out of the F_v/F_h band (0/0 at the start and
#: in the tail of the test)
BAND_MIN_FRACTION = 0.05


# ------------------------------------------------------------------------------------------------ run
def add_run_arguments(p):
    from dem.experiments.wst_cohesive import DEFAULT_PLATE_MU, PLATE_ROTATIONS, SERVO_K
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
    p.add_argument("--v-h", type=float, default=1e-3, help="opening rate [m/s]")
    p.add_argument("--eta", type=float, default=0.5, help="servo factor of eq 4.15")
    p.add_argument("--servo-every", type=int, default=1, help="steps between servo updates")
    p.add_argument("--servo-k", choices=SERVO_K, default="active",
                   help="k_n of eq 4.15: the plate's current contact stiffness (PFC's wall servo), one plate "
                        "contact's, or the sum over its initial contacts")
    p.add_argument("--ramp-steps", type=int, default=2000, help="steps over which the opening rate ramps up")
    p.add_argument("--ramp-opening", type=float, default=None,
                   help="ramp up until the opening reaches this [m] (overrides --ramp-steps)")
    add_damping_arguments(p)
    p.add_argument("--stop-fraction", type=float, default=0.02, help="stop when F_h < this x F_h,max")
    p.add_argument("--stop-opening-factor", type=float, default=None,
                   help="stop when delta_h reaches this (> 1) x the opening at F_h,max (after a rupture)")
    p.add_argument("--window-force-fraction", type=float, default=None,
                   help="the --stop-opening-factor rule waits also until F_h <= this (0 < f < 1) x F_h,max: the "
                        "window then holds the softening branch down to that fraction of the peak")
    p.add_argument("--delta-max", type=float, default=None, help="largest opening [m] (default 5 %% of H - a)")
    p.add_argument("--max-steps", type=int, default=20_000_000)
    p.add_argument("--record-every", type=int, default=200)
    p.add_argument("--profile-bins", type=int, default=0,
                   help="record the horizontal force carried across the crack plane in this many bins of "
                        "height, bottom face to crack tip, at every record (variable F_plane; 0: off)")
    p.add_argument("--save-states-every", type=int, default=None, metavar="N",
                   help="also save the state (positions, contacts, forces, damage, broken flags) every N records; "
                        "default: the peak and the end (python -m dem export-vtk, docs/paraview.md)")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--out", required=True)


def _ac_material(args):
    from dem.errors import ConfigError
    from dem.experiments.wst_cohesive import CohesiveMaterial

    if args.ac_contact:
        path = Path(args.ac_contact)
        if not path.is_file():
            raise ConfigError(f"--ac-contact {args.ac_contact!r}: no such file")
        d = json.loads(path.read_text())
        width = d.get("energy_width", "radius")
        if width != args.energy_width:
            raise ConfigError(f"--ac-contact {args.ac_contact!r} was calibrated with energy_width = {width!r}; "
                              f"this run has --energy-width {args.energy_width!r} (the G_c of one section "
                              "read in the other would be off by 2)")
        try:
            return CohesiveMaterial(float(d["e_cmod"]), float(d["k_ratio"]), float(d["sigma_n"]), float(d["sigma_s"]),
                                    float(d["g_c"]), args.mu)
        except KeyError as e:
            raise ConfigError(f"--ac-contact {args.ac_contact!r}: key {e} missing") from None
    if args.ac_elastic:
        path = Path(args.ac_elastic)
        if not path.is_file():
            raise ConfigError(f"--ac-elastic {args.ac_elastic!r}: no such file (python -m dem calibrate)")
        d = json.loads(path.read_text())
        args.ac_e_cmod, args.ac_k_ratio = float(d["e_cmod"]), float(d["k_ratio"])
    missing = [k for k in ("ac_e_cmod", "ac_k_ratio", "ac_sigma", "ac_g_c") if getattr(args, k) is None]
    if missing:
        raise ConfigError(f"give --ac-contact or all of --ac-e-cmod, --ac-k-ratio, --ac-sigma, --ac-g-c "
                          f"(missing: {', '.join('--' + m.replace('_', '-') for m in missing)})")
    return CohesiveMaterial(args.ac_e_cmod, args.ac_k_ratio, args.ac_sigma, args.ac_sigma, args.ac_g_c, args.mu)


def e_over_ecmod(k_ratio, fit=None, thesis=False) -> float:
    """E / E_cmod = c ln(k_ratio) + d (eq 3.12) from a fit.json or the thesis's coefficients."""
    from dem.analysis.elastic import THESIS
    from dem.calibration import load_fit
    from dem.errors import ConfigError

    if thesis:
        co = THESIS
    elif fit is not None:
        co = load_fit(fit)
    else:
        raise ConfigError("--int-E needs --fit <fit.json> or --thesis-fit (E_int -> E_cmod by eq 3.12)")
    ratio = float(co["e_c"]) * math.log(k_ratio) + float(co["e_d"])
    if not ratio > 0:
        raise ConfigError(f"the fit gives E / E_cmod = {ratio!r} <= 0 at k_ratio = {k_ratio!r}")
    return ratio


def _interface_material(args):
    from dem.errors import ConfigError
    from dem.experiments.wst_cohesive import CohesiveMaterial

    if args.w_i == 0:
        return None, None
    missing = [k for k in ("int_E", "int_sigma", "int_g_c") if getattr(args, k) is None]
    if missing:
        raise ConfigError(f"--w-i > 0 needs --int-E, --int-sigma and --int-g-c (missing: "
                          f"{', '.join('--' + m.replace('_', '-') for m in missing)})")
    require_positive(args, "int_E", "int_k_ratio", "int_sigma", "int_g_c")
    ratio = e_over_ecmod(args.int_k_ratio, args.fit, args.thesis_fit)
    mu = args.mu if args.int_mu is None else args.int_mu
    return CohesiveMaterial(args.int_E / ratio, args.int_k_ratio, args.int_sigma, args.int_sigma, args.int_g_c,
                            mu), ratio


def fv_band(force_h, force_v, min_fraction=BAND_MIN_FRACTION, after_fraction=0.0):
    """(min, max) of F_v / F_h over the records where F_h >= min_fraction x F_h,max, from the first
    record where F_h reaches after_fraction x F_h,max on (0: the whole test)."""
    fh = np.asarray(force_h, float)
    fv = np.asarray(force_v, float)
    fmax = fh.max(initial=0.0)
    keep = fh >= min_fraction * fmax
    if after_fraction > 0 and keep.any():
        first = int(np.argmax(fh >= after_fraction * fmax))
        keep[:first] = False
    if not keep.any():
        return math.nan, math.nan
    r = fv[keep] / fh[keep]
    return float(r.min()), float(r.max())


def run_main(args) -> int:
    import xarray as xr

    from dem.errors import ConfigError
    from dem.experiments.wst_cohesive import energy_budget, released_energy, run_cohesive
    from dem.io import write_netcdf
    from dem.packing import load_packing
    from dem.provenance import provenance
    from dem.specimens.wst_interface import InterfaceGeometry, build_dtt, build_wst_interface
    from dem.states import variables as state_variables

    require_positive(args, "v_h", "eta", "record_every", "max_steps")
    if args.w_i < 0:
        raise ConfigError(f"--w-i = {args.w_i!r} m; it must be >= 0")
    ac = _ac_material(args)
    itf, ratio = _interface_material(args)
    pk = load_packing(args.packing)
    g = InterfaceGeometry(width=args.width or pk.width, height=args.height or pk.height,
                          crack_length=args.crack_length, w_i=args.w_i, groove_width=args.groove_width,
                          groove_depth=args.groove_depth, support_width=args.support_width,
                          interface_rule=args.interface_rule, pin_height=args.pin_height,
                          plate_contact=args.plate_contact)
    if args.test == "wst":
        spec = build_wst_interface(pk.particles, g)
    else:
        spec = build_dtt(pk.particles, g, grip=args.grip)
    res = run_cohesive(spec, ac, itf, test=args.test, v_h=args.v_h, eta=args.eta, servo_every=args.servo_every,
                       servo_k=args.servo_k, ramp_steps=args.ramp_steps,
                       ramp_opening=args.ramp_opening, alpha=args.alpha, beta_visc=args.beta_visc,
                       record_every=args.record_every,
                       stop_fraction=args.stop_fraction, stop_opening_factor=args.stop_opening_factor,
                       window_force_fraction=args.window_force_fraction, delta_max=args.delta_max,
                       max_steps=args.max_steps,
                       progress=False if args.quiet else None, energy_width=args.energy_width,
                       profile_bins=args.profile_bins, plate_rotation=args.plate_rotation, plate_mu=args.plate_mu,
                       save_states_every=args.save_states_every)
    p = res.particles
    t = p.thickness
    energy = released_energy(res.delta_h, res.force_h)
    budget = energy_budget(res)
    g_ic = energy / (spec.ligament * t)
    lo, hi = fv_band(res.force_h, res.force_v) if args.test == "wst" else (math.nan, math.nan)
    lo2, hi2 = fv_band(res.force_h, res.force_v, after_fraction=0.5) if args.test == "wst" else (math.nan, math.nan)
    seed = int(pk.params.get("seed", pk.stats.get("seed", -1)))
    br = res.breaks
    mode = np.array([1 if m == "tension" else 2 for m in br["mode"]], dtype=np.int8)
    data = {
        "fracture_energy": (("step", "contact_material"), res.fracture_energy,
                            {"units": "J", "long_name": "energy dissipated by damage in the cohesive contacts, "
                             "AC and interface (the solver's account, summed step by step)"}),
        "stored_energy": ("step", res.stored_energy, {"units": "J", "long_name": "elastic energy of the contact "
                          "springs plus kinetic energy"}),
        "F_h": ("step", res.force_h, {"units": "N", "long_name": "horizontal splitting force F_h"}),
        "delta_h": ("step", res.delta_h, {"units": "m", "long_name": "opening of the loading groups delta_h"}),
        "uy_plates": ("step", res.uy_plates, {"units": "m", "long_name": "mean vertical displacement of the plates"}),
        "break_x": ("break", np.asarray(br["x"], float), {"units": "m"}),
        "break_y": ("break", np.asarray(br["y"], float), {"units": "m"}),
        "break_mode": ("break", mode, {"flag_values": "1 2", "flag_meanings": "tension shear"}),
        "x": ("particle", p.x, {"units": "m"}), "y": ("particle", p.y, {"units": "m"}),
        "r": ("particle", p.r, {"units": "m"}),
        "material": ("particle", p.material, {"flag_meanings": "AC interface plate"}),
        **state_variables(res.states),
    }
    coords = {"step": ("step", res.step), "contact_material": ("contact_material", np.array(["ac", "interface"]))}
    if res.plane_force is not None:
        e = res.plane_edges
        coords["y_plane"] = ("y_plane", 0.5 * (e[1:] + e[:-1]), {"units": "m", "long_name": "bin centre, height "
                                                                 "above the bottom face"})
        data["F_plane"] = (("step", "y_plane"), res.plane_force,
                           {"units": "N", "long_name": "horizontal force carried across the crack plane x = W/2 "
                            "per bin of height (contacts crossing it; > 0 tension)", "bin_edges": e})
        data["n_plane"] = (("step", "y_plane"), res.plane_count.astype(np.int32),
                           {"long_name": "contacts crossing the crack plane per bin"})
    y_peak = x_pivot_peak = y_pivot_peak = math.nan
    if args.test == "wst":
        data["F_v"] = ("step", res.force_v, {"units": "N", "long_name": "vertical force on the plates F_v"})
        data["F_v_plate"] = (("step", "plate"), res.force_v_plates,
                             {"units": "N", "long_name": "vertical force of the specimen on each plate (the servo of "
                              "eq 4.15 drives their mean, F_v)"})
        coords["plate"] = ("plate", np.array(["left", "right"]))
        data["y_load"] = ("step", res.y_load, {"units": "m", "long_name": "height of the plates' F_h resultant "
                                               "above the bottom face (the IM's y_f)"})
        data["M_support"] = ("step", res.m_support, {"units": "N m", "long_name": "moment of the support's "
                                                     "vertical reactions resisting the opening of one half, about "
                                                     "the foot of the crack plane"})
        data["plate_theta"] = (("step", "plate"), res.plate_theta,
                               {"units": "rad", "long_name": "rotation of each plate, counter-clockwise (0 when "
                                "held)"})
        data["plate_moment"] = (("step", "plate"), res.plate_moment,
                                {"units": "N m", "long_name": "moment of the specimen's forces on each plate about "
                                 "its pivot (its centroid), counter-clockwise: the couple a held plate carries, "
                                 "about 0 for a free (hinged) one"})
        x_pivot = np.abs(res.pivot[:, :, 0] - 0.5 * g.width)
        y_pivot = res.pivot[:, :, 1] - float(np.min(p.y - p.r))
        data["x_pivot"] = (("step", "plate"), x_pivot, {"units": "m", "long_name": "horizontal distance of each "
                                                        "plate's pivot from the crack plane"})
        data["y_pivot"] = (("step", "plate"), y_pivot, {"units": "m", "long_name": "height of each plate's pivot "
                                                        "above the bottom face"})
        if res.force_h.size:
            k_peak = int(np.argmax(res.force_h))
            y_peak = float(res.y_load[k_peak])
            x_pivot_peak, y_pivot_peak = float(x_pivot[k_peak].mean()), float(y_pivot[k_peak].mean())
    attrs = {
        "title": f"Cohesive {'wedge-splitting' if args.test == 'wst' else 'direct tension'} test (thesis Chapter 4)",
        "test": args.test, "grip": args.grip if args.test == "dtt" else "plates",
        "H": g.height, "a": g.crack_length, "w_i": g.w_i, "t": t, "W": g.width, "ligament": spec.ligament,
        "v_h": args.v_h, "r_mean": float(np.mean(p.r)), "f_max": res.f_max, "released_energy": energy,
        "G_IC": g_ic, "y_load_at_peak": y_peak, "fv_over_fh_min": lo, "fv_over_fh_max": hi, "band_min_fraction": BAND_MIN_FRACTION,
        "fv_over_fh_min_after_half_peak": lo2, "fv_over_fh_max_after_half_peak": hi2,
        "n_particles": res.n_particles, "n_contacts": res.n_contacts,
        "n_interface_contacts": res.n_interface_contacts, "n_cut": res.n_cut, "n_ruptured": res.n_ruptured,
        # no wall-clock time here: outputs must be bit-identical for the same seed and config (the log has it)
        "dt": res.dt, "n_steps": res.n_steps, "stop_reason": res.stop_reason,
        # fracture energy at the end per ligament area [N/m]: what the contacts dissipated by damage, against
        # G_IC = the work of F_h (which also holds friction, damping and the elastic energy still stored)
        "G_fracture_ac": budget["fracture_ac"] / (spec.ligament * t),
        "G_fracture_interface": budget["fracture_interface"] / (spec.ligament * t),
        # the energy account at the end [J] (dem.experiments.wst_cohesive.energy_budget): the solver's exact
        # accounts (fracture, friction, dashpot, damping, boundary_work), stored, and residual (their closure)
        **{f"energy_{k}": v for k, v in budget.items()},
        # where the recorded curve ends, in units of its peak (a window that ends high leaves G_i open)
        "F_end_over_F_max": float(res.force_h[-1] / res.f_max) if res.f_max > 0 else math.nan,
        "plate_contact": g.plate_contact, "plate_rotation": args.plate_rotation if args.test == "wst" else "none",
        "x_pivot_at_peak": x_pivot_peak, "y_pivot_at_peak": y_pivot_peak, "servo_k": args.servo_k,
        "k_servo": res.k_servo, "ac_e_cmod": ac.e_cmod, "ac_k_ratio": ac.k_ratio, "ac_sigma": ac.sigma_n,
        "ac_g_c": ac.g_c, "ac_mu": ac.mu, "energy_width": args.energy_width,
        "plate_mu": res.plate_mu,
    }
    if itf is not None:
        attrs.update({"int_E": args.int_E, "int_e_cmod": itf.e_cmod, "int_k_ratio": itf.k_ratio,
                      "int_sigma": itf.sigma_n, "int_g_c": itf.g_c, "int_mu": itf.mu, "int_E_over_Ecmod": ratio})
    cfg = {k: v for k, v in vars(args).items() if not k.startswith("_")}
    ds = xr.Dataset(data, coords=coords, attrs={**attrs, **provenance(cfg, seed=seed)})
    write_netcdf(ds, args.out)
    print(f"{args.test}: F_max = {res.f_max:.4g} N  G_IC = {g_ic:.4g} N/m  Fv/Fh in [{lo:.4f}, {hi:.4f}]  "
          f"steps = {res.n_steps}  wall = {res.wall_s:.1f} s ({res.n_steps / max(res.wall_s, 1e-9):.0f} steps/s)",
          file=sys.stderr)
    return 0


# ------------------------------------------------------------------------------------------------ curves
def _read_curve(path):
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as d:
        out = {k: d[k].values.copy() for k in ("F_h", "delta_h") if k in d}
        out["F_v"] = d["F_v"].values.copy() if "F_v" in d else np.zeros_like(out["F_h"])
        out["attrs"] = dict(d.attrs)
    return out


def mean_curve(curves, n_points=400):
    """Mean F_h, F_v of several runs on a common delta_h grid. A run that ended by complete rupture (its
    F_h below the stop fraction: attribute ``stop_reason`` "force", or none in files before it existed)
    counts as F = 0 beyond its end; a run that ended while still carrying load (``"opening"`` or
    ``"delta_max"``: a window of the curve) ends the grid, so that no mean mixes a carried load with an
    unknown one. The grid runs from 0 to the largest opening, or to the smallest end of a windowed run."""
    dmax = max(float(c["delta_h"].max()) for c in curves)
    windowed = [float(c["delta_h"].max()) for c in curves
                if str(c["attrs"].get("stop_reason", "force")) in ("opening", "delta_max")]
    if windowed:
        dmax = min(dmax, min(windowed))
    grid = np.linspace(0.0, dmax, n_points)
    fh = np.zeros((len(curves), n_points))
    fv = np.zeros_like(fh)
    for k, c in enumerate(curves):
        d = np.concatenate([[0.0], c["delta_h"]])
        order = np.argsort(d, kind="stable")
        fh[k] = np.interp(grid, d[order], np.concatenate([[0.0], c["F_h"]])[order], right=0.0)
        fv[k] = np.interp(grid, d[order], np.concatenate([[0.0], c["F_v"]])[order], right=0.0)
    return grid, fh.mean(axis=0), fv.mean(axis=0), fh


def add_mean_arguments(p):
    p.add_argument("--out", required=True, help="mean_curve.nc")
    p.add_argument("--metrics", required=True, help="JSON of this point (G_IC, F_v/F_h band, peak)")
    p.add_argument("--points", type=int, default=400)
    p.add_argument("runs", nargs="+")


def mean_main(args) -> int:
    import xarray as xr

    from dem.experiments.wst_cohesive import released_energy
    from dem.io import atomic_path, write_netcdf
    from dem.provenance import provenance

    curves = [_read_curve(r) for r in args.runs]
    grid, fh, fv, each = mean_curve(curves, args.points)
    a0 = curves[0]["attrs"]
    keep = ("H", "a", "w_i", "t", "W", "ligament", "v_h", "r_mean", "test", "int_E", "int_sigma", "int_g_c",
            "int_e_cmod", "int_k_ratio", "ac_e_cmod", "ac_k_ratio", "ac_sigma", "ac_g_c", "energy_width",
            "plate_rotation")
    attrs = {k: a0[k] for k in keep if k in a0}
    gic = [float(c["attrs"]["G_IC"]) for c in curves]
    lo = min(float(c["attrs"].get("fv_over_fh_min", math.nan)) for c in curves)
    hi = max(float(c["attrs"].get("fv_over_fh_max", math.nan)) for c in curves)
    lo2 = min(float(c["attrs"].get("fv_over_fh_min_after_half_peak", math.nan)) for c in curves)
    hi2 = max(float(c["attrs"].get("fv_over_fh_max_after_half_peak", math.nan)) for c in curves)
    y_peak = [float(c["attrs"].get("y_load_at_peak", math.nan)) for c in curves]
    e_mean = released_energy(grid, fh)
    attrs.update({"n_runs": len(curves), "G_IC_runs": json.dumps(gic), "G_IC_mean_curve": e_mean / (
        float(a0["ligament"]) * float(a0["t"])), "fv_over_fh_min": lo, "fv_over_fh_max": hi,
        "f_max": float(fh.max()), "F_end_over_F_max": float(fh[-1] / fh.max()) if fh.max() > 0 else math.nan,
        "y_load_at_peak_runs": json.dumps(y_peak),
        "y_load_at_peak": float(np.mean(y_peak))})
    g_frac = [float(c["attrs"].get("G_fracture_interface", math.nan)) for c in curves]
    attrs.update({"G_fracture_interface_runs": json.dumps(g_frac), "G_fracture_interface": float(np.mean(g_frac))})
    for k in ("x_pivot_at_peak", "y_pivot_at_peak"):  # the plates' pivot (runs before it existed: none)
        v = [float(c["attrs"].get(k, math.nan)) for c in curves]
        attrs[k] = float(np.mean(v))
    ds = xr.Dataset({"F_h": ("step", fh, {"units": "N"}), "delta_h": ("step", grid, {"units": "m"}),
                     "F_v": ("step", fv, {"units": "N"}),
                     "F_h_runs": (("run", "step"), each, {"units": "N"})},
                    coords={"step": np.arange(grid.size)},
                    attrs={**attrs, **provenance({"runs": list(args.runs)})})
    write_netcdf(ds, args.out)
    m = {"G_IC_mean": float(np.mean(gic)), "G_IC_runs": gic, "f_max": float(fh.max()), "fv_over_fh_min": lo,
         "fv_over_fh_max": hi, "fv_over_fh_min_after_half_peak": lo2, "fv_over_fh_max_after_half_peak": hi2,
         "n_runs": len(curves), "F_end_over_F_max": attrs["F_end_over_F_max"],
         "G_fracture_interface_runs": g_frac,
         "steps": [int(c["attrs"].get("n_steps", 0)) for c in curves]}
    with atomic_path(args.metrics) as tmp:
        tmp.write_text(json.dumps(m, indent=2, sort_keys=True) + "\n")
    return 0


# ------------------------------------------------------------------------------------------------ checks
def rate_change(curve_a, curve_b, n_points=400):
    """Largest |F_h,a - F_h,b| over a common delta_h grid, over the larger peak F_h [-]."""
    dmax = min(float(curve_a["delta_h"].max()), float(curve_b["delta_h"].max()))
    grid = np.linspace(0.0, dmax, n_points)
    fa = np.interp(grid, np.concatenate([[0.0], curve_a["delta_h"]]), np.concatenate([[0.0], curve_a["F_h"]]))
    fb = np.interp(grid, np.concatenate([[0.0], curve_b["delta_h"]]), np.concatenate([[0.0], curve_b["F_h"]]))
    return float(np.max(np.abs(fa - fb)) / max(fa.max(), fb.max()))


def group_by_radius(items, radius, rel=0.05):
    """Group items by their achieved mean radius [m]: a sorted radius within ``rel`` of its group's
    smallest joins the group. The packing generator shrinks the radii by ~1.5-2 % and by slightly
    different amounts per seed (R_mean = 4 mm gives 3.92-3.94 mm), so rounding would split one nominal
    size into several groups. Returns {mean radius of the group [m]: [items]}, sorted by radius."""
    order = sorted(range(len(items)), key=lambda k: radius(items[k]))
    groups = []
    for k in order:
        r = radius(items[k])
        if groups and r <= groups[-1][0] * (1.0 + rel):
            groups[-1][1].append(k)
        else:
            groups.append((r, [k]))
    return {float(np.mean([radius(items[k]) for k in ks])): [items[k] for k in ks] for _, ks in groups}


def add_checks_arguments(p):
    p.add_argument("--rate", nargs="+", required=True, help="one run per loading rate (same specimen)")
    p.add_argument("--size", nargs="+", required=True, help="runs of several mean radii and seeds")
    p.add_argument("--out", required=True, help="checks.json (every number of the checks)")
    p.add_argument("--metrics", required=True)


def checks_main(args) -> int:
    from dem.io import atomic_path

    rate = sorted((_read_curve(r) for r in args.rate), key=lambda c: -float(c["attrs"]["v_h"]))
    rates = [float(c["attrs"]["v_h"]) for c in rate]
    changes = [rate_change(rate[k], rate[k + 1]) for k in range(len(rate) - 1)]
    size = [_read_curve(r) for r in args.size]
    by_r = {r: [float(c["attrs"]["G_IC"]) for c in cs]
            for r, cs in group_by_radius(size, lambda c: float(c["attrs"]["r_mean"])).items()}
    radii = sorted(by_r)
    means = np.array([np.mean(by_r[r]) for r in radii])
    spread = float((means.max() - means.min()) / means.mean())
    g_c = float(size[0]["attrs"]["ac_g_c"])
    out = {"rates": rates, "rate_change_consecutive": changes,
           "rate_steps": [int(c["attrs"]["n_steps"]) for c in rate],
           "radii": radii, "G_IC_by_radius": {f"{r:.4g}": by_r[r] for r in radii}, "G_IC_mean_by_radius": means.tolist(),
           "size_spread": spread, "G_c": g_c, "GIC_over_Gc_by_radius": (means / g_c).tolist(),
           "fv_over_fh": [[float(c["attrs"]["fv_over_fh_min"]), float(c["attrs"]["fv_over_fh_max"])]
                          for c in rate + size]}
    # the energy between the two slowest rates (not scored: the row reads the curve point by point)
    g_rate = [float(c["attrs"]["G_IC"]) for c in rate]
    out["G_IC_by_rate"] = g_rate
    metrics = {"wst_coh.rate_converged": changes[-1], "wst_coh.size_spread_GIC": spread,
               "wst_coh.rate_change_GIC": abs(g_rate[-2] - g_rate[-1]) / g_rate[-1],
               "wst_coh.GIC_over_Gc_prelim": float(means.mean() / g_c)}
    with atomic_path(args.out) as tmp:
        tmp.write_text(json.dumps(out, indent=2, sort_keys=True) + "\n")
    with atomic_path(args.metrics) as tmp:
        tmp.write_text(json.dumps(metrics, indent=2, sort_keys=True) + "\n")
    return 0


# ------------------------------------------------------------------------------------------------ calibration
def add_calibrate_arguments(p):
    p.add_argument("--dtt", nargs="+", required=True, help="AC direct tension runs (grip edges, no crack)")
    p.add_argument("--wst", nargs="+", required=True, help="AC wedge-splitting runs (no interface)")
    p.add_argument("--calibration", required=True, help="calibration.json of (E, nu) -> (E_cmod, k_ratio)")
    p.add_argument("--target-sigma", type=float, required=True, help="AC tensile strength Sigma^t [Pa]")
    p.add_argument("--target-gic", type=float, required=True, help="AC G_IC [N/m]")
    p.add_argument("--out", required=True, help="the AC contact parameters (JSON)")
    p.add_argument("--metrics", required=True)


def calibrate_main(args) -> int:
    """Measured strength and energy calibration of the cohesive law (Sigma^t vs sigma_n, G_IC vs G_c):
    the runs were made at reference contact values (sigma_ref, G_c,ref); the ratios they measure,
    Sigma^t / sigma_n = F_max / (H t) / sigma_ref and G_IC / G_c, give the contact values of the target
    properties by proportion (one fixed-point step: the ratios are taken as independent of the values)."""
    from dem.errors import ConfigError
    from dem.io import atomic_path

    require_positive(args, "target_sigma", "target_gic")
    dtt = [_read_curve(r)["attrs"] for r in args.dtt]
    wst = [_read_curve(r)["attrs"] for r in args.wst]
    r_sigma = [float(a["f_max"]) / (float(a["H"]) * float(a["t"])) / float(a["ac_sigma"]) for a in dtt]
    r_g = [float(a["G_IC"]) / float(a["ac_g_c"]) for a in wst]
    widths = sorted({str(a.get("energy_width", "radius")) for a in dtt + wst})
    if len(widths) != 1:
        raise ConfigError(f"the calibration runs mix energy_width = {', '.join(widths)}; one section of eq 4.13 only")
    cal = json.loads(Path(args.calibration).read_text())
    sig_ratio, g_ratio = float(np.mean(r_sigma)), float(np.mean(r_g))
    out = {"e_cmod": float(cal["e_cmod"]), "k_ratio": float(cal["k_ratio"]),
           "sigma_n": args.target_sigma / sig_ratio, "sigma_s": args.target_sigma / sig_ratio,
           "g_c": args.target_gic / g_ratio, "Sigma_t_over_sigma_n": sig_ratio, "Sigma_t_over_sigma_n_runs": r_sigma,
           "GIC_over_Gc": g_ratio, "GIC_over_Gc_runs": r_g, "target_Sigma_t": args.target_sigma,
           "target_G_IC": args.target_gic, "reference_sigma": float(dtt[0]["ac_sigma"]),
           "reference_G_c": float(wst[0]["ac_g_c"]), "energy_width": widths[0], "elastic_calibration": cal}
    with atomic_path(args.out) as tmp:
        tmp.write_text(json.dumps(out, indent=2, sort_keys=True) + "\n")
    from dem.ensemble import ensemble

    def seeds_of(runs):
        s = [int(a.get("seed", -1)) for a in runs]
        return s if min(s) >= 0 and len(set(s)) == len(s) else None

    # one ratio per run (one specimen per seed): the rows' ensembles
    metrics = {"wst_coh.GIC_over_Gc": ensemble(r_g, seeds_of(wst), "one AC WST per packing seed"),
               "wst_coh.Sigma_t_over_sigma_n": ensemble(r_sigma, seeds_of(dtt), "one AC DTT per packing seed")}
    with atomic_path(args.metrics) as tmp:
        tmp.write_text(json.dumps(metrics, indent=2, sort_keys=True) + "\n")
    return 0


# ------------------------------------------------------------------------------------------------ figures
def add_figures_arguments(p):
    p.add_argument("--outdir", required=True)
    p.add_argument("--rate", nargs="*", default=[], help="rate-check runs (Figure 4.6)")
    p.add_argument("--size", nargs="*", default=[], help="size-check runs (Figure 4.7)")
    p.add_argument("--default-runs", nargs="*", default=[], help="runs of the default interface point "
                   "(Figures 4.12, 4.13, 4.14b)")
    p.add_argument("--sweep", nargs="*", default=[], metavar="NAME=MEAN.nc",
                   help="mean curves of the sweeps, NAME in E, Sigma, G, w (Figures 4.19a-4.21a, 4.23)")
    p.add_argument("--dtt", nargs="*", default=[], help="DTT runs (Figure 4.25)")
    p.add_argument("--dtt-reference", default=None, help="IM fit (im_fit.json) of the WST point whose "
                   "interface the DTT carries: its homogeneous IM (every spring at the same opening) is drawn "
                   "beside the DTT curves (Figure 4.25)")


def _save(fig, path):
    from dem.plotting import save_figure

    save_figure(fig, path)


def figures_main(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(args.outdir)
    out.mkdir(parents=True, exist_ok=True)
    if args.rate:
        fig, ax = plt.subplots(figsize=(5, 4))
        for c in sorted((_read_curve(r) for r in args.rate), key=lambda c: -float(c["attrs"]["v_h"])):
            ax.plot(c["delta_h"] * 1e3, c["F_h"] / 1e3, lw=1, label=f"v_h = {float(c['attrs']['v_h']) * 1e3:g} mm/s")
        ax.set_xlabel(r"$\delta_h$ [mm]")
        ax.set_ylabel(r"$F_h$ [kN]")
        ax.set_title("Loading-rate effect (thesis Figure 4.6)", fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        _save(fig, out / "fig4_6_rate.png")
    if args.size:
        curves = [_read_curve(r) for r in args.size]
        by_r = group_by_radius(curves, lambda c: float(c["attrs"]["r_mean"]))
        fig, ax = plt.subplots(figsize=(5, 4))
        for r in sorted(by_r):
            grid, fh, _, _ = mean_curve(by_r[r])
            ax.plot(grid * 1e3, fh / 1e3, lw=1, label=f"R = {r * 1e3:.3g} mm (mean of {len(by_r[r])})")
        ax.set_xlabel(r"$\delta_h$ [mm]")
        ax.set_ylabel(r"$F_h$ [kN]")
        ax.set_title("Particle-size effect (thesis Figure 4.7)", fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        _save(fig, out / "fig4_7_size.png")
    if args.default_runs:
        curves = [_read_curve(r) for r in args.default_runs]
        fig, ax = plt.subplots(figsize=(5, 4))
        for c in curves:
            keep = c["F_h"] >= BAND_MIN_FRACTION * c["F_h"].max()
            ax.plot(c["delta_h"][keep] * 1e3, c["F_v"][keep] / c["F_h"][keep], lw=0.8)
        ax.axhspan(0.11, 0.13, color="0.9", label="thesis band 0.11-0.13")
        ax.axhline(TAN7, color="k", lw=0.5, label="tan 7 deg")
        ax.set_xlabel(r"$\delta_h$ [mm]")
        ax.set_ylabel(r"$F_v / F_h$")
        ax.set_title(f"Servo of eq 4.15 (thesis Figure 4.12); F_h >= {BAND_MIN_FRACTION:g} F_max", fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        _save(fig, out / "fig4_12_fv_over_fh.png")
        fig, ax = plt.subplots(figsize=(5, 4))
        grid, fh, _, _ = mean_curve(curves)
        for c in curves:
            ax.plot(c["delta_h"] * 1e3, c["F_h"], color="0.6", lw=0.7)
        ax.plot(grid * 1e3, fh, "k", lw=1.5, label=f"DEM mean of {len(curves)}")
        ax.set_xlabel(r"$\delta_h$ [mm]")
        ax.set_ylabel(r"$F_h$ [N]")
        ax.set_title("Interface WST, default point (thesis Figure 4.13, DEM only)", fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        _save(fig, out / "fig4_13_interface_default.png")
        import xarray as xr

        from dem.plotting import draw_breaks

        with xr.open_dataset(args.default_runs[0], engine="h5netcdf") as r:
            fig, ax = plt.subplots(figsize=(5, 5.5))
            draw_breaks(ax, r["x"].values, r["y"].values, r["r"].values, r["break_x"].values, r["break_y"].values,
                        r["break_mode"].values, title="interface WST after the test (thesis Figure 4.14b)")
            itf = r["material"].values == 1
            ax.plot(r["x"].values[itf] * 1e3, r["y"].values[itf] * 1e3, "o", color="C2", ms=1.5,
                    label="interface particles")
            ax.legend(fontsize=7, loc="lower right")
            fig.tight_layout()
            _save(fig, out / "fig4_14b_broken.png")
    sweeps = {}
    for item in args.sweep:
        name, _, path = item.partition("=")
        sweeps.setdefault(name, []).append(_read_curve(path))
    labels = {"E": ("int_E", "E_int = {:.3g} Pa", "fig4_19a_stiffness.png", "Figure 4.19a"),
              "Sigma": ("int_sigma", "Sigma_int = {:.3g} Pa", "fig4_20a_strength.png", "Figure 4.20a"),
              "G": ("int_g_c", "G_int = {:.3g} N/m", "fig4_21a_energy.png", "Figure 4.21a"),
              "w": ("w_i", "2 w_i = {:.3g} m", "fig4_23_thickness.png", "Figure 4.23")}
    for name, curves in sweeps.items():
        key, fmt, fname, title = labels[name]
        fig, ax = plt.subplots(figsize=(5, 4))
        for c in sorted(curves, key=lambda c: float(c["attrs"][key])):
            v = float(c["attrs"][key]) * (2.0 if name == "w" else 1.0)
            ax.plot(c["delta_h"] * 1e3, c["F_h"], lw=1, label=fmt.format(v))
        ax.set_xlabel(r"$\delta_h$ [mm]")
        ax.set_ylabel(r"$F_h$ [N] (mean of the specimens)")
        ax.set_title(f"Interface WST sweep (thesis {title}, DEM side)", fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        _save(fig, out / fname)
    if args.dtt:
        curves = [_read_curve(r) for r in args.dtt]
        by_a = {}
        for c in curves:
            by_a.setdefault(float(c["attrs"]["a"]), []).append(c)
        fig, ax = plt.subplots(figsize=(5, 4))
        for a in sorted(by_a):
            grid, fh, _, _ = mean_curve(by_a[a])
            h, t = float(by_a[a][0]["attrs"]["H"]), float(by_a[a][0]["attrs"]["t"])
            ax.plot(grid * 1e3, fh / (h * t), lw=1, label=f"DEM a = {a * 1e3:g} mm (mean of {len(by_a[a])})")
        title = "Direct tension test (thesis Figure 4.25, DEM side)"
        if args.dtt_reference:
            # the homogeneous IM of Section 4.5 (all springs open together): per unit ligament area, the law itself
            from dem.analysis.interface_model import homogeneous_curve

            fit = json.loads(Path(args.dtt_reference).read_text())
            s_i, k_i, g_i = float(fit["Sigma_i"]), float(fit["E_i_over_w_i"]), float(fit["G_i"])
            d_im = np.array([0.0, s_i / k_i, 2.0 * g_i / s_i])  # its corners: 0, delta_e, delta_max
            ax.plot(d_im * 1e3, homogeneous_curve(d_im, 1.0, 1.0, k_i, s_i, g_i), "k--", lw=1,
                    label=f"homogeneous IM of the WST fit ($\\Sigma_i$ = {s_i:.3g} Pa, $G_i$ = {g_i:.3g} N/m)")
            title = "DTT: DEM and the homogeneous IM (thesis Figure 4.25)"
        ax.set_xlabel(r"$\delta_h$ [mm]")
        ax.set_ylabel(r"$F_h / (H t)$ [Pa]")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        _save(fig, out / "fig4_25_dtt.png")
    return 0


# ------------------------------------------------------------------------------------------------ IM tables
def add_table_arguments(p):
    p.add_argument("--points", nargs="+", required=True, metavar="SWEEP=MEAN.nc=IM_FIT.json",
                   help="per sweep point: the sweep name (E, Sigma, G, w), its mean curve and its IM fit "
                        "(python -m dem im-fit: keys E_i_over_w_i, Sigma_i, G_i)")
    p.add_argument("--dtt", nargs="*", default=[], help="DTT runs (Section 4.5)")
    p.add_argument("--dtt-reference", default=None, help="IM fit of the WST point of the DTT's interface: its "
                   "Sigma_i is the other reference of the DTT peak stresses (dtt.best_a_vs_Sigma_i); dtt.best_a "
                   "compares them with the DTT runs' own interface strength Sigma^t_int")
    p.add_argument("--outdir", required=True, help="results/wst_interface: tables (CSV)")
    p.add_argument("--metrics", required=True)


def slope_through_origin(x, y) -> float:
    """Least-squares slope of y = s x [-]."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    return float(np.dot(x, y) / np.dot(x, x))


def table_main(args) -> int:
    """Tables 4.1-4.4 (DEM inputs against IM outputs) and their linear relations; DTT best crack length."""
    import csv

    import xarray as xr

    from dem.io import atomic_path

    rows = []
    for item in args.points:
        name, mean, fit = item.split("=")
        with xr.open_dataset(mean, engine="h5netcdf") as d:
            a = dict(d.attrs)
        f = json.loads(Path(fit).read_text())
        w_i = float(a["w_i"])
        rows.append({"sweep": name, "E_int": float(a["int_E"]), "Sigma_int": float(a["int_sigma"]),
                     "G_int": float(a["int_g_c"]), "w_i": w_i, "E_i_over_w_i": float(f["E_i_over_w_i"]),
                     "E_i": float(f["E_i_over_w_i"]) * w_i, "Sigma_i": float(f["Sigma_i"]), "G_i": float(f["G_i"]),
                     # where the fitted window ends (G_i needs the softening branch: docs/cohesive.md)
                     "F_end_over_F_max": float(a.get("F_end_over_F_max", math.nan)),
                     # what the interface's contacts dissipated by the end of the windows (mean of the runs)
                     "G_fracture_interface": float(a.get("G_fracture_interface", math.nan)),
                     "residual": float(f.get("residual", math.nan))})
    out = Path(args.outdir)
    out.mkdir(parents=True, exist_ok=True)
    cols = ["sweep", "E_int", "Sigma_int", "G_int", "w_i", "E_i", "E_i_over_w_i", "Sigma_i", "G_i", "F_end_over_F_max",
            "G_fracture_interface", "residual"]
    for name, table in (("E", "table4_1"), ("Sigma", "table4_2"), ("G", "table4_3"), ("w", "table4_4")):
        sel = [r for r in rows if r["sweep"] == name]
        with atomic_path(out / f"{table}.csv") as tmp:
            with open(tmp, "w", newline="") as fh:
                w = csv.DictWriter(fh, fieldnames=cols)
                w.writeheader()
                w.writerows(sel)
    metrics = {}
    by = {n: [r for r in rows if r["sweep"] == n] for n in ("E", "Sigma", "G", "w")}
    if by["E"]:
        metrics["wst_int.Ei_slope"] = slope_through_origin([r["E_int"] for r in by["E"]], [r["E_i"] for r in by["E"]])
    if by["Sigma"]:
        metrics["wst_int.Sigma_slope"] = slope_through_origin([r["Sigma_int"] for r in by["Sigma"]],
                                                              [r["Sigma_i"] for r in by["Sigma"]])
    if by["G"]:
        metrics["wst_int.G_slope"] = slope_through_origin([r["G_int"] for r in by["G"]], [r["G_i"] for r in by["G"]])
    if len(by["w"]) >= 2:
        w_sorted = sorted(by["w"], key=lambda r: r["w_i"])
        metrics["wst_int.G_change_thin_to_thick"] = w_sorted[-1]["G_i"] / w_sorted[0]["G_i"] - 1.0
        # Table 4.4 keeps G_i at 6.5 N/m and lowers Sigma_i by 1.62/1.42: its text's "14 %" is the strength's
        # change (docs/cohesive.md), so both are reported
        metrics["wst_int.Sigma_change_thin_to_thick"] = w_sorted[-1]["Sigma_i"] / w_sorted[0]["Sigma_i"] - 1.0
        # stiffness inversely proportional to thickness: slope of E_i/w_i against 1/w_i through the origin,
        # over the E_int of the sweep (1.0 means E_i = E_int at every thickness)
        metrics["wst_int.stiffness_vs_inverse_thickness"] = slope_through_origin(
            [r["E_int"] / r["w_i"] for r in w_sorted], [r["E_i_over_w_i"] for r in w_sorted])
    if args.dtt:
        # dtt.best_a: the crack length whose mean peak stress is nearest the interface's tensile strength
        # Sigma^t_int (the runs' input contact strength; the reading of config/reference.yaml); the IM's Sigma_i
        # of the WST (the homogeneous IM's peak) is the other reading, dtt.best_a_vs_Sigma_i
        from dem.ensemble import ensemble
        from dem.errors import ConfigError

        by_a = {}
        for r in args.dtt:
            c = _read_curve(r)
            by_a.setdefault(float(c["attrs"]["a"]), []).append(c)
        peaks = {}
        for a_, cs in sorted(by_a.items()):
            grid, fh, _, _ = mean_curve(cs)
            ht = float(cs[0]["attrs"]["H"]) * float(cs[0]["attrs"]["t"])
            peaks[a_] = float(fh.max()) / ht
            # each specimen's own peak: the seed scatter of the mean curve's peak stress
            metrics[f"dtt.peak_stress_a{a_ * 1e3:g}mm"] = {
                **ensemble([float(np.max(c["F_h"])) / ht for c in cs], note="std over each specimen's peak "
                           "stress; mean: the peak of the mean curve, the value dtt.best_a reads"),
                "mean": peaks[a_]}
        sigma_int = sorted({float(cs[0]["attrs"]["int_sigma"]) for cs in by_a.values()})
        if len(sigma_int) != 1:
            raise ConfigError(f"the DTT runs have interface strengths {sigma_int} Pa; dtt.best_a needs one")
        metrics["dtt.Sigma_int_reference"] = sigma_int[0]
        metrics["dtt.best_a"] = min(peaks, key=lambda a_: abs(peaks[a_] - sigma_int[0]))
        if args.dtt_reference:
            sigma_ref = float(json.loads(Path(args.dtt_reference).read_text())["Sigma_i"])
            metrics["dtt.best_a_vs_Sigma_i"] = min(peaks, key=lambda a_: abs(peaks[a_] - sigma_ref))
            metrics["dtt.Sigma_i_reference"] = sigma_ref
    with atomic_path(args.metrics) as tmp:
        tmp.write_text(json.dumps(metrics, indent=2, sort_keys=True) + "\n")
    return 0
