"""Numba kernels of the explicit solver: one force loop over contacts, one integration loop over particles.

Central differences as in PFC (thesis Appendix A): forces at positions x(t) and half-step velocities
v(t - dt/2); Cundall's local damping per degree of freedom, F_d = -alpha |F| sign(v) (eq A.1); optional
viscous contact dashpots c = 2 beta sqrt(m_eff k) (eq A.4). Kernels trust their input; validation lives
in :mod:`dem.solver.explicit`. Units: SI.

Performance layout (single-threaded; ``dem/solver/reference.py`` is the plain contact-by-contact
version, and ``tests/test_kernel_reference.py`` holds these kernels to it):
- the force loop runs over blocks of BLOCK contacts in passes: 1a gathers the pair differences,
  1b computes the geometry on contiguous rows (vectorized square roots and divisions), 2 applies the
  laws and adds the forces to the particles; a block made only of holding bonds takes a vectorized
  pass 2a (bond law) and a plain scatter 2b;
- forces on particle i are summed in registers over each run of equal i (the list is sorted by i);
- cohesive contacts (law COHESIVE, :mod:`dem.laws.cohesive`) take the general pass 2; a block holding
  one never takes the bond fast path, so the bonded path does the same work as before;
- indices are unsigned (no negative-index wraparound code), local damping is branch-free in the sign
  of v, and free particles without external force take a short integration path.
All of it keeps the arithmetic of the reference term by term: results are bit-identical.

The step kernels (:func:`run_chunk`, :func:`one_step`, :func:`contact_forces`, :func:`integrate`) take
their arrays in groups, tuples in this order (:func:`dem.solver.explicit.Simulation.kernel_groups`):
- ``particles``: x, y, theta, vx, vy, omega, r, mass, inertia, force (n, 3), f_ext (n, 3), dof_mode (n, 3),
  dof_value (n, 3), x_ref, y_ref (positions at the last neighbour-list build);
- ``contacts``: the arrays of :class:`dem.state.Contacts` in the order of ``Contacts.FIELDS``;
- ``walls``: nx, ny, offset, kn (:class:`dem.state.Walls`), wall_force (nw, 2);
- ``breaks``: the break record: contact, step, mode, x, y (room for as many breaks) and count (int64[1]).
"""
import math

import numpy as np
from numba import njit

from dem.laws import BAR, BOND, COHESIVE, LINEAR
from dem.laws import bar as bar_law
from dem.laws import bond as bond_law
from dem.laws import cohesive as cohesive_law
from dem.laws import linear as linear_law
from dem.laws.registry import DASHPOT_ACCOUNT, ENERGY_NAMES, N_ENERGY, energy_slot  # noqa: F401 (re-exported)

FREE = 0  #: degree of freedom integrated from its forces
VELOCITY = 1  #: degree of freedom driven at a prescribed velocity (0 = fixed)

# The solver's energy accounts [J], slots of the ``energy`` array the kernels add to (Simulation.energy),
# indexed by (law, material) through the law registry (dem.laws.registry: names ENERGY_NAMES).
# The integration books the boundary's work and local damping; the force loop books what the contact
# laws dissipate (damage, rupture, slip, dashpots: each law module's pure function, the part of the
# step's work that its springs do not store), so that work = kinetic + spring energy + the dissipations
# to the time integration's error, for any path (tests/test_energy_account.py).
E_ABS_WORK = ENERGY_NAMES.index("abs_work")  #: sum of |work| of the driven degrees of freedom and external forces
E_WORK = ENERGY_NAMES.index("work")  #: work of the boundary (driven dofs, external forces) on the particles
E_DAMPING = ENERGY_NAMES.index("damping")  #: Cundall's local damping
E_COHESIVE = energy_slot(COHESIVE, 0)  #: cohesive damage (eq 4.14), contacts of material 0 and of any material > 1
E_COHESIVE_1 = energy_slot(COHESIVE, 1)  #: cohesive damage, contacts of material 1
E_BOND = energy_slot(BOND)  #: the springs of bonds at their rupture
E_FRICTION = energy_slot(LINEAR)  #: Coulomb slip of law (a), and the shear spring of a law (a) contact that opens
E_DASHPOT = ENERGY_NAMES.index(DASHPOT_ACCOUNT)  #: the viscous contact dashpots (eq A.4)


