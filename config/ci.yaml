# Reduced configuration for CI and quick checks, MERGED OVER config/config.yaml by Snakemake
# (mappings merge key by key, lists are replaced):
#
#   snakemake -j2 --configfile config/ci.yaml
#
# Every campaign must shrink its sizes, seeds and sweeps here: the whole reduced DAG, every campaign
# included, must finish in under 10 minutes with -j2 on a 2-core machine (tests/test_workflow.py runs it).
# The scorecard of a reduced run is not a reproduction: small samples have boundary effects (phi < 80).

packings:
  elastic:                # 48 mm square at R_mean = 2 mm: phi = 12, about 160 particles
    width: 0.048
    height: 0.048
    rmean: 0.002

elastic:
  seeds: [1, 2]
  e_cmod_sweep:
    e_cmod: [1.0e+9, 1.0e+10, 5.0e+10]
  k_ratio_sweep:
    k_ratio: [1.0, 2.5, 4.5]
