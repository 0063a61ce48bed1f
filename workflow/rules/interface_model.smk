# Interface model IM (thesis Section 4.4.3): n springs between two rigid halves. Its convergence in n
# (Figure 4.18), the experiments it re-reads (Kim's WST, App. D; Gharbi's P6-P8, Section 4.6), the limits of
# LEFM (Section 4.2, eq 4.1, 4.2) and the homogeneous IM of the direct tension test (Section 4.5). The IM's
# fits of the interface WST's mean curves: rule wst_int_im_fit (wst_interface.smk).
# No DEM here. Helpers (IM_CFG, IM_DIR, im_*): the interface-model section of common.smk.


rule im_convergence:
    output:
        data=f"{IM_DIR}/convergence.nc",
        summary=f"{IM_DIR}/convergence.json",
    params:
        code=code_version("im-convergence"),
        args=im_spec_args,
    log:
        "results/logs/interface_model/convergence.log",
    benchmark:
        "results/benchmarks/interface_model/convergence.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem im-convergence {params.args} --out-nc {output.data} "
        "--out-json {output.summary} > {log} 2>&1"


rule im_experiments:
    input:
        convergence=f"{IM_DIR}/convergence.json",
    output:
        data=f"{IM_DIR}/experiments.nc",
        summary=f"{IM_DIR}/experiments.json",
        metrics=f"{IM_DIR}/metrics.json",
    params:
        code=code_version("im-experiments"),
        args=im_spec_args,
    log:
        "results/logs/interface_model/experiments.log",
    benchmark:
        "results/benchmarks/interface_model/experiments.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem im-experiments {params.args} --convergence {input.convergence} "
        "--out-nc {output.data} --out-json {output.summary} --metrics {output.metrics} > {log} 2>&1"


rule im_figures:
    input:
        convergence=f"{IM_DIR}/convergence.nc",
        experiments=f"{IM_DIR}/experiments.nc",
    output:
        report(directory("results/figures/interface_model"), patterns=["{name}.png"],
               caption="../report/interface_model.rst", category="Chapter 4 - interface model", labels={"figure": "{name}"}),
    params:
        code=code_version("im-figures"),
        args=im_spec_args,
    log:
        "results/logs/interface_model/figures.log",
    benchmark:
        "results/benchmarks/interface_model/figures.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem im-figures {params.args} --convergence {input.convergence} "
        "--experiments {input.experiments} --outdir {output} > {log} 2>&1"


register_campaign(
    "interface_model",
    targets=[f"{IM_DIR}/experiments.nc", f"{IM_DIR}/experiments.json", "results/figures/interface_model"],
    metrics=f"{IM_DIR}/metrics.json",
)
