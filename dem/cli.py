"""Command line: ``python -m dem <command> ...``.

Each command lives in a module exposing ``add_arguments(parser)`` and ``main(args) -> int``; an entry
``(module, help, prefix)`` uses ``add_<prefix>_arguments`` and ``<prefix>_main`` instead, so that one
module can hold the related commands of a campaign. A help names the thesis section and the outputs
(``-> ...``); :data:`GROUPS` orders ``python -m dem --help`` by campaign (a command in no group is listed
under "Other"). This file only dispatches. Exit codes: 0 success, 1 failed run, 2 bad input.

A single run (:data:`RUNS`) writes one start and one end line on stderr; its progress bar (tqdm) shows only
when stderr is a terminal, so a workflow log holds these two lines and the run's own summary line.
"""
from __future__ import annotations

import argparse
import importlib
import sys
import time

import dem.blas_threads  # noqa: F401  (before NumPy: single-threaded BLAS by default)
from dem.errors import ConfigError, DivergenceError

#: command name -> (module, one-line help: what, thesis section, -> outputs[, function prefix])
COMMANDS = {
    "cracked-plate": ("dem.commands.cracked_plate", "one cracked plate in tension (3.5.3.1) -> RUN.nc", "run"),
    "cracked-plate-aggregate": ("dem.commands.cracked_plate", "collect cracked-plate runs (3.5.3) -> "
                                "cracked_plate.nc", "aggregate"),
    "cracked-plate-fit": ("dem.commands.cracked_plate", "strength, toughness, energetic size-effect fit (3.5.3, "
                          "App. B) -> fit.json, metrics.json", "fit"),
    "cracked-plate-figures": ("dem.commands.cracked_plate", "draw Figure 3.11 (3.5.3) -> PNGs in "
                              "--outdir", "figures"),
    "wst-brittle": ("dem.commands.wst_brittle", "one brittle wedge-splitting test (3.6) -> RUN.nc", "run"),
    "wst-brittle-aggregate": ("dem.commands.wst_brittle", "collect brittle WSTs, compare with LEFM (3.6) -> "
                              "dataset .nc, metrics.json", "aggregate"),
    "wst-brittle-figures": ("dem.commands.wst_brittle", "draw Figure 3.13 (3.6) -> PNGs in --outdir", "figures"),
    "pack": ("dem.commands.pack", "a seeded packing (3.3) -> PACKING.h5"),
    "inspect": ("dem.commands.inspect", "statistics of a packing file (3.3) -> printed"),
    "export-vtk": ("dem.commands.export_vtk", "ParaView files of a run's saved states (docs/paraview.md) -> VTU, "
                   "PVD in --out"),
    "bench": ("dem.bench", "a benchmark of the engine (App. A) -> printed"),
    "ctt": ("dem.commands.ctt", "one constrained tensile test: E and nu of a packing (3.4.1) -> RUN.nc"),
    "elastic-aggregate": ("dem.commands.elastic", "collect CTT runs (3.4.2) -> elastic.nc (seed, "
                          "e_cmod, k_ratio)", "aggregate"),
    "elastic-fit": ("dem.commands.elastic", "fit eq 3.11-3.12 per seed (3.4.4) -> fit.json, metrics.json", "fit"),
    "elastic-figures": ("dem.commands.elastic", "draw Figures 3.5-3.7 (3.4) -> PNGs in --outdir", "figures"),
    "calibrate": ("dem.commands.calibrate", "material E, nu [, Sigma^t, G_IC] -> contact E_cmod, k_ratio [, sigma, "
                  "G_c] by our fits (3.4.4, 4.4.2.1) -> calibration JSON (--out or --json)"),
    "own-material-args": ("dem.commands.own_material", "the --e-cmod, --k-ratio of a calibration (README, Your own "
                          "asphalt) -> printed", "args"),
    "own-material-summary": ("dem.commands.own_material", "4PB fatigue of your own asphalt: no grid, bonded grid, "
                             "grid on an interface of K_t (5.8) -> summary.md, .png, .json", "summary"),
    "scorecard": ("dem.scorecard", "compare our metrics with the thesis's numbers (config/reference.yaml) -> "
                  "scorecard.csv, scorecard.md"),
    "scorecard-report": ("dem.commands.scorecard_report", "scorecard table and figure, run provenance page "
                         "(config/reference.yaml) -> HTML, PNG, provenance page"),
    "scorecard-readme": ("dem.commands.scorecard_readme", "the scorecard summary of the README (make readme, "
                         "config/reference.yaml) from scorecard.csv -> README.md's marked block"),
    "timing": ("dem.commands.timing", "cost of the reproduction per campaign from the jobs' benchmark tables "
               "(docs/workflow.md) -> timing.csv, timing.md"),
    "im-fit": ("dem.commands.interface_model", "fit the interface model IM to an F_h-delta_h curve (4.4.3) -> JSON "
               "(E_i/w_i, Sigma_i, G_i)", "fit"),
    "im-band": ("dem.commands.interface_model", "the IM with a band's DTT law and strength profile against its WST "
                "(4.4.3, docs/cohesive.md) -> JSON, metrics", "band"),
    "im-convergence": ("dem.commands.interface_model", "IM convergence in the number of springs (4.4.3, Figure "
                       "4.18) -> .nc, .json", "convergence"),
    "im-experiments": ("dem.commands.interface_model", "IM of Kim's and Gharbi's WSTs, LEFM limits (4.2, 4.6, App. "
                       "D) -> .nc, .json, metrics", "experiments"),
    "im-figures": ("dem.commands.interface_model", "draw the IM's Figures 4.18-4.21, 4.26, D.1 (4.4.3, App. D) -> "
                   "PNGs in --outdir", "figures"),
    "fatigue-4pb": ("dem.commands.fatigue", "one 4-point-bending fatigue test, L2R law (5.5-5.7) -> "
                    "RUN.nc", "run4pb"),
    "fatigue-tc": ("dem.commands.fatigue", "one tension-compression fatigue test, L2R law (5.4) -> RUN.nc", "runtc"),
    "fatigue-aggregate": ("dem.commands.fatigue", "collect fatigue runs (5.4-5.7) -> dataset .nc, "
                          "metrics.json", "aggregate"),
    "fatigue-figures": ("dem.commands.fatigue", "draw Figures 5.8-5.24 (5.4-5.7) -> PNGs in --outdir", "figures"),
    "wst-cohesive": ("dem.commands.wst_cohesive", "one cohesive WST or DTT, with or without interface (4.3.2, 4.4, "
                     "4.5) -> RUN.nc", "run"),
    "wst-cohesive-mean": ("dem.commands.wst_cohesive_aggregate", "mean F_h(delta_h) curve of cohesive runs (4.4.4) -> "
                          "mean_curve.nc, point JSON", "mean"),
    "wst-cohesive-checks": ("dem.commands.wst_cohesive_aggregate", "loading-rate and particle-size checks (4.3.2) -> "
                            "checks.json, metrics", "checks"),
    "wst-cohesive-calibrate": ("dem.commands.wst_cohesive_aggregate", "AC contact strength and energy from measured "
                               "Sigma^t/sigma_n and G_IC/G_c (4.4.2.1) -> ac_contact.json, metrics", "calibrate"),
    "wst-cohesive-ac-check": ("dem.commands.wst_cohesive_ac_check", "the AC calibration's WST by its solver "
                              "against the explicit engine at a converged rate (4.4.2.1) -> metrics.json"),
    "crack-plane": ("dem.commands.crack_plane", "energy a straight crack releases along the interface WST's crack "
                    "plane, over the contact G_c (4.3.1, eq 4.12, 4.13) -> JSON, metrics"),
    "wst-interface-metrics": ("dem.commands.wst_interface_metrics", "interface WST metrics: the F_v/F_h band of eq "
                              "4.15 and the default point's rate check (4.4.2.2) -> metrics.json"),
    "wst-interface-table": ("dem.commands.wst_interface_metrics", "Tables 4.1-4.4 and slopes from the IM fits; DTT "
                            "best crack length (4.4.4, 4.5) -> CSV tables in --outdir, metrics", "table"),
    "wst-cohesive-figures": ("dem.commands.wst_cohesive_figures", "draw Figures 4.6, 4.7, 4.12-4.14b, 4.19-4.23, "
                             "4.25, DEM side (4.3-4.5) -> PNGs in --outdir", "figures"),
    "fiber-monotonic": ("dem.commands.fiber", "4PB monotonic test with and without bars (5.8.1.1) -> "
                        "RUN.nc", "monotonic"),
    "fiber-shear": ("dem.commands.fiber", "shear test of the interface layers: K_t(k_n,int) (5.8.2) -> "
                    "RUN.nc", "shear"),
    "fiber-fit": ("dem.commands.fiber", "fit our K_t(k_n,int) curve from shear tests (5.8.2, eq 5.21) -> "
                  "kt_fit.json", "fit"),
    "fiber-fv0": ("dem.commands.fiber", "initial 4PB force of every fiber case (5.8, Table 5.1) -> RUN.nc", "fv0"),
    "fiber-fatigue": ("dem.commands.fiber", "one 4PB fatigue run with fiber grids (5.8) -> RUN.nc", "fatigue"),
    "fiber-aggregate": ("dem.commands.fiber_report", "collect the fiber runs (5.8) -> fiber.nc, metrics.json, "
                        "fv0_sweep.md", "aggregate"),
    "fiber-figures": ("dem.commands.fiber_report", "draw Figures 5.26-5.35 equivalents (5.8) -> PNGs in "
                      "--outdir", "figures"),
}

