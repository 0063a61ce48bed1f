# Fiber glass grids in 4-point bending (thesis Section 5.8): reinforcement bars (eq 5.17), interface layers
# (K_t from the shear test, eq 5.21), and their effect on F_v0 and on the L2R fatigue life. Geometry and
# choices: docs/fiber.md. Helpers of this campaign live here (built from common.smk's), so that the campaign
# is one file: FIBER, fiber_* below.

import json as _json

FIBER = config["fiber"]
FIBER_SEEDS = FIBER["seeds"]
FIBER_CASES = FIBER["cases"]
FIBER_RUNS = [(r["case"], s) for r in FIBER["fatigue_runs"] for s in r["seeds"]]

for _case, _seed in FIBER_RUNS:
    if _case not in FIBER_CASES:
        raise WorkflowError(f"config error: fiber.fatigue_runs names case {_case!r}; known cases: "
                            f"{', '.join(FIBER_CASES)}")
    if _seed not in FIBER_SEEDS:
        raise WorkflowError(f"config error: fiber.fatigue_runs: seed {_seed} of case {_case!r} is not in "
                            f"fiber.seeds = {FIBER_SEEDS}")
if FIBER["shear_test"]["setup"] not in FIBER["shear_test"]["setups"]:
    raise WorkflowError(f"config error: fiber.shear_test.setup = {FIBER['shear_test']['setup']!r} must be one "
                        f"of fiber.shear_test.setups = {FIBER['shear_test']['setups']}")


def _fiber_material():
    return cli_args({k: FIBER[k] for k in ("e_cmod", "k_ratio", "e_f", "a_f", "coupled_bar_offset",
                                           "k_ratio_int")}
                    | {"layout": _json.dumps(FIBER["layout"], sort_keys=True), "quiet": True})


def fiber_monotonic_args(wildcards):
    return f"{_fiber_material()} --delta-v {' '.join(repr(float(v)) for v in FIBER['monotonic']['delta_v'])}"


def fiber_shear_args(wildcards):
    st = FIBER["shear_test"]
    return (cli_args({"e_cmod": FIBER["e_cmod"], "k_ratio": FIBER["k_ratio"], "delta_s": st["delta_s"],
                      "k_ratio_int": FIBER["k_ratio_int"], "length": FIBER["layout"]["length"],
                      "height": FIBER["layout"]["height"], "quiet": True})
            + f" --kn-int {' '.join(repr(float(k)) for k in st['kn_int'])} --setups {' '.join(st['setups'])}")


def fiber_fit_args(wildcards):
    st = FIBER["shear_test"]
    return cli_args({"setup": st["setup"], "degree": st["degree"]})


def _fiber_cases_json():
    return cli_args({"cases": _json.dumps(FIBER_CASES, sort_keys=True)})


def fiber_fv0_args(wildcards):
    sw = FIBER["fv0_sweep"]
    return (f"{_fiber_material()} {_fiber_cases_json()} {cli_args({'sweep_eps_max': sw['eps_max']})} "
            f"--kn-sweep {' '.join(repr(float(k)) for k in sw['kn_int'])}")


def fiber_fatigue_args(wildcards):
    fa = FIBER["fatigue"]
    return (f"{_fiber_material()} {_fiber_cases_json()} "
            + cli_args({"case": wildcards.case, "c": fa["c"], "alpha": fa["alpha"], "beta": fa["beta"],
                        "integrator": fa["integrator"], "tol": fa["tol"], "stop_ratio": fa["stop_ratio"],
                        "max_cycles": fa["max_cycles"]}))


def fiber_monotonic_runs(wildcards=None):
    return [f"results/fiber/monotonic/seed{s}.nc" for s in FIBER_SEEDS]


def fiber_shear_runs(wildcards=None):
    return [f"results/fiber/shear/seed{s}.nc" for s in FIBER_SEEDS]


def fiber_fv0_runs(wildcards=None):
    return [f"results/fiber/fv0/seed{s}.nc" for s in FIBER_SEEDS]


def fiber_fatigue_runs(wildcards=None):
    return [f"results/fiber/fatigue/{c}_seed{s}.nc" for c, s in FIBER_RUNS]


