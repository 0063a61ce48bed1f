"""Brittle wedge-splitting tests (thesis 3.6) against LEFM (eq 3.20, 3.21).

  python -m dem wst-brittle --packing P.h5 --a-over-b 0.5 --e-cmod E --k-ratio K --fn-max F --fs-max F
                            [--v-h V] [geometry options] --out RUN.nc
  python -m dem wst-brittle-aggregate --crack-fit fit.json --out wst_brittle.nc --metrics metrics.json RUN.nc ...
  python -m dem wst-brittle-figures --data wst_brittle.nc --outdir results/figures

The LEFM prediction uses K_IC from eq 3.19 with *this repository's* beta (from the cracked-plate fit) and
E' = the plane 2D modulus of the uncracked plates. The thesis prints K_IC = 2.0 (and 2.1) MPa m^0.5 for
this case, which does not follow from eq 3.19 with its own numbers (6 kN, R = 1.5 mm, beta = 1.29 give
about 0.2 MPa m^0.5); we use the computed value.
"""
from __future__ import annotations

import json
import sys

import numpy as np

from dem.commands import add_damping_arguments, require_positive


def _geometry_args(p):
    from dem.specimens.wst import WSTGeometry

    d = WSTGeometry()
    p.add_argument("--width", type=float, default=None, help="specimen width [m] (default: the packing's)")
    p.add_argument("--height", type=float, default=None, help="specimen height [m] (default: the packing's)")
    p.add_argument("--groove-width", type=float, default=d.groove_width, help="groove width [m]")
    p.add_argument("--groove-depth", type=float, default=d.groove_depth, help="groove depth [m]")
    p.add_argument("--support-width", type=float, default=d.support_width, help="bottom support width [m]")
    p.add_argument("--loading", choices=("load_line", "groove_face"), default=d.loading,
                   help="loading groups: short groups at the load line (arms free to rotate) or the whole "
                        "groove faces, rigid")
    p.add_argument("--load-line-depth", type=float, default=None,
                   help="load line depth below the top face [m] (default: half the groove depth)")
    p.add_argument("--plate-height", type=float, default=None,
                   help="height of each load-line group [m] (default: 6 mean radii)")


def add_run_arguments(p):
    p.add_argument("--packing", required=True)
    p.add_argument("--a-over-b", type=float, required=True, help="initial crack ratio a/b [-]")
    p.add_argument("--e-cmod", type=float, required=True, help="contact modulus [Pa]")
    p.add_argument("--k-ratio", type=float, required=True, help="kn/ks [-]")
    p.add_argument("--fn-max", type=float, required=True, help="normal bond strength [N]")
    p.add_argument("--fs-max", type=float, required=True, help="shear bond strength [N]")
    p.add_argument("--v-h", type=float, default=1e-4, help="opening rate of the plates [m/s]")
    add_damping_arguments(p)
    p.add_argument("--stop-fraction", type=float, default=0.2, help="stop when F_h < this x F_h,max")
    p.add_argument("--record-every", type=int, default=200)
    _geometry_args(p)
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--out", required=True)


