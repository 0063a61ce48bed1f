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
required: [engine, packings, elastic, cracked_plate, wst_brittle, calibration, scorecard]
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
        required: [packings, seeds, v_h]
        properties:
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
        required: [reference_sigma, reference_g_c, Sigma_t, G_IC, dtt_packing, wst_packing, seeds, v_h, delta_max]
        properties:
          delta_max: {$ref: "#/$defs/length"}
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
    required: [packing, seeds, default_seeds, v_h, ramp_opening, geometry, default, sweeps, stop_fraction, record_every, im_fit,
               dtt]
    properties:
      packing: {type: string}
      seeds: {$ref: "#/$defs/seeds"}
      default_seeds: {$ref: "#/$defs/seeds"}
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
      record_every: {$ref: "#/$defs/record_every"}
      im_fit:
        description: add the IM fits (python -m dem im-fit, needs dem/analysis/interface_model.py) to the target
        type: boolean
      dtt:
        type: object
        additionalProperties: false
        required: [crack_length, E, sigma, g_c, w_i, grip, pin_height, seeds]
        properties:
          crack_length:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: 0, maximum: 10}
          E: {$ref: "#/$defs/interface_modulus"}
          sigma: {$ref: "#/$defs/cohesive_strength"}
          g_c: {$ref: "#/$defs/cohesive_energy"}
          w_i: {$ref: "#/$defs/length"}
          grip: {enum: [mid, edges]}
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
    required: [elastic, cracked_plate, wst_brittle]
    properties:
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

  opening_rate:
    description: opening rate v_h of the loading groups
    unit: m/s
    type: number
    exclusiveMinimum: 0
    maximum: 10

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

  cohesive_energy:
    description: energy release rate G_c (eq 4.13) or G_IC
    unit: N/m
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+6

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

  cohesive_servo:
    description: vertical servo of the loading plates (eq 4.15)
    type: object
    additionalProperties: false
    required: [eta, servo_every, servo_k]
    properties:
      eta: {type: number, exclusiveMinimum: 0, maximum: 2}
      servo_every: {type: integer, minimum: 1, maximum: 10000}
      servo_k: {enum: [sum, contact]}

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
