"""Shared drawing helpers (matplotlib, Agg): specimens with their broken contacts."""
from __future__ import annotations

import numpy as np


def draw_breaks(ax, x, y, r, break_x, break_y, break_mode, title=""):
    """Particles as grey disks and the broken bonds at their contact points, coloured by mode.

    x, y, r [m]: particles; break_x, break_y [m] and break_mode (1 tension, 2 shear) of each break.
    """
    from matplotlib.collections import EllipseCollection

    ax.add_collection(EllipseCollection(2 * r * 1e3, 2 * r * 1e3, np.zeros_like(r), units="xy",
                                        offsets=np.column_stack([x, y]) * 1e3, offset_transform=ax.transData,
                                        facecolors="0.85", edgecolors="0.6", linewidths=0.2))
    bm = np.asarray(break_mode)
    bx, by = np.asarray(break_x) * 1e3, np.asarray(break_y) * 1e3
    for mode, color, label in ((1, "C3", "tension"), (2, "C0", "shear")):
        sel = bm == mode
        ax.plot(bx[sel], by[sel], ".", ms=3, color=color, label=f"{label} ({int(sel.sum())})")
    ax.set_aspect("equal")
    ax.set_xlim((x - r).min() * 1e3, (x + r).max() * 1e3)
    ax.set_ylim((y - r).min() * 1e3, (y + r).max() * 1e3)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.legend(fontsize=7, loc="upper right", title="broken bonds", title_fontsize=7)
    if title:
        ax.set_title(title, fontsize=9)


def save_figure(fig, path, dpi=130):
    """Write ``fig`` as PNG to ``path`` atomically (temporary name, then rename) and close it."""
    import matplotlib.pyplot as plt

    from dem.io import atomic_path

    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png")
    plt.close(fig)


def finish_figure(fig, ax, path, xlabel, ylabel, title, fontsize=9):
    """Label, title and legend ``ax`` (legend font 7), lay ``fig`` out and write it (:func:`save_figure`)."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=fontsize)
    ax.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, path)
