"""Run matrix of the interface WST campaign (thesis 4.4.4, Tables 4.1-4.4) and of the direct tension tests (4.5).

Runs (dicts as in dem.campaigns.wst_cohesive, with their ``solver``; ids are the output paths under
results/ without ``.nc``):

* ``wst_interface/{point}/seed{seed}``: every point of the sweeps (their union: a point common to several
  sweeps runs once), the default point on ``default_seeds``, the others on ``seeds``, by ``solver``
  (quasi_static: the sequentially linear solver; explicit: the time-stepping engine at ``v_h``);
* ``wst_interface/servo_check/seed{seed}``: the default point by the explicit engine at the servo check's rate,
  with the crack plane's force profile (the F_v/F_h band of eq 4.15, the band check's WST, the reference the
  sweeps' default point is checked against);
* ``wst_interface/band_check/dtt_seed{seed}``: a face-grip DTT (a = 0) of the band (``python -m dem im-band``);
* ``dtt/a{a in mm}mm_seed{seed}``: the DTTs of Section 4.5.

A point's tag names its interface: ``E{E_int}_S{sigma}_G{G_c}_w{w_i in mm}mm``. The interface runs read the AC
calibration (dem.campaigns.wst_cohesive.AC_CONTACT) and, with calibration.source = fit, the elastic fit
(E_int -> E_cmod by eq 3.12). Pure functions of the validated config.
"""
from __future__ import annotations

from dem.campaigns.args import cli_args, number_tag, packing_path
from dem.campaigns.wst_cohesive import AC_CONTACT, explicit, law_args, solver_flag, wedge_angle_deg
from dem.errors import ConfigError

#: the interface keys a sweep may set besides its own (the thickness sweep sets E: Table 4.4)
SWEEP_KEYS = ("E", "k_ratio", "sigma", "g_c", "w_i")


def point_tag(p) -> str:
    """The tag of an interface point {E [Pa], sigma [Pa], g_c [N/m], w_i [m]}: E8e+05_S14000_G5.5_w2mm."""
    return (f"E{number_tag(p['E'])}_S{number_tag(p['sigma'])}_G{number_tag(p['g_c'])}"
            f"_w{number_tag(p['w_i'] * 1e3)}mm")


def points(config):
    """(point tag -> interface parameters, sweep name -> its points' tags in the order of its values)."""
    w = config["wst_interface"]
    pts, members = {}, {}
    for name, sw in w["sweeps"].items():
        for v in sw["values"]:
            p = {**w["default"], **{k: sw[k] for k in SWEEP_KEYS if k in sw}, sw["key"]: v}
            tag = point_tag(p)
            pts.setdefault(tag, p)
            members.setdefault(name, []).append(tag)
    return pts, members


def default_tag(config) -> str:
    """The default point's tag (the first point when no sweep holds the default)."""
    pts, _ = points(config)
    tag = point_tag(config["wst_interface"]["default"])
    return tag if tag in pts else next(iter(pts))


def seeds(config, tag) -> list:
    """The default point runs default_seeds (thesis: 3 specimens), the other points run seeds."""
    w = config["wst_interface"]
    return w["default_seeds"] if tag == default_tag(config) else w["seeds"]