#: contacts per block of the force loop; the block's buffer (_N_ROWS rows of BLOCK) stays in L1
#: (a 4x larger block spills L1 and runs slower)
BLOCK = 128
# rows of the block buffer: gathered inputs (pass 1a), then the geometry (pass 1b, read by pass 2)
# (unsigned offsets: Numba emits no negative-index wraparound for them and the loops vectorize)
_DX, _DY, _RI, _RJ, _DVX, _DVY, _WI, _WJ = (np.uint64(k * BLOCK) for k in range(8))
# pass 1b overwrites its inputs in place (a smaller L1 footprint): the geometry rows alias the input rows
_NX, _NY, _AI, _AJ, _VN, _VT, _D, _DN = _DX, _DY, _RI, _RJ, _DVX, _DVY, _WI, _WJ
_FN, _FS = np.uint64(8 * BLOCK), np.uint64(9 * BLOCK)  # bond forces of the fast path (pass 2a)
_N_ROWS = 10


@njit(cache=True)
def _gather_block(c0, nb, x, y, vx, vy, w, r, ciu, cju, buf):
    """Pass 1a: centre and velocity differences, radii and spins of contacts c0 .. c0 + nb - 1."""
    for k in range(nb):
        c = c0 + k
        i = ciu[c]
        j = cju[c]
        buf[_DX + k] = x[j] - x[i]
        buf[_DY + k] = y[j] - y[i]
        buf[_RI + k] = r[i]
        buf[_RJ + k] = r[j]
        buf[_DVX + k] = vx[j] - vx[i]
        buf[_DVY + k] = vy[j] - vy[i]
        buf[_WI + k] = w[i]
        buf[_WJ + k] = w[j]


@njit(cache=True, error_model="numpy")
def _geometry_block(nb, buf):
    """Pass 1b: the arithmetic of :func:`dem.laws.geometry.kinematics` and ``relative_velocity``, term by
    term (bit-identical, checked by the tests), on contiguous rows so that the compiler vectorizes the
    square roots and divisions. Coincident centres raise ZeroDivisionError as the scalar functions do."""
    zero = False
    for k in range(nb):
        dx = buf[_DX + k]
        dy = buf[_DY + k]
        ri = buf[_RI + k]
        rj = buf[_RJ + k]
        dvx = buf[_DVX + k]
        dvy = buf[_DVY + k]
        wi = buf[_WI + k]
        wj = buf[_WJ + k]
        d = math.sqrt(dx * dx + dy * dy)
        zero |= d == 0.0
        nx = dx / d
        ny = dy / d
        delta_n = d - (ri + rj)
        a_i = ri + 0.5 * delta_n
        a_j = rj + 0.5 * delta_n
        buf[_NX + k] = nx
        buf[_NY + k] = ny
        buf[_D + k] = d
        buf[_DN + k] = delta_n
        buf[_AI + k] = a_i
        buf[_AJ + k] = a_j
        buf[_VN + k] = dvx * nx + dvy * ny
        buf[_VT + k] = -dvx * ny + dvy * nx - wi * a_i - wj * a_j
    if zero:
        raise ZeroDivisionError("float division by zero (two particles with the same centre)")


@njit(cache=True, inline="always")
def _record_break(c, step, mode, bx, by, brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count):
    """Append one break (contact, step, mode, contact point [m]) to the break record, if it has room."""
    kb = brk_count[0]
    if kb < brk_idx.size:
        brk_idx[kb] = c
        brk_step[kb] = step
        brk_mode[kb] = mode
        brk_x[kb] = bx
        brk_y[kb] = by
        brk_count[0] = kb + 1


