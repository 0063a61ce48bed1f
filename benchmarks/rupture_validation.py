"""The sequentially linear solver against the explicit engine on the brittle rupture tests (issue 25).

Two test types, the campaigns' contacts, boundaries and stop criteria (config/config.yaml):

- ``plate``: cracked plates in tension (thesis 3.5.3.1, :mod:`dem.experiments.tension_quasi_static` and
  :func:`dem.experiments.tension.uniaxial_tension`), each (packing, half crack a);
- ``wst``: brittle wedge-splitting tests (thesis 3.6, :mod:`dem.experiments.wst_quasi_static` and
  :func:`dem.experiments.wst.run_brittle_wst`), each (packing, a/b).

Each specimen runs once by the sequentially linear solver and by the explicit engine at every rate of
``--velocities`` (plates, m/s) or ``--v-h`` (WSTs, m/s), with the campaign's damping (alpha 0.7, dashpots
beta_visc 0.003). Reported per specimen (docs/rupture.md, "Quasi-static solver"): the peaks and their
relative difference; the agreement of the broken sets, by the issue's criterion (Jaccard index
|A & B| / |A | B| of the first 80 % of the breaks, 80 % of the smaller count, each run in its own order:
``jaccard_by_order``) and by the order-tolerant criterion the campaigns use (the same per crack tip:
``jaccard_per_tip``, see :func:`jaccard_per_tip`); the distance from each quasi-static break to the nearest
explicit one (median, 90 %, max); between the explicit runs at successive rates, the peak's change and the
same Jaccard indices (the criterion's own spread); the solver counters and the wall times.

Outputs under ``--out``: ``rupture_validation.json`` (every row), ``rupture_validation.md`` (the table of
docs/rupture.md) and one figure per test type (``rupture_validation_plate.png``,
``rupture_validation_wst.png``: both curves and both crack maps of every specimen). Explicit runs are kept
in ``--cache`` (one .npz each, named by packing, specimen, rate and damping) so that a table over many
specimens can be made from runs done in parallel processes:

  nice python benchmarks/rupture_validation.py plate --packing P1.h5 P2.h5 --half-crack 0.0035 0.0105 0.0385 \
      --velocities 0.005 0.0025 --cache /tmp/rv --out results/benchmarks/rupture_validation
  nice python benchmarks/rupture_validation.py wst --packing W1.h5 --a-over-b 0.3 0.7 --v-h 0.001 \
      --cache /tmp/rv --out results/benchmarks/rupture_validation

A run of both types with the same ``--out`` merges into one table: each type's rows are kept in
``rupture_validation_<type>.json`` and the table is made from the files present.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

#: the campaigns' contact values and stop criteria (config/config.yaml, cracked_plate and wst_brittle)
PLATE = {"e_cmod": 2.0e10, "k_ratio": 3.5, "fn_max": 7.2e3, "fs_max": 7.2e3, "stop_fraction": 0.5}
WST = {"e_cmod": 2.0e10, "k_ratio": 3.5, "fn_max": 6.0e3, "fs_max": 6.0e3, "stop_fraction": 0.35}
WST_GEOMETRY = {"groove_width": 0.03, "groove_depth": 0.04, "support_width": 0.008, "loading": "load_line",
                "load_line_depth": 0.02, "plate_height": 0.009}
#: the campaigns' explicit damping (config/config.yaml, engine.alpha and engine.beta_visc)
DAMPING = {"alpha": 0.7, "beta_visc": 0.003}
FRACTION = 0.8


# ------------------------------------------------------------------------------------------ criteria
def _pairs(i, j):
    i, j = np.asarray(i, np.int64), np.asarray(j, np.int64)
    return list(zip(np.minimum(i, j).tolist(), np.maximum(i, j).tolist()))


def jaccard_by_order(a, b, fraction=FRACTION):
    """(Jaccard index, n) of the first ``fraction`` of the breaks of runs a and b, n = fraction x the smaller
    count, each run in its own order (issue 25's criterion). a, b: dicts with contact_i, contact_j."""
    n = int(fraction * min(len(a["contact_i"]), len(b["contact_i"])))
    sa = set(_pairs(a["contact_i"], a["contact_j"])[:n])
    sb = set(_pairs(b["contact_i"], b["contact_j"])[:n])
    return len(sa & sb) / max(len(sa | sb), 1), n


def jaccard_per_tip(a, b, x_split, fraction=FRACTION):
    """(Jaccard index, n) of the first ``fraction`` of the breaks *of each crack tip*, pooled over the tips.

    A tip is a side of x = ``x_split`` [m] (the plate's centre line; None: one tip, the WST's). For each
    tip, n_tip = fraction x the smaller of the two runs' counts at that tip, and each run contributes its
    first n_tip breaks there in its own order; the index is |A & B| / |A | B| of the unions over the tips.
    The order *along* each tip is the physics both runs must share; how the advances of two tips
    interleave is not: the quasi-static sequence runs the weaker tip to the edge before the other moves,
    the explicit run drives both at once (docs/rupture.md).
    """
    def sides(r):
        x = np.asarray(r["x"], float)
        pairs = _pairs(r["contact_i"], r["contact_j"])
        if x_split is None:
            return [pairs]
        return [[p for p, xx in zip(pairs, x) if xx < x_split], [p for p, xx in zip(pairs, x) if xx >= x_split]]

    sa_all, sb_all, n = set(), set(), 0
    for pa, pb in zip(sides(a), sides(b)):
        k = int(fraction * min(len(pa), len(pb)))
        sa_all |= set(pa[:k])
        sb_all |= set(pb[:k])
        n += k
    return len(sa_all & sb_all) / max(len(sa_all | sb_all), 1), n


def path_distance(a, b):
    """Distance [m] from each break of run a to the nearest break of run b: (median, 90 % quantile, max)."""
    ax, ay = np.asarray(a["x"], float), np.asarray(a["y"], float)
    bx, by = np.asarray(b["x"], float), np.asarray(b["y"], float)
    if ax.size == 0 or bx.size == 0:
        return [float("nan")] * 3
    d = np.sqrt((ax[:, None] - bx[None, :]) ** 2 + (ay[:, None] - by[None, :]) ** 2).min(axis=1)
    return [float(np.median(d)), float(np.quantile(d, 0.9)), float(d.max())]


# ------------------------------------------------------------------------------------------ runs
def _breaks_arrays(br):
    return {"contact_i": np.asarray(br["contact_i"], np.int64), "contact_j": np.asarray(br["contact_j"], np.int64),
            "x": np.asarray(br["x"], float), "y": np.asarray(br["y"], float),
            "mode": np.array([1 if m == "tension" else 2 for m in br["mode"]], np.int8)}


def _explicit_name(kind, pk, spec, rate):
    return (f"{Path(pk['path']).stem}_{kind}_{spec:g}_v{rate:g}_alpha{DAMPING['alpha']:g}"
            f"_beta{DAMPING['beta_visc']:g}.npz")


def explicit_run(kind, pk, spec, rate):
    """The explicit run of one specimen at one rate, from ``cache`` when there: dict of arrays and numbers."""
    from dem.experiments.tension import uniaxial_tension
    from dem.experiments.wst import run_brittle_wst

    path = _cache_path(pk, _explicit_name(kind, pk, spec, rate))
    if path is not None and path.exists():
        with np.load(path) as z:
            return {k: z[k] for k in z.files}
    p = pk["packing"]
    t0 = time.perf_counter()
    if kind == "plate":
        r = uniaxial_tension(p.particles, p.width, p.height, half_crack=spec, velocity=rate, progress=False,
                             **PLATE, **DAMPING)
        out = {"x_curve": r.strain, "y_curve": r.stress, "peak": r.sigma_max}
    else:
        r = run_brittle_wst(p.particles, _wst_geometry(p), spec, v_h=rate, progress=False, **WST, **DAMPING)
        out = {"x_curve": r.delta_h, "y_curve": r.force_h, "peak": r.f_max}
    out.update(_breaks_arrays(r.breaks), wall_s=time.perf_counter() - t0, n_steps=r.n_steps,
               n_particles=p.particles.n)
    out = {k: np.asarray(v) for k, v in out.items()}
    if path is not None:
        _save(path, out)
    return out


def _wst_geometry(p):
    from dem.specimens.wst import WSTGeometry

    return WSTGeometry(width=p.width, height=p.height, **WST_GEOMETRY)


def _cache_path(pk, name):
    return Path(pk["cache"]) / name if pk["cache"] else None


def _save(path, out):
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.stem + ".tmp.npz")
    np.savez(tmp, **out)
    tmp.replace(path)


