"""Run matrix of the cohesive WST campaign (thesis 4.3.2): the loading-rate check (one specimen at every rate,
Figure 4.6), the particle-size check (several mean radii and seeds, Figure 4.7), the AC calibration runs
(a DTT and a WST per seed at reference contact values) and the AC WST's solver check (the calibration's
solver against the explicit engine on a coarser packing).

A run is a dict: ``packing`` (its packing file), ``inputs`` (the other files it reads, by name), ``args``
(the text of the rest of its ``python -m dem wst-cohesive`` command line, ``--packing`` and ``--out`` aside),
``solver`` ("explicit" or "quasi_static") and ``priority`` (None, or "calibration": the runs later campaigns
wait for). Run ids are the output paths
under results/ without ``.nc``. Pure functions of the validated config (workflow/schemas).
"""
from __future__ import annotations

from dem.campaigns.args import cli_args, number_tag, packing_path
from dem.errors import ConfigError

#: the file of the AC contact parameters the calibration writes, read by the interface runs
AC_CONTACT = "results/wst_cohesive/ac_contact.json"


def law_args(config, solver="explicit") -> dict:
    """The cohesive law's and the engine's options of every wst-cohesive run (WST and DTT) by ``solver``: the
    reading of eq 4.13 (cohesive_law.energy_width), the frictions and, for the explicit engine, the contact
    dashpots and the local damping (the quasi-static solver has no velocities)."""
    law = config["cohesive_law"]
    out = {"energy_width": law["energy_width"], "mu": law["mu"], "plate_mu": law.get("plate_mu")}
    return out if solver == "quasi_static" else {**out, "beta_visc": config["engine"]["beta_visc"],
                                                 "alpha": config["engine"]["alpha"]}


def explicit(solver, options: dict) -> dict:
    """``options`` (a rate, the servo, the records: the explicit engine's) for an explicit run, {} for a
    quasi-static one (``wst-cohesive --solver quasi-static`` refuses them)."""
    return {} if solver == "quasi_static" else dict(options)


def solver_flag(solver) -> dict:
    """The command-line option of ``solver`` ("explicit": the command's default, no option)."""
    return {"solver": "quasi-static"} if solver == "quasi_static" else {}


def wedge_angle_deg(config) -> float:
    """The full wedge angle [deg] of every WST: the DEM servo's (eq 4.15) and the IM's (interface_model)."""
    return float(config["interface_model"]["wedge_angle_deg"])


def _run(packing, args, inputs=None, priority=None, solver="explicit") -> dict:
    return {"packing": packing, "inputs": dict(inputs or {}), "args": args, "solver": solver, "priority": priority}


def _check_args(config, v_h, solver="explicit") -> str:
    """The homogeneous WST of the checks by ``solver`` (explicit: at the opening rate v_h [m/s], with the servo):
    material, geometry, window."""
    c = config["wst_cohesive"]
    m = c["material"]
    return cli_args({**law_args(config, solver), "ac_e_cmod": m["e_cmod"], "ac_k_ratio": m["k_ratio"],
                     "ac_sigma": m["sigma"], "ac_g_c": m["g_c"], "w_i": 0.0, **c["geometry"],
                     **explicit(solver, {**c["servo"], "v_h": v_h, "record_every": c["record_every"]}),
                     "wedge_angle_deg": wedge_angle_deg(config), "stop_fraction": c["stop_fraction"],
                     "delta_max": c["delta_max"], **solver_flag(solver), "quiet": True})


def rate_runs(config) -> dict:
    """wst_cohesive/rate/v{v_h in mm/s}mm_s: the rate check's specimen at every rate of rate_check.v_h."""
    rc = config["wst_cohesive"]["rate_check"]
    packing = packing_path(config, rc["packing"], rc["seed"])
    return {f"wst_cohesive/rate/v{number_tag(v * 1e3)}mm_s": _run(packing, _check_args(config, v)) for v in rc["v_h"]}


def size_runs(config) -> dict:
    """wst_cohesive/size/{packing}_seed{seed}: every packing and seed of size_check at its one rate, by its
    solver (size_check.solver; a quasi-static run is given no rate: explicit()). Explicit, they are among the
    reproduction's longest jobs (the R_mean = 1 mm WST to its window at 1 mm/s: about 930,000 steps of 10,700
    disks): priority "longest", so that a -j2 run does not end on them."""
    sc = config["wst_cohesive"]["size_check"]
    solver = sc["solver"]
    args = _check_args(config, sc["v_h"], solver)
    priority = "longest" if solver == "explicit" else None
    return {f"wst_cohesive/size/{pk}_seed{seed}": _run(packing_path(config, pk, seed), args, priority=priority,
                                                       solver=solver)
            for pk in sc["packings"] for seed in sc["seeds"]}


def _ac_reference(config, calibration, solver) -> str:
    """The options every AC calibration run by ``solver`` shares: the AC's elastic contact values
    (``calibration``), the law's options and the reference contact strength and energy."""
    ac = config["wst_cohesive"]["ac_calibration"]
    return " ".join([f"--ac-elastic {calibration}", cli_args({**law_args(config, solver),
                                                              "ac_sigma": ac["reference_sigma"],
                                                              "ac_g_c": ac["reference_g_c"]})])


