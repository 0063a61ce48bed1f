"""Interface model IM (thesis 4.4.3), its convergence, its fit to a curve, the experiments it re-reads (4.6,
App. D) and the limits of LEFM (4.2).

  python -m dem im-fit --curve CURVE.nc --out FIT.json [--n-springs 72] [geometry options]
  python -m dem im-convergence [--spec JSON] --out-nc convergence.nc --out-json convergence.json
  python -m dem im-experiments [--spec JSON] --convergence convergence.json --out-nc experiments.nc
                               --out-json experiments.json --metrics metrics.json
  python -m dem im-figures --convergence convergence.nc --experiments experiments.nc --outdir DIR

CURVE.nc (the contract with the DEM campaigns): variables ``F_h`` [N] and ``delta_h`` [m] along the dimension
``step``, attributes ``H``, ``a``, ``w_i``, ``t``, ``W`` [m] (H - a is the ligament, the IM's interface).
``--spec`` is the JSON of the config section ``interface_model`` (the workflow passes it); without it the
thesis's values below are used. Model and choices: dem/analysis/interface_model.py, docs/interface_model.md.
"""
from __future__ import annotations

import copy
import json
import math
import sys

import numpy as np

from dem.errors import ConfigError

#: the thesis's numbers (config section interface_model, config/config.yaml, holds the same)
DEFAULT_SPEC = {
    "n_springs": 72,
    "vertical_force": "wedge",
    "wedge_angle_deg": 14.0,
    "x_f": 0.028,
    "compression_factor": 1.0,
    "n_steps": 2000,
    "convergence": {"H": 0.2, "a": 0.056, "t": 1.0, "w_i": 0.002, "E_i": 2.0e6, "Sigma_i": 1.4e4, "G_i": 15.0,
                    "n_values": list(range(2, 31)) + [40, 50, 72, 100, 200], "n_ref": 1000, "n_points": 400,
                    "tolerance": 0.01},
    "kim": {"H": 0.11, "a": 0.0275, "t": 0.05, "w_i": 0.004, "E_i_over_w_i": 3.4e11, "Sigma_i": 2.48e6,
            "G_i": 238.0},
    "gharbi": {
        "P6": {"H": 0.242, "a": 0.0546, "W": 0.198, "t": 0.151, "E_i_over_w_i": 0.75e9, "Sigma_i": 0.85e5,
               "G_i": 155.0},
        "P7": {"H": 0.233, "a": 0.0546, "W": 0.186, "t": 0.151, "E_i_over_w_i": 1.5e9, "Sigma_i": 0.70e5,
               "G_i": 105.0},
        "P8": {"H": 0.232, "a": 0.0546, "W": 0.186, "t": 0.125, "E_i_over_w_i": 0.75e9, "Sigma_i": 1.20e5,
               "G_i": 220.0},
    },
    "lefm": {"F_max": 2800.0, "b": 0.11, "a": 0.0275, "t": 0.05, "E": 11.0e9, "gammas": [1.0, 6.0],
             "a_max_over_b": 0.9},
    "dtt": {"H": 0.22, "t": 1.0, "w_i": 0.002, "E_i": 1.0e6, "Sigma_i": 1.4e4, "G_i": 5.0},
}


def _merge(base, over):
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out


def load_spec(text):
    """DEFAULT_SPEC merged with the JSON text of --spec (None: the defaults)."""
    if text is None:
        return copy.deepcopy(DEFAULT_SPEC)
    try:
        over = json.loads(text)
    except json.JSONDecodeError as e:
        raise ConfigError(f"--spec is not valid JSON: {e}") from None
    if not isinstance(over, dict):
        raise ConfigError("--spec must be a JSON object (the config section interface_model)")
    return _merge(DEFAULT_SPEC, over)


def _pos(d, key, where):
    v = d.get(key)
    if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v > 0):
        raise ConfigError(f"{where}.{key} = {v!r}; must be a number > 0")
    return float(v)


def make_im(spec, case, where, **over):
    """IM of one case of the spec (H, a, t and E_i_over_w_i or E_i with w_i, Sigma_i, G_i) with the global keys."""
    from dem.analysis.interface_model import IM

    H, t = _pos(case, "H", where), _pos(case, "t", where)
    a = case.get("a", 0.0)
    if "E_i_over_w_i" in case:
        e_w = _pos(case, "E_i_over_w_i", where)
    else:
        e_w = _pos(case, "E_i", where) / _pos(case, "w_i", where)
    kw = dict(n_springs=int(spec["n_springs"]), x_f=float(case.get("x_f", spec["x_f"])),
              vertical_force=case.get("vertical_force", spec["vertical_force"]),
              wedge_angle=math.radians(float(spec["wedge_angle_deg"])),
              compression_factor=float(spec["compression_factor"]))
    kw.update(over)
    try:
        return IM(H=H, a=float(a), t=t, E_i_over_w_i=e_w, Sigma_i=_pos(case, "Sigma_i", where),
                  G_i=_pos(case, "G_i", where), **kw)
    except ValueError as e:
        raise ConfigError(f"{where}: {e}") from None