@njit(cache=True)
def _forces_block(c0, nb, step, dt, beta_visc, x, y, mass, ciu, cju, law, kn, ks, fn, fs, fn_max, fs_max,
                  mu, param, damage, material, force, buf, brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count,
                  energy):
    """Pass 2 of the force loop: contact laws of contacts c0 .. c0 + nb - 1 and their forces on the particles.

    The block is walked in runs of equal ``ci`` (the list is sorted by i): particle i's force is summed
    in registers, starting from ``force[i]`` and stored back at the end of the run. The additions
    happen in the same order as contact by contact, so the result is bit-identical for any order.
    The laws' dissipation is summed in registers and added to ``energy`` (slots E_COHESIVE ..
    E_DASHPOT) at the end of the block.
    """
    e_coh0 = 0.0
    e_coh1 = 0.0
    e_bond = 0.0
    e_fric = 0.0
    e_visc = 0.0
    one = np.uint64(1)
    k = np.uint64(0)
    nbu = np.uint64(nb)
    while k < nbu:
        c = c0 + k
        i = ciu[c]
        fxi = force[i, 0]
        fyi = force[i, 1]
        mzi = force[i, 2]
        while True:
            j = cju[c]
            nx = buf[_NX + k]
            ny = buf[_NY + k]
            delta_n = buf[_DN + k]
            a_i = buf[_AI + k]
            vt = buf[_VT + k]
            lw = law[c]
            active = True
            if lw == BOND:
                f_n, f_s = bond_law.forces(kn[c], ks[c], fs[c], delta_n, vt * dt)
                mode = bond_law.break_mode(f_n, f_s, fn_max[c], fs_max[c])
                if mode != 0:
                    _record_break(c, step, mode, x[i] + a_i * nx, y[i] + a_i * ny, brk_idx, brk_step, brk_mode,
                                  brk_x, brk_y, brk_count)
                    e_bond += bond_law.released_energy(kn[c], ks[c], f_n, f_s)
                    law[c] = LINEAR
                    f_n = linear_law.normal_force(kn[c], delta_n)
                    f_s = 0.0
                    active = delta_n < 0.0
            elif lw == LINEAR:
                if delta_n < 0.0:
                    f_n = linear_law.normal_force(kn[c], delta_n)
                    f_s = linear_law.shear_force(ks[c], mu[c], fs[c], vt * dt, f_n)
                    e_fric += linear_law.slip_energy(ks[c], fs[c], vt * dt, f_s)
                else:
                    if fs[c] != 0.0:  # it opens and forgets its shear force
                        e_fric += linear_law.slip_energy(ks[c], fs[c], vt * dt, 0.0)
                    f_n = 0.0
                    f_s = 0.0
                    active = False
            elif lw == BAR:
                f_n = bar_law.normal_force(kn[c], buf[_D + k], param[c, bar_law.REST_LENGTH])
                f_s = 0.0
            elif lw == COHESIVE:
                delta_s = param[c, cohesive_law.DELTA_S] + vt * dt
                param[c, cohesive_law.DELTA_S] = delta_s
                d_old = damage[c]
                f_n, f_s, d = cohesive_law.forces(kn[c], ks[c], fn_max[c], fs_max[c], param[c, cohesive_law.U_C],
                                                  delta_n, delta_s, d_old)
                damage[c] = d
                if d > d_old:
                    e = cohesive_law.damage_dissipation(kn[c], ks[c], delta_n, delta_s, d_old, d)
                    param[c, cohesive_law.DISSIPATED] += e
                    if material[c] == 1:  # slot energy_slot(COHESIVE, material[c])
                        e_coh1 += e
                    else:
                        e_coh0 += e
                if d >= 1.0:
                    _record_break(c, step, cohesive_law.break_mode(kn[c], ks[c], delta_n, delta_s), x[i] + a_i * nx,
                                  y[i] + a_i * ny, brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count)
                    law[c] = LINEAR
                    f_n = linear_law.normal_force(kn[c], delta_n)
                    f_s = 0.0
                    active = delta_n < 0.0
            else:
                f_n = 0.0
                f_s = 0.0
                active = False
            fn[c] = f_n
            fs[c] = f_s
            if beta_visc > 0.0 and active:
                m_eff = mass[i] * mass[j] / (mass[i] + mass[j])
                vn = buf[_VN + k]
                c_n = 2.0 * beta_visc * math.sqrt(m_eff * kn[c])
                f_n += c_n * vn
                e_visc += c_n * vn * vn
                if lw != BAR:
                    c_s = 2.0 * beta_visc * math.sqrt(m_eff * ks[c])
                    f_s += c_s * vt
                    e_visc += c_s * vt * vt
            fx = f_n * nx - f_s * ny
            fy = f_n * ny + f_s * nx
            fxi += fx
            fyi += fy
            mzi += a_i * f_s
            force[j, 0] -= fx
            force[j, 1] -= fy
            force[j, 2] += buf[_AJ + k] * f_s
            k += one
            if k == nbu:
                break
            c += one
            if ciu[c] != i:
                break
        force[i, 0] = fxi
        force[i, 1] = fyi
        force[i, 2] = mzi
    energy[E_COHESIVE] += e_coh0
    energy[E_COHESIVE_1] += e_coh1
    energy[E_BOND] += e_bond
    energy[E_FRICTION] += e_fric
    energy[E_DASHPOT] += e_visc * dt  # c v^2 summed over the block, times the step


