# Cohesive wedge-splitting tests (thesis Chapter 4; docs/cohesive.md):
#   wst_cohesive: the preliminary checks of 4.3.2 (loading rate, particle size) and the measured strength
#     and energy calibration of the AC cohesive law (Sigma^t vs sigma_n by a DTT, G_IC vs G_c by a WST);
#   wst_interface: the interface WST of 4.4.4 (default point and the sweeps of Tables 4.1-4.4, mean curves
#     per point) and the direct tension tests of 4.5.
# The interface-model (IM) fits of the mean curves (`python -m dem im-fit`, dem/analysis/interface_model.py)
# and the tables/slopes built on them (Tables 4.1-4.4, the DTT's best crack length) join the default target
# when config wst_interface.im_fit is true (the default).
# Helpers (WSTC_*, WSTI_*) are in this file: they are used nowhere else.

WSTC = config["wst_cohesive"]
WSTI = config["wst_interface"]
WSTI_PLATE_ROTATION = WSTI.get("plate_rotation", "held")  # the WST runs' plates (config: held | free)
# the reading of eq 4.13 (config cohesive_law.energy_width; dem/laws/cohesive.py), passed to every run
LAW = {"energy_width": config["cohesive_law"]["energy_width"]}
# and the contact dashpots (config engine.beta_visc): every wst-cohesive run (WST and DTT)
RUN = {**LAW, "mu": config["cohesive_law"]["mu"], "plate_mu": config["cohesive_law"].get("plate_mu"),
       "beta_visc": config["engine"]["beta_visc"],
       "alpha": config["engine"]["alpha"]}


def _wstc_common(v_h):
    m, g, s = WSTC["material"], WSTC["geometry"], WSTC["servo"]
    return cli_args({**RUN, "ac_e_cmod": m["e_cmod"], "ac_k_ratio": m["k_ratio"], "ac_sigma": m["sigma"],
                     "ac_g_c": m["g_c"], "w_i": 0.0, **g, **s, "v_h": v_h, "stop_fraction": WSTC["stop_fraction"],
                     "delta_max": WSTC["delta_max"],
                     "record_every": WSTC["record_every"], "quiet": True})


WSTC_RATES = {number_tag(v * 1e3): v for v in WSTC["rate_check"]["v_h"]}  # tag in mm/s


def wstc_rate_runs(wildcards=None):
    return [f"results/wst_cohesive/rate/v{tag}mm_s.nc" for tag in WSTC_RATES]


def _wstc_size_items():
    sc = WSTC["size_check"]
    return [(pk, seed) for pk in sc["packings"] for seed in sc["seeds"]]


def wstc_size_runs(wildcards=None):
    return [f"results/wst_cohesive/size/{pk}_seed{seed}.nc" for pk, seed in _wstc_size_items()]


def wstc_rate_args(wildcards):
    return _wstc_common(WSTC_RATES[wildcards.v])


def wstc_size_args(wildcards):
    return _wstc_common(WSTC["size_check"]["v_h"])


def wstc_rate_packing(wildcards):
    rc = WSTC["rate_check"]
    return packing_path(rc["packing"], rc["seed"])


def wstc_size_packing(wildcards):
    return packing_path(wildcards.pk, wildcards.seed)


def wstc_size_packings(wildcards=None):
    return [packing_path(pk, seed) for pk, seed in _wstc_size_items()]


# --- AC calibration (measured Sigma^t / sigma_n and G_IC / G_c at the reference contact values) ---------
WSTC_AC = WSTC["ac_calibration"]


def _ac_reference_args():
    return cli_args({**RUN, "ac_sigma": WSTC_AC["reference_sigma"], "ac_g_c": WSTC_AC["reference_g_c"]})


def wstc_ac_dtt_args(wildcards):
    return " ".join([_ac_reference_args(), cli_args({"test": "dtt", "grip": "edges", "crack_length": 0.0, "w_i": 0.0, "v_h": WSTC_AC["v_h"],
                     "stop_fraction": WSTC["stop_fraction"], "record_every": WSTC["record_every"],
                     "quiet": True})])


