# Every number of the thesis that this repository reproduces, compared by `python -m dem scorecard` with
# the metrics files of the campaigns (flat JSON objects: row id -> number, or a seed ensemble
# {"mean": m, "std": s, "n": k}, dem/ensemble.py) into results/scorecard.csv/.md.
#
# Row keys:
#   id        campaign.quantity; the key a campaign's metrics.json uses
#   quantity  what is compared, precisely enough to recompute it
#   thesis    the thesis's value (a number), or its claim in words where it gives no number
#   unit      SI ("1" for dimensionless)
#   tolerance kind absolute: |ours - thesis| <= value          kind relative: |ours - thesis| <= value*|thesis|
#             kind min: ours >= value     kind max: ours <= value     kind range: low <= ours <= high
#   section   where the thesis states it
#   why       why this tolerance: from the thesis's stated precision, its seed spread or its own claim,
#             never from our results
#   converged n.a. (a rate-independent number: static or implicit solves, closed formulas), or
#             {metric: <the campaign's rate-check metric>, max: <largest change>}: the row's flag is yes when
#             that metric is <= max, no when it is larger or was not computed (shown, never changes the status)
# Optional keys:
#   thesis_specimens  how many specimens the thesis's number comes from (1: one beam, one plate); our value
#             is the mean over the campaign's seeds, shown with their std, and `why` says how the tolerance
#             counts that scatter
#   reading   {sentence: the thesis's words, tested: the reading this row tests and why, other: the other
#             reading, other_metric: the metric holding that reading's value}, for a sentence with two readings
#   info      why the thesis's own text makes the number impossible: status INFO (shown, not counted)
#   reason    the Markdown's one-line reason (default: the first sentence of why, or of info)
#   single    why the row's value is one number, not a seed ensemble {mean, std, n}
# A row whose metric no campaign has produced yet is MISSING. Numbers: write 1.0e+9, not 1e9 (PyYAML).

