"""Command of the AC calibration's solver check (thesis 4.4.2.1).

  python -m dem wst-cohesive-ac-check --runs RUN.nc ... --reference-runs RUN.nc ... --out metrics.json

The AC calibration reads G_IC / G_c from one WST (``wst_cohesive.ac_calibration.wst_solver``, quasi-static by
default). The check runs the same WST on a coarser packing by that solver (``--runs``) and by the explicit
engine at a converged rate (``--reference-runs``, the same specimens) and writes, per seed and as the largest
over the seeds, the relative changes of F_h,max (``wst_coh_ac.rate_change``) and of G_IC
(``wst_coh_ac_GIC.rate_change``, the converged flag of the row ``wst_coh.GIC_over_Gc``). The comparison is
:func:`dem.analysis.wst_interface.rate_change`, the same as the interface DTTs' and the default point's.
"""
from __future__ import annotations


def add_arguments(p):
    p.add_argument("--runs", nargs="+", required=True, help="the check's WSTs by the calibration's solver")
    p.add_argument("--reference-runs", nargs="+", required=True,
                   help="the same specimens' WSTs by the explicit engine at a converged rate")
    p.add_argument("--out", required=True, help="metrics.json")


def _by_seed(paths, key) -> dict:
    """{seed: attribute ``key``} of run files (F_h,max 'f_max' [N], 'G_IC' [N/m])."""
    from dem.analysis.wst_cohesive import read_curve

    return {int(a["seed"]): float(a[key]) for a in (read_curve(p)["attrs"] for p in paths)}


def main(args) -> int:
    from dem.analysis.wst_interface import rate_change
    from dem.io import write_json

    out = {**rate_change(_by_seed(args.runs, "f_max"), _by_seed(args.reference_runs, "f_max"), name="wst_coh_ac"),
           **rate_change(_by_seed(args.runs, "G_IC"), _by_seed(args.reference_runs, "G_IC"), name="wst_coh_ac_GIC")}
    write_json(args.out, out)
    print(f"wst_coh_ac.rate_change = {out['wst_coh_ac.rate_change']:.4g}, "
          f"wst_coh_ac_GIC.rate_change = {out['wst_coh_ac_GIC.rate_change']:.4g}")
    return 0