def wstc_ac_wst_args(wildcards):
    g, s = WSTC["geometry"], WSTC["servo"]
    return " ".join([_ac_reference_args(), cli_args({"w_i": 0.0, **g, **s, "v_h": WSTC_AC["v_h"],
                     "delta_max": WSTC_AC["delta_max"], "stop_fraction": WSTC["stop_fraction"],
                     "record_every": WSTC["record_every"], "quiet": True})])


def wstc_ac_runs(wildcards=None):
    return {"dtt": [f"results/wst_cohesive/ac/dtt_seed{s}.nc" for s in WSTC_AC["seeds"]],
            "wst": [f"results/wst_cohesive/ac/wst_seed{s}.nc" for s in WSTC_AC["seeds"]]}


def wstc_ac_calibrate_args(wildcards):
    return cli_args({"target_sigma": WSTC_AC["Sigma_t"], "target_gic": WSTC_AC["G_IC"]})


# --- interface WST points ------------------------------------------------------------------------------

def _wsti_points():
    """Point tag -> interface parameters; the union of the sweeps (a common point runs once)."""
    pts, members = {}, {}
    d = WSTI["default"]
    for name, sw in WSTI["sweeps"].items():
        for v in sw["values"]:
            p = dict(d)
            p.update({k: sw[k] for k in ("E", "k_ratio", "sigma", "g_c", "w_i") if k in sw})
            p[sw["key"]] = v
            tag = (f"E{number_tag(p['E'])}_S{number_tag(p['sigma'])}_G{number_tag(p['g_c'])}"
                   f"_w{number_tag(p['w_i'] * 1e3)}mm")
            pts.setdefault(tag, p)
            members.setdefault(name, []).append(tag)
    return pts, members


WSTI_POINTS, WSTI_SWEEPS = _wsti_points()


def _elastic_fit_args():
    return f"--fit {ELASTIC_FIT}" if config["calibration"]["source"] == "fit" else "--thesis-fit"


def wsti_fit_input(wildcards):
    return {"fit": ELASTIC_FIT} if config["calibration"]["source"] == "fit" else {}


def wsti_run_args(wildcards, v_h=None):
    p = WSTI_POINTS[wildcards.point] if v_h is None else WSTI_POINTS[_wsti_default_tag()]
    g = WSTI["geometry"]
    s = WSTC["servo"]
    return " ".join([cli_args({**RUN, "int_E": p["E"], "int_k_ratio": p["k_ratio"], "int_sigma": p["sigma"],
                               "int_g_c": p["g_c"], "w_i": p["w_i"], **g, **s,
                               "plate_rotation": WSTI_PLATE_ROTATION,
                               "v_h": WSTI["v_h"] if v_h is None else v_h,
                               "ramp_opening": WSTI["ramp_opening"],
                               "stop_fraction": WSTI["stop_fraction"],
                               "stop_opening_factor": WSTI["stop_opening_factor"],
                               "window_force_fraction": WSTI.get("window_force_fraction"),
                               "record_every": WSTI["record_every"],
                               "quiet": True}), _elastic_fit_args()])


def _wsti_default_tag():
    d = WSTI["default"]
    tag = (f"E{number_tag(d['E'])}_S{number_tag(d['sigma'])}_G{number_tag(d['g_c'])}"
           f"_w{number_tag(d['w_i'] * 1e3)}mm")
    return tag if tag in WSTI_POINTS else next(iter(WSTI_POINTS))


def _wsti_seeds(tag):
    """The default point runs default_seeds (thesis: 3 specimens), the other sweep points run seeds."""
    return WSTI["default_seeds"] if tag == _wsti_default_tag() else WSTI["seeds"]


def wsti_point_runs(wildcards):
    return [f"results/wst_interface/{wildcards.point}/seed{s}.nc" for s in _wsti_seeds(wildcards.point)]


def wsti_means(wildcards=None):
    return [f"results/wst_interface/{tag}/mean_curve.nc" for tag in WSTI_POINTS]


def wsti_point_metrics(wildcards=None):
    return [f"results/wst_interface/{tag}/point.json" for tag in WSTI_POINTS]


