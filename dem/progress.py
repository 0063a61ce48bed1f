"""Progress bars on a terminal: a long single run shows one (tqdm, on stderr); in the workflow's logs,
which are files, it stays silent (:mod:`dem.cli` writes one start and one end line there)."""
from __future__ import annotations

import sys


def terminal_bar(total, desc, unit="it", enabled=None):
    """A tqdm bar on stderr, or None. enabled: None shows it only when stderr is a terminal."""
    if enabled is None:
        enabled = sys.stderr.isatty()
    if not enabled:
        return None
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a declared dependency
        return None
    return tqdm(total=total, desc=desc, file=sys.stderr, leave=False, unit=unit)


class FatigueBar:
    """The progress of a fatigue run (:func:`dem.solver.fatigue_cycles.run_fatigue`'s ``progress``
    callable): the way from F/F0 = 1 down to ``stop_ratio``, in per cent, with N and F/F0."""

    def __init__(self, stop_ratio, enabled=None):
        self.stop_ratio = float(stop_ratio)
        self.bar = terminal_bar(100, "fatigue", unit="%", enabled=enabled)

    def __call__(self, step, n_cycles, ratio):
        if self.bar is None:
            return
        done = (1.0 - ratio) / (1.0 - self.stop_ratio) if self.stop_ratio < 1.0 else 1.0
        self.bar.n = int(min(max(done, 0.0), 1.0) * 100)
        self.bar.set_postfix_str(f"step {step}, N = {n_cycles:.4g}, F/F0 = {ratio:.4f}", refresh=False)
        self.bar.refresh()

    def close(self):
        if self.bar is not None:
            self.bar.close()
