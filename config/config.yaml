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
  beta_visc: 0.003         # damping ratio of the contact dashpots, every explicit rupture run (eq 3.1-3.2); 0: none
  alpha: 0.7               # local damping of the same runs (thesis Appendix A.2); 0: none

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
  fatigue4pb:              # Section 5.5: 630 x 100 mm; R_mean 1.45 mm gives the thesis's ~8,300 particles (docs/fatigue.md)
    width: 0.63
    height: 0.1
    rmean: 0.00145
    ratio: 1.6
    target_overlap: 1.0e-9
  fatigue4pb_r2.9:        # the same beam at the printed R_mean = 2.9 mm (about 2,000 particles)
    width: 0.63
    height: 0.1
    rmean: 0.0029
    ratio: 1.6
    target_overlap: 1.0e-9
  fatigue_tc:             # Section 5.4: 320 mm long bar (0.048 mm = 150 um/m), width 80 mm (our choice)
    width: 0.32
    height: 0.08
    rmean: 0.002
    ratio: 1.6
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
  wst_interface:           # Section 4.4.4: W 200 mm, H 220 mm (also the DTT); R_mean 2 mm (the thesis's 1 mm: 8 x the cost)
    width: 0.2
    height: 0.22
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
  solver: explicit         # explicit | quasi_static (sequentially linear, no rate; docs/rupture.md)
  velocity: 0.01           # m/s, explicit runs: relative velocity of the clamped bands (rate_check: half)
  start_fraction: 0.8      # explicit runs: 0 from rest, f from the static state at f x the first break (docs/rupture.md)
  ends: clamped            # clamped | free: x and rotation of the loaded bands held or free (docs/rupture.md)
  stop_fraction: 0.5       # a run ends when Sigma < stop_fraction x Sigma_max after the peak
  rate_check:              # these plates by the explicit engine at half the velocity: Sigma_max within 2 % (worst)
    seeds: [1]
    half_crack: [0.0, 0.007, 0.0385]   # m: the strength's a = 0, a near a_t and a long crack K_IC is fitted on

wst_brittle:              # Section 3.6: a/b from 0.3 to 0.8, 5 seeds; geometry in docs/rupture.md
  seeds: [1, 2, 3, 4, 5]
  a_over_b: [0.3, 0.4, 0.5, 0.6, 0.7, 0.8]
  e_cmod: 2.0e+10
  k_ratio: 3.5
  fn_max: 6.0e+3
  fs_max: 6.0e+3
  solver: explicit         # explicit | quasi_static (sequentially linear, no rate; docs/rupture.md)
  v_h: 2.0e-3              # m/s explicit opening rate (the thesis: 1e-4 m/s; ours is checked by rate_check)
  start_fraction: 0.8      # explicit runs: 0 from rest, f from the static state at f x the first break (docs/rupture.md)
  groove_width: 0.03       # m
  groove_depth: 0.04       # m
  support_width: 0.008     # m
  loading: load_line       # load_line | groove_face (docs/rupture.md)
  load_line_depth: 0.02    # m below the top face: the middle of the groove faces
  plate_height: 0.009      # m, each loading group: about 3 particle diameters of the groove face
  stop_fraction: 0.35       # ends a run after the unstable drop (a residual ~0.27 F_max follows: docs/rupture.md)
  rate_check:              # these specimens by the explicit engine at half v_h: F_h,max within 2 % (the worst)
    seed: 1
    a_over_b: [0.3, 0.7]

