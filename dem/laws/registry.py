"""The contact-law registry: one :class:`Law` per law id of :mod:`dem.laws`.

Each entry names the law's module, the columns of ``Contacts.param`` it keeps its state in (the module's
``PARAM``, read and written by name: ``param[c, cohesive.U_C]``), its energy accounts and its pure-Python
reference, the force update of one contact that :mod:`dem.solver.reference` dispatches to and the
compiled force loop (:mod:`dem.solver.kernels`) is held bit-identical to (tests/test_kernel_reference.py).

A reference has the signature ``reference(c, ct, d, delta_n, d_delta_s)``: contact c, ``ct`` the contact
arrays by name (``Contacts.FIELDS``; the law updates its state in place), the centre distance d, the
normal displacement delta_n and the step's shear increment d_delta_s [m]; it returns
``(f_n, f_s, active, mode, dissipated)``: the forces [N], whether the contact's dashpots act, the break
mode (0: none; otherwise the contact breaks and follows law (a)), the energy it dissipated [J].

Energy accounts are indexed by (law, material): a law's ``accounts`` name one account per contact
material, ``accounts[m]`` for material m; a material beyond them books in ``accounts[0]``. The solver's
energy array (``Simulation.energy``) holds the integration's accounts (:data:`SOLVER_ACCOUNTS`), then
every law's, in the order of :data:`LAWS`, then the dashpots' (:data:`DASHPOT_ACCOUNT`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from dem.laws import BAR, BOND, COHESIVE, L2R, LINEAR
from dem.laws import bar, bond, cohesive, l2r, linear
from dem.state import N_PARAM


@dataclass(frozen=True)
class Law:
    """One contact law: its id (:mod:`dem.laws`), name, module, the names of its ``Contacts.param``
    columns in column order, its energy accounts per contact material (module docstring) and its
    pure-Python reference (None: the explicit solver does not run it)."""

    id: int
    name: str
    module: object
    param: tuple = ()
    accounts: tuple = ()
    reference: Callable | None = None


#: the laws, in the order of their energy accounts
LAWS = (
    Law(COHESIVE, "cohesive", cohesive, cohesive.PARAM, ("cohesive", "cohesive_1"), cohesive.reference),
    Law(BOND, "bond", bond, bond.PARAM, ("bond",), bond.reference),
    Law(LINEAR, "linear", linear, linear.PARAM, ("friction",), linear.reference),
    Law(L2R, "l2r", l2r),
    Law(BAR, "bar", bar, bar.PARAM, (), bar.reference),
)
BY_ID = {law.id: law for law in LAWS}
#: accounts the time integration books: |work| and work of the boundary, Cundall's local damping
SOLVER_ACCOUNTS = ("abs_work", "work", "damping")
DASHPOT_ACCOUNT = "dashpot"  #: the viscous contact dashpots (eq A.4), any law
ENERGY_NAMES = SOLVER_ACCOUNTS + tuple(a for law in LAWS for a in law.accounts) + (DASHPOT_ACCOUNT,)
N_ENERGY = len(ENERGY_NAMES)


def energy_slot(law: int, material: int = 0) -> int:
    """Slot of the energy array for what law ``law`` dissipates in contacts of material ``material``."""
    accounts = BY_ID[law].accounts
    if not accounts:
        raise ValueError(f"law {BY_ID[law].name!r} has no energy account")
    return ENERGY_NAMES.index(accounts[material] if 0 <= material < len(accounts) else accounts[0])


def param_column(law: int, name: str) -> int:
    """Column of ``Contacts.param`` in which law ``law`` keeps its state ``name``."""
    columns = BY_ID[law].param
    if name not in columns:
        raise ValueError(f"law {BY_ID[law].name!r} has no param column {name!r}; it has {columns}")
    return columns.index(name)


for _law in LAWS:
    if len(_law.param) > N_PARAM:
        raise ValueError(f"law {_law.name!r} declares {len(_law.param)} param columns, Contacts has {N_PARAM}")