def wsti_default_runs(wildcards=None):
    tag = _wsti_default_tag()
    return [f"results/wst_interface/{tag}/seed{s}.nc" for s in _wsti_seeds(tag)]


def wsti_sweep_figure_args(wildcards=None):
    return " ".join(f"{name}=results/wst_interface/{tag}/mean_curve.nc"
                    for name, tags in WSTI_SWEEPS.items() for tag in tags)


# --- DTT ------------------------------------------------------------------------------------------------
DTT = WSTI["dtt"]
DTT_A = {number_tag(a * 1e3): a for a in DTT["crack_length"]}


def dtt_runs(wildcards=None):
    return [f"results/dtt/a{tag}mm_seed{s}.nc" for tag in DTT_A for s in DTT["seeds"]]


def dtt_args(wildcards):
    return " ".join([cli_args({**RUN, "test": "dtt", "grip": DTT["grip"], "pin_height": DTT["pin_height"],
                               "crack_length": DTT_A[wildcards.a], "int_E": DTT["E"],
                               "int_k_ratio": WSTI["default"]["k_ratio"], "int_sigma": DTT["sigma"],
                               "int_g_c": DTT["g_c"], "w_i": DTT["w_i"], "v_h": WSTI["v_h"],
                               "ramp_opening": WSTI["ramp_opening"],
                               "interface_rule": WSTI["geometry"]["interface_rule"],
                               "stop_fraction": WSTI["stop_fraction"], "record_every": WSTI["record_every"],
                               "quiet": True}), _elastic_fit_args()])


# ======================================================================================================
rule wst_coh_rate_run:
    input:
        packing=wstc_rate_packing,
    output:
        "results/wst_cohesive/rate/v{v}mm_s.nc",
    params:
        code=code_version("wst-cohesive"),
        args=wstc_rate_args,
    log:
        "results/logs/wst_cohesive/rate/v{v}mm_s.log",
    benchmark:
        "results/benchmarks/wst_cohesive/rate/v{v}mm_s.tsv",
    threads: THREADS
    wildcard_constraints:
        v=wildcard_regex(WSTC_RATES),
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-cohesive --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule wst_coh_size_run:
    input:
        packing=wstc_size_packing,
    output:
        "results/wst_cohesive/size/{pk}_seed{seed}.nc",
    params:
        code=code_version("wst-cohesive"),
        args=wstc_size_args,
    log:
        "results/logs/wst_cohesive/size/{pk}_seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_cohesive/size/{pk}_seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        pk=wildcard_regex(WSTC["size_check"]["packings"]),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-cohesive --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule wst_coh_checks:
    input:
        rate=wstc_rate_runs,
        sizes=wstc_size_runs,
    output:
        checks="results/wst_cohesive/checks.json",
        metrics="results/wst_cohesive/metrics_checks.json",
    params:
        code=code_version("wst-cohesive-checks"),
    log:
        "results/logs/wst_cohesive/checks.log",
    benchmark:
        "results/benchmarks/wst_cohesive/checks.tsv",
    threads: 1
    shell:
        "python -m dem wst-cohesive-checks --rate {input.rate} --size {input.sizes} --out {output.checks} "
        "--metrics {output.metrics} > {log} 2>&1"


rule wst_coh_ac_dtt:
    input:
        packing=packing_path(WSTC_AC["dtt_packing"]),
        calibration=ELASTIC_CALIBRATION,
    output:
        "results/wst_cohesive/ac/dtt_seed{seed}.nc",
    params:
        code=code_version("wst-cohesive"),
        args=wstc_ac_dtt_args,
    log:
        "results/logs/wst_cohesive/ac/dtt_seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_cohesive/ac/dtt_seed{seed}.tsv",
    threads: THREADS
    priority: PRIORITY_CALIBRATION
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-cohesive --packing {input.packing} "
        "--ac-elastic {input.calibration} {params.args} --out {output} > {log} 2>&1"