def run_main(args) -> int:
    import xarray as xr

    from dem.experiments.wst import run_brittle_wst
    from dem.io import write_netcdf
    from dem.packing import load_packing
    from dem.provenance import provenance
    from dem.specimens.wst import WSTGeometry

    require_positive(args, "e_cmod", "k_ratio", "fn_max", "fs_max", "v_h")
    pk = load_packing(args.packing)
    g = WSTGeometry(width=args.width or pk.width, height=args.height or pk.height, groove_width=args.groove_width,
                    groove_depth=args.groove_depth, support_width=args.support_width, loading=args.loading,
                    load_line_depth=args.load_line_depth, plate_height=args.plate_height)
    res = run_brittle_wst(pk.particles, g, args.a_over_b, e_cmod=args.e_cmod, k_ratio=args.k_ratio,
                          fn_max=args.fn_max, fs_max=args.fs_max, v_h=args.v_h, alpha=args.alpha,
                          beta_visc=args.beta_visc,
                          stop_fraction=args.stop_fraction, record_every=args.record_every,
                          progress=False if args.quiet else None)
    seed = int(pk.params.get("seed", pk.stats.get("seed", -1)))
    br = res.breaks
    mode = np.array([1 if m == "tension" else 2 for m in br["mode"]], dtype=np.int8)
    p = res.particles
    ds = xr.Dataset(
        {
            "delta_h": ("record", res.delta_h, {"units": "m", "long_name": "load-line opening delta_h"}),
            "force_h": ("record", res.force_h, {"units": "N", "long_name": "splitting force F_h"}),
            "force_v": ("record", res.force_v, {"units": "N", "long_name": "vertical force on the plates"}),
            "f_max": ((), res.f_max, {"units": "N", "long_name": "peak splitting force"}),
            "break_x": ("break", np.asarray(br["x"], float), {"units": "m"}),
            "break_y": ("break", np.asarray(br["y"], float), {"units": "m"}),
            "break_step": ("break", np.asarray(br["step"], np.int64)),
            "break_mode": ("break", mode, {"flag_values": "1 2", "flag_meanings": "tension shear"}),
            "x": ("particle", p.x, {"units": "m"}), "y": ("particle", p.y, {"units": "m"}),
            "r": ("particle", p.r, {"units": "m"}),
        },
        coords={"step": ("record", res.step)},
        attrs={"title": "Brittle wedge-splitting test (thesis 3.6)", "a_over_b": args.a_over_b, "a": res.a,
               "b": res.b, "load_line": res.load_line, "n_particles": res.n_particles, "n_bonds": res.n_bonds,
               "n_cut": res.n_cut, "n_support": res.n_support, "n_plate_left": res.n_plate[0],
               "n_plate_right": res.n_plate[1], "dt": res.dt, "n_steps": res.n_steps, "fn_max": args.fn_max,
               "r_mean": float(np.mean(p.r)), "thickness": p.thickness,
               **provenance({k: v for k, v in vars(args).items() if not k.startswith("_")}, seed=seed)},
    )
    write_netcdf(ds, args.out)
    print(f"a/b = {args.a_over_b:g}  F_max = {res.f_max:.4g} N  steps = {res.n_steps}  wall = {res.wall_s:.1f} s",
          file=sys.stderr)
    return 0


def add_aggregate_arguments(p):
    p.add_argument("--crack-fit", required=True, help="fit.json of the cracked-plate campaign (beta, E_2d)")
    p.add_argument("--out", required=True)
    p.add_argument("--metrics", required=True)
    p.add_argument("--rate-check", nargs=2, metavar=("RUN_V.nc", "RUN_HALF_V.nc"), default=None,
                   help="the same specimen at the campaign's rate and at half of it (quasi-static check)")
    p.add_argument("runs", nargs="+")


def aggregate_main(args) -> int:
    from pathlib import Path

    import xarray as xr

    from dem.analysis import lefm
    from dem.io import atomic_path, write_netcdf
    from dem.provenance import provenance

    fit = json.loads(Path(args.crack_fit).read_text())
    rows = []
    for path in args.runs:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            rows.append(dict(seed=int(d.attrs["seed"]), ab=float(d.attrs["a_over_b"]), a=float(d.attrs["a"]),
                             b=float(d.attrs["b"]), fmax=float(d["f_max"]), fn_max=float(d.attrs["fn_max"]),
                             r_mean=float(d.attrs["r_mean"]), t=float(d.attrs["thickness"])))
    seeds = sorted({r["seed"] for r in rows})
    abs_ = sorted({r["ab"] for r in rows})
    fmax = np.full((len(seeds), len(abs_)), np.nan)
    a_m = np.full_like(fmax, np.nan)
    b_m = np.full_like(fmax, np.nan)
    for r in rows:
        k = (seeds.index(r["seed"]), abs_.index(r["ab"]))
        fmax[k], a_m[k], b_m[k] = r["fmax"], r["a"], r["b"]
    r0 = rows[0]
    k_ic = float(lefm.toughness_from_beta(fit["beta"], r0["fn_max"], r0["r_mean"], r0["t"]))
    e_prime = float(fit["E_2d"])
    f_lefm = lefm.wst_peak_force(k_ic, a_m, b_m, r0["t"])
    ratio = fmax / f_lefm
    mean_ratio = np.nanmean(ratio, axis=0)
    ds = xr.Dataset(
        {"f_max": (("seed", "a_over_b"), fmax, {"units": "N", "long_name": "DEM peak splitting force"}),
         "f_lefm": (("seed", "a_over_b"), f_lefm, {"units": "N", "long_name": "LEFM peak force (eq 3.20)"}),
         "peak_over_lefm": (("seed", "a_over_b"), ratio, {"units": "1"}),
         "a": (("seed", "a_over_b"), a_m, {"units": "m"}), "b": (("seed", "a_over_b"), b_m, {"units": "m"})},
        coords={"seed": np.array(seeds), "a_over_b": ("a_over_b", np.array(abs_), {"units": "1"})},
        attrs={"title": "Brittle WST against LEFM (thesis 3.6)", "K_IC": k_ic, "K_IC_units": "Pa m^0.5",
               "E_prime": e_prime, "beta": fit["beta"],
               "note": "K_IC from eq 3.19 with this repository's beta; the thesis's printed 2.0-2.1 MPa m^0.5 "
                       "does not follow from its own eq 3.19 (about 0.2 MPa m^0.5)",
               **provenance({"runs": list(args.runs), "crack_fit": args.crack_fit})},
    )
    from dem.ensemble import ensemble

    k_worst = int(np.nanargmax(np.abs(mean_ratio - 1.0)))
    # the a/b whose seed-mean ratio is farthest from 1; the ensemble of its seeds (mean = that seed mean)
    worst = ensemble(ratio[:, k_worst], seeds, f"F_max/F_LEFM of each seed at a/b = {abs_[k_worst]:g}")
    metrics = {"wst_brittle.peak_over_lefm": worst, "wst_brittle.K_IC": k_ic,
               "wst_brittle.worst_a_over_b": float(abs_[k_worst])}
    if args.rate_check:
        from dem.commands.cracked_plate import rate_change

        rc = rate_change(*args.rate_check, "f_max")
        metrics["wst_brittle.rate_change"] = rc["relative_change"]
        ds.attrs["rate_check"] = json.dumps(rc)
    write_netcdf(ds, args.out)
    with atomic_path(args.metrics) as tmp:
        tmp.write_text(json.dumps(metrics, indent=2, sort_keys=True) + "\n")
    return 0


