"""Linear contact bond (thesis Section 3.2, eq 3.5; Potyondy & Cundall's bonded-particle model, PFC "contact bond").

A bond is a bar of cross-section ``t * 2 min(R_i, R_j)`` and length ``R_i + R_j`` along the contact normal:
``kn = E_cmod * t * 2 min(R_i, R_j) / (R_i + R_j)`` and ``ks = kn / k_ratio`` (eq 3.5).
The normal force follows the current normal displacement, ``fn = kn * delta_n`` (tension and compression);
the shear force is incremental, ``fs += ks * d(delta_s)``. The bond breaks when the tensile normal force
reaches ``fn_max`` (mode tension) or, failing that, when ``|fs|`` reaches ``fs_max`` (mode shear); then the
forces are set to zero (thesis: "the contact forces are automatically set to zero") and the contact follows
the linear frictional law (a) (:mod:`dem.laws.linear`) with the same stiffnesses.
Strengths given as stresses convert with ``f = sigma * 2 t min(R_i, R_j)`` (eq 4.11).
Sign convention and units: see :mod:`dem.laws`.
"""
from numba import njit

from dem.laws import BREAK_SHEAR, BREAK_TENSION

PARAM = ()  #: the law keeps no state in ``Contacts.param``


@njit(cache=True)
def stiffness(e_cmod, thickness, r_i, r_j, k_ratio):
    """Eq 3.5: (kn, ks) [N/m] from the contact modulus e_cmod [Pa], thickness [m], radii [m]."""
    r_min = r_i if r_i < r_j else r_j
    kn = e_cmod * thickness * 2.0 * r_min / (r_i + r_j)
    return kn, kn / k_ratio


@njit(cache=True)
def strength_from_stress(sigma, thickness, r_i, r_j):
    """Eq 4.11: contact strength [N] from a strength in stress units [Pa]."""
    r_min = r_i if r_i < r_j else r_j
    return sigma * 2.0 * thickness * r_min


@njit(cache=True)
def forces(kn, ks, fs_old, delta_n, d_delta_s):
    """Intact-bond forces (fn, fs) [N] on particle i for normal displacement delta_n and shear increment."""
    return kn * delta_n, fs_old + ks * d_delta_s


@njit(cache=True)
def break_mode(fn, fs, fn_max, fs_max):
    """0 if the bond holds, BREAK_TENSION if fn >= fn_max, else BREAK_SHEAR if |fs| >= fs_max."""
    if fn >= fn_max:
        return BREAK_TENSION
    if abs(fs) >= fs_max:
        return BREAK_SHEAR
    return 0


@njit(cache=True)
def released_energy(kn, ks, fn, fs):
    """Energy [J] a bond's springs hold when it breaks at forces fn, fs [N] and its forces are set to
    zero: fn^2 / (2 kn) for a tensile fn (a compressed contact keeps its normal spring under law (a))
    plus fs^2 / (2 ks). Lost from the springs without passing to the particles: the solver books it as
    dissipated by rupture (:mod:`dem.solver.kernels`)."""
    e = 0.5 * fn * fn / kn if fn > 0.0 and kn > 0.0 else 0.0
    if ks > 0.0:
        e += 0.5 * fs * fs / ks
    return e


def reference(c, ct, d, delta_n, d_delta_s):
    """Pure-Python reference of the force loop's bond branch (arguments and result: :mod:`dem.laws.registry`);
    a breaking bond releases its springs' energy (:func:`released_energy`)."""
    kn, ks = ct["kn"][c], ct["ks"][c]
    f_n, f_s = forces.py_func(kn, ks, ct["fs"][c], delta_n, d_delta_s)
    mode = break_mode.py_func(f_n, f_s, ct["fn_max"][c], ct["fs_max"][c])
    return f_n, f_s, True, mode, released_energy.py_func(kn, ks, f_n, f_s) if mode != 0 else 0.0
