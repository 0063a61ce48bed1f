"""Cracked plates in tension (thesis 3.5.3.1): one run, the aggregate over (seed, a), the fit, the figures.

Commands (each a function registered in dem.cli):
  python -m dem cracked-plate --packing P.h5 --half-crack A --e-cmod E --k-ratio K --fn-max F --fs-max F
                              [--velocity V] --out RUN.nc
  python -m dem cracked-plate-aggregate --out cracked_plate.nc RUN.nc [RUN.nc ...]
  python -m dem cracked-plate-fit --data cracked_plate.nc --out fit.json --metrics metrics.json
  python -m dem cracked-plate-figures --data cracked_plate.nc --fit fit.json --outdir results/figures
"""
from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from dem.commands import add_damping_arguments, require_positive
from dem.errors import ConfigError


# --------------------------------------------------------------------------- one run
def add_run_arguments(p: argparse.ArgumentParser):
    p.add_argument("--packing", required=True, help="packing HDF5 file (python -m dem pack)")
    p.add_argument("--half-crack", type=float, required=True, help="half crack length a [m]")
    p.add_argument("--e-cmod", type=float, required=True, help="contact modulus E_cmod [Pa]")
    p.add_argument("--k-ratio", type=float, required=True, help="kn/ks [-]")
    p.add_argument("--fn-max", type=float, required=True, help="normal bond strength [N]")
    p.add_argument("--fs-max", type=float, required=True, help="shear bond strength [N]")
    p.add_argument("--velocity", type=float, default=0.01, help="relative velocity of the clamped bands [m/s]")
    add_damping_arguments(p)
    p.add_argument("--mu", type=float, default=0.5, help="friction of broken contacts [-]")
    p.add_argument("--stop-fraction", type=float, default=0.5, help="stop when Sigma < this x Sigma_max")
    p.add_argument("--ends", choices=("clamped", "free"), default="clamped",
                   help="loaded bands: clamped (x, rotation held) or free (only y prescribed)")
    p.add_argument("--record-every", type=int, default=200, help="steps between records")
    p.add_argument("--save-states-every", type=int, default=None, metavar="N",
                   help="also save the state (positions, contacts, forces, damage, broken flags) every N records; "
                        "default: the peak and the end (python -m dem export-vtk, docs/paraview.md)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--out", required=True, help="output netCDF")


def run_main(args) -> int:
    import xarray as xr

    from dem.experiments.tension import uniaxial_tension
    from dem.io import write_netcdf
    from dem.packing import load_packing
    from dem.provenance import provenance
    from dem.states import variables as state_variables

    require_positive(args, "e_cmod", "k_ratio", "fn_max", "fs_max", "velocity")
    pk = load_packing(args.packing)
    res = uniaxial_tension(pk.particles, pk.width, pk.height, e_cmod=args.e_cmod, k_ratio=args.k_ratio,
                           fn_max=args.fn_max, fs_max=args.fs_max, half_crack=args.half_crack,
                           velocity=args.velocity, alpha=args.alpha, beta_visc=args.beta_visc, mu=args.mu,
                           stop_fraction=args.stop_fraction, record_every=args.record_every,
                           ends=args.ends, progress=False if args.quiet else None,
                           save_states_every=args.save_states_every)
    seed = int(pk.params.get("seed", pk.stats.get("seed", -1)))
    cfg = {k: v for k, v in vars(args).items() if not k.startswith("_")}
    # elastic constants of the uncracked plate by the CTT identification (eq 3.10, implicit solve, 2D
    # plane-stress form as in the elastic campaign): the thesis's "samples without cracks confirm eq 3.9"
    e_ctt = nu_ctt = float("nan")
    if args.half_crack == 0.0:
        from dem.experiments.ctt import constrained_tensile_test

        ctt = constrained_tensile_test(pk.particles, args.e_cmod, args.k_ratio, solver="implicit")
        e_ctt, nu_ctt = ctt.E, ctt.nu
    br = res.breaks
    mode = np.array([1 if m == "tension" else 2 for m in br["mode"]], dtype=np.int8)
    ds = xr.Dataset(
        {
            "strain": ("record", res.strain, {"units": "1", "long_name": "nominal axial strain"}),
            "stress": ("record", res.stress, {"units": "Pa", "long_name": "nominal stress Sigma"}),
            "lateral_strain": ("record", res.lateral_strain, {"units": "1", "long_name": "lateral strain"}),
            "sigma_max": ((), res.sigma_max, {"units": "Pa", "long_name": "peak nominal stress Sigma_max"}),
            "E_2d": ((), res.e_2d, {"units": "Pa", "long_name": "2D modulus dSigma/deps (elastic part)"}),
            "nu_2d": ((), res.nu_2d, {"units": "1", "long_name": "2D Poisson ratio -eps_xx/eps_yy"}),
            "E": ((), e_ctt, {"units": "Pa", "long_name": "Young's modulus of the uncracked plate (CTT, "
                                                       "eq 3.10, 2D plane-stress form)"}),
            "nu": ((), nu_ctt, {"units": "1", "long_name": "Poisson's ratio of the uncracked plate (CTT)"}),
            "break_x": ("break", np.asarray(br["x"], float), {"units": "m", "long_name": "break position x"}),
            "break_y": ("break", np.asarray(br["y"], float), {"units": "m", "long_name": "break position y"}),
            "break_step": ("break", np.asarray(br["step"], np.int64), {"long_name": "step of the break"}),
            "break_mode": ("break", mode, {"long_name": "break mode", "flag_values": "1 2",
                                           "flag_meanings": "tension shear"}),
            **state_variables(res.states),
        },
        coords={"step": ("record", res.step)},
        attrs={"title": "Cracked plate in uniaxial tension (thesis 3.5.3.1)", "half_crack": args.half_crack,
               "width": pk.width, "height": pk.height, "r_mean": float(np.mean(pk.particles.r)),
               "thickness": pk.particles.thickness, "n_particles": pk.particles.n, "n_bonds": res.n_bonds,
               "n_cut": res.n_cut, "mean_coordination": res.mean_coordination, "dt": res.dt,
               "n_steps": res.n_steps, "fn_max": args.fn_max, "e_cmod": args.e_cmod, "k_ratio": args.k_ratio,
               **provenance(cfg, seed=seed)},
    )
    write_netcdf(ds, args.out)
    print(f"a = {args.half_crack:g} m  Sigma_max = {res.sigma_max:.4g} Pa  steps = {res.n_steps}  "
          f"breaks = {len(br['step'])}  wall = {res.wall_s:.1f} s", file=sys.stderr)
    return 0