@njit(cache=True)
def _intact_bonds_block(c0, nb, dt, law, kn, ks, fs, fn_max, fs_max, buf):
    """Pass 2a, fast path of a block made only of bonds: their forces by the bond law in rows _FN, _FS.

    Returns True when every contact of the block is a bond (law BOND) that holds this step; then pass
    2b (:func:`_scatter_block`) finishes the block. Otherwise nothing outside ``buf`` was written and the
    general pass (:func:`_forces_block`) takes the block. Branch-free, so the compiler vectorizes it.
    """
    all_bonds = True
    for k in range(nb):
        all_bonds &= law[c0 + k] == BOND
    if not all_bonds:
        return False
    broken = False
    for k in range(nb):
        c = c0 + k
        f_n, f_s = bond_law.forces(kn[c], ks[c], fs[c], buf[_DN + k], buf[_VT + k] * dt)
        broken |= (f_n >= fn_max[c]) | (abs(f_s) >= fs_max[c])  # bond_law.break_mode != 0
        buf[_FN + k] = f_n
        buf[_FS + k] = f_s
    return not broken


@njit(cache=True)
def _scatter_block(c0, nb, ciu, cju, fn, fs, force, buf):
    """Pass 2b of the fast path: store fn, fs and add the forces to the particles (runs of equal i, as
    in :func:`_forces_block`; same arithmetic without viscous dashpots)."""
    one = np.uint64(1)
    k = np.uint64(0)
    while k < nb:
        c = c0 + k
        i = ciu[c]
        fxi = force[i, 0]
        fyi = force[i, 1]
        mzi = force[i, 2]
        while True:
            j = cju[c]
            f_n = buf[_FN + k]
            f_s = buf[_FS + k]
            fn[c] = f_n
            fs[c] = f_s
            nx = buf[_NX + k]
            ny = buf[_NY + k]
            fx = f_n * nx - f_s * ny
            fy = f_n * ny + f_s * nx
            fxi += fx
            fyi += fy
            mzi += buf[_AI + k] * f_s
            force[j, 0] -= fx
            force[j, 1] -= fy
            force[j, 2] += buf[_AJ + k] * f_s
            k += one
            if k == nb:
                break
            c += one
            if ciu[c] != i:
                break
        force[i, 0] = fxi
        force[i, 1] = fyi
        force[i, 2] = mzi


@njit(cache=True)
def _contact_forces(step, dt, beta_visc, x, y, vx, vy, w, r, mass,
                    ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, param, damage, material,
                    force, brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count, energy, buf):
    # unsigned indices: Numba then emits no negative-index wraparound for each array access
    ciu = ci.view(np.uint64)
    cju = cj.view(np.uint64)
    m = np.uint64(ci.size)
    bsz = np.uint64(BLOCK)
    c0 = np.uint64(0)
    while c0 < m:
        nb = m - c0 if m - c0 < bsz else bsz
        _gather_block(c0, nb, x, y, vx, vy, w, r, ciu, cju, buf)
        _geometry_block(nb, buf)
        if not beta_visc > 0.0 and _intact_bonds_block(c0, nb, dt, law, kn, ks, fs, fn_max, fs_max, buf):
            _scatter_block(c0, nb, ciu, cju, fn, fs, force, buf)
        else:
            _forces_block(c0, nb, step, dt, beta_visc, x, y, mass, ciu, cju, law, kn, ks, fn, fs, fn_max,
                          fs_max, mu, param, damage, material, force, buf, brk_idx, brk_step, brk_mode, brk_x,
                          brk_y, brk_count, energy)
        c0 += nb


