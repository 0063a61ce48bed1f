# Thesis-scale reproduction. SI units (m, Pa, kg/m^3). Validated against workflow/schemas/config.schema.yaml
# before any job runs. PyYAML reads 1e9 and 1.0e9 as text: write 1.0e+9 (a dot and a signed exponent).
#
#   snakemake -j2                                  # everything, thesis scale
#   snakemake -j2 --configfile config/ci.yaml      # reduced (config/ci.yaml is merged over this file)

engine:                   # shared by every engine command
  thickness: 1.0          # m, disk thickness t (thesis: unit thickness)
  density: 2400.0         # kg/m^3, not stated in the thesis; used by explicit dynamic runs only
  solver: implicit        # quasi-static tests (CTT): implicit | explicit
  threads: 1              # threads per job = NUMBA_NUM_THREADS (kernels are single-threaded by default)

packings:                 # results/packings/{name}/seed{seed}.h5 (thesis Section 3.3)
  elastic:                # Section 3.4.2: L = 320 mm, phi = L/(2 R_mean) = 80, about 6,964 particles
    width: 0.32
    height: 0.32
    rmean: 0.002          # R_min 1.54 mm, R_max 2.46 mm
    ratio: 1.6
    target_overlap: 1.0e-9
  cracked_plate:          # Section 3.5.3.1: 2b = 96 mm, 3 x 2b = 288 mm, R_mean 0.6 mm, about 20,800 particles
    width: 0.096
    height: 0.288
    rmean: 0.0006
    ratio: 1.6
    target_overlap: 1.0e-9
  wst_brittle:            # Section 3.6: R_mean 1.5 mm (1.15-1.85 mm), about 6,600 particles after the groove
    width: 0.24
    height: 0.24
    rmean: 0.0015
    ratio: 1.6            # the thesis's 1.85/1.15 = 1.61
    target_overlap: 1.0e-9
  wst_coh_r1:             # Section 4.3.2: 200 mm x 200 mm cohesive WST, R_mean 1, 2, 3, 4 mm
    width: 0.2
    height: 0.2
    rmean: 0.001
    ratio: 1.6
    target_overlap: 1.0e-9
  wst_coh_r2:
    width: 0.2
    height: 0.2
    rmean: 0.002
    ratio: 1.6
    target_overlap: 1.0e-9
  wst_coh_r3:
    width: 0.2
    height: 0.2
    rmean: 0.003
    ratio: 1.6
    target_overlap: 1.0e-9
  wst_coh_r4:
    width: 0.2
    height: 0.2
    rmean: 0.004
    ratio: 1.6
    target_overlap: 1.0e-9
  wst_coh_block:          # AC strength calibration: direct tension of an uncracked 100 mm square block
    width: 0.1
    height: 0.1
    rmean: 0.001
    ratio: 1.6
    target_overlap: 1.0e-9
  wst_interface:          # Section 4.4.4: W = 200 mm, H = 220 mm, R_max/R_min 1.6 (also the DTT). The thesis's
    width: 0.2            # R_mean = 1 mm costs 8 x (4 x the particles, half the time step): about 2.5 h per
    height: 0.22          # run at 1 mm/s; we run R_mean = 2 mm (docs/cohesive.md)
    rmean: 0.002
    ratio: 1.6
    target_overlap: 1.0e-9

elastic:                  # Section 3.4: constrained tensile tests (CTT), 5 seeds per point
  seeds: [1, 2, 3, 4, 5]
  sigma_yy: 1.0e+5         # Pa imposed vertical stress (linear elastic: E and nu do not depend on it)
  e_cmod_sweep:           # Figure 3.5
    k_ratio: 1.0
    e_cmod: [1.0e+9, 5.0e+9, 1.0e+10, 2.0e+10, 5.0e+10]
  k_ratio_sweep:          # Figures 3.6, 3.7; eq 3.11, 3.12
    e_cmod: 1.0e+10
    k_ratio: [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5]

cracked_plate:            # Section 3.5.3.1: 12 crack lengths 0 <= 2a <= 77 mm, 5 seeds (60 runs)
  seeds: [1, 2, 3, 4, 5]
  half_crack: [0.0, 0.0035, 0.007, 0.0105, 0.014, 0.0175, 0.021, 0.0245, 0.028, 0.0315, 0.035, 0.0385]  # m
  e_cmod: 2.0e+10          # Pa
  k_ratio: 3.5
  fn_max: 7.2e+3           # N
  fs_max: 7.2e+3           # N
  velocity: 0.01           # m/s, relative velocity of the clamped bands (quasi-static: see rate_check)
  stop_fraction: 0.5       # a run ends when Sigma < stop_fraction x Sigma_max after the peak
  rate_check:              # the same plate at half the velocity: Sigma_max must change by < 2 %
    seed: 1
    half_crack: 0.0

wst_brittle:              # Section 3.6: a/b from 0.3 to 0.8, 5 seeds; geometry in docs/rupture.md
  seeds: [1, 2, 3, 4, 5]
  a_over_b: [0.3, 0.4, 0.5, 0.6, 0.7, 0.8]
  e_cmod: 2.0e+10
  k_ratio: 3.5
  fn_max: 6.0e+3
  fs_max: 6.0e+3
  v_h: 2.0e-3              # m/s opening rate (the thesis: 1e-4 m/s; ours is checked by rate_check)
  groove_width: 0.03       # m
  groove_depth: 0.04       # m
  support_width: 0.008     # m
  stop_fraction: 0.2
  rate_check:
    seed: 1
    a_over_b: 0.5

