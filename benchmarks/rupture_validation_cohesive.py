"""The quasi-static cohesive WST against the explicit engine (issue 25; thesis 4.3.2).

One homogeneous cohesive WST (:func:`dem.specimens.wst_interface.build_wst_interface` with w_i = 0, the
contact values of config/config.yaml ``wst_cohesive.material``, frictionless held plates) runs by the
explicit engine (:func:`dem.experiments.wst_cohesive.run_cohesive`, servo of eq 4.15) at every rate of
``--v-h`` and by the sequentially linear solver
(:func:`dem.experiments.wst_cohesive_quasi_static.run_cohesive_quasi_static`) at every ``--teeth``.
Reported: F_h,max and G_IC (the area under F_h(delta_h) over (H - a) t, as the explicit analysis) of each
run, the change between successive rates (the explicit rate's convergence) and between successive teeth,
the quasi-static run's difference to the slowest explicit one, the energy the cohesive contacts released
(the explicit solver's damage account and the quasi-static events' sum), the solver counters and the wall
times. Explicit runs are kept in ``--cache`` (one .npz each, named by packing, rate and geometry).

Outputs under ``--out``: ``rupture_validation_cohesive.json`` (every row, with provenance),
``rupture_validation_cohesive.md`` (the table) and ``rupture_validation_cohesive.png`` (the explicit
curves and the quasi-static envelope and path).

  nice python benchmarks/rupture_validation_cohesive.py --packing P.h5 --crack-length 0.02 \
      --groove-width 0.012 --groove-depth 0.012 --v-h 0.001 0.0005 --teeth 32 64 128 --cache /tmp/rvc \
      --out results/benchmarks/rupture_validation_cohesive
"""
from __future__ import annotations

import argparse
import hashlib
import sys
import time
from pathlib import Path

import numpy as np

#: config/config.yaml wst_cohesive.material (thesis 4.3.2), mu of the ruptured contacts (the command's default)
MATERIAL = {"e_cmod": 1.0e10, "k_ratio": 4.5, "sigma": 5.0e4, "g_c": 0.3, "mu": 0.5}


def specimen(args):
    from dem.packing import load_packing
    from dem.specimens.wst_interface import InterfaceGeometry, build_wst_interface

    pk = load_packing(args.packing)
    g = InterfaceGeometry(width=pk.width, height=pk.height, crack_length=args.crack_length, w_i=0.0,
                          groove_width=args.groove_width, groove_depth=args.groove_depth)
    return build_wst_interface(pk.particles, g)


def material():
    from dem.experiments.wst_cohesive import CohesiveMaterial

    m = MATERIAL
    return CohesiveMaterial(m["e_cmod"], m["k_ratio"], m["sigma"], m["sigma"], m["g_c"], m["mu"])


def explicit_run(spec, v_h, args):
    """(delta_h, force_h, row) of the explicit run at v_h [m/s], from the cache when there."""
    from dem.experiments.wst_cohesive import released_energy, run_cohesive

    key = hashlib.sha1(f"{Path(args.packing).resolve()}|{v_h!r}|{args.crack_length!r}|{args.groove_width!r}|"
                       f"{args.groove_depth!r}|{args.delta_max!r}|{args.stop_fraction!r}".encode()).hexdigest()[:12]
    path = Path(args.cache) / f"wst_cohesive_{key}.npz" if args.cache else None
    if path is not None and path.is_file():
        z = np.load(path)
        return z["delta_h"], z["force_h"], {k: float(z[k]) for k in ("f_max", "g_ic", "fracture", "wall_s", "n_steps")}
    t0 = time.perf_counter()
    res = run_cohesive(spec, material(), None, v_h=v_h, record_every=50, stop_fraction=args.stop_fraction,
                       delta_max=args.delta_max, progress=False)
    wall = time.perf_counter() - t0
    g_ic = released_energy(res.delta_h, res.force_h) / (spec.ligament * res.particles.thickness)
    row = {"f_max": res.f_max, "g_ic": g_ic, "fracture": float(res.fracture_energy[-1].sum()), "wall_s": wall,
           "n_steps": float(res.n_steps)}
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp.npz")
        np.savez(tmp, delta_h=res.delta_h, force_h=res.force_h, **row)
        tmp.replace(path)
    return res.delta_h, res.force_h, row


def quasi_static_run(spec, n_teeth, args):
    from dem.experiments.wst_cohesive_quasi_static import run_cohesive_quasi_static

    t0 = time.perf_counter()
    res = run_cohesive_quasi_static(spec, material(), None, n_teeth=n_teeth, closure=args.closure,
                                    stop_fraction=args.stop_fraction, delta_max=args.delta_max,
                                    tooth_criterion=args.tooth_criterion)
    ru = res.rupture
    row = {"f_max": res.f_max, "g_ic": res.g_ic, "fracture": res.fracture_energy, "wall_s": time.perf_counter() - t0,
           "n_events": ru.n_events, "n_ruptured": res.n_ruptured, "n_solves": ru.n_solves,
           "n_factorisations": ru.n_factorisations, "cg_iterations": ru.cg_iterations,
           "closure_iterations": ru.closure_iterations, "stop": res.stop_reason}
    return res, row


