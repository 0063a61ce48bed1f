# JSON schema (draft 2020-12, written in YAML) of the workflow configuration.
#
# Checked twice before any job runs: by dem.config.check_config (messages that name the key, the value and
# what is allowed) and by snakemake.utils.validate. Every object is closed (additionalProperties: false),
# so a misspelt key is an error, not a silently ignored setting. SI units everywhere; "unit" is an
# annotation used in error messages.
#
# A later campaign adds: its section under "properties" (and "required"), and its packings under
# $defs/packings. Keep the ranges physical, wide enough for any study, narrow enough to catch unit slips
# (GPa typed as Pa, mm typed as m). PyYAML reads 1e9 and 1.0e9 as text: write 1.0e+9.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: dem workflow configuration
type: object
additionalProperties: false
required: [engine, packings, elastic, cracked_plate, wst_brittle, calibration, scorecard, fatigue, fiber,
           interface_model, cohesive_law, wst_cohesive, wst_interface]
properties:
  engine:
    description: settings shared by every engine command
    type: object
    additionalProperties: false
    required: [thickness, density, solver, threads, beta_visc, alpha]
    properties:
      thickness:
        description: disk thickness t (thesis unit thickness, 1 m)
        unit: m
        type: number
        exclusiveMinimum: 0
        maximum: 10
      density:
        description: particle density rho, used by explicit dynamic runs (not stated in the thesis)
        unit: kg/m^3
        type: number
        minimum: 1
        maximum: 1.0e+5
      solver:
        description: solver of quasi-static tests (constrained tensile test)
        enum: [implicit, explicit]
      threads:
        description: threads per job (the rule's threads, exported as NUMBA_NUM_THREADS)
        type: integer
        minimum: 1
        maximum: 256
      beta_visc:
        description: critical damping ratio of the contact dashpots in explicit rupture runs (thesis eq 3.1-3.2,
          0.3 %; 0 = none)
        unit: "1"
        type: number
        minimum: 0
        maximum: 1
      alpha:
        description: local damping of the explicit rupture runs (thesis Appendix A.2, 0.7; 0 = none)
        unit: "1"
        type: number
        minimum: 0
        exclusiveMaximum: 1

  packings:
    $ref: "#/$defs/packings"

  fiber:
    description: fiber glass grids in 4PB, bars, interfaces and fatigue (thesis Section 5.8, docs/fiber.md)
    type: object
    additionalProperties: false
    required: [packing, seeds, e_cmod, k_ratio, e_f, a_f, coupled_bar_offset, k_ratio_int, eq520_reading, layout,
               monotonic, shear_test, fv0_sweep, fatigue, cases, fatigue_runs]
    properties:
      packing:
        description: the packings entry of the beams (results/packings/{packing}/seed{seed}.h5)
        type: string
      seeds:
        $ref: "#/$defs/seeds"
      e_cmod:
        $ref: "#/$defs/e_cmod"
      k_ratio:
        description: kn/ks of the asphalt bonds
        type: number
        minimum: 0.1
        maximum: 100
      e_f:
        description: Young's modulus of the fiber glass (not given in the thesis; E-glass about 73 GPa)
        unit: Pa
        type: number
        minimum: 1.0e+8
        maximum: 1.0e+12
      a_f:
        description: fiber cross-section of one grid layer per metre of beam width (thesis 30 x 4e-6)
        unit: m^2/m
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
      coupled_bar_offset:
        description: distance of the bars of Sections 5.8.3-5.8.4 from the interface lines into the middle layer
        unit: m
        type: number
        minimum: 0
        maximum: 1
      k_ratio_int:
        description: kn/ks of the interface contacts (thesis 5.8.2)
        type: number
        minimum: 0.1
        maximum: 100
      eq520_reading:
        description: reading of eq 5.20 (dem.analysis.composite)
        enum: [consistent, literal]
      layout:
        description: 4PB geometry (dem.specimens.beam.four_point_bending_layout)
        type: object
        additionalProperties: false
        required: [length, height, span, overhang, support_length, support_band, zone_length, zone_height]
        properties:
          length: {type: number, exclusiveMinimum: 0, maximum: 10, unit: m}
          height: {type: number, exclusiveMinimum: 0, maximum: 10, unit: m}
          span: {type: number, exclusiveMinimum: 0, maximum: 10, unit: m}
          overhang: {type: number, minimum: 0, maximum: 10, unit: m}
          support_length: {type: number, exclusiveMinimum: 0, maximum: 1, unit: m}
          support_band: {type: number, exclusiveMinimum: 0, maximum: 1, unit: m}
          zone_length: {type: number, exclusiveMinimum: 0, maximum: 1, unit: m}
          zone_height: {type: number, exclusiveMinimum: 0, maximum: 1, unit: m}
      monotonic:
        type: object
        additionalProperties: false
        required: [delta_v]
        properties:
          delta_v:
            description: load-point displacements of the monotonic check
            unit: m
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 0.01}
      shear_test:
        type: object
        additionalProperties: false
        required: [setup, setups, delta_s, kn_int, degree]
        properties:
          setup:
            enum: [rigid_layers, double_lap, layer_ends]
          setups:
            type: array
            minItems: 1
            uniqueItems: true
            items: {enum: [rigid_layers, double_lap, layer_ends]}
          delta_s:
            description: imposed relative tangential displacement of the layers
            unit: m
            type: number
            exclusiveMinimum: 0
            maximum: 0.01
          kn_int:
            description: interface normal contact stiffnesses of the sweep
            unit: N/m
            type: array
            minItems: 2
            uniqueItems: true
            items: {type: number, minimum: 1.0, maximum: 1.0e+13}
          degree:
            type: integer
            minimum: 1
            maximum: 5
      fv0_sweep:
        description: F_v0 of the interface and coupled beams for each kn_int, over F_v0 of the bonded beam
        type: object
        additionalProperties: false
        required: [kn_int, eps_max]
        properties:
          kn_int:
            description: interface normal contact stiffnesses (empty - no sweep)
            unit: N/m
            type: array
            uniqueItems: true
            items: {type: number, minimum: 1.0, maximum: 1.0e+13}
          eps_max:
            description: strain amplitude of eq 5.15 that sets delta_v
            type: number
            exclusiveMinimum: 0
            maximum: 0.01
      fatigue:
        type: object
        additionalProperties: false
        required: [c, alpha, beta, integrator, tol, stop_ratio, max_cycles]
        properties:
          c: {type: number, exclusiveMinimum: 0, description: L2R C}
          alpha: {type: number, exclusiveMaximum: 1, description: L2R alpha}
          beta: {type: number, exclusiveMinimum: -1, description: L2R beta}
          integrator: {enum: [adaptive, forward]}
          tol: {type: number, exclusiveMinimum: 0, maximum: 1}
          stop_ratio: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          max_cycles: {type: number, exclusiveMinimum: 0, unit: cycles}
      cases:
        description: name -> beam with grids (dem.experiments.fiber.check_case)
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [bars, kt, eps_max]
          properties:
            bars: {enum: [none, grid, coupled]}
            kt:
              description: interface shear stiffness K_t (null - no interface)
              unit: Pa/m
              type: [number, "null"]
              exclusiveMinimum: 1.0e+6
              maximum: 1.0e+13
            eps_max: {type: number, exclusiveMinimum: 0, maximum: 0.01}
      fatigue_runs:
        type: array
        items:
          type: object
          additionalProperties: false
          required: [case, seeds]
          properties:
            case: {type: string}
            seeds:
              $ref: "#/$defs/seeds"

  elastic:
    description: elastic calibration campaign (thesis Section 3.4)
    type: object
    additionalProperties: false
    required: [seeds, sigma_yy, e_cmod_sweep, k_ratio_sweep]
    properties:
      seeds:
        $ref: "#/$defs/seeds"
      sigma_yy:
        description: vertical stress imposed in the constrained tensile test
        unit: Pa
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+9
      e_cmod_sweep:
        description: E versus E_cmod at fixed k_ratio (Figure 3.5)
        type: object
        additionalProperties: false
        required: [k_ratio, e_cmod]
        properties:
          k_ratio:
            $ref: "#/$defs/k_ratio"
          e_cmod:
            type: array
            minItems: 2
            uniqueItems: true
            items:
              $ref: "#/$defs/e_cmod"
      k_ratio_sweep:
        description: E and nu versus k_ratio at fixed E_cmod (Figures 3.6, 3.7)
        type: object
        additionalProperties: false
        required: [e_cmod, k_ratio]
        properties:
          e_cmod:
            $ref: "#/$defs/e_cmod"
          k_ratio:
            type: array
            minItems: 2
            uniqueItems: true
            items:
              $ref: "#/$defs/k_ratio"

  cracked_plate:
    description: cracked plates in tension (thesis Section 3.5.3.1)
    type: object
    additionalProperties: false
    required: [seeds, half_crack, e_cmod, k_ratio, fn_max, fs_max, solver, velocity, start_fraction, ends,
               stop_fraction, rate_check]
    properties:
      seeds:
        $ref: "#/$defs/seeds"
      half_crack:
        description: half crack lengths a (each must stay below half the plate width)
        unit: m
        type: array
        minItems: 3
        uniqueItems: true
        items:
          type: number
          minimum: 0
          maximum: 1
      e_cmod:
        $ref: "#/$defs/e_cmod"
      k_ratio:
        $ref: "#/$defs/k_ratio"
      fn_max:
        $ref: "#/$defs/strength_force"
      fs_max:
        $ref: "#/$defs/strength_force"
      ends:
        description: >-
          the loaded end bands: clamped (x and rotation held, grips) or free (only the axial velocity
          prescribed, closer to the remote uniform stress of Tada's F(a/b)); see docs/rupture.md
        enum: [clamped, free]
      solver:
        $ref: "#/$defs/rupture_solver"
      velocity:
        description: relative velocity of the clamped bands (explicit runs and the rate check, at half of it)
        unit: m/s
        type: number
        exclusiveMinimum: 0
        maximum: 10
      start_fraction:
        $ref: "#/$defs/start_fraction"
      stop_fraction:
        $ref: "#/$defs/stop_fraction"
      rate_check:
        description: >-
          plates run by the explicit engine at half the velocity (row crack.rate_change, the worst change):
          the rate halved (solver explicit) or the quasi-static solver against it (solver quasi_static)
        type: object
        additionalProperties: false
        required: [seeds, half_crack]
        properties:
          seeds:
            $ref: "#/$defs/seeds"
          half_crack:
            description: half crack lengths of the check, each one of cracked_plate.half_crack
            unit: m
            type: array
            minItems: 1
            uniqueItems: true
            items:
              type: number
              minimum: 0
              maximum: 1

  wst_brittle:
    description: brittle wedge-splitting tests against LEFM (thesis Section 3.6)
    type: object
    additionalProperties: false
    required: [seeds, a_over_b, e_cmod, k_ratio, fn_max, fs_max, solver, v_h, start_fraction, groove_width,
               groove_depth, support_width, loading, load_line_depth, plate_height, stop_fraction, rate_check]
    properties:
      seeds:
        $ref: "#/$defs/seeds"
      a_over_b:
        description: initial crack ratios a/b (a and b measured from the load line)
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: number
          exclusiveMinimum: 0
          exclusiveMaximum: 1
      e_cmod:
        $ref: "#/$defs/e_cmod"
      k_ratio:
        $ref: "#/$defs/k_ratio"
      fn_max:
        $ref: "#/$defs/strength_force"
      fs_max:
        $ref: "#/$defs/strength_force"
      solver:
        $ref: "#/$defs/rupture_solver"
      v_h:
        description: opening rate of the loading groups (explicit runs and the rate check, at half of it)
        unit: m/s
        type: number
        exclusiveMinimum: 0
        maximum: 10
      start_fraction:
        $ref: "#/$defs/start_fraction"
      groove_width:
        $ref: "#/$defs/length"
      groove_depth:
        $ref: "#/$defs/length"
      support_width:
        $ref: "#/$defs/length"
      loading:
        description: >-
          loading groups: load_line (short groups on the groove faces at the load line, only their horizontal
          velocity prescribed, the arms free to rotate) or groove_face (the whole groove faces rigid; our first
          realisation, kept for comparison: it clamps the arms, see docs/rupture.md)
        enum: [load_line, groove_face]
      load_line_depth:
        description: depth of the load line below the top face (load_line loading; must be < groove_depth)
        $ref: "#/$defs/length"
      plate_height:
        description: height of each load-line loading group (load_line loading)
        $ref: "#/$defs/length"
      stop_fraction:
        $ref: "#/$defs/stop_fraction"
      rate_check:
        type: object
        additionalProperties: false
        required: [seed, a_over_b]
        properties:
          seed:
            type: integer
            minimum: 0
          a_over_b:
            description: a/b of the check, each one of wst_brittle.a_over_b
            type: array
            minItems: 1
            uniqueItems: true
            items:
              type: number
              exclusiveMinimum: 0
              exclusiveMaximum: 1

  fatigue:
    description: L2R fatigue campaigns, tension-compression and 4-point bending (thesis Sections 5.4-5.7)
    type: object
    additionalProperties: false
    required: [e_cmod, k_ratio, young, c, alpha, beta, eps_max, integrator, tol, dn_cycles, forward_start,
               stop_ratio, residual_stiffness, beam, seed, ensemble_seeds, symmetry, coarse_packing, sweeps,
               calibration, tc]
    properties:
      e_cmod:
        $ref: "#/$defs/e_cmod"
      k_ratio:
        $ref: "#/$defs/k_ratio"
      young:
        description: E of the beam-theory force F = 2 E I eps_max / (A h) compared with F_v0
        unit: Pa
        type: number
        minimum: 1.0e+6
        maximum: 1.0e+12
      c:
        $ref: "#/$defs/l2r_c"
      alpha:
        $ref: "#/$defs/l2r_alpha"
      beta:
        $ref: "#/$defs/l2r_beta"
      eps_max:
        $ref: "#/$defs/fatigue_strain"
      integrator:
        enum: [adaptive, forward]
      tol:
        description: adaptive integrator, largest damage increment per step
        type: number
        exclusiveMinimum: 0
        maximum: 1
      dn_cycles:
        $ref: "#/$defs/dn_cycles"
      forward_start:
        enum: [cycle1, jump]
      stop_ratio:
        description: runs end at F/F0 <= stop_ratio
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
      residual_stiffness:
        description: stiffness scale of fully damaged contacts (0 refuses singular systems)
        type: number
        minimum: 0
        exclusiveMaximum: 1
      beam:
        type: object
        additionalProperties: false
        required: [span, overhang, support_length, support_band, zone_length, zone_height]
        properties:
          span:
            $ref: "#/$defs/length"
          overhang:
            unit: m
            type: number
            minimum: 0
            maximum: 10
          support_length:
            $ref: "#/$defs/length"
          support_band:
            $ref: "#/$defs/length"
          zone_length:
            $ref: "#/$defs/length"
          zone_height:
            $ref: "#/$defs/length"
      seed:
        type: integer
        minimum: 0
      ensemble_seeds:
        description: packings of the default beam at 150 and 115 um/m and of the coarse beam (rows fatigue.Fv0_vs_beam, fatigue.N04_*, seed mean and std)
        $ref: "#/$defs/seeds"
      symmetry:
        type: boolean
      coarse_packing:
        description: a packings entry on which the default run is repeated (the 2.9 mm radius), or null
        type: [string, "null"]
      sweeps:
        type: object
        additionalProperties: false
        required: [dn_cycles, dn_cycles_cycle1, c, c_forward, alpha, beta, eps_max]
        properties:
          dn_cycles:
            type: array
            items:
              $ref: "#/$defs/dn_cycles"
          dn_cycles_cycle1:
            type: array
            items:
              $ref: "#/$defs/dn_cycles"
          c:
            type: array
            items:
              $ref: "#/$defs/l2r_c"
          c_forward:
            type: array
            items:
              $ref: "#/$defs/l2r_c"
          alpha:
            type: array
            items:
              $ref: "#/$defs/l2r_alpha"
          beta:
            type: array
            items:
              $ref: "#/$defs/l2r_beta"
          eps_max:
            type: array
            items:
              $ref: "#/$defs/fatigue_strain"
      calibration:
        type: object
        additionalProperties: false
        required: [c, seeds, eps_max]
        properties:
          c:
            $ref: "#/$defs/l2r_c"
          seeds:
            $ref: "#/$defs/seeds"
          eps_max:
            type: array
            minItems: 1
            items:
              $ref: "#/$defs/fatigue_strain"
      tc:
        type: object
        additionalProperties: false
        required: [seeds]
        properties:
          seeds:
            $ref: "#/$defs/seeds"
  cohesive_law:
    description: reading of the bilinear cohesive law of thesis 4.3.1 (dem/laws/cohesive.py; docs/cohesive.md)
    type: object
    additionalProperties: false
    required: [energy_width, mu, plate_mu]
    properties:
      energy_width:
        description: >-
          the section of eq 4.13: U_c = G_c 2 t min(R_i, R_j) (diameter, the section of eq 4.11 that carries
          sigma, as the thesis's Tables 4.1-4.4 read it) or G_c t min(R_i, R_j) (radius, eq 4.13 as printed)
        enum: [radius, diameter]
      mu:
        description: >-
          friction coefficient of ruptured cohesive contacts and of new contacts (law (a)); the thesis is silent
        unit: "1"
        type: number
        minimum: 0
        maximum: 10
      plate_mu:
        description: >-
          friction coefficient between the WSTs' loading plates and the specimen (0: the thesis's PFC walls)
        unit: "1"
        type: number
        minimum: 0
        maximum: 10

  wst_cohesive:
    description: cohesive WST preliminary checks and AC calibration (thesis 4.3.2; docs/cohesive.md)
    type: object
    additionalProperties: false
    required: [material, geometry, servo, stop_fraction, delta_max, record_every, rate_check, size_check,
               ac_calibration]
    properties:
      delta_max:
        $ref: "#/$defs/length"
      material:
        $ref: "#/$defs/cohesive_contact"
      geometry:
        $ref: "#/$defs/cohesive_geometry"
      servo:
        $ref: "#/$defs/cohesive_servo"
      stop_fraction:
        $ref: "#/$defs/stop_fraction"
      record_every:
        $ref: "#/$defs/record_every"
      rate_check:
        type: object
        additionalProperties: false
        required: [packing, seed, v_h]
        properties:
          packing: {type: string}
          seed: {type: integer, minimum: 0}
          v_h:
            type: array
            minItems: 2
            uniqueItems: true
            items: {$ref: "#/$defs/opening_rate"}
      size_check:
        type: object
        additionalProperties: false
        required: [packings, seeds, v_h, solver]
        properties:
          solver:
            description: solver of the size check's WSTs (v_h is the explicit engine's rate)
            $ref: "#/$defs/rupture_solver"
          packings:
            type: array
            minItems: 2
            uniqueItems: true
            items: {type: string}
          seeds:
            $ref: "#/$defs/seeds"
          v_h:
            $ref: "#/$defs/opening_rate"
      ac_calibration:
        type: object
        additionalProperties: false
        required: [reference_sigma, reference_g_c, Sigma_t, G_IC, dtt_packing, wst_packing, seeds, v_h, delta_max,
                   dtt_solver, wst_solver, solver_check]
        properties:
          delta_max: {$ref: "#/$defs/length"}
          solver_check:
            description: the AC WST on this packing and these seeds by wst_solver and by the explicit engine at v_h (wst_coh_ac.rate_change)
            type: object
            additionalProperties: false
            required: [packing, seeds, v_h]
            properties:
              packing: {type: string}
              seeds: {$ref: "#/$defs/seeds"}
              v_h: {$ref: "#/$defs/opening_rate"}
          dtt_solver:
            description: solver of the AC calibration's DTT (docs/quasi_static.md, the DTT's validation)
            $ref: "#/$defs/rupture_solver"
          wst_solver:
            description: solver of the AC calibration's WST
            $ref: "#/$defs/rupture_solver"
          reference_sigma: {$ref: "#/$defs/cohesive_strength"}
          reference_g_c: {$ref: "#/$defs/cohesive_energy"}
          Sigma_t: {$ref: "#/$defs/cohesive_strength"}
          G_IC: {$ref: "#/$defs/cohesive_energy"}
          dtt_packing: {type: string}
          wst_packing: {type: string}
          seeds: {$ref: "#/$defs/seeds"}
          v_h: {$ref: "#/$defs/opening_rate"}

  wst_interface:
    description: interface WST sweeps (thesis 4.4.4, Tables 4.1-4.4) and direct tension tests (4.5)
    type: object
    additionalProperties: false
    required: [packing, seeds, default_seeds, solver, v_h, ramp_opening, geometry, default, sweeps, stop_fraction,
               stop_opening_factor, record_every, im_fit, im_load_point,
               dtt, servo_check, band_check]
    properties:
      packing: {type: string}
      seeds: {$ref: "#/$defs/seeds"}
      default_seeds: {$ref: "#/$defs/seeds"}
      solver:
        $ref: "#/$defs/rupture_solver"
        description: >-
          solver of the sweep points' WSTs: quasi_static (no rate, to complete separation) or explicit (at
          v_h, with the IM's window); the servo and band checks run explicitly, the DTTs by dtt.solver
      ramp_opening:
        description: the opening rate ramps up from 0 until delta_h reaches this (no inertial spike)
        unit: m
        type: number
        minimum: 0
        maximum: 0.1
      v_h: {$ref: "#/$defs/opening_rate"}
      geometry:
        $ref: "#/$defs/cohesive_geometry"
      default:
        $ref: "#/$defs/interface_point"
      sweeps:
        type: object
        additionalProperties: false
        properties:
          E: {$ref: "#/$defs/interface_sweep"}
          Sigma: {$ref: "#/$defs/interface_sweep"}
          G: {$ref: "#/$defs/interface_sweep"}
          w: {$ref: "#/$defs/interface_sweep"}
      stop_fraction: {$ref: "#/$defs/stop_fraction"}
      stop_opening_factor:
        description: >-
          a run also ends when delta_h reaches this many times the opening at the peak force (after a
          rupture): with frictional plates the interface opens like a hinge and F_h decays too slowly
          for stop_fraction (docs/cohesive.md); null: off
        oneOf:
          - {type: "null"}
          - {type: number, exclusiveMinimum: 1, maximum: 100}
      window_force_fraction:
        description: >-
          the stop_opening_factor rule also waits until F_h <= this x F_h,max, so that every run's window
          holds the softening branch down to that fraction of the peak (the IM's G_i needs it:
          docs/cohesive.md); null: no force condition
        oneOf:
          - {type: "null"}
          - {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      record_every: {$ref: "#/$defs/record_every"}
      im_fit:
        description: add the IM fits (python -m dem im-fit, needs dem/analysis/interface_model.py) to the target
        type: boolean
      plate_rotation:
        description: >-
          the interface WST's loading plates: held (default; rigid columns that translate, as the thesis's
          PFC walls, and carry a couple against the rotating halves) or free (each plate turns about its
          centroid so that it passes a force and no couple: a hinge, the IM's point load; a diagnostic, not
          in the thesis). docs/cohesive.md
        enum: [held, free]
      im_load_point:
        description: >-
          y_f of the IM fits of the DEM curves: top (y_f = H, eq 4.20 as printed), measured (the height
          where the DEM plates' F_h acts at the peak, attribute y_load_at_peak of the mean curve) or pivot
          (y_f and x_f at the hinge of plates with plate_rotation free)
        enum: [top, measured, pivot]
      servo_check:
        description: the default point at another opening rate (the thesis's), for the F_v/F_h band of eq 4.15
        type: object
        additionalProperties: false
        required: [v_h, seeds, profile_bins]
        properties:
          v_h: {$ref: "#/$defs/opening_rate"}
          seeds: {$ref: "#/$defs/seeds"}
          profile_bins: {$ref: "#/$defs/profile_bins"}
      band_check:
        description: a face-grip DTT (a = 0) of the default interface on the servo check's specimens, read with
          the servo check's WST by `dem im-band` (the IM's band law, strength profile and lever against the DEM)
        type: object
        additionalProperties: false
        required: [seeds, v_h, delta_max, profile_bins]
        properties:
          seeds: {$ref: "#/$defs/seeds"}
          v_h: {$ref: "#/$defs/opening_rate"}
          delta_max:
            description: largest opening of the DTT; beyond complete separation (G_int / sigma_int per contact)
            unit: m
            type: number
            exclusiveMinimum: 0
            maximum: 0.1
          profile_bins: {$ref: "#/$defs/profile_bins"}
      dtt:
        type: object
        additionalProperties: false
        required: [crack_length, E, sigma, g_c, w_i, grip, pin_height, seeds, solver, rate_check]
        properties:
          solver:
            description: solver of the DTTs (docs/quasi_static.md)
            $ref: "#/$defs/rupture_solver"
          rate_check:
            description: the DTTs of one crack length and its seeds again, by the explicit engine at v_h (dtt.rate_change)
            type: object
            additionalProperties: false
            required: [crack_length, seeds, v_h]
            properties:
              crack_length: {type: number, minimum: 0, maximum: 10}
              seeds: {$ref: "#/$defs/seeds"}
              v_h: {$ref: "#/$defs/opening_rate"}
          crack_length:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: 0, maximum: 10}
          E: {$ref: "#/$defs/interface_modulus"}
          sigma: {$ref: "#/$defs/cohesive_strength"}
          g_c: {$ref: "#/$defs/cohesive_energy"}
          w_i: {$ref: "#/$defs/length"}
          grip: {enum: [mid, point, edges]}
          pin_height: {$ref: "#/$defs/length"}
          seeds: {$ref: "#/$defs/seeds"}

  calibration:
    description: target material of the later chapters, mapped to contact parameters by `dem calibrate`
    type: object
    additionalProperties: false
    required: [E, nu, source]
    properties:
      E:
        description: target Young's modulus (asphalt concrete, 11 GPa)
        unit: Pa
        type: number
        minimum: 1.0e+6
        maximum: 1.0e+12
      nu:
        description: target Poisson's ratio (asphalt concrete, 0.34)
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 0.5
      source:
        description: invert this repository's fit (fit) or the thesis's eq 3.11, 3.12 (thesis)
        enum: [fit, thesis]

  own_material:
    description: your own asphalt in 4PB fatigue, no grid / bonded grid / grid on K_t (dem.campaigns.own_material)
    type: object
    additionalProperties: false
    required: [name, E, nu, tensile_strength, G_IC, grid, interface_kt, eps_max, seeds, elastic_fit, ac_fit]
    properties:
      name:
        description: the folder of the outputs, results/<name>/
        type: string
        pattern: "^[A-Za-z0-9_][A-Za-z0-9_.-]*$"
      E:
        description: Young's modulus of the material
        unit: Pa
        type: number
        minimum: 1.0e+6
        maximum: 1.0e+12
      nu:
        description: Poisson's ratio of the material
        type: number
        exclusiveMinimum: -1
        exclusiveMaximum: 0.5
      tensile_strength:
        description: tensile strength Sigma^t of the material
        unit: Pa
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+9
      G_IC:
        description: energy release rate G_IC of the material
        unit: N/m
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+6
      grid:
        description: the fiber glass grid (bars of eq 5.17, one layer at h/4 and at 3h/4)
        type: object
        additionalProperties: false
        required: [e_f, a_f]
        properties:
          e_f:
            description: Young's modulus of the fibers
            unit: Pa
            type: number
            minimum: 1.0e+8
            maximum: 1.0e+12
          a_f:
            description: fiber cross-section of one layer per metre of beam width
            unit: m^2/m
            type: number
            exclusiveMinimum: 0
            maximum: 0.1
      interface_kt:
        description: shear stiffness K_t of the grid's interface (eq 5.21; mapped to k_n,int by the shear test)
        unit: Pa/m
        type: number
        exclusiveMinimum: 1.0e+6
        maximum: 1.0e+13
      eps_max:
        description: strain amplitude of the 4PB fatigue test (eq 5.15)
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
      seeds:
        $ref: "#/$defs/seeds"
      elastic_fit:
        description: fit.json of the elastic campaign (results/elastic/fit.json), or thesis for eq 3.11, 3.12
        type: string
        minLength: 1
      ac_fit:
        description: ac_contact.json of the AC calibration (results/wst_cohesive/ac_contact.json); null - not mapped
        type: [string, "null"]
        minLength: 1

  scorecard:
    type: object
    additionalProperties: false
    required: [reference]
    properties:
      reference:
        description: the list of thesis numbers we reproduce
        type: string
        pattern: "\\.ya?ml$"

  interface_model:
    description: interface model IM (thesis 4.4.3), LEFM limits (4.2), homogeneous IM (4.5), experiments (4.6, App. D)
    type: object
    additionalProperties: false
    required: [n_springs, vertical_force, wedge_angle_deg, x_f, compression_factor, n_steps,
               convergence, kim, gharbi, lefm, dtt]
    properties:
      n_springs:
        description: IM resolution n (thesis 72)
        type: integer
        minimum: 2
        maximum: 100000
      vertical_force:
        description: F_v = F_h tan(wedge/2) (wedge), F_h tan(theta) (opening_angle) or 0 (none)
        enum: [wedge, opening_angle, none]
      wedge_angle_deg:
        description: full wedge angle of the WST (thesis 14 deg), the IM's and the DEM servo's (eq 4.15)
        unit: deg
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 180
      x_f:
        description: horizontal lever of F_v from the crack plane
        unit: m
        type: number
        minimum: 0
        maximum: 10
      compression_factor:
        description: compressive / tensile stiffness of a spring
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+6
      n_steps:
        description: imposed openings of each forward IM curve
        type: integer
        minimum: 10
        maximum: 10000000
      convergence:
        description: convergence in n with the parameters of Figure 4.18
        type: object
        additionalProperties: false
        required: [H, a, t, w_i, E_i, Sigma_i, G_i, n_values, n_ref, n_points, tolerance]
        properties:
          H: {$ref: "#/$defs/im_length"}
          a: {$ref: "#/$defs/im_crack"}
          t: {$ref: "#/$defs/im_length"}
          w_i: {$ref: "#/$defs/im_length"}
          E_i: {$ref: "#/$defs/im_modulus"}
          Sigma_i: {$ref: "#/$defs/im_strength"}
          G_i: {$ref: "#/$defs/im_energy"}
          n_values:
            description: numbers of springs compared with n_ref
            type: array
            minItems: 2
            uniqueItems: true
            items:
              type: integer
              minimum: 2
              maximum: 100000
          n_ref:
            description: reference number of springs (> every n_values)
            type: integer
            minimum: 3
            maximum: 100000
          n_points:
            type: integer
            minimum: 10
            maximum: 1000000
          tolerance:
            description: relative L2 and peak differences below which n is converged
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
      kim:
        $ref: "#/$defs/im_case"
      gharbi:
        description: named WSTs of Gharbi (Tables 4.5, 4.6)
        type: object
        minProperties: 1
        additionalProperties:
          $ref: "#/$defs/im_case"
      lefm:
        description: Section 4.2, eq 4.1 and G = Gamma K^2/E
        type: object
        additionalProperties: false
        required: [F_max, b, a, t, E, gammas, a_max_over_b]
        properties:
          F_max:
            description: peak force of the test
            unit: N
            type: number
            exclusiveMinimum: 0
            maximum: 1.0e+9
          b: {$ref: "#/$defs/im_length"}
          a: {$ref: "#/$defs/im_length"}
          t: {$ref: "#/$defs/im_length"}
          E:
            description: Young's modulus of the LEFM curve (not stated in the thesis for Kim's mixture)
            unit: Pa
            type: number
            minimum: 1.0e+6
            maximum: 1.0e+12
          gammas:
            description: factors Gamma of G = Gamma K^2/E (eq 4.2)
            type: array
            minItems: 1
            items:
              type: number
              exclusiveMinimum: 0
              maximum: 1000
          a_max_over_b:
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
      dtt:
        description: homogeneous IM of the direct tension test (Section 4.5)
        type: object
        additionalProperties: false
        required: [H, t, w_i, E_i, Sigma_i, G_i]
        properties:
          H: {$ref: "#/$defs/im_length"}
          t: {$ref: "#/$defs/im_length"}
          w_i: {$ref: "#/$defs/im_length"}
          E_i: {$ref: "#/$defs/im_modulus"}
          Sigma_i: {$ref: "#/$defs/im_strength"}
          G_i: {$ref: "#/$defs/im_energy"}