def _write_json(path, obj):
    from dem.io import atomic_path

    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(obj, indent=2, sort_keys=True, default=float) + "\n")


# ------------------------------------------------------------------------------------------------ im-fit
def add_fit_arguments(p):
    p.add_argument("--curve", required=True, help="netCDF with F_h [N], delta_h [m] along step; attrs H, a, w_i, t, W")
    p.add_argument("--out", required=True, help="JSON of the fitted (E_i/w_i, Sigma_i, G_i)")
    p.add_argument("--n-springs", type=int, default=72, help="IM resolution n (thesis 4.4.4: 72)")
    p.add_argument("--x-f", type=float, default=DEFAULT_SPEC["x_f"], help="horizontal lever of F_v [m]")
    p.add_argument("--y-f", type=float, default=None, help="height of the load point [m] (default: H)")
    p.add_argument("--load-point", choices=("top", "measured", "pivot"), default="top",
                   help="y_f when --y-f is not given: H (top: eq 4.20 refers delta_h to the top face), the "
                        "curve's attribute y_load_at_peak (measured: where the DEM plates' F_h acts at the peak) or "
                        "y_pivot_at_peak, with x_f = x_pivot_at_peak (pivot: the hinge of plates run with "
                        "--plate-rotation free, through which they pass their whole force)")
    p.add_argument("--vertical-force", choices=("wedge", "opening_angle", "none"), default="wedge")
    p.add_argument("--wedge-angle-deg", type=float, default=14.0, help="full wedge angle [deg]")
    p.add_argument("--compression-factor", type=float, default=1.0, help="compressive / tensile spring stiffness")
    p.add_argument("--n-grid", type=int, default=400, help="openings of the model curve")


def fit_main(args) -> int:
    import xarray as xr

    from dem.analysis.interface_model import fit_im
    from dem.provenance import provenance

    if args.n_springs < 2:
        raise ConfigError(f"--n-springs = {args.n_springs}; must be >= 2")
    try:
        ds = xr.open_dataset(args.curve, engine="h5netcdf")
    except (OSError, ValueError) as e:
        raise ConfigError(f"--curve {args.curve}: cannot read it as netCDF ({e})") from None
    with ds:
        for v in ("F_h", "delta_h"):
            if v not in ds or ds[v].dims != ("step",):
                raise ConfigError(f"--curve {args.curve}: needs variable {v} along dimension step "
                                  f"(found variables: {', '.join(ds.data_vars) or 'none'})")
        geo = {}
        for k in ("H", "a", "w_i", "t", "W"):
            if k not in ds.attrs:
                raise ConfigError(f"--curve {args.curve}: attribute {k} [m] is missing (need H, a, w_i, t, W)")
            geo[k] = float(ds.attrs[k])
        d, f = ds["delta_h"].values.astype(float), ds["F_h"].values.astype(float)
        y_f, x_f = args.y_f, args.x_f
        if y_f is None and args.load_point == "measured":
            y_f = float(ds.attrs.get("y_load_at_peak", math.nan))
            if not math.isfinite(y_f):
                raise ConfigError(f"--curve {args.curve}: --load-point measured needs the attribute "
                                  "y_load_at_peak [m] (a WST curve of python -m dem wst-cohesive / -mean)")
        if y_f is None and args.load_point == "pivot":
            if str(ds.attrs.get("plate_rotation", "held")) != "free":
                raise ConfigError(f"--curve {args.curve}: --load-point pivot is for plates run with "
                                  f"--plate-rotation free (this curve: plate_rotation = "
                                  f"{ds.attrs.get('plate_rotation', 'held')!r}); a held plate also carries a couple")
            y_f = float(ds.attrs.get("y_pivot_at_peak", math.nan))
            x_f = float(ds.attrs.get("x_pivot_at_peak", math.nan))
            if not (math.isfinite(y_f) and math.isfinite(x_f)):
                raise ConfigError(f"--curve {args.curve}: --load-point pivot needs the attributes y_pivot_at_peak, "
                                  "x_pivot_at_peak [m] (python -m dem wst-cohesive / -mean)")
    if not 0 <= geo["a"] < geo["H"]:
        raise ConfigError(f"--curve {args.curve}: a = {geo['a']} m must be in [0, H = {geo['H']} m)")
    try:
        res = fit_im(d, f, geo["H"], geo["a"], geo["t"], n_springs=args.n_springs, x_f=x_f, y_f=y_f,
                     vertical_force=args.vertical_force, wedge_angle=math.radians(args.wedge_angle_deg),
                     compression_factor=args.compression_factor, n_grid=args.n_grid, w_i=geo["w_i"])
    except ValueError as e:
        raise ConfigError(f"--curve {args.curve}: {e}") from None
    res["curve"] = str(args.curve)
    res["W"] = geo["W"]
    res["w_i"] = geo["w_i"]
    res["units"] = {"E_i_over_w_i": "Pa/m", "E_i": "Pa", "Sigma_i": "Pa", "G_i": "N/m", "residual": "1"}
    res["provenance"] = provenance({k: v for k, v in vars(args).items() if not k.startswith("_")})
    _write_json(args.out, res)
    print(f"E_i/w_i = {res['E_i_over_w_i']:.4g} Pa/m  Sigma_i = {res['Sigma_i']:.4g} Pa  G_i = {res['G_i']:.4g} N/m"
          f"  residual = {res['residual']:.3g}", file=sys.stderr)
    return 0