def quasi_static_run(kind, pk, spec):
    """The quasi-static run of one specimen (from ``cache`` when there): (dict of arrays, counters)."""
    path = _cache_path(pk, f"{Path(pk['path']).stem}_{kind}_{spec:g}_quasi_static.npz")
    if path is not None and path.exists():
        with np.load(path) as z:
            d = {k: z[k] for k in z.files}
        return d, json.loads(str(d.pop("counters")))
    out, counters = _quasi_static_run(kind, pk, spec)
    if path is not None:
        _save(path, {**{k: np.asarray(v) for k, v in out.items()}, "counters": np.asarray(json.dumps(counters))})
    return out, counters


def _quasi_static_run(kind, pk, spec):
    from dem.experiments.tension_quasi_static import uniaxial_tension_quasi_static
    from dem.experiments.wst_quasi_static import brittle_wst_quasi_static

    p = pk["packing"]
    t0 = time.perf_counter()
    if kind == "plate":
        q = uniaxial_tension_quasi_static(p.particles, p.width, p.height, half_crack=spec, **PLATE)
        x, y, peak = q.strain, q.stress, q.sigma_max
    else:
        q = brittle_wst_quasi_static(p.particles, _wst_geometry(p), spec, **WST)
        x, y, peak = q.delta_h, q.force_h, q.f_max
    r = q.rupture
    out = {"x_curve": x, "y_curve": y, "peak": peak, **_breaks_arrays(r.breaks()),
           "wall_s": time.perf_counter() - t0}
    counters = {"n_events": r.n_events, "n_solves": r.n_solves, "n_factorisations": r.n_factorisations,
                "cg_iterations": r.cg_iterations, "closure_iterations": r.closure_iterations,
                "n_detached": int(r.detached_particles.size), "stopped_by": r.stopped_by}
    return out, counters


