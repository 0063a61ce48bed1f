"""The README's generated scorecard summary (dem.scorecard.readme_block, python -m dem scorecard-readme): counts
per chapter from a synthetic scorecard, only the marked block replaced, idempotent, clear errors."""
import pytest

from dem import cli
from dem.errors import ConfigError
from dem.scorecard import COLUMNS, readme_block, replace_block

ROWS = [("elastic.nu_kr3.5", "PASS", "n.a.", "3.4.4, eq 3.11"), ("crack.K_IC", "FAIL", "yes", "3.5.3.1"),
        ("wst_int.G_slope", "PASS", "no", "4.4.4.3, Table 4.3"), ("fatigue.N04_150_r2.9", "INFO", "n.a.", "5.7"),
        ("coupled.Fv0_Kt1.38", "MISSING", "n.a.", "5.8.4"), ("kim.K_IC", "PASS", "n.a.", "App. D")]


def write(path, rows=ROWS):
    import csv

    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, COLUMNS)
        w.writeheader()
        for rid, status, conv, section in rows:
            w.writerow({c: "" for c in COLUMNS} | {"id": rid, "status": status, "converged": conv, "section": section})


def test_block_counts_each_chapter_and_links_the_full_scorecard():
    results = [{"id": i, "status": s, "converged": c, "section": sec} for i, s, c, sec in ROWS]
    block = readme_block(results, full="results/scorecard.md")
    assert "**3 PASS, 1 FAIL, 1 INFO, 1 MISSING of 6 thesis numbers**" in block
    lines = {ln.split("|")[1].strip(): ln for ln in block.splitlines() if ln.startswith("| Chapter") or ln.startswith("| other")}
    assert [c.strip() for c in lines["Chapter 3: packings, elastic, brittle rupture"].split("|")[2:-1]] == ["2", "1", "1", "0", "0", "0"]
    assert [c.strip() for c in lines["Chapter 4: cohesive law, interface WST, DTT"].split("|")[2:-1]] == ["1", "1", "0", "0", "0", "1"]
    assert [c.strip() for c in lines["Chapter 5: fatigue, fiber glass grids"].split("|")[2:-1]] == ["2", "0", "0", "1", "1", "0"]
    assert [c.strip() for c in lines["other"].split("|")[2:-1]] == ["1", "1", "0", "0", "0", "0"]
    assert "`wst_int.G_slope`" in block and "(results/scorecard.md)" in block


def test_command_replaces_only_the_marked_block_and_is_idempotent(tmp_path):
    csv_path, readme = tmp_path / "scorecard.csv", tmp_path / "README.md"
    write(csv_path)
    readme.write_text("# title\n\nbefore\n<!-- scorecard-summary -->\nold text\n<!-- /scorecard-summary -->\nafter\n")
    args = ["scorecard-readme", "--csv", str(csv_path), "--readme", str(readme)]
    assert cli.main(args) == 0
    once = readme.read_text()
    assert once.startswith("# title\n\nbefore\n<!-- scorecard-summary -->\n**3 PASS") and once.endswith(
        "<!-- /scorecard-summary -->\nafter\n") and "old text" not in once
    assert cli.main(args) == 0 and readme.read_text() == once


def test_missing_markers_or_csv_are_errors_and_nothing_is_written(tmp_path):
    with pytest.raises(ConfigError, match="scorecard-summary"):
        replace_block("no markers here", "x")
    readme = tmp_path / "README.md"
    readme.write_text("<!-- scorecard-summary -->\n<!-- /scorecard-summary -->\n")
    assert cli.main(["scorecard-readme", "--csv", str(tmp_path / "none.csv"), "--readme", str(readme)]) == 2
    assert readme.read_text() == "<!-- scorecard-summary -->\n<!-- /scorecard-summary -->\n"
