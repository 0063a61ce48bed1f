"""``python -m dem ctt``: one constrained tensile test (thesis Section 3.4.1, Figure 3.4, eq 3.10) on a packing.

Example: ``python -m dem ctt --packing p.h5 --e-cmod 1e10 --k-ratio 1.5 --out run.nc``.
Writes a netCDF file with the scalar variables E [Pa], nu [-] (in the ``--plane`` convention, default the
2D/plane-stress moduli; see :mod:`dem.experiments.ctt`), E_star, nu_star, the measured sigma_xx, sigma_yy,
eps_yy, and as attributes e_cmod, k_ratio, seed (from the packing), n_particles, n_contacts,
mean_coordination, plane, solver and provenance.
"""
from __future__ import annotations

import math
import sys

from dem.errors import ConfigError
from dem.experiments.ctt import PLANES, SOLVERS


def add_arguments(parser):
    parser.add_argument("--packing", required=True, help="packing HDF5 file (python -m dem pack)")
    parser.add_argument("--e-cmod", type=float, required=True, help="contact modulus E_cmod [Pa] (eq 3.5)")
    parser.add_argument("--k-ratio", type=float, required=True, help="stiffness ratio kn/ks [-]")
    parser.add_argument("--sigma-yy", type=float, default=1e6,
                        help="imposed vertical stress [Pa], > 0 pulls (default 1e6; the test is linear)")
    parser.add_argument("--solver", choices=SOLVERS, default="implicit",
                        help="implicit (one sparse solve, default) or explicit (run to equilibrium)")
    parser.add_argument("--plane", choices=PLANES, default="stress",
                        help="how the 2D moduli are reported (eq 3.9): stress = the 2D moduli E*, nu* "
                             "(default); strain = standard plane-strain conversion; strain-thesis = the "
                             "thesis's printed nu* = nu/(1-nu^2), for comparison only")
    parser.add_argument("--thickness", type=float, default=None,
                        help="disk thickness t [m] (default: the packing's, 1 m)")
    parser.add_argument("--bond-gap", type=float, default=None,
                        help="bond pairs whose gap is <= this [m] (default 1e-6 x mean radius)")
    parser.add_argument("--band", type=float, default=None,
                        help="boundary particles: edge within this distance of the side [m] "
                             "(default 0.5 x mean radius)")
    parser.add_argument("--equilibrium-ratio", type=float, default=1e-7,
                        help="explicit solver: stop when mean unbalanced / mean contact force < this")
    parser.add_argument("--out", required=True, help="output netCDF file")


def read_packing(path):
    """(particles, seed, attrs) of a packing file written by :func:`dem.packing.save_packing`."""
    from pathlib import Path

    from dem.packing import load_packing

    if not Path(path).is_file():
        raise ConfigError(f"--packing {str(path)!r}: no such file")
    pk = load_packing(path)
    seed = pk.params.get("seed", pk.stats.get("seed"))
    return pk, (int(seed) if seed is not None else -1)


def run(args):
    """Run the CTT of ``args``; returns (CTTResult, seed, packing)."""
    from dem.experiments.ctt import constrained_tensile_test

    pk, seed = read_packing(args.packing)
    p = pk.particles
    if args.thickness is not None:
        if not (args.thickness > 0 and math.isfinite(args.thickness)):
            raise ConfigError(f"--thickness = {args.thickness!r} m; it must be > 0")
        p.thickness = float(args.thickness)
    res = constrained_tensile_test(p, args.e_cmod, args.k_ratio, sigma_yy=args.sigma_yy, solver=args.solver,
                                   plane=args.plane, bond_gap=args.bond_gap, band=args.band,
                                   equilibrium_ratio=args.equilibrium_ratio)
    return res, seed, pk


def to_dataset(res, seed, config, command=None):
    import xarray as xr

    from dem.provenance import provenance

    def var(v, units, long_name):
        return ((), float(v), {"units": units, "long_name": long_name})

    ds = xr.Dataset(
        {
            "E": var(res.E, "Pa", f"Young's modulus of the material ({res.plane} convention, eq 3.9-3.10)"),
            "nu": var(res.nu, "1", f"Poisson's ratio of the material ({res.plane} convention, eq 3.9-3.10)"),
            "E_star": var(res.E_star, "Pa", "2D modulus E* = sigma_yy / eps_yy * (1 - nu*^2) (eq 3.10)"),
            "nu_star": var(res.nu_star, "1", "2D Poisson's ratio nu* = sigma_xx / sigma_yy (eq 3.10)"),
            "sigma_xx": var(res.sigma_xx, "Pa", "horizontal stress on the right boundary (tension > 0)"),
            "sigma_xx_left": var(res.sigma_xx_left, "Pa", "horizontal stress on the left boundary"),
            "sigma_yy": var(res.sigma_yy, "Pa", "imposed vertical stress (top platen)"),
            "sigma_yy_bottom": var(res.sigma_yy_bottom, "Pa", "vertical stress on the bottom boundary"),
            "eps_yy": var(res.eps_yy, "1", "vertical strain Delta L / L"),
            "eps_xx": var(0.0, "1", "horizontal strain (held at zero by the lateral boundaries)"),
        },
        attrs={
            "title": "Constrained tensile test (thesis Section 3.4.1, Figure 3.4)",
            "e_cmod": res.e_cmod, "e_cmod_units": "Pa", "k_ratio": res.k_ratio,
            "n_particles": res.n_particles, "n_contacts": res.n_contacts,
            "mean_coordination": res.mean_coordination, "plane": res.plane, "solver": res.solver,
            "thickness": res.thickness, "length_x": res.length_x, "length_y": res.length_y,
            "boundary_conditions": "left/right u_x = 0; bottom u_y = 0; top rigid platen (common u_y) loaded "
                                   "to sigma_yy; u_x, u_y, rotation otherwise free (dem.experiments.ctt)",
        },
    )
    ds.attrs.update(provenance(config, seed, command))
    return ds


def main(args) -> int:
    from dem.io import write_netcdf

    res, seed, _ = run(args)
    config = {k: getattr(args, k) for k in ("packing", "e_cmod", "k_ratio", "sigma_yy", "solver", "plane",
                                            "thickness", "bond_gap", "band", "equilibrium_ratio")}
    write_netcdf(to_dataset(res, seed, config), args.out)
    print(f"wrote {args.out}: E = {res.E:.6g} Pa, nu = {res.nu:.6g} ({res.plane}), {res.n_particles} particles, "
          f"{res.n_contacts} bonds, {res.solver} solve {res.wall_time_s:.2f} s", file=sys.stderr)
    return 0
