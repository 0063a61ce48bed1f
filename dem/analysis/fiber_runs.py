"""The runs of the fiber campaign (thesis Section 5.8), each as one dataset: the monotonic check with and
without bars (5.8.1.1), the shear test of the interface layers (5.8.2, eq 5.21), the initial force F_v0 of
every case (Table 5.1) and one fatigue run of a case. The beams, bars and interfaces:
:mod:`dem.experiments.fiber`; ``settings`` is the run's CLI options, recorded in its provenance.
"""
from __future__ import annotations

import json

import numpy as np

from dem.analysis.fatigue import SNAPSHOT_LEVELS


def monotonic_run(p, seed, delta_v, *, e_cmod, k_ratio, layout, e_f, a_f, settings):
    """F_v per load point [N] at each load-point displacement delta_v [m], without (force_nr) and with bars at
    h/4 and 3h/4 (force_r). p: particles; layout: 4PB lengths [m]; e_f [Pa], a_f [m^2/m]: the bars."""
    import xarray as xr

    from dem.experiments.fiber import monotonic_forces
    from dem.provenance import provenance
    from dem.specimens.fiber import grid_lines

    dv = np.array(delta_v, dtype=np.float64)
    height = layout.get("height", 0.1)
    kw = dict(e_cmod=e_cmod, k_ratio=k_ratio, layout=layout)
    f_nr, info0 = monotonic_forces(p, dv, **kw)
    f_r, info1 = monotonic_forces(p, dv, bars=grid_lines(height), e_f=e_f, a_f=a_f, **kw)
    bar = info1["bar"]
    c, q = info1["contacts"], info1["particles"]
    ybar = 0.5 * (q.y[c.i[bar]] + q.y[c.j[bar]])
    return xr.Dataset(
        {"force_nr": ("delta_v", f_nr, {"units": "N", "long_name": "F_v per load point, no reinforcement"}),
         "force_r": ("delta_v", f_r, {"units": "N", "long_name": "F_v per load point, bars at h/4 and 3h/4"})},
        coords={"delta_v": ("delta_v", dv, {"units": "m"})},
        attrs={"title": "4PB monotonic test with and without bars (thesis 5.8.1.1)", "seed": seed,
               "n_particles": info0["n_particles"], "n_bars": info1["n_bars"], "e_f": e_f,
               "a_f": a_f * q.thickness, "thickness": q.thickness, "height": height,
               "span": layout.get("span", 0.2), "length": layout.get("length", 0.63),
               "bar_y_rms_offset": float(np.sqrt(np.mean((np.abs(ybar - 0.5 * height) - 0.25 * height) ** 2))),
               **provenance(settings, seed=seed)})


def shear_run(p, seed, kn_int, setups, *, e_cmod, k_ratio, length, height, delta_s, band, k_ratio_int, settings):
    """K_t [Pa/m] (eq 5.21) and the shear force F_s [N] of every set-up at each interface stiffness kn_int
    [N/m], K_t of the intact beam per set-up, the interfaces' own K_t and the bar bound of the double lap."""
    import xarray as xr

    from dem.experiments.fiber import bar_kt_bound, shear_test
    from dem.provenance import provenance

    kn = np.array(kn_int, dtype=np.float64)
    kts, fss, kt_intact = [], [], []
    n_int, kt_int = 0, None
    for setup in setups:
        kt, info = shear_test(p, kn, e_cmod=e_cmod, k_ratio=k_ratio, length=length, height=height,
                              delta_s=delta_s, setup=setup, band=band, k_ratio_int=k_ratio_int)
        kts.append(kt)
        fss.append(info["f_s"])
        kt_intact.append(info["kt_intact"])
        n_int, kt_int = info["n_interface"], info["kt_interface"]
    kt_bar = bar_kt_bound(p, e_cmod=e_cmod, k_ratio=k_ratio, length=length, delta_s=delta_s, band=band)
    return xr.Dataset(
        {"kt": (("setup", "kn_int"), np.array(kts), {"units": "Pa/m", "long_name": "K_t (eq 5.21)"}),
         "f_s": (("setup", "kn_int"), np.array(fss), {"units": "N", "long_name": "shear force F_s"}),
         "kt_intact": ("setup", np.array(kt_intact), {"units": "Pa/m", "long_name": "K_t of the intact beam "
                                                      "(interface contacts = bonds): K_t,max"}),
         "kt_interface": ("kn_int", kt_int, {"units": "Pa/m", "long_name": "the interfaces' own K_t "
                                             "(rigid layers; the bound of every set-up)"})},
        coords={"setup": list(setups), "kn_int": ("kn_int", kn, {"units": "N/m"})},
        attrs={"title": "Shear test of the interface layers (thesis 5.8.2, Figure 5.29b, eq 5.21)",
               "seed": seed, "n_interface": n_int, "delta_s": delta_s, "kt_bar_bound": kt_bar,
               **provenance(settings, seed=seed)})


