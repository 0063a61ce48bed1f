"""Implicit quasi-static solver: linear static equilibrium of the current contact network.

The global stiffness ``K`` (3 degrees of freedom per particle: x, y, rotation) is assembled from each
contact's secant stiffness, ``s_c * kn_c`` and ``s_c * ks_c`` with a per-contact scale ``s_c`` (1 for an
intact bond, ``1 - D`` for a damaged contact later), linearised about the current configuration with
exactly the kinematics of the explicit force loop (:mod:`dem.laws.geometry`, :mod:`dem.solver.kernels`):

    delta_n = (u_j - u_i) . n                               normal opening [m]
    delta_s = (u_j - u_i) . t - a_i theta_i - a_j theta_j   shear slip [m], t = (-n_y, n_x)
    fn = s kn delta_n,  fs = s ks delta_s                   forces on i along n and t [N]
    F_i = fn n + fs t, M_i = a_i fs;  F_j = -F_i, M_j = a_j fs,   a_i = R_i + delta_n0 / 2

so ``K = sum_c s_c (kn B_n^T B_n + ks B_s^T B_s)`` is symmetric positive semi-definite and the contact
energy is ``1/2 u^T K u``. Which contacts are stiff: every non-LINEAR contact (bonds; bars carry kn only,
no shear, as in :mod:`dem.laws.bar`) and the LINEAR (frictional) contacts that are closed now
(delta_n < 0), taken as sticking.

The solution is an *increment* about the current state: ``K u = f`` with ``u`` the prescribed
displacements and ``f`` the applied loads; the contact forces returned are the current ones plus the
increment (``fn0 + dfn``), i.e. the current forces are taken as equilibrated (they are zero on a fresh
bonded packing). Geometric stiffness (the turning of n under an initial force) is neglected, which is
exact to first order in the strain for the stress-free packings of this project.

Boundary conditions follow :class:`dem.solver.explicit.Simulation`: groups of particles whose components
are prescribed (a displacement [m] or rotation [rad]; 0 = fixed) or loaded by a total force shared equally
by the group's particles; everything else is free and unloaded. ``reaction(name)`` has the explicit
solver's meaning: the total contact force and moment on the group's particles [N, N m] (the support
exerts the opposite).

The factorisation (SuperLU, :func:`scipy.sparse.linalg.splu`, symmetric mode; by default in particle order
and applied as a 3 x 3 block L D L^T, :mod:`dem.solver.block_ldl`) of the free-free block is kept: a new
load or new prescribed values with the same stiffness and the same set of prescribed degrees of freedom
reuse it directly; new stiffness values (damage, 0 < s_c) are solved by conjugate gradients
preconditioned with the kept factorisation, refactorising when CG needs more than ``refactor_iters``
iterations. A contact whose scale becomes 0 (or > 0 again) changes the null space, so it triggers a new
factorisation and the singularity checks (CG reuse is safe only while the set of stiff contacts is the
factorised one: the null space of sum s_c K_c, K_c >= 0, depends only on which s_c are positive). A singular system (a floating cluster, a particle held by fewer contacts than it has free
degrees of freedom, a mechanism) is refused with :class:`SingularSystemError`, never solved into a
silently wrong force.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components

from dem.errors import ConfigError, DivergenceError
from dem.laws import BAR, LINEAR
from dem.solver.assembly import scatter_stiffness
from dem.solver.block_ldl import BlockLDL, BlockPattern
from dem.solver.triangular import LUSolve
from dem.state import Contacts, Particles

UX, UY, ROT = 0, 1, 2
_COMP = {"ux": UX, "uy": UY, "rotation": ROT}

#: pivots of the factorisation below this fraction of the largest one mean a singular system
PIVOT_TOL = 1e-11
#: relative residual |K u - f| / (|K||u| + |f|) above which a solution is refused
RESIDUAL_TOL = 1e-8
#: implementations of the solves with the kept factorisation (QuasiStaticSolver lu_solve)
LU_SOLVES = ("block", "numba", "superlu")


def _norm1(k: sp.csc_matrix) -> float:
    """||K||_1 (largest column sum of |K|) of a CSC matrix, without the copies of scipy's norm."""
    if k.nnz == 0:
        return 0.0
    nonempty = np.diff(k.indptr) > 0   # reduceat over the non-empty columns' starts only
    return float(np.add.reduceat(np.abs(k.data), k.indptr[:-1][nonempty]).max())


