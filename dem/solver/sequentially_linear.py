"""Sequentially linear (event-driven) quasi-static rupture of bonded and cohesive packings.

The quasi-static equilibrium path of a bonded packing under a *proportional* load pattern is traced
without time, one bond rupture or cohesive tooth (an *event*) at a time:

1. solve the linear quasi-static problem ``K(N) u1 = f`` of the current network N for the unit load
   pattern (the prescribed displacements of the loading groups at load factor lambda = 1;
   :class:`dem.solver.implicit.QuasiStaticSolver`'s assembly, kinematics and kept factorisation);
2. every intact bond c carries ``lambda * (fn1_c, fs1_c)``; the bond law's strength criterion, exactly as
   the explicit force loop applies it (:func:`dem.laws.bond.break_mode`: tension when fn >= fn_max, else
   shear when |fs| >= fs_max; thesis Section 3.2), is met at the load factor
   ``lambda_c = min(fn_max / fn1 [fn1 > 0], fs_max / |fs1|)`` (mode tension when the first term is the
   smaller or equal one);
3. the bond with the smallest lambda_c breaks at lambda_k = lambda_c: the point (lambda_k u1, lambda_k R1)
   of the equilibrium path is recorded with the break (contact, position, mode, forces) and the energy its
   springs hold (:func:`dem.laws.bond.released_energy`, the explicit solver's E_BOND account);
4. the stiffness of the broken bond is removed and the problem re-solved by conjugate gradients
   preconditioned with the kept factorisation corrected for the changes since it was made: removing j
   bonds is a change of rank <= 2 j, applied exactly by the Sherman-Morrison-Woodbury identity
   (:class:`LowRankPreconditioner`: one column per changed stiffness term, whatever the number of its
   changes, so a cohesive contact's teeth and closure switches keep one; one solve with the factorisation
   per new column, one per application), so CG needs one iteration; a new factorisation is made when the
   corrections reach ``max_columns`` columns or CG needs more than ``refactor_iters`` iterations;
5. until the force of the displacement-controlled envelope (below) falls below ``stop_fraction`` x its
   peak, or no bond carries load.

Linear elasticity with brittle bonds makes the state at load factor lambda on network N exactly
lambda times the unit solution, so the order of the breaks does not depend on how the load is driven.
Two curves are reported: the *equilibrium path* (lambda_k, lambda_k R1(N_(k-1))), which
snaps back when lambda_k < lambda_(k-1), and the *envelope* a displacement-controlled test records,
D_k = max(D_(k-1), lambda_k): at a snap-back the bond breaks at the held displacement D_k and the force drops
from D_k R1(N_(k-1)) to D_k R1(N_k). Both share the peak.

Cohesive contacts (law COHESIVE, :mod:`dem.laws.cohesive`, eq 4.6-4.14) follow the energy-regularised
saw-tooth of :mod:`dem.laws.sawtooth` (``n_teeth`` teeth conserving U_c): an event steps a contact down
one tooth (its secant scale 1 - D on kn and ks, kn kept whole in compression as the law does); its last
tooth breaks it. The teeth are designed per contact for its force direction (eq 4.7-4.10) in the first
unit solution; the energy released by a tooth is the law's damage dissipation Y dD
(:func:`dem.laws.cohesive.damage_dissipation`, the explicit solver's account). With the default
``tooth_criterion = "energy"`` a contact reaches a tooth's peak when Y reaches the designed peak's
energy, so Y dD is the tooth's designed drop and a broken contact has released exactly U_c whatever its
direction did (an identity the tests assert); with "displacement" that holds at fixed mode only.

Frictionless compression-only contacts (law LINEAR with mu = 0: a WST's plates on the specimen) are
normal springs switched on while closed and off while open, as broken contacts under closure "normal".
A second load pattern (``prescribe(..., pattern=1)``) is combined with the first at every solve with the
weight ``run(mix=...)`` returns (a load ratio held exactly, instead of a servo).

Broken contacts (law (a) of :mod:`dem.laws.linear` in the explicit engine) that close act as
compression-only springs (``closure``): "normal" (default: normal stiffness kn only, frictionless),
"stick" (kn and ks, a closed contact sticking) or "none" (broken contacts carry nothing). A contact is
closed when its normal displacement increment is < 0 (the packing's initial overlaps, ~1e-9 R, are
neglected as the implicit solver neglects them for bonds). The frictional slip limit mu |fn| of law (a) is
not applied: "normal" and "stick" are its two bounds (mu = 0 and mu = infinity).

Closure. Every solve looks for the state of each compression-only, broken and damaged cohesive contact
(kn whole in compression, (1 - D) kn in tension) that agrees with the sign of its delta_n. Under "normal"
and "none" these contacts' energies are convex and continuously differentiable in delta_n, so the unit
solution is the minimiser of a convex piecewise quadratic energy over the displacements that meet the
load, and :meth:`SequentiallyLinear._solve_closed` finds it by a semismooth Newton iteration whose energy
decreases at every step (states from the signs at the iterate, the linear solution of those states as
the Newton point, a full step when it lowers the energy by Armijo's rule, else the exact minimiser on the
line): it cannot come back to a state, so it cannot cycle; where the signs agree at once it is one solve,
as before. With a second load pattern the load is a fixed displacement along the direction n of the
generalised reactions (the two patterns' work conjugates) that the ratio of ``mix`` holds, the weights
free across it: the energy is stationary across n exactly where the reactions keep that ratio (F_v =
F_h tan(phi / 2) for a WST: a frictionless wedge), so the weight is an unknown of the same minimisation;
the accepted solution is rescaled to a unit load factor by mix's r. A contact's state switches only
beyond SWITCH_TOL (a state at rounding level stays). Where the minimum lies on a contact's kink
(delta_n = 0) and one side's state is nearly a mechanism, the Newton points of the two states can both
disagree by a little more than SWITCH_TOL (the accuracy of the near-singular solve): the descent then
stalls, a full step lowering the energy by less than STALL_RTOL x the energy, and that step's Newton point
is accepted as the minimum to rounding (counted in ``closure_stalls``). "stick" is not convex (a closed
contact's shear spring switches with its normal state): it switches every disagreeing contact at once, one
at a time when a state comes back. The path ends ("closure_cycle", with ``stop_message``) if the descent
cannot step (its Newton point is the iterate, or the energy is unbounded along it) or needs more than
``max_closure_iterations`` steps, or "stick" cycles one at a time too; and
("closure_no_opening") where the minimum-energy state opens pattern 0 by <= 0.
Measured on cracked plates in tension (campaign contacts, clamped bands): on a 1,289-disk plate (a = 0 and
6 mm) no broken contact closes; on the 20,622-disk plate of seed 1 at a = 10.5 mm the closure repeats 5
solves in 52 events and "normal", "stick" and "none" give the same Sigma_max to 6 digits (the break lists
differ after the peak: 52, 52 and 51 events to the stop).

Energy bookkeeping [J] (tests/test_sequentially_linear.py asserts each identity):

- stored energy of the unit solution ``W1(N) = 1/2 sum_c (fn1^2 / kn + fs1^2 / ks)`` equals the work of the
  supports on the prescribed displacements, ``-1/2 sum_p u1_p . F1_p`` (Clapeyron), to rounding;
- ``energy_released[k]`` = the k-th broken bond's spring energy at lambda_k (its share of W);
- at fixed load factor the energy drops by ``lambda_k^2 (W1(N_(k-1)) - W1(N_k)) >= energy_released[k]``
  (the rest relaxes elsewhere: the kinetic energy the explicit engine's damping would take);
- along the envelope, work of the supports = stored energy at the end + sum_k D_k^2 (W1(N_(k-1)) - W1(N_k)).

Mechanisms and singular systems. The only load is prescribed displacements, so ``K_ff u = -K_fp u_p``
is always consistent (for a positive semi-definite K the range of K_fp lies in that of K_ff): a mechanism
(a disk free to roll about its last bond, a thread of three disks held by two bonds, which the 20,622-disk
cracked plate has at its free edges before any break) has solutions, all with the same contact forces.
The kept factorisation, used only as the preconditioner, is that of ``K_ff + regularisation x (mean
diagonal) x I`` (always regular; ``regularisation`` defaults to REGULARISATION); conjugate gradients on K_ff
itself give the solution, to ``cg_rtol`` (CG_RTOL, or CG_RTOL_FLOOR where an ill-conditioned K_ff does not
allow it). The regularisation and the tolerance set how exactly the contact forces are solved: at 1e-10 both,
the solves left errors near SWITCH_TOL in the contact forces, which made the closure's descent stall at
kinks and forced new factorisations (on the thesis-scale interface WST: 34 stalls and 103 factorisations in
2,108 events, against none and 28 at 1e-12 both).
A solve whose CG does not converge on a fresh factorisation, or whose residual exceeds
:data:`dem.solver.implicit.RESIDUAL_TOL`, raises :class:`dem.solver.implicit.SingularSystemError`:
never a silent NaN.
Particles and clusters that lose every load path are *removed* (their remaining bonds switched off,
recorded in ``detached_particles`` with the event, not as breaks; their degrees of freedom decoupled by a
diagonal term, which leaves every other unknown exactly as without them): those linked by intact bonds to
no prescribed degree of freedom, and those hanging from the rest by a single bond (a bridge of the bond
graph; :func:`lost_load_paths`, after every break). They carry no force in any case; removing them keeps
the null space small and the bookkeeping explicit.

Units: SI (m, N, J); rotations in rad.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from numba import njit
from scipy.sparse.csgraph import connected_components

from dem.errors import ConfigError
from dem.laws import BOND, BREAK_SHEAR, BREAK_TENSION, COHESIVE, LAW_NAMES, LINEAR
from dem.laws import cohesive as cohesive_law
from dem.laws import sawtooth
from dem.laws import bond as bond_law
from dem.solver.assembly import scatter_stiffness
from dem.solver.block_ldl import BlockLDL
from dem.solver.implicit import RESIDUAL_TOL, QuasiStaticSolver, SingularSystemError, StaticSolution, _norm1, pcg
from dem.state import Contacts, Particles

CLOSURES = ("normal", "stick", "none")
TOOTH_CRITERIA = ("energy", "displacement", "law")
#: the preconditioner factorises K_ff + REGULARISATION x (mean diagonal) x I (module docstring)
REGULARISATION = 1e-12
#: relative residual |K_ff u - b| / |b| at which CG stops: the near-mechanisms of a softened network amplify
#: a residual into the energy account (Clapeyron's identity to about 1e4 x it)
CG_RTOL = 1e-12
#: where CG cannot reach cg_rtol on a fresh factorisation (the rounding floor of an ill-conditioned K_ff), it
#: is solved again to this relative residual before the solve fails (counted in ``n_floor_solves``)
CG_RTOL_FLOOR = 1e-10
#: a contact switches (closure) only for |kn delta_n| above this x the largest |fn| of the first unit solution
SWITCH_TOL = 1e-9
#: the closure's descent is at the minimum to rounding when a full Newton step lowers the energy by less than
#: this x the energy (its Newton point is then accepted: the contact at a kink disagrees at rounding level)
STALL_RTOL = 1e-13
#: events recorded when the broken bond's other particles lose their load path (not a rupture)
DETACHED = 3
#: smallest measure of the intact network's unit solution over its stiffness scale (the contacts' median k_n x
#: the length that turns the load factor into a displacement): a specimen the pattern loads is about as stiff
#: as its contacts (about 0.01-1 x); far below, no load path joins the loaded groups (:func:`intact_load_check`)
LOAD_STIFFNESS_TOL = 1e-6


# ------------------------------------------------------------------------------------------- kernels
@njit(cache=True)
def add_contact_block(data, pos_c, a_n, a_s, pn_c, ps_c):
    """Add a_n pn_c + a_s ps_c [N/m] (one contact's 6 x 6 block) into the CSC data of K_ff, in place."""
    for a in range(6):
        for b in range(6):
            k = pos_c[a, b]
            if k >= 0:
                data[k] += a_n * pn_c[a, b] + a_s * ps_c[a, b]


def add_contact_block_reference(data, pos_c, a_n, a_s, pn_c, ps_c):
    """NumPy form of :func:`add_contact_block`."""
    keep = pos_c >= 0
    np.add.at(data, pos_c[keep], (a_n * pn_c + a_s * ps_c)[keep])


@njit(cache=True)
def relative_displacements(dofs, bn, bs, u, dn, ds):
    """delta_n = B_n . u_e and delta_s = B_s . u_e [m] of contacts 0 .. dn.size - 1 (rotations scaled by
    l_ref in u and in B_s, :mod:`dem.solver.implicit`), in place."""
    for c in range(dn.size):
        a = 0.0
        b = 0.0
        for k in range(6):
            v = u[dofs[c, k]]
            a += bn[c, k] * v
            b += bs[c, k] * v
        dn[c] = a
        ds[c] = b


@njit(cache=True)
def particle_forces(ci, cj, nx, ny, a_i, a_j, fn, fs, n):
    """(n, 3) total contact force and moment on each particle [N, N m], the sums of the explicit force loop
    (and of ``QuasiStaticSolver._finish``)."""
    force = np.zeros((n, 3))
    for c in range(fn.size):
        f_n = fn[c]
        f_s = fs[c]
        if f_n == 0.0 and f_s == 0.0:
            continue
        fx = f_n * nx[c] - f_s * ny[c]
        fy = f_n * ny[c] + f_s * nx[c]
        i = ci[c]
        j = cj[c]
        force[i, 0] += fx
        force[i, 1] += fy
        force[i, 2] += a_i[c] * f_s
        force[j, 0] -= fx
        force[j, 1] -= fy
        force[j, 2] += a_j[c] * f_s
    return force


@njit(cache=True)
def critical_factors(fn1, fs1, fn_max, fs_max, intact):
    """Load factor [-] at which each intact bond meets the strength criterion of :func:`dem.laws.bond.break_mode`
    under forces lambda * (fn1, fs1) [N], and the mode (BREAK_TENSION, BREAK_SHEAR; 0 and inf: never)."""
    m = fn1.size
    lam = np.full(m, np.inf)
    mode = np.zeros(m, np.int8)
    for c in range(m):
        if not intact[c]:
            continue
        lt = fn_max[c] / fn1[c] if fn1[c] > 0.0 else np.inf
        a = abs(fs1[c])
        ls = fs_max[c] / a if a > 0.0 else np.inf
        if lt <= ls:
            if lt < np.inf:
                lam[c] = lt
                mode[c] = BREAK_TENSION
        else:
            lam[c] = ls
            mode[c] = BREAK_SHEAR
    return lam, mode


def critical_factors_reference(fn1, fs1, fn_max, fs_max, intact):
    """Pure-Python form of :func:`critical_factors`, one contact at a time through the bond law itself:
    the smallest factor at which ``bond.break_mode(lam fn1, lam fs1)`` is non-zero."""
    m = fn1.size
    lam = np.full(m, np.inf)
    mode = np.zeros(m, np.int8)
    for c in range(m):
        if not intact[c]:
            continue
        cands = []
        if fn1[c] > 0:
            cands.append(fn_max[c] / fn1[c])
        if fs1[c] != 0:
            cands.append(fs_max[c] / abs(fs1[c]))
        if not cands:
            continue
        lc = min(cands)
        lam[c] = lc
        mode[c] = BREAK_TENSION if fn1[c] > 0 and fn_max[c] / fn1[c] <= lc else BREAK_SHEAR
    return lam, mode


@njit(cache=True)
def direction_terms(kn, ks, dn, ds):
    """One contact's (d1, a_n, a_s, h2): the displacement d1 [m] along the undamaged force direction of the
    cohesive law (eq 4.7-4.8, :func:`dem.laws.cohesive.forces`), (dn+ a_n + |ds| a_s) / h with
    a_n = kn dn+, a_s = ks |ds| [N] and h2 = a_n^2 + a_s^2 [N^2]; d1 = 0 when h2 = 0."""
    d_p = dn if dn > 0.0 else 0.0
    a_n = kn * d_p
    a_s = ks * abs(ds)
    h2 = a_n * a_n + a_s * a_s
    d1 = (d_p * a_n + abs(ds) * a_s) / math.sqrt(h2) if h2 > 0.0 else 0.0
    return d1, a_n, a_s, h2


@njit(cache=True)
def along_direction(kn, ks, dn, ds):
    """:func:`direction_terms`'s d1 [m] of every contact."""
    m = dn.size
    out = np.zeros(m)
    for c in range(m):
        out[c] = direction_terms(kn[c], ks[c], dn[c], ds[c])[0]
    return out


def law_factors_reference(kn, ks, fn_max, fs_max, dn, ds, u_c, stretch, scale):
    """Load factors of tooth_criterion "law" (:meth:`SequentiallyLinear._law_factors`) over arrays of
    contacts, in NumPy: the reference of :func:`law_factors` (tests/test_sequentially_linear.py holds the
    two bit-identical). kn, ks [N/m], fn_max, fs_max [N], dn, ds [m] of the unit solution, u_c [J], stretch
    (the teeth's delta_u over the law's delta_max), scale (the current tooth's stiffness scale 1 - D)."""
    d1 = along_direction(kn, ks, dn, ds)
    # eq 4.9, 4.10 through the force components (dem.laws.cohesive._mode_values, vectorised)
    n2 = (kn * np.maximum(dn, 0.0)) ** 2
    s2 = (ks * np.abs(ds)) ** 2
    h2 = n2 + s2
    on = (d1 > 0.0) & (h2 > 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        ke = np.where(on, kn * ks * h2 / (kn * s2 + ks * n2), kn)
        fmax = np.where(on, fn_max * fs_max * h2 / (fn_max * s2 + fs_max * n2), fn_max)
        d_e = fmax / ke
        d_max = np.maximum(2.0 * u_c / fmax * stretch, d_e)
        dmg = 1.0 - scale
        return np.where(on, d_max * d_e / (d_max - dmg * (d_max - d_e)) / np.where(on, d1, 1.0), np.inf)


@njit(cache=True)
def law_factors(kn, ks, fn_max, fs_max, dn, ds, param, u_col, t_stretch, t_scale, tooth, coh, lam):
    """:func:`law_factors_reference` compiled, for the contacts ``coh`` of the full arrays (``param[:, u_col]``
    U_c, ``t_scale[c, tooth[c]]`` the current tooth's scale), written into ``lam[coh]``; the same operations
    in the same order, contact by contact."""
    for k in range(coh.size):
        c = coh[k]
        d1, a_n, a_s, h2 = direction_terms(kn[c], ks[c], dn[c], ds[c])
        if not (d1 > 0.0 and h2 > 0.0):
            lam[c] = np.inf
            continue
        n2 = a_n * a_n
        s2 = a_s * a_s
        ke = kn[c] * ks[c] * h2 / (kn[c] * s2 + ks[c] * n2)
        fmax = fn_max[c] * fs_max[c] * h2 / (fn_max[c] * s2 + fs_max[c] * n2)
        d_e = fmax / ke
        d_u = 2.0 * param[c, u_col] / fmax * t_stretch[c]
        d_max = d_u if (d_u >= d_e or d_u != d_u) else d_e  # np.maximum: NaN propagates
        dmg = 1.0 - t_scale[c, tooth[c]]
        lam[c] = d_max * d_e / (d_max - dmg * (d_max - d_e)) / d1


@njit(cache=True)
def lost_load_paths(adj_ptr, adj_c, adj_o, intact, held, removed):
    """Particles [mask] that no longer take part in carrying load: not linked by intact bonds to any held
    particle (one with a prescribed degree of freedom), or hanging from the rest by a single bond (a
    bridge of the bond graph whose far side holds no support: a rigid-body mechanism, rotation about the
    bond's contact point). Held particles are merged into one root node; a depth-first search from it
    finds the bridges (Tarjan: low[v] > disc[parent v], parallel bonds told apart by their ids); the whole
    subtree below a bridge goes. Particles already ``removed`` are ignored."""
    n = held.size
    root = n
    disc = np.full(n + 1, -1, np.int64)
    low = np.zeros(n + 1, np.int64)
    par = np.full(n + 1, -1, np.int64)      # parent node
    pedge = np.full(n + 1, -1, np.int64)    # bond id of the tree edge to the parent
    order = np.empty(n + 1, np.int64)       # discovery order
    # the root's neighbours are those of every held particle: walk them through a list of held particles
    held_list = np.nonzero(held & ~removed)[0]
    stack_node = np.empty(n + 1, np.int64)
    stack_pos = np.empty(n + 1, np.int64)   # next adjacency position (for the root: index into held_list x)
    stack_sub = np.empty(n + 1, np.int64)   # for the root: position inside the current held particle's list
    t = 0
    disc[root] = 0
    low[root] = 0
    order[0] = root
    t = 1
    sp = 0
    stack_node[0] = root
    stack_pos[0] = 0
    stack_sub[0] = -1
    while sp >= 0:
        v = stack_node[sp]
        # next (bond, neighbour) of v
        c = -1
        w = -1
        if v == root:
            while stack_pos[sp] < held_list.size:
                h = held_list[stack_pos[sp]]
                if stack_sub[sp] < 0:
                    stack_sub[sp] = adj_ptr[h]
                if stack_sub[sp] < adj_ptr[h + 1]:
                    k = stack_sub[sp]
                    stack_sub[sp] = k + 1
                    c = adj_c[k]
                    w = adj_o[k]
                    break
                stack_pos[sp] += 1
                stack_sub[sp] = -1
        else:
            if stack_pos[sp] < adj_ptr[v + 1]:
                k = stack_pos[sp]
                stack_pos[sp] = k + 1
                c = adj_c[k]
                w = adj_o[k]
        if c < 0:  # v is done
            sp -= 1
            if sp >= 0:
                u = stack_node[sp]
                if low[v] < low[u]:
                    low[u] = low[v]
            continue
        if not intact[c] or removed[w]:
            continue
        if held[w]:
            w = root
        if w == v or c == pedge[v]:
            continue
        if disc[w] >= 0:
            if disc[w] < low[v]:
                low[v] = disc[w]
            continue
        disc[w] = t
        low[w] = t
        order[t] = w
        t += 1
        par[w] = v
        pedge[w] = c
        sp += 1
        stack_node[sp] = w
        stack_pos[sp] = adj_ptr[w]
        stack_sub[sp] = -1
    out = np.zeros(n, np.bool_)
    for k in range(1, t):
        v = order[k]
        u = par[v]
        if low[v] > disc[u] or (u != root and out[u]):
            out[v] = True
    for p in range(n):
        if not held[p] and not removed[p] and disc[p] < 0:
            out[p] = True
    return out


def lost_load_paths_reference(particles_n, i, j, intact, held, removed):
    """Brute-force form of :func:`lost_load_paths`: a particle goes when it is not linked to a held
    particle, or when some single intact bond, once cut, unlinks it (connected components, one bond at a
    time)."""
    import scipy.sparse as sps

    n = particles_n
    keep = intact & ~removed[i] & ~removed[j]

    def unlinked(mask):
        ii, jj = i[mask], j[mask]
        g = sps.coo_matrix((np.ones(ii.size), (ii, jj)), shape=(n + 1, n + 1))
        hh = np.nonzero(held & ~removed)[0]
        g2 = sps.coo_matrix((np.ones(hh.size), (hh, np.full(hh.size, n))), shape=(n + 1, n + 1))
        _, lab = connected_components(g + g2, directed=False)
        return (lab[:n] != lab[n]) & ~held & ~removed

    out = unlinked(keep)
    for c in np.nonzero(keep)[0]:
        m2 = keep.copy()
        m2[c] = False
        out |= unlinked(m2)
    return out


# ------------------------------------------------------------------------------------------- preconditioner
class ClosureCycle(RuntimeError):
    """No consistent set of contact states found: the energy descent of :meth:`SequentiallyLinear._solve_closed`
    stalls or runs out of ``max_closure_iterations`` steps (closure "stick": the switching cycles, all at
    once and one at a time); :meth:`SequentiallyLinear.run` ends the path there ("closure_cycle")."""


class ClosureNoOpening(RuntimeError):
    """With two load patterns, the consistent contact states of the load's minimum energy open the first
    pattern by <= 0 (no state at a unit positive load factor holds the ratio): the path ends there
    ("closure_no_opening")."""


class LowRankPreconditioner:
    """P^-1 = (M0 + U D U^T)^-1 by the Sherman-Morrison-Woodbury identity, M0 factorised once.

    M0 is the regularised stiffness at the last factorisation; each column u of U (a contact's B_n or B_s
    over the free unknowns, or a unit vector of a decoupled unknown) with weight d [N/m] is the change of
    that stiffness term since then (d < 0: a softened or broken contact). A column is named by its key
    (contact and direction, or unknown): a later change of the same term adds to its weight, with no new
    column, so a cohesive contact stepping down its teeth, or switching its closure state, keeps one column
    (and a weight back at 0 is no change). Z = M0^-1 U is kept (one solve per new column) with G = U^T Z
    (k x k); the capacitance C = I + D G is factorised when a weight or a column changes, and
    P^-1 r = y - Z C^-1 D (U^T y) with y = M0^-1 r (the identity (D^-1 + G)^-1 = (I + D G)^-1 D: no 1 / d):
    one solve and one k-column product per application. :meth:`solve_load` keeps M0^-1 b of the last
    ``LOADS`` load vectors b, so that a load met again since the factorisation (a load pattern whose
    loaded contacts did not change) costs the k-column product only.
    """

    LOADS = 2

    def __init__(self, fact, nf, capacity):
        self.fact = fact
        self.nf = nf
        self.capacity = int(capacity)
        self.z = np.empty((self.capacity, nf))
        self.uidx = np.full((self.capacity, 6), nf, np.int64)  # nf: the padding slot (value 0)
        self.uval = np.zeros((self.capacity, 6))
        self.g = np.zeros((self.capacity, self.capacity))
        self.w = np.zeros(self.capacity)
        self.slot = {}
        self.k = 0
        self._c_lu = None
        self._loads = []  # [(b, M0^-1 b), ...], the newest last

    def room(self, keys):
        """Whether the changes of these keys fit (the keys already held need no new column)."""
        return self.k + len(set(keys) - self.slot.keys()) <= self.capacity

    def add(self, changes):
        """Add the changes [(key, idx, val, d), ...]: d [N/m] more on the stiffness term of ``key``, whose column
        u has the entries val at the free unknowns idx (<= 6)."""
        self._c_lu = None
        for key, idx, val, d in changes:
            k = self.slot.get(key)
            if k is not None:
                self.w[k] += d
                continue
            k = self.k
            u = np.zeros(self.nf)
            u[idx] = val
            self.z[k] = self.fact.solve(u)
            self.uidx[k, :idx.size] = idx
            self.uval[k, :idx.size] = val
            # G[k, l] = u_k . z_l = u_l . z_k (M0 symmetric)
            cross = column_products(self.uidx, self.uval, k + 1, self.z[k])
            self.g[k, :k + 1] = cross
            self.g[:k + 1, k] = cross
            self.w[k] = d
            self.slot[key] = k
            self.k = k + 1

    def regular(self):
        """Factorise the capacitance C; False when it is singular to rounding (finite pivots above 1e-14 x the
        largest: else the corrected stiffness is singular, e.g. a mechanism's last contact opened, and the
        caller makes a new factorisation)."""
        k = self.k
        if k == 0 or self._c_lu is not None:
            return True
        import warnings

        import scipy.linalg as sla

        cap = self.w[:k, None] * self.g[:k, :k]
        cap[np.diag_indices(k)] += 1.0
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", sla.LinAlgWarning)
            lu = sla.lu_factor(cap, check_finite=False)
        piv = np.abs(np.diag(lu[0]))
        if not (np.all(np.isfinite(lu[0])) and piv.min() > 1e-14 * piv.max()):
            return False
        self._c_lu = lu
        return True

    def solve(self, r):
        """P^-1 r for r over the free unknowns."""
        return self._corrected(self.fact.solve(r))

    def solve_load(self, b):
        """P^-1 b as :meth:`solve`, with M0^-1 b taken from the kept loads when b equals one of them to the bit
        (the same arithmetic: the same result)."""
        for i, (b_kept, y) in enumerate(self._loads):
            if np.array_equal(b_kept, b):
                self._loads.append(self._loads.pop(i))
                return self._corrected(y)
        y = self.fact.solve(b)
        self._loads = self._loads[1 - self.LOADS:] + [(b.copy(), y)]
        return self._corrected(y)

    def _corrected(self, y):
        """P^-1 r from y = M0^-1 r."""
        k = self.k
        if k == 0:
            return y
        if self._c_lu is None and not self.regular():
            raise SingularSystemError("the low-rank correction's capacitance is singular")
        import scipy.linalg as sla

        uty = column_products(self.uidx, self.uval, k, y)
        w = sla.lu_solve(self._c_lu, self.w[:k] * uty, check_finite=False)
        return y - w @ self.z[:k]


@njit(cache=True)
def column_products(uidx, uval, k, y):
    """U^T y (k,) for the first k columns of U (entries uval at rows uidx; the row y.size is padding) and
    y (nf,)."""
    nf = y.size
    out = np.zeros(k)
    for l in range(k):
        for t in range(uidx.shape[1]):
            i = uidx[l, t]
            if i < nf:
                out[l] += uval[l, t] * y[i]
    return out


def intact_load_check(measure, stiffness_scale, why):
    """A ``monitor`` of :meth:`SequentiallyLinear.run` (it records nothing) that ends the run with a
    SingularSystemError at the first unit solution, the intact network's, when its measure is at most
    LOAD_STIFFNESS_TOL x stiffness_scale [N per unit load factor]: a network that the load pattern does not load
    (a crack that cuts the specimen, loading groups that no bond joins) has only the rounding's and the
    regularisation's stiffness, and its "events" would come at load factors of 1e7. why(value) -> what that
    means for the specimen (the error's text)."""
    seen = []

    def monitor(sol):
        if not seen:
            value = float(measure(sol))
            seen.append(value)
            if not value > LOAD_STIFFNESS_TOL * stiffness_scale:
                raise SingularSystemError(why(value))
        return {}

    return monitor


# ------------------------------------------------------------------------------------------- saved states
class EventStates:
    """Saved states (:class:`dem.states.States`, for ParaView) of a :meth:`SequentiallyLinear.run`: the peak, the
    end and, with ``every``, every that many events (0, every, 2 every, ...).

    The state of event k is the equilibrium point where that event happens: the unit solution of the network
    before it times lambda_k (positions x0 + lambda_k u, forces lambda_k f), with the damage and the broken
    contacts before it; its ``step`` is k and its ``record`` the envelope point just before the event (1 + 2 k
    along the run file's ``step``). The peak is the event of the largest force (the path's peak, the first of
    equal ones). The end is the envelope point after the last event: the network after it at that event's
    envelope factor D (step = the number of events, record 2 x that). A quasi-static run has no time: ``time``
    is NaN. A state's contacts are the bonds and cohesive contacts (the broken ones with damage 1 and
    ``broken`` 1: the crack) and the compression-only contacts that are closed; the contacts of a particle
    removed for a lost load path are left out unless an event broke them. The states only read the solver:
    a run computes the same numbers with or without them."""

    def __init__(self, every=None):
        from dem.states import check_every

        self.every = check_every(every)

    def start(self, solver):
        c = solver.bonds
        p = solver.p
        self._solver = solver
        self._i = np.minimum(c.i, c.j).astype(np.int64)
        self._j = np.maximum(c.i, c.j).astype(np.int64)
        self._law = c.law.copy()
        self._material = c.material.copy()
        self._broken = np.zeros(c.m, bool)
        self._seen = 0
        self._last = None
        self._best = self._before_best = None
        self._saved = {}
        self._particles = (p.r.copy(), p.material.copy(), p.x.copy(), p.y.copy(), p.theta.copy())

    def solved(self, u, fn, fs):
        """After every accepted unit solution (u: 3n, rotations scaled; fn, fs per contact [N per unit lambda])
        of the current network: the events since the last one are booked (broken contacts)."""
        sv = self._solver
        ev = sv._ev
        for k in range(self._seen, len(ev["dmg"])):
            if ev["dmg"][k] >= 1.0:
                self._broken[ev["c"][k]] = True
        self._seen = len(ev["dmg"])
        # u, fn, fs are new arrays at every solve; the solver's state arrays change in place
        self._last = (u, fn, fs, sv._sn.copy(), sv._ss.copy(), sv._intact.copy(), self._broken.copy(),
                      sv._removed.copy())

    def event(self, k, lam, force):
        """Event k at load factor lam with the path's force [N]: keep its state if it is the peak so far or an
        ``every``-th event."""
        raw = (k, 1 + 2 * k, lam, self._last)
        if self._best is None or force > self._best[0]:
            self._before_best, self._best = self._best, (force, raw)
        if self.every is not None and k % self.every == 0:
            self._saved[k] = raw

    def drop(self, k):
        """Event k is not part of the path (:meth:`SequentiallyLinear.run` ends before it)."""
        self._saved.pop(k, None)
        if self._best is not None and self._best[1][0] == k:
            self._best = self._before_best

    def finish(self, n_events, factor):
        """The States: the peak, the end (the last accepted network at the envelope factor ``factor``) and the
        every-th events, by step."""
        from dem.states import States

        by_step = {k: self._state(raw) for k, raw in self._saved.items()}
        end = self._state((n_events, 2 * n_events, factor, self._last))
        by_step[end.step] = end
        peak_step = end.step if self._best is None else self._best[1][0]
        if peak_step not in by_step:
            by_step[peak_step] = self._state(self._best[1])
        steps = sorted(by_step)
        r, material, x0, y0, theta0 = self._particles
        return States(r, material, x0, y0, theta0, [by_step[k] for k in steps],
                      np.array([k == peak_step for k in steps]), np.array([k == end.step for k in steps]))

    def _state(self, raw):
        from dem.states import CONTACT_FIELDS, State

        k, record, lam, (u, fn, fs, sn, ss, intact, broken, removed) = raw
        sv = self._solver
        uu = u.reshape(-1, 3)
        r, material, x0, y0, theta0 = self._particles
        uni = sv.unilateral
        touches_removed = removed[self._i] | removed[self._j]
        keep = np.nonzero(np.where(uni, sn > 0.0, intact | broken) & (~touches_removed | broken))[0]
        damage = np.where(broken, 1.0, np.where(sv.cohesive & intact, 1.0 - ss, 0.0))
        cols = {"i": self._i, "j": self._j, "law": self._law, "material": self._material, "fn": lam * fn,
                "fs": lam * fs, "damage": damage, "broken": broken}
        contacts = {name: np.asarray(cols[name][keep]).astype(CONTACT_FIELDS[name][0]) for name in CONTACT_FIELDS}
        order = np.lexsort((contacts["j"], contacts["i"]))
        return State(int(k), math.nan, int(record), x0 + lam * uu[:, 0], y0 + lam * uu[:, 1],
                     theta0 + lam * uu[:, 2] / sv.qs.l_ref, {name: v[order] for name, v in contacts.items()})


# ------------------------------------------------------------------------------------------- result
@dataclass
class RuptureResult:
    """One sequentially linear rupture run (module docstring). Arrays indexed by event k (one break each).

    load_factor: lambda_k [-]; force: lambda_k x measure(N_(k-1)) [N] (equilibrium path, just before the
    break); force_unit_before, force_unit_after: measure of the unit solution of N_(k-1), N_k [N per unit
    lambda]; envelope_factor: D_k [-]; envelope_force_before / _after: D_k x force_unit_before / _after [N];
    break_contact, break_i, break_j: the broken bond and its particles; break_x, break_y: contact point
    x_i + a_i n [m] (as the explicit solver's breaks); break_mode: BREAK_TENSION | BREAK_SHEAR;
    break_fn, break_fs: its forces at break [N]; energy_released: its spring energy at break [J];
    energy_unit_before / _after: W1(N_(k-1)), W1(N_k) [J per unit lambda^2]; work_unit_before:
    -1/2 sum_p u1_p . F1_p over the prescribed degrees of freedom of N_(k-1) (Clapeyron: = W1) [J];
    peak_force [N], peak_index; detached: particles removed (lost every load path), with the event they
    went at (-1: before the first); counters: n_solves (linear solves, closure repeats included),
    n_factorisations, cg_iterations, closure_iterations, closure_stalls (descents accepted at a stall: module
    docstring, "Closure"), n_floor_solves (solves at CG_RTOL_FLOOR), wall_s, cpu_s (process CPU time) [s];
    stopped_by: "stop_fraction" | "unloaded" | "max_events" | "max_load_factor" | "closure_cycle" |
    "closure_no_opening" (:class:`ClosureCycle`, :class:`ClosureNoOpening`: the path ends before the event
    whose contact states found no consistent set; why in stop_message, "" otherwise);
    event_damage: D of the event's contact after it (1: broken); mix_before /
    mix_after: the weight r of load pattern 1 in the unit solution of N_(k-1), N_k (0 without one);
    monitor_before / monitor_after: {name: per-event values} of ``run``'s monitor on the same solutions;
    states: the saved states (:class:`dem.states.States`) when ``run`` was given an :class:`EventStates`.
    """

    load_factor: np.ndarray
    force: np.ndarray
    force_unit_before: np.ndarray
    force_unit_after: np.ndarray
    envelope_factor: np.ndarray
    envelope_force_before: np.ndarray
    envelope_force_after: np.ndarray
    break_contact: np.ndarray
    break_i: np.ndarray
    break_j: np.ndarray
    break_x: np.ndarray
    break_y: np.ndarray
    break_mode: np.ndarray
    break_fn: np.ndarray
    break_fs: np.ndarray
    energy_released: np.ndarray
    energy_unit_before: np.ndarray
    energy_unit_after: np.ndarray
    work_unit_before: np.ndarray
    peak_force: float
    peak_index: int
    stopped_by: str
    detached_particles: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    detached_event: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    n_solves: int = 0
    n_factorisations: int = 0
    cg_iterations: int = 0
    closure_iterations: int = 0
    closure_stalls: int = 0
    n_floor_solves: int = 0
    wall_s: float = 0.0
    cpu_s: float = 0.0
    closure: str = "normal"
    event_damage: np.ndarray = field(default_factory=lambda: np.zeros(0))
    mix_before: np.ndarray = field(default_factory=lambda: np.zeros(0))
    mix_after: np.ndarray = field(default_factory=lambda: np.zeros(0))
    monitor_before: dict = field(default_factory=dict)
    monitor_after: dict = field(default_factory=dict)
    stop_message: str = ""
    states: object = None

    @property
    def is_break(self) -> np.ndarray:
        """Events that broke their contact (every bond event; a cohesive contact's last tooth)."""
        return self.event_damage >= 1.0

    @property
    def n_events(self) -> int:
        return int(self.load_factor.size)

    def counters(self) -> dict:
        """The solver's counts, as every quasi-static run file writes them (attributes ``n_<name>``)."""
        return {"events": self.n_events, "solves": int(self.n_solves), "factorisations": int(self.n_factorisations),
                "cg_iterations": int(self.cg_iterations), "closure_iterations": int(self.closure_iterations),
                "closure_stalls": int(self.closure_stalls), "floor_solves": int(self.n_floor_solves),
                "detached": int(self.detached_particles.size)}

    def envelope(self):
        """(factor D [-], force [N]) polyline of the displacement-controlled envelope from the origin:
        each event adds (D_k, D_k R1(N_(k-1))) then the drop to (D_k, D_k R1(N_k))."""
        d = np.concatenate([[0.0], np.repeat(self.envelope_factor, 2)])
        f = np.concatenate([[0.0], np.column_stack([self.envelope_force_before,
                                                    self.envelope_force_after]).ravel()])
        return d, f

    def path(self):
        """(lambda_k [-], force [N]) of the equilibrium path: the state just before each break."""
        return self.load_factor, self.force

    def energy_drop(self, envelope=False):
        """Energy [J] the network loses at each break at fixed load factor (lambda_k, or D_k)."""
        lam = self.envelope_factor if envelope else self.load_factor
        return lam**2 * (self.energy_unit_before - self.energy_unit_after)

    def breaks(self) -> dict:
        """The breaks in the explicit solver's format (``Simulation.breaks``), event number for step
        (cohesive contacts: the event of their last tooth)."""
        k = np.nonzero(self.is_break)[0] if self.event_damage.size else np.arange(self.n_events)
        return {"contact_i": self.break_i[k].tolist(), "contact_j": self.break_j[k].tolist(),
                "step": k.tolist(),
                "mode": ["tension" if m == BREAK_TENSION else "shear" for m in self.break_mode[k]],
                "x": self.break_x[k].tolist(), "y": self.break_y[k].tolist()}


# ------------------------------------------------------------------------------------------- solver
class SequentiallyLinear:
    """Sequentially linear rupture solver of a brittle bonded packing (module docstring).

    particles, contacts: the stress-free bonded state (every contact law BOND, fn = fs = 0);
    closure: "normal" | "stick" | "none" (broken contacts in compression); refactor_iters: CG iterations
    of one solve beyond which a new factorisation is made; max_columns: changed stiffness terms (columns of
    the low-rank correction: a contact's normal and shear terms, a decoupled unknown) kept before a new
    factorisation (more columns make every application's k-column product dearer than the factorisations
    they save); cg_rtol: relative residual of the solves; regularisation: of the preconditioner's
    factorisation, x the mean diagonal (module docstring); l_ref: as
    :class:`dem.solver.implicit.QuasiStaticSolver`; max_closure_iterations: repeats of a solve (Newton steps
    of the closure) while contacts change state (more ends the path, "closure_cycle");
    n_teeth: saw-tooth teeth of a cohesive contact; tooth_criterion: when a cohesive contact reaches the
    peak of its tooth i (teeth designed for the direction of the first unit solution, k_e0): "energy"
    (default) when the energy of its undamaged springs Y = (kn delta_n+^2 + ks delta_s^2) / 2 reaches
    k_e0 delta_i^2 / 2, so that every drop releases exactly the tooth's designed energy and a broken
    contact exactly U_c whatever its direction did; "displacement" when its displacement along the
    current force direction (eq 4.8) reaches delta_i. Both are the saw-tooth of the law at the design
    direction. "law" (for ``tooth_peaks = "line"``): the teeth are damage levels D_i = 1 - scale_i, and a
    contact steps from D_i to D_(i+1) when the bilinear law at its *current* direction (eq 4.7-4.14, its
    delta_max stretched by the teeth's delta_u / delta_max) would damage it beyond D_i: the explicit
    force loop's loading condition at discrete levels. At the design direction it is the line saw-tooth
    (a broken contact released U_c); when the direction turns, the peaks follow the law's k_e, f_max
    there and the released energy, sum Y dD, is the explicit solver's account (not U_c exactly);
    tooth_peaks: where the teeth's peaks lie (:data:`dem.laws.sawtooth.PEAKS`).

    Boundary groups as the implicit solver's: :meth:`add_group`, :meth:`prescribe` (the values are the unit
    load pattern, lambda = 1), :meth:`fix`. Then :meth:`run`.
    """

    def __init__(self, particles: Particles, contacts: Contacts, *, closure="normal", refactor_iters=8,
                 max_columns=80, cg_rtol=CG_RTOL, l_ref=None, max_closure_iterations=50, n_teeth=32,
                 tooth_criterion="energy", tooth_peaks="band", regularisation=REGULARISATION):
        if closure not in CLOSURES:
            raise ConfigError(f"closure = {closure!r}; allowed: {', '.join(CLOSURES)}")
        if tooth_criterion not in TOOTH_CRITERIA:
            raise ConfigError(f"tooth_criterion = {tooth_criterion!r}; allowed: {', '.join(TOOTH_CRITERIA)}")
        self.tooth_criterion = tooth_criterion
        bad = (contacts.law != BOND) & (contacts.law != COHESIVE) & (contacts.law != LINEAR)
        if bad.any():
            law = int(contacts.law[np.nonzero(bad)[0][0]])
            raise ConfigError(f"contacts: law {LAW_NAMES.get(law, law)!r} on {int(bad.sum())} contact(s); the "
                              f"sequentially linear solver supports brittle bonds (law 'bond'), the cohesive "
                              f"law by saw-tooth (law 'cohesive') and frictionless compression-only contacts "
                              f"(law 'linear', mu = 0); the explicit solver (dem.solver.explicit) supports every "
                              f"law")
        #: compression-only frictionless contacts (law LINEAR): a normal spring kn while closed
        self.unilateral = contacts.law == LINEAR
        if np.any(contacts.mu[self.unilateral] > 0):
            raise ConfigError(f"contacts: {int(np.count_nonzero(contacts.mu[self.unilateral] > 0))} contact(s) of "
                              f"law 'linear' with friction mu > 0; the sequentially linear solver supports "
                              f"frictionless compression-only contacts (mu = 0); the explicit solver "
                              f"(dem.solver.explicit) supports Coulomb friction")
        self.cohesive = contacts.law == COHESIVE
        if self.cohesive.any():
            if not np.all(contacts.param[self.cohesive, cohesive_law.U_C] > 0):
                raise ConfigError("contacts: cohesive contacts need U_c = param[:, U_C] > 0 J")
            if np.any(contacts.damage[self.cohesive] != 0):
                raise ConfigError("contacts: cohesive contacts must start undamaged (damage = 0)")
            sawtooth.teeth(1.0, 1.0, 1.0, n_teeth, tooth_peaks)  # validates n_teeth and tooth_peaks
        self.tooth_peaks = tooth_peaks
        self.n_teeth = int(n_teeth)
        if np.any(contacts.fn != 0) or np.any(contacts.fs != 0):
            raise ConfigError("contacts: fn, fs must be 0 N (a stress-free bonded state) for the sequentially "
                              "linear solver")
        held_by = ~self.unilateral
        if not (np.all(contacts.fn_max[held_by] > 0) and np.all(contacts.fs_max[held_by] > 0)):
            raise ConfigError("contacts: fn_max and fs_max must be > 0 N")
        if int(refactor_iters) < 1:
            raise ConfigError(f"refactor_iters = {refactor_iters!r}; it must be >= 1")
        if int(max_columns) < 2:
            raise ConfigError(f"max_columns = {max_columns!r}; it must be >= 2")
        if not (isinstance(regularisation, (int, float)) and 0 < regularisation < 1):
            raise ConfigError(f"regularisation = {regularisation!r}; allowed: 0 < regularisation < 1")
        self.regularisation = float(regularisation)
        self.p = particles
        self.bonds = contacts
        self.m = contacts.m
        self.closure = closure
        self.qs = QuasiStaticSolver(particles, contacts, l_ref=l_ref, refactor_iters=refactor_iters,
                                    cg_rtol=cg_rtol, lu_solve="block")
        self.refactor_iters = int(refactor_iters)
        self.max_columns = int(max_columns)
        self.cg_rtol = float(cg_rtol)
        self.max_closure_iterations = int(max_closure_iterations)
        self.groups = self.qs.groups
        n = particles.n
        self._value1 = None  # (n, 3) the second load pattern's prescribed values (prescribe(..., pattern=1))
        # particle -> bond adjacency (CSR) for the searches of lost load paths
        ci, cj = contacts.i, contacts.j
        ends = np.concatenate([ci, cj])
        other = np.concatenate([cj, ci])
        cid = np.concatenate([np.arange(self.m), np.arange(self.m)])
        order = np.argsort(ends, kind="stable")
        self._adj_ptr = np.searchsorted(ends[order], np.arange(n + 1)).astype(np.int64)
        self._adj_c = cid[order].astype(np.int64)
        self._adj_o = other[order].astype(np.int64)

    # boundary conditions (the unit load pattern)
    def add_group(self, name, index):
        return self.qs.add_group(name, index)

    def prescribe(self, name, ux=None, uy=None, rotation=None, *, pattern=0):
        """Prescribe components of a group at lambda = 1 [m, m, rad] (0 holds them). ``pattern=1`` gives
        the values of a second load pattern on components already prescribed (by pattern 0, whose other
        prescribed components are 0 in pattern 1); :meth:`run`'s ``mix`` then sets its weight at every
        solve (a load ratio held exactly)."""
        if pattern == 0:
            self.qs.prescribe(name, ux, uy, rotation)
            return
        if pattern != 1:
            raise ConfigError(f"pattern = {pattern!r}; allowed: 0, 1")
        idx = self.qs.groups.get(name)
        if idx is None:
            raise ConfigError(f"no boundary group {name!r}; groups: {sorted(self.qs.groups)}")
        if self._value1 is None:
            self._value1 = np.zeros((self.p.n, 3))
        for comp, v in enumerate((ux, uy, rotation)):
            if v is None:
                continue
            if not np.all(self.qs.dof_mode[idx, comp] != 0):
                raise ConfigError(f"group {name!r}: pattern 1 prescribes a component that pattern 0 leaves free "
                                  f"(prescribe it in pattern 0 first, e.g. with 0)")
            if not math.isfinite(v):
                raise ConfigError(f"group {name!r}: prescribed value {v!r} must be finite")
            self._value1[idx, comp] = float(v)

    def fix(self, name, x=True, y=True, rotation=True):
        self.qs.fix(name, x, y, rotation)

    # ------------------------------------------------------------------ set-up
    def _setup(self):
        qs = self.qs
        n = self.p.n
        deg = np.bincount(self.bonds.i, minlength=n) + np.bincount(self.bonds.j, minlength=n)
        lone = np.nonzero(deg == 0)[0]
        if lone.size:  # particles without any bond carry nothing: hold them (no effect on the others)
            qs.add_group("_unbonded", lone)
            qs.fix("_unbonded")
        mode = qs.dof_mode.ravel()
        if not np.any(mode != 0):
            raise ConfigError("no prescribed degree of freedom: the load pattern is prescribed displacements "
                              "of boundary groups (prescribe / fix)")
        if not np.any(qs.dof_value != 0):
            raise ConfigError("every prescribed value is 0: the unit load pattern moves nothing")
        _, free, keep, inv, indices, indptr, nf, pos = qs.free_pattern(mode)
        col = np.repeat(np.arange(nf), np.diff(indptr))
        self._diag_pos = np.full(nf, -1, np.int64)
        on_diag = np.nonzero(indices == col)[0]
        self._diag_pos[col[on_diag]] = on_diag
        if np.any(self._diag_pos < 0):
            raise ConfigError("a free degree of freedom has no stiffness entry (a particle without contacts)")
        self._free = free
        self._nf = nf
        self._indices = indices
        self._indptr = indptr
        self._pos = pos
        self._held = (qs.dof_mode != 0).any(axis=1)
        dof_of = np.full(3 * n, -1, np.int64)
        dof_of[free] = np.arange(nf)
        self._dof_of = dof_of.reshape(n, 3)
        self._free_dofs = dof_of[qs.contact_dofs]            # (m, 6) free index of each contact dof, -1 prescribed
        pres = np.nonzero(mode != 0)[0]

        def pattern(values):
            u = np.zeros(3 * n)
            val = values.copy()
            val[:, 2] *= qs.l_ref
            u[pres] = val.ravel()[pres]
            return u

        self._u_pres = pattern(qs.dof_value)
        self._u_pres1 = pattern(self._value1) if self._value1 is not None else None
        # contacts that see a non-zero prescribed value: the only ones in the right-hand side
        seen = self._u_pres if self._u_pres1 is None else np.abs(self._u_pres) + np.abs(self._u_pres1)
        self._loaded = np.nonzero(np.any(seen[qs.contact_dofs] != 0.0, axis=1))[0]

    # ------------------------------------------------------------------ stiffness
    def _assemble(self):
        qs = self.qs
        data = scatter_stiffness(self._pos, self._sn * qs.c.kn, self._ss * qs.ks_eff, qs.Pn, qs.Ps,
                                 self._indices.size)
        idx = np.nonzero(self._removed)[0]
        d = self._dof_of[idx].ravel()
        d = d[d >= 0]
        data[self._diag_pos[d]] += self._unit
        return data

    def _matrix(self, data):
        return sp.csc_matrix((data, self._indices, self._indptr), shape=(self._nf, self._nf))

    def _set_scale(self, c, sn, ss):
        """Set contact c's normal and shear stiffness scales; updates K_ff in place and books the change
        for the low-rank preconditioner."""
        dn = sn - self._sn[c]
        ds = ss - self._ss[c]
        if dn == 0.0 and ds == 0.0:
            return
        qs = self.qs
        add_contact_block(self._data, self._pos[c], dn * qs.c.kn[c], ds * qs.ks_eff[c], qs.Pn[c], qs.Ps[c])
        self._sn[c] = sn
        self._ss[c] = ss
        fd = self._free_dofs[c]
        keep = fd >= 0
        if dn != 0.0:
            self._pending.append((("n", int(c)), fd[keep], qs.Bn[c][keep], dn * qs.c.kn[c]))
        if ds != 0.0 and qs.ks_eff[c] > 0:
            self._pending.append((("s", int(c)), fd[keep], qs.Bs[c][keep], ds * qs.ks_eff[c]))

    def _remove_particles(self, idx, event):
        """Switch off every contact of the particles idx and decouple their free dofs (module docstring)."""
        idx = np.asarray(idx, np.int64)
        idx = idx[~self._removed[idx]]
        if idx.size == 0:
            return
        for p in idx:
            for k in range(self._adj_ptr[p], self._adj_ptr[p + 1]):
                c = self._adj_c[k]
                self._set_scale(c, 0.0, 0.0)
                self._intact[c] = False
        self._removed[idx] = True
        d = self._dof_of[idx].ravel()
        d = d[d >= 0]
        self._data[self._diag_pos[d]] += self._unit
        for q in d:
            self._pending.append((("dof", int(q)), np.array([q]), np.array([1.0]), self._unit))
        self._detached.extend(idx.tolist())
        self._detached_event.extend([event] * idx.size)

    def _lost(self, event):
        """Remove the particles that lost their load path (:func:`lost_load_paths`); a closed
        compression-only contact (a plate pushing on the specimen) is a load path too."""
        paths = self._intact | (self.unilateral & (self._sn > 0))
        out = lost_load_paths(self._adj_ptr, self._adj_c, self._adj_o, paths, self._held, self._removed)
        if out.any():
            self._remove_particles(np.nonzero(out)[0], event)

    # ------------------------------------------------------------------ solves
    def _factorise(self):
        """Factorise K_ff + regularisation x (mean diagonal) x I, the preconditioner (module docstring)."""
        self._data[:] = self._assemble()  # a fresh sum: no drift of the in-place updates
        reg = self._data.copy()
        reg[self._diag_pos] += self.regularisation * self._unit
        k_reg = self._matrix(reg)
        try:
            fact = BlockLDL.factorise(self.qs.block_pattern(k_reg), k_reg)
        except RuntimeError as e:  # SuperLU: "Factor is exactly singular"
            raise SingularSystemError(f"singular stiffness: {e}") from None
        if fact is None:  # SuperLU's order split a particle's block: the implicit solver's own path
            fact = self.qs.factorise(k_reg)
        elif not np.all(np.isfinite(fact.pivots) & (fact.pivots > 0)):
            raise SingularSystemError("the regularised stiffness has a non-positive or non-finite pivot")
        self._prec = LowRankPreconditioner(fact, self._nf, self.max_columns)
        self._pending = []
        self._k_norm = _norm1(self._matrix(self._data))
        self.n_factorisations += 1

    def _rhs(self, u_pres):
        """-(K u_p) over the free unknowns: the load of the prescribed displacements u_pres (3n, rotations
        scaled), from the contacts they touch."""
        qs = self.qs
        c = self._loaded
        ue = u_pres[qs.contact_dofs[c]]
        gn = self._sn[c] * qs.c.kn[c] * np.einsum("mk,mk->m", qs.Bn[c], ue)
        gs = self._ss[c] * qs.ks_eff[c] * np.einsum("mk,mk->m", qs.Bs[c], ue)
        loc = qs.Bn[c] * gn[:, None] + qs.Bs[c] * gs[:, None]
        f = np.bincount(qs.contact_dofs[c].ravel(), loc.ravel(), minlength=qs.ndof)
        return -f[self._free]

    def _linear_solve(self, x0, u_pres):
        """u (3n, rotations scaled) of the prescribed displacements u_pres: CG on K_ff preconditioned by the
        kept factorisation corrected by the changes since (:class:`LowRankPreconditioner`); a new
        factorisation when the corrections fill up or CG needs more than refactor_iters iterations."""
        rhs = self._rhs(u_pres)
        bnorm = math.sqrt(float(np.add.reduce(rhs * rhs)))
        tol = self.cg_rtol * bnorm
        k_ff = self._matrix(self._data)

        def cg(tol, maxiter):  # from P^-1 rhs
            u, it = pcg(k_ff.dot, self._prec.solve, rhs, self._prec.solve_load(rhs), tol, maxiter)
            self.cg_iterations += it
            return u

        u_f = None
        if bnorm == 0.0:
            u_f = np.zeros_like(rhs)
        elif self._prec is not None and self._prec.room([p[0] for p in self._pending]):
            self._prec.add(self._pending)
            self._pending = []
            if self._prec.regular():  # else a new factorisation
                u_f = cg(tol, self.refactor_iters)
        if u_f is None:
            self._factorise()
            maxiter = max(4 * self.refactor_iters, 50)
            u_f = cg(tol, maxiter)
            if u_f is None and self.cg_rtol < CG_RTOL_FLOOR:  # at the rounding floor of an ill-conditioned K_ff
                u_f = cg(CG_RTOL_FLOOR * bnorm, maxiter)
                self.n_floor_solves += 1
            if u_f is None:
                raise SingularSystemError(
                    f"conjugate gradients do not converge in {maxiter} iterations on a fresh factorisation "
                    f"after {len(self._ev['lam'])} break(s) (an ill-conditioned or singular stiffness)")
        self.n_solves += 1
        res = np.linalg.norm(k_ff @ u_f - rhs)
        ref = np.linalg.norm(rhs) + self._k_norm * np.linalg.norm(u_f)
        if not np.all(np.isfinite(u_f)) or res > RESIDUAL_TOL * max(ref, 1e-300):
            raise SingularSystemError(f"singular or ill-conditioned stiffness after {len(self._ev['lam'])} "
                                      f"break(s): relative residual {res / max(ref, 1e-300):.2e} > "
                                      f"{RESIDUAL_TOL:g}")
        u = u_pres.copy()
        u[self._free] = u_f
        return u, u_f

    def _contact_terms(self, u):
        """(dn, ds, fn, fs) of every bond for the displacement u (3n, rotations scaled) [m, m, N, N]."""
        qs = self.qs
        dn = np.empty(self.m)
        ds = np.empty(self.m)
        relative_displacements(qs.contact_dofs, qs.Bn, qs.Bs, u, dn, ds)
        return dn, ds, self._sn * qs.c.kn * dn, self._ss * qs.ks_eff * ds

    def _solve_closed(self, x0):
        """The unit solution of the current network with every compression-only, broken (closure) and damaged
        cohesive contact in the state the sign of its delta_n asks for: (u, u_f, dn, ds, fn, fs).

        The minimiser of the network's convex, piecewise quadratic energy over the displacements that meet the
        load (module docstring, "Closure"), by a semismooth Newton iteration with a monotone energy decrease:
        the states are those of the signs at the current iterate u_a; the Newton point u_b is the solution of
        the linear problem of those states (two solves with a second load pattern, then the 2 x 2 problem of
        the weights on the line of fixed normal load); u_b is accepted when no contact state disagrees with it
        (beyond SWITCH_TOL); else u_a moves to u_b when that lowers the energy by Armijo's 1e-4 x the slope,
        or to the exact minimiser of the energy on the segment's line (a convex piecewise quadratic in the
        step, its kinks where a contact's delta_n changes sign). A full step that lowers the energy by less
        than STALL_RTOL x the energy is the minimum to rounding: u_b is accepted (``closure_stalls``). With a
        second load pattern, the accepted solution is u0 + r u1 with r = mix(sol0, sol1) of the final states
        (the ratio exact to rounding). closure "stick" keeps the switching of :meth:`_solve_switching`."""
        if self.closure == "stick":
            return self._solve_switching(x0)
        ua = dna = dsa = None
        if self._normal is not None:  # the last accepted weights, on the line of fixed normal load
            x = np.array([1.0, self._r])
            w = float(self._normal @ x)
            self._xa = x * (self._w0 / w) if w != 0.0 else self._w0 * self._normal
        for it in range(self.max_closure_iterations + 1):
            ub, xb, u0f, sol = self._state_solve()
            if sol is not None:
                return sol
            dnb, dsb, _, _ = self._contact_terms(ub)
            if not self._switches(dnb / abs(xb[0]) if xb[0] != 0.0 else dnb):
                # consistent states whose mix solution was not (r not finite, or rounding at SWITCH_TOL)
                if not xb[0] > 0.0:  # the unit opening has none (delta_h <= 0 at a positive load)
                    raise ClosureNoOpening(f"closure: the minimum-energy state of the load has no opening "
                                           f"(weight of pattern 0: {xb[0]!r}) after {len(self._ev['lam'])} "
                                           f"event(s)")
                return self._accept(ub, xb)
            self.closure_iterations += 1
            if ua is None:
                ua, xa, dna, dsa = ub, xb, dnb, dsb
            else:
                t = self._step(dna, dsa, dnb, dsb)
                if t == 1.0 and xb[0] > 0.0:
                    e_a = self._closure_energy(dna, dsa)
                    if self._closure_energy(dnb, dsb) >= e_a - STALL_RTOL * abs(e_a):
                        self.closure_stalls += 1
                        return self._accept(ub, xb)
                ua = ua + t * (ub - ua)
                xa = xa + t * (xb - xa)
                dna = dna + t * (dnb - dna)
                dsa = dsa + t * (dsb - dsa)
            self._xa = xa
            for _, c, sn, ss in self._switches(dna, tol=0.0):
                self._set_scale(c, sn, ss)
        raise ClosureCycle(f"closure: the contact states still change after {self.max_closure_iterations} "
                           f"Newton steps of decreasing energy ({len(self._ev['lam'])} event(s))")

    def _accept(self, ub, xb):
        """The unit solution (u, u_f, dn, ds, fn, fs) of a Newton point ub with pattern weights xb (one pattern:
        xb = (1,); two: the weight of pattern 1 per unit of pattern 0 is kept as the mix, ``_r``)."""
        u = ub / xb[0]
        if xb.size > 1:
            self._r = float(xb[1] / xb[0])
        return (u, u[self._free]) + self._contact_terms(u)

    def _state_solve(self):
        """The Newton point of the current contact states: (u_b [3n], x_b (weights of the patterns), u_f, sol)
        where sol is the accepted (u, u_f, dn, ds, fn, fs) when the states are consistent with it, else None.
        One pattern: u_b = u0 (x_b = (1,)). Two: u_b = x0 u0 + x1 u1 minimises the energy
        1/2 x . G x (G_ij = sum_c f_c(u_i) . delta_c(u_j), the Schur complement on the patterns) on the line
        n . x = w0 fixed at the first solve of the run (n: the direction of the generalised reactions G x of
        its mix solution x = (1, r), w0 = n . (1, r)): along that line the energy is stationary exactly where
        the reactions are parallel to n, the load ratio that mix holds."""
        u0, u0f = self._linear_solve(None, self._u_pres)
        if self._u_pres1 is None:
            dn, ds, fn, fs = self._contact_terms(u0)
            sol = None if self._switches(dn) else (u0, u0f, dn, ds, fn, fs)
            return u0, np.ones(1), u0f, sol
        u1, _ = self._linear_solve(None, self._u_pres1)
        t0 = self._contact_terms(u0)
        t1 = self._contact_terms(u1)
        r = float(self._mix(self._solution(u0, *t0), self._solution(u1, *t1)))
        g01 = float(np.add.reduce(t0[2] * t1[0] + t0[3] * t1[1]))
        g = np.array([[float(np.add.reduce(t0[2] * t0[0] + t0[3] * t0[1])), g01],
                      [g01, float(np.add.reduce(t1[2] * t1[0] + t1[3] * t1[1]))]])
        if self._normal is None:
            if not math.isfinite(r):
                raise SingularSystemError(f"mix: the weight of load pattern 1 is {r!r} (the two patterns "
                                          f"cannot hold the constraint on this network)")
            p = g @ np.array([1.0, r])
            self._normal = p / np.linalg.norm(p)
            self._w0 = float(self._normal @ np.array([1.0, r]))
            self._xa = np.array([1.0, r])
        sol = None
        if math.isfinite(r):
            u = u0 + r * u1
            dn, ds, fn, fs = self._contact_terms(u)
            if not self._switches(dn):
                self._r = r
                sol = (u, u[self._free], dn, ds, fn, fs)
        n = self._normal
        tau = np.array([-n[1], n[0]])
        gtt = float(tau @ g @ tau)
        s = -self._w0 * float(tau @ g @ n) / gtt if gtt > 1e-14 * max(float(np.trace(g)), 1e-300) else \
            float(tau @ self._xa)  # a free tangential motion of these states: stay where the iterate is
        x = self._w0 * n + s * tau
        return x[0] * u0 + x[1] * u1, x, u0f, sol

    def _step(self, dna, dsa, dnb, dsb):
        """Step t along u_a + t (u_b - u_a) (contact displacements at both ends): 1 when it lowers the energy by
        1e-4 x the slope at t = 0 (Armijo), else the exact minimiser of the energy on the line.

        u_b minimises the quadratic energy Q of the states at u_a, whose gradient there is the energy's, so
        the slope at t = 0 is -(u_b - u_a) . H (u_b - u_a) (H: Q's Hessian): a sum of positive terms, exact
        where the difference of the contacts' large forces at u_a would round; the slope is then continuous,
        piecewise linear and non-decreasing in t, with kinks where a contact's delta_n changes sign."""
        qs = self.qs
        kn = qs.c.kn
        sw, k_closed, k_open = self._switching()
        fixed = np.ones(self.m, bool)
        fixed[sw] = False
        ddn = dnb - dna
        dds = dsb - dsa
        kfix = np.where(fixed, self._sn * kn, 0.0)
        kss = self._ss * qs.ks_eff
        b = float(np.add.reduce(kfix * ddn * ddn + kss * dds * dds))
        d0, dd = dna[sw], ddn[sw]
        a = -(b + float(np.add.reduce(np.where(d0 < 0.0, k_closed, k_open) * dd * dd)))
        closed = (d0 < 0.0) | ((d0 == 0.0) & (dd < 0.0))  # the states just after t = 0
        k0 = np.where(closed, k_closed, k_open)
        b += float(np.add.reduce(k0 * dd * dd))
        if not a < 0.0:
            raise ClosureCycle(f"closure: the Newton point of the contact states is the current iterate, yet "
                               f"inconsistent, after {len(self._ev['lam'])} event(s)")
        cross = d0 * dd < 0.0
        tk = -d0[cross] / dd[cross]
        order = np.argsort(tk, kind="stable")
        tk = tk[order]
        dk = (np.where(closed, k_open, k_closed) - k0)[cross][order]
        a_j = np.concatenate([[a], a + np.cumsum(dk * (d0[cross] * dd[cross])[order])])  # slope a_j + b_j t
        b_j = np.concatenate([[b], b + np.cumsum(dk * (dd[cross] * dd[cross])[order])])  # on [t_j, t_(j+1)]
        t_lo = np.concatenate([[0.0], tk])
        t_hi = np.minimum(np.concatenate([tk, [np.inf]]), 1.0)
        on = t_lo < 1.0
        drop = float(np.add.reduce((a_j * (t_hi - t_lo) + 0.5 * b_j * (t_hi * t_hi - t_lo * t_lo))[on]))
        if drop <= 1e-4 * a:
            return 1.0
        right = a_j[:-1] + b_j[:-1] * tk  # the slope at each kink, from the interval before it
        k = int(np.argmax(right >= 0.0)) if np.any(right >= 0.0) else tk.size
        if not b_j[k] > 0.0:
            raise ClosureCycle(f"closure: the energy is unbounded along the Newton direction after "
                               f"{len(self._ev['lam'])} event(s)")
        return -a_j[k] / b_j[k]

    def _closure_energy(self, dn, ds):
        """The network's energy at the contact displacements (dn, ds) [J at the iterate's load]: each switching
        contact at the stiffness of its sign of delta_n (:meth:`_switching`), the others at their current one."""
        qs = self.qs
        k = self._sn * qs.c.kn
        sw, k_closed, k_open = self._switching()
        k[sw] = np.where(dn[sw] < 0.0, k_closed, k_open)
        return 0.5 * float(np.add.reduce(k * dn * dn + self._ss * qs.ks_eff * ds * ds))

    def _switching(self):
        """The contacts whose normal stiffness follows the sign of delta_n, with that stiffness closed and open
        [N/m]: compression-only contacts (kn, 0), broken ones under closure "normal" (kn, 0) and damaged
        cohesive ones (kn, (1 - D) kn); contacts of removed particles carry nothing."""
        b = self.bonds
        live = ~self._removed[b.i] & ~self._removed[b.j]
        kn = self.qs.c.kn
        uni = self.unilateral & live
        if self.closure == "normal":
            uni = uni | (~self._intact & live)
        dmg = self._intact & live & (self._ss < 1.0) & self.cohesive
        sw = np.nonzero(uni | dmg)[0]
        return sw, kn[sw], np.where(dmg[sw], self._ss[sw] * kn[sw], 0.0)

    def _solve_switching(self, x0):
        """closure "stick": solve, switching broken and compression-only contacts on in compression / off in
        tension until none changes (a closed contact's shear spring switches with its normal state: no convex
        energy to descend, module docstring). With a second load pattern, the solution is u0 + r u1,
        r = mix(sol0, sol1) at every solve (the weight of the current network: the state whose contacts are
        switched). All the contacts that want a change switch at once, unless that state of the switched
        contacts was met before (a cycle) or the new state gives no finite r (e.g. every plate contact open):
        then only the largest violation (|kn delta_n|) switches, from the state before."""
        seen = set()
        single = set()  # states met again while switching one contact at a time
        last = None  # [(c, sn, ss) before, ...], [(violation, c, sn, ss) applied, ...] of the last switch
        for it in range(self.max_closure_iterations + 1):
            u, u_f = self._linear_solve(x0, self._u_pres)
            x0 = u_f
            if self._u_pres1 is not None:
                u1, _ = self._linear_solve(None, self._u_pres1)
                r = float(self._mix(self._solution(u, *self._contact_terms(u)),
                                    self._solution(u1, *self._contact_terms(u1))))
                if not math.isfinite(r):
                    if last is None or len(last[1]) <= 1:
                        raise SingularSystemError(f"mix: the weight of load pattern 1 is {r!r} (the two patterns "
                                                  f"cannot hold the constraint on this network)")
                    for c, sn, ss in last[0]:
                        self._set_scale(c, sn, ss)
                    worst = last[1][0]
                    last = ([(worst[1], self._sn[worst[1]], self._ss[worst[1]])], [worst])
                    self._set_scale(worst[1], worst[2], worst[3])
                    self.closure_iterations += 1
                    continue
                self._r = r
                u = u + r * u1
            dn, ds, fn, fs = self._contact_terms(u)
            switches = self._switches(dn)
            if not switches:
                return u, u_f, dn, ds, fn, fs
            self.closure_iterations += 1
            key = (self._sn > 0).tobytes()
            if key in seen:
                if key in single:
                    raise ClosureCycle(f"closure: the switched contacts cycle (one at a time too) after "
                                       f"{len(self._ev['lam'])} event(s)")
                single.add(key)
                switches = switches[:1]
            seen.add(key)
            last = ([(c, self._sn[c], self._ss[c]) for _, c, _, _ in switches], switches)
            for _, c, sn, ss in switches:
                self._set_scale(c, sn, ss)
        raise ClosureCycle(f"closure of broken contacts: the set of closed contacts still changes after "
                           f"{self.max_closure_iterations} repeats of the solve")

    def _switches(self, dn, tol=None):
        """[(violation |kn delta_n| [N], contact, sn, ss), ...], largest first: the compression-only,
        broken (closure) and damaged cohesive contacts whose state disagrees with the sign of delta_n, by more
        than tol (default SWITCH_TOL x the largest contact force of the first solve: a state at rounding level
        stays)."""
        b = self.bonds
        live = ~self._removed[b.i] & ~self._removed[b.j]
        closed = dn < 0.0
        uni = np.nonzero(self.unilateral & live & (closed != (self._sn > 0)))[0]
        out = [(c, 1.0 if closed[c] else 0.0, 0.0) for c in uni]
        if self.closure != "none":
            broken = ~self._intact & live & ~self.unilateral
            shear = 1.0 if self.closure == "stick" else 0.0
            for c in np.nonzero(broken & (closed != (self._sn > 0)))[0]:
                out.append((c, 1.0, shear) if closed[c] else (c, 0.0, 0.0))
        # damaged cohesive contacts: full kn in compression, (1 - D) kn in tension (dem.laws.cohesive)
        dmg = self._intact & live & (self._ss < 1.0) & self.cohesive
        sn_want = np.where(closed, 1.0, self._ss)
        for c in np.nonzero(dmg & (self._sn != sn_want))[0]:
            out.append((c, sn_want[c], self._ss[c]))
        kn = b.kn
        tol = self._switch_tol if tol is None else tol
        return sorted(((abs(kn[c] * dn[c]), int(c), sn, ss) for c, sn, ss in out if abs(kn[c] * dn[c]) > tol),
                      key=lambda t: -t[0])

    def _solution(self, u, dn, ds, fn, fs):
        """The unit solution as a :class:`dem.solver.implicit.StaticSolution` (for ``measure``)."""
        qs = self.qs
        c = self.bonds
        force = particle_forces(c.i, c.j, qs.nx, qs.ny, qs.a_i, qs.a_j, fn, fs, self.p.n)
        uu = u.reshape(-1, 3).copy()
        uu[:, 2] /= qs.l_ref
        return StaticSolution(uu, fn, fs, fn, fs, force, self._sn.copy(), dict(qs.groups))

    # ------------------------------------------------------------------ run
    def run(self, measure, *, stop_fraction=0.5, max_events=None, min_events=1, mix=None,
            monitor=None, max_load_factor=None, window=None, states=None) -> RuptureResult:
        """Trace the rupture path (module docstring).

        measure(sol) -> the measured force [N] of a unit solution (a
        :class:`dem.solver.implicit.StaticSolution`, e.g. ``-sol.reaction("top")[1]``), positive while the
        specimen carries the load. stop_fraction: the run ends after the first event at which the
        envelope's force after the break is below this x its peak (0 < stop_fraction < 1); max_events:
        a limit on the breaks (default: every bond).
        mix(sol0, sol1) -> r [-]: with a second load pattern (``prescribe(..., pattern=1)``), the weight of
        pattern 1 in the unit solution u0 + r u1 of the current network (e.g. the r that holds a ratio of
        two reactions; a linear constraint is then exact at every point); recorded per event in
        ``mix_before`` / ``mix_after``. monitor(sol) -> {name: value per unit lambda}: more quantities of
        every unit solution, recorded as ``monitor_before`` / ``monitor_after`` (like force_unit_*).
        max_load_factor: the run also ends (stopped_by "max_load_factor") before an event whose envelope
        factor D would exceed it (a displacement-controlled test that stops at that opening).
        window: (opening_factor, force_fraction or None): the run also ends (stopped_by "opening") after the
        first event past the peak, with a contact broken, whose envelope factor is at least opening_factor x
        the peak's and whose envelope force after it is at most force_fraction x the peak (the explicit WST's
        window of the softening branch; the peak so far, as a displacement-controlled run knows it).
        states: an :class:`EventStates` that saves the states of the peak, the end (and every N-th event) in
        the result's ``states``; None: no states.
        """
        if max_load_factor is not None and not max_load_factor > 0:
            raise ConfigError(f"max_load_factor = {max_load_factor!r}; it must be > 0 (or None)")
        if not 0 < stop_fraction < 1:
            raise ConfigError(f"stop_fraction = {stop_fraction!r}; allowed: 0 < stop_fraction < 1")
        if (mix is None) != (self._value1 is None):
            raise ConfigError("mix: a second load pattern (prescribe(..., pattern=1)) needs mix(sol0, sol1), "
                              "and mix needs that pattern")
        self._mix = mix
        self._r = 0.0
        self._normal = None  # the direction of the generalised reactions of the two patterns (_state_solve)
        t0 = time.perf_counter()
        c0 = time.process_time()
        qs = self.qs
        self._setup()
        m = self.m
        self._sn = np.ones(m)
        self._ss = np.where(self.unilateral, 0.0, 1.0)  # compression-only contacts: start closed, no shear
        self._intact = ~self.unilateral
        self._removed = np.zeros(self.p.n, bool)
        self._detached, self._detached_event = [], []
        self._prec = None
        self._pending = []
        self.n_solves = self.n_factorisations = self.cg_iterations = self.closure_iterations = 0
        self.closure_stalls = self.n_floor_solves = 0
        self._unit = 1.0
        self._k_norm = 0.0
        self._data = self._assemble()
        self._unit = float(np.abs(self._data[self._diag_pos]).mean()) if self._nf else 1.0
        self._lost(-1)
        self._tooth = np.zeros(m, np.int64)
        max_events = m * (self.n_teeth if self.cohesive.any() else 1) if max_events is None else int(max_events)
        b = self.bonds
        kn, ks = b.kn, b.ks
        ev = {k: [] for k in ("lam", "f1b", "f1a", "D", "c", "mode", "fn", "fs", "e", "w1b", "w1a", "wb", "dmg",
                              "rb", "ra", "mb", "ma")}
        watch = (lambda sol: {}) if monitor is None else monitor
        self._ev = ev
        peak = 0.0
        peak_k = -1  # the event of the peak so far (the first of equal ones)
        n_ruptured = 0
        d_env = 0.0
        stopped_by = "max_events"
        stop_message = ""
        # the switch tolerance's force scale from the network as it starts (no contact switched yet)
        u_start, _ = self._linear_solve(None, self._u_pres)
        self._switch_tol = SWITCH_TOL * float(np.max(np.abs(self._contact_terms(u_start)[2]), initial=0.0))
        u, x0, dn, ds, fn1, fs1 = self._solve_closed(None)
        self._switch_tol = SWITCH_TOL * float(np.max(np.abs(fn1), initial=0.0))
        if states is not None:
            states.start(self)
            states.solved(u, fn1, fs1)
        sol = self._solution(u, dn, ds, fn1, fs1)
        f1 = float(measure(sol))
        mon = watch(sol)
        w1 = self._energy(dn, ds, fn1, fs1)
        wb = self._boundary_work(sol)
        if self.cohesive.any():
            self._design_teeth(dn, ds)
        while len(ev["lam"]) < max_events:
            lam, mode = critical_factors(fn1, fs1, b.fn_max, b.fs_max, self._intact & ~self.cohesive)
            if self.cohesive.any():
                self._cohesive_factors(dn, ds, lam, mode)
            c = int(np.argmin(lam))
            lam_c = float(lam[c])
            if not math.isfinite(lam_c):
                stopped_by = "unloaded"
                break
            if max_load_factor is not None and max(d_env, lam_c) > max_load_factor:
                stopped_by = "max_load_factor"
                break
            d_env = max(d_env, lam_c)
            ev["lam"].append(lam_c)
            ev["f1b"].append(f1)
            ev["D"].append(d_env)
            ev["c"].append(c)
            ev["mode"].append(int(mode[c]))
            ev["fn"].append(lam_c * fn1[c])
            ev["fs"].append(lam_c * fs1[c])
            ev["w1b"].append(w1)
            ev["wb"].append(wb)
            ev["rb"].append(self._r)
            ev["mb"].append(mon)
            if lam_c * f1 > peak:
                peak, peak_k = lam_c * f1, len(ev["lam"]) - 1
            if states is not None:
                states.event(len(ev["lam"]) - 1, lam_c, lam_c * f1)
            # break it (a cohesive contact: one tooth down); remove what lost its load path; re-solve
            k = len(ev["lam"]) - 1
            if self.cohesive[c]:
                d_old, d_new = self._tooth_down(c, dn[c])
                ev["e"].append(float(cohesive_law.damage_dissipation(kn[c], ks[c], lam_c * dn[c], lam_c * ds[c],
                                                                     d_old, d_new)))
                ev["dmg"].append(d_new)
            else:
                ev["e"].append(float(bond_law.released_energy(kn[c], ks[c], lam_c * fn1[c], lam_c * fs1[c])))
                ev["dmg"].append(1.0)
                self._intact[c] = False
                self._set_scale(c, 0.0, 0.0)
            if not self._intact[c]:
                self._lost(k)
            try:
                u, x0, dn, ds, fn1, fs1 = self._solve_closed(x0)
            except (ClosureCycle, ClosureNoOpening) as e:
                for v in ev.values():  # the event has no state after it: the path ends before it
                    if len(v) > k:
                        v.pop()
                stopped_by = "closure_no_opening" if isinstance(e, ClosureNoOpening) else "closure_cycle"
                stop_message = str(e)
                if states is not None:
                    states.drop(k)
                break
            if states is not None:
                states.solved(u, fn1, fs1)
            sol = self._solution(u, dn, ds, fn1, fs1)
            f1 = float(measure(sol))
            mon = watch(sol)
            w1 = self._energy(dn, ds, fn1, fs1)
            wb = self._boundary_work(sol)
            ev["f1a"].append(f1)
            ev["w1a"].append(w1)
            ev["ra"].append(self._r)
            ev["ma"].append(mon)
            n_ruptured += ev["dmg"][k] >= 1.0
            if (window is not None and k > peak_k >= 0 and n_ruptured > 0
                    and d_env >= window[0] * ev["D"][peak_k]
                    and (window[1] is None or d_env * f1 <= window[1] * peak)):
                stopped_by = "opening"
                break
            if len(ev["lam"]) >= min_events and peak > 0 and d_env * f1 < stop_fraction * peak:
                stopped_by = "stop_fraction"
                break
        res = self._result(ev, stopped_by, time.perf_counter() - t0)
        if states is not None:
            res.states = states.finish(res.n_events, float(ev["D"][-1]) if ev["D"] else 0.0)
        res.cpu_s = time.process_time() - c0
        res.stop_message = stop_message
        return res

    # ------------------------------------------------------------------ cohesive saw-tooth
    def _design_teeth(self, dn, ds):
        """Teeth of every cohesive contact (:func:`dem.laws.sawtooth.teeth`) for the force direction of the
        first unit solution (eq 4.7-4.10; an unloaded contact: pure tension, as the law's convention). The
        teeth are kept when the direction turns later: a choice (the bilinear law itself follows the
        current direction)."""
        b = self.bonds
        idx = np.nonzero(self.cohesive)[0]
        n = self.n_teeth
        self._t_delta = np.full((b.m, n), np.inf)
        self._t_scale = np.zeros((b.m, n + 1))
        self._t_count = np.ones(b.m, np.int64)
        self._t_ke = np.ones(b.m)
        self._t_stretch = np.ones(b.m)  # delta_u / delta_max of the teeth (the energy regularisation)
        for c in idx:
            a_n = b.kn[c] * max(dn[c], 0.0)
            a_s = b.ks[c] * abs(ds[c])
            ke, fmax, _ = cohesive_law._mode_values(b.kn[c], b.ks[c], b.fn_max[c], b.fs_max[c], a_n, a_s)
            t = sawtooth.teeth(ke, fmax, float(b.param[c, cohesive_law.U_C]), n, self.tooth_peaks)
            k = t.n_teeth
            self._t_delta[c, :k] = t.delta_peak
            self._t_scale[c, :k + 1] = t.scale
            self._t_count[c] = k
            self._t_ke[c] = ke
            self._t_stretch[c] = t.delta_u * fmax / (2.0 * float(b.param[c, cohesive_law.U_C])) if k > 1 else 1.0

    def _cohesive_factors(self, dn, ds, lam, mode):
        """Load factor at which each intact cohesive contact reaches the peak of its current tooth
        (``tooth_criterion``, class docstring)."""
        b = self.bonds
        coh = np.nonzero(self.cohesive & self._intact)[0]
        if coh.size == 0:
            return
        peak = self._t_delta[coh, self._tooth[coh]]
        if self.tooth_criterion == "law":
            self._law_factors(coh, dn, ds, lam)
        elif self.tooth_criterion == "energy":
            # equivalent displacement sqrt(2 Y / k_e0), Y = (kn dn+^2 + ks ds^2) / 2 of the undamaged springs
            dp = np.maximum(dn[coh], 0.0)
            d1 = np.sqrt((b.kn[coh] * dp * dp + b.ks[coh] * ds[coh] * ds[coh]) / self._t_ke[coh])
        else:
            d1 = along_direction(b.kn[coh], b.ks[coh], dn[coh], ds[coh])
        if self.tooth_criterion != "law":
            with np.errstate(divide="ignore"):
                lam[coh] = np.where(d1 > 0.0, peak / np.where(d1 > 0.0, d1, 1.0), np.inf)
        tens = b.kn[coh] * np.maximum(dn[coh], 0.0) >= b.ks[coh] * np.abs(ds[coh])
        mode[coh] = np.where(tens, BREAK_TENSION, BREAK_SHEAR)

    def _law_factors(self, coh, dn, ds, lam):
        """tooth_criterion "law": the load factor at which the bilinear law at the contact's current force
        direction (eq 4.7-4.14, its delta_max stretched as the teeth's delta_u) would damage it beyond its
        current D: its displacement along that direction reaches
        kappa(D) = delta_u delta_e / (delta_u - D (delta_u - delta_e)) (:func:`law_factors`)."""
        b = self.bonds
        law_factors(b.kn, b.ks, b.fn_max, b.fs_max, dn, ds, b.param, cohesive_law.U_C, self._t_stretch,
                    self._t_scale, self._tooth, coh, lam)

    def _tooth_down(self, c, dn_c):
        """Step cohesive contact c to its next tooth; (D before, D after) [-]; the last tooth breaks it."""
        t = self._tooth[c]
        d_old = 1.0 - self._t_scale[c, t]
        self._tooth[c] = t + 1
        s_new = self._t_scale[c, t + 1]
        if t + 1 >= self._t_count[c]:
            self._intact[c] = False
            self._set_scale(c, 0.0, 0.0)
            return d_old, 1.0
        self._set_scale(c, 1.0 if dn_c < 0.0 else s_new, s_new)
        return d_old, 1.0 - s_new

    def _energy(self, dn, ds, fn, fs):
        """W1 = 1/2 sum_c (fn dn + fs ds) over the contacts [J per unit lambda^2]."""
        return 0.5 * float(np.add.reduce(fn * dn + fs * ds))

    def _boundary_work(self, sol):
        """-1/2 sum over the prescribed dofs of u . (contact force on the particle) [J per unit lambda^2]."""
        mode = self.qs.dof_mode != 0
        return -0.5 * float(np.add.reduce((sol.u * sol.force)[mode]))

    def _result(self, ev, stopped_by, wall):
        b = self.bonds
        p = self.p
        arr = {k: np.asarray(v, dtype=np.int64 if k in ("c", "mode") else np.float64) for k, v in ev.items()
               if k not in ("dmg", "mb", "ma")}

        def monitored(rows):
            names = sorted({k for r in ev["mb"] for k in r})
            return {k: np.asarray([r.get(k, np.nan) for r in rows], np.float64) for k in names}

        c = arr["c"]
        lam = arr["lam"]
        force = lam * arr["f1b"]
        k_peak = int(np.argmax(force)) if force.size else -1
        qs = self.qs
        bx = p.x[b.i[c]] + qs.a_i[c] * qs.nx[c]
        by = p.y[b.i[c]] + qs.a_i[c] * qs.ny[c]
        return RuptureResult(
            load_factor=lam, force=force, force_unit_before=arr["f1b"], force_unit_after=arr["f1a"],
            envelope_factor=arr["D"], envelope_force_before=arr["D"] * arr["f1b"],
            envelope_force_after=arr["D"] * arr["f1a"], break_contact=c, break_i=b.i[c], break_j=b.j[c],
            break_x=bx, break_y=by, break_mode=arr["mode"].astype(np.int8), break_fn=arr["fn"],
            break_fs=arr["fs"], energy_released=arr["e"], energy_unit_before=arr["w1b"],
            energy_unit_after=arr["w1a"], work_unit_before=arr["wb"],
            peak_force=float(force[k_peak]) if force.size else 0.0, peak_index=k_peak, stopped_by=stopped_by,
            detached_particles=np.asarray(self._detached, np.int64),
            detached_event=np.asarray(self._detached_event, np.int64), n_solves=self.n_solves,
            n_factorisations=self.n_factorisations, cg_iterations=self.cg_iterations,
            closure_iterations=self.closure_iterations, closure_stalls=self.closure_stalls,
            n_floor_solves=self.n_floor_solves, wall_s=wall,
            closure=self.closure,
            event_damage=np.asarray(ev["dmg"], np.float64), mix_before=arr["rb"], mix_after=arr["ra"],
            monitor_before=monitored(ev["mb"]), monitor_after=monitored(ev["ma"]))
