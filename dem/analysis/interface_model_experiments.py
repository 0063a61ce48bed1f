"""The interface model IM (dem.analysis.interface_model) on the cases of the thesis: its convergence in the
number of springs (4.4.3.5, Figure 4.18), Kim's and Gharbi's WSTs (App. D, 4.6) with the sensitivity of Kim's
curve to the choices the thesis does not state, the limits of LEFM (4.2, eq 4.1), the homogeneous IM of the
direct tension test (4.5), and the IM against a DEM band (:func:`band`).

A spec is the config section ``interface_model`` merged over :data:`DEFAULT_SPEC` (:func:`load_spec`). The
functions return (xarray.Dataset without provenance, summary dict[, metrics]); dem.commands.interface_model
writes them. Units: m, N, Pa, N/m, rad (``wedge_angle_deg``: deg).
"""
from __future__ import annotations

import copy
import json
import math

import numpy as np

from dem.analysis.interface_model import DEFAULT_WEDGE_ANGLE, DEFAULT_X_F
from dem.errors import ConfigError

#: the thesis's numbers (config section interface_model, config/config.yaml, holds the same)
DEFAULT_SPEC = {
    "n_springs": 72,
    "vertical_force": "wedge",
    "wedge_angle_deg": math.degrees(DEFAULT_WEDGE_ANGLE),
    "x_f": DEFAULT_X_F,
    "compression_factor": 1.0,
    "n_steps": 2000,
    "convergence": {"H": 0.2, "a": 0.056, "t": 1.0, "w_i": 0.002, "E_i": 2.0e6, "Sigma_i": 1.4e4, "G_i": 15.0,
                    "n_values": list(range(2, 31)) + [40, 50, 72, 100, 200], "n_ref": 1000, "n_points": 400,
                    "tolerance": 0.01},
    "kim": {"H": 0.11, "a": 0.0275, "t": 0.05, "w_i": 0.004, "E_i_over_w_i": 3.4e11, "Sigma_i": 2.48e6,
            "G_i": 238.0},
    "gharbi": {
        "P6": {"H": 0.242, "a": 0.0546, "W": 0.198, "t": 0.151, "E_i_over_w_i": 0.75e9, "Sigma_i": 0.85e5,
               "G_i": 155.0},
        "P7": {"H": 0.233, "a": 0.0546, "W": 0.186, "t": 0.151, "E_i_over_w_i": 1.5e9, "Sigma_i": 0.70e5,
               "G_i": 105.0},
        "P8": {"H": 0.232, "a": 0.0546, "W": 0.186, "t": 0.125, "E_i_over_w_i": 0.75e9, "Sigma_i": 1.20e5,
               "G_i": 220.0},
    },
    "lefm": {"F_max": 2800.0, "b": 0.11, "a": 0.0275, "t": 0.05, "E": 11.0e9, "gammas": [1.0, 6.0],
             "a_max_over_b": 0.9},
    "dtt": {"H": 0.22, "t": 1.0, "w_i": 0.002, "E_i": 1.0e6, "Sigma_i": 1.4e4, "G_i": 5.0},
}


def _merge(base, over):
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out


def load_spec(text):
    """DEFAULT_SPEC merged with the JSON text of a spec (the config section interface_model; None: the defaults)."""
    if text is None:
        return copy.deepcopy(DEFAULT_SPEC)
    try:
        over = json.loads(text)
    except json.JSONDecodeError as e:
        raise ConfigError(f"--spec is not valid JSON: {e}") from None
    if not isinstance(over, dict):
        raise ConfigError("--spec must be a JSON object (the config section interface_model)")
    return _merge(DEFAULT_SPEC, over)


def positive(d, key, where) -> float:
    """d[key] as a float; ConfigError naming ``where.key`` unless it is a finite number > 0."""
    v = d.get(key)
    if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v > 0):
        raise ConfigError(f"{where}.{key} = {v!r}; must be a number > 0")
    return float(v)


def make_im(spec, case, where, **over):
    """IM of one case of the spec (H, a, t and E_i_over_w_i or E_i with w_i, Sigma_i, G_i) with the global keys."""
    from dem.analysis.interface_model import IM

    H, t = positive(case, "H", where), positive(case, "t", where)
    e_w = (positive(case, "E_i_over_w_i", where) if "E_i_over_w_i" in case
           else positive(case, "E_i", where) / positive(case, "w_i", where))
    kw = dict(n_springs=int(spec["n_springs"]), x_f=float(case.get("x_f", spec["x_f"])),
              vertical_force=case.get("vertical_force", spec["vertical_force"]),
              wedge_angle=math.radians(float(spec["wedge_angle_deg"])),
              compression_factor=float(spec["compression_factor"]))
    kw.update(over)
    try:
        return IM(H=H, a=float(case.get("a", 0.0)), t=t, E_i_over_w_i=e_w, Sigma_i=positive(case, "Sigma_i", where),
                  G_i=positive(case, "G_i", where), **kw)
    except ValueError as e:
        raise ConfigError(f"{where}: {e}") from None


