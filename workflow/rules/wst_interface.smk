# Cohesive wedge-splitting tests (thesis Chapter 4; docs/cohesive.md):
#   wst_cohesive: the preliminary checks of 4.3.2 (loading rate, particle size) and the measured strength
#     and energy calibration of the AC cohesive law (Sigma^t vs sigma_n by a DTT, G_IC vs G_c by a WST);
#   wst_interface: the interface WST of 4.4.4 (default point and the sweeps of Tables 4.1-4.4, mean curves
#     per point) and the direct tension tests of 4.5 (results/dtt/).
# Which runs exist and their arguments: dem/campaigns/wst_cohesive.py and wst_interface.py (tested without
# Snakemake); every run is one job of rule wst_cohesive_run. The interface-model (IM) fits of the mean curves
# (`python -m dem im-fit`) and the tables built on them (Tables 4.1-4.4, the DTT's best crack length) join the
# default target when config wst_interface.im_fit is true (the default).

from dem.campaigns import wst_cohesive as wstc_campaign
from dem.campaigns import wst_interface as wsti_campaign

WSTI = config["wst_interface"]
try:
    WST_COHESIVE_RUNS = {**wstc_campaign.runs(config, ELASTIC_CALIBRATION), **wsti_campaign.runs(config, ELASTIC_FIT)}
    WSTI_POINTS, WSTI_SWEEPS = wsti_campaign.points(config)
except ConfigError as e:
    raise WorkflowError(str(e)) from None
WSTI_MEANS = wsti_campaign.mean_inputs(config)  # point (a tag, or servo_check) -> its runs
WSTI_DEFAULT = wsti_campaign.default_tag(config)
WSTI_DTT_REFERENCE = [wsti_campaign.dtt_reference(config)] if WSTI["im_fit"] else []
RUN_PRIORITY = {None: 0, "calibration": PRIORITY_CALIBRATION, "longest": PRIORITY_LONGEST}


def wst_cohesive_runs(prefix):
    """The netCDF files of the runs whose id starts with prefix."""
    return wstc_campaign.outputs(i for i in WST_COHESIVE_RUNS if i.startswith(prefix))


def wst_cohesive_run_input(wildcards):
    run = WST_COHESIVE_RUNS[wildcards.run]
    return {"packing": run["packing"], **run["inputs"]}


def wst_cohesive_run_args(wildcards):
    return WST_COHESIVE_RUNS[wildcards.run]["args"]


def wst_cohesive_run_code(wildcards):
    return run_code_version("wst-cohesive", WST_COHESIVE_RUNS[wildcards.run]["solver"])


def wst_cohesive_run_priority(wildcards):
    return RUN_PRIORITY[WST_COHESIVE_RUNS[wildcards.run]["priority"]]


def wsti_mean_runs(wildcards):
    return WSTI_MEANS[wildcards.point]


# ======================================================================================================
rule wst_cohesive_run:
    input:
        unpack(wst_cohesive_run_input),
    output:
        "results/{run}.nc",
    params:
        code=wst_cohesive_run_code,
        args=wst_cohesive_run_args,
    log:
        "results/logs/{run}.log",
    benchmark:
        "results/benchmarks/{run}.tsv",
    threads: THREADS
    priority: wst_cohesive_run_priority
    wildcard_constraints:
        run=wildcard_regex(WST_COHESIVE_RUNS),
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-cohesive --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule wst_coh_checks:
    input:
        rate=wst_cohesive_runs("wst_cohesive/rate/"),
        sizes=wst_cohesive_runs("wst_cohesive/size/"),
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


rule wst_coh_ac_calibrate:
    input:
        dtt=wst_cohesive_runs("wst_cohesive/ac/dtt_"),
        wst=wst_cohesive_runs("wst_cohesive/ac/wst_"),
        calibration=ELASTIC_CALIBRATION,
    output:
        contact=wstc_campaign.AC_CONTACT,
        metrics="results/wst_cohesive/metrics_ac.json",
    params:
        code=code_version("wst-cohesive-calibrate"),
        args=wstc_campaign.calibrate_args(config),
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


rule wst_coh_ac_check:
    input:
        runs=wstc_campaign.ac_check_pairs(config)[0],
        reference=wstc_campaign.ac_check_pairs(config)[1],
    output:
        "results/wst_cohesive/metrics_ac_check.json",
    params:
        code=code_version("wst-cohesive-ac-check"),
    log:
        "results/logs/wst_cohesive/ac_check.log",
    threads: 1
    shell:
        "python -m dem wst-cohesive-ac-check --runs {input.runs} --reference-runs {input.reference} "
        "--out {output} > {log} 2>&1"


# the band's own law: a face-grip DTT (a = 0, uniform opening) of the servo check's specimens; `dem im-band`
# reads it with the servo check's WST (the IM's band law, strength profile and lever; docs/cohesive.md)
rule wst_int_band_im:
    input:
        dtt="results/wst_interface/band_check/dtt_seed{seed}.nc",
        wst="results/wst_interface/servo_check/seed{seed}.nc",
    output:
        data="results/wst_interface/band_check/im_band_seed{seed}.json",
        metrics="results/wst_interface/band_check/metrics_seed{seed}.json",
    params:
        code=code_version("im-band"),
        args=wsti_campaign.band_im_args(config),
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
    targets=[f"results/wst_interface/band_check/im_band_seed{s}.json" for s in WSTI["band_check"]["seeds"]],
    metrics=f"results/wst_interface/band_check/metrics_seed{WSTI['band_check']['seeds'][0]}.json",
)


