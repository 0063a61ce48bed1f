"""Numba kernels of the packing generator (thesis Section 3.3): placement, overlaps, floater elimination.

Kernels trust their input; validation lives in :mod:`dem.packing`. Units: m. The box is
[0, width] x [0, height]; a particle overlaps a wall when its disk crosses the wall's line.
Overlap of a pair: ``r_i + r_j - |x_i - x_j|`` (> 0 is a contact, the opposite sign of ``delta_n`` in
:mod:`dem.laws`). Every routine here is sequential, so results do not depend on the thread count.
"""
import math

import numpy as np
from numba import njit


# ---------------------------------------------------------------------------------------------- placement
@njit(cache=True)
def place_sequential(r, width, height, u, v, start, used0, x, y, head, nxt, cell, ncx, ncy):
    """Random sequential placement without overlap of disks of radius ``r`` inside the box.

    Particle ``k`` (from ``start`` on) takes the next candidate (u[c], v[c]) in [0, 1)^2, mapped to
    x = r_k + u (width - 2 r_k), y = r_k + v (height - 2 r_k); it is accepted if it overlaps no placed
    disk, else the next candidate is tried. ``head``/``nxt`` hold a cell-grid linked list (cell >= 2 max r).
    Returns (first particle not placed, first candidate not used) so that the caller can draw more
    candidates and call again; the candidate stream, not the batch size, decides the result.
    """
    n = r.size
    c = used0
    k = start
    while k < n and c < u.size:
        xk = r[k] + u[c] * (width - 2.0 * r[k])
        yk = r[k] + v[c] * (height - 2.0 * r[k])
        c += 1
        cx = min(max(int(xk / cell), 0), ncx - 1)
        cy = min(max(int(yk / cell), 0), ncy - 1)
        ok = True
        for dy in range(-1, 2):
            yy = cy + dy
            if yy < 0 or yy >= ncy or not ok:
                continue
            for dx in range(-1, 2):
                xx = cx + dx
                if xx < 0 or xx >= ncx:
                    continue
                q = head[yy * ncx + xx]
                while q >= 0:
                    ddx = x[q] - xk
                    ddy = y[q] - yk
                    lim = r[q] + r[k]
                    if ddx * ddx + ddy * ddy < lim * lim:
                        ok = False
                        break
                    q = nxt[q]
                if not ok:
                    break
        if ok:
            x[k] = xk
            y[k] = yk
            cid = cy * ncx + cx
            nxt[k] = head[cid]
            head[cid] = k
            k += 1
    return k, c


# ---------------------------------------------------------------------------------------------- geometry
@njit(cache=True)
def pair_overlaps(x, y, r, ci, cj):
    """Overlap r_i + r_j - |x_i - x_j| [m] of each listed pair (> 0: in contact)."""
    out = np.empty(ci.size)
    for c in range(ci.size):
        i = ci[c]
        j = cj[c]
        dx = x[j] - x[i]
        dy = y[j] - y[i]
        out[c] = r[i] + r[j] - math.sqrt(dx * dx + dy * dy)
    return out


@njit(cache=True)
def wall_overlaps(x, y, r, width, height):
    """(n, 4) overlaps [m] with the left, right, bottom and top walls (> 0: in contact)."""
    n = x.size
    out = np.empty((n, 4))
    for p in range(n):
        out[p, 0] = r[p] - x[p]
        out[p, 1] = x[p] + r[p] - width
        out[p, 2] = r[p] - y[p]
        out[p, 3] = y[p] + r[p] - height
    return out


# ---------------------------------------------------------------------------------------------- floaters
@njit(cache=True)
def _floater_state(i, xi, yi, ri, x, y, r, nb, width, height, use_walls, kn_pp, kn_w, thresh):
    """Force (fx, fy) on a lone particle at (xi, yi) with radius ri from its frozen neighbours ``nb``
    and the walls, its number of contacts with overlap > thresh (walls counted if use_walls), their
    summed overlap, and the summed stiffness of the touching contacts."""
    fx = 0.0
    fy = 0.0
    count = 0
    s_ovl = 0.0
    ksum = 0.0
    for a in range(nb.size):
        q = nb[a]
        dx = xi - x[q]
        dy = yi - y[q]
        d = math.sqrt(dx * dx + dy * dy)
        ov = ri + r[q] - d
        if ov > 0.0 and d > 0.0:
            k = kn_pp * 2.0 * min(ri, r[q]) / (ri + r[q])  # eq 3.5 (t folded into kn_pp)
            fx += k * ov * dx / d
            fy += k * ov * dy / d
            ksum += k
            if ov > thresh:
                count += 1
                s_ovl += ov
    # walls: left, right, bottom, top
    for w in range(4):
        if w == 0:
            ov = ri - xi
        elif w == 1:
            ov = xi + ri - width
        elif w == 2:
            ov = ri - yi
        else:
            ov = yi + ri - height
        if ov > 0.0:
            if w == 0:
                fx += kn_w * ov
            elif w == 1:
                fx -= kn_w * ov
            elif w == 2:
                fy += kn_w * ov
            else:
                fy -= kn_w * ov
            ksum += kn_w
            if use_walls and ov > thresh:
                count += 1
                s_ovl += ov
    return fx, fy, count, s_ovl, ksum