def check(config) -> None:
    """ConfigError where two keys of the campaign contradict each other."""
    w = config["wst_interface"]
    rotation = w.get("plate_rotation", "held")
    if w["im_load_point"] == "pivot" and rotation != "free":
        raise ConfigError(f"config wst_interface.im_load_point = 'pivot' needs wst_interface.plate_rotation = 'free' "
                          f"(got {rotation!r}): a held plate carries a couple besides its force, so its pivot is not "
                          "a load point")
    if w.get("solver", "explicit") == "quasi_static" and rotation != "held":
        raise ConfigError(f"config wst_interface.plate_rotation = {rotation!r} with wst_interface.solver = "
                          "'quasi_static': the quasi-static solver has held plates only; hinged plates need "
                          "wst_interface.solver: explicit")
    plate_mu = config["cohesive_law"].get("plate_mu")
    if w.get("solver", "explicit") == "quasi_static" and not plate_mu == 0:
        raise ConfigError(f"config cohesive_law.plate_mu = {plate_mu!r} with wst_interface.solver = 'quasi_static': "
                          "the quasi-static solver has frictionless plates only (plate_mu: 0); plate friction "
                          "needs wst_interface.solver: explicit")
    rc = w["dtt"]["rate_check"]
    if not any(abs(rc["crack_length"] - a) < 1e-12 for a in w["dtt"]["crack_length"]):
        raise ConfigError(f"config wst_interface.dtt.rate_check.crack_length = {rc['crack_length']!r} m must be one of "
                          f"wst_interface.dtt.crack_length = {w['dtt']['crack_length']} (it checks those DTTs)")
    if not set(rc["seeds"]) <= set(w["dtt"]["seeds"]):
        raise ConfigError(f"config wst_interface.dtt.rate_check.seeds = {rc['seeds']} must be a subset of "
                          f"wst_interface.dtt.seeds = {w['dtt']['seeds']} (it checks those DTTs)")
    if not set(w["band_check"]["seeds"]) <= set(w["servo_check"]["seeds"]):
        raise ConfigError(f"config wst_interface.band_check.seeds = {w['band_check']['seeds']} must be a subset of "
                          f"wst_interface.servo_check.seeds = {w['servo_check']['seeds']} (im-band reads both runs)")


def _elastic(config, fit) -> tuple:
    """(the E_int -> E_cmod option, the inputs it reads): --fit FIT (calibration.source = fit) or --thesis-fit."""
    if config["calibration"]["source"] == "fit":
        return f"--fit {fit}", {"fit": fit}
    return "--thesis-fit", {}


def _interface_run(config, p, v_h, fit, solver="explicit") -> tuple:
    """(args, inputs) of an interface WST at point p: by the explicit engine at the opening rate v_h [m/s]
    (servo of eq 4.15), or by the quasi-static solver (``solver`` "quasi_static": no rate, no servo); either
    ends at the IM's window (stop_opening_factor, window_force_fraction)."""
    w = config["wst_interface"]
    opt, inputs = _elastic(config, fit)
    window = {"stop_opening_factor": w["stop_opening_factor"], "window_force_fraction": w.get("window_force_fraction")}
    run = {**explicit(solver, {**config["wst_cohesive"]["servo"], "v_h": v_h, "ramp_opening": w["ramp_opening"]}),
           **window, **explicit(solver, {"record_every": w["record_every"]}), **solver_flag(solver)}
    args = cli_args({**law_args(config, solver), "int_E": p["E"], "int_k_ratio": p["k_ratio"], "int_sigma": p["sigma"],
                     "int_g_c": p["g_c"], "w_i": p["w_i"], **w["geometry"],
                     "wedge_angle_deg": wedge_angle_deg(config), "plate_rotation": w.get("plate_rotation", "held"),
                     "stop_fraction": w["stop_fraction"], **run, "quiet": True})
    return f"--ac-contact {AC_CONTACT} {args} {opt}", {**inputs, "ac": AC_CONTACT}


def _dtt_run(config, interface, v_h, fit, loading, window=None, record=None, solver="explicit") -> tuple:
    """(args, inputs) of a DTT of the interface {E, k_ratio, sigma, g_c, w_i} by ``solver`` (explicit: at v_h
    [m/s]); loading: grip, crack length (and pin height); window: the end of the run (delta_max); record: what
    an explicit run records besides the curve."""
    w = config["wst_interface"]
    opt, inputs = _elastic(config, fit)
    args = cli_args({**law_args(config, solver), "test": "dtt", **loading, "int_E": interface["E"],
                     "int_k_ratio": interface["k_ratio"], "int_sigma": interface["sigma"],
                     "int_g_c": interface["g_c"], "w_i": interface["w_i"],
                     **explicit(solver, {"v_h": v_h}), **(window or {}),
                     **explicit(solver, {"ramp_opening": w["ramp_opening"]}),
                     "interface_rule": w["geometry"]["interface_rule"], "stop_fraction": w["stop_fraction"],
                     **explicit(solver, {"record_every": w["record_every"], **(record or {})}),
                     **solver_flag(solver), "quiet": True})
    return f"--ac-contact {AC_CONTACT} {args} {opt}", {**inputs, "ac": AC_CONTACT}


