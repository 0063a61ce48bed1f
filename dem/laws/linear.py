"""Linear frictional contact, law (a) (thesis Section 3.2, eq 3.1-3.2 without the bond; PFC linear model).

Normal: compression-only spring ``fn = kn * min(delta_n, 0)`` (fn < 0 is compression).
Shear: incremental spring ``fs += ks * d(delta_s)``, capped by Coulomb's limit ``|fs| <= mu * |fn|``;
a contact that opens (delta_n >= 0) carries nothing and forgets its shear force.
Sign convention and units: see :mod:`dem.laws`.
"""
from numba import njit

PARAM = ()  #: the law keeps no state in ``Contacts.param``


@njit(cache=True)
def normal_force(kn, delta_n):
    """Normal force [N] on particle i along n for normal displacement delta_n [m]; never tensile."""
    if delta_n < 0.0:
        return kn * delta_n
    return 0.0


@njit(cache=True)
def shear_force(ks, mu, fs_old, d_delta_s, fn):
    """Shear force [N] after a tangential displacement increment d_delta_s [m].

    fn: the normal force of the same step [N] (<= 0); the Coulomb limit is mu * |fn|.
    """
    if fn >= 0.0:
        return 0.0
    fs = fs_old + ks * d_delta_s
    lim = -mu * fn
    if fs > lim:
        return lim
    if fs < -lim:
        return -lim
    return fs


@njit(cache=True)
def slip_energy(ks, fs_old, d_delta_s, fs):
    """Energy [J] dissipated by Coulomb slip in a step: the mean of the step's old and new shear forces
    fs_old, fs [N] times the slip, (fs_old + ks d_delta_s - fs) / ks (the part of the increment the capped
    spring did not take): the work of the mean force over the increment less the change of the spring's
    energy fs^2 / (2 ks). 0 when the contact sticks, and 0 when it carries no shear force (mu = 0).
    A contact that opens and forgets its shear force (fs = 0) releases fs_old^2 / (2 ks) plus the step's
    O(dt) work, which this also gives."""
    trial = fs_old + ks * d_delta_s
    if trial == fs or not ks > 0.0:
        return 0.0
    return 0.5 * (fs_old + fs) * (trial - fs) / ks


def reference(c, ct, d, delta_n, d_delta_s):
    """Pure-Python reference of the force loop's law (a) branch (arguments and result:
    :mod:`dem.laws.registry`): Coulomb slip, and the shear spring a contact forgets when it opens."""
    kn, ks, fs_old = ct["kn"][c], ct["ks"][c], ct["fs"][c]
    if delta_n < 0.0:
        f_n = normal_force.py_func(kn, delta_n)
        f_s = shear_force.py_func(ks, ct["mu"][c], fs_old, d_delta_s, f_n)
        return f_n, f_s, True, 0, slip_energy.py_func(ks, fs_old, d_delta_s, f_s)
    return 0.0, 0.0, False, 0, slip_energy.py_func(ks, fs_old, d_delta_s, 0.0) if fs_old != 0.0 else 0.0
