# Seeded packings (thesis Section 3.3), shared by every campaign: results/packings/{campaign}/seed{seed}.h5
# where {campaign} names an entry of config["packings"] (geometry, R_mean, R_max/R_min, target overlap).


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
        campaign=wildcard_regex(config["packings"]),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem pack {params.args} --out {output} > {log} 2>&1"