fatigue:                  # Sections 5.4-5.7: L2R contact damage (docs/fatigue.md); one run = one netCDF file
  e_cmod: 2.0e+10          # Pa (the thesis's E_cmod for E = 11 GPa, nu = 0.34)
  k_ratio: 4.5
  young: 11.0e+9           # Pa, E of the beam-theory force that F_v0 is compared with
  c: 1.0e+9                # L2R defaults (Section 5.6)
  alpha: -2.0
  beta: 3.0
  eps_max: 1.5e-4          # 150 um/m -> delta_v = 100 um (eq 5.15)
  integrator: adaptive     # adaptive (exact step) | forward (eq 5.11, fixed dn_cycles)
  tol: 0.02                # adaptive: largest damage increment per step
  dn_cycles: 100.0         # forward: cycle jump Delta_N_C
  forward_start: jump      # forward: jump (D(dN_C) of eq 5.7; the thesis's stable lives) | cycle1 (eq 5.9 at N = 1)
  stop_ratio: 0.4          # runs end at F/F0 = 0.4 (the fatigue life of Section 5.7)
  residual_stiffness: 1.0e-6   # stiffness scale of D = 1 contacts (0: refuse singular systems)
  beam:                    # Section 5.5.1 (lengths in m)
    span: 0.2              # A
    overhang: 0.015        # supports at 15, 215, 415, 615 mm
    support_length: 0.01   # support group along the beam
    support_band: 0.006    # support group across the neutral axis (our choice: several particles each)
    zone_length: 0.01      # damage-free zone around each support, along x
    zone_height: 0.015     # ... and across y
  seed: 1                  # packing seed of every sweep run
  ensemble_seeds: [1, 2, 3, 4, 5]   # the default beam (150, 115 um/m) and the coarse beam: the rows' seed mean, std
  symmetry: true           # also run -delta_v (Section 5.5.2)
  coarse_packing: fatigue4pb_r2.9   # the default run again on this packing (R_mean 2.9 mm); null: none
  sweeps:                  # Section 5.6; each value replaces the default, the others stay
    dn_cycles: [100.0, 500.0, 1000.0, 2000.0, 4000.0]   # forward integrator (Figure 5.13a)
    dn_cycles_cycle1: [100.0, 500.0, 1000.0, 2000.0, 4000.0]   # the same, forward_start: cycle1 (docs/fatigue.md)
    c: [1.0e+9, 1.0e+10, 2.0e+10, 4.0e+10]              # Figures 5.13b, 5.14
    c_forward: [1.0e+10, 4.0e+10]                        # the C sweep with the forward integrator too
    alpha: [-1.0, -1.5, -2.0, -2.5]                      # Figure 5.16
    beta: [2.8, 3.0, 3.2, 3.4]                           # Figure 5.18
    eps_max: [1.15e-4, 1.35e-4, 1.5e-4]                  # Figures 5.20, 5.21
  calibration:             # Section 5.7: three beams per strain, fatigue life averaged at equal F/F0
    c: 8.7e+8
    seeds: [1, 2, 3]
    eps_max: [1.15e-4, 1.35e-4, 1.5e-4]
  tc:                      # Section 5.4: three samples
    seeds: [1, 2, 3]
cohesive_law:             # Section 4.3.1, used by wst_cohesive, wst_interface and the DTT
  energy_width: diameter   # section of eq 4.13: diameter (2 t min R, eq 4.11's; Tables 4.1-4.4) | radius (as printed)
  mu: 0.5                  # friction of ruptured and of new contacts (the thesis is silent; docs/cohesive.md)
  plate_mu: 0.0            # friction of the WSTs' loading plates on the specimen: 0, PFC's walls (docs/cohesive.md)
wst_cohesive:              # Section 4.3.2: homogeneous cohesive WST checks and the AC calibration (docs/cohesive.md)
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
    plate_contact: frictional # frictional (law (a) contacts, as PFC walls: the halves rotate) | bonded (clamps them)
  servo:
    eta: 0.5
    servo_every: 1
    servo_k: active        # k_n of eq 4.15: active (the plates' current contact stiffness) | contact | sum
  stop_fraction: 0.02
  delta_max: 2.0e-4        # m: the checks end at 17 x the contact rupture opening 2 G_c/sigma (12 um)
  record_every: 200
  rate_check:             # Figure 4.6: one specimen at every rate (the thesis: R_mean = 1 mm; ours 2 mm, 8 x cheaper)
    packing: wst_coh_r2
    seed: 1
    v_h: [0.01, 0.005, 0.001, 0.0005]
  size_check:             # Figure 4.7: G_IC against R_mean, 3 specimens each, at one rate
    packings: [wst_coh_r1, wst_coh_r2, wst_coh_r3, wst_coh_r4]
    seeds: [1, 2, 3]
    v_h: 0.001             # m/s: the rate check's converged rate (10 mm/s would measure the rate, not the size)
    solver: explicit       # explicit | quasi_static (no rate; docs/quasi_static.md)
  ac_calibration:          # Sigma^t / sigma_n (DTT of a block) and G_IC / G_c (WST) of the AC law, by a calibration run
    reference_sigma: 4.0e+6 # Pa, the contact values the ratios are read at (thesis 4.4.2.1)
    reference_g_c: 100.0
    Sigma_t: 2.0e+6          # Pa, AC target tensile strength (thesis 4.4.4)
    G_IC: 120.0              # N/m, AC target energy release rate
    dtt_packing: wst_coh_block
    wst_packing: wst_coh_r1  # the thesis's R_mean = 1 mm (4.4.2.1)
    seeds: [1]
    v_h: 0.001               # m/s, the thesis's rate (4.4.2.2)
    delta_max: 8.0e-4        # m, WST end: 4 x the checks' window, as the contact G_c/sigma
    dtt_solver: quasi_static # explicit | quasi_static (validated against 1 mm/s: docs/quasi_static.md)
    wst_solver: quasi_static # quasi_static (validated at R_mean 2 mm: docs/quasi_static.md) | explicit
    solver_check:          # the AC WST by wst_solver and by the explicit engine at v_h (wst_coh_ac_GIC.rate_change)
      packing: wst_coh_r2  # R_mean 2 mm: the explicit run at 1 mm/s costs an eighth of R_mean 1 mm's
      seeds: [1]
      v_h: 0.001           # m/s, a converged rate of the cohesive WST (rate_check)

