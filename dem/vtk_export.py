"""ParaView output of a run's saved states (:mod:`dem.states`): VTK XML files written with meshio.

For each saved state k, two unstructured grids on the same points (the particle centres at z = 0 [m]):

- ``particles_{k:04d}.vtu``: one vertex cell per particle; point data ``radius`` [m], ``displacement``
  (x - x0, y - y0, 0) [m] since the start of the run, ``rotation`` theta - theta0 [rad, counter-clockwise],
  ``material`` (particle material id);
- ``contacts_{k:04d}.vtu``: one line cell (i, j) per contact of the state; cell data ``law`` (id of
  :mod:`dem.laws`: 0 linear, 1 bond, 2 cohesive, 3 l2r, 4 bar), ``material`` (contact material id),
  ``normal_force`` fn [N] (> 0 tension), ``shear_force`` fs [N], ``damage`` D [-], ``broken`` (1: a broken
  bond or cohesive contact; the crack).

Both carry field data ``step``, ``time`` [s], ``is_peak``, ``is_end``, ``seed`` and ``provenance_json``
(the UTF-8 bytes of the run's provenance as JSON: config, seed, versions, git commit). ``particles.pvd`` and
``contacts.pvd`` collect them by time (the state's simulated time [s]); ``provenance.json`` beside them holds
the run's provenance, the exporter's and the list of states. A quasi-static run has no time (its states' time
is NaN): its collections are ordered by the states' step, the event index. Every file is written to a temporary name and
renamed (:func:`dem.io.atomic_path`); the same run gives the same bytes.
"""
from __future__ import annotations

import json
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from dem.io import atomic_path, write_json
from dem.states import States

#: the run's provenance attributes copied into the exported files (dem.provenance)
PROVENANCE_KEYS = ("dem_version", "git_commit", "package_versions", "config", "command", "numba_num_threads",
                   "seed")


def _mesh(states: States, k: int, kind: str):
    import meshio

    s = states.states[k]
    points = np.column_stack([s.x, s.y, np.zeros_like(s.x)])
    if kind == "particles":
        disp = np.column_stack([s.x - states.x0, s.y - states.y0, np.zeros_like(s.x)])
        return meshio.Mesh(points, [("vertex", np.arange(s.x.size, dtype=np.int64).reshape(-1, 1))],
                           point_data={"radius": np.asarray(states.r, np.float64), "displacement": disp,
                                       "rotation": s.theta - states.theta0,
                                       "material": np.asarray(states.material, np.int16)})
    c = s.contacts
    cells = np.column_stack([c["i"], c["j"]]).astype(np.int64).reshape(-1, 2)
    data = {"law": c["law"].astype(np.int8), "material": c["material"].astype(np.int16),
            "normal_force": c["fn"].astype(np.float64), "shear_force": c["fs"].astype(np.float64),
            "damage": c["damage"].astype(np.float64), "broken": c["broken"].astype(np.int8)}
    return meshio.Mesh(points, [("line", cells)], cell_data={k_: [v] for k_, v in data.items()})


_VTK_TYPES = {np.dtype(np.int8): "Int8", np.dtype(np.uint8): "UInt8", np.dtype(np.int64): "Int64",
              np.dtype(np.float64): "Float64"}


def _with_field_data(path: Path, field: dict):
    """Insert ``field`` as the grid's FieldData (ascii arrays) into the VTU file that meshio wrote at ``path``
    (meshio 5.3 reads FieldData but does not write it)."""
    arrays = []
    for name, v in field.items():
        v = np.asarray(v).ravel()
        text = " ".join(repr(float(a)) if v.dtype.kind == "f" else str(int(a)) for a in v)
        arrays.append(f'<DataArray type="{_VTK_TYPES[v.dtype]}" Name="{name}" NumberOfTuples="{v.size}" '
                      f'format="ascii">{text}</DataArray>')
    xml = path.read_text()
    tag = "<UnstructuredGrid>"
    if xml.count(tag) != 1:
        raise RuntimeError(f"{path}: the VTU file has no single {tag} (a meshio other than 5.3?); cannot add "
                           "the field data")
    path.write_text(xml.replace(tag, tag + "\n<FieldData>\n" + "\n".join(arrays) + "\n</FieldData>"))


def _pvd(entries, comment: str) -> str:
    """A ParaView collection: entries (time [s], file name)."""
    comment = comment.replace("--", "- -")
    lines = ['<?xml version="1.0"?>', f"<!-- {comment} -->",
             '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">', "  <Collection>"]
    lines += [f'    <DataSet timestep="{t!r}" group="" part="0" file={quoteattr(name)}/>' for t, name in entries]
    lines += ["  </Collection>", "</VTKFile>", ""]
    return "\n".join(lines)


def export(states: States, run_attrs: dict, outdir, run_name: str = "run", exporter: dict | None = None) -> list:
    """Write the VTU files, the two .pvd collections and provenance.json of ``states`` into ``outdir``.

    run_attrs: the run file's attributes (its provenance is copied); run_name: the run file's name (in the
    comments); exporter: the exporter's own provenance (dem.provenance). Returns the paths written."""
    import meshio

    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    prov = {k: (v.item() if isinstance(v, np.generic) else v) for k, v in run_attrs.items() if k in PROVENANCE_KEYS}
    prov_bytes = np.frombuffer(json.dumps(prov, sort_keys=True).encode(), np.uint8)
    seed = int(prov.get("seed", -1))
    timeless = any(not np.isfinite(s.time) for s in states.states)  # a quasi-static run: its steps are events
    written, entries = [], {"particles": [], "contacts": []}
    for k, s in enumerate(states.states):
        field = {"step": np.array([s.step], np.int64), "time": np.array([s.time]),
                 "is_peak": np.array([int(states.peak[k])], np.int8), "is_end": np.array([int(states.end[k])], np.int8),
                 "seed": np.array([seed], np.int64), "provenance_json": prov_bytes}
        for kind in entries:
            name = f"{kind}_{k:04d}.vtu"
            with atomic_path(out / name) as tmp:
                meshio.write(tmp, _mesh(states, k, kind), file_format="vtu")
                _with_field_data(tmp, field)
            entries[kind].append((float(s.step) if timeless else s.time, name))
            written.append(out / name)
    comment = (f"dem export-vtk of {run_name}: seed {seed}, git commit {prov.get('git_commit', 'unknown')}, "
               f"dem {prov.get('dem_version', '?')}, meshio {meshio.__version__}; provenance.json beside this file")
    for kind, ent in entries.items():
        with atomic_path(out / f"{kind}.pvd") as tmp:
            tmp.write_text(_pvd(ent, comment))
        written.append(out / f"{kind}.pvd")
    listing = [{"index": k, "step": s.step, "time": s.time, "record": s.record, "is_peak": bool(states.peak[k]),
                "is_end": bool(states.end[k]), "n_particles": int(s.x.size), "n_contacts": int(s.contacts["i"].size),
                "n_broken": int(np.count_nonzero(s.contacts["broken"]))} for k, s in enumerate(states.states)]
    doc = {"run": run_name, "run_provenance": prov, "exporter": {**(exporter or {}), "meshio": meshio.__version__},
           "states": listing}
    write_json(out / "provenance.json", doc)
    written.append(out / "provenance.json")
    return written
