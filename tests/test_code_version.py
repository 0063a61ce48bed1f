"""dem.code_version on a small synthetic package: what a command's hash covers and what it does not."""
from pathlib import Path

from dem.code_version import code_version, import_closure, package_root

CLI = '''COMMANDS = {
    "run": ("dem.commands.run", "one run", "run"),
    "other": ("dem.commands.other", "something else", "other"),
}
'''


def make_package(root: Path) -> Path:
    pkg = root / "dem"
    for sub in ("commands", "laws"):
        (pkg / sub).mkdir(parents=True)
        (pkg / sub / "__init__.py").write_text("")
    (pkg / "__init__.py").write_text('__version__ = "0"\n')
    (pkg / "__main__.py").write_text("from dem.cli import main\n")
    (pkg / "cli.py").write_text(CLI)
    (pkg / "commands" / "run.py").write_text("from ..laws import bond\nimport importlib\n"
                                             "M = importlib.import_module('dem.laws.dynamic')\n")
    (pkg / "commands" / "other.py").write_text("from dem.laws.linear import force\n")
    (pkg / "laws" / "bond.py").write_text("from .geometry import gap\nFN_MAX = 1.0\n")
    (pkg / "laws" / "geometry.py").write_text("def gap(): return 0.0\n")
    (pkg / "laws" / "dynamic.py").write_text("X = 1\n")
    (pkg / "laws" / "linear.py").write_text("def force(k, d): return k * d\n")
    return pkg


def versions(pkg):
    code_version.cache_clear()
    return {c: code_version(c, pkg) for c in ("run", "other", "unknown")}


def test_closure_follows_relative_absolute_and_literal_imports(tmp_path):
    pkg = make_package(tmp_path)
    mods = import_closure(pkg, {"dem.commands.run"})
    assert mods == {"dem", "dem.commands", "dem.commands.run", "dem.laws", "dem.laws.bond", "dem.laws.geometry",
                    "dem.laws.dynamic"}


def test_a_command_reruns_on_its_own_code_only(tmp_path):
    pkg = make_package(tmp_path)
    before = versions(pkg)
    assert before == versions(pkg)                          # deterministic
    assert before["run"].startswith("run:") and before["unknown"].startswith("package:")
    (pkg / "laws" / "geometry.py").write_text("def gap(): return 1e-6\n")   # two imports away from `run`
    after = versions(pkg)
    assert after["run"] != before["run"] and after["other"] == before["other"]
    assert after["unknown"] != before["unknown"]            # an unregistered command hashes everything
    (pkg / "laws" / "linear.py").write_text("def force(k, d): return -k * d\n")
    again = versions(pkg)
    assert again["run"] == after["run"] and again["other"] != after["other"]


def test_registering_a_command_or_editing_help_reruns_nothing(tmp_path):
    pkg = make_package(tmp_path)
    before = versions(pkg)
    (pkg / "cli.py").write_text(CLI.replace("one run", "one run, better said").replace(
        "}\n", '    "new": ("dem.laws.linear", "a new command", "x"),\n}\n'))
    after = versions(pkg)
    assert after["run"] == before["run"] and after["other"] == before["other"]
    (pkg / "cli.py").write_text(CLI.replace('"one run", "run"', '"one run", "run_v2"'))   # its dispatch changed
    assert versions(pkg)["run"] != before["run"]


def test_docstrings_comments_and_layout_rerun_nothing_code_and_strings_in_use_do(tmp_path):
    """A source counts by what it does: its syntax tree without docstrings."""
    pkg = make_package(tmp_path)
    geometry = pkg / "laws" / "geometry.py"
    geometry.write_text('"""Geometry."""\ndef gap():\n    """The gap [m]."""\n    return 0.0\n')
    before = versions(pkg)
    geometry.write_text('"""Geometry of two disks,\nsaid better."""\n# a comment\n\n\ndef gap():  # why\n'
                        '    """The gap between two disks [m]."""\n    "a bare string does nothing"\n'
                        '    return (0.0)\n')
    assert versions(pkg) == before
    geometry.write_text('"""Geometry."""\ndef gap():\n    """The gap [m]."""\n    return 0.0 + 0.0\n')
    assert versions(pkg)["run"] != before["run"]
    geometry.write_text('"""Geometry."""\ndef gap():\n    """The gap [m]."""\n    return "0.0"\n')
    changed = versions(pkg)
    assert changed["run"] != before["run"] and changed["other"] == before["other"]
    # a function left empty by its docstring keeps a body (pass) and still hashes apart from another
    geometry.write_text('def gap():\n    """Nothing."""\n')
    empty = versions(pkg)["run"]
    geometry.write_text("def gap():\n    pass\n")
    assert versions(pkg)["run"] == empty
    geometry.write_text("def gap2():\n    pass\n")
    assert versions(pkg)["run"] != empty


def test_the_installed_package_is_found_without_importing_it():
    assert (package_root() / "cli.py").is_file()
    code_version.cache_clear()
    assert code_version("pack").startswith("pack:")


def test_without_drops_a_module_and_what_only_it_imports(tmp_path):
    pkg = make_package(tmp_path)
    (pkg / "laws" / "slow.py").write_text("from dem.laws import geometry, dynamic\n")  # only run.py reaches it
    (pkg / "commands" / "run.py").write_text("from ..laws import bond\nfrom dem.laws import slow\n")
    code_version.cache_clear()
    full = import_closure(pkg, {"dem.commands.run"})
    cut = import_closure(pkg, {"dem.commands.run"}, frozenset({"dem.laws.slow"}))
    assert full - cut == {"dem.laws.slow", "dem.laws.dynamic"}    # geometry stays: bond imports it too
    before = code_version("run", pkg, ("dem.laws.slow",))
    (pkg / "laws" / "dynamic.py").write_text("X = 2\n")
    code_version.cache_clear()
    assert code_version("run", pkg, ("dem.laws.slow",)) == before and code_version("run", pkg) != before
    (pkg / "laws" / "geometry.py").write_text("def gap(): return 1e-6\n")
    code_version.cache_clear()
    assert code_version("run", pkg, ("dem.laws.slow",)) != before
