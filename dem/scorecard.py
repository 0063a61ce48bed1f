"""Reproduction scorecard: the thesis's numbers (config/reference.yaml) against ours (metrics JSON files).

``python -m dem scorecard --reference config/reference.yaml --out-csv results/scorecard.csv
--out-md results/scorecard.md METRICS.json [METRICS.json ...]``

Each metrics file is a flat JSON object, scorecard row id -> number (null when a campaign could not compute
it). Each row's tolerance has a kind:

- ``absolute``: PASS when |ours - thesis| <= value
- ``relative``: PASS when |ours - thesis| <= value * |thesis|
- ``min``: PASS when ours >= value;  ``max``: PASS when ours <= value
- ``range``: PASS when low <= ours <= high

A row whose id no metrics file holds (or holds as null) is MISSING; a non-finite value is a FAIL.
"""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

from dem.config import read_yaml
from dem.errors import ConfigError
from dem import io
from dem.io import atomic_path

COLUMNS = ("id", "quantity", "unit", "thesis", "ours", "tolerance", "status", "section")
KINDS = ("absolute", "relative", "min", "max", "range")
ROW_KEYS = ("id", "quantity", "thesis", "unit", "tolerance", "section", "why")
PASS, FAIL, MISSING = "PASS", "FAIL", "MISSING"


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def check_row(row, where="row") -> dict:
    """Validate one reference row; ConfigError names the key, the value and what is allowed."""
    if not isinstance(row, dict):
        raise ConfigError(f"{where} must be a mapping with keys {', '.join(ROW_KEYS)}, got {row!r}")
    unknown = sorted(set(row) - set(ROW_KEYS))
    if unknown:
        raise ConfigError(f"unknown key {where}.{unknown[0]}; allowed keys: {', '.join(ROW_KEYS)}")
    for k in ROW_KEYS:
        if k not in row:
            raise ConfigError(f"missing key {where}.{k} (row id {row.get('id', '?')!r})")
    for k in ("id", "quantity", "unit", "section", "why"):
        if not isinstance(row[k], str) or not row[k].strip():
            raise ConfigError(f"{where}.{k} = {row[k]!r}; must be a non-empty text")
    if not (_is_number(row["thesis"]) or isinstance(row["thesis"], str)):
        raise ConfigError(f"{where}.thesis = {row['thesis']!r}; must be a number or a text")
    tol = row["tolerance"]
    tw = f"{where}.tolerance"
    if not isinstance(tol, dict) or tol.get("kind") not in KINDS:
        kind = tol.get("kind") if isinstance(tol, dict) else tol
        raise ConfigError(f"{tw}.kind = {kind!r}; must be one of {', '.join(KINDS)}")
    need = ("low", "high") if tol["kind"] == "range" else ("value",)
    extra = sorted(set(tol) - set(need) - {"kind"})
    if extra:
        raise ConfigError(f"unknown key {tw}.{extra[0]} for kind {tol['kind']}; allowed: kind, {', '.join(need)}")
    for k in need:
        if not _is_number(tol.get(k)) or not math.isfinite(tol[k]):
            raise ConfigError(f"{tw}.{k} = {tol.get(k)!r}; must be a finite number (write 1.0e+9, not 1e9)")
    if tol["kind"] in ("absolute", "relative"):
        if not tol["value"] >= 0:
            raise ConfigError(f"{tw}.value = {tol['value']!r}; must be >= 0 for kind {tol['kind']}")
        if not _is_number(row["thesis"]):
            raise ConfigError(f"{where}.thesis = {row['thesis']!r}; kind {tol['kind']} needs a numeric thesis "
                              f"value (use kind min, max or range for a claim in words)")
    if tol["kind"] == "range" and not tol["low"] <= tol["high"]:
        raise ConfigError(f"{tw}: low = {tol['low']!r} must be <= high = {tol['high']!r}")
    return row


def parse_reference(doc, source="reference") -> list[dict]:
    """The validated rows of a reference document ({'rows': [...]}); ids must be unique."""
    if not isinstance(doc, dict) or set(doc) != {"rows"} or not isinstance(doc["rows"], list):
        raise ConfigError(f"{source} must hold exactly one key, rows: a list of rows")
    rows, seen = [], {}
    for i, row in enumerate(doc["rows"]):
        check_row(row, f"rows[{i}]")
        if row["id"] in seen:
            raise ConfigError(f"rows[{i}].id = {row['id']!r} repeats rows[{seen[row['id']]}].id; ids must be unique")
        seen[row["id"]] = i
        rows.append(row)
    return rows


def load_reference(path) -> list[dict]:
    return parse_reference(read_yaml(path), str(path))


