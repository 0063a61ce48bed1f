"""The interface-model rules resolve: their chain, the fit rule of the DEM campaigns, the metrics registered."""
from test_workflow import copy_workflow, job_counts, snakemake


def test_interface_model_chain_and_fit_rule(tmp_path):
    copy_workflow(tmp_path)
    p = snakemake(tmp_path, "-n", "-j1", "results/interface_model/metrics.json", "results/figures/interface_model",
                  "--configfile", "config/ci.yaml")
    assert p.returncode == 0, p.output[-3000:]
    assert job_counts(p.output) == {"im_convergence": 1, "im_experiments": 1, "im_figures": 1}
    # a DEM campaign's mean curve -> its IM fit (the curve itself would come from the DEM rules)
    curve = tmp_path / "results" / "wst_interface" / "curves" / "E8e+05.nc"
    curve.parent.mkdir(parents=True)
    curve.write_bytes(b"")
    p = snakemake(tmp_path, "-n", "-j1", "-p", "results/wst_interface/im_fit/E8e+05.json")
    assert p.returncode == 0, p.output[-3000:]
    assert job_counts(p.output) == {"im_fit": 1}
    assert "python -m dem im-fit --curve results/wst_interface/curves/E8e+05.nc --n-springs 72" in p.output
