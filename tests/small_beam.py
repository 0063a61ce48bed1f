"""The small 4PB beam shared by the fatigue and fiber tests: a 0.4-scale beam of the thesis geometry
(630 x 100 mm -> 252 x 40 mm) with coarse particles (R_mean 2 mm, about 680 disks, 10 across the height)."""
from dem.packing import generate_packing

L, H, A, OV = 0.252, 0.04, 0.08, 0.006
LAYOUT = dict(length=L, height=H, span=A, overhang=OV, support_length=0.004, support_band=0.004,
              zone_length=0.004, zone_height=0.006)
MAT = dict(e_cmod=20e9, k_ratio=4.5)


def small_beam_particles():
    return generate_packing(L, H, 0.002, 1, progress=False).particles
