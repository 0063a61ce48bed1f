"""Numba kernels of the explicit solver: one force loop over contacts, one integration loop over particles.

Central differences as in PFC (thesis Appendix A): forces at positions x(t) and half-step velocities
v(t - dt/2); Cundall's local damping per degree of freedom, F_d = -alpha |F| sign(v) (eq A.1); optional
viscous contact dashpots c = 2 beta sqrt(m_eff k) (eq A.4). Kernels trust their input; validation lives
in :mod:`dem.solver.explicit`. Units: SI.
"""
import math

import numpy as np
from numba import njit

from dem.laws import BAR, BOND, LINEAR
from dem.laws import bar as bar_law
from dem.laws import bond as bond_law
from dem.laws import linear as linear_law
from dem.laws.geometry import kinematics, relative_velocity

FREE = 0  #: degree of freedom integrated from its forces
VELOCITY = 1  #: degree of freedom driven at a prescribed velocity (0 = fixed)


@njit(cache=True)
def contact_forces(step, dt, beta_visc, x, y, vx, vy, w, r, mass,
                   ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, param,
                   force, brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count):
    """Update every contact's forces for one step and add them to ``force`` (n, 3): fx, fy, moment.

    Broken bonds are switched to the linear law and recorded in the break buffers.
    """
    m = ci.size
    for c in range(m):
        i = ci[c]
        j = cj[c]
        nx, ny, d, delta_n, a_i, a_j = kinematics(x[i], y[i], x[j], y[j], r[i], r[j])
        lw = law[c]
        vn, vt = relative_velocity(nx, ny, vx[i], vy[i], w[i], vx[j], vy[j], w[j], a_i, a_j)
        active = True
        if lw == BOND:
            f_n, f_s = bond_law.forces(kn[c], ks[c], fs[c], delta_n, vt * dt)
            mode = bond_law.break_mode(f_n, f_s, fn_max[c], fs_max[c])
            if mode != 0:
                k = brk_count[0]
                if k < brk_idx.size:
                    brk_idx[k] = c
                    brk_step[k] = step
                    brk_mode[k] = mode
                    brk_x[k] = x[i] + a_i * nx
                    brk_y[k] = y[i] + a_i * ny
                    brk_count[0] = k + 1
                law[c] = LINEAR
                f_n = linear_law.normal_force(kn[c], delta_n)
                f_s = 0.0
                active = delta_n < 0.0
        elif lw == LINEAR:
            if delta_n < 0.0:
                f_n = linear_law.normal_force(kn[c], delta_n)
                f_s = linear_law.shear_force(ks[c], mu[c], fs[c], vt * dt, f_n)
            else:
                f_n = 0.0
                f_s = 0.0
                active = False
        elif lw == BAR:
            f_n = bar_law.normal_force(kn[c], d, param[c, 0])
            f_s = 0.0
        else:
            f_n = 0.0
            f_s = 0.0
            active = False
        fn[c] = f_n
        fs[c] = f_s
        if beta_visc > 0.0 and active:
            m_eff = mass[i] * mass[j] / (mass[i] + mass[j])
            f_n += 2.0 * beta_visc * math.sqrt(m_eff * kn[c]) * vn
            if lw != BAR:
                f_s += 2.0 * beta_visc * math.sqrt(m_eff * ks[c]) * vt
        fx = f_n * nx - f_s * ny
        fy = f_n * ny + f_s * nx
        force[i, 0] += fx
        force[i, 1] += fy
        force[i, 2] += a_i * f_s
        force[j, 0] -= fx
        force[j, 1] -= fy
        force[j, 2] += a_j * f_s


@njit(cache=True)
def wall_forces(x, y, r, wnx, wny, woff, wkn, force, wall_force):
    """Frictionless walls: add kn * overlap along the inward normal; wall_force (nw, 2) gets the reaction."""
    nw = wnx.size
    if nw == 0:
        return
    for k in range(nw):
        wall_force[k, 0] = 0.0
        wall_force[k, 1] = 0.0
    for p in range(x.size):
        for k in range(nw):
            gap = wnx[k] * x[p] + wny[k] * y[p] - woff[k] - r[p]
            if gap < 0.0:
                f = -wkn[k] * gap
                force[p, 0] += f * wnx[k]
                force[p, 1] += f * wny[k]
                wall_force[k, 0] -= f * wnx[k]
                wall_force[k, 1] -= f * wny[k]