def compare(kind, pk, spec, rates):
    """One row of the table (module docstring) and the runs it was made from."""
    p = pk["packing"]
    x_split = 0.5 * p.width if kind == "plate" else None
    qs, counters = quasi_static_run(kind, pk, spec)
    ex = {v: explicit_run(kind, pk, spec, v) for v in rates}
    row = {"test": kind, "packing": str(pk["path"]), "seed": pk["seed"], "n_particles": int(p.particles.n),
           ("half_crack" if kind == "plate" else "a_over_b"): spec,
           "quasi_static": {"peak": float(qs["peak"]), "n_breaks": int(qs["contact_i"].size),
                            "wall_s": float(qs["wall_s"]), **counters},
           "explicit": {}}
    for v, e in ex.items():
        jo, no = jaccard_by_order(e, qs)
        jt, nt = jaccard_per_tip(e, qs, x_split)
        row["explicit"][f"{v:g}"] = {
            "peak": float(e["peak"]), "n_breaks": int(e["contact_i"].size), "n_steps": int(e["n_steps"]),
            "wall_s": float(e["wall_s"]), "qs_minus_explicit": float((qs["peak"] - e["peak"]) / e["peak"]),
            "jaccard_by_order": jo, "n_by_order": no, "jaccard_per_tip": jt, "n_per_tip": nt,
            "qs_to_explicit_distance_m": path_distance(qs, e)}
    vs = sorted(rates, reverse=True)
    for a, b in zip(vs, vs[1:]):
        row.setdefault("explicit_rate_change", {})[f"{a:g}->{b:g}"] = float((ex[b]["peak"] - ex[a]["peak"])
                                                                         / ex[b]["peak"])
        row.setdefault("explicit_vs_explicit", {})[f"{a:g}-{b:g}"] = {
            "jaccard_by_order": jaccard_by_order(ex[a], ex[b])[0],
            "jaccard_per_tip": jaccard_per_tip(ex[a], ex[b], x_split)[0]}
    slowest = f"{min(rates):g}"
    row["reference_rate"] = min(rates)
    ref = row["explicit"][slowest]
    row["peak_ok"] = abs(ref["qs_minus_explicit"]) <= 0.03
    row["set_ok"] = ref["jaccard_per_tip"] >= 0.8
    return row, qs, ex


