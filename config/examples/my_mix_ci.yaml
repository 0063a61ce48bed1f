# The reduced form of my_mix.yaml (one 0.4-scale beam, the CI shear sweep and fatigue steps), merged over
# config/config.yaml and config/ci.yaml:
#
#   snakemake -j2 own_material --configfile config/ci.yaml config/examples/my_mix_ci.yaml
own_material:
  name: my_mix_ci
  E: 11.0e+9
  nu: 0.34
  tensile_strength: 2.0e+6
  G_IC: 120.0
  grid:
    e_f: 7.3e+10
    a_f: 1.2e-4
  interface_kt: 1.0e+9
  eps_max: 1.5e-4
  seeds: [1]
  elastic_fit: thesis          # no campaign needed before it
  ac_fit: null                 # Sigma^t, G_IC not mapped (the L2R runs use E_cmod, k_ratio only)
