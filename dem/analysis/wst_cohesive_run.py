"""The dataset of one cohesive wedge-splitting or direct tension run (thesis 4.3.2, 4.4, 4.5).

:func:`run_dataset` turns a :class:`dem.experiments.wst_cohesive.CohesiveResult` into the run's netCDF content
(the quasi-static solver's run: :mod:`dem.analysis.wst_cohesive_run_quasi_static`):
the curves F_h, delta_h [m] (and F_v, the plates' load point and pivots for the WST), the energy account, the
breaks and the particles, with G_IC [N/m], the F_v/F_h band of eq 4.15 and the materials as attributes.
"""
from __future__ import annotations

import math

import numpy as np

from dem.analysis.wst_cohesive import BAND_MIN_FRACTION, fv_band


def curves_breaks_particles(res, p, force_name):
    """The variables both solvers' runs share: F_h [N], delta_h [m], uy_plates [m] along ``step``, the breaks
    (their particles i, j; x, y [m]; mode 1 tension / 2 shear, in rupture order) and the particles (x, y, r [m],
    material)."""
    mode = np.array([1 if m == "tension" else 2 for m in res.breaks["mode"]], dtype=np.int8)
    return {
        "F_h": ("step", res.force_h, {"units": "N", "long_name": force_name}),
        "delta_h": ("step", res.delta_h, {"units": "m", "long_name": "opening of the loading groups delta_h"}),
        "uy_plates": ("step", res.uy_plates, {"units": "m", "long_name": "mean vertical displacement of the plates"}),
        "break_i": ("break", np.asarray(res.breaks["contact_i"], np.int64), {"long_name": "its particle i"}),
        "break_j": ("break", np.asarray(res.breaks["contact_j"], np.int64), {"long_name": "its particle j"}),
        "break_x": ("break", np.asarray(res.breaks["x"], float), {"units": "m"}),
        "break_y": ("break", np.asarray(res.breaks["y"], float), {"units": "m"}),
        "break_mode": ("break", mode, {"flag_values": "1 2", "flag_meanings": "tension shear"}),
        "x": ("particle", p.x, {"units": "m"}), "y": ("particle", p.y, {"units": "m"}),
        "r": ("particle", p.r, {"units": "m"}),
        "material": ("particle", p.material, {"flag_meanings": "AC interface plate"}),
    }


