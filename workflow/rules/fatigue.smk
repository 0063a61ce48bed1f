# Fatigue with the L2R contact damage law (thesis Sections 5.4-5.7; docs/fatigue.md). One netCDF file per
# run under results/fatigue/runs/ (4PB beams) and results/fatigue/tc/ (tension-compression bars), named by
# a tag that spells every parameter, so that the sweeps share their common points (the default run is the
# C = 1e9 point of the C sweep, the alpha = -2 point of the alpha sweep, ...). The aggregate collects every
# run into results/fatigue/fatigue.nc and writes the scorecard metrics; the figures follow thesis 5.8-5.24.
# Helpers live here (this campaign's section): FAT, fatigue_*.

import json

FAT = config["fatigue"]
_FAT_LAW = ("c", "alpha", "beta", "eps_max", "integrator", "tol", "dn_cycles", "forward_start")


def _fat_tag(kind, packing, seed, p):
    if p["integrator"] == "adaptive":
        step = f"tol{number_tag(p['tol'])}"
    else:
        step = f"fw{number_tag(p['dn_cycles'])}" + ("" if p["forward_start"] == "cycle1" else "j")
    tag = (f"{packing}_s{seed}_{step}_c{number_tag(p['c'])}_a{number_tag(p['alpha'])}_b{number_tag(p['beta'])}"
           f"_e{number_tag(p['eps_max'] * 1e6)}")
    return tag + ("_minus" if p["direction"] < 0 else "")


FATIGUE_RUNS = {}   # tag -> (kind, packing, seed, parameters)


def _fat_run(kind="4pb", packing="fatigue4pb", seed=None, **over):
    p = {k: FAT[k] for k in _FAT_LAW}
    p["direction"] = 1.0
    p.update(over)
    seed = FAT["seed"] if seed is None else seed
    tag = _fat_tag(kind, packing, seed, p)
    FATIGUE_RUNS.setdefault(tag, (kind, packing, seed, p))
    return tag


def _fatigue_spec():
    """Roles of the runs for fatigue-aggregate / fatigue-figures (and, as a side effect, the run list)."""
    sw = FAT["sweeps"]
    spec = {"default": _fat_run()}
    if FAT["symmetry"]:
        spec["minus"] = _fat_run(direction=-1.0)
    if FAT["coarse_packing"]:
        spec["r29"] = _fat_run(packing=FAT["coarse_packing"])
    spec["dnc"] = {repr(float(d)): _fat_run(integrator="forward", dn_cycles=float(d)) for d in sw["dn_cycles"]}
    spec["dnc_cycle1"] = {repr(float(d)): _fat_run(integrator="forward", forward_start="cycle1", dn_cycles=float(d))
                          for d in sw["dn_cycles_cycle1"]}
    spec["c"] = {repr(float(c)): _fat_run(c=float(c)) for c in sw["c"]}
    spec["c_forward"] = {repr(float(c)): _fat_run(c=float(c), integrator="forward") for c in sw["c_forward"]}
    spec["alpha"] = {repr(float(a)): _fat_run(alpha=float(a)) for a in sw["alpha"]}
    spec["beta"] = {repr(float(b)): _fat_run(beta=float(b)) for b in sw["beta"]}
    spec["eps"] = {repr(float(e)): _fat_run(eps_max=float(e)) for e in sw["eps_max"]}
    e115 = [(float(e), t) for e, t in spec["eps"].items() if abs(float(e) - 115e-6) < 1e-12]
    if e115:
        spec["eps115"] = e115[0][1]
    # the scorecard's ensembles: the same beams on every packing of ensemble_seeds
    ens = FAT["ensemble_seeds"]
    spec["default_seeds"] = [_fat_run(seed=s) for s in ens]
    if e115:
        spec["eps115_seeds"] = [_fat_run(eps_max=e115[0][0], seed=s) for s in ens]
    if FAT["coarse_packing"]:
        spec["r29_seeds"] = [_fat_run(packing=FAT["coarse_packing"], seed=s) for s in ens]
    cal = FAT["calibration"]
    spec["calibration"] = {repr(float(e)): [_fat_run(c=float(cal["c"]), eps_max=float(e), seed=s)
                                            for s in cal["seeds"]] for e in cal["eps_max"]}
    spec["tc"] = [_fat_run(kind="tc", packing="fatigue_tc", seed=s) for s in FAT["tc"]["seeds"]]
    return spec


