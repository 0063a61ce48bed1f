"""Provenance attached to every output: config values, seed, package versions, git commit, command."""
from __future__ import annotations

import datetime as _dt
import json
import os
import subprocess
import sys
from importlib import metadata
from pathlib import Path

import dem

_PACKAGES = ("numpy", "numba", "scipy", "h5py", "xarray", "h5netcdf", "matplotlib")


def git_commit() -> str:
    """The commit of the working tree holding this package (with '-dirty' if modified), or 'unknown'."""
    root = Path(__file__).resolve().parent.parent
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                                text=True, timeout=10).stdout.strip()
        if not commit:
            return "unknown"
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no",
                                "--", "dem"], capture_output=True, text=True, timeout=10).stdout.strip()
        return commit + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def package_versions() -> dict:
    out = {"python": sys.version.split()[0], "dem": dem.__version__}
    for name in _PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "absent"
    return out


def provenance(config: dict | None = None, seed=None, command: str | None = None) -> dict:
    """Flat dict of string/number attributes, safe for HDF5 and netCDF attributes.

    The timestamp is deliberately absent so that the same seed and config give bit-identical files;
    the command line and versions are recorded instead.
    """
    attrs = {
        "dem_version": dem.__version__,
        "git_commit": git_commit(),
        "package_versions": json.dumps(package_versions(), sort_keys=True),
        "config": json.dumps(config if config is not None else {}, sort_keys=True, default=_jsonable),
        "command": command if command is not None else " ".join([Path(sys.argv[0]).name] + sys.argv[1:]),
        "numba_num_threads": os.environ.get("NUMBA_NUM_THREADS", "default"),
    }
    if seed is not None:
        attrs["seed"] = int(seed)
    return attrs


def _jsonable(v):
    try:
        import numpy as np
        if isinstance(v, np.generic):
            return v.item()
        if isinstance(v, np.ndarray):
            return v.tolist()
    except ImportError:  # pragma: no cover
        pass
    if isinstance(v, Path):
        return str(v)
    if isinstance(v, (_dt.date, _dt.datetime)):
        return v.isoformat()
    raise TypeError(f"cannot store {type(v).__name__} in provenance")
