# Brittle wedge-splitting tests (thesis Section 3.6): bonded specimens with a groove and a starter crack a/b,
# opened by two rigid loading groups; compared with LEFM (eq 3.20, 3.21) using K_IC from eq 3.19 with the
# beta of the cracked-plate campaign (its fit.json is an input). wst_brittle.solver runs the specimens by the
# quasi-static solver or the explicit engine; the specimens of rate_check (a/b = 0.3 and 0.7) run again by
# the explicit engine at half the opening rate: the quasi-static check (the rate halved, or the quasi-static
# solver against it), its metric the worst. Helpers (WSTB, wst_brittle_*): the brittle-WST section of
# common.smk and the ones below.

_WSTB_RC = WSTB["rate_check"]
_wstb_rc_off = [x for x in _WSTB_RC["a_over_b"] if number_tag(x) not in WSTB_AB]
if _wstb_rc_off or _WSTB_RC["seed"] not in WSTB["seeds"]:
    raise WorkflowError(f"config error: wst_brittle.rate_check = {_WSTB_RC}; each a_over_b must be one of "
                        f"wst_brittle.a_over_b {WSTB['a_over_b']} and the seed one of wst_brittle.seeds "
                        f"{WSTB['seeds']} (the check reruns campaign specimens)")


def wst_brittle_run_args(wildcards):
    """The campaign's specimen: the quasi-static solver (no rate, no damping) or the explicit engine."""
    if WSTB["solver"] == "explicit":
        return "--solver explicit " + wst_brittle_args(wildcards)
    keys = ("e_cmod", "k_ratio", "fn_max", "fs_max", "groove_width", "groove_depth", "support_width", "loading",
            "load_line_depth", "plate_height", "stop_fraction")
    return (f"--solver quasi-static --a-over-b {WSTB_AB[wildcards.ab]!r} "
            + cli_args({k: WSTB[k] for k in keys} | {"quiet": True}))


def wst_brittle_check_args(wildcards):
    """The rate check's specimen: the explicit engine at half the campaign's opening rate."""
    return f"--solver explicit --a-over-b {WSTB_AB[wildcards.ab]!r} {_wst_brittle_common(0.5 * WSTB['v_h'])}"


def wst_brittle_check_pairs(wildcards=None):
    """Per a/b of the rate check: the campaign's specimen and the same one by the explicit engine at v_h / 2."""
    out = []
    for x in _WSTB_RC["a_over_b"]:
        tag = number_tag(x)
        out += [f"results/wst_brittle/runs/ab{tag}_seed{_WSTB_RC['seed']}.nc",
                f"results/wst_brittle/rate_check/ab{tag}_seed{_WSTB_RC['seed']}.nc"]
    return out


rule wst_brittle_run:
    input:
        packing=packing_path("wst_brittle"),
    output:
        "results/wst_brittle/runs/ab{ab}_seed{seed}.nc",
    params:
        code=run_code_version("wst-brittle", WSTB["solver"], WSTB["start_fraction"] > 0),
        args=wst_brittle_run_args,
    log:
        "results/logs/wst_brittle/runs/ab{ab}_seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_brittle/runs/ab{ab}_seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        ab=wildcard_regex(WSTB_AB),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-brittle --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule wst_brittle_half_rate:
    input:
        packing=packing_path("wst_brittle"),
    output:
        "results/wst_brittle/rate_check/ab{ab}_seed{seed}.nc",
    params:
        code=run_code_version("wst-brittle", "explicit", WSTB["start_fraction"] > 0),
        args=wst_brittle_check_args,
    log:
        "results/logs/wst_brittle/rate_check/ab{ab}_seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_brittle/rate_check/ab{ab}_seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        ab=wildcard_regex(WSTB_AB),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-brittle --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule wst_brittle_aggregate:
    input:
        runs=wst_brittle_runs,
        rate=wst_brittle_check_pairs,
        crack_fit="results/cracked_plate/fit.json",
    output:
        data="results/wst_brittle/wst_brittle.nc",
        metrics="results/wst_brittle/metrics.json",
    params:
        code=code_version("wst-brittle-aggregate"),
    log:
        "results/logs/wst_brittle/aggregate.log",
    benchmark:
        "results/benchmarks/wst_brittle/aggregate.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-brittle-aggregate --crack-fit {input.crack_fit} "
        "--out {output.data} --metrics {output.metrics} {input.runs} --rate-check {input.rate} > {log} 2>&1"


rule wst_brittle_figures:
    input:
        data="results/wst_brittle/wst_brittle.nc",
    output:
        report(directory("results/figures/wst_brittle"), patterns=["{name}.png"],
               caption="../report/wst_brittle.rst", category="Chapter 3 - brittle WST", labels={"figure": "{name}"}),
    params:
        code=code_version("wst-brittle-figures"),
    log:
        "results/logs/wst_brittle/figures.log",
    benchmark:
        "results/benchmarks/wst_brittle/figures.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-brittle-figures --data {input.data} --outdir {output} "
        "> {log} 2>&1"


register_campaign(
    "wst_brittle",
    targets=["results/wst_brittle/wst_brittle.nc", "results/figures/wst_brittle"],
    metrics="results/wst_brittle/metrics.json",
)
