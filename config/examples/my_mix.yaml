# Your own asphalt (README "Your own asphalt"): its 4PB fatigue life without grid, with a bonded fiber glass
# grid and with the grid on an interface of K_t. Merged over config/config.yaml, whose fiber section gives the
# beam, the L2R law and the shear test:
#
#   snakemake -j2 own_material --configfile config/examples/my_mix.yaml
#
# Writes results/my_mix/summary.md, summary.png (F/F_0 against N) and summary.json.
own_material:
  name: my_mix                 # results/my_mix/
  E: 11.0e+9                   # Pa, Young's modulus
  nu: 0.34
  tensile_strength: 2.0e+6     # Pa, Sigma^t
  G_IC: 120.0                  # N/m
  grid:
    e_f: 7.3e+10               # Pa, fiber Young's modulus (E-glass)
    a_f: 1.2e-4                # m^2 per metre of beam width, per layer
  interface_kt: 1.0e+9         # Pa/m, K_t of the grid's interface (eq 5.21)
  eps_max: 1.5e-4              # strain amplitude of the 4PB (eq 5.15)
  seeds: [1, 2, 3]             # one beam per seed
  elastic_fit: results/elastic/fit.json          # our elastic campaign's fit; thesis: eq 3.11, 3.12
  ac_fit: results/wst_cohesive/ac_contact.json   # the AC calibration's ratios; null: Sigma^t, G_IC not mapped