# ------------------------------------------------------------------------------------------------ im-band
def add_band_arguments(p):
    p.add_argument("--dtt", required=True, help="netCDF of a uniform-opening DTT of the band (wst-cohesive --test "
                   "dtt --grip edges --crack-length 0 --profile-bins N): the band's law and strength profile")
    p.add_argument("--wst", required=True, help="netCDF of the WST of the same specimen (wst-cohesive "
                   "--profile-bins N): F_h, y_load_at_peak, the crack plane's forces at the peak")
    p.add_argument("--out", required=True, help="JSON: the band law, the IM peaks and the DEM's")
    p.add_argument("--metrics", default=None, help="flat JSON of the metrics (prefix wst_int.band_)")
    p.add_argument("--n-springs", type=int, default=72, help="IM resolution n")
    p.add_argument("--x-f", type=float, default=DEFAULT_SPEC["x_f"], help="horizontal lever of F_v [m]")
    p.add_argument("--wedge-angle-deg", type=float, default=14.0, help="full wedge angle [deg]")


def _read_run(path, what):
    """F_h, delta_h, attributes and the crack plane's forces at the peak of a wst-cohesive run file."""
    import xarray as xr

    try:
        ds = xr.open_dataset(path, engine="h5netcdf")
    except (OSError, ValueError) as e:
        raise ConfigError(f"--{what} {path}: cannot read it as netCDF ({e})") from None
    with ds:
        missing = [v for v in ("F_h", "delta_h", "F_plane") if v not in ds]
        if missing:
            raise ConfigError(f"--{what} {path}: variable(s) {', '.join(missing)} missing"
                              + (" (run wst-cohesive with --profile-bins N > 0)" if "F_plane" in missing else ""))
        out = {"delta_h": ds["delta_h"].values.astype(float), "F_h": ds["F_h"].values.astype(float),
               "attrs": dict(ds.attrs)}
        k = int(np.argmax(out["F_h"]))
        out["k"] = k
        out["plane"] = ds["F_plane"].values[k].astype(float)
        out["y_plane"] = ds["y_plane"].values.astype(float)
        out["edges"] = np.asarray(ds["F_plane"].attrs["bin_edges"], float)
    for key in ("H", "a", "t", "ligament"):
        if key not in out["attrs"]:
            raise ConfigError(f"--{what} {path}: attribute {key} missing")
    return out


