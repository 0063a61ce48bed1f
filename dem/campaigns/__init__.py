"""Run matrices: pure functions that turn a validated config section into the runs a campaign needs."""
from __future__ import annotations

from dem.analysis.cracked_plate import SOLVERS
from dem.code_version import code_version

#: per rupture command, the modules of its quasi-static path, which an explicit run from rest never imports
QUASI_STATIC_MODULES = {
    "cracked-plate": ("dem.experiments.tension_quasi_static", "dem.solver.static_start"),
    "wst-brittle": ("dem.experiments.wst_quasi_static", "dem.experiments.tension_quasi_static",
                    "dem.solver.static_start"),
    "wst-cohesive": ("dem.experiments.wst_cohesive_quasi_static", "dem.analysis.wst_cohesive_run_quasi_static"),
}


def run_code_version(command: str, solver: str, static_start: bool = False) -> str:
    """The code version (``dem.code_version.code_version``) of a run of a rupture command by ``solver``: an
    explicit run from rest does not hash the quasi-static path's modules, so editing that solver reruns only
    its runs; an explicit run that starts from the static state (``static_start``: start_fraction > 0,
    :mod:`dem.solver.static_start`) uses that solver and hashes it."""
    if solver not in SOLVERS:
        raise ValueError(f"solver {solver!r}: allowed {', '.join(SOLVERS)}")
    rest = solver == "explicit" and not static_start
    return code_version(command, without=QUASI_STATIC_MODULES[command] if rest else ())
