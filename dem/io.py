"""Atomic output files with provenance: HDF5 (h5py) for packings, netCDF (h5netcdf) for results.

Nothing is half-written: every writer writes to a temporary name beside the target, then renames.
"""
from __future__ import annotations

import contextlib
import csv
import json
import os
from pathlib import Path

import h5py
import numpy as np


@contextlib.contextmanager
def atomic_path(out):
    """Yield a temporary path beside ``out``; rename it to ``out`` only if the block succeeds."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.{os.getpid()}.tmp")
    try:
        yield tmp
        os.replace(tmp, out)
    finally:
        if tmp.exists():
            tmp.unlink()


def write_csv(out, columns, rows):
    """Write dict rows (keys ``columns``, extra keys ignored) to a CSV file atomically."""
    with atomic_path(out) as tmp:
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(columns), lineterminator="\n", extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)


def _attr(v):
    if isinstance(v, (bool, np.bool_)):
        return int(v)
    if v is None:
        return "none"
    return v


def write_h5(out, arrays: dict, attrs: dict, units: dict | None = None):
    """Write named arrays (datasets) and attributes to an HDF5 file atomically.

    Datasets are written without compression or timestamps so that equal inputs give equal bytes.
    """
    units = units or {}
    with atomic_path(out) as tmp:
        with h5py.File(tmp, "w", track_order=True) as f:
            for k, v in attrs.items():
                f.attrs[k] = _attr(v)
            for k, v in arrays.items():
                d = f.create_dataset(k, data=np.asarray(v), track_times=False)
                if k in units:
                    d.attrs["units"] = units[k]


def read_h5(path):
    """Return (arrays, attrs) of an HDF5 file written by :func:`write_h5`."""
    with h5py.File(path, "r") as f:
        arrays = {k: f[k][()] for k in f.keys()}
        attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
    return arrays, attrs


def write_netcdf(ds, out):
    """Write an xarray Dataset with h5netcdf atomically."""
    with atomic_path(out) as tmp:
        ds.to_netcdf(tmp, engine="h5netcdf")


def _json_clean(v):
    """``v`` with numpy scalars as Python numbers and non-finite floats as None (JSON null)."""
    if isinstance(v, dict):
        return {str(k): _json_clean(x) for k, x in v.items()}
    if isinstance(v, (list, tuple, np.ndarray)):
        return [_json_clean(x) for x in v]
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (float, np.floating)):
        return float(v) if np.isfinite(v) else None
    if isinstance(v, np.integer):
        return int(v)
    return v


def write_json(out, obj):
    """Write ``obj`` as JSON to ``out`` atomically: sorted keys, indent 2, NaN and inf as null (valid JSON)."""
    text = json.dumps(_json_clean(obj), indent=2, sort_keys=True, allow_nan=False) + "\n"
    with atomic_path(out) as tmp:
        Path(tmp).write_text(text)


def read_json(path, what: str, numbers=(), positive=False) -> dict:
    """The JSON object in ``path``; ConfigError naming ``what`` (the option or file the user gave) when the file
    is missing, is not JSON, or lacks one of the keys ``numbers`` as a number (> 0 where ``positive``)."""
    from dem.errors import ConfigError

    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"{what} {str(path)!r}: no such file")
    try:
        d = json.loads(p.read_text())
    except json.JSONDecodeError as e:
        raise ConfigError(f"{what} {str(path)!r} is not JSON: {e}") from None
    for k in numbers:
        v = d.get(k) if isinstance(d, dict) else None
        if not (isinstance(v, (int, float)) and not isinstance(v, bool) and (v > 0 or not positive)):
            raise ConfigError(f"{what} {str(path)!r}: key {k!r} missing or not a {'positive ' if positive else ''}"
                              f"number")
    return d
