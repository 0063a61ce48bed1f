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

elastic:                  # Section 3.4: constrained tensile tests (CTT), 5 seeds per point
  seeds: [1, 2, 3, 4, 5]
  sigma_yy: 1.0e+5         # Pa imposed vertical stress (linear elastic: E and nu do not depend on it)
  e_cmod_sweep:           # Figure 3.5
    k_ratio: 1.0
    e_cmod: [1.0e+9, 5.0e+9, 1.0e+10, 2.0e+10, 5.0e+10]
  k_ratio_sweep:          # Figures 3.6, 3.7; eq 3.11, 3.12
    e_cmod: 1.0e+10
    k_ratio: [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5]

calibration:              # asphalt concrete of Chapters 4 and 5 -> (E_cmod, k_ratio) for later campaigns
  E: 11.0e+9               # Pa
  nu: 0.34
  source: fit             # fit: invert this repository's fit; thesis: invert eq 3.11, 3.12

scorecard:
  reference: config/reference.yaml
