"""Sequentially linear (event-driven) quasi-static rupture of brittle bonded packings (issue 25).

The quasi-static equilibrium path of a bonded packing under a *proportional* load pattern is traced
without time, one bond rupture (an *event*) at a time:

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
   preconditioned with the kept factorisation: removing j bonds is a change of rank <= 2 j, so CG needs
   at most 2 j + 1 iterations in exact arithmetic; a new factorisation is made when CG needs more than
   ``refactor_iters`` iterations;
5. until the force of the displacement-controlled envelope (below) falls below ``stop_fraction`` x its
   peak, or no bond carries load.

Linear elasticity with brittle bonds makes the state at load factor lambda on network N exactly
lambda times the unit solution, so the order of the breaks does not depend on how the load is driven.
Two curves are reported (issue 25, point 6): the *equilibrium path* (lambda_k, lambda_k R1(N_(k-1))), which
snaps back when lambda_k < lambda_(k-1), and the *envelope* a displacement-controlled test records,
D_k = max(D_(k-1), lambda_k): at a snap-back the bond breaks at the held displacement D_k and the force drops
from D_k R1(N_(k-1)) to D_k R1(N_k). Both share the peak.

Broken contacts (law (a) of :mod:`dem.laws.linear` in the explicit engine) that close act as
compression-only springs (``closure``): "normal" (default: normal stiffness kn only, frictionless),
"stick" (kn and ks, a closed contact sticking) or "none" (broken contacts carry nothing). Each solve is
repeated until no broken contact changes sign (a contact is closed when its normal displacement
increment is < 0; the packing's initial overlaps, ~1e-9 R, are neglected as the implicit solver neglects
them for bonds). The frictional slip limit mu |fn| of law (a) is not applied: "normal" and "stick" are its
two bounds (mu = 0 and mu = infinity), and the validation script measures how far apart they are.

Energy bookkeeping [J] (tests/test_sequentially_linear.py asserts each identity):

- stored energy of the unit solution ``W1(N) = 1/2 sum_c (fn1^2 / kn + fs1^2 / ks)`` equals the work of the
  supports on the prescribed displacements, ``-1/2 sum_p u1_p . F1_p`` (Clapeyron), to rounding;
- ``energy_released[k]`` = the k-th broken bond's spring energy at lambda_k (its share of W);
- at fixed load factor the energy drops by ``lambda_k^2 (W1(N_(k-1)) - W1(N_k)) >= energy_released[k]``
  (the rest relaxes elsewhere: the kinetic energy the explicit engine's damping would take);
- along the envelope, work of the supports = stored energy at the end + sum_k D_k^2 (W1(N_(k-1)) - W1(N_k)).

Singular systems. Particles and clusters that lose every load path are *removed* (their remaining bonds
are switched off, recorded as detached, not broken, and their degrees of freedom decoupled by a unit
diagonal, which leaves every other unknown exactly as without them): a fully free particle held by fewer
than 2 intact bonds (repeatedly, so dangling chains go too), and a cluster of particles no longer linked
by intact bonds to any prescribed degree of freedom (found, after each break, by a bidirectional
breadth-first search from the two particles of the broken bond). Any other mechanism (a cluster hanging
by a single bond) is refused with :class:`dem.solver.implicit.SingularSystemError` by the factorisation's
pivot test or the residual test: never a silent NaN.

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
from dem.laws import BAR, BOND, BREAK_SHEAR, BREAK_TENSION, LAW_NAMES
from dem.laws import bond as bond_law
from dem.solver.assembly import scatter_stiffness
from dem.solver.block_ldl import BlockLDL
from dem.solver.implicit import RESIDUAL_TOL, QuasiStaticSolver, SingularSystemError, _norm1
from dem.state import Contacts, Particles

CLOSURES = ("normal", "stick", "none")
#: events recorded when the broken bond's other particles lose their load path (not a rupture)
DETACHED = 3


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
    n_factorisations, cg_iterations, closure_iterations, wall_s [s]; stopped_by: "stop_fraction" |
    "unloaded" | "max_events".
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
    wall_s: float = 0.0
    closure: str = "normal"

    @property
    def n_events(self) -> int:
        return int(self.load_factor.size)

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
        """The breaks in the explicit solver's format (``Simulation.breaks``), event number for step."""
        return {"contact_i": self.break_i.tolist(), "contact_j": self.break_j.tolist(),
                "step": list(range(self.n_events)),
                "mode": ["tension" if m == BREAK_TENSION else "shear" for m in self.break_mode],
                "x": self.break_x.tolist(), "y": self.break_y.tolist()}