#: ``python -m dem --help``: campaign title -> its commands, in the order of the thesis
GROUPS = {
    "Packings (3.3)": ["pack", "inspect"],
    "Elastic calibration (3.4)": ["ctt", "elastic-aggregate", "elastic-fit", "elastic-figures", "calibrate"],
    "Cracked plates (3.5)": ["cracked-plate", "cracked-plate-aggregate", "cracked-plate-fit",
                             "cracked-plate-figures"],
    "Brittle wedge-splitting test (3.6)": ["wst-brittle", "wst-brittle-aggregate", "wst-brittle-figures"],
    "Interface model IM (4.4.3, App. D)": ["im-fit", "im-band", "im-convergence", "im-experiments", "im-figures"],
    "Cohesive WST and interfaces (4.3-4.5)": ["wst-cohesive", "wst-cohesive-mean", "wst-cohesive-checks",
                                              "wst-cohesive-calibrate", "wst-cohesive-ac-check", "crack-plane",
                                              "wst-interface-metrics", "wst-interface-table", "wst-cohesive-figures"],
    "Fatigue, L2R law (5.3-5.7)": ["fatigue-4pb", "fatigue-tc", "fatigue-aggregate", "fatigue-figures"],
    "Fiber glass grids (5.8)": ["fiber-monotonic", "fiber-shear", "fiber-fit", "fiber-fv0", "fiber-fatigue",
                                "fiber-aggregate", "fiber-figures"],
    "Your own asphalt (README)": ["calibrate", "own-material-args", "own-material-summary"],
    "Reports and tools": ["scorecard", "scorecard-report", "scorecard-readme", "timing", "export-vtk", "bench"],
}

