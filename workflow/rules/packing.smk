# Seeded packings (thesis Section 3.3), shared by every campaign: results/packings/{campaign}/seed{seed}.h5
# where {campaign} names an entry of config["packings"] (geometry, R_mean, R_max/R_min, target overlap).


GATE_PACKINGS = {"elastic", config["wst_cohesive"]["ac_calibration"]["dtt_packing"],
                 config["wst_cohesive"]["ac_calibration"]["wst_packing"],
                 config["wst_interface"]["packing"]} & set(config["packings"])


rule packing:
    output:
        "results/packings/{campaign}/seed{seed}.h5",
    params:
        code=code_version("pack"),
        args=packing_args,
    log:
        "results/logs/packings/{campaign}/seed{seed}.log",
    benchmark:
        "results/benchmarks/packings/{campaign}/seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        campaign=wildcard_regex(set(config["packings"]) - GATE_PACKINGS),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem pack {params.args} --out {output} > {log} 2>&1"


# The same rule for the packings of the calibration chains that gate the interface campaign (the elastic
# CTTs, the AC calibration's DTT and WST, the interface specimens): a rule's priority does not reach the
# jobs it depends on, so without this their packings start in any order among the 38 (at -j2 the last
# elastic packing can start after 1 h).
use rule packing as packing_calibration with:
    priority: PRIORITY_CALIBRATION
    wildcard_constraints:
        campaign=wildcard_regex(GATE_PACKINGS),
        seed=r"\d+",