def load_metrics(paths) -> dict:
    """Merge flat metrics files; the same id in two files is an error (naming both)."""
    merged, origin = {}, {}
    for path in paths:
        try:
            with open(path) as f:
                data = json.load(f)
        except OSError as e:
            raise ConfigError(f"cannot read metrics file {path}: {e.strerror}") from None
        except json.JSONDecodeError as e:
            raise ConfigError(f"metrics file {path} is not valid JSON: {e}") from None
        if not isinstance(data, dict):
            raise ConfigError(f"metrics file {path} must hold a flat JSON object (row id -> number)")
        for k, v in data.items():
            if k in merged:
                raise ConfigError(f"metric {k!r} is in both {origin[k]} and {path}; each id has one source")
            if v is not None and not isinstance(v, (int, float)):
                raise ConfigError(f"metric {k!r} in {path} = {v!r}; must be a number or null")
            merged[k], origin[k] = (None if v is None else float(v)), str(path)
    return merged


def format_number(v) -> str:
    if v is None:
        return ""
    if isinstance(v, str):
        return v
    if isinstance(v, int) and not isinstance(v, bool):
        return str(v)
    return f"{v:.6g}"


def format_tolerance(tol, unit="") -> str:
    u = "" if unit in ("", "1") else f" {unit}"
    k = tol["kind"]
    if k == "absolute":
        return f"+-{format_number(tol['value'])}{u} (absolute)"
    if k == "relative":
        return f"+-{format_number(100.0 * tol['value'])} % (relative)"
    if k == "min":
        return f">= {format_number(tol['value'])}{u}"
    if k == "max":
        return f"<= {format_number(tol['value'])}{u}"
    return f"{format_number(tol['low'])} to {format_number(tol['high'])}{u}"


def status(row, ours) -> str:
    """PASS, FAIL or MISSING for one row and our value (None when no campaign produced it). Pure."""
    if ours is None:
        return MISSING
    ours = float(ours)
    if not math.isfinite(ours):
        return FAIL
    tol = row["tolerance"]
    k = tol["kind"]
    if k == "absolute":
        ok = abs(ours - row["thesis"]) <= tol["value"]
    elif k == "relative":
        ok = abs(ours - row["thesis"]) <= tol["value"] * abs(row["thesis"])
    elif k == "min":
        ok = ours >= tol["value"]
    elif k == "max":
        ok = ours <= tol["value"]
    else:
        ok = tol["low"] <= ours <= tol["high"]
    return PASS if ok else FAIL


def evaluate_row(row, metrics) -> dict:
    """One scorecard line (the CSV columns, as text except ``ours``) of a reference row. Pure."""
    ours = metrics.get(row["id"])
    return {
        "id": row["id"],
        "quantity": row["quantity"],
        "unit": row["unit"],
        "thesis": format_number(row["thesis"]),
        "ours": ours,
        "tolerance": format_tolerance(row["tolerance"], row["unit"]),
        "status": status(row, ours),
        "section": row["section"],
    }


def evaluate(rows, metrics) -> list[dict]:
    return [evaluate_row(r, metrics) for r in rows]


def summary(results) -> dict:
    counts = {PASS: 0, FAIL: 0, MISSING: 0}
    for r in results:
        counts[r["status"]] += 1
    counts["total"] = len(results)
    return counts


def summary_line(results) -> str:
    c = summary(results)
    return f"{c[PASS]} PASS, {c[FAIL]} FAIL, {c[MISSING]} MISSING of {c['total']} thesis numbers"


def write_csv(results, out):
    io.write_csv(out, COLUMNS, ({**r, "ours": format_number(r["ours"])} for r in results))


def _md_cell(text) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def write_markdown(results, out, *, extra_metrics=(), sources=()):
    lines = ["# Reproduction scorecard", "", f"**{summary_line(results)}**", ""]
    if sources:
        lines += ["Metrics from: " + ", ".join(f"`{s}`" for s in sources), ""]
    lines += ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for r in results:
        cells = {**r, "ours": format_number(r["ours"]), "status": f"**{r['status']}**"
                 if r["status"] == FAIL else r["status"]}
        lines.append("| " + " | ".join(_md_cell(cells[c]) for c in COLUMNS) + " |")
    if extra_metrics:
        lines += ["", "Metrics without a reference row (not scored): " + ", ".join(f"`{m}`" for m in extra_metrics)]
    with atomic_path(out) as tmp:
        Path(tmp).write_text("\n".join(lines) + "\n")


def add_arguments(parser):
    parser.add_argument("metrics", nargs="*", metavar="METRICS.json",
                        help="flat JSON objects, scorecard row id -> number (none: every row is MISSING)")
    parser.add_argument("--reference", required=True, help="YAML list of thesis numbers (config/reference.yaml)")
    parser.add_argument("--out-csv", required=True, help="scorecard table (CSV)")
    parser.add_argument("--out-md", required=True, help="scorecard table with a summary line (Markdown)")


def main(args) -> int:
    rows = load_reference(args.reference)
    metrics = load_metrics(args.metrics)
    results = evaluate(rows, metrics)
    known = {r["id"] for r in rows}
    extra = sorted(k for k in metrics if k not in known)
    for k in extra:
        print(f"warning: metric {k!r} has no row in {args.reference}; not scored", file=sys.stderr)
    write_csv(results, args.out_csv)
    write_markdown(results, args.out_md, extra_metrics=extra, sources=[str(p) for p in args.metrics])
    print(summary_line(results))
    return 0