class SingularSystemError(DivergenceError):
    """The stiffness matrix is singular: a floating cluster, an under-constrained particle or a mechanism."""


@dataclass
class StaticSolution:
    """Result of :meth:`QuasiStaticSolver.solve`.

    u: (n, 3) displacement increment [m, m, rad]; dfn, dfs: contact force increments on i [N];
    fn, fs: current + increment [N] (zero for contacts that carry no stiffness); force: (n, 3) total
    contact force and moment on each particle [N, N m]; scale: per-contact stiffness scale used;
    cg_iterations: 0 for a direct solve.
    """

    u: np.ndarray
    dfn: np.ndarray
    dfs: np.ndarray
    fn: np.ndarray
    fs: np.ndarray
    force: np.ndarray
    scale: np.ndarray
    groups: dict = field(repr=False, default_factory=dict)
    cg_iterations: int = 0
    refactorised: bool = False

    def reaction(self, name):
        """Total contact force and moment on the group's particles (fx, fy, moment) [N, N m]."""
        f = self.force[self.groups[name]].sum(axis=0)
        return float(f[0]), float(f[1]), float(f[2])

    def displacement(self, name):
        """Mean displacement of the group (ux, uy) [m]."""
        idx = self.groups[name]
        return float(self.u[idx, 0].mean()), float(self.u[idx, 1].mean())


def pcg(matvec, precond, b, x0, tol, maxiter):
    """Preconditioned conjugate gradients on A x = b (A symmetric positive semi-definite, b in its range):
    (x or None when |b - A x| > tol after maxiter iterations or the curvature is lost, iterations).
    Dot products are plain reductions, not BLAS calls (QuasiStaticSolver._pcg says why)."""
    def dot(a, c):
        return float(np.add.reduce(a * c))

    x = precond(b) if x0 is None else x0.copy()
    r = b - matvec(x)
    if math.sqrt(dot(r, r)) <= tol:
        return x, 0
    z = precond(r)
    d = z.copy()
    rz = dot(r, z)
    for it in range(1, maxiter + 1):
        q = matvec(d)
        dq = dot(d, q)
        if not dq > 0:
            return None, it
        alpha = rz / dq
        x += alpha * d
        r -= alpha * q
        if math.sqrt(dot(r, r)) <= tol:
            return x, it
        z = precond(r)
        rz_new = dot(r, z)
        d *= rz_new / rz
        d += z
        rz = rz_new
    return None, maxiter