# --------------------------------------------------------------------------- aggregate
def add_aggregate_arguments(p):
    p.add_argument("--out", required=True)
    p.add_argument("runs", nargs="+")


def aggregate_main(args) -> int:
    import xarray as xr

    from dem.io import write_netcdf
    from dem.provenance import provenance

    rows = []
    for path in args.runs:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            rows.append((int(d.attrs["seed"]), float(d.attrs["half_crack"]), float(d["sigma_max"]),
                         float(d["E_2d"]), float(d["nu_2d"]), dict(d.attrs), float(d["E"]), float(d["nu"])))
    seeds = sorted({r[0] for r in rows})
    a = sorted({r[1] for r in rows})
    smax = np.full((len(seeds), len(a)), np.nan)
    e2 = np.full_like(smax, np.nan)
    nu2 = np.full_like(smax, np.nan)
    e_ctt = np.full(len(seeds), np.nan)
    nu_ctt = np.full(len(seeds), np.nan)
    for s, aa, sm, e, nu, _, ec, nc in rows:
        k = (seeds.index(s), a.index(aa))
        smax[k], e2[k], nu2[k] = sm, e, nu
        if aa == 0.0:
            e_ctt[k[0]], nu_ctt[k[0]] = ec, nc
    first = rows[0][5]
    ds = xr.Dataset(
        {"sigma_max": (("seed", "a"), smax, {"units": "Pa", "long_name": "peak nominal stress"}),
         "E_2d": (("seed", "a"), e2, {"units": "Pa", "long_name": "2D modulus of the plate"}),
         "nu_2d": (("seed", "a"), nu2, {"units": "1", "long_name": "2D Poisson ratio of the plate"}),
         "E": ("seed", e_ctt, {"units": "Pa", "long_name": "Young's modulus of the uncracked plate (CTT)"}),
         "nu": ("seed", nu_ctt, {"units": "1", "long_name": "Poisson's ratio of the uncracked plate (CTT)"})},
        coords={"seed": ("seed", np.array(seeds)), "a": ("a", np.array(a), {"units": "m",
                                                                              "long_name": "half crack length"})},
        attrs={"title": "Cracked plates in tension (thesis 3.5.3.1)",
               **{k: first[k] for k in ("width", "height", "r_mean", "thickness", "fn_max", "e_cmod", "k_ratio")
                  if k in first},
               **provenance({"runs": list(args.runs)})},
    )
    write_netcdf(ds, args.out)
    return 0


# --------------------------------------------------------------------------- fit
def add_fit_arguments(p):
    p.add_argument("--data", required=True)
    p.add_argument("--out", required=True, help="fit.json")
    p.add_argument("--metrics", required=True, help="scorecard metrics JSON")
    p.add_argument("--short-max", type=float, default=None, help="largest 'short' half crack [m]")
    p.add_argument("--long-min", type=float, default=None, help="smallest 'long' half crack [m]")
    p.add_argument("--rate-check", nargs="+", metavar="RUN.nc", default=None,
                   help="pairs RUN_V.nc RUN_HALF_V.nc: a plate at the campaign's rate and the same plate at half "
                        "of it (quasi-static check), one pair per (crack length, seed); the metric is the worst")