rule fiber_monotonic:
    input:
        packing=packing_path(FIBER["packing"]),
    output:
        "results/fiber/monotonic/seed{seed}.nc",
    params:
        code=code_version("fiber-monotonic"),
        args=fiber_monotonic_args,
    log:
        "results/logs/fiber/monotonic/seed{seed}.log",
    benchmark:
        "results/benchmarks/fiber/monotonic/seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-monotonic --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule fiber_shear:
    input:
        packing=packing_path(FIBER["packing"]),
    output:
        "results/fiber/shear/seed{seed}.nc",
    params:
        code=code_version("fiber-shear"),
        args=fiber_shear_args,
    log:
        "results/logs/fiber/shear/seed{seed}.log",
    benchmark:
        "results/benchmarks/fiber/shear/seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-shear --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule fiber_fit:
    input:
        fiber_shear_runs,
    output:
        "results/fiber/kt_fit.json",
    params:
        code=code_version("fiber-fit"),
        args=fiber_fit_args,
    log:
        "results/logs/fiber/fit.log",
    benchmark:
        "results/benchmarks/fiber/fit.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-fit {params.args} --out {output} {input} > {log} 2>&1"


rule fiber_fv0:
    input:
        packing=packing_path(FIBER["packing"]),
        fit="results/fiber/kt_fit.json",
    output:
        "results/fiber/fv0/seed{seed}.nc",
    params:
        code=code_version("fiber-fv0"),
        args=fiber_fv0_args,
    log:
        "results/logs/fiber/fv0/seed{seed}.log",
    benchmark:
        "results/benchmarks/fiber/fv0/seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-fv0 --packing {input.packing} --fit {input.fit} "
        "{params.args} --out {output} > {log} 2>&1"


rule fiber_fatigue:
    input:
        packing=packing_path(FIBER["packing"]),
        fit="results/fiber/kt_fit.json",
    output:
        "results/fiber/fatigue/{case}_seed{seed}.nc",
    params:
        code=code_version("fiber-fatigue"),
        args=fiber_fatigue_args,
    log:
        "results/logs/fiber/fatigue/{case}_seed{seed}.log",
    benchmark:
        "results/benchmarks/fiber/fatigue/{case}_seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        case=wildcard_regex(FIBER_CASES),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-fatigue --packing {input.packing} --fit {input.fit} "
        "{params.args} --out {output} > {log} 2>&1"


rule fiber_aggregate:
    input:
        monotonic=fiber_monotonic_runs,
        shear=fiber_shear_runs,
        fit="results/fiber/kt_fit.json",
        fv0=fiber_fv0_runs,
        fatigue=fiber_fatigue_runs,
    output:
        data="results/fiber/fiber.nc",
        metrics="results/fiber/metrics.json",
        fv0_table="results/fiber/fv0_sweep.md",
    params:
        code=code_version("fiber-aggregate"),
        reading=FIBER["eq520_reading"],
    log:
        "results/logs/fiber/aggregate.log",
    benchmark:
        "results/benchmarks/fiber/aggregate.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-aggregate --monotonic {input.monotonic} "
        "--shear {input.shear} --fit {input.fit} --fv0 {input.fv0} --fatigue {input.fatigue} "
        "--eq520-reading {params.reading} --out {output.data} --metrics {output.metrics} "
        "--fv0-table {output.fv0_table} > {log} 2>&1"


rule fiber_figures:
    input:
        data="results/fiber/fiber.nc",
    output:
        report(directory("results/figures/fiber"), patterns=["{name}.png"],
               caption="../report/fiber.rst", category="Chapter 5 - fiber-glass grid", labels={"figure": "{name}"}),
    params:
        code=code_version("fiber-figures"),
    log:
        "results/logs/fiber/figures.log",
    benchmark:
        "results/benchmarks/fiber/figures.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-figures --data {input.data} --outdir {output} "
        "> {log} 2>&1"


register_campaign(
    "fiber",
    targets=["results/fiber/fiber.nc", "results/fiber/fv0_sweep.md", "results/figures/fiber"],
    metrics="results/fiber/metrics.json",
)