@njit(cache=True)
def integrate(dt, alpha, x, y, th, vx, vy, w, mass, inertia, force, f_ext, dof_mode, dof_value,
              x_ref, y_ref, half_skin2, energy):
    """Central-difference update of every degree of freedom; returns True when a particle has moved
    more than skin / 2 since the last neighbour-list build.

    energy[0] += |work of the boundary|, energy[1] += work of the boundary, energy[2] += local damping
    dissipation [J] (the boundary supplies -F_contact on a driven degree of freedom).
    """
    moved = False
    for p in range(x.size):
        for c in range(3):
            f = force[p, c] + f_ext[p, c]
            if c == 0:
                v = vx[p]
            elif c == 1:
                v = vy[p]
            else:
                v = w[p]
            if dof_mode[p, c] == VELOCITY:
                v_new = dof_value[p, c]
                dw = -force[p, c] * v_new * dt
            else:
                fd = 0.0
                if alpha > 0.0 and v != 0.0:
                    fd = -alpha * abs(f) if v > 0.0 else alpha * abs(f)
                mm = mass[p] if c < 2 else inertia[p]
                v_new = v + (f + fd) / mm * dt
                dw = f_ext[p, c] * v_new * dt
                energy[2] -= fd * v_new * dt
            energy[0] += abs(dw)
            energy[1] += dw
            if c == 0:
                vx[p] = v_new
                x[p] += v_new * dt
            elif c == 1:
                vy[p] = v_new
                y[p] += v_new * dt
            else:
                w[p] = v_new
                th[p] += v_new * dt
        ddx = x[p] - x_ref[p]
        ddy = y[p] - y_ref[p]
        if ddx * ddx + ddy * ddy > half_skin2:
            moved = True
    return moved


@njit(cache=True)
def run_chunk(n_steps, step0, dt, alpha, beta_visc,
              x, y, th, vx, vy, w, r, mass, inertia, force, f_ext, dof_mode, dof_value,
              ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, param,
              wnx, wny, woff, wkn, wall_force,
              x_ref, y_ref, half_skin2, energy,
              brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count):
    """Run up to n_steps steps; stop early (after the step) when the neighbour list must be rebuilt.

    Returns the number of steps done. On return ``force`` holds the contact + wall forces of the
    last step (the reaction that boundary groups report).
    """
    for s in range(n_steps):
        force[:, :] = 0.0
        contact_forces(step0 + s, dt, beta_visc, x, y, vx, vy, w, r, mass,
                       ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, param,
                       force, brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count)
        wall_forces(x, y, r, wnx, wny, woff, wkn, force, wall_force)
        if integrate(dt, alpha, x, y, th, vx, vy, w, mass, inertia, force, f_ext, dof_mode, dof_value,
                     x_ref, y_ref, half_skin2, energy):
            return s + 1
    return n_steps


@njit(cache=True)
def stiffness_per_particle(n, ci, cj, law, kn, ks, r, wnx, wkn):
    """Sum over each particle's contacts of (kn + ks) and of ks * r^2 [N/m, N m]; walls add kn."""
    kt = np.zeros(n)
    kr = np.zeros(n)
    for c in range(ci.size):
        i = ci[c]
        j = cj[c]
        kt[i] += kn[c] + ks[c]
        kt[j] += kn[c] + ks[c]
        if law[c] != BAR:
            kr[i] += ks[c] * r[i] * r[i]
            kr[j] += ks[c] * r[j] * r[j]
    wmax = 0.0
    for k in range(wnx.size):
        wmax += wkn[k]
    for p in range(n):
        kt[p] += wmax
    return kt, kr


@njit(cache=True)
def strain_energy(law, kn, ks, fn, fs):
    """Elastic energy stored in the contact springs [J]: sum of fn^2/(2 kn) + fs^2/(2 ks)."""
    e = 0.0
    for c in range(law.size):
        if kn[c] > 0.0:
            e += 0.5 * fn[c] * fn[c] / kn[c]
        if ks[c] > 0.0:
            e += 0.5 * fs[c] * fs[c] / ks[c]
    return e
