"""Command line: ``python -m dem <command> ...``.

Each command lives in a module exposing ``add_arguments(parser)`` and ``main(args) -> int``; an entry
``(module, help, prefix)`` uses ``add_<prefix>_arguments`` and ``<prefix>_main`` instead, so that one
module can hold the related commands of a campaign. This file only dispatches. Exit codes: 0 success, 1 failed run, 2 bad input.
"""
from __future__ import annotations

import argparse
import importlib
import sys

import dem.blas_threads  # noqa: F401  (before NumPy: single-threaded BLAS by default)
from dem.errors import ConfigError, DivergenceError

#: command name -> (module, one-line help[, function prefix])
COMMANDS = {
    "cracked-plate": ("dem.commands.cracked_plate", "one cracked plate in tension (thesis 3.5.3.1)", "run"),
    "cracked-plate-aggregate": ("dem.commands.cracked_plate", "collect cracked-plate runs into one dataset",
                                "aggregate"),
    "cracked-plate-fit": ("dem.commands.cracked_plate", "fit strength, toughness and the energetic model",
                          "fit"),
    "cracked-plate-figures": ("dem.commands.cracked_plate", "draw thesis Figure 3.11", "figures"),
    "wst-brittle": ("dem.commands.wst_brittle", "one brittle wedge-splitting test (thesis 3.6)", "run"),
    "wst-brittle-aggregate": ("dem.commands.wst_brittle", "collect brittle WSTs and compare with LEFM",
                              "aggregate"),
    "wst-brittle-figures": ("dem.commands.wst_brittle", "draw thesis Figure 3.13", "figures"),
    "pack": ("dem.commands.pack", "generate a seeded packing (thesis Section 3.3) into HDF5"),
    "inspect": ("dem.commands.inspect", "print the statistics of a packing file"),
    "export-vtk": ("dem.commands.export_vtk", "ParaView files (VTU, PVD) of a run's saved states (docs/paraview.md)"),
    "bench": ("dem.bench", "run a benchmark and print its figures"),
    "ctt": ("dem.commands.ctt", "one constrained tensile test: E and nu of a packing (thesis 3.4.1)"),
    "elastic-aggregate": ("dem.commands.elastic", "collect CTT runs into the elastic dataset (seed, e_cmod, "
                          "k_ratio)", "aggregate"),
    "elastic-fit": ("dem.commands.elastic", "fit eq 3.11-3.12 per seed; write fit.json and metrics.json", "fit"),
    "elastic-figures": ("dem.commands.elastic", "draw thesis Figures 3.5-3.7", "figures"),
    "calibrate": ("dem.commands.calibrate", "map target (E, nu) to (E_cmod, k_ratio) by inverting the fit"),
    "own-material-args": ("dem.commands.own_material", "print the --e-cmod, --k-ratio of a calibration", "args"),
    "own-material-summary": ("dem.commands.own_material", "one-page 4PB fatigue summary of your own asphalt: "
                             "no grid, bonded grid, grid on an interface of K_t (5.8)", "summary"),
    "scorecard": ("dem.scorecard", "compare our metrics with the thesis numbers (config/reference.yaml)"),
    "scorecard-report": ("dem.commands.scorecard_report", "scorecard table (HTML) and figure, run provenance page"),
    "timing": ("dem.commands.timing", "cost of the reproduction per campaign from the jobs' benchmark tables"),
    "im-fit": ("dem.commands.interface_model", "fit the interface model IM to an F_h-delta_h curve (thesis 4.4.3)",
               "fit"),
    "im-band": ("dem.commands.interface_model", "the IM with a band's DTT law and strength profile against its "
                "WST (docs/cohesive.md)", "band"),
    "im-convergence": ("dem.commands.interface_model", "IM convergence in the number of springs (Figure 4.18)",
                       "convergence"),
    "im-experiments": ("dem.commands.interface_model", "IM of Kim's and Gharbi's WSTs, LEFM limits (4.2, 4.6, App. D)",
                       "experiments"),
    "im-figures": ("dem.commands.interface_model", "draw Figures 4.18-4.21, 4.26, D.1 (IM)", "figures"),
    "fatigue-4pb": ("dem.commands.fatigue", "one 4-point-bending fatigue test, L2R law (thesis 5.5-5.7)",
                    "run4pb"),
    "fatigue-tc": ("dem.commands.fatigue", "one tension-compression fatigue test, L2R law (thesis 5.4)", "runtc"),
    "fatigue-aggregate": ("dem.commands.fatigue", "collect fatigue runs; write the dataset and metrics.json",
                          "aggregate"),
    "fatigue-figures": ("dem.commands.fatigue", "draw thesis Figures 5.8-5.24 (fatigue)", "figures"),
    "wst-cohesive": ("dem.commands.wst_cohesive", "one cohesive WST or DTT, with or without interface "
                     "(thesis 4.3.2, 4.4, 4.5)", "run"),
    "wst-cohesive-mean": ("dem.commands.wst_cohesive", "mean F_h(delta_h) curve of cohesive runs", "mean"),
    "wst-cohesive-checks": ("dem.commands.wst_cohesive", "loading-rate and particle-size checks (thesis 4.3.2)",
                            "checks"),
    "wst-cohesive-calibrate": ("dem.commands.wst_cohesive", "AC contact strength and energy from measured "
                               "Sigma^t/sigma_n and G_IC/G_c", "calibrate"),
    "crack-plane": ("dem.commands.crack_plane", "energy a straight crack releases along the interface WST's "
                    "crack plane, over the contact G_c (thesis 4.3.1, eq 4.12, 4.13)"),
    "wst-interface-metrics": ("dem.commands.wst_interface_metrics", "interface WST metrics: the F_v/F_h band of "
                              "eq 4.15 and the default point's rate check (thesis 4.4.2.2)"),
    "wst-interface-table": ("dem.commands.wst_interface_metrics", "Tables 4.1-4.4 and slopes from the IM fits; "
                            "DTT best crack length (thesis 4.4.4, 4.5)", "table"),
    "wst-cohesive-figures": ("dem.commands.wst_cohesive_figures", "draw thesis Figures 4.6, 4.7, 4.12-4.14b, "
                             "4.19-4.23, 4.25 (DEM side)", "figures"),
    "fiber-monotonic": ("dem.commands.fiber", "4PB monotonic test with and without bars (thesis 5.8.1.1)",
                        "monotonic"),
    "fiber-shear": ("dem.commands.fiber", "shear test of the interface layers: K_t(k_n,int) (thesis 5.8.2)", "shear"),
    "fiber-fit": ("dem.commands.fiber", "fit our K_t(k_n,int) curve from shear tests", "fit"),
    "fiber-fv0": ("dem.commands.fiber", "initial 4PB force of every fiber case (thesis Table 5.1)", "fv0"),
    "fiber-fatigue": ("dem.commands.fiber", "one 4PB fatigue run with fiber grids (thesis 5.8)", "fatigue"),
    "fiber-aggregate": ("dem.commands.fiber_report", "collect the fiber runs into one dataset and the metrics",
                        "aggregate"),
    "fiber-figures": ("dem.commands.fiber_report", "draw thesis Figures 5.26-5.35 equivalents", "figures"),
}


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's default is exit 2 too; keep the message clear
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python -m dem", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for name, (module, help_, *prefix) in COMMANDS.items():
        p = sub.add_parser(name, help=help_, description=help_)
        mod = importlib.import_module(module)
        if prefix:
            getattr(mod, f"add_{prefix[0]}_arguments")(p)
            p.set_defaults(_main=getattr(mod, f"{prefix[0]}_main"))
        else:
            mod.add_arguments(p)
            p.set_defaults(_main=mod.main)
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args._main(args) or 0)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except (DivergenceError, RuntimeError) as e:  # a run that diverged or did not reach its goal
        print(f"run failed: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