rule wst_coh_ac_wst:
    input:
        packing=packing_path(WSTC_AC["wst_packing"]),
        calibration=ELASTIC_CALIBRATION,
    output:
        "results/wst_cohesive/ac/wst_seed{seed}.nc",
    params:
        code=code_version("wst-cohesive"),
        args=wstc_ac_wst_args,
    log:
        "results/logs/wst_cohesive/ac/wst_seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_cohesive/ac/wst_seed{seed}.tsv",
    threads: THREADS
    priority: PRIORITY_CALIBRATION
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-cohesive --packing {input.packing} "
        "--ac-elastic {input.calibration} {params.args} --out {output} > {log} 2>&1"


rule wst_coh_ac_calibrate:
    input:
        unpack(wstc_ac_runs),
        calibration=ELASTIC_CALIBRATION,
    output:
        contact="results/wst_cohesive/ac_contact.json",
        metrics="results/wst_cohesive/metrics_ac.json",
    params:
        code=code_version("wst-cohesive-calibrate"),
        args=wstc_ac_calibrate_args,
    log:
        "results/logs/wst_cohesive/ac_calibrate.log",
    benchmark:
        "results/benchmarks/wst_cohesive/ac_calibrate.tsv",
    threads: 1
    priority: PRIORITY_CALIBRATION
    shell:
        "python -m dem wst-cohesive-calibrate --dtt {input.dtt} --wst {input.wst} "
        "--calibration {input.calibration} {params.args} --out {output.contact} --metrics {output.metrics} "
        "> {log} 2>&1"


rule wst_int_run:
    input:
        unpack(wsti_fit_input),
        packing=packing_path(WSTI["packing"]),
        ac="results/wst_cohesive/ac_contact.json",
    output:
        "results/wst_interface/{point}/seed{seed}.nc",
    params:
        code=code_version("wst-cohesive"),
        args=wsti_run_args,
    log:
        "results/logs/wst_interface/{point}/seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_interface/{point}/seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        point=wildcard_regex(WSTI_POINTS),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-cohesive --packing {input.packing} --ac-contact {input.ac} "
        "{params.args} --out {output} > {log} 2>&1"


# the default point at the servo check's rate (the thesis's 1 mm/s): the F_v/F_h band of eq 4.15
WSTI_SERVO = WSTI["servo_check"]


def wsti_servo_args(wildcards):
    return wsti_run_args(wildcards, v_h=WSTI_SERVO["v_h"]) + f" --profile-bins {WSTI_SERVO['profile_bins']}"


def wsti_servo_runs(wildcards=None):
    return [f"results/wst_interface/servo_check/seed{s}.nc" for s in WSTI_SERVO["seeds"]]


rule wst_int_servo_run:
    input:
        unpack(wsti_fit_input),
        packing=packing_path(WSTI["packing"]),
        ac="results/wst_cohesive/ac_contact.json",
    output:
        "results/wst_interface/servo_check/seed{seed}.nc",
    params:
        code=code_version("wst-cohesive"),
        args=wsti_servo_args,
    log:
        "results/logs/wst_interface/servo_check/seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_interface/servo_check/seed{seed}.tsv",
    threads: THREADS
    priority: PRIORITY_LONGEST
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-cohesive --packing {input.packing} --ac-contact {input.ac} "
        "{params.args} --out {output} > {log} 2>&1"


if WSTI["im_load_point"] == "pivot" and WSTI_PLATE_ROTATION != "free":
    raise WorkflowError("config wst_interface.im_load_point = 'pivot' needs wst_interface.plate_rotation = 'free' "
                        f"(got {WSTI_PLATE_ROTATION!r}): a held plate carries a couple besides its force, so its "
                        "pivot is not a load point")


# the band's own law: a face-grip DTT (a = 0, uniform opening) of the servo check's specimens; `dem im-band`
# reads it with the servo check's WST (the IM's band law, strength profile and lever; docs/cohesive.md)
WSTI_BAND = WSTI["band_check"]
if not set(WSTI_BAND["seeds"]) <= set(WSTI_SERVO["seeds"]):
    raise WorkflowError(f"config wst_interface.band_check.seeds = {WSTI_BAND['seeds']} must be a subset of "
                        f"wst_interface.servo_check.seeds = {WSTI_SERVO['seeds']} (im-band reads both runs)")


