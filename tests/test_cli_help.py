"""python -m dem --help: every command listed once per group it belongs to, each help naming where it comes
from and what it writes; the single runs' start and end lines."""
import re

from dem.cli import COMMANDS, GROUPS, RUNS, build_parser, command_table
from dem.cli import main as cli


def test_help_groups_every_command_by_campaign(capsys):
    assert not [n for names in GROUPS.values() for n in names if n not in COMMANDS]   # no stale name
    table = command_table()
    for name in COMMANDS:
        assert re.search(rf"^  {re.escape(name)} ", table, re.M), name
    try:
        build_parser().parse_args(["--help"])
    except SystemExit as e:
        assert e.code == 0
    out = capsys.readouterr().out
    assert out.index("Packings (3.3):") < out.index("Elastic calibration (3.4):") < out.index(
        "Fiber glass grids (5.8):")
    assert "  fiber-fatigue " in out.split("Fiber glass grids (5.8):")[1].split("\n\n")[0]


def test_every_help_names_its_source_and_its_outputs():
    for name, (_, help_, *_) in COMMANDS.items():
        assert re.search(r"\([^)]*(?:\d|README|docs/|config/|App\.)", help_), (name, help_)
        assert "->" in help_, (name, help_)


def test_a_run_writes_one_start_and_one_end_line(tmp_path, capsys):
    assert "ctt" in RUNS and "calibrate" not in RUNS
    rc = cli(["ctt", "--packing", str(tmp_path / "none.h5"), "--e-cmod", "1e10", "--k-ratio", "1",
              "--out", str(tmp_path / "r.nc")])
    err = capsys.readouterr().err.splitlines()
    assert rc == 2 and not (tmp_path / "r.nc").exists()
    assert err[0] == f"start: python -m dem ctt -> {tmp_path / 'r.nc'}"
    assert re.fullmatch(r"end: python -m dem ctt, exit 2, \d+\.\d s wall", err[-1])
    assert [line for line in err if line.startswith(("start:", "end:"))] == [err[0], err[-1]]
