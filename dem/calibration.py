"""Calibration closure: material properties (E, nu, Sigma^t, G_IC) -> contact parameters (E_cmod, k_ratio,
sigma, G_c).

Elastic part, (E, nu) -> (E_cmod, k_ratio): :func:`calibrate`. Strength part, (Sigma^t, G_IC) -> (sigma, G_c):
:func:`calibrate_strength`, from the ratios the AC calibration of thesis 4.4.2.1 measures. Both:
:func:`calibrate_material`.


Inverts the elastic fit of thesis eq 3.11-3.12, ``nu = a ln(k_ratio) + b`` and
``E = (c ln(k_ratio) + d) E_cmod``: ``k_ratio = exp((nu - b) / a)``, then
``E_cmod = E / (c ln(k_ratio) + d)``. By default the coefficients are this repository's own fit
(``results/elastic/fit.json``, written by ``python -m dem elastic-fit``); ``thesis=True`` uses the thesis's
(0.1645, 0.0913, -0.1793, 0.807).

Reach: the fit is trusted on the k_ratio range it was fitted on (the thesis's: 1 to 4.5), extended by
``max_extrapolation`` (default 5 %) at each end; a target nu outside that reach is refused with a
:class:`~dem.errors.ConfigError` naming the nu range that is reachable. Within the extension the result
is marked ``extrapolated``. nu and E are in the plane convention of the fit (``plane``, default the 2D /
plane-stress moduli, see :mod:`dem.experiments.ctt`). A nu outside -1 < nu < 0.5 is refused before the fit is
read. Where the fit holds several seeds (``per_seed``), the result carries the seed spread (std, ddof = 1) of
the nu and E the fit predicts at the calibrated contact parameters: the fit's error at that point.

Strength part. ``python -m dem wst-cohesive-calibrate`` (``results/wst_cohesive/ac_contact.json``) measures
Sigma^t / sigma_n (a DTT) and G_IC / G_c (a WST) at reference contact values (sigma_ref, G_c,ref) with the AC's
(E_cmod, k_ratio); the target's contact values follow by proportion. Small strains make the ratios functions
of k_ratio and of the contact brittleness ``E_cmod G_c / sigma^2`` [m] alone (at a fixed packing): a target
whose brittleness equals the reference's gets exactly the measured ratios. The campaign itself applies them
at its own target (``target_Sigma_t``, ``target_G_IC`` of the same file, the AC of Chapters 4 and 5): the
reach is the brittleness span from the reference to that target, widened by a factor ``ac_reach`` (default
2, a choice) at each end; a target outside it is refused with the range of Sigma^t that is reachable at the
target's E and G_IC. One behaviour for both parts: refused beyond the reach, never silently extrapolated.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path

from dem.analysis.elastic import THESIS, THESIS_K_RATIO_RANGE, evaluate
from dem.errors import ConfigError

DEFAULT_MAX_EXTRAPOLATION = 0.05
#: allowed factor beyond the contact brittleness span E_cmod G_c / sigma^2 of the AC calibration
DEFAULT_AC_REACH = 2.0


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
    nu_spread: float | None = None
    E_spread: float | None = None

    def to_dict(self):
        d = asdict(self)
        d["k_ratio_range"] = list(self.k_ratio_range)
        d["nu_range"] = list(self.nu_range)
        return d


def load_fit(path) -> dict:
    """The coefficients of a fit.json written by ``python -m dem elastic-fit``."""
    from dem.io import read_json

    return read_json(path, "fit file (python -m dem elastic-fit)", ("nu_a", "nu_b", "e_c", "e_d"))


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
    if not (isinstance(nu, (int, float)) and math.isfinite(nu) and -1.0 < nu < 0.5):
        raise ConfigError(f"nu = {nu!r}; the target Poisson's ratio must lie in -1 < nu < 0.5 (isotropic "
                          "material)")
    if not (max_extrapolation >= 0 and math.isfinite(max_extrapolation)):
        raise ConfigError(f"max_extrapolation = {max_extrapolation!r}; it must be >= 0")
    if thesis:
        co = dict(THESIS)
        kmin, kmax = THESIS_K_RATIO_RANGE
        source, plane = "thesis eq 3.11-3.12", "as printed in the thesis"
        per_seed = {}
    else:
        d = load_fit(fit) if isinstance(fit, (str, Path)) else dict(fit)
        co = {k: float(d[k]) for k in ("nu_a", "nu_b", "e_c", "e_d")}
        kmin = float(d.get("k_ratio_min", THESIS_K_RATIO_RANGE[0]))
        kmax = float(d.get("k_ratio_max", THESIS_K_RATIO_RANGE[1]))
        source = str(fit) if isinstance(fit, (str, Path)) else "fit dict"
        plane = str(d.get("plane", "stress"))
        per_seed = d.get("per_seed") or {}
    a, b = co["nu_a"], co["nu_b"]
    if not a > 0:
        raise ConfigError(f"fit coefficient nu_a = {a!r} <= 0: nu does not grow with k_ratio, cannot invert")
    lo, hi = kmin / (1.0 + max_extrapolation), kmax * (1.0 + max_extrapolation)
    nu_lo, nu_hi = (float(evaluate(co, k)[0]) for k in (lo, hi))
    k_ratio = math.exp((nu - b) / a)  # eq 3.11 inverted
    if not lo <= k_ratio <= hi:
        raise ConfigError(
            f"nu = {nu!r} is outside the reach of the fit ({source}): it needs k_ratio = {k_ratio:.4g}, but the "
            f"fit covers k_ratio {kmin:g} to {kmax:g} (+/- {100 * max_extrapolation:g} %), i.e. "
            f"{nu_lo:.4f} <= nu <= {nu_hi:.4f}")
    ratio = float(evaluate(co, k_ratio)[1])
    if not ratio > 0:
        raise ConfigError(f"the fit gives E / E_cmod = {ratio!r} <= 0 at k_ratio = {k_ratio:.4g}")
    e_cmod = E / ratio
    nu_spread, e_spread = _seed_spread(per_seed, k_ratio, e_cmod)
    return Calibration(e_cmod=e_cmod, k_ratio=k_ratio, E=float(E), nu=float(nu), source=source,
                       coefficients=co, k_ratio_range=(kmin, kmax), nu_range=(nu_lo, nu_hi),
                       extrapolated=not kmin <= k_ratio <= kmax, plane=plane, nu_spread=nu_spread,
                       E_spread=e_spread)


def _seed_spread(per_seed, k_ratio, e_cmod):
    """Std (ddof = 1) over the fit's seeds of the nu [-] and E [Pa] each seed's fit gives at (e_cmod, k_ratio)."""
    if len(per_seed) < 2:
        return None, None
    fits = [evaluate({k: float(p[k]) for k in ("nu_a", "nu_b", "e_c", "e_d")}, k_ratio) for p in per_seed.values()]
    nus = [float(nu) for nu, _ in fits]
    es = [float(ratio) * e_cmod for _, ratio in fits]

    def std(v):
        m = sum(v) / len(v)
        return math.sqrt(sum((a - m) ** 2 for a in v) / (len(v) - 1))

    return std(nus), std(es)


# ------------------------------------------------------------------------------------------------ strength
_AC_KEYS = ("Sigma_t_over_sigma_n", "GIC_over_Gc", "reference_sigma", "reference_G_c", "e_cmod", "k_ratio")


def load_ac(path) -> dict:
    """The measured ratios of an ac_contact.json written by ``python -m dem wst-cohesive-calibrate``."""
    from dem.io import read_json

    return read_json(path, "AC calibration file (python -m dem wst-cohesive-calibrate, or snakemake "
                     "results/wst_cohesive/ac_contact.json)", _AC_KEYS, positive=True)


def brittleness(e_cmod, g_c, sigma) -> float:
    """Contact brittleness E_cmod G_c / sigma^2 [m] (Pa, N/m, Pa): with k_ratio, what the AC ratios depend on."""
    return e_cmod * g_c / sigma**2


def _check_strength(tensile_strength, G_IC):
    for key, v, unit in (("tensile_strength", tensile_strength, "Pa"), ("G_IC", G_IC, "N/m")):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise ConfigError(f"{key} = {v!r} {unit}; it must be a finite number > 0")


def calibrate_strength(cal: Calibration, tensile_strength, G_IC, ac, *, ac_reach=DEFAULT_AC_REACH,
                       source=None) -> dict:
    """Contact strength sigma_n = sigma_s [Pa] and energy G_c [N/m] for a target Sigma^t [Pa] and G_IC [N/m].

    cal: the elastic part (:func:`calibrate`) of the same target; ac: the dict of :func:`load_ac` (or the
    path of ac_contact.json); ac_reach: allowed factor beyond the span of contact brittleness
    (:func:`brittleness`) from the calibration's reference to its own target.
    """
    _check_strength(tensile_strength, G_IC)
    if not (isinstance(ac_reach, (int, float)) and ac_reach >= 1 and math.isfinite(ac_reach)):
        raise ConfigError(f"ac_reach = {ac_reach!r}; the brittleness factor must be >= 1")
    if isinstance(ac, (str, Path)):
        source = source or str(ac)
        ac = load_ac(ac)
    source = source or "AC calibration dict"
    r_s, r_g = float(ac["Sigma_t_over_sigma_n"]), float(ac["GIC_over_Gc"])
    sigma, g_c = tensile_strength / r_s, G_IC / r_g
    b_ref = brittleness(float(ac["e_cmod"]), float(ac["reference_G_c"]), float(ac["reference_sigma"]))
    b_span = [b_ref, b_ref]
    if all(isinstance(ac.get(k), (int, float)) and ac[k] > 0 for k in ("target_Sigma_t", "target_G_IC")):
        b_own = brittleness(float(ac["e_cmod"]), float(ac["target_G_IC"]) / r_g, float(ac["target_Sigma_t"]) / r_s)
        b_span = [min(b_ref, b_own), max(b_ref, b_own)]
    b_lo, b_hi = b_span[0] / ac_reach, b_span[1] * ac_reach
    b = brittleness(cal.e_cmod, g_c, sigma)
    # b scales as 1 / Sigma^t^2 at fixed E and G_IC: the reachable Sigma^t band
    s_lo, s_hi = tensile_strength * math.sqrt(b / b_hi), tensile_strength * math.sqrt(b / b_lo)
    if not b_lo <= b <= b_hi:
        raise ConfigError(
            f"tensile_strength = {tensile_strength!r} Pa is outside the reach of the AC calibration ({source}): "
            f"with E = {cal.E:g} Pa and G_IC = {G_IC:g} N/m it gives the contact brittleness E_cmod G_c/sigma^2 "
            f"= {b:.4g} m; the ratios were measured at {b_ref:.4g} m and applied over {b_span[0]:.4g} to "
            f"{b_span[1]:.4g} m, reach {b_lo:.4g} to {b_hi:.4g} m (a factor {ac_reach:g} beyond), i.e. "
            f"{s_lo:.4g} <= tensile_strength <= {s_hi:.4g} Pa at this E and G_IC")
    return {"sigma_n": sigma, "sigma_s": sigma, "g_c": g_c, "tensile_strength": float(tensile_strength),
            "G_IC": float(G_IC), "Sigma_t_over_sigma_n": r_s, "GIC_over_Gc": r_g, "ac_source": source,
            "brittleness": b, "brittleness_reference": b_ref, "brittleness_span": b_span,
            "brittleness_reach": [b_lo, b_hi], "ac_reach": float(ac_reach),
            "tensile_strength_range": [s_lo, s_hi], "ac_k_ratio": float(ac["k_ratio"]),
            "energy_width": str(ac.get("energy_width", "radius"))}


def calibrate_material(E, nu, tensile_strength, G_IC, fit=None, ac=None, *, thesis=False,
                       max_extrapolation=DEFAULT_MAX_EXTRAPOLATION, ac_reach=DEFAULT_AC_REACH) -> dict:
    """All four contact parameters of a material (E [Pa], nu, Sigma^t [Pa], G_IC [N/m]).

    The keys e_cmod, k_ratio, sigma_n, sigma_s, g_c, energy_width are those ``python -m dem wst-cohesive
    --ac-contact`` reads; the rest records the ratios, the sources and the reaches.
    """
    _check_strength(tensile_strength, G_IC)
    if ac is None:
        raise ConfigError("no AC calibration given: pass ac=<ac_contact.json or dict> "
                          "(python -m dem wst-cohesive-calibrate)")
    cal = calibrate(E, nu, fit, thesis=thesis, max_extrapolation=max_extrapolation)
    return {**cal.to_dict(), **calibrate_strength(cal, tensile_strength, G_IC, ac, ac_reach=ac_reach)}