def wsti_band_dtt_args(wildcards):
    d = WSTI["default"]
    return " ".join([cli_args({**RUN, "test": "dtt", "grip": "edges", "crack_length": 0.0, "int_E": d["E"],
                               "int_k_ratio": d["k_ratio"], "int_sigma": d["sigma"], "int_g_c": d["g_c"],
                               "w_i": d["w_i"], "v_h": WSTI_BAND["v_h"], "delta_max": WSTI_BAND["delta_max"],
                               "ramp_opening": WSTI["ramp_opening"],
                               "interface_rule": WSTI["geometry"]["interface_rule"],
                               "stop_fraction": WSTI["stop_fraction"], "record_every": WSTI["record_every"],
                               "profile_bins": WSTI_BAND["profile_bins"], "quiet": True}),
                     _elastic_fit_args()])


rule wst_int_band_dtt:
    input:
        unpack(wsti_fit_input),
        packing=packing_path(WSTI["packing"], "{seed}"),
        ac="results/wst_cohesive/ac_contact.json",
    output:
        "results/wst_interface/band_check/dtt_seed{seed}.nc",
    params:
        code=code_version("wst-cohesive"),
        args=wsti_band_dtt_args,
    log:
        "results/logs/wst_interface/band_check/dtt_seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_interface/band_check/dtt_seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-cohesive --packing {input.packing} --ac-contact {input.ac} "
        "{params.args} --out {output} > {log} 2>&1"


rule wst_int_band_im:
    input:
        dtt="results/wst_interface/band_check/dtt_seed{seed}.nc",
        wst="results/wst_interface/servo_check/seed{seed}.nc",
    output:
        data="results/wst_interface/band_check/im_band_seed{seed}.json",
        metrics="results/wst_interface/band_check/metrics_seed{seed}.json",
    params:
        code=code_version("im-band"),
        args=lambda wildcards: cli_args({"n_springs": IM_CFG["n_springs"], "x_f": float(IM_CFG["x_f"]),
                                         "wedge_angle_deg": float(IM_CFG["wedge_angle_deg"])}),
    log:
        "results/logs/wst_interface/band_check/im_band_seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_interface/band_check/im_band_seed{seed}.tsv",
    threads: 1
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "python -m dem im-band --dtt {input.dtt} --wst {input.wst} {params.args} --out {output.data} "
        "--metrics {output.metrics} > {log} 2>&1"


register_campaign(
    "wst_interface_band",
    targets=[f"results/wst_interface/band_check/im_band_seed{s}.json" for s in WSTI_BAND["seeds"]],
    metrics=f"results/wst_interface/band_check/metrics_seed{WSTI_BAND['seeds'][0]}.json",
)


rule wst_int_servo_mean:
    input:
        wsti_servo_runs,
    output:
        curve="results/wst_interface/servo_check/mean_curve.nc",
        metrics="results/wst_interface/servo_check/point.json",
    params:
        code=code_version("wst-cohesive-mean"),
    log:
        "results/logs/wst_interface/servo_check/mean.log",
    benchmark:
        "results/benchmarks/wst_interface/servo_check/mean.tsv",
    threads: 1
    shell:
        "python -m dem wst-cohesive-mean --out {output.curve} --metrics {output.metrics} {input} > {log} 2>&1"


rule wst_int_mean:
    input:
        wsti_point_runs,
    output:
        curve="results/wst_interface/{point}/mean_curve.nc",
        metrics="results/wst_interface/{point}/point.json",
    params:
        code=code_version("wst-cohesive-mean"),
    log:
        "results/logs/wst_interface/{point}/mean.log",
    benchmark:
        "results/benchmarks/wst_interface/{point}/mean.tsv",
    threads: 1
    wildcard_constraints:
        point=wildcard_regex(WSTI_POINTS),
    shell:
        "python -m dem wst-cohesive-mean --out {output.curve} --metrics {output.metrics} {input} > {log} 2>&1"


def wsti_rate_fast_runs(wildcards=None):
    """The default point's runs at the campaign rate on the servo check's specimens (the rate check)."""
    tag = _wsti_default_tag()
    return [f"results/wst_interface/{tag}/seed{s}.nc" for s in WSTI_SERVO["seeds"] if s in _wsti_seeds(tag)]


