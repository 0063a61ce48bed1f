"""The report's scorecard items (dem.scorecard's report helpers, dem.analysis.scorecard_figure,
`python -m dem scorecard-report`) and the scorecard page in headless Chromium (skipped without it).

The whole Snakemake report of the reduced run is checked in Chromium by benchmarks/report_check.py.
"""
import argparse
import json
import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from dem.errors import ConfigError
from dem.scorecard import (FAIL, INFO, MISSING, PASS, check_row, evaluate, load_reference, report_scale,
                           scaled_point, tolerance_interval, verdict, write_html)

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
import report_check  # noqa: E402  (benchmarks/report_check.py: the Chromium helpers)


def row(thesis, tolerance, **kw):
    return check_row({"id": kw.pop("id", "t.x"), "quantity": "q", "thesis": thesis, "unit": "1",
                      "tolerance": tolerance, "section": "s", "why": "w", "converged": "n.a.", **kw})


@pytest.mark.parametrize("r", load_reference(ROOT / "config" / "reference.yaml"), ids=lambda r: r["id"])
def test_tolerance_interval_is_what_verdict_passes(r):
    """Every reference row: just inside the interval's finite ends PASS, a step beyond them FAILs."""
    lo, hi = tolerance_interval(r)
    assert lo <= hi
    if lo == hi:   # an exact value (absolute, 0)
        assert verdict(r, lo) == PASS
    for end, outward in ((lo, -1), (hi, +1)):
        if math.isfinite(end):
            scale = max(abs(end), 1.0)
            if lo < hi:
                assert verdict(r, end - outward * 1e-12 * scale) == PASS   # rounding at the end itself
            assert verdict(r, end + outward * 1e-6 * scale) == FAIL


def test_scaled_point_of_a_negative_thesis_keeps_low_below_high():
    r = row(-2.0, {"kind": "relative", "value": 0.1})
    (res,) = evaluate([r], {"t.x": {"mean": -2.1, "std": 0.2, "n": 3}})
    p = scaled_point(r, res)
    assert p["scale"] == "thesis" and p["low"] == pytest.approx(0.9) and p["high"] == pytest.approx(1.1)
    assert p["ratio"] == pytest.approx(1.05) and p["ratio_std"] == pytest.approx(0.1)


def test_claims_in_words_are_scaled_by_their_bound():
    assert report_scale(row("quasi-static", {"kind": "max", "value": 0.02})) == (0.02, "bound")
    assert report_scale(row("about 20", {"kind": "range", "low": 18, "high": 22})) == (20.0, "bound")
    assert report_scale(row(0.0, {"kind": "absolute", "value": 0.5})) == (0.5, "bound")
    assert report_scale(row("none", {"kind": "max", "value": 0.0})) == (None, "bound")
    r = row("quasi-static", {"kind": "max", "value": 0.02})
    (res,) = evaluate([r], {"t.x": 0.01})
    p = scaled_point(r, res)
    assert p["ratio"] == pytest.approx(0.5) and p["high"] == pytest.approx(1.0) and p["low"] == -math.inf


def _four_rows():
    rows = [row(1.0, {"kind": "relative", "value": 0.1}, id="a.pass"),
            row(1.0, {"kind": "relative", "value": 0.1}, id="b.fail"),
            row(1.0, {"kind": "relative", "value": 0.1}, id="c.info", info="the thesis's text <contradicts> it"),
            row("stable", {"kind": "max", "value": 0.02}, id="d.missing")]
    metrics = {"a.pass": {"mean": 1.05, "std": 0.01, "n": 3}, "b.fail": 2.0, "c.info": 1.0}
    return rows, evaluate(rows, metrics)


def test_html_table_colours_each_row_by_its_status(tmp_path):
    rows, results = _four_rows()
    write_html(results, tmp_path / "s.html")
    page = (tmp_path / "s.html").read_text()
    cells = re.findall(r'<td class="(PASS|FAIL|INFO|MISSING)">', page)
    assert cells == [PASS, FAIL, INFO, MISSING]
    assert "1 PASS, 1 FAIL, 1 INFO, 1 MISSING of 4 thesis numbers" in page
    assert "1.05 ± 0.01 (n = 3)" in page
    assert page.count('<tr class="row-') == 4 and "<contradicts>" not in page  # escaped text


def test_command_writes_table_figure_and_provenance(tmp_path):
    from dem.commands import scorecard_report

    rows, _ = _four_rows()
    (tmp_path / "ref.yaml").write_text(json.dumps({"rows": rows}))  # JSON is YAML
    (tmp_path / "m.json").write_text(json.dumps({"a.pass": 1.05, "b.fail": 2.0}))
    p = argparse.ArgumentParser()
    scorecard_report.add_arguments(p)
    out = {k: tmp_path / f"{k}.{e}" for k, e in (("table", "html"), ("figure", "png"), ("prov", "html"))}
    argv = ["--reference", str(tmp_path / "ref.yaml"), "--out-html", str(out["table"]), "--out-png",
            str(out["figure"]), "--out-provenance", str(out["prov"]), str(tmp_path / "m.json")]
    with pytest.raises(ConfigError, match="--config-sha256 = 'abc'"):
        scorecard_report.main(p.parse_args(argv + ["--config-sha256", "abc"]))
    assert not any(f.exists() for f in out.values())
    digest = "0" * 63 + "f"
    assert scorecard_report.main(p.parse_args(argv + ["--config-sha256", digest])) == 0
    assert out["figure"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    prov = out["prov"].read_text()
    assert digest in prov and "git commit" in prov and "package numpy" in prov
    assert "1 PASS, 1 FAIL, 1 INFO, 1 MISSING" in prov and out["table"].is_file()


@pytest.mark.skipif(report_check.chromium() is None, reason="no Chromium on PATH (Debian: apt-get install chromium)")
def test_scorecard_page_renders_in_chromium(tmp_path):
    """The table as Chromium lays it out: one row per result, each status cell in its status's colour."""
    _, results = _four_rows()
    write_html(results, tmp_path / "s.html")
    probe = """<script>document.body.setAttribute("data-check", JSON.stringify(Array.from(
      document.querySelectorAll("#scorecard tbody td:nth-child(7)")).map(function (td) {
        return [td.className, getComputedStyle(td).backgroundColor, td.getBoundingClientRect().height > 0]; })));
    </script></body>"""
    page = tmp_path / "probe.html"
    page.write_text((tmp_path / "s.html").read_text().replace("</body>", probe))
    dom = subprocess.run([report_check.chromium(), "--headless", "--no-sandbox", "--disable-gpu",
                          f"--user-data-dir={tmp_path / 'profile'}", "--dump-dom", page.as_uri()],
                         capture_output=True, text=True, timeout=60).stdout
    seen = json.loads(re.search(r'data-check="([^"]*)"', dom).group(1).replace("&quot;", '"'))
    assert [s[0] for s in seen] == [PASS, FAIL, INFO, MISSING]
    assert len({s[1] for s in seen}) == 4 and all(s[2] for s in seen)  # four colours, every row laid out
    shutil.rmtree(tmp_path / "profile", ignore_errors=True)
