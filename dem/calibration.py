"""Calibration closure: target material properties (E, nu) -> contact parameters (E_cmod, k_ratio).

Inverts the elastic fit of thesis eq 3.11-3.12, ``nu = a ln(k_ratio) + b`` and
``E = (c ln(k_ratio) + d) E_cmod``: ``k_ratio = exp((nu - b) / a)``, then
``E_cmod = E / (c ln(k_ratio) + d)``. By default the coefficients are this repository's own fit
(``results/elastic/fit.json``, written by ``python -m dem elastic-fit``); ``thesis=True`` uses the thesis's
(0.1645, 0.0913, -0.1793, 0.807).

Reach: the fit is trusted on the k_ratio range it was fitted on (the thesis's: 1 to 4.5), extended by
``max_extrapolation`` (default 5 %) at each end; a target nu outside that reach is refused with a
:class:`~dem.errors.ConfigError` naming the nu range that is reachable. Within the extension the result
is marked ``extrapolated``. nu and E are in the plane convention of the fit (``plane``, default the 2D /
plane-stress moduli, see :mod:`dem.experiments.ctt`).
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

from dem.analysis.elastic import THESIS, THESIS_K_RATIO_RANGE
from dem.errors import ConfigError

DEFAULT_MAX_EXTRAPOLATION = 0.05


@dataclass
class Calibration:
    """(E_cmod [Pa], k_ratio [-]) for a target (E [Pa], nu [-]), and where the coefficients came from."""

    e_cmod: float
    k_ratio: float
    E: float
    nu: float
    source: str
    coefficients: dict
    k_ratio_range: tuple
    nu_range: tuple
    extrapolated: bool
    plane: str

    def to_dict(self):
        d = asdict(self)
        d["k_ratio_range"] = list(self.k_ratio_range)
        d["nu_range"] = list(self.nu_range)
        return d


def load_fit(path) -> dict:
    """The coefficients of a fit.json written by ``python -m dem elastic-fit``."""
    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"fit file {str(path)!r}: no such file (run python -m dem elastic-fit)")
    try:
        d = json.loads(p.read_text())
    except json.JSONDecodeError as e:
        raise ConfigError(f"fit file {str(path)!r} is not JSON: {e}") from None
    for k in ("nu_a", "nu_b", "e_c", "e_d"):
        if not isinstance(d.get(k), (int, float)):
            raise ConfigError(f"fit file {str(path)!r}: key {k!r} missing or not a number")
    return d


def calibrate(E, nu, fit=None, *, thesis=False, max_extrapolation=DEFAULT_MAX_EXTRAPOLATION) -> Calibration:
    """Contact parameters for target Young's modulus E [Pa] and Poisson's ratio nu [-].

    fit: a fit dict (keys nu_a, nu_b, e_c, e_d, optionally k_ratio_min, k_ratio_max, plane) or the path
    of fit.json; thesis=True uses the thesis's coefficients instead (fit must then be None).
    max_extrapolation: allowed relative extension of the fitted k_ratio range at each end.
    """
    if thesis and fit is not None:
        raise ConfigError("give either a fit or thesis=True, not both")
    if not thesis and fit is None:
        raise ConfigError("no fit given: pass fit=<fit.json or dict> (python -m dem elastic-fit) or thesis=True")
    if not (isinstance(E, (int, float)) and E > 0 and math.isfinite(E)):
        raise ConfigError(f"E = {E!r} Pa; the target Young's modulus must be > 0")
    if not (isinstance(nu, (int, float)) and math.isfinite(nu)):
        raise ConfigError(f"nu = {nu!r}; the target Poisson's ratio must be a finite number")
    if not (max_extrapolation >= 0 and math.isfinite(max_extrapolation)):
        raise ConfigError(f"max_extrapolation = {max_extrapolation!r}; it must be >= 0")
    if thesis:
        co = dict(THESIS)
        kmin, kmax = THESIS_K_RATIO_RANGE
        source, plane = "thesis eq 3.11-3.12", "as printed in the thesis"
    else:
        d = load_fit(fit) if isinstance(fit, (str, Path)) else dict(fit)
        co = {k: float(d[k]) for k in ("nu_a", "nu_b", "e_c", "e_d")}
        kmin = float(d.get("k_ratio_min", THESIS_K_RATIO_RANGE[0]))
        kmax = float(d.get("k_ratio_max", THESIS_K_RATIO_RANGE[1]))
        source = str(fit) if isinstance(fit, (str, Path)) else "fit dict"
        plane = str(d.get("plane", "stress"))
    a, b, c, dd = co["nu_a"], co["nu_b"], co["e_c"], co["e_d"]
    if not a > 0:
        raise ConfigError(f"fit coefficient nu_a = {a!r} <= 0: nu does not grow with k_ratio, cannot invert")
    lo, hi = kmin / (1.0 + max_extrapolation), kmax * (1.0 + max_extrapolation)
    nu_lo, nu_hi = a * math.log(lo) + b, a * math.log(hi) + b
    k_ratio = math.exp((nu - b) / a)
    if not lo <= k_ratio <= hi:
        raise ConfigError(
            f"nu = {nu!r} is outside the reach of the fit ({source}): it needs k_ratio = {k_ratio:.4g}, but the "
            f"fit covers k_ratio {kmin:g} to {kmax:g} (+/- {100 * max_extrapolation:g} %), i.e. "
            f"{nu_lo:.4f} <= nu <= {nu_hi:.4f}")
    ratio = c * math.log(k_ratio) + dd
    if not ratio > 0:
        raise ConfigError(f"the fit gives E / E_cmod = {ratio!r} <= 0 at k_ratio = {k_ratio:.4g}")
    return Calibration(e_cmod=E / ratio, k_ratio=k_ratio, E=float(E), nu=float(nu), source=source,
                       coefficients=co, k_ratio_range=(kmin, kmax), nu_range=(nu_lo, nu_hi),
                       extrapolated=not kmin <= k_ratio <= kmax, plane=plane)