def point_runs(config, fit) -> dict:
    w = config["wst_interface"]
    out = {}
    for tag, p in points(config)[0].items():
        args, inputs = _interface_run(config, p, w["v_h"], fit, w.get("solver", "explicit"))
        for s in seeds(config, tag):
            out[f"wst_interface/{tag}/seed{s}"] = {"packing": packing_path(config, w["packing"], s), "inputs": inputs,
                                                   "args": args, "solver": w.get("solver", "explicit"),
                                                   "priority": None}
    return out


def servo_runs(config, fit) -> dict:
    w = config["wst_interface"]
    sc = w["servo_check"]
    args, inputs = _interface_run(config, points(config)[0][default_tag(config)], sc["v_h"], fit)
    args = f"{args} --profile-bins {sc['profile_bins']}"
    return {f"wst_interface/servo_check/seed{s}": {"packing": packing_path(config, w["packing"], s), "inputs": inputs,
                                                   "args": args, "solver": "explicit", "priority": "longest"}
            for s in sc["seeds"]}


def band_runs(config, fit) -> dict:
    w = config["wst_interface"]
    bc = w["band_check"]
    args, inputs = _dtt_run(config, w["default"], bc["v_h"], fit, {"grip": "edges", "crack_length": 0.0},
                            window={"delta_max": bc["delta_max"]}, record={"profile_bins": bc["profile_bins"]})
    return {f"wst_interface/band_check/dtt_seed{s}": {"packing": packing_path(config, w["packing"], s),
                                                      "inputs": inputs, "args": args, "solver": "explicit",
                                                      "priority": None}
            for s in bc["seeds"]}


def _dtt_args(config, fit, a, v_h, solver) -> tuple:
    """(args, inputs) of a DTT of 4.5 (``dtt``'s interface, grip and pins) with crack length a [m]."""
    w = config["wst_interface"]
    d = w["dtt"]
    interface = {"E": d["E"], "k_ratio": w["default"]["k_ratio"], "sigma": d["sigma"], "g_c": d["g_c"], "w_i": d["w_i"]}
    return _dtt_run(config, interface, v_h, fit, {"grip": d["grip"], "pin_height": d["pin_height"],
                                                  "crack_length": a}, solver=solver)


def _dtt_id(a, seed, check=False) -> str:
    """The run id of the DTT with crack length a [m] on seed's packing (check: its rate check's)."""
    return f"{'wst_interface/dtt_check' if check else 'dtt'}/a{number_tag(a * 1e3)}mm_seed{seed}"


def dtt_runs(config, fit) -> dict:
    """dtt/a{a in mm}mm_seed{seed}: the DTTs of 4.5 at every crack length and seed, by ``dtt.solver``
    (explicit: at the campaign's v_h; quasi_static: no rate)."""
    w = config["wst_interface"]
    d = w["dtt"]
    out = {}
    for a in d["crack_length"]:
        args, inputs = _dtt_args(config, fit, a, w["v_h"], d["solver"])
        for s in d["seeds"]:
            out[_dtt_id(a, s)] = {"packing": packing_path(config, w["packing"], s), "inputs": inputs, "args": args,
                                  "solver": d["solver"], "priority": None}
    return out


