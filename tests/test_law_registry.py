"""The contact-law registry (dem.laws.registry): every law id has one entry, the named param columns and
energy slots are those the kernels use, and each law's pure-Python reference gives the hand formulas."""
import numpy as np
import pytest

from dem.laws import BAR, BOND, BREAK_TENSION, COHESIVE, LAW_NAMES, LINEAR, bar, cohesive, registry
from dem.solver import kernels
from dem.state import N_PARAM, Contacts

KN, KS = 2e10, 2e10 / 3.5


def test_every_law_id_has_one_entry_named_as_in_dem_laws():
    assert sorted(registry.BY_ID) == sorted(LAW_NAMES)
    assert len(registry.LAWS) == len(registry.BY_ID)
    for law in registry.LAWS:
        assert LAW_NAMES[law.id] == law.name and len(law.param) <= N_PARAM


def test_named_columns_are_the_declared_layout():
    assert (cohesive.DELTA_S, cohesive.U_C, cohesive.DISSIPATED) == tuple(
        registry.param_column(COHESIVE, k) for k in ("delta_s", "u_c", "dissipated")) == (0, 1, 2)
    assert bar.REST_LENGTH == registry.param_column(BAR, "rest_length") == 0
    with pytest.raises(ValueError, match="u_c"):
        registry.param_column(BOND, "u_c")


def test_energy_slots_by_law_and_material():
    names = registry.ENERGY_NAMES
    assert len(set(names)) == len(names) == kernels.N_ENERGY
    assert registry.energy_slot(COHESIVE, 0) == kernels.E_COHESIVE != kernels.E_COHESIVE_1
    assert registry.energy_slot(COHESIVE, 1) == kernels.E_COHESIVE_1
    assert registry.energy_slot(COHESIVE, 2) == kernels.E_COHESIVE  # no account of its own: material 0's
    assert registry.energy_slot(BOND, 1) == kernels.E_BOND and registry.energy_slot(LINEAR) == kernels.E_FRICTION
    assert names[kernels.E_DASHPOT] == "dashpot" and names[:3] == ("abs_work", "work", "damping")
    with pytest.raises(ValueError, match="bar"):
        registry.energy_slot(BAR)


def _contacts(law, **kw):
    c = Contacts([0], [1], law, [KN], [KS], **kw)
    return c, {f: getattr(c, f) for f in Contacts.FIELDS}


def test_bond_reference_breaks_at_fn_max_and_releases_its_spring():
    fn_max = 7.2e3
    c, ct = _contacts(BOND, fn_max=[fn_max], fs_max=[np.inf])
    dn = 0.999 * fn_max / KN
    f_n, f_s, active, mode, e = registry.BY_ID[BOND].reference(0, ct, 2e-3 + dn, dn, 0.0)
    assert (f_n, f_s, mode, e) == (KN * dn, 0.0, 0, 0.0) and active
    dn = 1.001 * fn_max / KN
    f_n, _, _, mode, e = registry.BY_ID[BOND].reference(0, ct, 2e-3 + dn, dn, 0.0)
    assert mode == BREAK_TENSION and e == pytest.approx(0.5 * (KN * dn) ** 2 / KN, rel=1e-14)


def test_cohesive_reference_keeps_its_state_in_its_named_columns():
    fn_max, u_c = 4e3, 0.01
    c, ct = _contacts(COHESIVE, fn_max=[fn_max], fs_max=[fn_max])
    c.param[0, cohesive.U_C] = u_c
    d_ds = 1e-8
    dn = 2.0 * fn_max / KN  # twice the elastic limit in pure tension (eq 4.12, 4.14)
    f_n, f_s, active, mode, e = registry.BY_ID[COHESIVE].reference(0, ct, 2e-3 + dn, dn, d_ds)
    assert c.param[0, cohesive.DELTA_S] == d_ds and c.damage[0] > 0.0 and active and mode == 0
    assert c.param[0, cohesive.DISSIPATED] == e > 0.0
    assert f_n == pytest.approx(KN * (1.0 - c.damage[0]) * dn, rel=1e-14)


def test_linear_reference_opens_and_forgets_its_shear_force():
    c, ct = _contacts(LINEAR, fs=[40.0], mu=[0.5])
    f_n, f_s, active, mode, e = registry.BY_ID[LINEAR].reference(0, ct, 2.1e-3, 1e-4, 0.0)
    assert (f_n, f_s, active, mode) == (0.0, 0.0, False, 0)
    assert e == pytest.approx(0.5 * 40.0**2 / KS, rel=1e-14)  # its shear spring's energy (law (a))
