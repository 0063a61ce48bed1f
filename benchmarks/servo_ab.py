"""A/B of the WST servo: compiled inside the chunk (the default) against the Python servo after every
step (the reference), alternated on the bench's cohesive WST case (dem.bench.WST_CASE, 200 x 200 mm,
R_mean 2 mm) so that both see the same machine load. Prints steps/s per repeat and the mean ratio.

    python benchmarks/servo_ab.py [--steps 20000] [--repeat 3]
"""
import argparse
import time

import numpy as np

from dem.bench import WST_CASE
from dem.experiments.wst_cohesive import CohesiveMaterial, run_cohesive
from dem.packing import generate_packing
from dem.specimens.wst_interface import InterfaceGeometry, build_wst_interface


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20_000)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    wc = WST_CASE
    packing = generate_packing(wc["width"], wc["height"], wc["r_mean"], seed=wc["seed"], progress=False)
    geom = InterfaceGeometry(width=wc["width"], height=wc["height"], w_i=0.0, crack_length=wc["crack_length"],
                             groove_width=wc["groove_width"], groove_depth=wc["groove_depth"],
                             support_width=wc["support_width"])
    ac = CohesiveMaterial(wc["e_cmod"], wc["k_ratio"], wc["sigma"], wc["sigma"], wc["g_c"])
    spec = build_wst_interface(packing.particles, geom)

    def once(compiled):
        t = time.perf_counter()
        try:
            run_cohesive(spec, ac, None, v_h=wc["v_h"], max_steps=args.steps, delta_max=1.0, progress=False,
                         servo_in_kernel=compiled)
        except RuntimeError:  # max_steps reached: the case times a fixed window
            pass
        return args.steps / (time.perf_counter() - t)

    once(True), once(False)  # compile both paths
    rates = {True: [], False: []}
    for _ in range(args.repeat):
        for compiled in (True, False):
            rates[compiled].append(once(compiled))
    for compiled, name in ((True, "compiled servo"), (False, "Python servo")):
        print(f"{name}: " + ", ".join(f"{r:.0f}" for r in rates[compiled]) + f" steps/s (mean {np.mean(rates[compiled]):.0f})")
    print(f"ratio compiled / Python: {np.mean(rates[True]) / np.mean(rates[False]):.3f}")


if __name__ == "__main__":
    main()