@njit(cache=True)
def contact_forces(step, dt, beta_visc, particles, contacts, breaks, energy):
    """Update every contact's forces for one step and add them to ``force`` (n, 3): fx, fy, moment
    (argument groups ``particles``, ``contacts``, ``breaks``: module docstring).

    Broken bonds, and cohesive contacts whose damage reaches D = 1 (thesis 4.3.1.4), are switched to the
    linear law and recorded in the break buffers. ``energy`` (N_ENERGY) gets the laws' dissipation
    (the law's slot for the contact's material, :func:`dem.laws.registry.energy_slot`, and E_DASHPOT).
    Each law keeps its state in its named columns of ``param`` (:mod:`dem.laws.registry`); a cohesive
    contact keeps its damage in ``damage[c]`` (never decreasing).

    The loop runs in blocks of BLOCK contacts, in passes: gather, geometry (the square roots and
    divisions, vectorized), then laws and force scatter (vectorized bond law for a block whose contacts
    are all bonds that hold). Short loop bodies let the processor overlap many contacts; the arithmetic
    is that of a single contact-by-contact loop (:func:`dem.solver.reference.contact_forces`).
    """
    buf = np.empty(_N_ROWS * BLOCK)
    _contact_forces_grouped(step, dt, beta_visc, particles, contacts, breaks, energy, buf)


@njit(cache=True)
def _contact_forces_grouped(step, dt, beta_visc, particles, contacts, breaks, energy, buf):
    x, y, th, vx, vy, w, r, mass, inertia, force, f_ext, dof_mode, dof_value, x_ref, y_ref = particles
    ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, damage, material, param = contacts
    brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count = breaks
    _contact_forces(step, dt, beta_visc, x, y, vx, vy, w, r, mass,
                    ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, param, damage, material,
                    force, brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count, energy, buf)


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


@njit(cache=True, error_model="numpy")
def _dof(f_contact, f_ext, v, mode, value, mm, alpha, dt):
    """One degree of freedom: (new velocity, boundary work, damping dissipation) of the step."""
    if mode == VELOCITY:
        v_new = value
        return v_new, -f_contact * v_new * dt, 0.0
    f = f_contact + f_ext
    fd = _damping(f, v, alpha)
    v_new = v + (f + fd) / mm * dt
    return v_new, f_ext * v_new * dt, -fd * v_new * dt


@njit(cache=True)
def _damping(f, v, alpha):
    """Cundall's local damping force -alpha |f| sign(v) (0 for v == 0 or alpha == 0), without a branch on
    the sign of v (data: such a branch mispredicts); bit-identical to the branches for finite v."""
    if alpha > 0.0:
        return (alpha * abs(f)) * (np.float64(v < 0.0) - np.float64(v > 0.0))
    return 0.0


@njit(cache=True)
def plain_particles(f_ext, dof_mode, out):
    """out[p] = 1 where particle p has no prescribed component and no external force, else 0."""
    for p in range(np.uint64(out.size)):
        plain = True
        for k in range(3):
            if dof_mode[p, k] == VELOCITY or f_ext[p, k] != 0.0:
                plain = False
        out[p] = 1 if plain else 0