@njit(cache=True)
def _relax_one(i, xi, yi, ri, x, y, r, nb, width, height, use_walls, kn_pp, kn_w, mass, alpha,
               f_tol, max_steps):
    """Damped explicit motion (local damping alpha, thesis A.2) of one particle among frozen ones until
    the resultant force falls below f_tol [N] or max_steps pass. Returns the new position and steps."""
    kmax = 8.0 * max(kn_pp, kn_w) + 1e-300  # at most ~6 touching neighbours and 2 walls
    dt = 0.5 * math.sqrt(mass / kmax)
    vx = 0.0
    vy = 0.0
    for s in range(max_steps):
        fx, fy, count, s_ovl, ksum = _floater_state(i, xi, yi, ri, x, y, r, nb, width, height, use_walls,
                                                    kn_pp, kn_w, 0.0)
        if math.sqrt(fx * fx + fy * fy) <= f_tol:
            return xi, yi, s
        if vx != 0.0:
            fx -= alpha * abs(fx) * (1.0 if vx > 0.0 else -1.0)
        if vy != 0.0:
            fy -= alpha * abs(fy) * (1.0 if vy > 0.0 else -1.0)
        vx += fx / mass * dt
        vy += fy / mass * dt
        xi += vx * dt
        yi += vy * dt
    return xi, yi, max_steps


@njit(cache=True)
def eliminate_floater(i, x, y, r, nb, width, height, use_walls, kn_pp, kn_w, mass, alpha,
                      delta_target, growth, r_cap, min_contacts, max_steps, max_move):
    """Grow floater ``i`` until it touches at least ``min_contacts`` neighbours (walls count if
    use_walls), then shrink it until its mean overlap equals ``delta_target`` [m]; the particle moves
    (frozen neighbours ``nb``), every other particle stays (thesis Section 3.3.2).

    Growth: radius steps of ``growth`` * r_i, each followed by relaxation; a contact counts during growth
    when its overlap exceeds 1 % of the step. Shrinking: bisection on the radius between the last radius
    with too few contacts and the first with enough, each trial relaxed from the enough-contact position,
    until the mean overlap is within 1 % of delta_target. Writes x[i], y[i], r[i] on success.
    Returns 0 on success, 1 if the radius would exceed r_cap, 2 if the particle moved more than
    max_move (the neighbour list would be stale), 3 if relaxation did not converge, 4 if shrinking lost
    contacts before the mean overlap came down to 10 delta_target (a floater wedged between two nearly
    opposite neighbours; the caller retries with a finer growth step).
    """
    x0 = x[i]
    y0 = y[i]
    r0 = r[i]
    xi = x0
    yi = y0
    ri = r0
    dr = growth * r0
    r_lo = r0
    # ---- grow
    while True:
        ri_new = ri + dr
        if ri_new > r_cap:
            return 1
        ri = ri_new
        f_tol = 1e-6 * kn_pp * dr
        xi, yi, steps = _relax_one(i, xi, yi, ri, x, y, r, nb, width, height, use_walls, kn_pp, kn_w,
                                   mass, alpha, f_tol, max_steps)
        if (xi - x0) ** 2 + (yi - y0) ** 2 > max_move * max_move:
            return 2
        fx, fy, count, s_ovl, ksum = _floater_state(i, xi, yi, ri, x, y, r, nb, width, height, use_walls,
                                                    kn_pp, kn_w, 0.01 * dr)
        if count >= min_contacts:
            break
        r_lo = ri
    r_hi = ri
    x_hi = xi
    y_hi = yi
    # ---- shrink (bisection on the radius)
    for it in range(200):
        if r_hi - r_lo <= 1e-4 * delta_target:
            break
        rm = 0.5 * (r_lo + r_hi)
        f_tol = 1e-3 * kn_pp * delta_target
        xm, ym, steps = _relax_one(i, x_hi, y_hi, rm, x, y, r, nb, width, height, use_walls, kn_pp, kn_w,
                                   mass, alpha, f_tol, max_steps)
        fx, fy, count, s_ovl, ksum = _floater_state(i, xm, ym, rm, x, y, r, nb, width, height, use_walls,
                                                    kn_pp, kn_w, 0.0)
        if count >= min_contacts and s_ovl / count >= delta_target:
            r_hi = rm
            x_hi = xm
            y_hi = ym
            if s_ovl / count <= (1.0 + 1e-2) * delta_target:
                break
        else:
            r_lo = rm
    fx, fy, count, s_ovl, ksum = _floater_state(i, x_hi, y_hi, r_hi, x, y, r, nb, width, height, use_walls,
                                                kn_pp, kn_w, 0.0)
    if count < min_contacts:
        return 3
    if s_ovl / count > 10.0 * delta_target:
        return 4
    x[i] = x_hi
    y[i] = y_hi
    r[i] = r_hi
    return 0