wst_interface:            # Sections 4.4.4 (Tables 4.1-4.4) and 4.5 (DTT); campaign design and costs in docs/cohesive.md
  packing: wst_interface
  seeds: [1, 2, 3]         # sweep points: 3 specimens each, as the thesis (4.4.4)
  default_seeds: [1, 2, 3]  # the default point (Figures 4.12-4.14): 3 specimens
  solver: quasi_static     # quasi_static | explicit: the sweep points (docs/quasi_static.md); servo, band checks explicit
  v_h: 0.01                # m/s, explicit sweeps and the DTTs, for cost: not a converged rate with held plates
  ramp_opening: 4.0e-5     # m: the opening rate ramps up until delta_h = 40 um (no inertial spike)
  geometry:
    crack_length: 0.056
    groove_width: 0.03
    groove_depth: 0.028
    support_width: 0.008
    interface_rule: both
    plate_contact: frictional  # as wst_cohesive.geometry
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
  stop_opening_factor: 2.0  # a run also ends at 2 x the opening at F_h,max, after a rupture (the IM's window)
  window_force_fraction: 0.4 # ... and once F_h <= 0.4 F_h,max (a higher end leaves the IM's G_i open); null: off
  record_every: 200
  im_fit: true             # IM fits of the mean curves, Tables 4.1-4.4 and dtt.best_a; false: the DEM runs only
  plate_rotation: held     # held (rigid translating plates, the thesis's walls) | free (hinged plates: a diagnostic)
  im_load_point: measured  # y_f of the IM fits: measured (where the plates' F_h acts) | top (eq 4.20) | pivot
  servo_check:             # the default point at the thesis's 1 mm/s: rows wst_int.Fv_over_Fh_band, wst_int.rate_change
    v_h: 0.001             # m/s
    seeds: [1]
    profile_bins: 16       # the forces across the crack plane per 10.25 mm of ligament at every record (F_plane)
  band_check:              # a face-grip DTT (a = 0) of the servo check's specimens, read by python -m dem im-band
    seeds: [1]             # a subset of servo_check.seeds
    v_h: 0.002             # m/s
    delta_max: 0.0015      # m, past complete separation (G_int/sigma_int = 0.39 mm)
    profile_bins: 22       # 10 mm bins over H = 220 mm
  dtt:                     # Section 4.5: a = 0, a -> 0 (one diameter: one row of bonds) and 14 mm
    crack_length: [0.0, 0.002, 0.014]
    E: 1.0e+6
    sigma: 1.4e+4
    g_c: 5.0
    w_i: 0.002
    grip: mid
    pin_height: 0.004
    seeds: [1, 2, 3]       # 3 specimens per crack length (the thesis's 4.4.4 specimens; mean curves)
    solver: quasi_static   # quasi_static (no rate; validated: docs/quasi_static.md) | explicit (at wst_interface.v_h)
    rate_check:            # the a = 14 mm DTT of seed 1 again, explicit at a converged rate: row flags (dtt.rate_change)
      crack_length: 0.014
      seeds: [1]
      v_h: 0.00125         # m/s: halving it from 2.5 mm/s moves the explicit peak by 1.0 % (docs/quasi_static.md)

calibration:              # asphalt concrete of Chapters 4 and 5 -> (E_cmod, k_ratio) for later campaigns
  E: 11.0e+9               # Pa
  nu: 0.34
  source: fit             # fit: invert this repository's fit; thesis: invert eq 3.11, 3.12