rule wst_int_metrics:
    input:
        points=wsti_point_metrics,
        servo="results/wst_interface/servo_check/point.json",
        fast=wsti_rate_fast_runs,
        slow=wsti_servo_runs,
    output:
        "results/wst_interface/metrics.json",
    params:
        code=code_version("wst-interface-metrics"),
    log:
        "results/logs/wst_interface/metrics.log",
    threads: 1
    shell:
        "python -m dem wst-interface-metrics --servo-point {input.servo} --points {input.points} "
        "--fast-runs {input.fast} --slow-runs {input.slow} --out {output} > {log} 2>&1"


rule dtt_run:
    input:
        unpack(wsti_fit_input),
        packing=packing_path(WSTI["packing"], "{seed}"),
        ac="results/wst_cohesive/ac_contact.json",
    output:
        "results/dtt/a{a}mm_seed{seed}.nc",
    params:
        code=code_version("wst-cohesive"),
        args=dtt_args,
    log:
        "results/logs/dtt/a{a}mm_seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_interface/dtt/a{a}mm_seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        a=wildcard_regex(DTT_A),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-cohesive --packing {input.packing} --ac-contact {input.ac} "
        "{params.args} --out {output} > {log} 2>&1"


rule wst_cohesive_figures:
    input:
        rate=wstc_rate_runs,
        sizes=wstc_size_runs,
        default=wsti_default_runs,
        means=wsti_means,
        dtt=dtt_runs,
        # the IM fit the DTT is compared with (Figure 4.25's homogeneous IM); defined with the IM rules below
        dtt_reference=lambda wildcards: wsti_dtt_reference() if WSTI["im_fit"] else [],
    output:
        report(directory("results/figures/wst_cohesive"), patterns=["{name}.png"],
               caption="../report/wst_cohesive.rst", category="Chapter 4 - cohesive and interface WST", labels={"figure": "{name}"}),
    params:
        code=code_version("wst-cohesive-figures"),
        sweep=wsti_sweep_figure_args,
        dtt_reference=lambda wildcards, input: f"--dtt-reference {input.dtt_reference}" if input.dtt_reference else "",
    log:
        "results/logs/wst_cohesive/figures.log",
    benchmark:
        "results/benchmarks/wst_cohesive/figures.tsv",
    threads: 1
    shell:
        "python -m dem wst-cohesive-figures --outdir {output} --rate {input.rate} --size {input.sizes} "
        "--default-runs {input.default} --sweep {params.sweep} --dtt {input.dtt} {params.dtt_reference} > {log} 2>&1"


# --- IM fits: `python -m dem im-fit` (dem/analysis/interface_model.py) ---------------------------------
if WSTI["im_fit"] and not (dem_root() / "analysis" / "interface_model.py").is_file():
    raise WorkflowError("config wst_interface.im_fit is true but dem/analysis/interface_model.py (the IM and "
                        "`python -m dem im-fit`) is not in this checkout; set im_fit: false")