# ------------------------------------------------------------------------------------------- solver
class SequentiallyLinear:
    """Sequentially linear rupture solver of a brittle bonded packing (module docstring).

    particles, contacts: the stress-free bonded state (every contact law BOND, fn = fs = 0);
    closure: "normal" | "stick" | "none" (broken contacts in compression); refactor_iters: CG iterations
    beyond which a new factorisation is made; cg_rtol: relative residual of the solves; l_ref, lu_solve:
    as :class:`dem.solver.implicit.QuasiStaticSolver`; max_closure_iterations: repeats of a solve while
    broken contacts change sign (more raises RuntimeError: the contact set cycles).

    Boundary groups as the implicit solver's: :meth:`add_group`, :meth:`prescribe` (the values are the unit
    load pattern, lambda = 1), :meth:`fix`. Then :meth:`run`.
    """

    def __init__(self, particles: Particles, contacts: Contacts, *, closure="normal", refactor_iters=40,
                 cg_rtol=1e-10, l_ref=None, lu_solve="block", max_closure_iterations=50):
        if closure not in CLOSURES:
            raise ConfigError(f"closure = {closure!r}; allowed: {', '.join(CLOSURES)}")
        if lu_solve != "block":
            raise ConfigError(f"lu_solve = {lu_solve!r}; the sequentially linear solver uses 'block' (its CG "
                              f"loop runs on the block factorisation)")
        bad = contacts.law != BOND
        if bad.any():
            law = int(contacts.law[np.nonzero(bad)[0][0]])
            raise ConfigError(f"contacts: law {LAW_NAMES.get(law, law)!r} on {int(bad.sum())} contact(s); the "
                              f"sequentially linear solver supports brittle bonds (law 'bond') only, the "
                              f"explicit solver (dem.solver.explicit) supports every law")
        if np.any(contacts.fn != 0) or np.any(contacts.fs != 0):
            raise ConfigError("contacts: fn, fs must be 0 N (a stress-free bonded state) for the sequentially "
                              "linear solver")
        if not (np.all(contacts.fn_max > 0) and np.all(contacts.fs_max > 0)):
            raise ConfigError("contacts: fn_max and fs_max must be > 0 N")
        if int(refactor_iters) < 1:
            raise ConfigError(f"refactor_iters = {refactor_iters!r}; it must be >= 1")
        self.p = particles
        self.bonds = contacts
        self.m = contacts.m
        self.closure = closure
        parts = [contacts]
        if closure == "normal":  # a normal-only shadow of every bond (law BAR: kn, no shear) for closure
            parts.append(Contacts(contacts.i, contacts.j, BAR, contacts.kn, contacts.ks))
        self.qs = QuasiStaticSolver(particles, Contacts.concat(parts) if len(parts) > 1 else contacts,
                                    l_ref=l_ref, refactor_iters=refactor_iters, cg_rtol=cg_rtol,
                                    lu_solve=lu_solve)
        self.refactor_iters = int(refactor_iters)
        self.cg_rtol = float(cg_rtol)
        self.max_closure_iterations = int(max_closure_iterations)
        self.groups = self.qs.groups
        n = particles.n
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

    def prescribe(self, name, ux=None, uy=None, rotation=None):
        """Prescribe components of a group at lambda = 1 [m, m, rad] (0 holds them)."""
        self.qs.prescribe(name, ux, uy, rotation)

    def fix(self, name, x=True, y=True, rotation=True):
        self.qs.fix(name, x, y, rotation)

    # ------------------------------------------------------------------ internals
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
        _, free, keep, inv, indices, indptr, nf, pos = qs._free_pattern(mode)
        col = np.repeat(np.arange(nf), np.diff(indptr))
        self._diag_pos = np.full(nf, -1, np.int64)
        on_diag = np.nonzero(indices == col)[0]
        self._diag_pos[col[on_diag]] = on_diag
        self._free = free
        self._nf = nf
        self._indices = indices
        self._indptr = indptr
        self._pos = pos
        self._mode = mode
        held = (qs.dof_mode != 0).any(axis=1)
        self._held = held
        dof_of = np.full(3 * n, -1, np.int64)
        dof_of[free] = np.arange(nf)
        self._dof_of = dof_of.reshape(n, 3)
        u = np.zeros(3 * n)
        val = qs.dof_value.copy()
        val[:, 2] *= qs.l_ref
        pres = np.nonzero(mode != 0)[0]
        u[pres] = val.ravel()[pres]
        self._u_pres = u

    def _assemble(self, s):
        qs = self.qs
        data = scatter_stiffness(self._pos, s * qs.c.kn, s * qs.ks_eff, qs.Pn, qs.Ps, self._indices.size)
        g = self._ground_dofs()
        if g.size:
            data[self._diag_pos[g]] += self._unit
        return data

    def _ground_dofs(self):
        idx = np.nonzero(self._removed)[0]
        d = self._dof_of[idx].ravel()
        return d[d >= 0]

    def _matrix(self, data):
        return sp.csc_matrix((data, self._indices, self._indptr), shape=(self._nf, self._nf))

    def _set_scale(self, s, data, c, value):
        """Change contact c's stiffness scale to value, updating the assembled data in place."""
        ds = value - s[c]
        if ds == 0.0:
            return
        qs = self.qs
        add_contact_block(data, self._pos[c], ds * qs.c.kn[c], ds * qs.ks_eff[c], qs.Pn[c], qs.Ps[c])
        s[c] = value

    def _remove_particles(self, idx, s, data, event):
        """Switch off every contact of the particles idx and decouple their free dofs (module docstring)."""
        idx = np.asarray(idx, np.int64)
        idx = idx[~self._removed[idx]]
        if idx.size == 0:
            return
        m = self.m
        for p in idx:
            for k in range(self._adj_ptr[p], self._adj_ptr[p + 1]):
                c = self._adj_c[k]
                for cc in ((c, c + m) if self.closure == "normal" else (c,)):
                    self._set_scale(s, data, cc, 0.0)
                self._intact[c] = False
        self._removed[idx] = True
        d = self._dof_of[idx].ravel()
        d = d[d >= 0]
        data[self._diag_pos[d]] += self._unit
        self._detached.extend(idx.tolist())
        self._detached_event.extend([event] * idx.size)

    def _lost(self, s, data, event):
        """Remove the particles that lost their load path (:func:`lost_load_paths`)."""
        out = lost_load_paths(self._adj_ptr, self._adj_c, self._adj_o, self._intact, self._held, self._removed)
        if out.any():
            self._remove_particles(np.nonzero(out)[0], s, data, event)

    def _factorise(self, data):
        qs = self.qs
        k_ff = self._matrix(data)
        fact = qs._factorise(k_ff)  # pivot test: SingularSystemError for a mechanism
        self._fact = fact
        self._fact_data = data.copy()
        return fact

    def _linear_solve(self, s, data, x0):
        """u (3n, rotations scaled) of the unit pattern for scale s; CG on the kept factorisation."""
        qs = self.qs
        rhs = -qs._apply(s, self._u_pres)[self._free]
        k_ff = self._matrix(data)
        iters = 0
        u_f = None
        if self._fact is not None:
            if np.array_equal(data, self._fact_data):
                u_f = self._fact.solve(rhs)
            else:
                bnorm = math.sqrt(float(np.add.reduce(rhs * rhs)))
                maxiter = self.refactor_iters
                u_f, iters = self._fact.pcg(k_ff, rhs, x0, self.cg_rtol * bnorm, maxiter)
                self.cg_iterations += iters
        if u_f is None:
            data[:] = self._assemble(s)  # a fresh sum: no drift of the in-place updates
            k_ff = self._matrix(data)
            u_f = self._factorise(data).solve(rhs)
            self.n_factorisations += 1
        self.n_solves += 1
        res = np.linalg.norm(k_ff @ u_f - rhs)
        ref = np.linalg.norm(rhs) + _norm1(k_ff) * np.linalg.norm(u_f)
        if not np.all(np.isfinite(u_f)) or res > RESIDUAL_TOL * max(ref, 1e-300):
            raise SingularSystemError(f"singular or ill-conditioned stiffness after {len(self._ev['lam'])} "
                                      f"break(s): relative residual {res / max(ref, 1e-300):.2e} > "
                                      f"{RESIDUAL_TOL:g} (a mechanism the lost-load-path removal does not cover)")
        u = self._u_pres.copy()
        u[self._free] = u_f
        return u, u_f

    def _contact_terms(self, s, u):
        """(dn, ds, fn, fs) of every solver contact for the displacement u (3n, rotations scaled)."""
        qs = self.qs
        ue = u[qs._dofs]
        dn = np.einsum("mk,mk->m", qs.Bn, ue)
        ds = np.einsum("mk,mk->m", qs.Bs, ue)
        return dn, ds, s * qs.c.kn * dn, s * qs.ks_eff * ds

    def _solve_closed(self, s, data, x0):
        """Solve, switching broken contacts on in compression / off in tension until none changes."""
        m = self.m
        for it in range(self.max_closure_iterations + 1):
            u, u_f = self._linear_solve(s, data, x0)
            x0 = u_f
            dn, ds, fn, fs = self._contact_terms(s, u)
            if self.closure == "none":
                return u, u_f, dn, ds, fn, fs
            broken = ~self._intact & ~self._removed[self.bonds.i] & ~self._removed[self.bonds.j]
            want = broken & (dn[:m] < 0.0)
            slot = np.arange(m) + (m if self.closure == "normal" else 0)
            cur = s[slot] > 0
            change = np.nonzero(broken & (want != cur))[0]
            if change.size == 0:
                return u, u_f, dn, ds, fn, fs
            self.closure_iterations += 1
            for c in change:
                self._set_scale(s, data, slot[c], 1.0 if want[c] else 0.0)
        raise RuntimeError(f"closure of broken contacts: the set of closed contacts still changes after "
                           f"{self.max_closure_iterations} repeats of the solve")

    # ------------------------------------------------------------------ run
    def run(self, measure, *, stop_fraction=0.5, max_events=None, min_events=1) -> RuptureResult:
        """Trace the rupture path (module docstring).

        measure(sol) -> the measured force [N] of a unit solution (a
        :class:`dem.solver.implicit.StaticSolution`, e.g. ``sol.reaction("top")[1]``), positive while the
        specimen carries the load. stop_fraction: the run ends after the first event at which the
        envelope's force after the break is below this x its peak (0 < stop_fraction < 1); max_events:
        a limit on the breaks (default: every bond).
        """
        if not 0 < stop_fraction < 1:
            raise ConfigError(f"stop_fraction = {stop_fraction!r}; allowed: 0 < stop_fraction < 1")
        t0 = time.perf_counter()
        qs = self.qs
        self._setup()
        mm = qs.c.m
        m = self.m
        s = np.zeros(mm)
        s[:m] = 1.0
        self._intact = np.ones(m, bool)
        self._removed = np.zeros(self.p.n, bool)
        self._detached, self._detached_event = [], []
        self._fact = None
        self.n_solves = self.n_factorisations = self.cg_iterations = self.closure_iterations = 0
        data = scatter_stiffness(self._pos, s * qs.c.kn, s * qs.ks_eff, qs.Pn, qs.Ps, self._indices.size)
        self._unit = float(np.abs(data[self._diag_pos[self._diag_pos >= 0]]).mean()) if data.size else 1.0
        if np.any(self._diag_pos < 0):
            raise ConfigError("a free degree of freedom has no stiffness entry (a particle without contacts)")
        self._lost(s, data, -1)
        max_events = m if max_events is None else int(max_events)
        b = self.bonds
        kn, ks = b.kn, b.ks
        ev = {k: [] for k in ("lam", "f1b", "f1a", "D", "c", "mode", "fn", "fs", "e", "w1b", "w1a", "wb")}
        self._ev = ev
        peak = 0.0
        d_env = 0.0
        stopped_by = "max_events"
        x0 = None
        u, x0, dn, ds, fn1, fs1 = self._solve_closed(s, data, x0)
        sol = qs._finish(u, s, 0, False)
        f1 = float(measure(sol))
        w1 = self._energy(s, dn, ds, fn1, fs1)
        wb = self._boundary_work(sol)
        while len(ev["lam"]) < max_events:
            lam, mode = critical_factors(fn1[:m], fs1[:m], b.fn_max, b.fs_max, self._intact)
            c = int(np.argmin(lam))
            lam_c = float(lam[c])
            if not math.isfinite(lam_c):
                stopped_by = "unloaded"
                break
            d_env = max(d_env, lam_c)
            ev["lam"].append(lam_c)
            ev["f1b"].append(f1)
            ev["D"].append(d_env)
            ev["c"].append(c)
            ev["mode"].append(int(mode[c]))
            ev["fn"].append(lam_c * fn1[c])
            ev["fs"].append(lam_c * fs1[c])
            ev["e"].append(float(bond_law.released_energy(kn[c], ks[c], lam_c * fn1[c], lam_c * fs1[c])))
            ev["w1b"].append(w1)
            ev["wb"].append(wb)
            peak = max(peak, lam_c * f1)
            # break it; remove what lost its load path; re-solve
            k = len(ev["lam"]) - 1
            self._intact[c] = False
            self._set_scale(s, data, c, 0.0)
            self._lost(s, data, k)
            u, x0, dn, ds, fn1, fs1 = self._solve_closed(s, data, x0)
            sol = qs._finish(u, s, 0, False)
            f1 = float(measure(sol))
            w1 = self._energy(s, dn, ds, fn1, fs1)
            wb = self._boundary_work(sol)
            ev["f1a"].append(f1)
            ev["w1a"].append(w1)
            if len(ev["lam"]) >= min_events and peak > 0 and d_env * f1 < stop_fraction * peak:
                stopped_by = "stop_fraction"
                break
        return self._result(ev, stopped_by, time.perf_counter() - t0)

    def _energy(self, s, dn, ds, fn, fs):
        """W1 = 1/2 sum_c (fn dn + fs ds) over the solver's contacts [J per unit lambda^2]."""
        return 0.5 * float(np.add.reduce(fn * dn + fs * ds))

    def _boundary_work(self, sol):
        """-1/2 sum over the prescribed dofs of u . (contact force on the particle) [J per unit lambda^2]."""
        mode = self.qs.dof_mode != 0
        return -0.5 * float(np.add.reduce((sol.u * sol.force)[mode]))

    def _result(self, ev, stopped_by, wall):
        b = self.bonds
        p = self.p
        arr = {k: np.asarray(v, dtype=np.int64 if k in ("c", "mode") else np.float64) for k, v in ev.items()}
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
            closure_iterations=self.closure_iterations, wall_s=wall, closure=self.closure)
