"""Snakemake's report of a finished run, opened in headless Chromium: the scorecard table and the figures are there.

    python benchmarks/report_check.py WORKDIR [--configfile config/ci.yaml] [--out DIR]

WORKDIR is a finished run of the workflow (its results/ and .snakemake/ metadata; `make reproduce`, or the
reduced `snakemake -j2 --configfile config/ci.yaml`). The script makes the report there as `make report`
does (``snakemake all report_timing --report results/report.html``; it runs no job), then loads it in
Chromium twice through the report's own app (``app.setView``, what its buttons call): once showing the
scorecard table, once the scorecard figure. A script appended to a copy of the page reads, in the browser,
the menu React rendered, the scorecard page decoded from the report (its table, rows and status colours)
and the figure's decoded pixel size, and writes them as JSON into the page; Chromium's ``--dump-dom``
returns them and ``--screenshot`` keeps a picture of each view in DIR. Exit 0 when every check holds, 1
otherwise (each failed check is printed), 2 without Chromium.
"""
from __future__ import annotations

import argparse
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

SCORECARD_TABLE = "results/report/scorecard.html"
SCORECARD_FIGURE = "results/report/scorecard.png"
STATUSES = ("PASS", "FAIL", "INFO", "MISSING")

#: runs in the page after the report's app: shows one result and writes what the browser sees as JSON
PROBE = """
<script>
setTimeout(function () {
  var root = document.querySelector("#app");
  var out = {menu: root ? root.innerText : "", categories: Object.keys(categories),
             results: Object.keys(results)};
  var table = results["%(table)s"], figure = results["%(figure)s"];
  out.has_table = !!table; out.has_figure = !!figure;
  if (table) {
    var doc = new DOMParser().parseFromString(atob(table.data_uri.split("base64,")[1]), "text/html");
    var t = doc.querySelector("table#scorecard");
    out.table_rows = t ? t.querySelectorAll("tbody tr").length : 0;
    out.status_cells = {};
    ["PASS", "FAIL", "INFO", "MISSING"].forEach(function (s) {
      out.status_cells[s] = doc.querySelectorAll("td." + s).length; });
  }
  var pngs = Object.keys(results).filter(function (k) { return results[k].mime_type === "image/png"; });
  out.png_count = pngs.length;
  var img = new Image();
  img.onload = img.onerror = function () {
    out.figure_px = [img.naturalWidth, img.naturalHeight];
    if ("%(show)s" === "table") app.setView({content: "html", contentPath: table.data_uri, resultPath: "%(table)s"});
    else app.setView({content: "img", contentPath: figure.data_uri, resultPath: "%(figure)s"});
    var pre = document.createElement("pre"); pre.id = "report-check"; pre.style.display = "none";
    pre.textContent = JSON.stringify(out); document.body.appendChild(pre);
  };
  img.src = figure ? figure.data_uri : "";
}, 500);
</script>
"""


def chromium() -> str | None:
    """The Chromium executable on PATH (Debian's chromium, or chromium-browser, google-chrome), or None."""
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def make_report(workdir: Path, configfiles, report="results/report.html", timeout=600) -> Path:
    """``snakemake all report_timing --report`` in ``workdir`` (the command of `make report`); runs no job."""
    cmd = [sys.executable, "-m", "snakemake", "all", "report_timing", "--report", report, "--configfile",
           *configfiles]
    p = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{(p.stdout + p.stderr)[-3000:]}")
    return workdir / report


def render(browser, report: Path, show: str, screenshot: Path | None = None, timeout=120) -> dict:
    """Load a probed copy of ``report`` in headless Chromium showing ``show`` ('table' or 'figure'); the
    probe's JSON. A screenshot of the same view goes to ``screenshot`` (None: none taken)."""
    page = report.read_text(encoding="utf-8")
    probe = PROBE % {"table": SCORECARD_TABLE, "figure": SCORECARD_FIGURE, "show": show}
    with tempfile.TemporaryDirectory(prefix="report_check_") as tmp:
        copy = Path(tmp) / "report.html"
        head, end, tail = page.rpartition("</body>")  # the last one: the inlined libraries' sources hold others
        copy.write_text(head + probe + end + tail, encoding="utf-8")
        base = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                f"--user-data-dir={tmp}/profile", "--virtual-time-budget=10000",
                "--window-size=1500,1000" if show == "table" else "--window-size=1500,1900"]
        dom = subprocess.run(base + ["--dump-dom", copy.as_uri()], capture_output=True, text=True,
                             timeout=timeout).stdout
        if screenshot is not None:
            subprocess.run(base + [f"--screenshot={screenshot}", copy.as_uri()], capture_output=True,
                           timeout=timeout)
    m = re.search(r'<pre id="report-check"[^>]*>(.*?)</pre>', dom, re.S)
    if not m:
        raise RuntimeError(f"the probe wrote nothing: the report's app did not run in Chromium\n{dom[-2000:]}")
    return json.loads(html.unescape(m.group(1)))


