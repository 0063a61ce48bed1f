# Your own asphalt (README "Your own asphalt"; thesis 5.8): the 4PB fatigue life of the material of the config's
# own_material section without grid, with a bonded grid and with the grid on an interface of K_t, on the fiber
# campaign's beams, L2R law and shear test. Included by the Snakefile only when the config has own_material:
#
#   snakemake -j2 own_material --configfile config/examples/my_mix.yaml
#
# The run matrix and every argument string: dem.campaigns.own_material. The contact modulus and k_ratio are
# read from the calibration at run time (python -m dem own-material-args), so they are inputs, not params.

import json as _json

from dem.campaigns import own_material as _own

OWN = config["own_material"]
OWN_PATHS = _own.paths(OWN)
OWN_DIR = _own.out_dir(OWN)
OWN_NAME = OWN["name"]
OWN_RUNS = _own.runs(OWN)


def own_fit_inputs(wildcards):
    return _own.fit_inputs(OWN)


def own_calibrate_args(wildcards):
    return _own.calibrate_args(OWN)


def own_shear_args(wildcards):
    return _own.shear_args(OWN, FIBER)


def own_fit_args(wildcards):
    return _own.fit_args(FIBER)


def own_fatigue_args(wildcards):
    return _own.fatigue_args(OWN, FIBER, OWN_RUNS[wildcards.run]["case"])


def own_packing(wildcards):
    return packing_path(FIBER["packing"], OWN_RUNS[wildcards.run]["seed"])


localrules:
    own_material,


rule own_material:
    input:
        OWN_PATHS["summary"],


rule own_calibrate:
    input:
        unpack(own_fit_inputs),
    output:
        OWN_PATHS["calibration"],
    params:
        code=code_version("calibrate"),
        args=own_calibrate_args,
    log:
        f"results/logs/{OWN_NAME}/calibrate.log",
    benchmark:
        f"results/benchmarks/{OWN_NAME}/calibrate.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem calibrate {params.args} --out {output} > {log} 2>&1"


rule own_shear:
    input:
        packing=packing_path(FIBER["packing"]),
        calibration=OWN_PATHS["calibration"],
    output:
        f"{OWN_DIR}/shear/seed{{seed}}.nc",
    params:
        code=code_version("fiber-shear"),
        args=own_shear_args,
    log:
        f"results/logs/{OWN_NAME}/shear/seed{{seed}}.log",
    benchmark:
        f"results/benchmarks/{OWN_NAME}/shear/seed{{seed}}.tsv",
    threads: THREADS
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "CONTACT=$(python -m dem own-material-args --calibration {input.calibration} 2> {log}) && "
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-shear --packing {input.packing} $CONTACT {params.args} "
        "--out {output} >> {log} 2>&1"


rule own_kt_fit:
    input:
        OWN_PATHS["shear"],
    output:
        OWN_PATHS["kt_fit"],
    params:
        code=code_version("fiber-fit"),
        args=own_fit_args,
    log:
        f"results/logs/{OWN_NAME}/kt_fit.log",
    benchmark:
        f"results/benchmarks/{OWN_NAME}/kt_fit.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-fit {params.args} --out {output} {input} > {log} 2>&1"


rule own_fatigue:
    input:
        packing=own_packing,
        calibration=OWN_PATHS["calibration"],
        fit=OWN_PATHS["kt_fit"],
    output:
        f"{OWN_DIR}/fatigue/{{run}}.nc",
    params:
        code=code_version("fiber-fatigue"),
        args=own_fatigue_args,
    log:
        f"results/logs/{OWN_NAME}/fatigue/{{run}}.log",
    benchmark:
        f"results/benchmarks/{OWN_NAME}/fatigue/{{run}}.tsv",
    threads: THREADS
    wildcard_constraints:
        run=wildcard_regex(OWN_RUNS),
    shell:
        "CONTACT=$(python -m dem own-material-args --calibration {input.calibration} 2> {log}) && "
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-fatigue --packing {input.packing} --fit {input.fit} "
        "$CONTACT {params.args} --out {output} >> {log} 2>&1"


rule own_summary:
    input:
        calibration=OWN_PATHS["calibration"],
        runs=OWN_PATHS["runs"],
    output:
        md=OWN_PATHS["summary"],
        fig=OWN_PATHS["figure"],
        data=OWN_PATHS["data"],
    params:
        code=code_version("own-material-summary"),
        material=cli_args({"material": _json.dumps(OWN, sort_keys=True)}),
    log:
        f"results/logs/{OWN_NAME}/summary.log",
    benchmark:
        f"results/benchmarks/{OWN_NAME}/summary.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem own-material-summary --calibration {input.calibration} "
        "{params.material} --runs {input.runs} --out-md {output.md} --out-fig {output.fig} "
        "--out-json {output.data} > {log} 2>&1"