# ----------------------------------------------------------------------------------------- convergence
def convergence(spec):
    """The IM's convergence in n (Figure 4.18): (Dataset of the curves and errors per n, summary)."""
    import xarray as xr

    from dem.analysis.interface_model import convergence_study

    cs = spec["convergence"]
    ns = cs["n_values"]
    if not (isinstance(ns, list) and len(ns) >= 2 and all(isinstance(n, int) and n >= 2 for n in ns)):
        raise ConfigError(f"interface_model.convergence.n_values = {ns!r}; must be a list of >= 2 integers >= 2")
    if not (isinstance(cs["n_ref"], int) and cs["n_ref"] > max(ns)):
        raise ConfigError(f"interface_model.convergence.n_ref = {cs['n_ref']!r}; must be an integer > "
                          f"max(n_values) = {max(ns)}")
    tol = positive(cs, "tolerance", "interface_model.convergence")
    im = make_im(spec, cs, "interface_model.convergence")
    r = convergence_study(im, ns, n_ref=cs["n_ref"], n_points=int(cs["n_points"]), tolerance=tol)
    rows = r["rows"]
    ds = xr.Dataset(
        {"F_h": (("n", "step"), np.array([row["F_h"] for row in rows]),
                 {"units": "N", "long_name": "IM opening force for n springs"}),
         "F_h_ref": ("step", r["reference"], {"units": "N", "long_name": f"IM opening force, n_ref = {r['n_ref']}"}),
         "l2": ("n", np.array([row["l2"] for row in rows]), {"units": "1", "long_name": "||F_n - F_ref||_2 / ||F_ref||_2"}),
         "peak_error": ("n", np.array([row["peak"] for row in rows]),
                        {"units": "1", "long_name": "|max F_n - max F_ref| / max F_ref"})},
        coords={"n": ("n", np.array([row["n"] for row in rows]), {"long_name": "number of springs"}),
                "delta_h": ("step", r["delta_h"], {"units": "m", "long_name": "imposed opening"})},
        attrs={"title": "IM convergence in the number of springs (thesis 4.4.3.5, Figure 4.18)",
               "converged_n": -1 if r["converged_n"] is None else int(r["converged_n"]),
               "tolerance": tol, "n_ref": r["n_ref"]},
    )
    summary = {"converged_n": r["converged_n"], "tolerance": tol, "n_ref": r["n_ref"],
               "criterion": "smallest n of n_values such that it and every larger n have l2 <= tolerance and "
                            "peak_error <= tolerance against n_ref",
               "rows": [{"n": row["n"], "l2": row["l2"], "peak_error": row["peak"], "converged": row["converged"]}
                        for row in rows],
               "peak_ref": float(np.max(r["reference"]))}
    return ds, summary


# ----------------------------------------------------------------------------------------- experiments
def _case_summary(im, c):
    L = im.ligament
    return {"peak_F_h": c.peak, "delta_h_at_peak": c.delta_at_peak, "work_F_h": c.work(),
            "work_F_v": c.work_vertical(), "dissipated": c.dissipated, "fracture_energy": im.fracture_energy(),
            "released_per_ligament_area": c.work() / (L * im.t), "ligament": L,
            "delta_end": float(c.delta_h[-1]), "F_h_end": float(c.F_h[-1]),
            "E_i_over_w_i": im.E_i_over_w_i, "Sigma_i": im.Sigma_i, "G_i": im.G_i, "H": im.H, "a": im.a,
            "t": im.t, "n_springs": im.n_springs, "x_f": im.x_f, "y_f": im.load_height,
            "vertical_force": im.vertical_force, "elastic_slope": im.elastic_slope()}


def _lefm(spec, kim):
    """Section 4.2: K_IC of eq 4.1 and the LEFM curves with G = Gamma K^2 / E; kim: (G_i [N/m], IM peak [N])."""
    from dem.analysis import lefm

    ls = spec["lefm"]
    F_max, b, a0, t, E = (positive(ls, k, "interface_model.lefm") for k in ("F_max", "b", "a", "t", "E"))
    if not 0 < a0 < b:
        raise ConfigError(f"interface_model.lefm.a = {a0} m; must be in (0, b = {b} m)")
    k_ic = float(lefm.k_eq41(F_max, a0, b, t))
    gammas = [float(g) for g in ls["gammas"]]
    curves, rows = [], []
    for g in gammas:
        d, f, _ = lefm.lefm_gamma_curve(k_ic, E, b, a0, t, gamma=g, a_max=float(ls["a_max_over_b"]) * b, n=400)
        curves.append((d, f))
        rows.append({"gamma": g, "G": g * k_ic**2 / E, "delta_h_at_peak": float(d[1]), "delta_h_end": float(d[-1]),
                     "F_h_end": float(f[-1]), "released": float(np.trapezoid(f, d) - 0.5 * f[-1] * d[-1])})
    summary = {"K_IC": k_ic, "f_a_over_b": float(lefm.wst_f_eq41(a0 / b)), "a_over_b": a0 / b, "E": E,
               "gamma_equivalent_kim": kim[0] * E / k_ic**2, "curves": rows, "kim_peak_over_F_max": kim[1] / F_max}
    return summary, gammas, curves