def _window(config, solver) -> dict:
    c = config["wst_cohesive"]
    return {"stop_fraction": c["stop_fraction"], **explicit(solver, {"record_every": c["record_every"]}),
            **solver_flag(solver), "quiet": True}


def _ac_wst_args(config, calibration, solver, v_h) -> str:
    """The AC calibration's WST (no interface) by ``solver`` (explicit: at v_h [m/s]; quasi_static: no rate)."""
    c = config["wst_cohesive"]
    ac = c["ac_calibration"]
    return " ".join([_ac_reference(config, calibration, solver),
                     cli_args({"w_i": 0.0, **c["geometry"], **explicit(solver, {**c["servo"], "v_h": v_h}),
                               "wedge_angle_deg": wedge_angle_deg(config), "delta_max": ac["delta_max"],
                               **_window(config, solver), "solver": solver.replace("_", "-")})])


def ac_runs(config, calibration) -> dict:
    """wst_cohesive/ac/dtt_seed{seed} and wst_seed{seed}: the AC calibration's DTT (edge grips, no crack) and
    WST (no interface) of every seed, at the reference contact values, with the AC's elastic contact values
    from ``calibration`` (the elastic campaign's calibration.json), each by its solver (``dtt_solver``,
    ``wst_solver``; a quasi-static run is given no rate: explicit())."""
    c = config["wst_cohesive"]
    ac = c["ac_calibration"]
    dtt = " ".join([_ac_reference(config, calibration, ac["dtt_solver"]),
                    cli_args({"test": "dtt", "grip": "edges", "crack_length": 0.0, "w_i": 0.0,
                              **explicit(ac["dtt_solver"], {"v_h": ac["v_h"]}), **_window(config, ac["dtt_solver"])})])
    wst = _ac_wst_args(config, calibration, ac["wst_solver"], ac["v_h"])
    inputs = {"calibration": calibration}
    out = {}
    for kind, args, name, solver in (("dtt", dtt, ac["dtt_packing"], ac["dtt_solver"]),
                                     ("wst", wst, ac["wst_packing"], ac["wst_solver"])):
        for s in ac["seeds"]:
            out[f"wst_cohesive/ac/{kind}_seed{s}"] = _run(packing_path(config, name, s), args, inputs, "calibration",
                                                          solver)
    return out


def _ac_check_id(packing, seed, reference=False) -> str:
    return f"wst_cohesive/ac_check/wst_{packing}_seed{seed}{'_reference' if reference else ''}"


def ac_check_runs(config, calibration) -> dict:
    """wst_cohesive/ac_check/wst_{packing}_seed{seed} and ..._reference: the AC calibration's WST on
    ``ac_calibration.solver_check``'s packing and seeds twice, by the calibration's ``wst_solver`` (as the
    calibration runs it) and by the explicit engine at the check's v_h (a converged rate), the reference it
    is read against (``wst_coh_ac.rate_change``, ``wst_coh_ac_GIC.rate_change``: :func:`ac_check_pairs`).
    The check's packing may be coarser than the calibration's, whose explicit run would cost the most of any
    job (docs/quasi_static.md)."""
    ac = config["wst_cohesive"]["ac_calibration"]
    sc = ac["solver_check"]
    if ac["wst_solver"] == "explicit" and sc["v_h"] == ac["v_h"]:
        raise ConfigError(f"config wst_cohesive.ac_calibration.solver_check.v_h = {sc['v_h']!r} m/s equals "
                          f"ac_calibration.v_h with wst_solver = 'explicit': the check would compare a run with "
                          "itself; give the check another (slower) rate")
    inputs = {"calibration": calibration}
    out = {}
    for reference, solver, v_h in ((False, ac["wst_solver"], ac["v_h"]), (True, "explicit", sc["v_h"])):
        args = _ac_wst_args(config, calibration, solver, v_h)
        for s in sc["seeds"]:
            out[_ac_check_id(sc["packing"], s, reference)] = _run(packing_path(config, sc["packing"], s), args, inputs,
                                                                  solver=solver)
    return out


def ac_check_pairs(config) -> tuple:
    """(the check's runs by the calibration's solver, its explicit references) of the same specimens, in seed
    order: the netCDF files."""
    sc = config["wst_cohesive"]["ac_calibration"]["solver_check"]
    return tuple([f"results/{_ac_check_id(sc['packing'], s, ref)}.nc" for s in sc["seeds"]] for ref in (False, True))


def runs(config, calibration) -> dict:
    """Every run of the campaign: the rate and size checks, the AC calibration and its solver check."""
    return {**rate_runs(config), **size_runs(config), **ac_runs(config, calibration),
            **ac_check_runs(config, calibration)}


def outputs(ids) -> list:
    """The netCDF files of run ids."""
    return [f"results/{i}.nc" for i in ids]


def calibrate_args(config) -> str:
    """Arguments of ``python -m dem wst-cohesive-calibrate``: the AC's target Sigma^t [Pa] and G_IC [N/m]."""
    ac = config["wst_cohesive"]["ac_calibration"]
    return cli_args({"target_sigma": ac["Sigma_t"], "target_gic": ac["G_IC"]})


def crack_plane_args(config) -> str:
    """Arguments of ``python -m dem crack-plane`` on the size check's (homogeneous) packings."""
    return cli_args({"energy_width": config["cohesive_law"]["energy_width"], **config["wst_cohesive"]["geometry"],
                     "w_i": 0.0})