fiber:                    # Section 5.8: fiber glass grids in 4PB (docs/fiber.md); results/fiber/
  packing: fatigue4pb     # the beams of the fatigue campaign (a key of packings)
  seeds: [1, 2, 3]        # the thesis's three beams
  e_cmod: 2.0e+10          # Pa, asphalt concrete bonds (E = 11 GPa, nu = 0.34; Section 5.7)
  k_ratio: 4.5
  e_f: 7.3e+10             # Pa, fiber Young's modulus: NOT given in the thesis; E-glass handbook value
  a_f: 1.2e-4              # m^2 per metre of width per layer: 30 x 4e-6 (Section 5.8.1.1), times t
  coupled_bar_offset: 0.0029  # m, bars of 5.8.3/5.8.4 this far inside the middle layer (not in the thesis)
  k_ratio_int: 4.5         # kn/ks of the interface contacts (Section 5.8.2)
  eq520_reading: consistent   # eq 5.20: consistent (L = 3A, total force) | literal (L = beam length)
  layout:                 # 4PB geometry (dem.specimens.beam), m
    length: 0.63
    height: 0.1
    span: 0.2
    overhang: 0.015
    support_length: 0.01
    support_band: 0.006
    zone_length: 0.01
    zone_height: 0.015
  monotonic:              # Section 5.8.1.1
    delta_v: [7.67e-5, 9.0e-5, 1.0e-4]   # m
  shear_test:             # Section 5.8.2, Figure 5.29b, eq 5.21
    setup: double_lap     # fitted and used (docs/fiber.md): double_lap | rigid_layers | layer_ends
    setups: [rigid_layers, double_lap, layer_ends]   # all drawn in Figure 5.30's equivalent
    delta_s: 4.0e-4        # m
    kn_int: [2.0e+6, 6.3e+6, 2.0e+7, 6.3e+7, 2.0e+8, 6.3e+8, 2.0e+9]   # N/m
    degree: 3             # log10 K_t as a polynomial of log10 kn_int
  fv0_sweep:              # F_v0(kn_int) / F_v0(bonded) of the interface and coupled beams, every seed
    kn_int: [2.0e+6, 2.0e+7, 2.0e+8, 2.0e+9]   # N/m, the decades of the thesis's sweep (Figure 5.30)
    eps_max: 1.500e-4
  fatigue:                # L2R parameters of Section 5.7 and the integrator (dem.solver.fatigue_cycles)
    c: 8.7e+8
    alpha: -2.0
    beta: 3.0
    integrator: adaptive
    tol: 0.05
    stop_ratio: 0.4
    max_cycles: 1.0e+9
  cases:                   # name -> bars (none | grid | coupled), kt (K_t [Pa/m] at h/4, 3h/4; null: none), eps_max
    NR_150:         {bars: none, kt: null, eps_max: 1.500e-4}
    NR_135:         {bars: none, kt: null, eps_max: 1.350e-4}
    grid_150:       {bars: grid, kt: null, eps_max: 1.500e-4}
    kt0.47_150:     {bars: none, kt: 0.47e+9, eps_max: 1.500e-4}
    kt0.80_150:     {bars: none, kt: 0.80e+9, eps_max: 1.500e-4}
    kt1.14_150:     {bars: none, kt: 1.14e+9, eps_max: 1.500e-4}
    kt1.38_150:     {bars: none, kt: 1.38e+9, eps_max: 1.500e-4}
    kt1.48_150:     {bars: none, kt: 1.48e+9, eps_max: 1.500e-4}
    kt1.63_150:     {bars: none, kt: 1.63e+9, eps_max: 1.500e-4}
    kt0.47_R_150:   {bars: coupled, kt: 0.47e+9, eps_max: 1.500e-4}
    kt1.63_R_150:   {bars: coupled, kt: 1.63e+9, eps_max: 1.500e-4}
    kt1.48_R_150:   {bars: coupled, kt: 1.48e+9, eps_max: 1.500e-4}
    kt1.38_R_150:   {bars: coupled, kt: 1.38e+9, eps_max: 1.500e-4}
    kt1.48_R_135:   {bars: coupled, kt: 1.48e+9, eps_max: 1.350e-4}
    kt1.38_R_135:   {bars: coupled, kt: 1.38e+9, eps_max: 1.350e-4}
  fatigue_runs:           # which cases run in fatigue, on which seeds (F_v0 of every case runs on every seed)
    - {case: NR_150, seeds: [1, 2, 3]}
    - {case: grid_150, seeds: [1, 2, 3]}
    - {case: kt0.47_150, seeds: [1, 2, 3]}
    - {case: kt0.47_R_150, seeds: [1, 2, 3]}
    - {case: kt1.63_150, seeds: [1, 2, 3]}
    - {case: kt1.63_R_150, seeds: [1, 2, 3]}
    - {case: kt0.80_150, seeds: [1]}
    - {case: kt1.14_150, seeds: [1]}
    - {case: kt1.38_150, seeds: [1]}
    - {case: kt1.48_150, seeds: [1]}
    - {case: NR_135, seeds: [1]}
    - {case: kt1.48_R_150, seeds: [1]}
    - {case: kt1.38_R_150, seeds: [1]}
    - {case: kt1.48_R_135, seeds: [1]}
    - {case: kt1.38_R_135, seeds: [1]}

