"""Your own asphalt (README, "Your own asphalt"; thesis 5.8): the contact arguments of a calibration and the
one-page summary of the three 4PB fatigue runs (:mod:`dem.analysis.own_material`).

  python -m dem own-material-args --calibration calibration.json        # prints --e-cmod X --k-ratio Y
  python -m dem own-material-summary --calibration calibration.json --material JSON --runs RUN.nc ...
                                     --out-md summary.md --out-fig summary.png --out-json summary.json
"""
from __future__ import annotations

import json
from pathlib import Path

from dem.errors import ConfigError


def _read_calibration(path) -> dict:
    """The calibrate --out JSON (e_cmod [Pa], k_ratio [-] > 0); ConfigError naming --calibration otherwise."""
    from dem.io import read_json

    return read_json(path, "--calibration (python -m dem calibrate --out)", ("e_cmod", "k_ratio"), positive=True)


def add_args_arguments(p):
    p.add_argument("--calibration", required=True, help="the JSON of python -m dem calibrate --out")


def args_main(args) -> int:
    """Print the contact arguments a fiber command takes (--e-cmod [Pa], --k-ratio [-]) on one line."""
    from dem.campaigns.args import cli_args

    d = _read_calibration(args.calibration)
    print(cli_args({"e_cmod": float(d["e_cmod"]), "k_ratio": float(d["k_ratio"])}))
    return 0


def add_summary_arguments(p):
    p.add_argument("--calibration", required=True, help="the JSON of python -m dem calibrate --out")
    p.add_argument("--material", required=True, help="JSON: the config's own_material section")
    p.add_argument("--runs", nargs="+", required=True, help="fiber-fatigue runs, every case on every seed")
    p.add_argument("--out-md", required=True, help="summary.md")
    p.add_argument("--out-fig", required=True, help="summary.png: F/F_0 against N")
    p.add_argument("--out-json", required=True, help="summary.json: the numbers of the page, with provenance")


def summary_main(args) -> int:
    import sys

    from dem.analysis.own_material import figure, markdown, read_run, summarize
    from dem.io import atomic_path, write_json
    from dem.plotting import save_figure
    from dem.provenance import provenance

    try:
        material = json.loads(args.material)
    except json.JSONDecodeError as e:
        raise ConfigError(f"--material is not valid JSON: {e}") from None
    runs = [read_run(p) for p in args.runs]
    s = summarize(runs, _read_calibration(args.calibration), material)
    write_json(args.out_json, {**s, "provenance": provenance({"material": material, "runs": args.runs})})
    save_figure(figure(runs, s), args.out_fig)
    with atomic_path(args.out_md) as tmp:
        tmp.write_text(markdown(s))
    print(f"wrote {args.out_md}: lives " + ", ".join(f"{c} {d['life']:.4g}" for c, d in s["cases"].items()),
          file=sys.stderr)
    return 0
