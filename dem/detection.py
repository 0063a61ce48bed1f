"""Neighbour detection with a uniform cell grid (cost linear in the number of particles).

``candidate_pairs`` returns every pair (i < j) whose surface gap is at most ``skin``:
``|x_i - x_j| - (r_i + r_j) <= skin``, sorted by (i, j). The explicit solver keeps this list as its
contact list (a Verlet list) and rebuilds it when a particle has moved more than skin / 2.
``brute_force_pairs`` is the O(n^2) reference used by the tests.
"""
import math

import numpy as np
from numba import njit


@njit(cache=True)
def _grid(x, y, cell, xmin, ymin, nxc, nyc):
    n = x.size
    cid = np.empty(n, np.int64)
    for p in range(n):
        cx = int((x[p] - xmin) / cell)
        cy = int((y[p] - ymin) / cell)
        cx = min(max(cx, 0), nxc - 1)
        cy = min(max(cy, 0), nyc - 1)
        cid[p] = cy * nxc + cx
    start = np.zeros(nxc * nyc + 1, np.int64)
    for p in range(n):
        start[cid[p] + 1] += 1
    for c in range(nxc * nyc):
        start[c + 1] += start[c]
    fill = start[:-1].copy()
    order = np.empty(n, np.int64)
    for p in range(n):
        order[fill[cid[p]]] = p
        fill[cid[p]] += 1
    return cid, start, order


@njit(cache=True)
def _pairs(x, y, r, skin, cell, xmin, ymin, nxc, nyc, count_only, out_i, out_j):
    cid, start, order = _grid(x, y, cell, xmin, ymin, nxc, nyc)
    n = x.size
    k = 0
    for p in range(n):
        c = cid[p]
        cx = c % nxc
        cy = c // nxc
        for dy in range(-1, 2):
            yy = cy + dy
            if yy < 0 or yy >= nyc:
                continue
            for dx in range(-1, 2):
                xx = cx + dx
                if xx < 0 or xx >= nxc:
                    continue
                cc = yy * nxc + xx
                for s in range(start[cc], start[cc + 1]):
                    q = order[s]
                    if q <= p:
                        continue
                    ddx = x[q] - x[p]
                    ddy = y[q] - y[p]
                    lim = r[p] + r[q] + skin
                    if ddx * ddx + ddy * ddy <= lim * lim:
                        if not count_only:
                            out_i[k] = p
                            out_j[k] = q
                        k += 1
    return k


def candidate_pairs(x, y, r, skin):
    """Pairs (i, j), i < j, with gap <= skin [m], as two int64 arrays sorted by i then j."""
    x = np.ascontiguousarray(x, np.float64)
    y = np.ascontiguousarray(y, np.float64)
    r = np.ascontiguousarray(r, np.float64)
    if x.size < 2:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    if not np.all(np.isfinite(x)) or not np.all(np.isfinite(y)):
        raise FloatingPointError("contact detection got non-finite particle positions (NaN or inf)")
    cell = 2.0 * float(r.max()) + float(skin)
    xmin, ymin = float(x.min()), float(y.min())
    nxc = max(1, int(math.floor((x.max() - xmin) / cell)) + 1)
    nyc = max(1, int(math.floor((y.max() - ymin) / cell)) + 1)
    if nxc * nyc > 16 * x.size + 64:  # sparse cloud: coarsen the grid so memory stays linear in n
        f = math.sqrt(nxc * nyc / (16.0 * x.size + 64))
        cell *= f
        nxc = max(1, int(math.floor((x.max() - xmin) / cell)) + 1)
        nyc = max(1, int(math.floor((y.max() - ymin) / cell)) + 1)
    dummy = np.zeros(0, np.int64)
    m = _pairs(x, y, r, skin, cell, xmin, ymin, nxc, nyc, True, dummy, dummy)
    ci = np.empty(m, np.int64)
    cj = np.empty(m, np.int64)
    _pairs(x, y, r, skin, cell, xmin, ymin, nxc, nyc, False, ci, cj)
    order = np.lexsort((cj, ci))
    return ci[order], cj[order]


def brute_force_pairs(x, y, r, skin):
    """O(n^2) reference of :func:`candidate_pairs`."""
    x, y, r = (np.asarray(a, np.float64) for a in (x, y, r))
    d = np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :])
    ok = d <= r[:, None] + r[None, :] + skin
    ii, jj = np.nonzero(np.triu(ok, 1))
    return ii.astype(np.int64), jj.astype(np.int64)
