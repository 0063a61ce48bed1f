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
required: [engine, packings, elastic, cracked_plate, wst_brittle, calibration, scorecard, fatigue, fiber]
properties:
  engine:
    description: settings shared by every engine command
    type: object
    additionalProperties: false
    required: [thickness, density, solver, threads]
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

  packings:
    $ref: "#/$defs/packings"

  fiber:
    description: fiber glass grids in 4PB, bars, interfaces and fatigue (thesis Section 5.8, docs/fiber.md)
    type: object
    additionalProperties: false
    required: [packing, seeds, e_cmod, k_ratio, e_f, a_f, coupled_bar_offset, k_ratio_int, eq520_reading, layout,
               monotonic, shear_test, fatigue, cases, fatigue_runs]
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
        description: kn/ks of the interface contacts (thesis 4.5)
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
    required: [seeds, half_crack, e_cmod, k_ratio, fn_max, fs_max, velocity, stop_fraction, rate_check]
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
      velocity:
        description: relative velocity of the clamped bands
        unit: m/s
        type: number
        exclusiveMinimum: 0
        maximum: 10
      stop_fraction:
        $ref: "#/$defs/stop_fraction"
      rate_check:
        type: object
        additionalProperties: false
        required: [seed, half_crack]
        properties:
          seed:
            type: integer
            minimum: 0
          half_crack:
            unit: m
            type: number
            minimum: 0
            maximum: 1

  wst_brittle:
    description: brittle wedge-splitting tests against LEFM (thesis Section 3.6)
    type: object
    additionalProperties: false
    required: [seeds, a_over_b, e_cmod, k_ratio, fn_max, fs_max, v_h, groove_width, groove_depth,
               support_width, stop_fraction, rate_check]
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
      v_h:
        description: opening rate of the loading groups
        unit: m/s
        type: number
        exclusiveMinimum: 0
        maximum: 10
      groove_width:
        $ref: "#/$defs/length"
      groove_depth:
        $ref: "#/$defs/length"
      support_width:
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
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1

  fatigue:
    description: L2R fatigue campaigns, tension-compression and 4-point bending (thesis Sections 5.4-5.7)
    type: object
    additionalProperties: false
    required: [e_cmod, k_ratio, young, c, alpha, beta, eps_max, integrator, tol, dn_cycles, forward_start,
               stop_ratio, residual_stiffness, beam, seed, symmetry, coarse_packing, sweeps, calibration, tc]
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
      symmetry:
        type: boolean
      coarse_packing:
        description: a packings entry on which the default run is repeated (the 2.9 mm radius), or null
        type: [string, "null"]
      sweeps:
        type: object
        additionalProperties: false
        required: [dn_cycles, dn_cycles_jump, c, c_forward, alpha, beta, eps_max]
        properties:
          dn_cycles:
            type: array
            items:
              $ref: "#/$defs/dn_cycles"
          dn_cycles_jump:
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

  scorecard:
    type: object
    additionalProperties: false
    required: [reference]
    properties:
      reference:
        description: the list of thesis numbers we reproduce
        type: string
        pattern: "\\.ya?ml$"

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
