"""ParaView output of a run's saved states (docs/paraview.md).

  python -m dem export-vtk RUN.nc --out DIR/

RUN.nc: a run file of ``cracked-plate`` or ``wst-cohesive`` (they save the peak and the end, and every N-th
record with ``--save-states-every N``). Writes DIR/particles_KKKK.vtu, DIR/contacts_KKKK.vtu per state,
DIR/particles.pvd, DIR/contacts.pvd and DIR/provenance.json (dem.vtk_export).
"""
from __future__ import annotations

import sys
from pathlib import Path

from dem.errors import ConfigError


def add_arguments(p):
    p.add_argument("run", help="run netCDF file with saved states (cracked-plate, wst-cohesive)")
    p.add_argument("--out", required=True, help="output directory (created)")


def main(args) -> int:
    import xarray as xr

    from dem import states as st
    from dem.provenance import provenance
    from dem.vtk_export import export

    run = Path(args.run)
    if not run.is_file():
        raise ConfigError(f"run = {args.run!r}: no such file; give a run netCDF file of cracked-plate or wst-cohesive")
    try:
        ds = xr.open_dataset(run, engine="h5netcdf")
    except (OSError, ValueError) as e:
        raise ConfigError(f"run = {args.run!r} is not a netCDF run file ({e})") from None
    with ds:
        states = st.read(ds)
        attrs = dict(ds.attrs)
    written = export(states, attrs, args.out, run_name=run.name,
                     exporter=provenance({"run": str(run), "out": str(args.out)}))
    print(f"export-vtk: {len(states.states)} states of {run.name} -> {args.out} ({len(written)} files)",
          file=sys.stderr)
    return 0