def fit_main(args) -> int:
    import xarray as xr

    from dem.analysis import lefm
    from dem.ensemble import ensemble
    from dem.io import atomic_path

    if args.rate_check and len(args.rate_check) % 2:
        raise ConfigError(f"--rate-check takes pairs RUN_V.nc RUN_HALF_V.nc; got {len(args.rate_check)} files")

    with xr.open_dataset(args.data, engine="h5netcdf") as d:
        a = d["a"].values
        smax = d["sigma_max"].values
        e2 = d["E_2d"].sel(a=a.min()).values
        nu2 = d["nu_2d"].sel(a=a.min()).values
        e_ctt = d["E"].values
        nu_ctt = d["nu"].values
        seeds_all = d["seed"].values
        width = float(d.attrs["width"])
        r_mean = float(d.attrs["r_mean"])
        t = float(d.attrs["thickness"])
        fn_max = float(d.attrs["fn_max"])
    b = 0.5 * width
    mean = lefm.fit_cracked_plate(np.broadcast_to(a, smax.shape), smax, b, short_max=args.short_max,
                                  long_min=args.long_min)
    per_seed, per_seed_ok = [], []
    for k in range(smax.shape[0]):
        try:
            per_seed.append(lefm.fit_cracked_plate(a, smax[k], b, short_max=mean["short_max"],
                                                   long_min=mean["long_min"]))
            per_seed_ok.append(True)
        except (ValueError, RuntimeError):
            per_seed_ok.append(False)
    out = dict(mean)
    out["alpha"] = float(lefm.alpha_from_strength(mean["sigma_t"], fn_max, r_mean, t))
    out["beta"] = float(lefm.beta_from_toughness(mean["K_IC"], fn_max, r_mean, t))
    for key in ("sigma_t", "K_IC", "r", "a_t"):
        vals = np.array([f[key] for f in per_seed])
        out[f"{key}_std"] = float(np.std(vals, ddof=1)) if vals.size > 1 else float("nan")
    out["E_2d_tension"] = float(np.nanmean(e2))
    out["nu_2d_tension"] = float(np.nanmean(nu2))
    out["E"] = float(np.nanmean(e_ctt)) if np.isfinite(e_ctt).any() else float("nan")
    out["nu"] = float(np.nanmean(nu_ctt)) if np.isfinite(nu_ctt).any() else float("nan")
    out["E_std"] = float(np.nanstd(e_ctt, ddof=1)) if np.isfinite(e_ctt).sum() > 1 else float("nan")
    # E' of the LEFM comparisons (brittle WST): the CTT modulus, else the tension slope
    out["E_2d"] = out["E"] if np.isfinite(out["E"]) else out["E_2d_tension"]
    out["n_seeds"] = int(smax.shape[0])
    out["units"] = {"sigma_t": "Pa", "K_IC": "Pa m^0.5", "a_t": "m", "alpha": "1", "beta": "1", "r": "1"}
    seeds = [int(s) for s in seeds_all]
    fitted = [k for k in range(smax.shape[0]) if per_seed_ok[k]]
    per = {key: [f[key] for f in per_seed] for key in ("sigma_t", "K_IC", "r", "a_t")}
    per["alpha"] = [float(lefm.alpha_from_strength(v, fn_max, r_mean, t)) for v in per["sigma_t"]]
    per["beta"] = [float(lefm.beta_from_toughness(v, fn_max, r_mean, t)) for v in per["K_IC"]]
    note = ("the fit to every seed's plates (the thesis fits the mean of its plates); std over the per-seed "
            "fits with the same short and long ranges")
    metrics = {f"crack.{key}": ensemble(per[key], [seeds[k] for k in fitted], note, value=out[key])
               for key in ("sigma_t", "K_IC", "alpha", "beta", "r", "a_t")}
    ok = np.isfinite(e_ctt)
    metrics["crack.E"] = ensemble(e_ctt, seeds, "CTT of each uncracked plate") if ok.any() else out["E"]
    metrics["crack.nu"] = ensemble(nu_ctt, seeds, "CTT of each uncracked plate") if ok.any() else out["nu"]
    if args.rate_check:
        out["rate_check"] = rate_checks(args.rate_check, "sigma_max")
        metrics["crack.rate_change"] = out["rate_check"]["worst_relative_change"]
    for path, obj in ((args.out, out), (args.metrics, metrics)):
        with atomic_path(path) as tmp:
            tmp.write_text(json.dumps(obj, indent=2, sort_keys=True) + "\n")
    return 0