if WSTI["im_fit"]:

    rule wst_int_im_fit:
        input:
            "results/wst_interface/{point}/mean_curve.nc",
        output:
            "results/wst_interface/{point}/im_fit.json",
        params:
            code=code_version("im-fit"),
            args=lambda wildcards: f"{im_fit_args()} --load-point {WSTI['im_load_point']}",
        log:
            "results/logs/wst_interface/{point}/im_fit.log",
        threads: 1
        wildcard_constraints:
            point=wildcard_regex(WSTI_POINTS),
        shell:
            "NUMBA_NUM_THREADS={threads} python -m dem im-fit --curve {input} {params.args} --out {output} "
            "> {log} 2>&1"


    def wsti_table_points(wildcards=None):
        return {"mean": wsti_means(), "fit": [f"results/wst_interface/{tag}/im_fit.json" for tag in WSTI_POINTS]}

    def wsti_table_args(wildcards=None):
        return " ".join(f"{name}=results/wst_interface/{tag}/mean_curve.nc=results/wst_interface/{tag}/im_fit.json"
                        for name, tags in WSTI_SWEEPS.items() for tag in tags)

    def wsti_dtt_reference(wildcards=None):
        # the WST point of the DTT's interface: the thickness sweep's point with the DTT's w_i, else the default
        for tag in WSTI_SWEEPS.get("w", []):
            if abs(WSTI_POINTS[tag]["w_i"] - DTT["w_i"]) < 1e-12:
                return f"results/wst_interface/{tag}/im_fit.json"
        return wsti_default_runs()[0].rsplit("/", 1)[0] + "/im_fit.json"

    rule wst_int_table:
        input:
            unpack(wsti_table_points),
            dtt=dtt_runs,
            dtt_reference=wsti_dtt_reference,
        output:
            tables=[f"results/wst_interface/table4_{k}.csv" for k in (1, 2, 3, 4)],
            metrics="results/wst_interface/metrics_im.json",
        params:
            code=code_version("wst-interface-table"),
            points=wsti_table_args,
        log:
            "results/logs/wst_interface/table.log",
        threads: 1
        shell:
            "python -m dem wst-interface-table --points {params.points} --dtt {input.dtt} "
            "--dtt-reference {input.dtt_reference} --outdir results/wst_interface --metrics {output.metrics} "
            "> {log} 2>&1"

    register_campaign(
        "wst_interface_im",
        targets=[f"results/wst_interface/table4_{k}.csv" for k in (1, 2, 3, 4)],
        metrics="results/wst_interface/metrics_im.json",
    )


# --- the straight-crack energy of the interface packings (dem/analysis/crack_plane.py): reads G_IC/G_int --
rule wst_int_crack_plane:
    input:
        [packing_path(WSTI["packing"], s) for s in _wsti_seeds(_wsti_default_tag())],
    output:
        data="results/wst_interface/crack_plane.json",
        metrics="results/wst_interface/metrics_crack_plane.json",
    params:
        code=code_version("crack-plane"),
        args=lambda wildcards: cli_args({**LAW, **{k: v for k, v in WSTI["geometry"].items()},
                                         "w_i": WSTI["default"]["w_i"]}),
    log:
        "results/logs/wst_interface/crack_plane.log",
    benchmark:
        "results/benchmarks/wst_interface/crack_plane.tsv",
    threads: 1
    shell:
        "python -m dem crack-plane --packing {input} {params.args} --out {output.data} "
        "--metrics {output.metrics} > {log} 2>&1"


# the same for the size check's packings (homogeneous 4.3.2 specimen): G_IC/G_c against the packing's own
# straight-crack release, per radius (docs/cohesive.md)
rule wst_coh_size_crack_plane:
    input:
        wstc_size_packings,
    output:
        data="results/wst_cohesive/size_crack_plane.json",
    params:
        code=code_version("crack-plane"),
        args=cli_args({**LAW, **WSTC["geometry"], "w_i": 0.0}),
    log:
        "results/logs/wst_cohesive/size_crack_plane.log",
    benchmark:
        "results/benchmarks/wst_cohesive/size_crack_plane.tsv",
    threads: 1
    shell:
        "python -m dem crack-plane --packing {input} {params.args} --out {output.data} > {log} 2>&1"


register_campaign(
    "wst_interface_crack_plane",
    targets=["results/wst_interface/crack_plane.json"],
    metrics="results/wst_interface/metrics_crack_plane.json",
)

register_campaign(
    "wst_cohesive",
    targets=["results/wst_cohesive/checks.json", "results/wst_cohesive/size_crack_plane.json"],
    metrics="results/wst_cohesive/metrics_checks.json",
)

register_campaign(
    "wst_cohesive_ac_calibration",
    targets=["results/wst_cohesive/ac_contact.json"],
    metrics="results/wst_cohesive/metrics_ac.json",
)

register_campaign(
    "wst_interface",
    targets=wsti_means() + dtt_runs() + ["results/figures/wst_cohesive"]
    + ([f"results/wst_interface/{tag}/im_fit.json" for tag in WSTI_POINTS] if WSTI["im_fit"] else []),
    metrics="results/wst_interface/metrics.json",
)