@njit(cache=True, error_model="numpy")
def _integrate(dt, alpha, x, y, th, vx, vy, w, mass, inertia, force, f_ext, dof_mode, dof_value,
               x_ref, y_ref, half_skin2, energy, plain):
    # error_model="numpy": no zero-division test on the masses (> 0 by construction of Particles)
    moved = False
    e0 = energy[0]
    e1 = energy[1]
    e2 = energy[2]
    for p in range(np.uint64(x.size)):
        if plain[p]:
            # free, unloaded particle: f_ext = 0 adds nothing to f nor to the boundary work
            m_p = mass[p]
            f = force[p, 0]
            v = vx[p]
            fd = _damping(f, v, alpha)
            v_new = v + (f + fd) / m_p * dt
            e2 += -fd * v_new * dt
            vx[p] = v_new
            xp = x[p] + v_new * dt
            x[p] = xp
            f = force[p, 1]
            v = vy[p]
            fd = _damping(f, v, alpha)
            v_new = v + (f + fd) / m_p * dt
            e2 += -fd * v_new * dt
            vy[p] = v_new
            yp = y[p] + v_new * dt
            y[p] = yp
            f = force[p, 2]
            v = w[p]
            fd = _damping(f, v, alpha)
            v_new = v + (f + fd) / inertia[p] * dt
            e2 += -fd * v_new * dt
            w[p] = v_new
            th[p] += v_new * dt
        else:
            v_new, dw, dd = _dof(force[p, 0], f_ext[p, 0], vx[p], dof_mode[p, 0], dof_value[p, 0],
                                 mass[p], alpha, dt)
            if dof_mode[p, 0] != VELOCITY:
                e2 += dd
            e0 += abs(dw)
            e1 += dw
            vx[p] = v_new
            xp = x[p] + v_new * dt
            x[p] = xp
            v_new, dw, dd = _dof(force[p, 1], f_ext[p, 1], vy[p], dof_mode[p, 1], dof_value[p, 1],
                                 mass[p], alpha, dt)
            if dof_mode[p, 1] != VELOCITY:
                e2 += dd
            e0 += abs(dw)
            e1 += dw
            vy[p] = v_new
            yp = y[p] + v_new * dt
            y[p] = yp
            v_new, dw, dd = _dof(force[p, 2], f_ext[p, 2], w[p], dof_mode[p, 2], dof_value[p, 2],
                                 inertia[p], alpha, dt)
            if dof_mode[p, 2] != VELOCITY:
                e2 += dd
            e0 += abs(dw)
            e1 += dw
            w[p] = v_new
            th[p] += v_new * dt
        ddx = xp - x_ref[p]
        ddy = yp - y_ref[p]
        if ddx * ddx + ddy * ddy > half_skin2:
            moved = True
    energy[0] = e0
    energy[1] = e1
    energy[2] = e2
    return moved


@njit(cache=True)
def integrate(dt, alpha, half_skin2, particles, energy):
    """Central-difference update of every degree of freedom of ``particles`` (module docstring); returns
    True when a particle has moved more than skin / 2 since the last neighbour-list build.

    energy[0] += |work of the boundary|, energy[1] += work of the boundary, energy[2] += local damping
    dissipation [J] (the boundary supplies -F_contact on a driven degree of freedom). The sums run in
    registers, particle by particle, component by component; a free particle without external force
    takes a short path that skips its zero boundary work.
    """
    x, y, th, vx, vy, w, r, mass, inertia, force, f_ext, dof_mode, dof_value, x_ref, y_ref = particles
    plain = np.empty(x.size, np.uint8)
    plain_particles(f_ext, dof_mode, plain)
    return _integrate(dt, alpha, x, y, th, vx, vy, w, mass, inertia, force, f_ext, dof_mode, dof_value,
                      x_ref, y_ref, half_skin2, energy, plain)


@njit(cache=True)
def run_chunk_flat(n_steps, step0, dt, alpha, beta_visc, half_skin2,
                   x, y, th, vx, vy, w, r, mass, inertia, force, f_ext, dof_mode, dof_value, x_ref, y_ref,
                   ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, damage, material, param,
                   wnx, wny, woff, wkn, wall_force, brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count, energy):
    """:func:`run_chunk` called with its groups' arrays one by one: the entry from Python. Numba's dispatcher
    types plain arrays in C but a tuple of arrays in Python, which doubled the cost of a call (31 -> 70 us);
    the groups are built here, in compiled code."""
    return run_chunk(n_steps, step0, dt, alpha, beta_visc, half_skin2,
                     (x, y, th, vx, vy, w, r, mass, inertia, force, f_ext, dof_mode, dof_value, x_ref, y_ref),
                     (ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, damage, material, param),
                     (wnx, wny, woff, wkn, wall_force), (brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count), energy)