def _dtt_homogeneous(spec):
    """Section 4.5: the homogeneous IM of the direct tension test (every spring at once)."""
    from dem.analysis.interface_model import homogeneous_curve

    dt, where = spec["dtt"], "interface_model.dtt"
    H_d, t_d = positive(dt, "H", where), positive(dt, "t", where)
    e_w = positive(dt, "E_i", where) / positive(dt, "w_i", where)
    s_d, g_d = positive(dt, "Sigma_i", where), positive(dt, "G_i", where)
    d = np.linspace(0.0, 1.2 * 2 * g_d / s_d, 601)
    try:
        f = homogeneous_curve(d, H_d, t_d, e_w, s_d, g_d)
    except ValueError as e:
        raise ConfigError(f"{where}: {e}") from None
    return d, f, {"peak_F_h": float(f.max()), "peak_stress": s_d, "area": float(np.trapezoid(f, d)),
                  "G_i_H_t": g_d * H_d * t_d}


def experiments(spec, converged_n=None):
    """Kim's and Gharbi's WSTs by the IM, Kim's sensitivity, the LEFM curves and the homogeneous DTT:
    (Dataset of the curves, summary, metrics kim.K_IC [Pa m^0.5] and im.converged_n as given)."""
    from dataclasses import replace

    import xarray as xr

    from dem.analysis.interface_model import im_curve

    n_steps = int(spec["n_steps"])
    cases = {"kim": make_im(spec, spec["kim"], "interface_model.kim")}
    for name, case in spec["gharbi"].items():
        cases[name] = make_im(spec, case, f"interface_model.gharbi.{name}")
    curves = {name: im_curve(im, n_steps=n_steps) for name, im in cases.items()}
    out = {"cases": {name: _case_summary(im, curves[name]) for name, im in cases.items()}}
    for name, case in spec["gharbi"].items():
        out["cases"][name]["W"] = float(case.get("W", float("nan")))
    # sensitivity of Kim's curve to the choices the thesis does not state (x_f, the vertical force)
    kim = cases["kim"]
    out["kim_sensitivity"] = {}
    for label, over in {"x_f=0": {"x_f": 0.0}, "vertical_force=none": {"vertical_force": "none"},
                        "vertical_force=opening_angle": {"vertical_force": "opening_angle"},
                        "n_springs=200": {"n_springs": 200}}.items():
        c = im_curve(replace(kim, **over), n_steps=n_steps)
        out["kim_sensitivity"][label] = {"peak_F_h": c.peak, "work_F_h": c.work()}
    out["lefm"], gammas, lefm_curves = _lefm(spec, (kim.G_i, out["cases"]["kim"]["peak_F_h"]))
    k_ic = out["lefm"]["K_IC"]
    d_dtt, f_dtt, out["dtt_homogeneous"] = _dtt_homogeneous(spec)
    names = list(cases)
    width = max(c.delta_h.size for c in curves.values())

    def pad(a):
        return np.concatenate([a, np.full(width - a.size, np.nan)])

    def per_case(key):
        return np.array([pad(getattr(curves[n], key)) for n in names])

    ds = xr.Dataset(
        {"delta_h": (("case", "step"), per_case("delta_h"), {"units": "m", "long_name": "imposed opening at the load point"}),
         "F_h": (("case", "step"), per_case("F_h"), {"units": "N", "long_name": "IM opening force"}),
         "F_v": (("case", "step"), per_case("F_v"), {"units": "N", "long_name": "IM vertical force"}),
         "peak_F_h": ("case", np.array([curves[n].peak for n in names]), {"units": "N"}),
         "work_F_h": ("case", np.array([curves[n].work() for n in names]),
                      {"units": "J", "long_name": "area under F_h(delta_h) to separation"}),
         "delta_h_lefm": (("gamma", "point"), np.array([d for d, _ in lefm_curves]), {"units": "m"}),
         "F_h_lefm": (("gamma", "point"), np.array([f for _, f in lefm_curves]),
                      {"units": "N", "long_name": "LEFM curve, eq 4.1, G = Gamma K^2/E"}),
         "delta_h_dtt": ("point_dtt", d_dtt, {"units": "m"}),
         "F_h_dtt": ("point_dtt", f_dtt, {"units": "N", "long_name": "homogeneous IM of the direct tension test"})},
        coords={"case": ("case", np.array(names, dtype=object)), "gamma": ("gamma", np.array(gammas))},
        attrs={"title": "Interface model re-reading Kim's and Gharbi's WSTs; limits of LEFM (thesis 4.2, 4.6, "
                        "App. D)", "K_IC": k_ic, "K_IC_units": "Pa m^0.5", "summary": json.dumps(out, default=float)},
    )
    return ds, out, {"kim.K_IC": k_ic, "im.converged_n": converged_n}
