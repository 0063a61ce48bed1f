"""The scorecard at one glance: every row's value over the thesis's number on a log axis (the report's figure).

Each row with a scale (:func:`dem.scorecard.report_scale`: the thesis's number, or for a claim in words the
tolerance's bound) is one line: a marker at ours / scale in its status's colour, the seed standard
deviation / |scale| as an error bar and the tolerance's PASS interval / scale as a band behind it. The line at
1 is the thesis (or the bound). Rows judged against a number come first, claims in words below them.
"""
from __future__ import annotations

import math

import numpy as np

from dem.scorecard import MISSING, STATUS_BACKGROUNDS, STATUS_COLOURS, STATUSES, scaled_point, summary_line

#: the widest axis drawn (ratios beyond it sit at its edge, marked by an arrow)
AXIS_LIMITS = (1e-3, 1e3)


def points(rows, results) -> list[dict]:
    """The figure's points in row order: rows against the thesis's number first, then claims against a bound."""
    pts = [p for p in (scaled_point(row, res) for row, res in zip(rows, results)) if p is not None]
    return [p for p in pts if p["scale"] == "thesis"] + [p for p in pts if p["scale"] == "bound"]


def axis_limits(pts) -> tuple[float, float]:
    """Log-axis limits that hold every positive ratio, its error bar and every finite band end, with a margin."""
    vals = []
    for p in pts:
        r, s = p["ratio"], p["ratio_std"] or 0.0
        if r is not None and math.isfinite(r) and r > 0:
            vals += [r + s] + ([r - s] if r - s > 0 else [r])
        vals += [v for v in (p["low"], p["high"]) if math.isfinite(v) and v > 0]
    lo, hi = (min(vals), max(vals)) if vals else (0.5, 2.0)
    lo, hi = min(lo, 1.0) / 1.5, max(hi, 1.0) * 1.5
    return max(lo, AXIS_LIMITS[0]), min(hi, AXIS_LIMITS[1])


def draw(rows, results, path, *, dpi=130):
    """Write the figure of :func:`points` as PNG to ``path`` (atomic, dem.plotting.save_figure)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    from dem.plotting import save_figure

    from matplotlib.ticker import FuncFormatter, LogLocator

    pts = points(rows, results)
    split = sum(p["scale"] == "thesis" for p in pts)
    gap = 1 if 0 < split < len(pts) else 0   # one empty line heads the claims in words
    ys = [i if i < split else i + gap for i in range(len(pts))]
    n = len(pts) + gap
    xmin, xmax = axis_limits(pts)
    fig, ax = plt.subplots(figsize=(9.5, 1.8 + 0.24 * max(n, 1)))
    ax.set_xscale("log")
    ax.set_xlim(xmin, xmax)
    ticks = FuncFormatter(lambda v, _: f"{v:g}")
    ax.xaxis.set_major_formatter(ticks)
    if xmax / xmin < 30:   # less than a decade and a half: label the minor ticks too
        ax.xaxis.set_minor_locator(LogLocator(subs=(2.0, 3.0, 5.0, 7.0)))
        ax.xaxis.set_minor_formatter(ticks)
    ax.tick_params(axis="x", which="both", labelsize=7)
    ax.axvline(1.0, color="k", lw=0.8)
    for y, p in zip(ys, pts):
        colour = STATUS_COLOURS[p["status"]]
        lo, hi = max(p["low"], xmin), min(p["high"], xmax)
        if hi >= lo and hi > xmin:   # the PASS interval (an exact value: a thin bar)
            w = hi - lo if hi > lo else lo * 0.01
            ax.barh(y, w, left=lo, height=0.7, color=STATUS_BACKGROUNDS[p["status"]], edgecolor=colour, lw=0.4)
        r = p["ratio"]
        if p["status"] == MISSING or r is None:
            ax.text(1.0, y, " MISSING" if p["status"] == MISSING else " no value", va="center", ha="left",
                    fontsize=7, color=colour)
        elif not math.isfinite(r) or r <= 0 or r < xmin or r > xmax:
            edge = xmax if (math.isfinite(r) and r > xmax) or r == math.inf else xmin
            ax.plot(edge, y, ">" if edge == xmax else "<", color=colour, ms=6, clip_on=False)
            ax.text(edge, y, f" {r:.3g} " if math.isfinite(r) else f" {r} ", va="center", fontsize=7,
                    ha="right" if edge == xmax else "left", color=colour)
        else:
            s = p["ratio_std"]
            err = None if not s else [[min(s, r - xmin)], [s]]
            ax.errorbar(r, y, xerr=err, fmt="o", color=colour, ms=5, capsize=2, lw=1)
    ax.set_yticks(ys)
    ax.set_yticklabels([p["id"] for p in pts], fontsize=7)
    ax.set_ylim(n - 0.5, -0.5)
    if gap:
        ax.axhline(split, color="0.4", lw=0.6, ls="--")
        ax.text(math.sqrt(xmin * xmax), split, "claims in words: ours / the tolerance's bound", ha="center",
                va="center", fontsize=7, color="0.3", bbox={"facecolor": "white", "edgecolor": "none"})
    ax.set_xlabel("ours / thesis (log scale); band: PASS interval of the tolerance; bar: seed std")
    ax.grid(True, axis="x", which="both", color="0.9", lw=0.5)
    ax.set_axisbelow(True)
    handles = [Line2D([], [], marker="o", ls="", color=STATUS_COLOURS[s], label=s) for s in STATUSES]
    handles.append(Patch(facecolor="0.9", edgecolor="0.5", label="tolerance"))
    ax.legend(handles=handles, fontsize=7, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=len(handles),
              frameon=False)
    ax.set_title(f"Reproduction scorecard: {summary_line(results)}", fontsize=9, pad=20)
    fig.tight_layout()
    save_figure(fig, path, dpi=dpi)