def run_dataset(res, spec, g, ac, itf=None, ratio=None, *, test="wst", grip="mid", v_h, servo_k, plate_rotation,
                energy_width, int_E=None):
    """(xarray.Dataset without provenance, summary: f_max [N], G_IC [N/m], fv_over_fh_min/max) of one run.

    res: the run's CohesiveResult; spec, g: its specimen and InterfaceGeometry; ac, itf: the AC and interface
    CohesiveMaterial (itf None: no interface) and ratio the interface's E / E_cmod (eq 3.12); the keywords are
    the run's options (v_h [m/s]), recorded as attributes."""
    import xarray as xr

    from dem.experiments.wst_cohesive import energy_budget, released_energy
    from dem.states import variables as state_variables

    p = res.particles
    t = p.thickness
    energy = released_energy(res.delta_h, res.force_h)
    budget = energy_budget(res)
    g_ic = energy / (spec.ligament * t)
    lo, hi = fv_band(res.force_h, res.force_v) if test == "wst" else (math.nan, math.nan)
    lo2, hi2 = fv_band(res.force_h, res.force_v, after_fraction=0.5) if test == "wst" else (math.nan, math.nan)
    data = {
        "fracture_energy": (("step", "contact_material"), res.fracture_energy,
                            {"units": "J", "long_name": "energy dissipated by damage in the cohesive contacts, "
                             "AC and interface (the solver's account, summed step by step)"}),
        "stored_energy": ("step", res.stored_energy, {"units": "J", "long_name": "elastic energy of the contact "
                          "springs plus kinetic energy"}),
        **curves_breaks_particles(res, p, "horizontal splitting force F_h"),
        **state_variables(res.states),
    }
    coords = {"step": ("step", res.step), "contact_material": ("contact_material", np.array(["ac", "interface"]))}
    if res.plane_force is not None:
        e = res.plane_edges
        coords["y_plane"] = ("y_plane", 0.5 * (e[1:] + e[:-1]), {"units": "m", "long_name": "bin centre, height "
                                                                 "above the bottom face"})
        data["F_plane"] = (("step", "y_plane"), res.plane_force,
                           {"units": "N", "long_name": "horizontal force carried across the crack plane x = W/2 "
                            "per bin of height (contacts crossing it; > 0 tension)", "bin_edges": e})
        data["n_plane"] = (("step", "y_plane"), res.plane_count.astype(np.int32),
                           {"long_name": "contacts crossing the crack plane per bin"})
    y_peak = x_pivot_peak = y_pivot_peak = math.nan
    if test == "wst":
        data["F_v"] = ("step", res.force_v, {"units": "N", "long_name": "vertical force on the plates F_v"})
        data["F_v_plate"] = (("step", "plate"), res.force_v_plates,
                             {"units": "N", "long_name": "vertical force of the specimen on each plate (the servo of "
                              "eq 4.15 drives their mean, F_v)"})
        coords["plate"] = ("plate", np.array(["left", "right"]))
        data["y_load"] = ("step", res.y_load, {"units": "m", "long_name": "height of the plates' F_h resultant "
                                               "above the bottom face (the IM's y_f)"})
        data["M_support"] = ("step", res.m_support, {"units": "N m", "long_name": "moment of the support's "
                                                     "vertical reactions resisting the opening of one half, about "
                                                     "the foot of the crack plane"})
        data["plate_theta"] = (("step", "plate"), res.plate_theta,
                               {"units": "rad", "long_name": "rotation of each plate, counter-clockwise (0 when "
                                "held)"})
        data["plate_moment"] = (("step", "plate"), res.plate_moment,
                                {"units": "N m", "long_name": "moment of the specimen's forces on each plate about "
                                 "its pivot (its centroid), counter-clockwise: the couple a held plate carries, "
                                 "about 0 for a free (hinged) one"})
        x_pivot = np.abs(res.pivot[:, :, 0] - 0.5 * g.width)
        y_pivot = res.pivot[:, :, 1] - float(np.min(p.y - p.r))
        data["x_pivot"] = (("step", "plate"), x_pivot, {"units": "m", "long_name": "horizontal distance of each "
                                                        "plate's pivot from the crack plane"})
        data["y_pivot"] = (("step", "plate"), y_pivot, {"units": "m", "long_name": "height of each plate's pivot "
                                                        "above the bottom face"})
        if res.force_h.size:
            k_peak = int(np.argmax(res.force_h))
            y_peak = float(res.y_load[k_peak])
            x_pivot_peak, y_pivot_peak = float(x_pivot[k_peak].mean()), float(y_pivot[k_peak].mean())
    attrs = {
        "title": f"Cohesive {'wedge-splitting' if test == 'wst' else 'direct tension'} test (thesis Chapter 4)",
        "test": test, "grip": grip if test == "dtt" else "plates",
        "H": g.height, "a": g.crack_length, "w_i": g.w_i, "t": t, "W": g.width, "ligament": spec.ligament,
        "v_h": v_h, "r_mean": float(np.mean(p.r)), "f_max": res.f_max, "released_energy": energy,
        "G_IC": g_ic, "y_load_at_peak": y_peak, "fv_over_fh_min": lo, "fv_over_fh_max": hi, "band_min_fraction": BAND_MIN_FRACTION,
        "fv_over_fh_min_after_half_peak": lo2, "fv_over_fh_max_after_half_peak": hi2,
        "n_particles": res.n_particles, "n_contacts": res.n_contacts,
        "n_interface_contacts": res.n_interface_contacts, "n_cut": res.n_cut, "n_ruptured": res.n_ruptured,
        # no wall-clock time here: outputs must be bit-identical for the same seed and config (the log has it)
        "dt": res.dt, "n_steps": res.n_steps, "stop_reason": res.stop_reason,
        # fracture energy at the end per ligament area [N/m]: what the contacts dissipated by damage, against
        # G_IC = the work of F_h (which also holds friction, damping and the elastic energy still stored)
        "G_fracture_ac": budget["fracture_ac"] / (spec.ligament * t),
        "G_fracture_interface": budget["fracture_interface"] / (spec.ligament * t),
        # the energy account at the end [J] (dem.experiments.wst_cohesive.energy_budget): the solver's exact
        # accounts (fracture, friction, dashpot, damping, boundary_work), stored, and residual (their closure)
        **{f"energy_{k}": v for k, v in budget.items()},
        # where the recorded curve ends, in units of its peak (a window that ends high leaves G_i open)
        "F_end_over_F_max": float(res.force_h[-1] / res.f_max) if res.f_max > 0 else math.nan,
        "plate_contact": g.plate_contact, "plate_rotation": plate_rotation if test == "wst" else "none",
        "x_pivot_at_peak": x_pivot_peak, "y_pivot_at_peak": y_pivot_peak, "servo_k": servo_k,
        "k_servo": res.k_servo, "ac_e_cmod": ac.e_cmod, "ac_k_ratio": ac.k_ratio, "ac_sigma": ac.sigma_n,
        "ac_g_c": ac.g_c, "ac_mu": ac.mu, "energy_width": energy_width,
        "plate_mu": res.plate_mu,
    }
    if itf is not None:
        attrs.update({"int_E": int_E, "int_e_cmod": itf.e_cmod, "int_k_ratio": itf.k_ratio,
                      "int_sigma": itf.sigma_n, "int_g_c": itf.g_c, "int_mu": itf.mu, "int_E_over_Ecmod": ratio})
    ds = xr.Dataset(data, coords=coords, attrs=attrs)
    return ds, {"f_max": res.f_max, "G_IC": g_ic, "fv_over_fh_min": lo, "fv_over_fh_max": hi}