def band_main(args) -> int:
    """The IM's assumptions one at a time against a DEM WST: the band law of a uniform-opening DTT of the
    same specimen spread evenly (the thesis's IM), placed where the DTT's crack plane carries it (spring
    weights from its force profile), and referred to the DEM's own lever (the height of the resultant of
    the forces across the crack plane at the WST's peak) instead of the plates' load point."""
    from dataclasses import replace

    from dem.analysis.interface_model import IM, band_law_from_curve, im_curve, weights_from_profile
    from dem.provenance import provenance

    if args.n_springs < 2:
        raise ConfigError(f"--n-springs = {args.n_springs}; must be >= 2")
    dtt = _read_run(args.dtt, "dtt")
    wst = _read_run(args.wst, "wst")
    if dtt["attrs"].get("test") != "dtt" or float(dtt["attrs"]["a"]) != 0.0:
        raise ConfigError(f"--dtt {args.dtt}: needs a DTT with a = 0 (found test = {dtt['attrs'].get('test')!r}, "
                          f"a = {dtt['attrs']['a']!r})")
    if wst["attrs"].get("test") != "wst":
        raise ConfigError(f"--wst {args.wst}: needs a WST run (found test = {wst['attrs'].get('test')!r})")
    t = float(wst["attrs"]["t"])
    try:
        law = band_law_from_curve(dtt["delta_h"], dtt["F_h"], float(dtt["attrs"]["ligament"]),
                                  float(dtt["attrs"]["t"]))
    except ValueError as e:
        raise ConfigError(f"--dtt {args.dtt}: {e} (a DTT whose peak is an inertial spike of the grips' start: "
                          "lower its v_h)") from None
    if law["end_fraction"] > 0.1:
        raise ConfigError(f"--dtt {args.dtt}: the curve ends at {law['end_fraction']:.0%} of its peak; the band's "
                          "G_i needs complete separation (raise --delta-max of the DTT)")
    y_f = float(wst["attrs"].get("y_load_at_peak", math.nan))
    if not math.isfinite(y_f):
        raise ConfigError(f"--wst {args.wst}: attribute y_load_at_peak missing")
    H, a = float(wst["attrs"]["H"]), float(wst["attrs"]["a"])
    base = IM(H=H, a=a, t=t, E_i_over_w_i=law["E_i_over_w_i"], Sigma_i=law["Sigma_i"], G_i=law["G_i"],
              n_springs=args.n_springs, x_f=args.x_f, y_f=y_f, wedge_angle=math.radians(args.wedge_angle_deg))
    # the DTT's crack plane at its peak: force per unit height relative to the band's mean strength
    try:
        w = weights_from_profile(base, dtt["edges"], dtt["plane"], stress=law["Sigma_i"])
    except ValueError as e:
        raise ConfigError(f"--dtt {args.dtt}: {e}") from None
    # the WST's crack plane at its peak: the resultant of the crossing forces and its height
    f_w, y_w = wst["plane"], wst["y_plane"]
    f_sum = float(f_w.sum())
    lever = float(np.sum(f_w * y_w) / f_sum)
    d_peak = float(wst["delta_h"][wst["k"]])
    grid = np.linspace(0.0, 3.0 * d_peak, 900)
    cases = {"uniform": base, "profile": replace(base, weights=w)}
    note = ""
    if lever > (H - a) * (1.0 - 0.5 / args.n_springs):
        cases["profile_dem_lever"] = replace(base, weights=w, y_f=lever, vertical_force="none")
    else:  # springs alone cannot put their resultant inside the ligament: the support / plates carry the moment
        note = (f"the crossing forces' resultant acts at {lever:.4g} m, inside the ligament (H - a = {H - a:.4g} m): "
                "no rigid-halves IM has that lever; profile_dem_lever not computed")
        print(f"im-band: {note}", file=sys.stderr)
    peaks = {k: im_curve(m, grid).peak for k, m in cases.items()}
    peaks.setdefault("profile_dem_lever", None)
    f_max = float(wst["F_h"][wst["k"]])
    res = {
        "band_law": law, "dtt": str(args.dtt), "wst": str(args.wst),
        "F_h_max_dem": f_max, "plane_sum_at_peak": f_sum, "lever_dem": lever, "y_load_at_peak": y_f,
        "lever_im": y_f + math.tan(0.5 * math.radians(args.wedge_angle_deg)) * args.x_f,
        "im_peak": peaks, "im_peak_over_dem": {k: None if v is None else v / f_max for k, v in peaks.items()},
        "note": note,
        "units": {"E_i_over_w_i": "Pa/m", "Sigma_i": "Pa", "G_i": "N/m", "F": "N", "lever": "m"},
        "provenance": provenance({k: v for k, v in vars(args).items() if not k.startswith("_")}),
    }
    _write_json(args.out, res)
    if args.metrics:
        ratio = res["im_peak_over_dem"]
        sigma_in = dtt["attrs"].get("int_sigma")
        _write_json(args.metrics, {"wst_int.band_im_uniform_over_dem": ratio["uniform"],
                                   "wst_int.band_im_profile_over_dem": ratio["profile"],
                                   "wst_int.band_im_dem_lever_over_dem": ratio["profile_dem_lever"],
                                   "wst_int.band_Sigma_over_input": None if sigma_in is None
                                   else law["Sigma_i"] / float(sigma_in)})
    lever_peak = peaks["profile_dem_lever"] or math.nan
    print(f"band law: E_i/w_i {law['E_i_over_w_i']:.4g} Pa/m, Sigma_i {law['Sigma_i']:.4g} Pa, G_i {law['G_i']:.4g} "
          f"N/m; IM peaks {peaks['uniform']:.0f} / {peaks['profile']:.0f} / {lever_peak:.0f} N (uniform / DTT "
          f"profile / and the DEM's lever {lever * 1e3:.1f} mm) against the DEM's {f_max:.0f} N", file=sys.stderr)
    return 0


