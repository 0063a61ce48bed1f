"""Elastic bar between two particles (fiber-glass yarn, thesis Section 5.8.1, eq 5.17).

A bar works in tension and compression along the line of centres: ``fn = kn * (d - l0)`` with ``l0`` the
rest length (stored in ``param[:, REST_LENGTH]``) and ``kn = E_f A_f / l0``; it carries no shear and no moment, never
breaks and is never created by detection (it is a persistent element). Units: N, m.
"""
from numba import njit

#: the law's columns of ``Contacts.param``, in column order (the registry, :mod:`dem.laws.registry`)
PARAM = ("rest_length",)
REST_LENGTH = 0  #: column of the rest length l0 [m]


@njit(cache=True)
def normal_force(kn, d, l0):
    """Axial force [N] on particle i along n (> 0 tension) at centre distance d [m], rest length l0 [m]."""
    return kn * (d - l0)


def reference(c, ct, d, delta_n, d_delta_s):
    """Pure-Python reference of the force loop's bar branch (arguments and result: :mod:`dem.laws.registry`)."""
    return normal_force.py_func(ct["kn"][c], d, ct["param"][c, REST_LENGTH]), 0.0, True, 0, 0.0