# the mean curve of every point, and of the servo check (the default point at the thesis's 1 mm/s)
rule wst_int_mean:
    input:
        wsti_mean_runs,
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
        point=wildcard_regex(WSTI_MEANS),
    shell:
        "python -m dem wst-cohesive-mean --out {output.curve} --metrics {output.metrics} {input} > {log} 2>&1"


rule wst_int_metrics:
    input:
        points=[f"results/wst_interface/{tag}/point.json" for tag in WSTI_POINTS],
        servo="results/wst_interface/servo_check/point.json",
        fast=wsti_campaign.rate_fast_runs(config),
        slow=WSTI_MEANS["servo_check"],
        dtt=wsti_campaign.dtt_check_pairs(config)[0],
        dtt_check=wsti_campaign.dtt_check_pairs(config)[1],
    output:
        "results/wst_interface/metrics.json",
    params:
        code=code_version("wst-interface-metrics"),
        args=cli_args({"wedge_angle_deg": wstc_campaign.wedge_angle_deg(config)}),
    log:
        "results/logs/wst_interface/metrics.log",
    threads: 1
    shell:
        "python -m dem wst-interface-metrics --servo-point {input.servo} --points {input.points} "
        "--fast-runs {input.fast} --slow-runs {input.slow} --dtt-runs {input.dtt} --dtt-check-runs {input.dtt_check} "
        "{params.args} --out {output} > {log} 2>&1"


rule wst_cohesive_figures:
    input:
        rate=wst_cohesive_runs("wst_cohesive/rate/"),
        sizes=wst_cohesive_runs("wst_cohesive/size/"),
        default=WSTI_MEANS[WSTI_DEFAULT],
        means=[f"results/wst_interface/{tag}/mean_curve.nc" for tag in WSTI_POINTS],
        dtt=wst_cohesive_runs("dtt/"),
        # the IM fit the DTT is compared with (Figure 4.25's homogeneous IM)
        dtt_reference=WSTI_DTT_REFERENCE,
    output:
        report(directory("results/figures/wst_cohesive"), patterns=["{name}.png"],
               caption="../report/wst_cohesive.rst", category="Chapter 4 - cohesive and interface WST", labels={"figure": "{name}"}),
    params:
        code=code_version("wst-cohesive-figures"),
        sweep=" ".join(wsti_campaign.sweep_means(config)),
        args=cli_args({"dtt_reference": (WSTI_DTT_REFERENCE or [None])[0],
                       "wedge_angle_deg": wstc_campaign.wedge_angle_deg(config)}),
    log:
        "results/logs/wst_cohesive/figures.log",
    benchmark:
        "results/benchmarks/wst_cohesive/figures.tsv",
    threads: 1
    shell:
        "python -m dem wst-cohesive-figures --outdir {output} --rate {input.rate} --size {input.sizes} "
        "--default-runs {input.default} --sweep {params.sweep} --dtt {input.dtt} {params.args} > {log} 2>&1"


# --- IM fits: `python -m dem im-fit` (dem/analysis/interface_model.py) ---------------------------------
if WSTI["im_fit"]:

    rule wst_int_im_fit:
        input:
            "results/wst_interface/{point}/mean_curve.nc",
        output:
            "results/wst_interface/{point}/im_fit.json",
        params:
            code=code_version("im-fit"),
            args=f"{im_fit_args()} --load-point {WSTI['im_load_point']}",
        log:
            "results/logs/wst_interface/{point}/im_fit.log",
        threads: 1
        wildcard_constraints:
            point=wildcard_regex(WSTI_POINTS),
        shell:
            "NUMBA_NUM_THREADS={threads} python -m dem im-fit --curve {input} {params.args} --out {output} "
            "> {log} 2>&1"

    rule wst_int_table:
        input:
            mean=[f"results/wst_interface/{tag}/mean_curve.nc" for tag in WSTI_POINTS],
            fit=[f"results/wst_interface/{tag}/im_fit.json" for tag in WSTI_POINTS],
            dtt=wst_cohesive_runs("dtt/"),
            dtt_reference=WSTI_DTT_REFERENCE,
        output:
            tables=[f"results/wst_interface/table4_{k}.csv" for k in (1, 2, 3, 4)],
            metrics="results/wst_interface/metrics_im.json",
        params:
            code=code_version("wst-interface-table"),
            points=" ".join(wsti_campaign.table_points(config)),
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
        wsti_campaign.crack_plane_packings(config),
    output:
        data="results/wst_interface/crack_plane.json",
        metrics="results/wst_interface/metrics_crack_plane.json",
    params:
        code=code_version("crack-plane"),
        args=wsti_campaign.crack_plane_args(config),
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
        [WST_COHESIVE_RUNS[i]["packing"] for i in wstc_campaign.size_runs(config)],
    output:
        data="results/wst_cohesive/size_crack_plane.json",
    params:
        code=code_version("crack-plane"),
        args=wstc_campaign.crack_plane_args(config),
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
    targets=[wstc_campaign.AC_CONTACT],
    metrics="results/wst_cohesive/metrics_ac.json",
)

register_campaign(
    "wst_cohesive_ac_check",
    targets=["results/wst_cohesive/metrics_ac_check.json"],
    metrics="results/wst_cohesive/metrics_ac_check.json",
)

register_campaign(
    "wst_interface",
    targets=[f"results/wst_interface/{tag}/mean_curve.nc" for tag in WSTI_POINTS] + wst_cohesive_runs("dtt/")
    + ["results/figures/wst_cohesive"]
    + ([f"results/wst_interface/{tag}/im_fit.json" for tag in WSTI_POINTS] if WSTI["im_fit"] else []),
    metrics="results/wst_interface/metrics.json",
)