def fv0_run(p, seed, cases, fit, case_kw, kn_sweep, sweep_eps_max, settings):
    """F_v0 per load point [N] of every case (nan: its K_t is outside the fit's reach), the same with the K_t
    curves of the fit's alternative set-ups, and F_v0(k_n,int) of the sweep's beams with interface contacts
    of each kn_sweep [N/m] (and bonded) at sweep_eps_max. cases: name -> checked case; fit: the K_t fit (or
    None); case_kw: the material and layout keywords of :func:`dem.experiments.fiber.setup_case`."""
    import xarray as xr

    from dem.experiments.fiber import SWEEP_BARS, fv0_kn_sweep, initial_force, setup_case
    from dem.provenance import provenance

    names = list(cases)
    f0 = np.full(len(names), np.nan)
    kn = np.full(len(names), np.nan)
    nbars = np.zeros(len(names), np.int64)
    nint = np.zeros(len(names), np.int64)
    for k, name in enumerate(names):
        problem, info = setup_case(p, cases[name], fit=fit, **case_kw)
        kn[k] = info["kn_int"]
        if problem is None:
            continue
        f0[k] = initial_force(problem)
        nbars[k], nint[k] = info["n_bars"], info["n_interface"]
    # the same cases with the K_t curves of the other shear-test set-ups (reported, not used by fatigue)
    alts = sorted((fit or {}).get("alternatives", {}))
    f0_alt = np.full((len(alts), len(names)), np.nan)
    for a, setup in enumerate(alts):
        for k, name in enumerate(names):
            if cases[name].get("kt") is None:
                continue
            problem, _ = setup_case(p, cases[name], fit=fit["alternatives"][setup], **case_kw)
            if problem is not None:
                f0_alt[a, k] = initial_force(problem)
    # F_v0(k_n,int) of the interface and coupled beams, and of both bonded (Table 5.1's ratio, whole relation)
    kn_sweep = np.array(kn_sweep, dtype=np.float64)
    sweep = {"bonded": np.zeros(len(SWEEP_BARS)), "interface": np.zeros((len(SWEEP_BARS), 0))}
    if kn_sweep.size:
        sweep = fv0_kn_sweep(p, kn_sweep, eps_max=sweep_eps_max, **case_kw)
    return xr.Dataset(
        {"fv0": ("case", f0, {"units": "N", "long_name": "initial force F_v0 per load point (nan: K_t unreachable)"}),
         "kn_int": ("case", kn, {"units": "N/m"}), "n_bars": ("case", nbars), "n_interface": ("case", nint),
         "fv0_alt": (("alt_setup", "case"), f0_alt,
                     {"units": "N", "long_name": "F_v0 with the K_t curve of another shear-test set-up"}),
         "fv0_sweep": (("sweep_bars", "kn_sweep"), sweep["interface"],
                       {"units": "N", "long_name": "F_v0 per load point with interface contacts of k_n,int"}),
         "fv0_sweep_bonded": ("sweep_bars", sweep["bonded"],
                              {"units": "N", "long_name": "F_v0 per load point, bonded (no interface)"})},
        coords={"case": names, "alt_setup": alts, "sweep_bars": list(SWEEP_BARS),
                "kn_sweep": ("kn_sweep", kn_sweep, {"units": "N/m"})},
        attrs={"title": "Initial 4PB force of every fiber case (thesis 5.8, Table 5.1)", "seed": seed,
               "cases": json.dumps(cases), "sweep_eps_max": sweep_eps_max,
               **provenance(settings, seed=seed)})


