"""Pure-Python reference of the explicit step (thesis Appendix A, PFC's cycle), for the tests only.

A contact-by-contact, degree-of-freedom-by-degree-of-freedom transcription of what
:mod:`dem.solver.kernels` computes, written for reading rather than speed: the force loop calls each
contact's law reference (:mod:`dem.laws.registry`: the laws' pure-Python bodies, ``.py_func`` of the
Numba functions in :mod:`dem.laws`), in contact order; the integration is central differences with
Cundall's local damping F_d = -alpha |F| sign(v) (eq A.1) and optional viscous dashpots
c = 2 beta sqrt(m_eff k) (eq A.4). The optimized kernels reorder
memory accesses (blocks, runs of equal i, vector passes) but must give the same numbers; the test
``tests/test_kernel_reference.py`` holds them to that. Units: SI; sign conventions: :mod:`dem.laws`.
"""
from __future__ import annotations

import math

from dem.laws import BAR, LINEAR
from dem.laws import geometry
from dem.laws import linear as linear_law
from dem.laws.registry import BY_ID, energy_slot
from dem.solver.kernels import E_DASHPOT
from dem.state import Contacts

FREE = 0
VELOCITY = 1

_kinematics = geometry.kinematics.py_func
_relative_velocity = geometry.relative_velocity.py_func
_linear_normal = linear_law.normal_force.py_func


def contact_forces(step, dt, beta_visc, particles, contacts, breaks, energy):
    """Add every contact's force to ``force`` (n, 3); update law, fn, fs, param, damage in place
    (``particles``, ``contacts``: the argument groups of :mod:`dem.solver.kernels`).

    Each contact's law is its registry entry's reference (:mod:`dem.laws.registry`). ``breaks`` (a list)
    gets one ``(contact, step, mode, x, y)`` per contact that breaks (a bond, a cohesive contact whose
    damage reaches 1); it then follows the linear law (a) (thesis 4.3.1.4). ``energy`` gets what each
    law dissipates in its slot for the contact's material (``energy_slot``), and the dashpots' E_DASHPOT.
    """
    x, y, th, vx, vy, w, r, mass, inertia, force, f_ext, dof_mode, dof_value, x_ref, y_ref = particles
    ct = dict(zip(Contacts.FIELDS, contacts))
    ci, cj, law, kn, ks, fn, fs = (ct[k] for k in ("i", "j", "law", "kn", "ks", "fn", "fs"))
    material = ct["material"]
    for c in range(len(ci)):
        i, j = int(ci[c]), int(cj[c])
        nx, ny, d, delta_n, a_i, a_j = _kinematics(x[i], y[i], x[j], y[j], r[i], r[j])
        vn, vt = _relative_velocity(nx, ny, vx[i], vy[i], w[i], vx[j], vy[j], w[j], a_i, a_j)
        lw = int(law[c])
        entry = BY_ID.get(lw)
        if entry is None or entry.reference is None:
            f_n, f_s, active = 0.0, 0.0, False
        else:
            f_n, f_s, active, mode, e = entry.reference(c, ct, d, delta_n, vt * dt)
            if entry.accounts:
                energy[energy_slot(lw, int(material[c]))] += e
            if mode != 0:
                breaks.append((c, step, mode, x[i] + a_i * nx, y[i] + a_i * ny))
                law[c] = LINEAR
                f_n = _linear_normal(kn[c], delta_n)
                f_s = 0.0
                active = delta_n < 0.0
        fn[c] = f_n
        fs[c] = f_s
        if beta_visc > 0.0 and active:
            m_eff = mass[i] * mass[j] / (mass[i] + mass[j])
            c_n = 2.0 * beta_visc * math.sqrt(m_eff * kn[c])
            f_n += c_n * vn
            energy[E_DASHPOT] += c_n * vn * vn * dt
            if lw != BAR:
                c_s = 2.0 * beta_visc * math.sqrt(m_eff * ks[c])
                f_s += c_s * vt
                energy[E_DASHPOT] += c_s * vt * vt * dt
        fx = f_n * nx - f_s * ny
        fy = f_n * ny + f_s * nx
        force[i, 0] += fx
        force[i, 1] += fy
        force[i, 2] += a_i * f_s
        force[j, 0] -= fx
        force[j, 1] -= fy
        force[j, 2] += a_j * f_s


def wall_forces(x, y, r, wnx, wny, woff, wkn, force, wall_force):
    """Frictionless walls: kn * overlap along the inward normal; wall_force (nw, 2) gets the reaction."""
    wall_force[:, :] = 0.0
    for p in range(len(x)):
        for k in range(len(wnx)):
            gap = wnx[k] * x[p] + wny[k] * y[p] - woff[k] - r[p]
            if gap < 0.0:
                f = -wkn[k] * gap
                force[p, 0] += f * wnx[k]
                force[p, 1] += f * wny[k]
                wall_force[k, 0] -= f * wnx[k]
                wall_force[k, 1] -= f * wny[k]


def integrate(dt, alpha, half_skin2, particles, energy):
    """Central differences for every degree of freedom; True when a particle moved more than skin / 2.

    energy[0] += |boundary work|, energy[1] += boundary work, energy[2] += local damping dissipation [J].
    """
    x, y, th, vx, vy, w, r, mass, inertia, force, f_ext, dof_mode, dof_value, x_ref, y_ref = particles
    moved = False
    pos = (x, y, th)
    vel = (vx, vy, w)
    for p in range(len(x)):
        for c in range(3):
            f = force[p, c] + f_ext[p, c]
            v = vel[c][p]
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
            vel[c][p] = v_new
            pos[c][p] += v_new * dt
        ddx = x[p] - x_ref[p]
        ddy = y[p] - y_ref[p]
        if ddx * ddx + ddy * ddy > half_skin2:
            moved = True
    return moved


def run_steps(n_steps, step0, dt, alpha, beta_visc, half_skin2, particles, contacts, walls, breaks, energy):
    """Reference of :func:`dem.solver.kernels.run_chunk`: returns (steps done, rebuild); it stops after
    the step in which a particle moved more than skin / 2 (rebuild True). ``breaks``: a list."""
    x, y, r, force = particles[0], particles[1], particles[6], particles[9]
    wnx, wny, woff, wkn, wall_force = walls
    for s in range(n_steps):
        force[:, :] = 0.0
        contact_forces(step0 + s, dt, beta_visc, particles, contacts, breaks, energy)
        wall_forces(x, y, r, wnx, wny, woff, wkn, force, wall_force)
        if integrate(dt, alpha, half_skin2, particles, energy):
            return s + 1, True
    return n_steps, False
