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
  cracked_plate:          # 24 mm x 72 mm at R_mean 1.2 mm: about 320 particles
    width: 0.024
    height: 0.072
    rmean: 0.0012
  wst_brittle:            # 60 mm square at R_mean 1.5 mm: about 500 particles
    width: 0.06
    height: 0.06
    rmean: 0.0015
  fatigue4pb:             # a 0.4-scale beam (252 mm x 40 mm) at R_mean 2 mm: about 680 particles
    width: 0.252
    height: 0.04
    rmean: 0.002
  fatigue_tc:             # 128 mm x 32 mm at R_mean 2 mm: about 300 particles
    width: 0.128
    height: 0.032
  wst_coh_r1:             # cohesive WST checks: 60 mm squares at R_mean 2 and 3 mm (only r1, r2 used)
    width: 0.06
    height: 0.06
    rmean: 0.002
  wst_coh_r2:
    width: 0.06
    height: 0.06
    rmean: 0.003
  wst_coh_block:
    width: 0.03
    height: 0.03
    rmean: 0.002
  wst_interface:          # 60 mm x 66 mm at R_mean 2 mm: about 250 particles
    width: 0.06
    height: 0.066
    rmean: 0.002

elastic:
  seeds: [1, 2]
  e_cmod_sweep:
    e_cmod: [1.0e+9, 1.0e+10, 5.0e+10]
  k_ratio_sweep:
    k_ratio: [1.0, 2.5, 4.5]

cracked_plate:
  seeds: [1, 2]
  half_crack: [0.0, 0.003, 0.006, 0.0075]   # at 8.5 mm the crack cuts seed 1's 24 mm plate in two
  solver: quasi_static     # seconds per plate; the rate check below runs the explicit engine
  rate_check:              # two crack lengths at half the velocity
    seeds: [1]
    half_crack: [0.0, 0.003]

wst_brittle:
  seeds: [1]
  a_over_b: [0.4, 0.6]
  solver: quasi_static     # the rate check below runs the explicit engine
  v_h: 0.02
  groove_width: 0.009
  groove_depth: 0.012
  load_line_depth: 0.006
  plate_height: 0.006
  rate_check:
    a_over_b: [0.4]

interface_model:          # seconds: a coarse convergence study and shorter forward curves
  n_steps: 600
  convergence:
    n_values: [2, 5, 10, 20, 40]
    n_ref: 100
    n_points: 200
fatigue:                  # the coarse beam, 10 times faster damage (C), coarse steps; a chain check only
  c: 1.0e+10
  tol: 0.1
  beam:
    span: 0.08
    overhang: 0.006
    support_length: 0.004
    support_band: 0.004
    zone_length: 0.004
    zone_height: 0.006
  coarse_packing: null
  ensemble_seeds: [1]      # the coarse beam of seed 2 leaves a 4 mm support group empty
  forward_start: jump
  sweeps:
    dn_cycles: [1000.0, 2000.0]
    dn_cycles_cycle1: []
    c: [1.0e+10, 4.0e+10]
    c_forward: []
    alpha: [-2.0]
    beta: [3.0]
    eps_max: [1.15e-4, 1.5e-4]
  calibration:
    c: 8.7e+9
    seeds: [1]
    eps_max: [1.5e-4]
  tc:
    seeds: [1]

wst_cohesive:
  geometry:
    crack_length: 0.02
    groove_width: 0.012
    groove_depth: 0.012
  servo:
    servo_every: 5
  record_every: 50
  delta_max: 1.0e-4        # m, half the thesis-scale window (cost)
  rate_check:
    v_h: [0.1, 0.05]
  size_check:
    packings: [wst_coh_r1, wst_coh_r2]
    seeds: [1]
    v_h: 0.1
    solver: quasi_static   # the reduced size check without a rate (both solvers run in the reduced workflow)
  ac_calibration:
    wst_packing: wst_coh_r1
    v_h: 0.1
    delta_max: 4.0e-4      # m, half the thesis-scale window (cost)
    solver_check:
      packing: wst_coh_r2
      seeds: [1]
      v_h: 0.1

wst_interface:
  seeds: [1]
  default_seeds: [1]
  v_h: 0.05
  servo_check:
    v_h: 0.05              # m/s: the reduced run's explicit reference of the quasi-static sweeps
    seeds: [1]
    profile_bins: 8
  band_check:
    seeds: [1]
    v_h: 0.01              # at 0.05 m/s the grips' start (a stress wave in the stiff AC) sets the peak
    delta_max: 0.0008      # m, twice the band's complete separation (G_int/sigma_int = 0.39 mm)
    profile_bins: 8
  ramp_opening: 1.0e-5
  geometry:
    crack_length: 0.02
    groove_width: 0.012
    groove_depth: 0.012
  default:
    w_i: 0.003
  sweeps:
    E: {key: E, values: [8.0e+5, 8.0e+6]}
    Sigma: {key: sigma, values: [1.4e+4]}
    G: {key: g_c, values: [5.0]}
    w: {key: w_i, values: [0.003], E: 1.0e+6}
  record_every: 50
  dtt:
    crack_length: [0.0, 0.008]
    w_i: 0.003
    pin_height: 0.008
    seeds: [1]
    rate_check:
      crack_length: 0.008
      v_h: 0.05            # m/s, the reduced campaign's rate (cost): exercises the check, not its convergence

fiber:                    # one 0.4-scale beam, a coarse shear sweep, five coarse fatigue runs
  seeds: [1]
  layout:
    length: 0.252
    height: 0.04
    span: 0.08
    overhang: 0.006
    support_length: 0.004
    support_band: 0.004
    zone_length: 0.004
    zone_height: 0.006
  coupled_bar_offset: 0.004
  shear_test:
    setups: [double_lap]
    kn_int: [2.0e+6, 2.0e+7, 2.0e+8, 2.0e+9]
  fatigue:
    tol: 0.2
  fatigue_runs:
    - {case: NR_150, seeds: [1]}
    - {case: kt0.47_150, seeds: [1]}
    - {case: kt0.47_R_150, seeds: [1]}
    - {case: kt1.63_150, seeds: [1]}
    - {case: kt1.63_R_150, seeds: [1]}
