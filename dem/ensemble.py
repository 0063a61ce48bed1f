"""Seed ensembles of the campaigns' scorecard metrics (read by :mod:`dem.scorecard`).

A metrics file maps a scorecard row id to a number, to null (not computed) or to an ensemble over the
campaign's seeds::

    {"fatigue.N04_150": {"mean": 331255.0, "std": 21788.0, "n": 4, "seeds": [2, 3, 4, 5],
                         "note": "one beam per packing seed"}}

``mean`` is the row's value (what its tolerance is applied to: the seed mean, or a fit to every seed's data
where the note says so), ``std`` the sample standard deviation of
the per-seed values (ddof = 1; null for n = 1), ``n`` the number of seeds that gave a value; ``seeds`` (those
seeds, in the order of the values) and ``note`` (how the per-seed values were made, e.g. "per-seed fits")
are optional. Units are the row's.
"""
from __future__ import annotations

import math

import numpy as np

ENSEMBLE_KEYS = ("mean", "std", "n", "seeds", "note")
REQUIRED_KEYS = ("mean", "std", "n")


def ensemble(values, seeds=None, note=None, value=None) -> dict:
    """The ensemble of per-seed values: mean, std (ddof = 1, None for one value), n.

    Non-finite values (a seed whose fit or run gave no number) are left out of mean, std and n and named in
    the note; if no value is finite the mean is nan (the scorecard shows a FAIL, not a MISSING). ``value``
    replaces the mean where the row's number is not the mean of the per-seed values (a fit to every seed's
    data at once, as the thesis fits its mean points): std and n stay those of the per-seed values, and the
    note should say so.
    """
    v = np.asarray(list(values), dtype=float).ravel()
    if seeds is not None:
        seeds = [int(s) for s in seeds]
        if len(seeds) != v.size:
            raise ValueError(f"ensemble: {len(seeds)} seeds for {v.size} values")
    ok = np.isfinite(v)
    notes = [note] if note else []
    if not ok.all():
        bad = [seeds[k] for k in np.nonzero(~ok)[0]] if seeds is not None else int((~ok).sum())
        notes.append(f"no value from seed(s) {bad}" if seeds is not None else f"{bad} value(s) not finite")
    mean = float(v[ok].mean()) if ok.any() else math.nan
    out = {"mean": mean if value is None else float(value),
           "std": float(v[ok].std(ddof=1)) if ok.sum() > 1 else None,
           "n": int(ok.sum())}
    if seeds is not None:
        out["seeds"] = [s for s, good in zip(seeds, ok) if good]
    if notes:
        out["note"] = "; ".join(notes)
    return out
