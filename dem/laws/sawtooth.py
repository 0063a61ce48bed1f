"""Saw-tooth approximation of the bilinear cohesive law for the sequentially linear solver (thesis Section
4.3.1, eq 4.6-4.14; Rots-type saw-tooth, energy-regularised).

Along the force direction (theta fixed, eq 4.7-4.8) the bilinear law (:mod:`dem.laws.cohesive`) rises with
k_e (eq 4.9) to f_max (eq 4.10) at delta_e = f_max / k_e and softens linearly to 0 at
delta_max = 2 U_c / f_max (eq 4.12); its area is U_c (eq 4.13). A sequentially linear analysis needs a
law made of linear branches: N secant teeth. Tooth i (i = 0 .. N-1) has the secant stiffness
k_i = (1 - D_i) k_e and its peak (delta_i, f_i), f_i = k_i delta_i; there the contact steps down to tooth
i + 1 (tooth N: broken, k = 0). Tooth 0 is the intact contact (D_0 = 0, delta_0 = delta_e, f_0 = f_max).

The peaks lie about a softening line from (delta_e, f_max) to (delta_u, 0), spaced geometrically in
displacement, delta_i = delta_e r^i with r = (delta_u / delta_e)^(1/N): just after a drop the saw-tooth
carries f_i / r where the line carries about f_(i-1), and for a linear softening this ripple, about
(1 - 1/r) f_max, is then the same over the whole branch (equal spacing, with delta_max / delta_e ~ 10^2 -
10^4 for the thesis's contacts, puts most of it in the first drop). Each peak i >= 1 is lifted above the
line by half the ripple below it (a ripple band about the law, after Rots et al.'s saw-tooth; never above
the tooth before). Then delta_u is set so that the work along the monotone saw-tooth path,

    A = sum_i 1/2 k_i (delta_i^2 - delta_(i-1)^2)      (delta_(-1) = 0),

which is also the sum of the energies lost at the drops, sum_i 1/2 (k_i - k_(i+1)) delta_i^2, equals U_c
exactly (the energy regularisation). As N doubles, the envelope of the peaks -> the bilinear law at first
order (the ripple) and delta_u -> delta_max at second order (tests/test_sequentially_linear.py).
On a small cohesive plate (182 disks, sigma 4 MPa, G_c 100 N/m, a = 2 mm) the peak force is
25.0, 28.8, 29.7, 30.0, 29.9 kN with 4, 8, 16, 32, 64 teeth (equal spacing without the lift: 18.8, 21.4,
23.6, 26.1, 27.8 kN); the work to 0.05 F_max still moves 6 % from 32 to 64 teeth.

``peaks = "line"`` keeps the geometric spacing and puts every peak on the softening line (no lift: the
teeth lie under the law and delta_u stretches at first order). On the cohesive WST of docs/quasi_static.md
(241 disks, the 4.3.2 contact values) it converges faster than the band: the peak force changes by 0.16 %
and 0.06 % from 32 to 64 to 128 teeth (band: 1.3 % and 1.6 %); the WST's quasi-static default
(:data:`dem.experiments.wst_cohesive_quasi_static.DEFAULT_TOOTH_PEAKS`) is "line".

A contact whose U_c does not exceed the elastic energy f_max delta_e / 2 is brittle (one tooth), as in
:func:`dem.laws.cohesive.forces`.

Units: N, m, J.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from dem.errors import ConfigError

#: where the teeth's peaks lie: "band" (lifted by half the ripple below them) or "line" (on the softening line)
PEAKS = ("band", "line")


@dataclass(frozen=True)
class Teeth:
    """One contact's saw-tooth along its force direction (module docstring).

    delta_peak: (N,) delta_i [m]; force_peak: (N,) f_i [N]; scale: (N + 1,) 1 - D_i [-] (scale[N] = 0);
    delta_u: end of the teeth's softening line [m]; u_c [J]; k_e [N/m]; f_max [N].
    """

    delta_peak: np.ndarray
    force_peak: np.ndarray
    scale: np.ndarray
    delta_u: float
    u_c: float
    k_e: float
    f_max: float

    @property
    def n_teeth(self) -> int:
        return int(self.delta_peak.size)

    def work(self) -> float:
        """Work along the monotone saw-tooth path to rupture [J]: the area under it."""
        k = self.scale[:-1] * self.k_e
        d = self.delta_peak
        d_prev = np.concatenate([[0.0], d[:-1]])
        return float(np.sum(0.5 * k * (d * d - d_prev * d_prev)))

    def drops(self) -> np.ndarray:
        """Energy [J] lost at each drop from tooth i to i + 1 at delta_i: 1/2 (k_i - k_(i+1)) delta_i^2."""
        k = self.scale * self.k_e
        return 0.5 * (k[:-1] - k[1:]) * self.delta_peak**2

    def path(self):
        """(delta [m], force [N]) of the monotone displacement-controlled path: 0, then for each tooth its
        peak and the drop to the next tooth at the same displacement."""
        k = self.scale * self.k_e
        d = np.repeat(self.delta_peak, 2)
        f = np.column_stack([self.force_peak, k[1:] * self.delta_peak]).ravel()
        return np.concatenate([[0.0], d]), np.concatenate([[0.0], f])


def _peaks(delta_e, delta_u, f_max, n, peaks="band"):
    """Peaks (delta_i, f_i), i = 0 .. n-1 (module docstring): delta_i = delta_e r^i with
    r = (delta_u / delta_e)^(1/n); f_i the softening line's value at delta_i, for ``peaks = "band"``
    lifted by half the ripple below it, f_line(delta_(i-1)) - f_line(delta_i) delta_(i-1) / delta_i
    (f_0 = f_max), and never above the tooth before."""
    d = delta_e * (delta_u / delta_e) ** (np.arange(n) / n)
    line = f_max * (delta_u - d) / (delta_u - delta_e)
    f = line.copy()
    f[0] = f_max
    if peaks == "band":
        f[1:] += 0.5 * (line[:-1] - line[1:] * d[:-1] / d[1:])
    return d, np.minimum.accumulate(f)


def _work(delta_e, delta_u, f_max, n, peaks="band"):
    d, f = _peaks(delta_e, delta_u, f_max, n, peaks)
    d_prev = np.concatenate([[0.0], d[:-1]])
    return float(np.sum(0.5 * (f / d) * (d * d - d_prev * d_prev)))


def teeth(k_e, f_max, u_c, n_teeth, peaks="band") -> Teeth:
    """The energy-regularised saw-tooth of a bilinear law k_e [N/m], f_max [N], U_c [J] with n_teeth teeth;
    peaks: "band" (lifted by half the ripple) or "line" (on the softening line; module docstring)."""
    if peaks not in PEAKS:
        raise ConfigError(f"peaks = {peaks!r}; allowed: {', '.join(PEAKS)}")
    if not (k_e > 0 and f_max > 0 and u_c > 0):
        raise ConfigError(f"saw-tooth: k_e = {k_e!r} N/m, f_max = {f_max!r} N, U_c = {u_c!r} J must be > 0")
    n = int(n_teeth)
    if n < 2 or n != n_teeth:
        raise ConfigError(f"n_teeth = {n_teeth!r}; the saw-tooth needs an integer >= 2 teeth (one tooth is the "
                          f"brittle law)")
    delta_e = f_max / k_e
    delta_max = 2.0 * u_c / f_max
    if delta_max <= delta_e:  # brittle: the elastic tooth only
        return Teeth(np.array([delta_e]), np.array([f_max]), np.array([1.0, 0.0]), delta_e, u_c, k_e, f_max)
    lo = delta_max
    hi = 2.0 * delta_max
    while _work(delta_e, hi, f_max, n, peaks) < u_c:
        hi *= 2.0
    delta_u = brentq(lambda du: _work(delta_e, du, f_max, n, peaks) - u_c, lo, hi, xtol=1e-15 * delta_max,
                     rtol=1e-15)
    d, f = _peaks(delta_e, delta_u, f_max, n, peaks)
    d[0] = delta_e
    scale = np.concatenate([(f / d) / k_e, [0.0]])
    scale[0] = 1.0
    return Teeth(d, f, scale, float(delta_u), float(u_c), float(k_e), float(f_max))


def bilinear_force(delta, k_e, f_max, u_c):
    """Force [N] of the bilinear envelope (Figure C.1) at displacements delta [m] along the force direction."""
    delta = np.asarray(delta, float)
    delta_e = f_max / k_e
    delta_max = max(2.0 * u_c / f_max, delta_e)
    soft = f_max * (delta_max - delta) / (delta_max - delta_e) if delta_max > delta_e else 0.0 * delta
    return np.where(delta <= delta_e, k_e * delta, np.where(delta >= delta_max, 0.0, soft))


def envelope_error(t: Teeth, n_samples=4001) -> float:
    """Largest |envelope of the peaks - bilinear law| / f_max over [0, max(delta_u, delta_max)] [-]; the
    envelope is the elastic rise, then the line through the peaks down to (delta_u, 0)."""
    delta_max = 2.0 * t.u_c / t.f_max
    x = np.linspace(0.0, max(t.delta_u, delta_max), n_samples)
    xe = np.concatenate([[0.0], t.delta_peak, [t.delta_u]])
    fe = np.concatenate([[0.0], t.force_peak, [0.0]])
    env = np.interp(x, xe, fe, right=0.0)
    return float(np.max(np.abs(env - bilinear_force(x, t.k_e, t.f_max, t.u_c))) / t.f_max)