def main(argv=None) -> int:
    from dem.io import write_json
    from dem.plotting import save_figure
    from dem.provenance import provenance

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--packing", required=True)
    ap.add_argument("--crack-length", type=float, default=0.02, help="a from the top face [m]")
    ap.add_argument("--groove-width", type=float, default=0.012)
    ap.add_argument("--groove-depth", type=float, default=0.012)
    ap.add_argument("--v-h", type=float, nargs="+", default=[0.001, 0.0005], help="explicit opening rates [m/s]")
    ap.add_argument("--teeth", type=int, nargs="+", default=[32, 64, 128])
    ap.add_argument("--closure", default="normal")
    ap.add_argument("--tooth-criterion", default="law", help="dem.solver.sequentially_linear.TOOTH_CRITERIA")
    ap.add_argument("--stop-fraction", type=float, default=0.02)
    ap.add_argument("--delta-max", type=float, default=2e-4)
    ap.add_argument("--cache", default=None)
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    spec = specimen(args)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    ex, qs = {}, {}
    for v in sorted(args.v_h, reverse=True):
        ex[v] = explicit_run(spec, v, args)
        print(f"explicit {v:g} m/s: F_max {ex[v][2]['f_max']:.5g} N, G_IC {ex[v][2]['g_ic']:.5g} N/m", file=sys.stderr)
    for n in sorted(args.teeth):
        qs[n] = quasi_static_run(spec, n, args)
        print(f"quasi-static {n} teeth: F_max {qs[n][1]['f_max']:.5g} N, G_IC {qs[n][1]['g_ic']:.5g} N/m",
              file=sys.stderr)
    rates = sorted(ex, reverse=True)
    teeth = sorted(qs)
    ref = ex[rates[-1]][2]
    rows = []
    for k, v in enumerate(rates):
        r = dict(ex[v][2], solver="explicit", v_h=v)
        if k:
            prev = ex[rates[k - 1]][2]
            r["f_max_change"] = r["f_max"] / prev["f_max"] - 1
            r["g_ic_change"] = r["g_ic"] / prev["g_ic"] - 1
        rows.append(r)
    for k, n in enumerate(teeth):
        r = dict(qs[n][1], solver="quasi_static", n_teeth=n, f_max_vs_explicit=qs[n][1]["f_max"] / ref["f_max"] - 1,
                 g_ic_vs_explicit=qs[n][1]["g_ic"] / ref["g_ic"] - 1)
        if k:
            prev = qs[teeth[k - 1]][1]
            r["f_max_change"] = r["f_max"] / prev["f_max"] - 1
            r["g_ic_change"] = r["g_ic"] / prev["g_ic"] - 1
            r["fracture_change"] = r["fracture"] / prev["fracture"] - 1
        rows.append(r)
    meta = {"packing": str(args.packing), "n_particles": int(spec.particles.n), "ligament": spec.ligament,
            "crack_length": args.crack_length, "material": MATERIAL, "closure": args.closure,
            "tooth_criterion": args.tooth_criterion,
            "provenance": provenance(command=" ".join(sys.argv))}
    write_json(out / "rupture_validation_cohesive.json", {"rows": rows, **meta})

    def pct(x):
        return "" if x is None else f"{100 * x:+.2f} %"

    lines = ["| solver | rate / teeth | F_h,max [N] | change | vs explicit | G_IC [N/m] | change | vs explicit | "
             "released [J] | wall [s] |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        tag = f"{1e3 * r['v_h']:g} mm/s" if r["solver"] == "explicit" else f"{r['n_teeth']} teeth"
        lines.append(f"| {r['solver']} | {tag} | {r['f_max']:.4g} | {pct(r.get('f_max_change'))} | "
                     f"{pct(r.get('f_max_vs_explicit'))} | {r['g_ic']:.4g} | {pct(r.get('g_ic_change'))} | "
                     f"{pct(r.get('g_ic_vs_explicit'))} | {r['fracture']:.4g} | {r['wall_s']:.1f} |")
    (out / "rupture_validation_cohesive.md").write_text("\n".join(lines) + "\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for v in rates:
        d, f, _ = ex[v]
        ax.plot(1e6 * d, f, lw=1.2, label=f"explicit {1e3 * v:g} mm/s")
    res = qs[teeth[-1]][0]
    ax.plot(1e6 * res.delta_h, res.force_h, "k-", lw=0.8, label=f"quasi-static envelope ({teeth[-1]} teeth)")
    ax.plot(1e6 * res.path_delta_h, res.path_force_h, "r.", ms=1.5, label="quasi-static equilibrium path")
    ax.set_xlabel("delta_h [um]")
    ax.set_ylabel("F_h [N]")
    ax.set_title(f"cohesive WST, {spec.particles.n} disks: explicit and quasi-static")
    ax.legend(fontsize=8)
    save_figure(fig, out / "rupture_validation_cohesive.png")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