# ----------------------------------------------------------------------------------------- im-convergence
def add_convergence_arguments(p):
    p.add_argument("--spec", default=None, help="JSON of the config section interface_model")
    p.add_argument("--out-nc", required=True)
    p.add_argument("--out-json", required=True)


def convergence_main(args) -> int:
    import xarray as xr

    from dem.analysis.interface_model import convergence_study
    from dem.io import write_netcdf
    from dem.provenance import provenance

    spec = load_spec(args.spec)
    cs = spec["convergence"]
    ns = cs["n_values"]
    if not (isinstance(ns, list) and len(ns) >= 2 and all(isinstance(n, int) and n >= 2 for n in ns)):
        raise ConfigError(f"interface_model.convergence.n_values = {ns!r}; must be a list of >= 2 integers >= 2")
    if not (isinstance(cs["n_ref"], int) and cs["n_ref"] > max(ns)):
        raise ConfigError(f"interface_model.convergence.n_ref = {cs['n_ref']!r}; must be an integer > "
                          f"max(n_values) = {max(ns)}")
    tol = _pos(cs, "tolerance", "interface_model.convergence")
    im = make_im(spec, cs, "interface_model.convergence")
    r = convergence_study(im, ns, n_ref=cs["n_ref"], n_points=int(cs["n_points"]), tolerance=tol)
    nvals = np.array([row["n"] for row in r["rows"]])
    prov = provenance(spec)
    ds = xr.Dataset(
        {"F_h": (("n", "step"), np.array([row["F_h"] for row in r["rows"]]),
                 {"units": "N", "long_name": "IM opening force for n springs"}),
         "F_h_ref": ("step", r["reference"], {"units": "N", "long_name": f"IM opening force, n_ref = {r['n_ref']}"}),
         "l2": ("n", np.array([row["l2"] for row in r["rows"]]),
                {"units": "1", "long_name": "||F_n - F_ref||_2 / ||F_ref||_2"}),
         "peak_error": ("n", np.array([row["peak"] for row in r["rows"]]),
                        {"units": "1", "long_name": "|max F_n - max F_ref| / max F_ref"})},
        coords={"n": ("n", nvals, {"long_name": "number of springs"}),
                "delta_h": ("step", r["delta_h"], {"units": "m", "long_name": "imposed opening"})},
        attrs={"title": "IM convergence in the number of springs (thesis 4.4.3.5, Figure 4.18)",
               "converged_n": -1 if r["converged_n"] is None else int(r["converged_n"]),
               "tolerance": tol, "n_ref": r["n_ref"], **prov},
    )
    write_netcdf(ds, args.out_nc)
    _write_json(args.out_json, {
        "converged_n": r["converged_n"], "tolerance": tol, "n_ref": r["n_ref"],
        "criterion": "smallest n of n_values such that it and every larger n have l2 <= tolerance and "
                     "peak_error <= tolerance against n_ref",
        "rows": [{"n": row["n"], "l2": row["l2"], "peak_error": row["peak"], "converged": row["converged"]}
                 for row in r["rows"]],
        "peak_ref": float(np.max(r["reference"])), "provenance": prov})
    print(f"converged n = {r['converged_n']} (tolerance {tol:g})", file=sys.stderr)
    return 0


# ----------------------------------------------------------------------------------------- im-experiments
def _case_summary(im, c):
    L = im.ligament
    return {"peak_F_h": c.peak, "delta_h_at_peak": c.delta_at_peak, "work_F_h": c.work(),
            "work_F_v": c.work_vertical(), "dissipated": c.dissipated, "fracture_energy": im.fracture_energy(),
            "released_per_ligament_area": c.work() / (L * im.t), "ligament": L,
            "delta_end": float(c.delta_h[-1]), "F_h_end": float(c.F_h[-1]),
            "E_i_over_w_i": im.E_i_over_w_i, "Sigma_i": im.Sigma_i, "G_i": im.G_i, "H": im.H, "a": im.a,
            "t": im.t, "n_springs": im.n_springs, "x_f": im.x_f, "y_f": im.load_height,
            "vertical_force": im.vertical_force, "elastic_slope": im.elastic_slope()}


def add_experiments_arguments(p):
    p.add_argument("--spec", default=None, help="JSON of the config section interface_model")
    p.add_argument("--convergence", default=None, help="convergence.json of im-convergence (for the metrics)")
    p.add_argument("--out-nc", required=True)
    p.add_argument("--out-json", required=True)
    p.add_argument("--metrics", required=True, help="flat JSON of the scorecard rows (im.converged_n, kim.K_IC)")