def dtt_check_runs(config, fit) -> dict:
    """wst_interface/dtt_check/a{a}mm_seed{seed}: the DTTs' rate check, the DTT of ``dtt.rate_check``'s crack
    length and seeds by the explicit engine at its v_h (a converged rate), against which the campaign's DTTs
    of the same specimens are read (``dtt.rate_change``, :func:`dtt_check_pairs`)."""
    w = config["wst_interface"]
    rc = w["dtt"]["rate_check"]
    args, inputs = _dtt_args(config, fit, rc["crack_length"], rc["v_h"], "explicit")
    return {_dtt_id(rc["crack_length"], s, check=True): {"packing": packing_path(config, w["packing"], s),
                                                         "inputs": inputs, "args": args, "solver": "explicit",
                                                         "priority": None} for s in rc["seeds"]}


def dtt_check_pairs(config) -> tuple:
    """(the campaign's DTT files, the rate check's files) of the same specimens, in seed order."""
    rc = config["wst_interface"]["dtt"]["rate_check"]
    return tuple([f"results/{_dtt_id(rc['crack_length'], s, check)}.nc" for s in rc["seeds"]] for check in (False, True))


def runs(config, fit) -> dict:
    """Every run of the campaign; fit: the elastic fit.json (read where calibration.source = fit)."""
    check(config)
    return {**point_runs(config, fit), **servo_runs(config, fit), **band_runs(config, fit), **dtt_runs(config, fit),
            **dtt_check_runs(config, fit)}


# ---------------------------------------------------------------------------------------- what reads them
def band_im_args(config) -> str:
    """Arguments of ``python -m dem im-band``: the IM's resolution, lever and wedge (config interface_model)."""
    im = config["interface_model"]
    return cli_args({"n_springs": im["n_springs"], "x_f": float(im["x_f"]), "wedge_angle_deg": wedge_angle_deg(config)})


def crack_plane_packings(config) -> list:
    """The packings of the default point's specimens (python -m dem crack-plane)."""
    w = config["wst_interface"]
    return [packing_path(config, w["packing"], s) for s in seeds(config, default_tag(config))]


def crack_plane_args(config) -> str:
    """Arguments of ``python -m dem crack-plane`` on the interface specimens (the default point's band)."""
    w = config["wst_interface"]
    return cli_args({"energy_width": config["cohesive_law"]["energy_width"], **w["geometry"],
                     "w_i": w["default"]["w_i"]})


def mean_inputs(config) -> dict:
    """Mean-curve point (a tag, or servo_check) -> its runs' netCDF files."""
    out = {tag: [f"results/wst_interface/{tag}/seed{s}.nc" for s in seeds(config, tag)] for tag in points(config)[0]}
    out["servo_check"] = [f"results/wst_interface/servo_check/seed{s}.nc"
                          for s in config["wst_interface"]["servo_check"]["seeds"]]
    return out


def rate_fast_runs(config) -> list:
    """The default point's sweep runs (the campaign's solver, or its rate) on the servo check's specimens: what
    the servo check's explicit run at the thesis's rate checks (wst_int.rate_change)."""
    tag = default_tag(config)
    return [f"results/wst_interface/{tag}/seed{s}.nc" for s in config["wst_interface"]["servo_check"]["seeds"]
            if s in seeds(config, tag)]


def sweep_means(config) -> list:
    """NAME=MEAN.nc of every sweep point (python -m dem wst-cohesive-figures --sweep)."""
    return [f"{name}=results/wst_interface/{tag}/mean_curve.nc" for name, tags in points(config)[1].items()
            for tag in tags]


def table_points(config) -> list:
    """NAME=MEAN.nc=IM_FIT.json of every sweep point (python -m dem wst-interface-table --points)."""
    return [f"{name}=results/wst_interface/{tag}/mean_curve.nc=results/wst_interface/{tag}/im_fit.json"
            for name, tags in points(config)[1].items() for tag in tags]


def dtt_reference(config) -> str:
    """The IM fit of the WST point of the DTT's interface: the thickness sweep's point with the DTT's w_i, else
    the default point's."""
    pts, members = points(config)
    for tag in members.get("w", []):
        if abs(pts[tag]["w_i"] - config["wst_interface"]["dtt"]["w_i"]) < 1e-12:
            return f"results/wst_interface/{tag}/im_fit.json"
    return f"results/wst_interface/{default_tag(config)}/im_fit.json"
