"""The interface-model rules resolve: their chain and the metrics registered."""
from test_workflow import copy_workflow, job_counts, snakemake


def test_interface_model_chain(tmp_path):
    copy_workflow(tmp_path)
    p = snakemake(tmp_path, "-n", "-j1", "results/interface_model/metrics.json", "results/figures/interface_model",
                  "--configfile", "config/ci.yaml")
    assert p.returncode == 0, p.output[-3000:]
    assert job_counts(p.output) == {"im_convergence": 1, "im_experiments": 1, "im_figures": 1}