def experiments_main(args) -> int:
    from dataclasses import replace
    from pathlib import Path

    import xarray as xr

    from dem.analysis import lefm
    from dem.analysis.interface_model import homogeneous_curve, im_curve
    from dem.io import write_netcdf
    from dem.provenance import provenance

    spec = load_spec(args.spec)
    n_steps = int(spec["n_steps"])
    cases = {"kim": make_im(spec, spec["kim"], "interface_model.kim")}
    for name, case in spec["gharbi"].items():
        cases[name] = make_im(spec, case, f"interface_model.gharbi.{name}")
    out, curves = {"cases": {}}, {}
    for name, im in cases.items():
        c = im_curve(im, n_steps=n_steps)
        curves[name] = c
        out["cases"][name] = _case_summary(im, c)
    for name, case in spec["gharbi"].items():
        out["cases"][name]["W"] = float(case.get("W", float("nan")))
    # sensitivity of Kim's curve to the choices the thesis does not state (x_f, the vertical force)
    kim = cases["kim"]
    sens = {}
    for label, over in {"x_f=0": {"x_f": 0.0}, "vertical_force=none": {"vertical_force": "none"},
                        "vertical_force=opening_angle": {"vertical_force": "opening_angle"},
                        "n_springs=200": {"n_springs": 200}}.items():
        c = im_curve(replace(kim, **over), n_steps=n_steps)
        sens[label] = {"peak_F_h": c.peak, "work_F_h": c.work()}
    out["kim_sensitivity"] = sens
    # Section 4.2: K_IC from eq 4.1 and the LEFM curves with G = Gamma K^2 / E
    ls = spec["lefm"]
    F_max, b, a0, t, E = (_pos(ls, k, "interface_model.lefm") for k in ("F_max", "b", "a", "t", "E"))
    if not 0 < a0 < b:
        raise ConfigError(f"interface_model.lefm.a = {a0} m; must be in (0, b = {b} m)")
    k_ic = float(lefm.k_eq41(F_max, a0, b, t))
    gammas = [float(g) for g in ls["gammas"]]
    lefm_d, lefm_f, lefm_rows = [], [], []
    for g in gammas:
        d, f, a = lefm.lefm_gamma_curve(k_ic, E, b, a0, t, gamma=g, a_max=float(ls["a_max_over_b"]) * b, n=400)
        lefm_d.append(d)
        lefm_f.append(f)
        lefm_rows.append({"gamma": g, "G": g * k_ic**2 / E, "delta_h_at_peak": float(d[1]),
                          "delta_h_end": float(d[-1]), "F_h_end": float(f[-1]),
                          "released": float(np.trapezoid(f, d) - 0.5 * f[-1] * d[-1])})
    out["lefm"] = {"K_IC": k_ic, "f_a_over_b": float(lefm.wst_f_eq41(a0 / b)), "a_over_b": a0 / b, "E": E,
                   "gamma_equivalent_kim": kim.G_i * E / k_ic**2, "curves": lefm_rows,
                   "kim_peak_over_F_max": out["cases"]["kim"]["peak_F_h"] / F_max}
    # Section 4.5: the homogeneous IM of the direct tension test (every spring at once)
    dt = spec["dtt"]
    H_d, t_d = _pos(dt, "H", "interface_model.dtt"), _pos(dt, "t", "interface_model.dtt")
    e_w = _pos(dt, "E_i", "interface_model.dtt") / _pos(dt, "w_i", "interface_model.dtt")
    s_d, g_d = _pos(dt, "Sigma_i", "interface_model.dtt"), _pos(dt, "G_i", "interface_model.dtt")
    d_dtt = np.linspace(0.0, 1.2 * 2 * g_d / s_d, 601)
    try:
        f_dtt = homogeneous_curve(d_dtt, H_d, t_d, e_w, s_d, g_d)
    except ValueError as e:
        raise ConfigError(f"interface_model.dtt: {e}") from None
    out["dtt_homogeneous"] = {"peak_F_h": float(f_dtt.max()), "peak_stress": s_d, "area": float(np.trapezoid(f_dtt, d_dtt)),
                              "G_i_H_t": g_d * H_d * t_d}
    conv = None
    if args.convergence:
        try:
            conv = json.loads(Path(args.convergence).read_text())["converged_n"]
        except (OSError, KeyError, json.JSONDecodeError) as e:
            raise ConfigError(f"--convergence {args.convergence}: cannot read converged_n ({e})") from None
    prov = provenance(spec)
    names = list(cases)
    width = max(c.delta_h.size for c in curves.values())

    def pad(a):
        return np.concatenate([a, np.full(width - a.size, np.nan)])

    ds = xr.Dataset(
        {"delta_h": (("case", "step"), np.array([pad(curves[n].delta_h) for n in names]),
                     {"units": "m", "long_name": "imposed opening at the load point"}),
         "F_h": (("case", "step"), np.array([pad(curves[n].F_h) for n in names]),
                 {"units": "N", "long_name": "IM opening force"}),
         "F_v": (("case", "step"), np.array([pad(curves[n].F_v) for n in names]),
                 {"units": "N", "long_name": "IM vertical force"}),
         "peak_F_h": ("case", np.array([curves[n].peak for n in names]), {"units": "N"}),
         "work_F_h": ("case", np.array([curves[n].work() for n in names]),
                      {"units": "J", "long_name": "area under F_h(delta_h) to separation"}),
         "delta_h_lefm": (("gamma", "point"), np.array(lefm_d), {"units": "m"}),
         "F_h_lefm": (("gamma", "point"), np.array(lefm_f), {"units": "N",
                                                            "long_name": "LEFM curve, eq 4.1, G = Gamma K^2/E"}),
         "delta_h_dtt": ("point_dtt", d_dtt, {"units": "m"}),
         "F_h_dtt": ("point_dtt", f_dtt, {"units": "N", "long_name": "homogeneous IM of the direct tension test"})},
        coords={"case": ("case", np.array(names, dtype=object)), "gamma": ("gamma", np.array(gammas))},
        attrs={"title": "Interface model re-reading Kim's and Gharbi's WSTs; limits of LEFM (thesis 4.2, 4.6, "
                        "App. D)", "K_IC": k_ic, "K_IC_units": "Pa m^0.5", "summary": json.dumps(out, default=float),
               **prov},
    )
    write_netcdf(ds, args.out_nc)
    out["provenance"] = prov
    _write_json(args.out_json, out)
    _write_json(args.metrics, {"kim.K_IC": k_ic, "im.converged_n": conv})
    for n in names:
        s = out["cases"][n]
        print(f"{n}: peak {s['peak_F_h']:.4g} N at {s['delta_h_at_peak'] * 1e3:.4g} mm, released {s['work_F_h']:.4g} J",
              file=sys.stderr)
    print(f"K_IC (eq 4.1) = {k_ic / 1e6:.4g} MPa m^0.5", file=sys.stderr)
    return 0