def add_figures_arguments(p):
    p.add_argument("--data", required=True)
    p.add_argument("--outdir", required=True)


def figures_main(args) -> int:
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.analysis import lefm
    from dem.io import atomic_path

    with xr.open_dataset(args.data, engine="h5netcdf") as d:
        runs = json.loads(d.attrs["config"])["runs"]
        k_ic, e_prime = float(d.attrs["K_IC"]), float(d.attrs["E_prime"])
        abs_ = d["a_over_b"].values
        ratio = d["peak_over_lefm"].values
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    colors = {ab: f"C{k}" for k, ab in enumerate(abs_)}
    seen = set()
    for path in runs:
        with xr.open_dataset(path, engine="h5netcdf") as r:
            ab = float(r.attrs["a_over_b"])
            ax.plot(r["delta_h"].values * 1e3, r["force_h"].values / 1e3, color=colors[ab], lw=0.8, alpha=0.7,
                    label=f"DEM a/b = {ab:g}" if ab not in seen else None)
            if ab not in seen:
                t = float(r.attrs["thickness"])
                dl, fl = lefm.wst_lefm_curve(k_ic, e_prime, float(r.attrs["b"]), float(r.attrs["a"]), thickness=t)
                ax.plot(dl * 1e3, fl / 1e3, "--", color=colors[ab], lw=1)
                ax.fill_between(dl * 1e3, 0.8 * fl / 1e3, 1.2 * fl / 1e3, color=colors[ab], alpha=0.08)
            seen.add(ab)
    ax.set_xlabel(r"opening $\delta_h$ [mm]")
    ax.set_ylabel(r"$F_h$ [kN]")
    ax.set_title("Brittle WST: DEM (solid) and LEFM +-20 % (dashed, band)", fontsize=9)
    ax.legend(fontsize=7)
    ax2.axhspan(0.8, 1.2, color="0.9")
    for k in range(ratio.shape[0]):
        ax2.plot(abs_, ratio[k], "o", color="0.5", ms=3)
    ax2.plot(abs_, np.nanmean(ratio, 0), "ks-", label="mean over seeds")
    ax2.axhline(1.0, color="k", lw=0.5)
    ax2.set_xlabel("a/b")
    ax2.set_ylabel(r"$F_{h,max}^{DEM} / F_{h,max}^{LEFM}$")
    ax2.legend(fontsize=7)
    fig.tight_layout()
    out = Path(args.outdir) / "wst_brittle_lefm.png"
    with atomic_path(out) as tmp:
        fig.savefig(tmp, dpi=130, format="png")
    plt.close(fig)
    from dem.plotting import draw_breaks

    with xr.open_dataset(runs[0], engine="h5netcdf") as r:
        fig, ax = plt.subplots(figsize=(5, 5))
        draw_breaks(ax, r["x"].values, r["y"].values, r["r"].values, r["break_x"].values, r["break_y"].values,
                    r["break_mode"].values, title=f"broken WST, a/b = {float(r.attrs['a_over_b']):g}")
        fig.tight_layout()
        with atomic_path(Path(args.outdir) / "wst_brittle_broken.png") as tmp:
            fig.savefig(tmp, dpi=150, format="png")
        plt.close(fig)
    return 0
