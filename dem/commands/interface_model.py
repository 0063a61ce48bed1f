"""Commands of the interface model IM (thesis 4.4.3): its fit to a curve, against a DEM band, its convergence, the
experiments it re-reads (4.6, App. D), the limits of LEFM (4.2) and its figures.

  python -m dem im-fit --curve CURVE.nc --out FIT.json [--n-springs 72] [geometry options]
  python -m dem im-band --dtt DTT.nc --wst WST.nc --out band.json [--metrics metrics.json]
  python -m dem im-convergence [--spec JSON] --out-nc convergence.nc --out-json convergence.json
  python -m dem im-experiments [--spec JSON] --convergence convergence.json --out-nc experiments.nc
                               --out-json experiments.json --metrics metrics.json
  python -m dem im-figures --convergence convergence.nc --experiments experiments.nc --outdir DIR

CURVE.nc (the contract with the DEM campaigns): variables ``F_h`` [N] and ``delta_h`` [m] along the dimension
``step``, attributes ``H``, ``a``, ``w_i``, ``t``, ``W`` [m] (H - a is the ligament, the IM's interface).
``--spec`` is the JSON of the config section ``interface_model`` (the workflow passes it); without it the
thesis's values are used (dem.analysis.interface_model_experiments.DEFAULT_SPEC). Model and choices:
dem.analysis.interface_model, docs/interface_model.md.
"""
from __future__ import annotations

import json
import math
import sys

import numpy as np

from dem.analysis.interface_model import DEFAULT_WEDGE_ANGLE, DEFAULT_X_F
from dem.errors import ConfigError


# ------------------------------------------------------------------------------------------------ im-fit
def add_fit_arguments(p):
    p.add_argument("--curve", required=True, help="netCDF with F_h [N], delta_h [m] along step; attrs H, a, w_i, t, W")
    p.add_argument("--out", required=True, help="JSON of the fitted (E_i/w_i, Sigma_i, G_i)")
    p.add_argument("--n-springs", type=int, default=72, help="IM resolution n (thesis 4.4.4: 72)")
    p.add_argument("--x-f", type=float, default=DEFAULT_X_F, help="horizontal lever of F_v [m]")
    p.add_argument("--y-f", type=float, default=None, help="height of the load point [m] (default: H)")
    p.add_argument("--load-point", choices=("top", "measured", "pivot"), default="top",
                   help="y_f when --y-f is not given: H (top: eq 4.20 refers delta_h to the top face), the "
                        "curve's attribute y_load_at_peak (measured: where the DEM plates' F_h acts at the peak) or "
                        "y_pivot_at_peak, with x_f = x_pivot_at_peak (pivot: the hinge of plates run with "
                        "--plate-rotation free, through which they pass their whole force)")
    p.add_argument("--vertical-force", choices=("wedge", "opening_angle", "none"), default="wedge")
    p.add_argument("--wedge-angle-deg", type=float, default=math.degrees(DEFAULT_WEDGE_ANGLE),
                   help="full wedge angle [deg] (config interface_model.wedge_angle_deg)")
    p.add_argument("--compression-factor", type=float, default=1.0, help="compressive / tensile spring stiffness")
    p.add_argument("--n-grid", type=int, default=400, help="openings of the model curve")