# --------------------------------------------------------------------------------------------- im-figures
def add_figures_arguments(p):
    p.add_argument("--convergence", required=True, help="convergence.nc of im-convergence")
    p.add_argument("--experiments", required=True, help="experiments.nc of im-experiments")
    p.add_argument("--spec", default=None, help="JSON of the config section interface_model")
    p.add_argument("--outdir", required=True)


def _save(fig, path):
    from dem.plotting import save_figure

    save_figure(fig, path)


def figures_main(args) -> int:
    from dataclasses import replace
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.analysis.interface_model import IM, im_curve

    outdir = Path(args.outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    spec = load_spec(args.spec)
    # Figure 4.18: convergence in n
    with xr.open_dataset(args.convergence, engine="h5netcdf") as c:
        d, F, ns, ref = c["delta_h"].values, c["F_h"].values, c["n"].values, c["F_h_ref"].values
        l2, conv, nref = c["l2"].values, int(c.attrs["converged_n"]), int(c.attrs["n_ref"])
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    show = [n for n in (2, 3, 5, 10, 15, 20, 25, 72) if n in ns]
    for k, n in enumerate(show):
        ax.plot(d * 1e3, F[list(ns).index(n)], lw=0.9, color=f"C{k}", label=f"n = {n}")
    ax.plot(d * 1e3, ref, "k--", lw=0.8, label=f"n = {nref} (reference)")
    ax.set_xlabel(r"$\delta_h$ [mm]")
    ax.set_ylabel(r"$F_h$ [N]")
    ax.set_title("IM, Figure 4.18 parameters", fontsize=9)
    ax.legend(fontsize=7)
    ax2.loglog(ns, l2, "o-", ms=3)
    ax2.axhline(float(spec["convergence"]["tolerance"]), color="k", lw=0.6)
    if conv > 0:
        ax2.axvline(conv, color="C3", lw=0.6, label=f"converged n = {conv}")
    ax2.axvline(20, color="0.5", ls=":", lw=0.8, label="thesis: above 20")
    ax2.set_xlabel("number of springs n")
    ax2.set_ylabel(r"$\|F_n - F_{ref}\|_2 / \|F_{ref}\|_2$")
    ax2.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, outdir / "fig4_18_convergence.png")

    # Figures 4.19-4.21 (panel a, IM only): the IM parameters of Tables 4.1-4.3 in the geometry of 4.4.4
    base = IM(H=0.22, a=0.056, t=1.0, E_i_over_w_i=8e5 / 0.002, Sigma_i=1.16e4, G_i=6.6,
              n_springs=int(spec["n_springs"]), x_f=float(spec["x_f"]), vertical_force=spec["vertical_force"],
              wedge_angle=math.radians(float(spec["wedge_angle_deg"])),
              compression_factor=float(spec["compression_factor"]))
    d44 = np.linspace(0.0, 0.012, 600)
    sweeps = {
        "fig4_19_stiffness.png": ("E_i", [dict(E_i_over_w_i=e / 0.002) for e in (8e5, 8e6, 8e7)],
                                  ["8e5", "8e6", "8e7"], "Pa (Table 4.1, 2 w_i = 4 mm)"),
        "fig4_20_strength.png": ("Sigma_i", [dict(Sigma_i=s) for s in (0.70e4, 1.16e4, 1.62e4, 2.10e4, 2.56e4)],
                                 ["0.70e4", "1.16e4", "1.62e4", "2.10e4", "2.56e4"], "Pa (Table 4.2)"),
        "fig4_21_energy.png": ("G_i", [dict(Sigma_i=1.62e4, G_i=g) for g in (1.5, 6.0, 11.8, 17.5, 23.0)],
                               ["1.5", "6.0", "11.8", "17.5", "23.0"], "N/m (Table 4.3)"),
    }
    for fname, (sym, overs, labels, unit) in sweeps.items():
        fig, ax = plt.subplots(figsize=(5, 4))
        for k, (over, lab) in enumerate(zip(overs, labels)):
            c = im_curve(replace(base, **over), d44)
            ax.plot(d44 * 1e3, c.F_h, color=f"C{k}", lw=1, label=f"{sym} = {lab}")
        ax.set_xlabel(r"$\delta_h$ [mm]")
        ax.set_ylabel(r"$F_h$ [N]")
        ax.set_title(f"IM (n = {base.n_springs}) with the IM parameters of the thesis, {unit}", fontsize=8)
        ax.legend(fontsize=7)
        fig.tight_layout()
        _save(fig, outdir / fname)

    with xr.open_dataset(args.experiments, engine="h5netcdf") as e:
        names = [str(v) for v in e["case"].values]
        dd, FF = e["delta_h"].values, e["F_h"].values
        gam, dl, fl = e["gamma"].values, e["delta_h_lefm"].values, e["F_h_lefm"].values
        summary = json.loads(e.attrs["summary"])
    # Figure 4.26: Gharbi's P6, P7, P8 (IM only: the thesis holds no experimental curves)
    fig, ax = plt.subplots(figsize=(5, 4))
    for k, n in enumerate(nm for nm in names if nm != "kim"):
        i = names.index(n)
        s = summary["cases"][n]
        ax.plot(dd[i] * 1e3, FF[i] / 1e3, color=f"C{k}", lw=1,
                label=f"{n}: peak {s['peak_F_h'] / 1e3:.2f} kN, {s['work_F_h']:.1f} J")
    ax.set_xlim(0, 10)
    ax.set_xlabel(r"$\delta_h$ [mm]")
    ax.set_ylabel(r"$F_h$ [kN]")
    ax.set_title("IM with Table 4.6 parameters (Gharbi's WST geometry, Table 4.5)", fontsize=8)
    ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, outdir / "fig4_26_gharbi.png")
    # Figure D.1 (and 4.1b): Kim's WST, IM and LEFM with Gamma = 1, 6
    i = names.index("kim")
    fig, ax = plt.subplots(figsize=(5, 4))
    s = summary["cases"]["kim"]
    ax.plot(dd[i] * 1e3, FF[i] / 1e3, "k", lw=1.2, label=f"IM: peak {s['peak_F_h'] / 1e3:.2f} kN")
    for k, g in enumerate(gam):
        ax.plot(dl[k] * 1e3, fl[k] / 1e3, "--", color=f"C{k}", lw=1, label=f"LEFM, Gamma = {g:g}")
    ax.axhline(2.8, color="0.6", lw=0.6, ls=":", label=r"$F_h^{max}$ = 2.8 kN (Section 4.2)")
    ax.set_xlim(0, 1.0)
    ax.set_xlabel(r"$\delta_h$ [mm]")
    ax.set_ylabel(r"$F_h$ [kN]")
    ax.set_title(f"Kim's WST (App. D); K_IC = {summary['lefm']['K_IC'] / 1e6:.3f} MPa m^0.5, "
                 f"E = {summary['lefm']['E'] / 1e9:g} GPa", fontsize=8)
    ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, outdir / "figD_1_kim.png")
    return 0