@njit(cache=True)
def run_chunk(n_steps, step0, dt, alpha, beta_visc, half_skin2, particles, contacts, walls, breaks, energy):
    """Run up to n_steps steps; stop early (after the step) when the neighbour list must be rebuilt
    (argument groups ``particles``, ``contacts``, ``walls``, ``breaks``: module docstring).

    Returns (steps done, rebuild): rebuild is True when the last step moved a particle more than
    skin / 2 from its position at the last build (also when that step was the chunk's last: a caller
    that runs one step at a time, a servo, must still rebuild). On return ``force`` holds the contact +
    wall forces of the last step (the reaction that boundary groups report).
    """
    buf, plain = step_buffers(particles)
    for s in range(n_steps):
        if one_step(step0 + s, dt, alpha, beta_visc, half_skin2, particles, contacts, walls, breaks, energy, buf,
                    plain):
            return s + 1, True
    return n_steps, False


@njit(cache=True)
def step_buffers(particles):
    """(buf, plain) of :func:`one_step`: the force loop's block buffer and :func:`plain_particles` of the
    particles (their f_ext and dof_mode do not change within a chunk)."""
    x, y, th, vx, vy, w, r, mass, inertia, force, f_ext, dof_mode, dof_value, x_ref, y_ref = particles
    buf = np.empty(_N_ROWS * BLOCK)
    plain = np.empty(x.size, np.uint8)
    plain_particles(f_ext, dof_mode, plain)
    return buf, plain


@njit(cache=True)
def one_step(step, dt, alpha, beta_visc, half_skin2, particles, contacts, walls, breaks, energy, buf, plain):
    """One explicit step of :func:`run_chunk` (contact and wall forces, then the update of every degree
    of freedom; ``buf``, ``plain``: :func:`step_buffers`); returns True when a particle has moved more
    than skin / 2 since the last neighbour-list build."""
    x, y, th, vx, vy, w, r, mass, inertia, force, f_ext, dof_mode, dof_value, x_ref, y_ref = particles
    ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, damage, material, param = contacts
    wnx, wny, woff, wkn, wall_force = walls
    brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count = breaks
    force[:, :] = 0.0
    _contact_forces(step, dt, beta_visc, x, y, vx, vy, w, r, mass,
                    ci, cj, law, kn, ks, fn, fs, fn_max, fs_max, mu, param, damage, material,
                    force, brk_idx, brk_step, brk_mode, brk_x, brk_y, brk_count, energy, buf)
    wall_forces(x, y, r, wnx, wny, woff, wkn, force, wall_force)
    return _integrate(dt, alpha, x, y, th, vx, vy, w, mass, inertia, force, f_ext, dof_mode, dof_value,
                      x_ref, y_ref, half_skin2, energy, plain)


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
def strain_energy(law, kn, ks, fn, fs, damage):
    """Elastic energy stored in the contact springs [J]: sum of fn^2/(2 kn) + fs^2/(2 ks).

    A cohesive contact (eq 4.6) of damage D < 1 stores fn^2 / (2 (1 - D) kn) in tension (fn > 0) and
    fs^2 / (2 (1 - D) ks) in shear: its springs are the secant (1 - D) kn, (1 - D) ks.
    """
    e = 0.0
    for c in range(law.size):
        soft = 1.0
        if law[c] == COHESIVE and damage[c] < 1.0:
            soft = 1.0 - damage[c]
        if kn[c] > 0.0:
            e += 0.5 * fn[c] * fn[c] / (kn[c] * (soft if fn[c] > 0.0 else 1.0))
        if ks[c] > 0.0:
            e += 0.5 * fs[c] * fs[c] / (ks[c] * soft)
    return e


@njit(cache=True)
def set_dof(idx, comp, mode, value, dof_mode, dof_value, vel):
    """Drive component ``comp`` (0 vx, 1 vy, 2 omega) of the particles ``idx``: dof_mode = mode,
    dof_value = value and the velocity array ``vel`` (vx, vy or omega) = value [m/s, rad/s]."""
    for k in range(idx.size):
        p = idx[k]
        dof_mode[p, comp] = mode
        dof_value[p, comp] = value
        vel[p] = value


@njit(cache=True)
def group_sum(force, idx):
    """(sum force[idx, 0], sum force[idx, 1], sum force[idx, 2]) in the order of idx (the order in which
    NumPy's ``force[idx].sum(axis=0)`` adds the rows) [N, N, N m]."""
    fx = 0.0
    fy = 0.0
    mz = 0.0
    for k in range(idx.size):
        p = idx[k]
        fx += force[p, 0]
        fy += force[p, 1]
        mz += force[p, 2]
    return fx, fy, mz
