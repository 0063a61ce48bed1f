"""A rupture run's code version leaves out the solver it does not use (dem.campaigns.run_code_version): an
explicit run from rest hashes no module of the quasi-static path, and it indeed never imports one; an
explicit run started from the static state (dem.solver.static_start) uses that path and hashes it."""
import subprocess
import sys
import textwrap

import pytest

from dem.campaigns import QUASI_STATIC_MODULES, run_code_version
from dem.code_version import cli_commands, import_closure, package_root

SCRIPT = textwrap.dedent('''
    import sys
    from dem.campaigns import QUASI_STATIC_MODULES
    for mods in QUASI_STATIC_MODULES.values():
        for m in mods:
            sys.modules[m] = None                   # importing one now raises ImportError
    from dem import cli
    from dem.packing import generate_packing, save_packing
    save_packing(generate_packing(0.008, 0.024, 0.0008, seed=1, progress=False), "plate.h5")
    save_packing(generate_packing(0.04, 0.04, 0.002, 3, progress=False), "wst.h5")
    groove = ["--groove-width", "0.008", "--groove-depth", "0.008", "--support-width", "0.006"]
    runs = {
        "cracked-plate": ["--packing", "plate.h5", "--half-crack", "0.001", "--e-cmod", "2e10", "--k-ratio", "3.5",
                          "--fn-max", "7.2e3", "--fs-max", "7.2e3", "--velocity", "0.2"],
        "wst-brittle": ["--packing", "wst.h5", "--a-over-b", "0.4", "--e-cmod", "2e10", "--k-ratio", "3.5",
                        "--fn-max", "6e3", "--fs-max", "6e3", *groove, "--load-line-depth", "0.004",
                        "--plate-height", "0.004", "--v-h", "0.05"],
        "wst-cohesive": ["--packing", "wst.h5", "--ac-e-cmod", "2e10", "--ac-k-ratio", "4.3", "--ac-sigma", "4e6",
                         "--ac-g-c", "100", "--w-i", "0", "--crack-length", "0.012", *groove, "--delta-max", "5e-6",
                         "--v-h", "0.05"],
    }
    for command, args in runs.items():
        assert cli.main([command, *args, "--solver", "explicit", "--quiet", "--out", command + ".nc"]) == 0, command
    print("ok", sorted(runs))
''')


def test_explicit_rupture_runs_never_import_the_quasi_static_path(tmp_path):
    p = subprocess.run([sys.executable, "-c", SCRIPT], cwd=tmp_path, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr[-3000:]
    assert "ok ['cracked-plate', 'wst-brittle', 'wst-cohesive']" in p.stdout


@pytest.mark.parametrize("command", sorted(QUASI_STATIC_MODULES))
def test_an_explicit_run_hashes_the_command_without_its_quasi_static_path(command):
    root = package_root()
    module = cli_commands(root)[command][0]
    full = import_closure(root, {module})
    explicit = import_closure(root, {module}, frozenset(QUASI_STATIC_MODULES[command]))
    # the command can run the quasi-static solver, the explicit path cannot reach it
    assert set(QUASI_STATIC_MODULES[command]) <= full and "dem.solver.sequentially_linear" in full
    assert not explicit & set(QUASI_STATIC_MODULES[command]) and "dem.solver.sequentially_linear" not in explicit
    assert explicit < full
    assert run_code_version(command, "explicit") != run_code_version(command, "quasi_static")
    assert run_code_version(command, "quasi_static").startswith(f"{command}:")
    # a static start solves the specimen by the quasi-static path: its run hashes every module it may import
    assert run_code_version(command, "explicit", static_start=True) == run_code_version(command, "quasi_static")


def test_an_unknown_solver_is_refused():
    with pytest.raises(ValueError, match="'implicit'.*quasi_static, explicit"):
        run_code_version("cracked-plate", "implicit")