scorecard:
  reference: config/reference.yaml

interface_model:          # Section 4.4.3 interface model (IM), 4.2 LEFM limits, 4.5 DTT, 4.6 and App. D (no DEM)
  n_springs: 72           # IM resolution n of Sections 4.4.4 and 4.6
  vertical_force: wedge   # F_v = F_h tan(wedge/2) (wedge) | F_h tan(theta) (opening_angle, the literal 4.4.3.3) | none
  wedge_angle_deg: 14.0   # deg, full wedge angle (4.4.1, 4.4.2.2): the IM's and every DEM WST servo's (eq 4.15)
  x_f: 0.028              # m, horizontal lever of F_v: half the 56 mm groove (not stated in the thesis)
  compression_factor: 1.0 # compressive / tensile spring stiffness (compression never damages a spring)
  n_steps: 2000           # imposed openings of each forward curve (uniform to 3 delta_max, then geometric)
  convergence:            # Figure 4.18: H = 200 mm, 2 w_i = 4 mm, a = 56 mm, E_i = 2e6 Pa, 1.4e4 Pa, 15 N/m
    H: 0.2
    a: 0.056
    t: 1.0
    w_i: 0.002
    E_i: 2.0e+6
    Sigma_i: 1.4e+4
    G_i: 15.0
    n_values: [2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27,
               28, 29, 30, 40, 50, 72, 100, 200]
    n_ref: 1000           # the reference resolution
    n_points: 400         # openings from 0 to 6 delta_max
    tolerance: 0.01       # converged: relative L2 and peak differences to n_ref both <= 1 % (row im.converged_n)
  kim:                    # Appendix D
    H: 0.11
    a: 0.0275
    t: 0.05
    w_i: 0.004
    E_i_over_w_i: 3.4e+11
    Sigma_i: 2.48e+6
    G_i: 238.0
  gharbi:                 # Tables 4.5 (geometry) and 4.6 (IM parameters)
    P6: {H: 0.242, a: 0.0546, W: 0.198, t: 0.151, E_i_over_w_i: 0.75e+9, Sigma_i: 0.85e+5, G_i: 155.0}
    P7: {H: 0.233, a: 0.0546, W: 0.186, t: 0.151, E_i_over_w_i: 1.5e+9, Sigma_i: 0.70e+5, G_i: 105.0}
    P8: {H: 0.232, a: 0.0546, W: 0.186, t: 0.125, E_i_over_w_i: 0.75e+9, Sigma_i: 1.20e+5, G_i: 220.0}
  lefm:                   # Section 4.2: eq 4.1 and G = Gamma K^2 / E (eq 4.2)
    F_max: 2800.0         # N, peak of Kim's test
    b: 0.11               # m
    a: 0.0275             # m (a/b = 0.25, the IM's a of App. D)
    t: 0.05               # m
    E: 11.0e+9            # Pa, not stated for Kim's mixture: the asphalt concrete of Chapter 4 (a choice)
    gammas: [1.0, 6.0]
    a_max_over_b: 0.9     # crack growth of the LEFM curve from a/b = 0.25 to 0.9
  dtt:                    # Section 4.5 homogeneous IM: H = 220 mm, E_int = 1e6 Pa, 1.4e4 Pa, 5 N/m
    H: 0.22
    t: 1.0
    w_i: 0.002
    E_i: 1.0e+6
    Sigma_i: 1.4e+4
    G_i: 5.0
