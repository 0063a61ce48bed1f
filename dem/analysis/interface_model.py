"""Interface model IM of the wedge-splitting test (thesis Section 4.4.3, eq 4.16-4.22; Section 4.5).

Two rigid halves (the asphalt concrete) joined by n equal springs (the interface), Figures 4.15-4.17.

Geometry (our statement of what the thesis leaves to its figures; every choice is an argument):

- x is horizontal, normal to the crack plane x = 0; y is vertical, y = 0 on the bottom face, y = H on top.
  The initial crack runs from the top down to y = H - a; the ligament L = H - a is the interface.
- Spring j (j = 1..n) is the unit of interface of length b_i = L/n; it sits at the centre of its unit,
  y^j = (j - 1/2) b_i.
- One half carries the opening force F_h (horizontal) and the vertical force F_v of the wedge at the load
  point (x_f, y_f): x_f is the horizontal distance from the crack plane, y_f the height above the bottom face.
  Default y_f = H (eq 4.20 refers the imposed opening to the height H) and x_f = 0.028 m (half the 56 mm
  groove of Section 4.4.1); the thesis states neither number.
- The bottom support sits on the crack plane at the bottom (x = 0, y = 0) and carries the vertical force
  only (Section 4.4.2.2: those particles move horizontally), so the moment balance (4.22) is taken about it.
- delta_h is the opening at the load point; the spring elongations follow eq 4.20 generalised to y_f,
  delta^j = delta_h - (y_f - y^j) tan(theta) (eq 4.20 itself when y_f = H); theta is the opening angle.
  The elongation is the whole opening of the interface (both halves), as eq 4.16-4.17 write it with
  eps = delta/w_i: the model parameter is the ratio E_i/w_i, not E_i or w_i alone.

Springs (Figure 4.17, eq 4.17-4.19): k_i = (E_i/w_i) b_i t; f_max = Sigma_i b_i t; the fracture energy of a
unit U_i = G_i b_i t = f_max delta_max / 2, so delta_max = 2 G_i / Sigma_i (independent of n) and
delta_e = f_max / k_i = Sigma_i / (E_i/w_i). Bilinear in tension: f = k_i (1 - D) delta, with the damage D of
the cohesive law (eq 4.14 form, never decreasing: unloading and reloading follow the damaged secant), zero
force beyond delta_max. Compression (delta < 0) is elastic, f = c_comp k_i delta, and never damages the
spring (the choice of the DEM cohesive law; the thesis is silent). Compression is not optional: the force
resultant must act at the height y_f + (F_v/F_h) x_f, above every spring, so the moment balance needs springs
in compression near the bottom (the hinge of the two halves).

Balance (eq 4.21, 4.22): F_h = sum_j f^j and y_f F_h + x_f F_v = sum_j f^j y^j. With F_v = c F_h this is one
equation for theta, R(theta) = sum_j f^j (y_f + c x_f - y^j) = 0, with c = tan(wedge angle / 2) (the WST
wedge: ``vertical_force="wedge"``, our default), c = tan(theta) (the thesis's literal "F_v = F_h tan(theta)",
``"opening_angle"``) or c = 0 (``"none"``). R is continuous in tan(theta), >= 0 at theta = 0 and < 0 once every
spring is in compression, so a root exists: found by scanning the hinge height over the ligament, then
bisection. Of several stable roots (R falling through zero) the one closest to the previous step's rotation
(scaled by the opening) is kept: a continuation along the loading path.

Units: m, N, Pa, N/m (G), rad. ``IM`` below is the only public state; the kernel is ``_im_path``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from dem.experiments.wst_cohesive import WEDGE_HALF_ANGLE

VERTICAL_FORCE = ("wedge", "opening_angle", "none")
DEFAULT_X_F = 0.028  #: m, half the 56 mm groove of Section 4.4.1 (a choice: the thesis gives no x_f)
#: rad, the full wedge angle of Sections 4.4.1, 4.4.2.2 (14 deg): twice the DEM servo's half-angle of eq 4.15
DEFAULT_WEDGE_ANGLE = 2.0 * WEDGE_HALF_ANGLE


# ------------------------------------------------------------------------------------------- parameters
@dataclass(frozen=True)
class IM:
    """Interface model of a WST (thesis 4.4.3). Lengths in m, E_i_over_w_i in Pa/m, Sigma_i in Pa, G_i in N/m.

    H: height of the IM (bottom face to the load line, y_f = H by default); a: initial crack (from the top);
    t: thickness; n_springs: resolution n; x_f, y_f: load point (y_f None -> H); vertical_force: wedge,
    opening_angle or none (see the module docstring); wedge_angle [rad]: full angle of the wedge;
    compression_factor: compressive stiffness / k_i; weights: None (equal springs, the thesis's IM) or n
    factors >= 0, spring j then has k_i w_j, f_max w_j and the same delta_e, delta_max (so U_i w_j): an
    interface whose strength varies along the ligament, e.g. as measured on a DEM band
    (:func:`weights_from_profile`).
    """

    H: float
    a: float
    t: float
    E_i_over_w_i: float
    Sigma_i: float
    G_i: float
    n_springs: int = 72
    x_f: float = DEFAULT_X_F
    y_f: float | None = None
    vertical_force: str = "wedge"
    wedge_angle: float = DEFAULT_WEDGE_ANGLE
    compression_factor: float = 1.0
    weights: tuple | None = None

    def __post_init__(self):
        for k in ("H", "t", "E_i_over_w_i", "Sigma_i", "G_i", "compression_factor"):
            v = getattr(self, k)
            if not (isinstance(v, (int, float, np.floating)) and math.isfinite(v) and v > 0):
                raise ValueError(f"IM.{k} = {v!r}; must be a finite number > 0")
        if not 0 <= self.a < self.H:
            raise ValueError(f"IM.a = {self.a!r} m; the initial crack must satisfy 0 <= a < H = {self.H!r} m")
        if not (isinstance(self.n_springs, (int, np.integer)) and self.n_springs >= 2):
            raise ValueError(f"IM.n_springs = {self.n_springs!r}; must be an integer >= 2")
        if self.vertical_force not in VERTICAL_FORCE:
            raise ValueError(f"IM.vertical_force = {self.vertical_force!r}; must be one of {', '.join(VERTICAL_FORCE)}")
        if not (math.isfinite(self.x_f) and self.x_f >= 0):
            raise ValueError(f"IM.x_f = {self.x_f!r} m; must be >= 0")
        if not 0 <= self.wedge_angle < math.pi:
            raise ValueError(f"IM.wedge_angle = {self.wedge_angle!r} rad; must be in [0, pi)")
        y_top = (self.H - self.a) * (1.0 - 0.5 / self.n_springs)
        if not self.load_height > y_top:
            raise ValueError(f"IM.y_f = {self.load_height!r} m; the load point must lie above the top spring "
                             f"(y_f > (H - a)(1 - 1/(2n)) = {y_top!r} m)")
        if self.weights is not None:
            w = np.asarray(self.weights, float)
            if w.shape != (self.n_springs,) or not np.all(np.isfinite(w)) or np.any(w < 0) or not np.any(w > 0):
                raise ValueError(f"IM.weights: {w.size} values; need n_springs = {self.n_springs} finite "
                                 "factors >= 0, not all zero")
            object.__setattr__(self, "weights", tuple(float(v) for v in w))  # hashable, comparable
        if not self.delta_max > self.delta_e:
            raise ValueError(f"IM: delta_max = 2 G_i/Sigma_i = {self.delta_max:.4g} m must exceed delta_e = "
                             f"Sigma_i/(E_i/w_i) = {self.delta_e:.4g} m (raise G_i or E_i/w_i, or lower Sigma_i)")

    # -- derived quantities, eq 4.17-4.19
    @property
    def load_height(self) -> float:
        """y_f [m]."""
        return float(self.H if self.y_f is None else self.y_f)

    @property
    def ligament(self) -> float:
        """L = H - a [m]."""
        return self.H - self.a

    @property
    def b_i(self) -> float:
        """Length of one interface unit, b_i = (H - a)/n [m]."""
        return self.ligament / self.n_springs

    @property
    def y_springs(self) -> np.ndarray:
        """y^j = (j - 1/2) b_i [m], j = 1..n."""
        return (np.arange(self.n_springs) + 0.5) * self.b_i

    @property
    def spring_weights(self) -> np.ndarray:
        """w_j [-] of the springs (ones for equal springs)."""
        if self.weights is None:
            return np.ones(self.n_springs)
        return np.asarray(self.weights, float)

    @property
    def k_i(self) -> float:
        """Eq 4.17: k_i = (E_i/w_i) (H - a) t / n [N/m]."""
        return self.E_i_over_w_i * self.b_i * self.t

    @property
    def f_max(self) -> float:
        """Eq 4.18: f_max = Sigma_i (H - a) t / n [N]."""
        return self.Sigma_i * self.b_i * self.t

    @property
    def delta_e(self) -> float:
        """Elongation at the peak of a spring, f_max / k_i = Sigma_i / (E_i/w_i) [m]."""
        return self.Sigma_i / self.E_i_over_w_i

    @property
    def delta_max(self) -> float:
        """Eq 4.19 solved: delta_max = 2 G_i t (H - a)/(n f_max) = 2 G_i / Sigma_i [m]."""
        return 2.0 * self.G_i / self.Sigma_i

    @property
    def mode_c(self) -> tuple[int, float]:
        """(mode, c) of the kernel: mode 0 F_v = c F_h; mode 1 F_v = tan(theta) F_h."""
        if self.vertical_force == "wedge":
            return 0, math.tan(0.5 * self.wedge_angle)
        if self.vertical_force == "none":
            return 0, 0.0
        return 1, 0.0

    def fracture_energy(self) -> float:
        """G_i (H - a) t sum(w_j) / n [J]: the energy of the whole interface."""
        return self.G_i * self.ligament * self.t * float(self.spring_weights.mean())

    def elastic_slope(self) -> float:
        """Exact initial slope dF_h/d delta_h [N/m] of the n springs (eq 4.20-4.22 with linear springs).

        With s_j = y_e - y^j, y_e = y_f + c x_f (mode wedge/none; the opening-angle mode has y_e -> y_f as
        theta -> 0) and d_j = y_f - y^j, the moment balance gives tan(theta) = delta_h sum w s / sum w d s
        when every spring is stretched or compressed with its k w_j (compression_factor = 1) and then
        F_h = k delta_h (sum w - sum w d sum w s / sum w d s).
        """
        mode, c = self.mode_c
        y = self.y_springs
        w = self.spring_weights
        s = self.load_height + (c * self.x_f if mode == 0 else 0.0) - y
        d = self.load_height - y
        return self.k_i * (w.sum() - (w * d).sum() * (w * s).sum() / (w * d * s).sum())


def continuum_elastic_slope(H, a, t, E_i_over_w_i, y_f=None, y_e=None):
    """Initial slope [N/m] of the IM with a continuous interface (n -> infinity), closed form.

    kappa = (E_i/w_i) t per unit length, L = H - a, opening u(y) = delta - (y_f - y) T:
    A1 = y_e L - L^2/2, B = y_f L - L^2/2, A2 = y_f y_e L - (y_f + y_e) L^2/2 + L^3/3,
    slope = kappa (L - A1 B / A2). y_f defaults to H, y_e (height of the force resultant) to y_f.
    """
    y_f = H if y_f is None else y_f
    y_e = y_f if y_e is None else y_e
    L = H - a
    kappa = E_i_over_w_i * t
    A1 = y_e * L - L**2 / 2
    B = y_f * L - L**2 / 2
    A2 = y_f * y_e * L - (y_f + y_e) * L**2 / 2 + L**3 / 3
    return kappa * (L - A1 * B / A2)


# ------------------------------------------------------------------------------------------ the kernel
@njit(cache=True)
def _spring_force(delta, kappa_old, k, kc, f_max, d_e, d_max):
    """Force [N] of one spring at elongation delta [m] with history kappa_old (largest past elongation)."""
    if delta <= 0.0:
        return kc * delta
    kap = delta if delta > kappa_old else kappa_old
    if kap <= d_e:
        return k * delta
    if kap >= d_max:
        return 0.0
    dmg = (d_max / kap) * (kap - d_e) / (d_max - d_e)
    return k * (1.0 - dmg) * delta


@njit(cache=True)
def _residual(T, delta_h, y, w, kappa, k, kc, f_max, d_e, d_max, y_f, x_f, mode, c):
    """R(T) = sum f^j (y_f + c x_f - y^j) [N m] and F_h = sum f^j [N] at tan(theta) = T (spring j: w_j x)."""
    ye = y_f + (c if mode == 0 else T) * x_f
    r = 0.0
    f_sum = 0.0
    for j in range(y.shape[0]):
        f = w[j] * _spring_force(delta_h - (y_f - y[j]) * T, kappa[j], k, kc, f_max, d_e, d_max)
        r += f * (ye - y[j])
        f_sum += f
    return r, f_sum


@njit(cache=True)
def _solve_step(delta_h, T_pred, y, w, kappa, k, kc, f_max, d_e, d_max, y_f, x_f, mode, c, n_scan):
    """tan(theta) of one imposed opening: the stable root of R nearest T_pred (T_pred < 0: the largest root)."""
    if delta_h <= 0.0:
        return 0.0
    y_lo = 0.0
    y_hi = y[y.shape[0] - 1]
    best = -1.0
    best_dist = 1e300
    # hinge heights from the bottom face to the top spring: T = delta_h / (y_f - y_c); T = 0 first
    t_prev = 0.0
    r_prev, _ = _residual(0.0, delta_h, y, w, kappa, k, kc, f_max, d_e, d_max, y_f, x_f, mode, c)
    for i in range(n_scan + 1):
        yc = y_lo + (y_hi - y_lo) * i / n_scan
        t_cur = delta_h / (y_f - yc)
        r_cur, _ = _residual(t_cur, delta_h, y, w, kappa, k, kc, f_max, d_e, d_max, y_f, x_f, mode, c)
        if r_prev >= 0.0 and r_cur < 0.0:
            lo, hi = t_prev, t_cur
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                if mid <= lo or mid >= hi:
                    break
                rm, _ = _residual(mid, delta_h, y, w, kappa, k, kc, f_max, d_e, d_max, y_f, x_f, mode, c)
                if rm >= 0.0:
                    lo = mid
                else:
                    hi = mid
            root = lo
            dist = abs(root - T_pred) if T_pred >= 0.0 else -root
            if dist < best_dist:
                best, best_dist = root, dist
        t_prev, r_prev = t_cur, r_cur
    if best < 0.0:  # R < 0 everywhere beyond T = 0 (cannot happen with elastic compression): no rotation
        best = 0.0
    return best


@njit(cache=True)
def _im_path(delta_h, y, w, k, kc, f_max, d_e, d_max, y_f, x_f, mode, c, n_scan):
    """Follow the imposed openings delta_h[:] (non-decreasing) [m] with springs at y [m] of weights w [-];
    returns F_h [N], tan(theta), kappa [m]."""
    n = y.shape[0]
    m = delta_h.shape[0]
    kappa = np.zeros(n)
    F = np.zeros(m)
    T = np.zeros(m)
    ratio = -1.0  # T / delta_h of the previous step (< 0: none yet)
    for s in range(m):
        d = delta_h[s]
        t_pred = ratio * d if ratio >= 0.0 else -1.0
        tt = _solve_step(d, t_pred, y, w, kappa, k, kc, f_max, d_e, d_max, y_f, x_f, mode, c, n_scan)
        f_sum = 0.0
        for j in range(n):
            dj = d - (y_f - y[j]) * tt
            f_sum += w[j] * _spring_force(dj, kappa[j], k, kc, f_max, d_e, d_max)
            if dj > kappa[j]:
                kappa[j] = dj
        F[s] = f_sum
        T[s] = tt
        if d > 0.0:
            ratio = tt / d
    return F, T, kappa


# ------------------------------------------------------------------------------ pure-Python reference
def im_path_reference(delta_h, im: IM, n_scan=None):
    """Slow NumPy reference of :func:`_im_path` (same algorithm, vectorised over the springs)."""
    y = im.y_springs
    w = im.spring_weights
    k, kc, fm, de, dm = im.k_i, im.compression_factor * im.k_i, im.f_max, im.delta_e, im.delta_max
    yf, xf = im.load_height, im.x_f
    mode, c = im.mode_c
    n_scan = 4 * im.n_springs if n_scan is None else n_scan
    kappa = np.zeros_like(y)

    def forces(T, d):
        dj = d - (yf - y) * T
        kap = np.maximum(kappa, dj)
        with np.errstate(divide="ignore", invalid="ignore"):
            dmg = np.where(kap <= de, 0.0, np.where(kap >= dm, 1.0, (dm / kap) * (kap - de) / (dm - de)))
        f = w * np.where(dj <= 0, kc * dj, np.where(kap >= dm, 0.0, k * (1 - dmg) * dj))
        return f, dj

    def R(T, d):
        f, _ = forces(T, d)
        return float(np.sum(f * (yf + (c if mode == 0 else T) * xf - y)))

    F, TT, ratio = [], [], -1.0
    for d in np.asarray(delta_h, float):
        if d <= 0:
            tt = 0.0
        else:
            t_pred = ratio * d if ratio >= 0 else -1.0
            grid = [0.0] + [d / (yf - y[-1] * i / n_scan) for i in range(n_scan + 1)]
            rs = [R(t, d) for t in grid]
            best, best_dist = -1.0, np.inf
            for i in range(len(grid) - 1):
                if rs[i] >= 0 and rs[i + 1] < 0:
                    lo, hi = grid[i], grid[i + 1]
                    for _ in range(200):
                        mid = 0.5 * (lo + hi)
                        if mid <= lo or mid >= hi:
                            break
                        lo, hi = (mid, hi) if R(mid, d) >= 0 else (lo, mid)
                    dist = abs(lo - t_pred) if t_pred >= 0 else -lo
                    if dist < best_dist:
                        best, best_dist = lo, dist
            tt = max(best, 0.0)
        f, dj = forces(tt, d)
        kappa = np.maximum(kappa, dj)
        F.append(f.sum())
        TT.append(tt)
        if d > 0:
            ratio = tt / d
    return np.array(F), np.array(TT), kappa


# ---------------------------------------------------------------------------------------- forward model
@dataclass(frozen=True)
class IMCurve:
    """Forward IM curve. delta_h [m], F_h [N], F_v [N], tan_theta [-], hinge_y [m] (zero-elongation height,
    -inf when the whole interface opens), kappa [m] (largest elongation of each spring at the end),
    dissipated [J] (damage energy of the springs at the end)."""

    delta_h: np.ndarray
    F_h: np.ndarray
    F_v: np.ndarray
    tan_theta: np.ndarray
    hinge_y: np.ndarray
    kappa: np.ndarray
    dissipated: float
    x_f: float = 0.0

    @property
    def peak(self) -> float:
        return float(np.max(self.F_h))

    @property
    def delta_at_peak(self) -> float:
        return float(self.delta_h[int(np.argmax(self.F_h))])

    def work(self) -> float:
        """Area under F_h(delta_h) [J] (trapezoids): the work of the opening force."""
        return float(np.trapezoid(self.F_h, self.delta_h))

    def work_vertical(self) -> float:
        """Work of the vertical force [J]: int F_v x_f d(theta) (the load point sinks as the halves rotate).

        Energy balance of the IM: work() + work_vertical() = dissipated + the energy left in the springs
        (zero after separation). So the area under F_h(delta_h) alone equals the fracture energy only when
        F_v does no work (vertical_force "none" or x_f = 0).
        """
        return float(np.trapezoid(self.F_v, self.x_f * np.arctan(self.tan_theta)))


def dissipated_energy(kappa, im: IM) -> float:
    """Damage energy [J] of springs loaded up to kappa (bilinear envelope minus the energy stored on the secant;
    spring j scaled by its weight w_j)."""
    kappa = np.asarray(kappa, float)
    fm, de, dm = im.f_max, im.delta_e, im.delta_max
    kap = np.clip(kappa, de, dm)
    f_env = fm * (dm - kap) / (dm - de)
    w_env = 0.5 * fm * de + 0.5 * (fm + f_env) * (kap - de)
    u = np.where(kappa <= de, 0.0, np.where(kappa >= dm, 0.5 * fm * dm, w_env - 0.5 * f_env * kap))
    return float((im.spring_weights * u).sum())


def default_openings(im: IM, n_steps=600, delta_end=None):
    """Openings [m] from 0 to delta_end: uniform up to 3 delta_max, then geometric (the long tail).

    delta_end defaults to the opening at which the spring just above the bottom one reaches delta_max with
    the hinge on the bottom spring, delta_max (y_f - y^1)/b_i: the end of the curve (complete separation).
    """
    dm = im.delta_max
    if delta_end is None:
        delta_end = 1.05 * dm * (im.load_height - 0.5 * im.b_i) / im.b_i
    n1 = max(n_steps // 2, 2)
    d1 = np.linspace(0.0, min(3.0 * dm, delta_end), n1)
    if delta_end <= 3.0 * dm:
        return np.linspace(0.0, delta_end, n_steps)
    d2 = np.geomspace(3.0 * dm, delta_end, n_steps - n1 + 1)[1:]
    return np.concatenate([d1, d2])


def im_curve(im: IM, delta_h=None, *, n_steps=600, n_scan=None) -> IMCurve:
    """The IM's F_h(delta_h) along non-decreasing imposed openings delta_h [m] (default: default_openings)."""
    d = default_openings(im, n_steps) if delta_h is None else np.ascontiguousarray(delta_h, dtype=float)
    if d.ndim != 1 or d.size < 2 or np.any(np.diff(d) < 0) or d[0] < 0 or not np.all(np.isfinite(d)):
        raise ValueError("delta_h must be a finite, non-negative, non-decreasing 1-D array of >= 2 openings [m]")
    mode, c = im.mode_c
    n_scan = 4 * im.n_springs if n_scan is None else int(n_scan)
    F, T, kappa = _im_path(d, im.y_springs, im.spring_weights, im.k_i, im.compression_factor * im.k_i, im.f_max,
                           im.delta_e, im.delta_max, im.load_height, im.x_f, mode, c, n_scan)
    Fv = F * (np.full_like(F, c) if mode == 0 else T)
    with np.errstate(divide="ignore"):
        hinge = np.where(T > 0, im.load_height - d / np.where(T > 0, T, 1.0), -np.inf)
    return IMCurve(d, F, Fv, T, hinge, kappa, dissipated_energy(kappa, im), im.x_f)


def opening_at(curve: IMCurve, im: IM, y):
    """Opening [m] at height y [m] along the curve (similar triangles, Section 4.4.3.3)."""
    return curve.delta_h - (im.load_height - y) * curve.tan_theta


def weights_from_profile(im: IM, edges, force, stress=None) -> tuple:
    """Spring weights w_j [-] from a strength profile along the ligament: ``force`` [N] carried in bins of
    height ``edges`` [m] (above the bottom face, as the springs' y^j), e.g. the force a DEM band carries
    across its crack plane at the peak of a uniform-opening test
    (:func:`dem.analysis.crack_plane.plane_force_profile`). Spring j takes q_j, the force per unit height of
    the bin that holds y^j (the nearest bin outside the profile): w_j = q_j / (stress t) with ``stress``
    [Pa] given (spring j then peaks at q_j b_i when Sigma_i = stress), else q_j / mean(q) (mean 1: the
    IM keeps its mean strength Sigma_i and places it where the profile does)."""
    e = np.asarray(edges, float)
    f = np.asarray(force, float)
    if e.ndim != 1 or e.size != f.size + 1 or f.size < 1 or np.any(np.diff(e) <= 0):
        raise ValueError(f"edges ({e.size}) must rise and hold one more value than force ({f.size})")
    q = f / np.diff(e)
    b = np.clip(np.searchsorted(e, im.y_springs, side="right") - 1, 0, f.size - 1)
    w = q[b]
    if np.any(w < 0) or not np.any(w > 0):
        raise ValueError("the profile must carry tension (force >= 0 in every bin the springs use, not all zero)")
    if stress is None:
        return tuple(w / w.mean())
    if not stress > 0:
        raise ValueError(f"stress = {stress!r} Pa; it must be > 0")
    return tuple(w / (stress * im.t))


def band_law_from_curve(delta_h, F_h, L, t, elastic_fraction=0.5) -> dict:
    """The bilinear law of Figure 4.17 read off a uniform-opening test of a band (a DTT with whole-face grips:
    every point of the ligament L [m] opens by delta_h): Sigma_i = F_h,max / (L t) [Pa], G_i = area under
    F_h(delta_h) / (L t) [N/m] (the curve must reach complete separation) and E_i/w_i [Pa/m], the slope of a
    line through the origin fitted to the rising branch below ``elastic_fraction`` x F_h,max, / (L t)."""
    d = np.asarray(delta_h, float)
    f = np.asarray(F_h, float)
    if d.shape != f.shape or d.ndim != 1 or d.size < 3:
        raise ValueError("delta_h and F_h must be 1-D arrays of the same length (>= 3)")
    if not (L > 0 and t > 0):
        raise ValueError(f"L = {L!r} m and t = {t!r} m must be > 0")
    k = int(np.argmax(f))
    rise = (np.arange(f.size) <= k) & (f > 0) & (f <= elastic_fraction * f[k]) & (d > 0)
    if rise.sum() < 2:
        raise ValueError("fewer than 2 points on the rising branch below elastic_fraction x F_h,max")
    slope = float(np.sum(d[rise] * f[rise]) / np.sum(d[rise] ** 2))
    return {"E_i_over_w_i": slope / (L * t), "Sigma_i": float(f[k]) / (L * t),
            "G_i": float(np.trapezoid(f, d)) / (L * t), "delta_at_peak": float(d[k]),
            "end_fraction": float(f[-1] / f[k])}


# ------------------------------------------------------------------------------------ homogeneous IM
def homogeneous_curve(delta_h, L, t, E_i_over_w_i, Sigma_i, G_i):
    """Homogeneous IM (thesis 4.5, Figure 4.25): every spring of a ligament L [m] opens by delta_h at once.

    F_h = L t sigma(delta_h) [N]: the spring law itself, the triangle of Figure 4.17 scaled by the ligament
    area (slope (E_i/w_i) L t, peak Sigma_i L t at delta_e = Sigma_i/(E_i/w_i), zero at delta_max =
    2 G_i/Sigma_i; area G_i L t). Monotonic opening. Divide by L t for the stress of Figure 4.25.
    """
    d = np.asarray(delta_h, float)
    de, dm = Sigma_i / E_i_over_w_i, 2.0 * G_i / Sigma_i
    if not dm > de:
        raise ValueError(f"delta_max = {dm:.4g} m must exceed delta_e = {de:.4g} m")
    s = np.where(d <= de, E_i_over_w_i * d, np.where(d >= dm, 0.0, Sigma_i * (dm - d) / (dm - de)))
    return L * t * np.where(d < 0, E_i_over_w_i * d, s)


# ------------------------------------------------------------------------------------- convergence in n
def convergence_study(base: IM, n_values, n_ref=1000, n_points=400, tolerance=0.01, delta_end=None):
    """F_h(delta_h) for each n against a reference n_ref on a common opening grid (Figure 4.18).

    Error measures per n: ``l2`` = ||F_n - F_ref||_2 / ||F_ref||_2 on the grid, ``peak`` =
    |max F_n - max F_ref| / max F_ref. Criterion: n is converged when both are <= tolerance; ``converged_n``
    is the smallest n of n_values such that it and every larger n of the list are converged (None if none).
    The grid runs to delta_end [m] (default 6 delta_max: the whole of Figure 4.18's softening).
    """
    from dataclasses import replace

    delta_end = 6.0 * base.delta_max if delta_end is None else delta_end
    d = np.linspace(0.0, delta_end, n_points)
    ref = im_curve(replace(base, n_springs=int(n_ref)), d)
    rows = []
    for n in sorted(int(v) for v in n_values):
        c = im_curve(replace(base, n_springs=n), d)
        l2 = float(np.linalg.norm(c.F_h - ref.F_h) / np.linalg.norm(ref.F_h))
        pk = float(abs(c.peak - ref.peak) / ref.peak)
        rows.append({"n": n, "l2": l2, "peak": pk, "F_h": c.F_h, "converged": l2 <= tolerance and pk <= tolerance})
    conv = None
    for i in range(len(rows)):
        if all(r["converged"] for r in rows[i:]):
            conv = rows[i]["n"]
            break
    return {"delta_h": d, "reference": ref.F_h, "n_ref": int(n_ref), "rows": rows, "converged_n": conv,
            "tolerance": tolerance}


# ----------------------------------------------------------------------------------------------- the fit
def _initial_guess(delta_h, F_h, H, a, t, base_kwargs):
    """(E_i/w_i, Sigma_i, G_i) from the curve: initial slope, area over the ligament, peak (scaled)."""
    ipk = int(np.argmax(F_h))
    fpk = float(F_h[ipk])
    pre = (np.arange(F_h.size) <= ipk) & (F_h <= 0.5 * fpk) & (delta_h > 0)
    if np.count_nonzero(pre) >= 2:
        slope = float(np.sum(F_h[pre] * delta_h[pre]) / np.sum(delta_h[pre] ** 2))
    else:
        slope = fpk / max(float(delta_h[ipk]), 1e-12)
    unit = IM(H=H, a=a, t=t, E_i_over_w_i=1.0, Sigma_i=1e-9, G_i=1.0, **base_kwargs)
    e_w = slope / unit.elastic_slope()
    g = max(float(np.trapezoid(F_h, delta_h)) / ((H - a) * t), 1e-9)
    sigma = 2.0 * fpk / ((H - a) * t)
    for _ in range(3):  # the peak is roughly proportional to Sigma_i at fixed stiffness and energy
        sigma = min(sigma, 0.9 * math.sqrt(2.0 * g * e_w))  # keep delta_max > delta_e
        im = IM(H=H, a=a, t=t, E_i_over_w_i=e_w, Sigma_i=sigma, G_i=g, **base_kwargs)
        pk = im_curve(im, np.linspace(0, float(delta_h.max()), 200)).peak
        sigma *= fpk / pk
    sigma = min(sigma, 0.9 * math.sqrt(2.0 * g * e_w))
    return e_w, sigma, g


def fit_im(delta_h, F_h, H, a, t, n_springs=72, *, x_f=DEFAULT_X_F, y_f=None, vertical_force="wedge",
           wedge_angle=DEFAULT_WEDGE_ANGLE, compression_factor=1.0, n_grid=400, p0=None, w_i=None):
    """Least-squares fit of (E_i/w_i, Sigma_i, G_i) to a measured F_h(delta_h) curve (Section 4.4.4).

    delta_h [m] and F_h [N] are the curve (any order; sorted by delta_h here); H, a, t [m] the IM geometry.
    The model runs on n_grid uniform openings up to max(delta_h) and is interpolated at the data; the
    residuals are (F_model - F_data) / max(F_data). Parameters are fitted in log space (scipy least_squares,
    trf). p0: optional (E_i/w_i, Sigma_i, G_i) start (default from the initial slope, the peak and the area).
    w_i [m], if given, adds E_i = (E_i/w_i) w_i to the result.
    Returns dict(E_i_over_w_i [Pa/m], Sigma_i [Pa], G_i [N/m], residual (RMS of the scaled residuals),
    std_* (1-sigma from the Jacobian), n_springs, peak_data, peak_model, success, nfev, p0, and the fitted
    curve model_delta_h [m], model_F_h [N] for figures).
    """
    from scipy import optimize

    d = np.asarray(delta_h, float).ravel()
    f = np.asarray(F_h, float).ravel()
    ok = np.isfinite(d) & np.isfinite(f)
    d, f = d[ok], f[ok]
    order = np.argsort(d, kind="stable")
    d, f = d[order], f[order]
    if d.size < 5:
        raise ValueError(f"need at least 5 finite (delta_h, F_h) points, got {d.size}")
    if not f.max() > 0:
        raise ValueError("F_h must have a positive peak")
    base = dict(n_springs=int(n_springs), x_f=x_f, y_f=y_f, vertical_force=vertical_force, wedge_angle=wedge_angle,
                compression_factor=compression_factor)
    p0 = _initial_guess(d, f, H, a, t, base) if p0 is None else tuple(float(v) for v in p0)
    grid = np.linspace(0.0, float(d.max()), int(n_grid))
    scale = float(f.max())

    def model(logp):
        e_w, s, g = np.exp(logp)
        try:
            im = IM(H=H, a=a, t=t, E_i_over_w_i=e_w, Sigma_i=s, G_i=g, **base)
        except ValueError:  # delta_max <= delta_e: a spring law without softening, outside the model
            return None
        return np.interp(d, grid, im_curve(im, grid).F_h)

    def resid(logp):
        m = model(logp)
        return np.full(d.size, 10.0) if m is None else (m - f) / scale

    x0 = np.log(np.asarray(p0))
    sol = optimize.least_squares(resid, x0, method="trf", diff_step=1e-3, x_scale=1.0, max_nfev=300)
    e_w, s, g = np.exp(sol.x)
    r = sol.fun
    dof = max(d.size - 3, 1)
    try:
        cov = np.linalg.inv(sol.jac.T @ sol.jac) * float(r @ r) / dof
        std_log = np.sqrt(np.clip(np.diag(cov), 0, None))
    except np.linalg.LinAlgError:
        std_log = np.full(3, np.nan)
    im = IM(H=H, a=a, t=t, E_i_over_w_i=e_w, Sigma_i=s, G_i=g, **base)
    best = im_curve(im, grid)
    out = {"E_i_over_w_i": float(e_w), "Sigma_i": float(s), "G_i": float(g),
           "residual": float(np.sqrt(np.mean(r**2))),
           "std_E_i_over_w_i": float(e_w * std_log[0]), "std_Sigma_i": float(s * std_log[1]),
           "std_G_i": float(g * std_log[2]), "n_springs": int(n_springs), "peak_data": scale,
           "peak_model": best.peak, "success": bool(sol.success), "nfev": int(sol.nfev),
           "model_delta_h": grid.tolist(), "model_F_h": best.F_h.tolist(),
           "p0": [float(v) for v in p0], "H": H, "a": a, "t": t, "x_f": x_f, "y_f": im.load_height,
           "vertical_force": vertical_force}
    if w_i is not None:
        out["E_i"] = float(e_w * w_i)
    return out


# --------------------------------------------------------------------- DEM input -> IM output relations
def linear_relation(x, y, through_origin=True):
    """Slope of y against x by least squares, with its standard error (Tables 4.1-4.4, wst_int.*_slope).

    x: DEM inputs (E_int, Sigma_int, G_int), y: the IM outputs fitted to the DEM mean curves; pairs with a
    non-finite member are dropped. through_origin=True fits y = s x (the thesis's E_i = E_int, Sigma_i =
    1.16 Sigma_int; one pair gives s = y / x with stderr nan); False fits y = s x + b (three pairs or more).
    Returns dict(slope, stderr, intercept, intercept_stderr, r2, n).
    """
    x = np.asarray(x, float).ravel()
    y = np.asarray(y, float).ravel()
    if x.shape != y.shape:
        raise ValueError(f"x and y must pair up, got {x.size} and {y.size} values")
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    need = 1 if through_origin else 3
    if x.size < need:
        raise ValueError(f"need at least {need} finite (x, y) pairs, got {x.size}")
    if through_origin:
        s = float(np.dot(x, y) / np.dot(x, x))
        r = y - s * x
        se = float(np.sqrt((r @ r) / (x.size - 1) / (x @ x))) if x.size > 1 else math.nan
        b, bse = 0.0, 0.0
    else:
        A = np.column_stack([x, np.ones_like(x)])
        (s, b), *_ = np.linalg.lstsq(A, y, rcond=None)
        r = y - (s * x + b)
        cov = np.linalg.inv(A.T @ A) * (r @ r) / (x.size - 2)
        se, bse = float(np.sqrt(cov[0, 0])), float(np.sqrt(cov[1, 1]))
        s, b = float(s), float(b)
    ss = float(np.sum((y - y.mean()) ** 2))
    r2 = 1.0 - float(r @ r) / ss if ss > 0 else 1.0
    return {"slope": s, "stderr": se, "intercept": b, "intercept_stderr": bse, "r2": r2, "n": int(x.size)}