def fatigue_run(p, seed, name, case, fit, case_kw, params, settings):
    """(dataset, result) of the L2R fatigue run of one case (result None and an empty run flagged
    ``stopped_by = unreachable_kt`` when the case's K_t is outside the fit's reach). params:
    :class:`dem.solver.fatigue_cycles.FatigueParams`; the other arguments as in :func:`fv0_run`."""
    import xarray as xr

    from dem.experiments.fiber import setup_case
    from dem.provenance import provenance
    from dem.solver.fatigue_cycles import run_fatigue

    problem, info = setup_case(p, case, fit=fit, **case_kw)
    attrs = {"title": f"4PB fatigue with fiber grids, case {name} (thesis 5.8)", "seed": seed,
             "case": name, "case_json": json.dumps(case), "kn_int": info["kn_int"],
             "unreachable": int(info["unreachable"]), **provenance(settings, seed=seed)}
    if problem is None:   # K_t outside the fitted reach: an empty run, flagged
        ds = xr.Dataset({"n_cycles": ("step", np.zeros(0)), "ratio": ("step", np.zeros(0)),
                         "force": ("step", np.zeros(0))},
                        attrs=dict(attrs, cycles_to_stop=float("nan"), stopped_by="unreachable_kt"))
        return ds, None
    res = run_fatigue(problem, params)
    snaps = {r: res.snapshots.get(r, (float("nan"), np.full(problem.m, np.nan))) for r in SNAPSHOT_LEVELS}
    c = info["contacts"]
    ds = xr.Dataset(
        {"n_cycles": ("step", res.n_cycles, {"units": "cycles"}),
         "force": ("step", res.force, {"units": "N", "long_name": "F_v per load point"}),
         "ratio": ("step", res.ratio, {"units": "1", "long_name": "F_v/F_v0"}),
         "d_max": ("step", res.d_max), "d_mean": ("step", res.d_mean),
         "damage_07": ("contact", snaps[0.7][1], {"long_name": "D at F_v/F_v0 = 0.7"}),
         "damage_04": ("contact", snaps[0.4][1], {"long_name": "D at F_v/F_v0 = 0.4"}),
         "damage_final": ("contact", res.damage),
         "contact_x": ("contact", info["contact_x"], {"units": "m"}),
         "contact_y": ("contact", info["contact_y"], {"units": "m"}),
         "contact_kind": ("contact", (info["bar"] * 2 + info["interface"] * 1).astype(np.int8),
                          {"flag_values": "0 1 2", "flag_meanings": "asphalt interface bar"}),
         "active": ("contact", problem.active.astype(np.int8))},
        attrs=dict(attrs, cycles_to_stop=res.cycles_to_stop, stopped_by=res.stopped_by,
                   n_07=float(snaps[0.7][0]), n_04=float(snaps[0.4][0]), n_solves=res.n_solves,
                   n_factorisations=res.n_factorisations, cg_iterations=res.cg_iterations,
                   n_particles=info["n_particles"], n_contacts=int(c.m), n_bars=info["n_bars"],
                   n_interface=info["n_interface"], fv0=float(res.force[0]), height=info["height"],
                   length=info["length"]))
    return ds, res