# ---------------------------------------------------------------------------------------------- relaxation
@njit(cache=True)
def pair_stiffness(r, ci, cj, kn_pp):
    """kn of each listed pair [N/m]: eq 3.5, kn_pp * 2 min(r_i, r_j) / (r_i + r_j) with kn_pp = E_cmod t.
    Unchanged when all radii are scaled by the same factor."""
    out = np.empty(ci.size)
    for c in range(ci.size):
        ri = r[ci[c]]
        rj = r[cj[c]]
        out[c] = kn_pp * 2.0 * min(ri, rj) / (ri + rj)
    return out


@njit(cache=True)
def time_step(mass, ci, cj, kpair, kn_w, safety):
    """safety * min over particles of sqrt(m / (sum of kn over its Verlet candidates + 2 kn_wall)) [s].

    Only normal springs act during generation (mu = 0: no shear force, no moment), so rotation is not
    integrated and the translational bound is the only one (thesis A.3)."""
    n = mass.size
    ksum = np.zeros(n)
    for c in range(ci.size):
        ksum[ci[c]] += kpair[c]
        ksum[cj[c]] += kpair[c]
    dt = np.inf
    for p in range(n):
        kk = ksum[p] + 2.0 * kn_w  # at most two walls at a corner
        t = math.sqrt(mass[p] / kk)
        if t < dt:
            dt = t
    return safety * dt


@njit(cache=True)
def relax_chunk(n_steps, dt, alpha, x, y, vx, vy, r, mass, ci, cj, kpair, kn_w, width, height,
                x_ref, y_ref, half_skin2, force):
    """Frictionless relaxation (thesis 3.3: f_s = 0) of disks among fixed walls, explicit central
    differences with Cundall local damping F_d = -alpha |F| sign(v) per component (eq A.1).

    Normal springs only: f = kpair * overlap (kpair from eq 3.5), walls kn_w * overlap.
    Runs up to n_steps; stops early (after the step) when a particle has moved more than skin / 2 since
    the Verlet list (ci, cj) was built. Returns (steps done, rebuild needed, sum |F| over particles,
    sum of contact forces, number of loaded contacts), the sums from the last step's forces.
    """
    n = x.size
    sum_unb = 0.0
    sum_fc = 0.0
    n_act = 0
    for s in range(n_steps):
        last = s == n_steps - 1
        for p in range(n):
            force[p, 0] = 0.0
            force[p, 1] = 0.0
        sum_fc = 0.0
        n_act = 0
        # the list is sorted by i: particle i's force is summed in registers over its run of contacts
        # (the additions keep their order, so the result is the same as contact by contact); unsigned
        # indices spare Numba's negative-index wraparound on every access
        ciu = ci.view(np.uint64)
        cju = cj.view(np.uint64)
        m = np.uint64(ci.size)
        one = np.uint64(1)
        c = np.uint64(0)
        while c < m:
            i = ciu[c]
            xi = x[i]
            yi = y[i]
            ri = r[i]
            fxi = force[i, 0]
            fyi = force[i, 1]
            while True:
                j = cju[c]
                dx = x[j] - xi
                dy = y[j] - yi
                d2 = dx * dx + dy * dy
                rs = ri + r[j]
                if d2 < rs * rs:
                    d = math.sqrt(d2)
                    if d > 0.0:
                        f = kpair[c] * (rs - d)
                        g = f / d
                        fx = g * dx
                        fy = g * dy
                        fxi -= fx
                        fyi -= fy
                        force[j, 0] += fx
                        force[j, 1] += fy
                        sum_fc += f
                        n_act += 1
                c += one
                if c == m or ciu[c] != i:
                    break
            force[i, 0] = fxi
            force[i, 1] = fyi
        moved = False
        sum_unb = 0.0
        for p in range(n):
            fx = force[p, 0]
            fy = force[p, 1]
            ov = r[p] - x[p]
            if ov > 0.0:
                fx += kn_w * ov
            ov = x[p] + r[p] - width
            if ov > 0.0:
                fx -= kn_w * ov
            ov = r[p] - y[p]
            if ov > 0.0:
                fy += kn_w * ov
            ov = y[p] + r[p] - height
            if ov > 0.0:
                fy -= kn_w * ov
            if last:
                sum_unb += math.sqrt(fx * fx + fy * fy)
            v = vx[p]
            # local damping without a branch on the sign of v (it mispredicts in motion); same values
            fx -= alpha * abs(fx) * np.sign(v)
            v += fx / mass[p] * dt
            vx[p] = v
            x[p] += v * dt
            v = vy[p]
            fy -= alpha * abs(fy) * np.sign(v)
            v += fy / mass[p] * dt
            vy[p] = v
            y[p] += v * dt
            ddx = x[p] - x_ref[p]
            ddy = y[p] - y_ref[p]
            if ddx * ddx + ddy * ddy > half_skin2:
                moved = True
        if moved:
            return s + 1, True, sum_unb, sum_fc, n_act
    return n_steps, False, sum_unb, sum_fc, n_act
