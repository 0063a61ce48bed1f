"""The dataset of one cohesive wedge-splitting or direct tension run traced by the quasi-static solver (thesis
4.3.2, 4.4, 4.5).

:func:`quasi_static_run` runs the sequentially linear path
(:func:`dem.experiments.wst_cohesive_quasi_static.run_wst_quasi_static`) and :func:`run_dataset_quasi_static`
turns its result into the run's netCDF content, the explicit run's curve contract
(:mod:`dem.analysis.wst_cohesive_run`) plus the equilibrium path and the solver's counters. An explicit run
never imports this module (:data:`dem.campaigns.QUASI_STATIC_MODULES`: its code version leaves it out).
"""
from __future__ import annotations

import math

import numpy as np

from dem.analysis.wst_cohesive import BAND_MIN_FRACTION, fv_band
from dem.analysis.wst_cohesive_run import curves_breaks_particles


def run_dataset_quasi_static(res, spec, g, ac, itf=None, ratio=None, *, test="wst", grip="mid", energy_width,
                             plate_rotation, int_E=None):
    """(xarray.Dataset without provenance, summary) of one cohesive WST (homogeneous, or with the interface
    band ``itf``: ratio and int_E as :func:`dem.analysis.wst_cohesive_run.run_dataset`) traced by the quasi-static
    solver (a :class:`dem.experiments.wst_cohesive_quasi_static.CohesiveQSResult`): the explicit run's curve
    contract (F_h [N], delta_h [m], F_v [N], uy_plates [m] along ``step``: the displacement-controlled
    envelope; the breaks; the particles; the saved states of the peak and the end,
    :class:`dem.solver.sequentially_linear.EventStates`) and its attributes (G_IC [N/m] as the explicit analysis
    computes it, f_max [N], the F_v/F_h band), plus the equilibrium path along ``event`` and the solver's
    counters. No
    loading rate: ``v_h`` is NaN. The explicit run's time series (energy account per step, plate pivots,
    support moment) have no quasi-static counterpart and are not written. A DTT (``test`` "dtt", its ``grip``)
    has no F_v, plates or load height, as its explicit run."""
    import xarray as xr

    from dem.states import variables as state_variables

    p = spec.particles
    t = res.thickness
    wst = test == "wst"
    lo, hi = fv_band(res.force_h, res.force_v) if wst else (math.nan, math.nan)
    lo2, hi2 = fv_band(res.force_h, res.force_v, after_fraction=0.5) if wst else (math.nan, math.nan)
    ru = res.rupture
    # the energy the cohesive contacts released, split by material (the explicit run's fracture accounts)
    dissipated = res.contact_dissipation[:res.n_contacts]
    on_interface = np.asarray(spec.interface_contact, bool)[:res.n_contacts]
    data = {
        **curves_breaks_particles(res, p, "horizontal splitting force F_h (the envelope a displacement-controlled "
                                   "test records)"),
        "path_F_h": ("event", res.path_force_h, {"units": "N", "long_name": "F_h of the equilibrium path just "
                                                 "before each event (snap-back traced)"}),
        "path_delta_h": ("event", res.path_delta_h, {"units": "m", "long_name": "delta_h of the equilibrium path"}),
        "energy_released": ("event", res.energy_released, {"units": "J", "long_name": "energy the stepped-down "
                                                           "contact's springs lose at the event (Y dD)"}),
        **state_variables(ru.states),
    }
    coords = {"step": ("step", np.arange(res.force_h.size)), "event": ("event", np.arange(res.path_force_h.size))}
    k_peak = int(np.argmax(res.force_h)) if res.force_h.size else 0
    if wst:
        data["F_v"] = ("step", res.force_v, {"units": "N", "long_name": "vertical force on the plates F_v"})
        data["y_load"] = ("step", res.y_load, {"units": "m", "long_name": "height of the plates' F_h resultant "
                                                "above the bottom face"})
    attrs = {
        "title": f"Cohesive {'wedge-splitting' if wst else 'direct tension'} test (thesis Chapter 4), quasi-static "
                 "solver",
        "test": test, "grip": "plates" if wst else grip, "solver": "quasi_static",
        "H": g.height, "a": g.crack_length, "w_i": g.w_i, "t": t, "W": g.width, "ligament": spec.ligament,
        "v_h": math.nan, "r_mean": float(np.mean(p.r)), "f_max": res.f_max, "released_energy": res.work,
        "G_IC": res.g_ic, "fv_over_fh_min": lo, "fv_over_fh_max": hi, "band_min_fraction": BAND_MIN_FRACTION,
        "fv_over_fh_min_after_half_peak": lo2, "fv_over_fh_max_after_half_peak": hi2,
        "delta_at_peak": float(res.delta_h[k_peak]) if res.force_h.size else math.nan,
        "y_load_at_peak": float(res.y_load[k_peak]) if wst and res.force_h.size else math.nan,
        "n_particles": res.n_particles, "n_contacts": res.n_contacts, "n_plate_contacts": res.n_plate_contacts,
        "n_interface_contacts": res.n_interface_contacts, "n_ruptured": res.n_ruptured, "stop_reason": res.stop_reason,
        "stop_message": getattr(ru, "stop_message", ""),
        "G_fracture_ac": float(dissipated[~on_interface].sum()) / (spec.ligament * t),
        "G_fracture_interface": float(dissipated[on_interface].sum()) / (spec.ligament * t),
        "F_end_over_F_max": float(res.force_h[-1] / res.f_max) if res.f_max > 0 else math.nan,
        "plate_contact": g.plate_contact, "plate_rotation": plate_rotation if wst else "none",
        "plate_mu": 0.0 if wst else math.nan,
        "ac_e_cmod": ac.e_cmod, "ac_k_ratio": ac.k_ratio, "ac_sigma": ac.sigma_n, "ac_g_c": ac.g_c, "ac_mu": ac.mu,
        "energy_width": energy_width, "n_teeth": res.n_teeth, "wedge_half_angle": res.wedge_half_angle,
        **{f"n_{k}": v for k, v in ru.counters().items()},
    }
    if itf is not None:
        attrs.update({"title": "Cohesive wedge-splitting test with an interface (thesis 4.4), quasi-static solver",
                      "int_E": int_E, "int_e_cmod": itf.e_cmod, "int_k_ratio": itf.k_ratio,
                      "int_sigma": itf.sigma_n, "int_g_c": itf.g_c, "int_mu": itf.mu, "int_E_over_Ecmod": ratio})
    ds = xr.Dataset(data, coords=coords, attrs=attrs)
    return ds, {"f_max": res.f_max, "G_IC": res.g_ic, "fv_over_fh_min": lo, "fv_over_fh_max": hi}


def quasi_static_run(spec, g, ac, itf=None, ratio=None, *, test="wst", grip="mid", energy_width, plate_rotation,
                     n_teeth=None, int_E=None, **options):
    """Run the cohesive WST or DTT (``test``; homogeneous, or with the interface band ``itf``) by the sequentially
    linear solver
    (:func:`dem.experiments.wst_cohesive_quasi_static.run_wst_quasi_static`, ConfigError for what it does not
    cover; ``n_teeth`` None: its default) and return :func:`run_dataset_quasi_static`'s (dataset, summary)."""
    from dem.experiments.wst_cohesive_quasi_static import DEFAULT_N_TEETH, run_wst_quasi_static

    res = run_wst_quasi_static(spec, ac, itf, test=test, energy_width=energy_width, plate_rotation=plate_rotation,
                               n_teeth=DEFAULT_N_TEETH if n_teeth is None else n_teeth, **options)
    return run_dataset_quasi_static(res, spec, g, ac, itf, ratio, test=test, grip=grip, energy_width=energy_width,
                                    plate_rotation=plate_rotation, int_E=int_E)
