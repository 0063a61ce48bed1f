"""Workflow configuration: load, merge and validate against workflow/schemas/config.schema.yaml.

Used by the Snakefile (before any job runs) and by any command that reads a config file. A bad value raises
:class:`dem.errors.ConfigError` whose message names the key path, the value (with its unit) and what is
allowed, e.g. ``elastic.e_cmod_sweep.e_cmod[2] = 10 Pa; must be >= 1e+06 Pa (contact modulus E_cmod)``.
"""
from __future__ import annotations

import copy
from pathlib import Path

import yaml

from dem.errors import ConfigError

#: the schema of a source checkout (the workflow passes its own copy explicitly)
DEFAULT_SCHEMA = Path(__file__).resolve().parent.parent / "workflow" / "schemas" / "config.schema.yaml"


def key_path(parts) -> str:
    """('elastic', 'seeds', 0) -> 'elastic.seeds[0]'."""
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "<top level>"


def deep_merge(base: dict, overlay: dict) -> dict:
    """Snakemake's --configfile semantics: mappings merge recursively, anything else is replaced."""
    out = copy.deepcopy(base)
    for k, v in overlay.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = deep_merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def read_yaml(path) -> dict:
    path = Path(path)
    try:
        with open(path) as f:
            data = yaml.safe_load(f)
    except OSError as e:
        raise ConfigError(f"cannot read config file {path}: {e.strerror}") from None
    except yaml.YAMLError as e:
        raise ConfigError(f"{path} is not valid YAML: {e}") from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path} must hold a mapping of keys, got {type(data).__name__}")
    return data


def load_schema(schema=None) -> dict:
    """The config schema: ``schema`` (a path), else the source checkout's :data:`DEFAULT_SCHEMA`."""
    if schema is None and not DEFAULT_SCHEMA.is_file():
        raise ConfigError(f"no config schema given and none at {DEFAULT_SCHEMA} (the package is not in a source "
                          f"checkout): pass schema=<repository>/workflow/schemas/config.schema.yaml")
    return read_yaml(schema or DEFAULT_SCHEMA)


def _unit(schema: dict) -> str:
    u = schema.get("unit")
    return f" {u}" if u else ""


def _describe(schema: dict) -> str:
    d = schema.get("description")
    return f" [{d}]" if d else ""


def _message(err) -> str:
    """One actionable line for one jsonschema ValidationError."""
    path = key_path(err.absolute_path)
    v, lim, s = err.instance, err.validator_value, err.schema
    unit, what = _unit(s), _describe(s)
    kind = err.validator
    if kind in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        op = {"minimum": ">=", "maximum": "<=", "exclusiveMinimum": ">", "exclusiveMaximum": "<"}[kind]
        # state the whole allowed range when the schema gives both bounds
        lo = s.get("minimum", s.get("exclusiveMinimum"))
        hi = s.get("maximum", s.get("exclusiveMaximum"))
        lo_op = ">=" if "minimum" in s else ">"
        hi_op = "<=" if "maximum" in s else "<"
        if lo is not None and hi is not None:
            allowed = f"{lo_op} {lo:g}{unit} and {hi_op} {hi:g}{unit}"
        else:
            allowed = f"{op} {lim:g}{unit}"
        return f"{path} = {v!r}{unit}; must be {allowed}{what}"
    if kind == "type":
        hint = ""
        if isinstance(v, str):
            try:
                float(v)
                hint = ("; PyYAML reads 1e9 and 1.0e9 as text: write 1.0e+9" if "e" in v.lower()
                        else "; it is a number written as text: remove the quotes")
            except ValueError:
                pass
        return f"{path} = {v!r}; must be of type {lim}{what}{hint}"
    if kind == "enum":
        return f"{path} = {v!r}; must be one of {', '.join(map(repr, lim))}{what}"
    if kind == "additionalProperties" and isinstance(v, dict):
        known = sorted(s.get("properties", {}))
        extra = sorted(k for k in v if k not in s.get("properties", {}))
        where = f"{path}." if err.absolute_path else ""
        return (f"unknown key{'s' if len(extra) > 1 else ''} {', '.join(where + k for k in extra)}; "
                f"allowed keys{' of ' + path if err.absolute_path else ''}: {', '.join(known)}")
    if kind == "required":
        missing = [k for k in lim if not isinstance(v, dict) or k not in v]
        where = f"{path}." if err.absolute_path else ""
        return f"missing key {', '.join(where + k for k in missing)}{what}"
    if kind == "minItems":
        return f"{path} has {len(v)} item(s); needs at least {lim}{what}"
    if kind == "uniqueItems":
        return f"{path} = {v!r}; items must be unique{what}"
    if kind == "pattern":
        return f"{path} = {v!r}; must match {lim!r}{what}"
    return f"{path}: {err.message}"


def _semantic_checks(cfg: dict) -> list[str]:
    """Checks across keys that a JSON schema cannot state (run only on a schema-valid config)."""
    errors = []
    for name, p in cfg.get("packings", {}).items():
        r_max = 2.0 * p["rmean"] * p["ratio"] / (1.0 + p["ratio"])
        for side in ("width", "height"):
            if not p[side] > 4.0 * r_max:
                errors.append(f"packings.{name}.{side} = {p[side]!r} m; must exceed four largest radii "
                              f"4*R_max = {4.0 * r_max:.4g} m (rmean {p['rmean']:g} m, ratio {p['ratio']:g})")
    return errors


def check_config(cfg: dict, schema=None) -> dict:
    """Validate a config mapping; return it unchanged or raise ConfigError listing every bad key."""
    import jsonschema

    schema_doc = load_schema(schema) if not isinstance(schema, dict) else schema
    validator_cls = jsonschema.validators.validator_for(schema_doc)
    validator = validator_cls(schema_doc)
    errors = sorted(validator.iter_errors(cfg), key=lambda e: (list(map(str, e.absolute_path)), e.validator))
    lines = [_message(e) for e in errors]
    if not lines:
        lines = _semantic_checks(cfg)
    if lines:
        raise ConfigError("config error: " + "\n  config error: ".join(dict.fromkeys(lines)))
    return cfg


def load_config(path, *overlays, schema=None) -> dict:
    """Read ``path`` (and deep-merge ``overlays`` over it, as Snakemake's --configfile does), validate."""
    cfg = read_yaml(path)
    for o in overlays:
        cfg = deep_merge(cfg, read_yaml(o))
    return check_config(cfg, schema)
