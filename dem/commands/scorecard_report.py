"""The scorecard's report items: its table as HTML, its figure, and the run's provenance page.

``python -m dem scorecard-report --reference config/reference.yaml --out-html T.html --out-png F.png
--out-provenance P.html [--config-sha256 H] METRICS.json [...]``

The rows are evaluated as ``python -m dem scorecard`` does (dem.scorecard); the figure is
dem.analysis.scorecard_figure; the provenance page lists the commit, the package versions
(dem.provenance) and the hash of the run's configuration that the workflow passes.
"""
from __future__ import annotations

import json
import re
from html import escape
from pathlib import Path

from dem import provenance
from dem.analysis import scorecard_figure
from dem.errors import ConfigError
from dem.io import atomic_path
from dem.scorecard import evaluate, load_metrics, load_reference, summary_line, write_html

_SHA256 = re.compile(r"^[0-9a-f]{64}$")


def add_arguments(parser):
    parser.add_argument("metrics", nargs="*", metavar="METRICS.json", help="the campaigns' metrics files")
    parser.add_argument("--reference", required=True, help="YAML list of thesis numbers (config/reference.yaml)")
    parser.add_argument("--out-html", required=True, help="scorecard table with status colours (HTML)")
    parser.add_argument("--out-png", required=True, help="ours / thesis of every row on a log axis (PNG)")
    parser.add_argument("--out-provenance", required=True, help="commit, package versions, config hash (HTML)")
    parser.add_argument("--config-sha256", default=None,
                        help="SHA-256 of the run's configuration as canonical JSON (the workflow computes it)")


def provenance_page(attrs: dict, *, config_sha256=None, scorecard="") -> str:
    """One HTML page of a provenance dict (dem.provenance.provenance) and the run's configuration."""
    versions = json.loads(attrs["package_versions"])
    rows = [("git commit", attrs["git_commit"]), ("dem version", attrs["dem_version"]),
            ("config SHA-256 (canonical JSON)", config_sha256 or "not given"),
            ("NUMBA_NUM_THREADS", attrs["numba_num_threads"]), ("scorecard", scorecard),
            ("command", attrs["command"])]
    rows += [(f"package {k}", v) for k, v in sorted(versions.items())]
    body = "\n".join(f"<tr><th>{escape(str(k))}</th><td><code>{escape(str(v))}</code></td></tr>" for k, v in rows)
    return ('<!DOCTYPE html>\n<html><head><meta charset="utf-8"><title>Provenance of the run</title><style>'
            "body{font-family:sans-serif;font-size:13px;margin:1em}table{border-collapse:collapse}"
            "th,td{border:1px solid #bbb;padding:3px 8px;text-align:left}th{background:#eee}</style></head>"
            f'<body><h1>Provenance of the run</h1><table id="provenance">\n{body}\n</table></body></html>\n')


def main(args) -> int:
    if args.config_sha256 is not None and not _SHA256.match(args.config_sha256):
        raise ConfigError(f"--config-sha256 = {args.config_sha256!r}; must be 64 lower-case hex digits")
    rows = load_reference(args.reference)
    results = evaluate(rows, load_metrics(args.metrics))
    write_html(results, args.out_html)
    scorecard_figure.draw(rows, results, args.out_png)
    page = provenance_page(provenance.provenance(), config_sha256=args.config_sha256,
                           scorecard=summary_line(results))
    with atomic_path(args.out_provenance) as tmp:
        Path(tmp).write_text(page, encoding="utf-8")
    print(summary_line(results))
    return 0