wst_cohesive:             # Section 4.3.2: preliminary checks of the cohesive law on a homogeneous WST; geometry and
                          # boundary conditions in docs/cohesive.md (a from the top face; servo of eq 4.15)
  material:               # contact values of 4.3.2 (E = 5.4 GPa, nu = 0.34 in the thesis)
    e_cmod: 1.0e+10
    k_ratio: 4.5
    sigma: 5.0e+4          # Pa, sigma_n = sigma_s
    g_c: 0.3               # N/m
  geometry:
    crack_length: 0.056    # m from the top face (the 4.4.4 value; Figure 4.5 gives none)
    groove_width: 0.03
    groove_depth: 0.028
    support_width: 0.008
  servo:
    eta: 0.5
    servo_every: 1
    servo_k: sum
  stop_fraction: 0.02
  delta_max: 1.0e-4        # m: the checks end at delta_h = 100 um: measured (R 2 mm, 10 mm/s) F_h falls to 7 % of
                          # its peak by then, then stays at about 8 % (the halves pivot on the support and press
                          # at the bottom: friction, not fracture), so G_IC integrated further grows without end
  record_every: 200
  rate_check:             # Figure 4.6: one specimen at every rate (the thesis: R_mean = 1 mm; ours 2 mm, 8 x cheaper)
    packing: wst_coh_r2
    seed: 1
    v_h: [0.01, 0.005, 0.001, 0.0005]
  size_check:             # Figure 4.7: G_IC against R_mean, 3 specimens each, at one rate
    packings: [wst_coh_r1, wst_coh_r2, wst_coh_r3, wst_coh_r4]
    seeds: [1, 2, 3]      # (R = 1 mm: about 135 s of CPU per run at 10 mm/s to delta_max, 3 runs)
    v_h: 0.01              # m/s: the campaign budget (docs/cohesive.md); the rate check tells its error
  ac_calibration:         # measured Sigma^t / sigma_n (DTT of a block) and G_IC / G_c (WST) of the AC law
    reference_sigma: 4.0e+6  # Pa, the contact values the ratios are measured at (thesis 4.4.2.1)
    reference_g_c: 100.0
    Sigma_t: 2.0e+6          # Pa, AC target tensile strength (thesis 4.4.4)
    G_IC: 120.0              # N/m, AC target energy release rate
    dtt_packing: wst_coh_block
    wst_packing: wst_coh_r2
    seeds: [1]
    v_h: 0.005
    delta_max: 4.0e-4      # m, WST end (the contact G_c/sigma is 4 x that of the checks; see delta_max above)

wst_interface:            # Sections 4.4.4 (Tables 4.1-4.4) and 4.5 (DTT); campaign design and costs in docs/cohesive.md
  packing: wst_interface
  seeds: [1]               # sweep points: 1 specimen (the thesis: 3; 3 x the cost, docs/cohesive.md)
  default_seeds: [1, 2, 3]  # the default point (Figures 4.12-4.14): 3 specimens
  v_h: 0.01                # m/s: measured 20 vs 10 mm/s on this specimen (docs/cohesive.md)
  ramp_opening: 4.0e-5     # m: the opening rate ramps up until delta_h = 40 um (inertia M v^2/(2 d), docs)
  geometry:
    crack_length: 0.056
    groove_width: 0.03
    groove_depth: 0.028
    support_width: 0.008
    interface_rule: both
  default:                 # the interface of 4.4.4 (E_int material modulus; sigma, G_c contact values)
    E: 8.0e+5
    k_ratio: 1.0
    sigma: 1.4e+4
    g_c: 5.5
    w_i: 0.002
  sweeps:                  # each sweep changes one key of the default (w: also E, Table 4.4)
    E: {key: E, values: [8.0e+5, 8.0e+6, 8.0e+7]}
    Sigma: {key: sigma, values: [6.0e+3, 1.0e+4, 1.4e+4, 1.8e+4, 2.2e+4]}
    G: {key: g_c, values: [1.0, 5.0, 10.0, 15.0, 20.0]}
    w: {key: w_i, values: [0.002, 0.004, 0.006, 0.008], E: 1.0e+6}
  stop_fraction: 0.02
  record_every: 200
  im_fit: false            # true once dem/analysis/interface_model.py is merged: adds the IM fits and the
                           # tables/slopes of Tables 4.1-4.4 to the default target
  dtt:                     # Section 4.5: a = 0, a -> 0 (one diameter: one row of bonds) and 14 mm
    crack_length: [0.0, 0.002, 0.014]
    E: 1.0e+6
    sigma: 1.4e+4
    g_c: 5.0
    w_i: 0.002
    grip: mid
    pin_height: 0.004
    seeds: [1]

calibration:              # asphalt concrete of Chapters 4 and 5 -> (E_cmod, k_ratio) for later campaigns
  E: 11.0e+9               # Pa
  nu: 0.34
  source: fit             # fit: invert this repository's fit; thesis: invert eq 3.11, 3.12

scorecard:
  reference: config/reference.yaml