$defs:
  packings:
    description: >-
      named packing specifications (thesis Section 3.3); results/packings/{name}/seed{seed}.h5.
      One entry per specimen family; later campaigns add theirs here.
    type: object
    additionalProperties: false
    required: [elastic, cracked_plate, wst_brittle, fatigue4pb, fatigue4pb_r2.9, fatigue_tc]
    properties:
      fatigue4pb:
        $ref: "#/$defs/packing"
      fatigue4pb_r2.9:
        $ref: "#/$defs/packing"
      fatigue_tc:
        $ref: "#/$defs/packing"
      elastic:
        $ref: "#/$defs/packing"
      cracked_plate:
        $ref: "#/$defs/packing"
      wst_brittle:
        $ref: "#/$defs/packing"
      wst_coh_r1:
        $ref: "#/$defs/packing"
      wst_coh_r2:
        $ref: "#/$defs/packing"
      wst_coh_r3:
        $ref: "#/$defs/packing"
      wst_coh_r4:
        $ref: "#/$defs/packing"
      wst_coh_block:
        $ref: "#/$defs/packing"
      wst_interface:
        $ref: "#/$defs/packing"

  packing:
    type: object
    additionalProperties: false
    required: [width, height, rmean, ratio, target_overlap]
    properties:
      width:
        description: box width (particles in [0, width])
        unit: m
        type: number
        exclusiveMinimum: 0
        maximum: 10
      height:
        description: box height (particles in [0, height])
        unit: m
        type: number
        exclusiveMinimum: 0
        maximum: 10
      rmean:
        description: mean particle radius R_mean
        unit: m
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
      ratio:
        description: R_max / R_min of the uniform radius distribution (thesis 1.6)
        type: number
        minimum: 1
        maximum: 10
      target_overlap:
        description: target overlap ratio h_r^T of the radius-expansion loop (thesis 1e-9, eq 3.6-3.8)
        type: number
        exclusiveMinimum: 0
        maximum: 0.01

  seeds:
    description: packing generator seeds, one specimen each
    type: array
    minItems: 1
    uniqueItems: true
    items:
      type: integer
      minimum: 0
      maximum: 4294967295

  e_cmod:
    description: contact modulus E_cmod (eq 3.5)
    unit: Pa
    type: number
    minimum: 1.0e+6
    maximum: 1.0e+13

  strength_force:
    description: contact strength as a force (eq 3.5 bond)
    unit: N
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+9

  stop_fraction:
    description: a run ends when the load has fallen below this fraction of its peak
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1

  rupture_solver:
    description: >-
      solver of a rupture campaign (docs/rupture.md, docs/quasi_static.md): explicit (the time-stepping engine,
      the reference; rates and damping) or quasi_static (the sequentially linear solver: no time, no rate)
    enum: [quasi_static, explicit]

  start_fraction:
    description: >-
      explicit runs (and their rate check): 0 starts from rest (the thesis's procedure); f in (0, 1) starts from
      the static state at f x the first break's load factor, loaded at the run's rate (dem.solver.static_start,
      docs/rupture.md)
    type: number
    minimum: 0
    exclusiveMaximum: 1

  length:
    unit: m
    type: number
    exclusiveMinimum: 0
    maximum: 10

  k_ratio:
    description: stiffness ratio k_ratio = kn/ks
    type: number
    exclusiveMinimum: 0
    maximum: 100

  im_case:
    description: one IM specimen (geometry and the identified IM parameters)
    type: object
    additionalProperties: false
    required: [H, a, t, Sigma_i, G_i]
    properties:
      H: {$ref: "#/$defs/im_length"}
      a: {$ref: "#/$defs/im_crack"}
      t: {$ref: "#/$defs/im_length"}
      W: {$ref: "#/$defs/im_length"}
      w_i: {$ref: "#/$defs/im_length"}
      E_i_over_w_i:
        description: interface stiffness E_i/w_i
        unit: Pa/m
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+16
      E_i: {$ref: "#/$defs/im_modulus"}
      Sigma_i: {$ref: "#/$defs/im_strength"}
      G_i: {$ref: "#/$defs/im_energy"}
      x_f:
        unit: m
        type: number
        minimum: 0
        maximum: 10
      vertical_force:
        enum: [wedge, opening_angle, none]

  im_length:
    unit: m
  opening_rate:
    description: opening rate v_h of the loading groups
    unit: m/s
    type: number
    exclusiveMinimum: 0
    maximum: 10

  profile_bins:
    description: bins of height, bottom face to crack tip, of the forces across the crack plane recorded at
      every record (wst-cohesive --profile-bins; F_plane of the run file)
    type: integer
    minimum: 1
    maximum: 1000

  im_crack:
    description: initial crack length a, from the top
    unit: m
    type: number
    minimum: 0
    maximum: 10

  im_modulus:
    description: interface modulus E_i
    unit: Pa
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+12

  im_strength:
    description: interface strength Sigma_i
  record_every:
    description: steps between two recorded points of a curve
    type: integer
    minimum: 1
    maximum: 1000000

  cohesive_strength:
    description: cohesive contact strength sigma_n = sigma_s (eq 4.11) or a material tensile strength
    unit: Pa
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+10

  im_energy:
    description: interface energy release rate G_i
  cohesive_energy:
    description: energy release rate G_c (eq 4.13) or G_IC
    unit: N/m
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+6
  l2r_c:
    description: L2R parameter C (eq 5.6)
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+30

  l2r_alpha:
    description: L2R parameter alpha (eq 5.3), < 1
    type: number
    minimum: -20
    exclusiveMaximum: 1

  l2r_beta:
    description: L2R parameter beta (eq 5.2), > -1
    type: number
    exclusiveMinimum: -1
    maximum: 20

  fatigue_strain:
    description: strain amplitude eps_max (e.g. 1.5e-4 = 150 um/m)
    type: number
    exclusiveMinimum: 0
    maximum: 0.01

  dn_cycles:
    description: cycle jump Delta_N_C of the forward integrator (eq 5.11)
    type: number
    minimum: 1
    maximum: 1.0e+9

  interface_modulus:
    description: Young's modulus of the interface band E_int (converted to E_cmod by eq 3.12)
    unit: Pa
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+12

  cohesive_contact:
    type: object
    additionalProperties: false
    required: [e_cmod, k_ratio, sigma, g_c]
    properties:
      e_cmod: {$ref: "#/$defs/e_cmod"}
      k_ratio: {$ref: "#/$defs/k_ratio"}
      sigma: {$ref: "#/$defs/cohesive_strength"}
      g_c: {$ref: "#/$defs/cohesive_energy"}

  cohesive_geometry:
    description: WST geometry (docs/cohesive.md); crack_length a from the top face
    type: object
    additionalProperties: false
    required: [crack_length, groove_width, groove_depth, support_width]
    properties:
      crack_length: {$ref: "#/$defs/length"}
      groove_width: {$ref: "#/$defs/length"}
      groove_depth: {$ref: "#/$defs/length"}
      support_width: {$ref: "#/$defs/length"}
      interface_rule: {enum: [both, either]}
      plate_contact:
        description: >-
          how the rigid loading plates hold the specimen: frictional (unbonded, law (a) contacts, as PFC
          walls; each half can rotate) or bonded (cohesive AC bonds; the plates clamp the halves'
          rotation). docs/cohesive.md
        enum: [frictional, bonded]

  cohesive_servo:
    description: vertical servo of the loading plates (eq 4.15)
    type: object
    additionalProperties: false
    required: [eta, servo_every, servo_k]
    properties:
      eta: {type: number, exclusiveMinimum: 0, maximum: 2}
      servo_every: {type: integer, minimum: 1, maximum: 10000}
      servo_k:
        description: >-
          k_n of eq 4.15: active (the plates' current contact stiffness, recomputed at every update: PFC's
          wall servo), contact (one plate contact's k_n, fixed) or sum (the sum over the plate's initial
          contacts, fixed: stable but it lags). docs/cohesive.md
        enum: [active, contact, sum]

  interface_point:
    type: object
    additionalProperties: false
    required: [E, k_ratio, sigma, g_c, w_i]
    properties:
      E: {$ref: "#/$defs/interface_modulus"}
      k_ratio: {$ref: "#/$defs/k_ratio"}
      sigma: {$ref: "#/$defs/cohesive_strength"}
      g_c: {$ref: "#/$defs/cohesive_energy"}
      w_i: {$ref: "#/$defs/length"}

  interface_sweep:
    description: one key of the default interface point takes each value (others may be overridden)
    type: object
    additionalProperties: false
    required: [key, values]
    properties:
      key: {enum: [E, sigma, g_c, w_i]}
      values:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      E: {$ref: "#/$defs/interface_modulus"}
      k_ratio: {$ref: "#/$defs/k_ratio"}
      sigma: {$ref: "#/$defs/cohesive_strength"}
      g_c: {$ref: "#/$defs/cohesive_energy"}
      w_i: {$ref: "#/$defs/length"}