rows:
  # ---------------------------------------------------------------------------------------------------
  # Elastic calibration (Section 3.4). E, nu as identified by the CTT (eq 3.10); E/E_cmod and nu
  # at a given k_ratio are read from our fit of the thesis's forms (eq 3.11, 3.12) at E_cmod = 10 GPa.
  - id: elastic.nu_kr3.5
    quantity: Poisson's ratio nu at k_ratio = 3.5 from our fit nu = a ln(k_ratio) + b
    thesis: 0.297
    thesis_specimens: 5
    unit: "1"
    tolerance: {kind: absolute, value: 0.01}
    converged: n.a.
    section: "3.4.4, eq 3.11 (text: nu = 0.30, Section 3.5.3.1)"
    why: >-
      The thesis prints 0.30 (+-0.005 of rounding) and a seed spread of about 1 % of nu (0.003 per seed,
      0.0013 for a mean of 5); rounding plus 3 standard errors is 0.009, rounded up to 0.01.
    reason: '0.30 printed (+-0.005) plus 3 standard errors of a 5-seed mean: 0.01'

  - id: elastic.E_over_Ecmod_kr3.5
    quantity: E/E_cmod at k_ratio = 3.5 from our fit E/E_cmod = c ln(k_ratio) + d
    thesis: 0.582
    thesis_specimens: 5
    unit: "1"
    tolerance: {kind: relative, value: 0.02}
    converged: n.a.
    section: "3.4.4, eq 3.12 (text: E = 11.6 GPa at E_cmod = 20 GPa, Section 3.5.3.1)"
    why: >-
      Seed spread of E about 0.5 % (0.22 % for a mean of 5, 0.7 % at 3 standard errors) plus the
      rounding of 11.6 GPa (0.4 %), plus the unreported residual of the two-coefficient fit: 2 %.
    reason: '0.5 % seed spread, 0.4 % rounding of 11.6 GPa, the fit''s residual: 2 %'

  - id: elastic.nu_kr4.5
    quantity: Poisson's ratio nu at k_ratio = 4.5 from our fit nu = a ln(k_ratio) + b
    thesis: 0.339
    thesis_specimens: 5
    unit: "1"
    tolerance: {kind: absolute, value: 0.01}
    converged: n.a.
    section: "3.4.4, eq 3.11 (asphalt concrete nu = 0.34, Chapters 4, 5)"
    why: Same precision as elastic.nu_kr3.5 (printed to two decimals, 1 % seed spread of nu).

  - id: elastic.E_over_Ecmod_kr4.5
    quantity: E/E_cmod at k_ratio = 4.5 from our fit E/E_cmod = c ln(k_ratio) + d
    thesis: 0.537
    thesis_specimens: 5
    unit: "1"
    tolerance: {kind: relative, value: 0.02}
    converged: n.a.
    section: "3.4.4, eq 3.12 (the thesis rounds E to 11 GPa at E_cmod = 20 GPa)"
    why: >-
      Same as elastic.E_over_Ecmod_kr3.5 (0.5 % seed spread, fit residual); compared with the value of
      eq 3.12, not with the rounded 11 GPa (which alone would allow 4.5 %).
    reason: 'as elastic.E_over_Ecmod_kr3.5, against eq 3.12 (not the rounded 11 GPa)'

  - id: elastic.E_linear_in_Ecmod
    quantity: R^2 of the straight line E = s E_cmod + i through the seed-mean E at each E_cmod, k_ratio = 1
    thesis: linear
    unit: "1"
    tolerance: {kind: min, value: 0.999}
    converged: n.a.
    single: >-
      R^2 of the line through the seed means: linearity, not the seed scatter (elastic.seed_spread_E is that).
    section: "3.4.2, Figure 3.5"
    why: >-
      The thesis finds E linear in E_cmod with about 0.5 % seed scatter; residuals of 0.5 % of E over
      E_cmod in {1, 5, 10, 20, 50} GPa give 1 - R^2 of about 5e-5, so 0.999 allows four times that scatter.
    reason: '0.5 % seed scatter gives 1 - R^2 ~ 5e-5; 0.999 allows four times that'

  - id: elastic.seed_spread_E
    quantity: standard deviation over seeds of E divided by its mean, averaged over the sweep points
    thesis: 0.005
    unit: "1"
    tolerance: {kind: max, value: 0.01}
    converged: n.a.
    single: >-
      the seed spread itself.
    section: "3.4.2, 3.4.3 (about 0.5 % standard deviation)"
    why: >-
      "About 0.5 %" from 5 seeds: a sample standard deviation of 5 values is uncertain by about 35 %, so
      3 sigma is a factor 2; a smaller spread is no disagreement (a better packing), hence a maximum of 1 %.
    reason: '"About 0.5 %" from 5 seeds, uncertain by a factor 2 at 3 sigma: at most 1 %'

  - id: elastic.nu_independent_of_Ecmod
    quantity: largest |nu - mean nu| over the E_cmod sweep (seed means, k_ratio = 1)
    thesis: independent
    unit: "1"
    tolerance: {kind: max, value: 0.005}
    converged: n.a.
    single: >-
      a deviation of the seed means over the E_cmod sweep (their scatter is elastic.seed_spread_E's).
    section: "3.4.2 (no effect of E_cmod on nu)"
    why: >-
      The thesis reports nu to two decimals; a change below half of its last digit (0.005) is invisible
      in its figures. (With stiffnesses proportional to E_cmod, linear elasticity predicts exactly 0.)

  # ---------------------------------------------------------------------------------------------------
  # Cracked plates and brittle wedge-splitting tests (Sections 3.5, 3.6).
  - id: crack.sigma_t
    quantity: tensile strength Sigma^t fitted to the short-crack nominal strengths
    thesis: 2.4e+6
    thesis_specimens: 5
    unit: Pa
    tolerance: {kind: relative, value: 0.05}
    converged: {metric: crack.rate_change, max: 2.0e-2}
    section: "3.5.3.1, Figure 3.11"
    why: >-
      Printed with two significant figures (+-2 %) and identified graphically from the mean of 5 plates;
      the thesis gives no seed spread of strengths, so 5 % allows the rounding plus a few % of scatter.
    reason: 'two significant figures and a graphical fit of 5 plates: 5 %'

  - id: crack.K_IC
    quantity: toughness K_IC fitted to the long-crack nominal strengths with Tada's F(a/b)
    thesis: 0.4e+6
    thesis_specimens: 5
    unit: Pa m^0.5
    tolerance: {kind: range, low: 0.35e+6, high: 0.45e+6}
    converged: {metric: crack.rate_change, max: 2.0e-2}
    section: "3.5.3.1, Figure 3.11"
    why: 'One significant figure: every value that rounds to 0.4 MPa m^0.5 agrees.'

  - id: crack.alpha
    quantity: alpha = Sigma^t R_mean t / fn_max (eq 3.18)
    thesis: 0.20
    thesis_specimens: 5
    unit: "1"
    tolerance: {kind: relative, value: 0.05}
    converged: {metric: crack.rate_change, max: 2.0e-2}
    section: "3.5.3.1, eq 3.18"
    why: alpha is Sigma^t times exact constants, so it carries crack.sigma_t's 5 %.

  - id: crack.beta
    quantity: beta = K_IC t sqrt(R_mean) / fn_max (eq 3.19)
    thesis: 1.36
    thesis_specimens: 5
    unit: "1"
    tolerance: {kind: relative, value: 0.125}
    converged: {metric: crack.rate_change, max: 2.0e-2}
    section: "3.5.3.1, eq 3.19"
    why: >-
      beta is K_IC times exact constants; K_IC = 0.4 MPa m^0.5 has one significant figure (+-12.5 %), so
      the three digits of 1.36 are not more precise than that.
    reason: 'beta is K_IC times constants; K_IC has one significant figure: 12.5 %'

  - id: crack.r
    quantity: exponent r of the energetic transition model fitted to Sigma_max(a)
    thesis: 2.5
    thesis_specimens: 5
    unit: "1"
    tolerance: {kind: relative, value: 0.2}
    converged: {metric: crack.rate_change, max: 2.0e-2}
    section: "3.5.3.1, Figure 3.11, Appendix B"
    why: >-
      r is chosen to draw a curve through 12 mean points and only shapes the transition near a_t; the
      thesis gives no uncertainty, so +-0.5 (20 %), a visible change of that curve, is the precision used.
    reason: 'r only shapes the transition of a curve through 12 points: +-0.5 (20 %)'

  - id: crack.a_t
    quantity: transition length a_t = K_IC^2 / ((1.12 Sigma^t)^2 pi)
    thesis: 0.007
    thesis_specimens: 5
    unit: m
    tolerance: {kind: relative, value: 0.25}
    converged: {metric: crack.rate_change, max: 2.0e-2}
    section: "3.5.3.1"
    why: a_t goes as K_IC^2, so it carries twice the 12.5 % of the one-digit K_IC.

  - id: crack.E
    quantity: Young's modulus E of the uncracked plates (CTT identification, eq 3.10)
    thesis: 11.6e+9
    thesis_specimens: 5
    unit: Pa
    tolerance: {kind: relative, value: 0.02}
    converged: n.a.
    section: "3.5.3.1"
    why: Same elastic precision as elastic.E_over_Ecmod_kr3.5 (0.5 % seed spread, three digits printed).

  - id: crack.nu
    quantity: Poisson's ratio nu of the uncracked plates
    thesis: 0.30
    thesis_specimens: 5
    unit: "1"
    tolerance: {kind: absolute, value: 0.01}
    converged: n.a.
    section: "3.5.3.1"
    why: Same as elastic.nu_kr3.5 (two decimals, 1 % seed spread).

  - id: crack.rate_change
    quantity: >-
      relative change of Sigma_max of one plate from the campaign's run to the explicit run at half the
      velocity (solver explicit: the rate halved; quasi_static: the quasi-static solver against it)
    thesis: quasi-static
    unit: "1"
    tolerance: {kind: max, value: 0.02}
    converged: n.a.
    single: >-
      the worst of the rate-check pairs (crack lengths x seeds of cracked_plate.rate_check: a = 0, a near
      a_t and a long crack, the points the strength and the toughness are fitted on).
    section: "3.5.3.1, Appendix A.4 (quasi-static loading)"
    why: >-
      The thesis's plates are loaded quasi-statically (Appendix A.4) without a stated rate; we ask
      that halving ours changes the peak by less than 2 %, which is the precision of crack.sigma_t; the
      quasi-static solver has no rate, so its peak must be as close to the explicit peak at that rate.
    reason: 'quasi-static loading (Appendix A.4): halving the rate moves the peak < 2 %'

  - id: wst_brittle.rate_change
    quantity: >-
      relative change of F_h,max of one brittle WST from the campaign's run to the explicit run at half
      the opening rate (solver explicit: the rate halved; quasi_static: the quasi-static solver against it)
    thesis: quasi-static
    unit: "1"
    tolerance: {kind: max, value: 0.02}
    converged: n.a.
    single: >-
      the worst of the specimens of wst_brittle.rate_check (a/b = 0.3 and 0.7, the ends of the LEFM range).
    section: "3.6.1 (v_h = 1e-4 m/s promises a quasi-static system)"
    why: >-
      The thesis's 1e-4 m/s is beyond our time budget; ours must be as quasi-static, i.e. halving it must
      leave the peak within 2 % (ten times finer than the +-20 % LEFM band it is compared with).
    reason: 'as quasi-static as the thesis''s 0.1 mm/s: halving the rate moves the peak < 2 %'

  - id: wst_brittle.peak_over_lefm
    quantity: peak F_h over the LEFM prediction (eq 3.20, 3.21), at the a/b farthest from 1
    thesis: 1.0
    thesis_specimens: 5
    unit: "1"
    tolerance: {kind: range, low: 0.8, high: 1.2}
    converged: {metric: wst_brittle.rate_change, max: 2.0e-2}
    section: "3.6.2, Figure 3.13"
    why: The thesis's own acceptance band, +-20 % for every a/b from 0.3 to 0.8.

  # ---------------------------------------------------------------------------------------------------
  # Cohesive law, interfaces and the interface model (Chapter 4).
  - id: wst_coh.rate_converged
    quantity: largest relative change of F_h(delta_h) between v_h = 1 and 0.5 mm/s, over the peak F_h
    thesis: converged
    unit: "1"
    tolerance: {kind: max, value: 0.02}
    converged: n.a.
    single: >-
      one specimen at every rate, as the thesis's Figure 4.6.
    section: "4.3.2.1, Figure 4.6 (at or below 0.5 mm/s 'curves of an almost identical shape')"
    why: '"Almost identical" curves in a figure, no number printed: about a line width, 1-2 % of the force
      axis (our reading).'

  - id: wst_coh.size_spread_GIC
    quantity: (max - min) / mean of G_IC over the mean radii 1, 2, 3, 4 mm
    thesis: independent
    unit: "1"
    tolerance: {kind: max, value: 0.10}
    converged: {metric: wst_coh.rate_converged, max: 2.0e-2}
    single: >-
      a spread over the radii of the seed means; a spread per seed would count the seed scatter as a size
      effect.
    section: "4.3.2.2"
    why: The issue's criterion, a spread of at most 10 %. The thesis prints no number ("independent on the
      particle size", "an identical energy release", 4.3.2.2, Figure 4.7).

  - id: wst_coh.GIC_over_Gc
    quantity: released energy per ligament area G_IC over the contact G_c (asphalt concrete)
    thesis: 1.2
    unit: "1"
    tolerance: {kind: relative, value: 0.10}
    converged:
      metric: wst_coh_ac_GIC.rate_change
      max: 2.0e-2
      note: the calibration's WST by its solver against the explicit engine at 1 mm/s, on the coarser packing of wst_cohesive.ac_calibration.solver_check
    section: "4.4.2.1 (G_IC = 120 N/m 'due to the calibration' for G_c = 100 N/m); 4.3.2.2 says only that
      G_c 'effectively defines' G_IC"
    why: A choice, no precision printed; G_IC itself may vary by 10 % with the particle size
      (wst_coh.size_spread_GIC), so 10 % here.

  - id: wst_int.Fv_over_Fh_band
    quantity: F_v/F_h during the whole interface WST at the thesis's opening rate (wst_interface.servo_check,
      1 mm/s, the default point), its value farthest from tan(7 deg); the sweeps' rate gives the extra
      metric wst_int.Fv_over_Fh_band_campaign
    thesis: 0.1228
    unit: "1"
    tolerance: {kind: range, low: 0.11, high: 0.13}
    converged:
      metric: wst_coh.rate_converged
      max: 2.0e-2
      note: the servo check runs at the cohesive WST rate check's 1 mm/s; no interface run at 0.5 mm/s
    single: >-
      the extreme over every run of the servo check (a band, not a mean).
    section: "4.4.2.2, eq 4.15, Figure 4.12"
    why: The thesis's band of the servo-controlled ratio, 0.11-0.13; 0.1228 = tan(7 deg). Its text writes
      "F_h/F_v ... ranging from 0.11 to 0.13", read as F_v/F_h (the inverse would be 7.7-9.1).

  - id: wst_int.Ei_slope
    quantity: slope of the IM-identified E_i against the DEM input E_int
    thesis: 1.0
    unit: "1"
    tolerance: {kind: absolute, value: 0.05}
    converged:
      metric: wst_int.rate_change
      max: 2.0e-2
      note: the sweeps' F_h,max at the default point against the explicit engine at 1 mm/s (servo check)
    single: >-
      a slope through the IM fits of the sweep points' mean curves (three specimens each), as the thesis fits
      its means of three specimens; per-specimen fits would triple the IM fits and their spread is not the
      thesis's quantity.
    section: "4.4.4.1, Table 4.1"
    why: Table 4.1 prints E_i = E_int in every row ("perfect linearity", one significant figure); +-0.05 is
      our allowance for a slope through three points (a choice).
    reason: 'Table 4.1 prints E_i = E_int (one significant figure); +-0.05 for a slope of three points'

  - id: wst_int.Sigma_slope
    quantity: slope of the IM-identified Sigma_i against the DEM input Sigma_int
    thesis: 1.16
    unit: "1"
    tolerance: {kind: absolute, value: 0.05}
    converged:
      metric: wst_int.rate_change
      max: 2.0e-2
      note: the sweeps' F_h,max at the default point against the explicit engine at 1 mm/s (servo check)
    single: >-
      as wst_int.Ei_slope (IM fits of mean curves).
    section: "4.4.4.2, Table 4.2"
    why: Table 4.2's five rows (three significant figures) give 1.163 through the origin, 1.165 with an
      intercept; its row c (1.62e4 at Sigma_int 1.4e4) disagrees with Table 4.1 (1.16e4 for the same inputs).
      +-0.05 is our allowance for a slope of five means of three specimens (a choice).
    reason: 'Table 4.2 gives 1.163-1.165; +-0.05 for a slope of five means of three specimens'

  - id: wst_int.G_slope
    quantity: slope of the IM-identified G_i against the DEM input G_int
    thesis: 1.15
    unit: "1"
    tolerance: {kind: absolute, value: 0.05}
    converged:
      metric: wst_int.rate_change
      max: 2.0e-2
      note: the sweeps' F_h,max at the default point against the explicit engine at 1 mm/s (servo check)
    single: >-
      as wst_int.Ei_slope (IM fits of mean curves).
    section: "4.4.4.3, Table 4.3"
    why: The thesis prints no slope; Table 4.3 gives 1.161 through the origin, 1.135 with an intercept and
      23/20 = 1.15 at its row e; 1.15 is the issue's reading. +-0.05 covers the three readings.
    reason: 'Table 4.3 gives 1.135-1.161 by three readings; +-0.05 covers them'

  - id: im.converged_n
    quantity: >-
      smallest n of interface_model.convergence.n_values such that the IM curve F_h(delta_h) of it and of every
      larger n differs from that of n_ref springs by at most 1 % (relative L2 norm over the opening grid, and
      the peak), Figure 4.18's set-up (dem.analysis.interface_model.convergence_study)
    thesis: more than 20, by 25
    unit: "1"
    tolerance: {kind: range, low: 21, high: 25}
    converged: n.a.
    single: >-
      the interface model is deterministic (no packing).
    section: "4.4.3.5, Figure 4.18"
    why: >-
      The thesis's two sentences bound n: converged "for more than 20 springs" (so not at 20) and the results
      "substantially the same for n equal to 10 to 25" (so reached by 25); 21 to 25 is that bound. The 1 %
      criterion is ours (the thesis reads Figure 4.18 by eye).
    reading:
      sentence: >-
        "The results are substantially the same for n equal to 10 to 25 springs. A convergent result is
        obtained for more than 20 springs."
      tested: >-
        convergence is first reached above 20 springs and no later than 25 (21 <= n <= 25): "more than 20"
        says where convergence starts, and 25 is the last n the thesis shows as the same.
      other: >-
        n <= 20 (converging with fewer springs than the thesis also passes): it does not test the thesis's
        "more than 20".
    reason: '"more than 20" and "the same for n equal to 10 to 25": 21 to 25'

  - id: dtt.best_a
    quantity: initial crack length a of the DEM direct tension test whose mean peak stress F_h,max/(H t) is
      nearest the interface's tensile strength Sigma^t_int (the DTT's input contact strength, 14,000 Pa in
      the thesis's list); the other reference, the IM's Sigma_i of the WST, gives dtt.best_a_vs_Sigma_i
    thesis: 0.014
    unit: m
    tolerance: {kind: absolute, value: 0.001}
    converged:
      metric: dtt.rate_change
      max: 2.0e-2
      note: the campaign's DTT peak against the explicit engine at a converged rate on the same specimens (wst_interface.dtt.rate_check)
    single: >-
      a choice among three crack lengths, read on the mean curves; each crack length's peak stress and its
      seed std are the ensembles dtt.peak_stress_a*mm.
    section: "4.5, Figures 4.24, 4.25"
    why: A choice among the three crack lengths the thesis runs (0, one row of bonds, 14 mm); +-1 mm only
      tells them apart.
    reading:
      sentence: >-
        "Parallely, the expected result for a perfectly homogeneous situation (no initial crack), where all the
        interface behaves uniformly, follows exactly the triangular shape of the spring force-displacement law
        ... such interpretation overestimates the tensile strength ... The DTT with an infinitely small initial
        crack a -> 0 ... keep overestimating the tensile strength Sigma^t. An ideal fit is observed with an
        initial crack a = 14 mm" (4.5)
      tested: >-
        the DTT peaks are compared with the interface's tensile strength Sigma^t_int = 14,000 Pa, the only
        Sigma^t of the interface the paragraph prints: the homogeneous curve (the spring law, whose peak is the
        IM's Sigma_i) is itself said to overestimate "the tensile strength", so that strength cannot be the
        homogeneous curve's peak.
      other: >-
        the homogeneous IM's peak, the Sigma_i the IM identifies on the WST of the same interface
      other_metric: dtt.best_a_vs_Sigma_i

  - id: kim.K_IC
    quantity: K_IC from eq 4.1 for F_h,max = 2.8 kN, b = 110 mm, t = 50 mm, a = 27.5 mm (Appendix D)
    thesis: 0.82e+6
    unit: Pa m^0.5
    tolerance: {kind: relative, value: 0.02}
    converged: n.a.
    single: >-
      a closed formula of the thesis's numbers.
    section: "4.2, eq 4.1"
    why: A closed formula; two significant figures printed (+-0.6 %) and f(a/b) accurate to 0.5 %.

  # ---------------------------------------------------------------------------------------------------
  # Fatigue with the L2R law (Sections 5.3-5.7).
  - id: fatigue.symmetry
    quantity: largest |difference| of F_v/F_v0 between +delta_v and -delta_v over N_C
    thesis: identical
    thesis_specimens: 1
    unit: "1"
    tolerance: {kind: max, value: 0.01}
    converged: n.a.
    single: >-
      a difference of two runs on one packing: the symmetry is a property of the linear solve on any packing.
    section: "5.5.2, Figure 5.11"
    why: >-
      The thesis's curves coincide to the resolution of its figure, about 1 % of the F_v/F_v0 axis. One beam
      there (8,282 particles) and one packing here: the difference of the two signs is no specimen property,
      so no seed scatter enters the tolerance.

  - id: fatigue.Fv0_vs_beam
    quantity: >-
      F_v0 at 150 um/m over the Euler-Bernoulli force 2 E I eps_max/(A h) (E = 11 GPa, t = 1 m), the mean
      over the default beams of fatigue.ensemble_seeds (one packing each)
    thesis: 0.9933
    thesis_specimens: 1
    unit: "1"
    tolerance: {kind: relative, value: 0.02}
    converged: n.a.
    section: "5.5.1, 5.8.4, Table 5.1 (13,658 N against 13,750 N)"
    why: >-
      F_v0 scales with E, which the elastic calibration reproduces to 2 %. The thesis's 13,658 N is one beam
      (Table 5.1's NR beam), so it carries a specimen scatter of its own, like our seed std; the 2 % does not
      include it: the row judges our seed mean and shows the std and (ours - thesis) in seed std beside it.
    reason: 'F_v0 scales with E, reproduced to 2 % (one thesis beam; our seed std shown, not added)'

  - id: fatigue.N04_150
    quantity: >-
      cycles to F_v/F_v0 = 0.4 at 150 um/m, default L2R parameters, R_mean = 1.45 mm, the mean over the
      default beams of fatigue.ensemble_seeds (one packing each)
    thesis: 256523
    thesis_specimens: 1
    unit: cycles
    tolerance: {kind: relative, value: 0.2}
    converged: n.a.
    section: "5.6.4, Figure 5.21"
    why: >-
      Life goes as eps^-(1+beta) = eps^-4: the 2 % elastic tolerance alone moves it by 8 %, and a life is a
      noisier number than a stiffness; 20 %. The thesis's 256,523 is one simulation (Figure 5.21's damage map
      of the parametric study, whose beam has 8,282 particles, 5.5.2), not the three-beam mean of 5.7, so it
      carries one packing's scatter; the 20 % does not include it: the row judges our seed mean and shows the
      std and (ours - thesis) in seed std beside it (the seeds' lives spread by tens of %, docs/fatigue.md).
    reason: 'life ~ eps^-4: the 2 % elastic tolerance is 8 % of life; 20 % (one thesis beam; our seed std shown)'

  - id: fatigue.N04_150_r2.9
    quantity: >-
      cycles to F_v/F_v0 = 0.4 at 150 um/m, default parameters, R_mean = 2.9 mm (as printed), the mean over
      the 2.9 mm beams of fatigue.ensemble_seeds
    thesis: 256523
    thesis_specimens: 1
    unit: cycles
    tolerance: {kind: relative, value: 0.2}
    converged: n.a.
    section: "5.5.1, 5.6.4, Figure 5.21 (mean radius printed as 2.9 mm)"
    why: >-
      Same precision as fatigue.N04_150. The thesis's particle counts imply 1.45 mm, so at most one of the
      two rows can pass; the pair shows how much the resolution changes the life.
    info: >-
      8,282 particles cannot have R_mean = 2.9 mm in 630 x 100 mm. With R uniform over [R_min, 1.6 R_min]
      and a mean of 2.9 mm (R_min = 2.231 mm, R_max = 3.569 mm), the mean of R^2 is
      (R_max^3 - R_min^3) / (3 (R_max - R_min)) = 8.559 mm^2, so 8,282 disks cover
      8,282 pi 8.559 = 222,700 mm^2: 3.5 times the 63,000 mm^2 of the beam (a dense random packing covers
      about 0.86 of it: about 2,000 disks). With R_mean = 1.45 mm they cover 55,700 mm^2, 0.88 of the beam:
      the thesis's beams are the 1.45 mm beams of fatigue.N04_150. Shown, with the life of our 2.9 mm
      beams, to say how much the resolution changes the life; not counted.
    reason: 8,282 particles of R_mean = 2.9 mm would cover 3.5 times the 630 x 100 mm beam (arithmetic below)

  - id: fatigue.N04_115
    quantity: >-
      cycles to F_v/F_v0 = 0.4 at 115 um/m, default L2R parameters, R_mean = 1.45 mm, the mean over the
      default beams of fatigue.ensemble_seeds at 115 um/m
    thesis: 739703
    thesis_specimens: 1
    unit: cycles
    tolerance: {kind: relative, value: 0.2}
    converged: n.a.
    section: "5.6.4, Figure 5.21"
    why: >-
      Same precision as fatigue.N04_150, and the same single simulation (Figure 5.21, 739,703 x 115^4 =
      256,523 x 150^4): the 20 % does not include its specimen scatter; our seed std is shown beside the mean.
    reason: 'as fatigue.N04_150 (one simulation; our seed std shown, not added)'

  - id: fatigue.dNc_stable
    quantity: largest relative change of the life for Delta_N_C < 1000 against Delta_N_C = 100
    thesis: stable
    unit: "1"
    tolerance: {kind: max, value: 0.02}
    converged: n.a.
    section: "5.6.1.1"
    why: The issue's criterion, within 2 % of the Delta_N_C = 100 life.

  - id: fatigue.C_collapse
    quantity: largest spread of F_v/F_v0 between the C values when plotted against N_C C
    thesis: collapse
    unit: "1"
    tolerance: {kind: max, value: 0.02}
    converged: n.a.
    single: >-
      the collapse is an identity of the law (N C enters eq 5.7 as one product) on any one packing.
    section: "5.6.1.2, 5.6.1.3, Figure 5.14"
    why: 'Curves that superpose in the figure: within 1-2 % of the F_v/F_v0 axis.'

  - id: fatigue.eps_collapse
    quantity: largest spread of F_v/F_v0 between the strains when plotted against eps_max^(1+beta) N_C
    thesis: collapse
    unit: "1"
    tolerance: {kind: max, value: 0.02}
    converged: n.a.
    single: >-
      as fatigue.C_collapse (eps^(1+beta) N enters eq 5.7 as one product).
    section: "5.6.4, Figure 5.20"
    why: As fatigue.C_collapse.

  - id: fatigue.three_phases_tc
    quantity: >-
      phases of F_h/F_h0(N_C) in tension-compression, counted as the thesis does: 2 (the convex L2R law,
      phases I and II) + the convex-to-concave changes of the smoothed curvature, most common over the
      samples (dem.experiments.tension_compression.curvature_phases)
    thesis: 3
    thesis_specimens: 3
    unit: "1"
    tolerance: {kind: absolute, value: 0}
    converged: n.a.
    single: >-
      the most common count over the bars (a count, not a mean); each bar's count is fatigue.tc<k>.n_phases.
    section: "5.4, Figure 5.8"
    why: 'A count: the same three phases or not.'

  # ---------------------------------------------------------------------------------------------------
  # Fiber glass grids and interfaces (Section 5.8).
  - id: fiber.EI_vs_composite_theory
    quantity: relative error |EI_DEM - EI_theory| / EI_theory of the reinforced beam, composite beam theory (eq 5.18-5.20)
    thesis: 0.005-0.12
    unit: "1"
    tolerance: {kind: max, value: 0.12}
    converged: n.a.
    section: "5.8.1.1"
    why: The thesis reports errors below 0.5 % in one place and 10-12 % in another; its worse figure.

  - id: interface.Kt_range
    quantity: fraction of the thesis's K_t range 0.47-1.63 GPa/m that our k_n,int sweep reaches
    thesis: 1.0
    unit: "1"
    tolerance: {kind: min, value: 0.999}
    converged: n.a.
    section: "5.8.2, Figure 5.29"
    why: The whole range must be reachable for the K_t sweep of the thesis.
    info: >-
      The range's top (1.48, 1.63 GPa/m) is above what the thesis's own shear test can give: its K_t,max is
      the intact beam's (5.8.2.1), and an intact 630 x 100 mm beam of E = 11 GPa loaded end to end has
      K_t = E h / (2 L^2) = 1.39 GPa/m (docs/fiber.md). Read with fiber.shear_test.setup: double_lap, whose
      sweep reaches 0.27-1.13 GPa/m; rigid_layers reaches the whole range (every K_t a soft interface).

  - id: interface.Fv0_loss_Kt0.47
    quantity: initial stiffness loss 1 - F_v0(K_t = 0.47 GPa/m) / F_v0(bonded beam)
    thesis: 0.3
    unit: "1"
    tolerance: {kind: range, low: 0.25, high: 0.35}
    converged: n.a.
    section: "5.8.2.1"
    why: >-
      "About 0.3", one significant figure: everything that rounds to 0.3.
    reading:
      sentence: >-
        "The ratio I_min/I_max = 5/32 ~ 0.156 corresponds to the maximum reduction of nearly 84 % on initial
        force F_v, while the observed reduction at K_t = 0.47 GPa/m is approximately 0.3." (5.8.2.1)
      tested: >-
        the literal one: 0.3 is a "reduction", the word the sentence uses for the 84 % it stands parallel to,
        so the loss 1 - F_v0(0.47)/F_v0(bonded) = 0.3 (this row's metric).
      other: >-
        0.3 is the ratio F_v0(0.47)/F_v0(bonded), set as 5/32 ~ 0.156 is (a ratio written as a decimal, where
        the reduction is written in %), i.e. a loss of 0.7; that reading's value is the ratio's metric.
      other_metric: interface.Fv0_ratio_Kt0.47

  - id: coupled.Fv0_R_150_Kt1.48
    quantity: F_v0 of the reinforced beam, 150 um/m, K_t = 1.48 GPa/m (NR 13,658 N; reduction 10 %)
    thesis: 12241
    unit: N
    tolerance: {kind: relative, value: 0.03}
    converged: n.a.
    section: "5.8.4, Table 5.1"
    why: F_v0 scales with E (2 % calibration tolerance) and the thesis's beams match beam theory to 0.7 %.
    info: >-
      K_t = 1.48 GPa/m is above what the thesis's own shear test can give: its K_t,max is the intact beam's
      (5.8.2.1), and an intact 630 x 100 mm beam of E = 11 GPa loaded end to end has K_t = E h / (2 L^2) =
      1.39 GPa/m (ours measured: 1.31 at E = 10.4 GPa; docs/fiber.md). Read with fiber.shear_test.setup:
      double_lap; rigid_layers reaches it, as a soft interface.

  - id: coupled.Fv0_R_150_Kt1.38
    quantity: F_v0 of the reinforced beam, 150 um/m, K_t = 1.38 GPa/m (reduction 17 %)
    thesis: 11228
    unit: N
    tolerance: {kind: relative, value: 0.03}
    converged: n.a.
    section: "5.8.4, Table 5.1"
    why: As coupled.Fv0_R_150_Kt1.48.

  - id: coupled.Fv0_R_135_Kt1.48
    quantity: F_v0 of the reinforced beam, 135 um/m, K_t = 1.48 GPa/m (reduction 9 %)
    thesis: 10945
    unit: N
    tolerance: {kind: relative, value: 0.03}
    converged: n.a.
    section: "5.8.4, Table 5.1"
    why: As coupled.Fv0_R_150_Kt1.48.
    info: >-
      K_t = 1.48 GPa/m is above what the thesis's own shear test can give: its K_t,max is the intact beam's
      (5.8.2.1), and an intact 630 x 100 mm beam of E = 11 GPa loaded end to end has K_t = E h / (2 L^2) =
      1.39 GPa/m (ours measured: 1.31 at E = 10.4 GPa; docs/fiber.md). Read with fiber.shear_test.setup:
      double_lap; rigid_layers reaches it, as a soft interface.

  - id: coupled.Fv0_R_135_Kt1.38
    quantity: F_v0 of the reinforced beam, 135 um/m, K_t = 1.38 GPa/m (reduction 16 %)
    thesis: 10106
    unit: N
    tolerance: {kind: relative, value: 0.03}
    converged: n.a.
    section: "5.8.4, Table 5.1"
    why: As coupled.Fv0_R_150_Kt1.48.

  - id: coupled.life_ratio_smooth
    quantity: fatigue life with bars over without, smooth interface (K_t = 0.47 GPa/m)
    thesis: 2
    unit: "1"
    tolerance: {kind: range, low: 1.5, high: 2.5}
    converged: n.a.
    section: "5.8.3, Figure 5.34 (the bars nearly double the life)"
    why: '"Nearly double", one significant figure: 1.5 to 2.5.'

  - id: fiber.life_ratio_stiff
    quantity: fatigue life with bars over without, stiff interface (K_t = 1.63 GPa/m)
    thesis: modest gain
    unit: "1"
    tolerance: {kind: range, low: 1.0, high: 1.5}
    converged: n.a.
    section: "5.8.3, Figure 5.34 (a modest gain, visible after F_v/F_v0 = 0.7)"
    why: A gain (above 1) that is modest, well short of the smooth interface's doubling.
    info: >-
      K_t = 1.63 GPa/m is above what the thesis's own shear test can give: its K_t,max is the intact beam's
      (5.8.2.1), and an intact 630 x 100 mm beam of E = 11 GPa loaded end to end has K_t = E h / (2 L^2) =
      1.39 GPa/m (ours measured: 1.31 at E = 10.4 GPa; docs/fiber.md). Read with fiber.shear_test.setup:
      double_lap; rigid_layers reaches it, as a soft interface.