FATIGUE_SPEC = _fatigue_spec()
FATIGUE_SPEC_JSON = json.dumps(FATIGUE_SPEC, sort_keys=True)
_FAT_4PB = {t for t, v in FATIGUE_RUNS.items() if v[0] == "4pb"}
_FAT_TC = {t for t, v in FATIGUE_RUNS.items() if v[0] == "tc"}


def fatigue_run_files(wildcards=None):
    return ([f"results/fatigue/runs/{t}.nc" for t in sorted(_FAT_4PB)]
            + [f"results/fatigue/tc/{t}.nc" for t in sorted(_FAT_TC)])


def fatigue_packing(wildcards):
    _, packing, seed, _ = FATIGUE_RUNS[wildcards.tag]
    return packing_path(packing, seed)


def _fatigue_law_args(p):
    return cli_args({"e_cmod": FAT["e_cmod"], "k_ratio": FAT["k_ratio"], "eps_max": p["eps_max"],
                     "direction": p["direction"], "c": p["c"], "alpha": p["alpha"], "beta": p["beta"],
                     "integrator": p["integrator"], "dn_cycles": p["dn_cycles"], "tol": p["tol"],
                     "forward_start": p["forward_start"], "stop_ratio": FAT["stop_ratio"],
                     "residual_stiffness": FAT["residual_stiffness"], "thickness": config["engine"]["thickness"]})


def fatigue_4pb_args(wildcards):
    p = FATIGUE_RUNS[wildcards.tag][3]
    return " ".join([_fatigue_law_args(p), cli_args(dict(FAT["beam"])), cli_args({"young": FAT["young"]})])


def fatigue_tc_args(wildcards):
    return _fatigue_law_args(FATIGUE_RUNS[wildcards.tag][3])


rule fatigue_4pb_run:
    input:
        packing=fatigue_packing,
    output:
        "results/fatigue/runs/{tag}.nc",
    params:
        code=code_version("fatigue-4pb"),
        args=fatigue_4pb_args,
    log:
        "results/logs/fatigue/runs/{tag}.log",
    benchmark:
        "results/benchmarks/fatigue/runs/{tag}.tsv",
    threads: THREADS
    wildcard_constraints:
        tag=wildcard_regex(_FAT_4PB),
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fatigue-4pb --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule fatigue_tc_run:
    input:
        packing=fatigue_packing,
    output:
        "results/fatigue/tc/{tag}.nc",
    params:
        code=code_version("fatigue-tc"),
        args=fatigue_tc_args,
    log:
        "results/logs/fatigue/tc/{tag}.log",
    benchmark:
        "results/benchmarks/fatigue/tc/{tag}.tsv",
    threads: THREADS
    wildcard_constraints:
        tag=wildcard_regex(_FAT_TC),
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fatigue-tc --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule fatigue_aggregate:
    input:
        runs=fatigue_run_files,
    output:
        data="results/fatigue/fatigue.nc",
        metrics="results/fatigue/metrics.json",
    params:
        code=code_version("fatigue-aggregate"),
        spec=shlex.quote(FATIGUE_SPEC_JSON),
        young=FAT["young"],
    log:
        "results/logs/fatigue/aggregate.log",
    benchmark:
        "results/benchmarks/fatigue/aggregate.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fatigue-aggregate --spec {params.spec} --young {params.young} "
        "--out {output.data} --metrics {output.metrics} {input.runs} > {log} 2>&1"


rule fatigue_figures:
    input:
        runs=fatigue_run_files,
        data="results/fatigue/fatigue.nc",
    output:
        report(directory("results/figures/fatigue"), patterns=["{name}.png"],
               caption="../report/fatigue.rst", category="Chapter 5 - fatigue", labels={"figure": "{name}"}),
    params:
        code=code_version("fatigue-figures"),
        spec=shlex.quote(FATIGUE_SPEC_JSON),
    log:
        "results/logs/fatigue/figures.log",
    benchmark:
        "results/benchmarks/fatigue/figures.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fatigue-figures --spec {params.spec} --outdir {output} "
        "{input.runs} > {log} 2>&1"


register_campaign(
    "fatigue",
    targets=["results/fatigue/fatigue.nc", "results/figures/fatigue"],
    metrics="results/fatigue/metrics.json",
)