def checks(seen: dict, reference_rows: int | None = None) -> list[str]:
    """What is wrong with what the browser saw (empty: the report holds the scorecard and the figures)."""
    bad = []
    if not seen["has_table"]:
        bad.append(f"{SCORECARD_TABLE} is not a result of the report")
    elif not seen["table_rows"]:
        bad.append("the scorecard page has no table#scorecard rows")
    elif reference_rows is not None and seen["table_rows"] != reference_rows:
        bad.append(f"the scorecard table has {seen['table_rows']} rows, the reference {reference_rows}")
    if seen.get("has_table") and sum(seen["status_cells"].values()) != seen["table_rows"]:
        bad.append(f"status cells {seen['status_cells']} do not add up to the {seen['table_rows']} rows")
    if not seen["has_figure"] or min(seen.get("figure_px") or [0]) <= 0:
        bad.append(f"{SCORECARD_FIGURE} is missing or does not decode in Chromium ({seen.get('figure_px')})")
    if seen["png_count"] < 2:
        bad.append(f"only {seen['png_count']} PNG results: the campaigns' figures are not in the report")
    chapters = [c for c in seen["categories"] if c.startswith("Chapter ")]
    if not chapters:
        bad.append(f"no 'Chapter N - ...' category in the report: {seen['categories']}")
    missing = [c for c in seen["categories"] if c not in seen["menu"]]
    if missing:
        bad.append(f"the rendered menu lacks the categories {missing}")
    return bad


def check(workdir: Path, configfiles, *, out: Path | None = None, make=True) -> tuple[dict, list[str]]:
    """Make the report of the finished run in ``workdir`` (unless ``make`` is False), open it in Chromium
    showing the scorecard table, then the scorecard figure (with screenshots in ``out``, if given):
    (what the browser saw, the failed checks). RuntimeError without Chromium."""
    browser = chromium()
    if browser is None:
        raise RuntimeError("no Chromium on PATH (Debian: apt-get install chromium)")
    work = Path(workdir).resolve()
    report = make_report(work, configfiles) if make else work / "results" / "report.html"
    if out is not None:
        Path(out).mkdir(parents=True, exist_ok=True)
    seen = {"report": str(report), "report_mb": os.path.getsize(report) / 1e6}
    for show in ("table", "figure"):
        shot = Path(out).resolve() / f"report_{show}.png" if out is not None else None
        seen[show] = render(browser, report, show, shot)
    ref = work / "config" / "reference.yaml"
    n_ref = len(re.findall(r"^  - id:", ref.read_text(), re.M)) if ref.is_file() else None
    return seen, checks(seen["table"], n_ref) + checks(seen["figure"], n_ref)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("workdir", type=Path, help="a finished run of the workflow")
    ap.add_argument("--configfile", nargs="+", default=["config/config.yaml"],
                    help="the run's config files, as given to snakemake (default: config/config.yaml)")
    ap.add_argument("--out", type=Path, default=None, help="screenshots go here (WORKDIR/results/report_check)")
    ap.add_argument("--no-make", action="store_true", help="check the existing results/report.html")
    args = ap.parse_args(argv)
    if chromium() is None:
        print("no Chromium on PATH (Debian: apt-get install chromium)", file=sys.stderr)
        return 2
    out = args.out or args.workdir / "results" / "report_check"
    seen, bad = check(args.workdir, args.configfile, out=out, make=not args.no_make)
    s = seen["table"]
    print(f"report {seen['report']} ({seen['report_mb']:.1f} MB): {len(s['results'])} results, "
          f"{s['png_count']} PNG, categories {s['categories']}; scorecard table {s.get('table_rows')} rows "
          f"{s.get('status_cells')}; figure {s.get('figure_px')} px; screenshots in {out}")
    for b in sorted(set(bad)):
        print(f"FAILED: {b}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