def rate_change(run_v, run_half_v, variable):
    """Quasi-static check: |peak(v/2) - peak(v)| / peak(v/2) of two runs that differ only in the rate."""
    import xarray as xr

    peaks = []
    for path in (run_v, run_half_v):
        with xr.open_dataset(path, engine="h5netcdf") as d:
            peaks.append(float(d[variable]))
    return {"peak_v": peaks[0], "peak_half_v": peaks[1],
            "relative_change": abs(peaks[1] - peaks[0]) / abs(peaks[1]), "runs": [str(run_v), str(run_half_v)]}


def rate_checks(paths, variable):
    """rate_change of every pair (run at v, run at v/2) of ``paths``; the worst change is the check's value."""
    import xarray as xr

    pairs = []
    for run_v, run_half in zip(paths[0::2], paths[1::2]):
        rc = rate_change(run_v, run_half, variable)
        with xr.open_dataset(run_half, engine="h5netcdf") as d:
            rc["half_crack"] = float(d.attrs.get("half_crack", float("nan")))
            rc["seed"] = int(d.attrs.get("seed", -1))
        pairs.append(rc)
    worst = max(pairs, key=lambda rc: rc["relative_change"])
    return {"pairs": pairs, "worst_relative_change": worst["relative_change"],
            "worst_half_crack": worst["half_crack"], "worst_seed": worst["seed"]}


# --------------------------------------------------------------------------- figures
def add_figures_arguments(p):
    p.add_argument("--data", required=True)
    p.add_argument("--fit", required=True)
    p.add_argument("--outdir", required=True)
    p.add_argument("--picture", default=None, help="a run (netCDF) whose broken bonds to draw")
    p.add_argument("--packing", default=None, help="the packing of that run")


def figures_main(args) -> int:
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.analysis import lefm
    from dem.io import atomic_path

    fit = json.loads(Path(args.fit).read_text())
    with xr.open_dataset(args.data, engine="h5netcdf") as d:
        a = d["a"].values
        smax = d["sigma_max"].values
        b = 0.5 * float(d.attrs["width"])
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k in range(smax.shape[0]):
        ax.plot(a * 1e3, smax[k] / 1e6, "o", ms=3, color="0.6", label="DEM, each seed" if k == 0 else None)
    ax.errorbar(a * 1e3, np.nanmean(smax, 0) / 1e6, yerr=np.nanstd(smax, 0) / 1e6, fmt="ks", ms=4,
                label="DEM, mean and std")
    aa = np.linspace(max(a.min(), 1e-5), a.max(), 200)
    ax.axhline(fit["sigma_t"] / 1e6, ls="--", color="C0", label=r"strength $\Sigma^t$")
    ax.plot(aa * 1e3, lefm.lefm_strength(fit["K_IC"], aa, b) / 1e6, "--", color="C1", label=r"LEFM $K_{IC}$")
    ax.plot(aa * 1e3, lefm.energetic_strength(fit["sigma_t"], fit["K_IC"], fit["r"], aa, b) / 1e6, "-",
            color="C3", label=f"energetic model, r = {fit['r']:.2f}")
    ax.plot(aa * 1e3, lefm.energetic_strength(2.4e6, 0.4e6, 2.5, aa, b) / 1e6, ":", color="0.3",
            label="thesis fit (2.4 MPa, 0.4 MPa m$^{0.5}$, r = 2.5)")
    ax.set_ylim(0, 1.3 * np.nanmax(smax) / 1e6)
    ax.set_xlabel("half crack length a [mm]")
    ax.set_ylabel(r"nominal strength $\Sigma_{max}$ [MPa]")
    ax.legend(fontsize=7)
    ax.set_title("Cracked plates in tension (thesis Fig. 3.11)", fontsize=9)
    fig.tight_layout()
    out = Path(args.outdir) / "cracked_plate_strength.png"
    with atomic_path(out) as tmp:
        fig.savefig(tmp, dpi=130, format="png")
    plt.close(fig)
    if args.picture:
        from dem.packing import load_packing
        from dem.plotting import draw_breaks

        if not args.packing:
            raise ConfigError("--picture needs --packing (the run's packing file)")
        pk = load_packing(args.packing)
        with xr.open_dataset(args.picture, engine="h5netcdf") as r:
            bx, by, bm = r["break_x"].values, r["break_y"].values, r["break_mode"].values
            a_run = float(r.attrs["half_crack"])
        p = pk.particles
        fig, ax = plt.subplots(figsize=(3.6, 8.5))
        draw_breaks(ax, p.x, p.y, p.r, bx, by, bm, title=f"broken plate, 2a = {2e3 * a_run:.1f} mm")
        fig.tight_layout()
        with atomic_path(Path(args.outdir) / "cracked_plate_broken.png") as tmp:
            fig.savefig(tmp, dpi=150, format="png")
        plt.close(fig)
    return 0