def fit_main(args) -> int:
    import xarray as xr

    from dem.analysis.interface_model import fit_im
    from dem.io import write_json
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
    write_json(args.out, res)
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
    p.add_argument("--x-f", type=float, default=DEFAULT_X_F, help="horizontal lever of F_v [m]")
    p.add_argument("--wedge-angle-deg", type=float, default=math.degrees(DEFAULT_WEDGE_ANGLE),
                   help="full wedge angle [deg] (config interface_model.wedge_angle_deg)")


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
        out = {"path": str(path), "delta_h": ds["delta_h"].values.astype(float),
               "F_h": ds["F_h"].values.astype(float), "attrs": dict(ds.attrs)}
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
    """The IM's assumptions one at a time against a DEM WST (dem.analysis.wst_interface.band_check)."""
    from dem.analysis.wst_interface import band_check
    from dem.io import write_json
    from dem.provenance import provenance

    if args.n_springs < 2:
        raise ConfigError(f"--n-springs = {args.n_springs}; must be >= 2")
    res, metrics = band_check(_read_run(args.dtt, "dtt"), _read_run(args.wst, "wst"), args.n_springs, args.x_f,
                              math.radians(args.wedge_angle_deg))
    if res["note"]:
        print(f"im-band: {res['note']}", file=sys.stderr)
    res["provenance"] = provenance({k: v for k, v in vars(args).items() if not k.startswith("_")})
    write_json(args.out, res)
    if args.metrics:
        write_json(args.metrics, metrics)
    law, peaks = res["band_law"], res["im_peak"]
    lever_peak = peaks["profile_dem_lever"] or math.nan
    print(f"band law: E_i/w_i {law['E_i_over_w_i']:.4g} Pa/m, Sigma_i {law['Sigma_i']:.4g} Pa, G_i {law['G_i']:.4g} "
          f"N/m; IM peaks {peaks['uniform']:.0f} / {peaks['profile']:.0f} / {lever_peak:.0f} N (uniform / DTT "
          f"profile / and the DEM's lever {res['lever_dem'] * 1e3:.1f} mm) against the DEM's {res['F_h_max_dem']:.0f} N",
          file=sys.stderr)
    return 0


# ----------------------------------------------------------------------------------------- im-convergence
def add_convergence_arguments(p):
    p.add_argument("--spec", default=None, help="JSON of the config section interface_model")
    p.add_argument("--out-nc", required=True)
    p.add_argument("--out-json", required=True)


def convergence_main(args) -> int:
    from dem.analysis.interface_model_experiments import convergence, load_spec
    from dem.io import write_json, write_netcdf
    from dem.provenance import provenance

    spec = load_spec(args.spec)
    ds, summary = convergence(spec)
    prov = provenance(spec)
    ds.attrs.update(prov)
    write_netcdf(ds, args.out_nc)
    write_json(args.out_json, {**summary, "provenance": prov})
    print(f"converged n = {summary['converged_n']} (tolerance {summary['tolerance']:g})", file=sys.stderr)
    return 0


# ----------------------------------------------------------------------------------------- im-experiments
def add_experiments_arguments(p):
    p.add_argument("--spec", default=None, help="JSON of the config section interface_model")
    p.add_argument("--convergence", default=None, help="convergence.json of im-convergence (for the metrics)")
    p.add_argument("--out-nc", required=True)
    p.add_argument("--out-json", required=True)
    p.add_argument("--metrics", required=True, help="flat JSON of the scorecard rows (im.converged_n, kim.K_IC)")


def experiments_main(args) -> int:
    from pathlib import Path

    from dem.analysis.interface_model_experiments import experiments, load_spec
    from dem.io import write_json, write_netcdf
    from dem.provenance import provenance

    spec = load_spec(args.spec)
    conv = None
    if args.convergence:
        try:
            conv = json.loads(Path(args.convergence).read_text())["converged_n"]
        except (OSError, KeyError, json.JSONDecodeError) as e:
            raise ConfigError(f"--convergence {args.convergence}: cannot read converged_n ({e})") from None
    ds, out, metrics = experiments(spec, conv)
    prov = provenance(spec)
    ds.attrs.update(prov)
    write_netcdf(ds, args.out_nc)
    write_json(args.out_json, {**out, "provenance": prov})
    write_json(args.metrics, metrics)
    for n, s in out["cases"].items():
        print(f"{n}: peak {s['peak_F_h']:.4g} N at {s['delta_h_at_peak'] * 1e3:.4g} mm, released {s['work_F_h']:.4g} J",
              file=sys.stderr)
    print(f"K_IC (eq 4.1) = {out['lefm']['K_IC'] / 1e6:.4g} MPa m^0.5", file=sys.stderr)
    return 0


# --------------------------------------------------------------------------------------------- im-figures
def add_figures_arguments(p):
    p.add_argument("--convergence", required=True, help="convergence.nc of im-convergence")
    p.add_argument("--experiments", required=True, help="experiments.nc of im-experiments")
    p.add_argument("--spec", default=None, help="JSON of the config section interface_model")
    p.add_argument("--outdir", required=True)


def figures_main(args) -> int:
    from dem.analysis.interface_model_experiments import load_spec
    from dem.analysis.interface_model_figures import figures

    figures(args.outdir, args.convergence, args.experiments, load_spec(args.spec))
    return 0