#: the single runs: one start and one end line on stderr
RUNS = {"pack", "ctt", "cracked-plate", "wst-brittle", "wst-cohesive", "fatigue-4pb", "fatigue-tc",
        "fiber-monotonic", "fiber-shear", "fiber-fv0", "fiber-fatigue"}


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's default is exit 2 too; keep the message clear
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {message}\n")


def command_table(width=30) -> str:
    """The commands grouped by campaign, one line each (name, help), as ``python -m dem --help`` shows them."""
    lines = []
    groups = dict(GROUPS)
    other = [n for n in COMMANDS if not any(n in g for g in GROUPS.values())]
    if other:
        groups["Other"] = other
    for title, names in groups.items():
        names = [n for n in names if n in COMMANDS]
        if not names:
            continue
        lines.append(f"{title}:")
        lines += [f"  {n:<{width}}{COMMANDS[n][1]}" for n in names]
        lines.append("")
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python -m dem", description=__doc__.splitlines()[0],
                     epilog="commands by campaign (python -m dem <command> --help for its options):\n\n"
                            + command_table(),
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser, metavar="<command>")
    for name, (module, help_, *prefix) in COMMANDS.items():
        p = sub.add_parser(name, description=help_)
        mod = importlib.import_module(module)
        if prefix:
            getattr(mod, f"add_{prefix[0]}_arguments")(p)
            p.set_defaults(_main=getattr(mod, f"{prefix[0]}_main"))
        else:
            mod.add_arguments(p)
            p.set_defaults(_main=mod.main)
    return parser


def _run(args) -> int:
    try:
        return int(args._main(args) or 0)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except (DivergenceError, RuntimeError) as e:  # a run that diverged or did not reach its goal
        print(f"run failed: {e}", file=sys.stderr)
        return 1


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    if args.command not in RUNS:
        return _run(args)
    out = getattr(args, "out", None)
    print(f"start: python -m dem {args.command}" + (f" -> {out}" if out else ""), file=sys.stderr, flush=True)
    t0 = time.perf_counter()
    rc = _run(args)
    print(f"end: python -m dem {args.command}, exit {rc}, {time.perf_counter() - t0:.1f} s wall", file=sys.stderr,
          flush=True)
    return rc


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