class QuasiStaticSolver:
    """Linear quasi-static solver for a fixed contact network (see the module docstring).

    Parameters
    ----------
    particles, contacts: the current state; positions, radii and contact list are frozen at construction.
    l_ref: length [m] that scales the rotation degrees of freedom inside the matrix (default: mean radius),
        so that translations and rotations have comparable pivots; results are in radians regardless.
    refactor_iters: conjugate-gradient iterations beyond which a new factorisation is made and kept.
    cg_rtol: relative residual of the conjugate-gradient solves.
    lu_solve: who applies the kept factorisation: "block" (default: L D L^T in 3 x 3 particle blocks and
        the whole CG loop in Numba, :mod:`dem.solver.block_ldl`; 2.4 x faster substitutions than "numba"
        on the 4PB beam), "numba" (the CSR substitutions over L and U of :mod:`dem.solver.triangular`,
        1.5 x faster than SuperLU's) or "superlu" (SciPy's own solve); the last two are the references.
    """

    def __init__(self, particles: Particles, contacts: Contacts, *, l_ref=None, refactor_iters=25,
                 cg_rtol=1e-12, lu_solve="block"):
        self.p = particles
        self.c = contacts
        n = particles.n
        self.n = n
        self.ndof = 3 * n
        self.l_ref = float(l_ref) if l_ref is not None else float(np.mean(particles.r))
        if not self.l_ref > 0:
            raise ConfigError(f"l_ref = {l_ref!r} m; it must be > 0")
        self.refactor_iters = int(refactor_iters)
        self.cg_rtol = float(cg_rtol)
        if lu_solve not in LU_SOLVES:
            raise ConfigError(f"lu_solve = {lu_solve!r}; allowed: {', '.join(LU_SOLVES)}")
        self.lu_solve = lu_solve
        c = contacts
        x, y, r = particles.x, particles.y, particles.r
        dx = x[c.j] - x[c.i]
        dy = y[c.j] - y[c.i]
        d = np.hypot(dx, dy)
        if c.m and not np.all(d > 0):
            raise ConfigError("contacts: two particles of a contact share a centre (distance 0 m)")
        with np.errstate(invalid="ignore", divide="ignore"):
            self.nx = dx / d
            self.ny = dy / d
        delta_n = d - (r[c.i] + r[c.j])
        self.a_i = r[c.i] + 0.5 * delta_n
        self.a_j = r[c.j] + 0.5 * delta_n
        #: contacts that carry stiffness: all persistent ones, and closed LINEAR ones (sticking)
        self.stiff = (c.law != LINEAR) | (delta_n < 0.0)
        self.ks_eff = np.where(c.law == BAR, 0.0, c.ks)
        self.dof_mode = np.zeros((n, 3), np.int8)  # 0 free, 1 prescribed
        self.dof_value = np.zeros((n, 3))
        self.f_ext = np.zeros((n, 3))
        self.groups: dict[str, np.ndarray] = {}
        self._build_pattern()
        self._fact = None  # (mask bytes, scale, lu, K_ff) of the kept factorisation
        self._last = None  # (mask bytes, free-dof solution) of the last solve, for warm starts
        self._prev = None  # the same for the solve before it (warm_start="extrapolate")
        self._ffp = None   # free-free pattern of the last prescribed set
        self._bpat = None  # (mask bytes, BlockPattern) for lu_solve="block"
        self.n_factorisations = 0

    # ------------------------------------------------------------------ assembly
    def _build_pattern(self):
        c = self.c
        i, j = c.i, c.j
        dofs = np.stack([3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2], axis=1)
        nx, ny, L = self.nx, self.ny, self.l_ref
        z = np.zeros_like(nx)
        self.Bn = np.stack([-nx, -ny, z, nx, ny, z], axis=1)
        self.Bs = np.stack([ny, -nx, -self.a_i / L, -ny, nx, -self.a_j / L], axis=1)
        self.Pn = self.Bn[:, :, None] * self.Bn[:, None, :]   # (m, 6, 6)
        self.Ps = self.Bs[:, :, None] * self.Bs[:, None, :]
        rows = np.broadcast_to(dofs[:, :, None], (c.m, 6, 6)).ravel()
        cols = np.broadcast_to(dofs[:, None, :], (c.m, 6, 6)).ravel()
        self._rows = rows.astype(np.int64)
        self._cols = cols.astype(np.int64)
        keys = self._cols * self.ndof + self._rows
        uniq, self._inv = np.unique(keys, return_inverse=True)
        self._indices = (uniq % self.ndof).astype(np.int32)
        col_of = uniq // self.ndof
        self._indptr = np.searchsorted(col_of, np.arange(self.ndof + 1)).astype(np.int32)
        self._nnz = uniq.size
        self._dofs = dofs

    # ------------------------------------------------------------------ accessors (the sequentially linear solver)
    @property
    def contact_dofs(self) -> np.ndarray:
        """(m, 6) global degrees of freedom of each contact: (x, y, rotation) of i, then of j."""
        return self._dofs

    def free_pattern(self, mode):
        """(key, free dofs, kept entries, inverse map, indices, indptr, n_free, pos) of the free-free block
        for the prescribed set ``mode`` (3n, 0 free): the CSC pattern of K_ff and ``pos`` (m, 6, 6), the place
        of every contact-block entry in its data array (-1: dropped)."""
        return self._free_pattern(mode)

    def block_pattern(self, k_ff):
        """The 3 x 3 particle-block pattern (:class:`dem.solver.block_ldl.BlockPattern`) of K_ff for the
        current prescribed set."""
        return self._block_pattern(k_ff)

    def factorise(self, k_ff):
        """Factorise K_ff as :meth:`solve` does (``lu_solve``), with its singularity checks."""
        return self._factorise(k_ff)

    def stiffness(self, scale=None) -> sp.csc_matrix:
        """Global stiffness (3n x 3n, CSC) with rotations scaled by l_ref: entries [N/m]."""
        s = self._scale(scale)
        kn = s * self.c.kn
        ks = s * self.ks_eff
        vals = kn[:, None, None] * self.Pn + ks[:, None, None] * self.Ps
        data = np.bincount(self._inv.ravel(), weights=vals.ravel(), minlength=self._nnz)
        return sp.csc_matrix((data, self._indices, self._indptr), shape=(self.ndof, self.ndof))

    def _free_pattern(self, mode):
        """CSC pattern of the free-free block for a set of prescribed dofs (cached per set), and the map
        ``pos`` (m, 6, 6) of every contact-block entry to its place in the data array (-1: dropped)."""
        key = mode.tobytes()
        if self._ffp is not None and self._ffp[0] == key:
            return self._ffp
        free = np.nonzero(mode == 0)[0]
        nf = free.size
        red = np.full(self.ndof, -1, np.int64)
        red[free] = np.arange(nf)
        rr, cc = red[self._rows], red[self._cols]
        keep = (rr >= 0) & (cc >= 0)
        uniq, inv = np.unique(cc[keep] * nf + rr[keep], return_inverse=True)
        indices = (uniq % nf).astype(np.int32)
        indptr = np.searchsorted(uniq // nf, np.arange(nf + 1)).astype(np.int32)
        pos = np.full(keep.size, -1, np.int64)
        pos[keep] = inv.ravel()
        self._ffp = (key, free, keep, inv.ravel(), indices, indptr, nf, pos.reshape(self.c.m, 6, 6))
        return self._ffp

    def _free_stiffness(self, s, mode):
        """K_ff (CSC) for stiffness scale s (already masked) and the prescribed set of ``mode``."""
        _, free, keep, inv, indices, indptr, nf, pos = self._free_pattern(mode)
        data = scatter_stiffness(pos, s * self.c.kn, s * self.ks_eff, self.Pn, self.Ps, indices.size)
        return sp.csc_matrix((data, indices, indptr), shape=(nf, nf))

    def _free_stiffness_reference(self, s, mode):
        """The NumPy form of :meth:`_free_stiffness` (bincount over the same map), kept for the tests."""
        _, free, keep, inv, indices, indptr, nf, pos = self._free_pattern(mode)
        kn = s * self.c.kn
        ks = s * self.ks_eff
        vals = (kn[:, None, None] * self.Pn + ks[:, None, None] * self.Ps).ravel()[keep]
        data = np.bincount(inv, weights=vals, minlength=indices.size)
        return sp.csc_matrix((data, indices, indptr), shape=(nf, nf))

    def _apply(self, s, u):
        """K u (scaled rotations), matrix-free over the contacts."""
        ue = u[self._dofs]
        gn = s * self.c.kn * np.einsum("mk,mk->m", self.Bn, ue)
        gs = s * self.ks_eff * np.einsum("mk,mk->m", self.Bs, ue)
        loc = self.Bn * gn[:, None] + self.Bs * gs[:, None]
        return np.bincount(self._dofs.ravel(), loc.ravel(), minlength=self.ndof)

    def _scale(self, scale):
        m = self.c.m
        if scale is None:
            s = np.ones(m)
        else:
            s = np.asarray(scale, dtype=np.float64)
            if s.shape != (m,):
                raise ConfigError(f"stiffness_scale has shape {s.shape}; expected ({m},), one value per contact")
            if not np.all((s >= 0) & np.isfinite(s)):
                raise ConfigError("stiffness_scale must be finite and >= 0 (1 intact, 1 - D damaged, 0 broken)")
        return np.where(self.stiff, s, 0.0)

    # ------------------------------------------------------------------ boundary conditions
    def add_group(self, name: str, index) -> np.ndarray:
        index = np.unique(np.asarray(index, dtype=np.int64))
        if index.size == 0:
            raise ConfigError(f"group {name!r} holds no particle")
        if index.min() < 0 or index.max() >= self.n:
            raise ConfigError(f"group {name!r}: particle index out of range [0, {self.n})")
        self.groups[name] = index
        return index

    def _group(self, name):
        try:
            return self.groups[name]
        except KeyError:
            raise ConfigError(f"no boundary group {name!r}; groups: {sorted(self.groups)}") from None

    def prescribe(self, name, ux=None, uy=None, rotation=None):
        """Prescribe displacement components of a group [m, m, rad]; None leaves a component as it is."""
        idx = self._group(name)
        for comp, v in ((UX, ux), (UY, uy), (ROT, rotation)):
            if v is not None:
                if not np.isfinite(v):
                    raise ConfigError(f"group {name!r}: prescribed value {v!r} must be finite")
                self.dof_mode[idx, comp] = 1
                self.dof_value[idx, comp] = float(v)
                self.f_ext[idx, comp] = 0.0

    def fix(self, name, x=True, y=True, rotation=True):
        """Hold the chosen components of a group at zero displacement."""
        self.prescribe(name, 0.0 if x else None, 0.0 if y else None, 0.0 if rotation else None)

    def set_force(self, name, fx=None, fy=None, moment=None):
        """Load a group by a total force [N] / moment [N m] shared equally by its particles; frees those
        components (as :meth:`dem.solver.explicit.Simulation.set_force`)."""
        idx = self._group(name)
        for comp, f in ((UX, fx), (UY, fy), (ROT, moment)):
            if f is not None:
                self.dof_mode[idx, comp] = 0
                self.f_ext[idx, comp] = float(f) / idx.size

    def release(self, name, x=True, y=True, rotation=True):
        idx = self._group(name)
        for comp, on in ((UX, x), (UY, y), (ROT, rotation)):
            if on:
                self.dof_mode[idx, comp] = 0
                self.f_ext[idx, comp] = 0.0

    # ------------------------------------------------------------------ singularity
    def _structural_check(self, s, free_mask):
        """Refuse floating clusters and under-held particles with a message naming them."""
        c = self.c
        active = s > 0
        ai, aj = c.i[active], c.j[active]
        n = self.n
        held = ~free_mask.reshape(n, 3)
        # 1) every cluster of particles linked by stiff contacts needs some prescribed component
        g = sp.coo_matrix((np.ones(ai.size), (ai, aj)), shape=(n, n))
        n_comp, label = connected_components(g, directed=False)
        has_support = np.zeros(n_comp, bool)
        np.logical_or.at(has_support, label, held.any(axis=1))
        bad = ~has_support[label]
        if bad.any():
            k = int(np.unique(label[bad]).size)
            raise SingularSystemError(
                f"singular stiffness: {int(bad.sum())} particle(s) in {k} cluster(s) are linked to no "
                f"prescribed degree of freedom (floating), e.g. particle {int(np.nonzero(bad)[0][0])}")
        # 2) a particle with all components free needs >= 2 stiff contacts, one with shear stiffness
        deg = np.bincount(ai, minlength=n) + np.bincount(aj, minlength=n)
        sh = active & (self.ks_eff > 0)
        deg_s = np.bincount(c.i[sh], minlength=n) + np.bincount(c.j[sh], minlength=n)
        free_all = ~held.any(axis=1)
        weak = free_all & ((deg < 2) | (deg_s < 1))
        if weak.any():
            raise SingularSystemError(
                f"singular stiffness: {int(weak.sum())} free particle(s) held by fewer than 2 stiff contacts "
                f"(or none with shear stiffness), e.g. particle {int(np.nonzero(weak)[0][0])}")
        free_rot = ~held[:, ROT]
        weak_rot = free_rot & (deg_s < 1)
        if weak_rot.any():
            raise SingularSystemError(
                f"singular stiffness: {int(weak_rot.sum())} particle(s) with a free rotation have no contact "
                f"with shear stiffness, e.g. particle {int(np.nonzero(weak_rot)[0][0])}")

    def _block_pattern(self, K_ff):
        key = self.dof_mode.tobytes()
        if self._bpat is None or self._bpat[0] != key:
            free = np.nonzero(self.dof_mode.ravel() == 0)[0]
            self._bpat = (key, BlockPattern(self.n, free, K_ff.indptr, K_ff.indices))
        return self._bpat[1]

    def _factorise(self, K_ff):
        fact = None
        try:
            if self.lu_solve == "block":
                fact = BlockLDL.factorise(self._block_pattern(K_ff), K_ff)
            if fact is None:  # "numba", "superlu", or a block order SuperLU did not keep (module docstring)
                lu = spla.splu(K_ff.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                               options={"SymmetricMode": True})
        except RuntimeError as e:  # "Factor is exactly singular"
            raise SingularSystemError(f"singular stiffness: {e}") from None
        piv = np.abs(fact.pivots) if fact is not None else np.abs(lu.U.diagonal())
        if piv.size and (not np.all(np.isfinite(piv)) or piv.min() <= PIVOT_TOL * piv.max()):
            raise SingularSystemError(
                f"singular stiffness: smallest pivot {piv.min():.3e} is {piv.min() / piv.max():.2e} of the "
                f"largest (threshold {PIVOT_TOL:g}); the network has a mechanism")
        self.n_factorisations += 1
        if fact is not None:
            return fact
        return lu if self.lu_solve == "superlu" else LUSolve(lu)

    # ------------------------------------------------------------------ solve
    def solve(self, stiffness_scale=None, *, method="auto", warm_start=False) -> StaticSolution:
        """Solve K u = f for the current boundary conditions.

        stiffness_scale: per-contact factor on kn, ks (None: 1). method: "auto" (reuse the kept
        factorisation directly when the stiffness is unchanged, else CG preconditioned by it while the set
        of contacts with s > 0 is unchanged, refactorising when CG is slow or that set changed), "direct"
        (always factorise a changed stiffness), "cg" (refactorise only when CG fails or that set changed).
        warm_start: start conjugate gradients from the previous solution with the same prescribed set
        (instead of the kept factorisation's solution): fewer iterations when the stiffness changes a little
        between solves (the fatigue integrator, :mod:`dem.solver.fatigue_cycles`); "extrapolate": from the linear
        extrapolation 2 u_k - u_(k-1) of the last two such solutions (for a sequence of small, similar
        stiffness changes it saves factorisations); the stopping test is the same.
        """
        if warm_start not in (False, True, "extrapolate"):
            raise ConfigError(f"warm_start = {warm_start!r}; allowed: False, True, 'extrapolate'")
        if method not in ("auto", "direct", "cg"):
            raise ConfigError(f"method = {method!r}; allowed: 'auto', 'direct', 'cg'")
        s = self._scale(stiffness_scale)
        L = self.l_ref
        mode = self.dof_mode.ravel()
        free = np.nonzero(mode == 0)[0]
        pres = np.nonzero(mode != 0)[0]
        u = np.zeros(self.ndof)
        val = self.dof_value.copy()
        val[:, ROT] *= L
        u[pres] = val.ravel()[pres]
        f = self.f_ext.copy()
        f[:, ROT] /= L
        f = f.ravel()
        mask_key = mode.tobytes()
        iters = 0
        refact = False
        if free.size:
            kept = self._fact
            same_scale = kept is not None and kept[0] == mask_key and np.array_equal(kept[1], s)
            K_ff = kept[3] if same_scale else self._free_stiffness(s, mode)
            rhs = f[free] - self._apply(s, u)[free]   # u holds the prescribed values only here
            same_mask = kept is not None and kept[0] == mask_key
            # the null space of K = sum s_c K_c (K_c >= 0) depends only on which s_c are > 0: while that
            # set is the factorised one, no new mechanism can appear and CG may reuse the factorisation
            same_support = same_mask and np.array_equal(kept[1] > 0, s > 0)
            if same_scale:
                u_f = kept[2].solve(rhs)
            elif same_support and method in ("auto", "cg"):
                x0 = None
                if warm_start and self._last is not None and self._last[0] == mask_key:
                    x0 = self._last[1].copy()
                    if warm_start == "extrapolate" and self._prev is not None and self._prev[0] == mask_key:
                        x0 += x0 - self._prev[1]
                u_f, iters = self._pcg(K_ff, rhs, kept[2], x0)
                if u_f is None or (method == "auto" and iters > self.refactor_iters):
                    self._structural_check(s, mode == 0)
                    lu = self._factorise(K_ff)
                    self._fact = (mask_key, s.copy(), lu, K_ff)
                    u_f = lu.solve(rhs)
                    refact = True
            else:
                self._structural_check(s, mode == 0)
                lu = self._factorise(K_ff)
                self._fact = (mask_key, s.copy(), lu, K_ff)
                u_f = lu.solve(rhs)
                refact = True
            res = np.linalg.norm(K_ff @ u_f - rhs)
            ref = np.linalg.norm(rhs) + _norm1(K_ff) * np.linalg.norm(u_f)
            if not np.all(np.isfinite(u_f)) or res > RESIDUAL_TOL * max(ref, 1e-300):
                raise SingularSystemError(f"singular or ill-conditioned stiffness: relative residual "
                                          f"{res / max(ref, 1e-300):.2e} > {RESIDUAL_TOL:g}")
            u[free] = u_f
            self._prev = self._last
            self._last = (mask_key, u_f.copy())
        return self._finish(u, s, iters, refact)

    def _pcg(self, K_ff, rhs, lu, x0=None):
        """Conjugate gradients on K_ff u = rhs preconditioned by the kept factorisation ``lu``.

        Dot products are plain reductions, not BLAS calls: a multi-threaded BLAS on a busy machine makes
        each 1-D dot product ~100 times slower than the preconditioner solve it sits next to.
        Returns (u or None when not converged, iterations).
        """
        def dot(a, b):
            return float(np.add.reduce(a * b))

        bnorm = math.sqrt(dot(rhs, rhs))
        if bnorm == 0.0:
            return np.zeros_like(rhs), 0
        tol = self.cg_rtol * bnorm
        maxiter = max(4 * self.refactor_iters, 50)
        if isinstance(lu, BlockLDL):  # the same loop in Numba (dem.solver.block_ldl.pcg_block)
            return lu.pcg(K_ff, rhs, x0, tol, maxiter)
        return pcg(K_ff.__matmul__, lu.solve, rhs, x0, tol, maxiter)

    def relative_displacements(self, sol: StaticSolution):
        """(delta_n, delta_s) [m] of every contact for the displacement increment of ``sol``, with the
        linearised kinematics of the module docstring (also for contacts that carry no stiffness)."""
        u = np.array(sol.u, dtype=np.float64)
        u[:, ROT] *= self.l_ref
        ue = u.ravel()[self._dofs]
        return np.einsum("mk,mk->m", self.Bn, ue), np.einsum("mk,mk->m", self.Bs, ue)

    def _finish(self, u, s, iters, refact):
        L = self.l_ref
        c = self.c
        ue = u[self._dofs]  # (m, 6), rotations scaled
        dfn = s * c.kn * np.einsum("mk,mk->m", self.Bn, ue)
        dfs = s * self.ks_eff * np.einsum("mk,mk->m", self.Bs, ue)
        fn = np.where(self.stiff, c.fn + dfn, 0.0)
        fs = np.where(self.stiff, c.fs + dfs, 0.0)
        # total contact force on each particle (same sums as the explicit force loop)
        fx = fn * self.nx - fs * self.ny
        fy = fn * self.ny + fs * self.nx
        n = self.n
        force = np.zeros((n, 3))
        force[:, 0] = np.bincount(c.i, fx, n) - np.bincount(c.j, fx, n)
        force[:, 1] = np.bincount(c.i, fy, n) - np.bincount(c.j, fy, n)
        force[:, 2] = np.bincount(c.i, self.a_i * fs, n) + np.bincount(c.j, self.a_j * fs, n)
        uu = u.reshape(n, 3).copy()
        uu[:, ROT] /= L
        return StaticSolution(uu, dfn, dfs, fn, fs, force, s, dict(self.groups), iters, refact)
