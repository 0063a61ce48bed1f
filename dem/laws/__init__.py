"""Contact laws, one module per law, each named after what it implements.

Every law is a set of small, pure, scalar Numba functions (``@njit(cache=True)``) that the explicit
force loop (:mod:`dem.solver.explicit`) dispatches by the per-contact integer law id defined here.

Sign conventions (all laws):
- ``n`` is the unit vector from particle i to particle j, ``t = (-n_y, n_x)``.
- ``delta_n = d - (R_i + R_j)`` is the normal displacement: > 0 opens the contact (tension),
  < 0 is an overlap (compression).
- ``fn`` is the normal force on particle i along ``n``: > 0 is tension (pulls i towards j),
  < 0 is compression. ``fs`` is the shear force on particle i along ``t``.
- The force on j is the opposite; the moments on i and j about their centres are
  ``a_i * fs`` and ``a_j * fs`` with ``a_i = R_i + delta_n / 2`` the distance from centre i to the contact point.
Units: N, m, rad.
"""

LINEAR = 0  #: law (a): compression-only normal spring, incremental shear spring, Coulomb friction
BOND = 1  #: law (b): linear contact bond (thesis Section 3.2, PFC's BPM contact bond)
COHESIVE = 2  #: reserved: bilinear cohesive law (thesis Section 4.3.1)
L2R = 3  #: reserved: L2R fatigue damage law (thesis Section 5.3)
BAR = 4  #: reserved: elastic bar / fiber yarn (thesis Section 5.8.1), tension and compression

LAW_NAMES = {LINEAR: "linear", BOND: "bond", COHESIVE: "cohesive", L2R: "l2r", BAR: "bar"}

#: break modes recorded by the force loop
BREAK_TENSION = 1
BREAK_SHEAR = 2