# ------------------------------------------------------------------------------------------ outputs
def table(rows) -> str:
    """The markdown table of docs/rupture.md (against the slowest explicit rate of each row)."""
    lines = ["| test | seed | specimen | explicit rate [mm/s] | peak QS | peak explicit | QS - explicit | "
             "Jaccard per tip (n) | Jaccard by order (n) | median / 90 % distance [mm] | QS wall [s] | "
             "explicit wall [s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        v = r["reference_rate"]
        e = r["explicit"][f"{v:g}"]
        if r["test"] == "plate":
            spec, unit, scale = f"a = {1e3 * r['half_crack']:g} mm", "MPa", 1e-6
        else:
            spec, unit, scale = f"a/b = {r['a_over_b']:g}", "kN", 1e-3
        d = e["qs_to_explicit_distance_m"]
        lines.append(f"| {r['test']} | {r['seed']} | {spec} | {1e3 * v:g} | {scale * r['quasi_static']['peak']:.4f} "
                     f"{unit} | {scale * e['peak']:.4f} {unit} | {100 * e['qs_minus_explicit']:+.2f} % | "
                     f"{e['jaccard_per_tip']:.2f} ({e['n_per_tip']}) | {e['jaccard_by_order']:.2f} "
                     f"({e['n_by_order']}) | {1e3 * d[0]:.2f} / {1e3 * d[1]:.2f} | "
                     f"{r['quasi_static']['wall_s']:.1f} | {e['wall_s']:.0f} |")
    return "\n".join(lines) + "\n"


def figure(kind, cases, out):
    """Both curves and both crack maps of every specimen of one test type (one column each)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from dem.plotting import save_figure

    n = len(cases)
    fig, axes = plt.subplots(2, n, figsize=(3.2 * n, 7.5), squeeze=False,
                             gridspec_kw={"height_ratios": [1, 1.4]})
    for k, (row, qs, ex) in enumerate(cases):
        v = row["reference_rate"]
        e = ex[v]
        if kind == "plate":
            xs, ys, xl, yl = 1e3, 1e-6, "strain [mm/m]", r"$\Sigma$ [MPa]"
            title = f"seed {row['seed']}, a = {1e3 * row['half_crack']:g} mm"
        else:
            xs, ys, xl, yl = 1e3, 1e-3, r"$\delta_h$ [mm]", r"$F_h$ [kN]"
            title = f"seed {row['seed']}, a/b = {row['a_over_b']:g}"
        ax = axes[0, k]
        ax.plot(e["x_curve"] * xs, e["y_curve"] * ys, "-", color="C0", lw=1,
                label=f"explicit, {1e3 * v:g} mm/s")
        ax.plot(qs["x_curve"] * xs, qs["y_curve"] * ys, "-", color="C3", lw=1, label="quasi-static (envelope)")
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7)
        ax = axes[1, k]
        ax.plot(e["x"] * 1e3, e["y"] * 1e3, "o", ms=3, mfc="none", color="C0",
                label=f"explicit ({e['x'].size})")
        ax.plot(qs["x"] * 1e3, qs["y"] * 1e3, ".", ms=2.5, color="C3", label=f"quasi-static ({qs['x'].size})")
        p = row["_packing"]
        ax.set_xlim(0, p.width * 1e3)
        if kind == "plate":
            ax.set_ylim(1e3 * (0.5 * p.height - 0.35 * p.width), 1e3 * (0.5 * p.height + 0.35 * p.width))
        else:
            ax.set_ylim(0, p.height * 1e3)
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
        e_row = row["explicit"][f"{v:g}"]
        ax.set_title(f"broken bonds; Jaccard per tip {e_row['jaccard_per_tip']:.2f}", fontsize=8)
        ax.legend(fontsize=6, loc="upper right")
    fig.tight_layout()
    save_figure(fig, Path(out) / f"rupture_validation_{kind}.png", dpi=110)


def write_outputs(kind, cases, out):
    from dem.io import write_json

    out = Path(out)
    rows = [{k: v for k, v in row.items() if not k.startswith("_")} for row, _, _ in cases]
    write_json(out / f"rupture_validation_{kind}.json", rows)
    figure(kind, cases, out)
    all_rows = []
    for t in ("plate", "wst"):
        f = out / f"rupture_validation_{t}.json"
        if f.exists():
            all_rows += json.loads(f.read_text())
    write_json(out / "rupture_validation.json", all_rows)
    from dem.io import atomic_path

    with atomic_path(out / "rupture_validation.md") as tmp:
        Path(tmp).write_text(table(all_rows))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("test", choices=("plate", "wst"))
    ap.add_argument("--packing", nargs="+", required=True, help="packing HDF5 files (python -m dem pack)")
    ap.add_argument("--half-crack", nargs="+", type=float, default=[0.0035, 0.0105, 0.0385], help="plates [m]")
    ap.add_argument("--velocities", nargs="+", type=float, default=[0.0025], help="plates: explicit rates [m/s]")
    ap.add_argument("--a-over-b", nargs="+", type=float, default=[0.3, 0.7], help="WSTs: a/b [-]")
    ap.add_argument("--v-h", nargs="+", type=float, default=[0.001], help="WSTs: explicit opening rates [m/s]")
    ap.add_argument("--cache", default=None, help="folder of the explicit runs (reused when present)")
    ap.add_argument("--out", default=None, help="folder of the table, the JSON and the figure")
    ap.add_argument("--explicit-only", action="store_true", help="only make the explicit runs (into --cache)")
    ap.add_argument("--quasi-static-only", action="store_true", help="only make the quasi-static runs (into --cache)")
    ap.add_argument("--cached-only", action="store_true",
                    help="only the specimens whose explicit runs are all in --cache (a table of what is done)")
    args = ap.parse_args(argv)
    from dem.packing import load_packing

    specs, rates = (args.half_crack, args.velocities) if args.test == "plate" else (args.a_over_b, args.v_h)
    cases = []
    for path in args.packing:
        p = load_packing(path)
        pk = {"path": path, "packing": p, "cache": args.cache,
              "seed": int(p.params.get("seed", p.stats.get("seed", -1)))}
        for spec in specs:
            if args.quasi_static_only:
                q, c = quasi_static_run(args.test, pk, spec)
                print(f"{path} {spec:g} quasi-static: peak {float(q['peak']):.6g}, {c}", flush=True)
                continue
            if args.cached_only and not all(_cache_path(pk, _explicit_name(args.test, pk, spec, v)).exists()
                                            for v in rates):
                continue
            if args.explicit_only:
                for v in rates:
                    e = explicit_run(args.test, pk, spec, v)
                    print(f"{path} {spec:g} v = {v:g} m/s: peak {float(e['peak']):.6g}, {int(e['n_steps'])} steps, "
                          f"{float(e['wall_s']):.0f} s", flush=True)
                continue
            row, qs, ex = compare(args.test, pk, spec, rates)
            print(json.dumps(row), flush=True)
            row["_packing"] = p
            cases.append((row, qs, ex))
    if args.out:
        write_outputs(args.test, cases, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
