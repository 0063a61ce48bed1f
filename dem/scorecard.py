"""Reproduction scorecard: the thesis's numbers (config/reference.yaml) against ours (metrics JSON files).

``python -m dem scorecard --reference config/reference.yaml --out-csv results/scorecard.csv
--out-md results/scorecard.md METRICS.json [METRICS.json ...]``

Each metrics file is a flat JSON object, scorecard row id -> a number, null (the campaign could not compute
it) or a seed ensemble ``{"mean": m, "std": s, "n": k}`` (:mod:`dem.ensemble`): the row's value is then the
mean over the campaign's seeds, shown with the seed standard deviation. Each row's tolerance has a kind:

- ``absolute``: PASS when |ours - thesis| <= value
- ``relative``: PASS when |ours - thesis| <= value * |thesis|
- ``min``: PASS when ours >= value;  ``max``: PASS when ours <= value
- ``range``: PASS when low <= ours <= high

A row whose id no metrics file holds (or holds as null) is MISSING; a non-finite value is a FAIL. A row with
an ``info`` text (a number the thesis's own text makes impossible) is INFO: shown with what its tolerance
would say, counted neither as PASS nor as FAIL. Every row also carries a ``converged`` flag from its
campaign's own rate check: ``yes`` when the rate-check metric its ``converged`` key names is within the
key's ``max``, ``no`` when it is not (or was not computed), ``n.a.`` for a rate-independent number (a static
or implicit solve, a closed formula). The flag never changes the status; it tells a converged PASS from an
unconverged one.
"""
from __future__ import annotations

import json
import math
import re
import sys
from pathlib import Path

from dem import io
from dem.config import read_yaml
from dem.ensemble import ENSEMBLE_KEYS, REQUIRED_KEYS
from dem.errors import ConfigError
from dem.io import atomic_path

COLUMNS = ("id", "quantity", "unit", "thesis", "thesis_specimens", "ours", "ours_std", "n_seeds", "tolerance",
           "status", "by_tolerance", "converged", "rate_check", "section", "reason")
MD_COLUMNS = ("id", "thesis", "ours (mean ± std, n seeds)", "unit", "tolerance", "status", "converged", "reason")
KINDS = ("absolute", "relative", "min", "max", "range")
ROW_KEYS = ("id", "quantity", "thesis", "unit", "tolerance", "section", "why", "converged")
OPTIONAL_KEYS = ("thesis_specimens", "reading", "info", "reason", "single")
READING_KEYS = ("sentence", "tested", "other", "other_metric")
CONVERGED_KEYS = ("metric", "max", "note")
NOT_APPLICABLE = "n.a."
PASS, FAIL, INFO, MISSING = "PASS", "FAIL", "INFO", "MISSING"
STATUSES = (PASS, FAIL, INFO, MISSING)
YES, NO = "yes", "no"


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _text(v) -> bool:
    return isinstance(v, str) and bool(v.strip())


def _check_converged(c, where):
    if c == NOT_APPLICABLE:
        return
    allowed = (f"'{NOT_APPLICABLE}' or {{metric: <rate-check metric id>, max: <largest relative change>, "
               f"note: <optional text>}}")
    if not isinstance(c, dict):
        raise ConfigError(f"{where}.converged = {c!r}; must be {allowed}")
    unknown = sorted(set(c) - set(CONVERGED_KEYS))
    if unknown:
        raise ConfigError(f"unknown key {where}.converged.{unknown[0]}; allowed keys: {', '.join(CONVERGED_KEYS)}")
    if not _text(c.get("metric")):
        raise ConfigError(f"{where}.converged.metric = {c.get('metric')!r}; must be a metric id (text)")
    m = c.get("max")
    if not (_is_number(m) and math.isfinite(m) and m >= 0):
        raise ConfigError(f"{where}.converged.max = {m!r}; must be a finite number >= 0 (write 2.0e-2, not 2e-2)")
    if "note" in c and not _text(c["note"]):
        raise ConfigError(f"{where}.converged.note = {c['note']!r}; must be a non-empty text")


def _check_reading(r, where):
    if not isinstance(r, dict):
        raise ConfigError(f"{where}.reading = {r!r}; must be a mapping with keys sentence, tested "
                          f"(and optionally other, other_metric)")
    unknown = sorted(set(r) - set(READING_KEYS))
    if unknown:
        raise ConfigError(f"unknown key {where}.reading.{unknown[0]}; allowed keys: {', '.join(READING_KEYS)}")
    for k in ("sentence", "tested"):
        if not _text(r.get(k)):
            raise ConfigError(f"{where}.reading.{k} = {r.get(k)!r}; must be a non-empty text")
    for k in ("other", "other_metric"):
        if k in r and not _text(r[k]):
            raise ConfigError(f"{where}.reading.{k} = {r[k]!r}; must be a non-empty text")


def check_row(row, where="row") -> dict:
    """Validate one reference row; ConfigError names the key, the value and what is allowed."""
    if not isinstance(row, dict):
        raise ConfigError(f"{where} must be a mapping with keys {', '.join(ROW_KEYS)}, got {row!r}")
    unknown = sorted(set(row) - set(ROW_KEYS) - set(OPTIONAL_KEYS))
    if unknown:
        raise ConfigError(f"unknown key {where}.{unknown[0]}; allowed keys: {', '.join(ROW_KEYS + OPTIONAL_KEYS)}")
    for k in ROW_KEYS:
        if k not in row:
            raise ConfigError(f"missing key {where}.{k} (row id {row.get('id', '?')!r})")
    for k in ("id", "quantity", "unit", "section", "why"):
        if not _text(row[k]):
            raise ConfigError(f"{where}.{k} = {row[k]!r}; must be a non-empty text")
    for k in ("info", "reason", "single"):
        if k in row and not _text(row[k]):
            raise ConfigError(f"{where}.{k} = {row[k]!r}; must be a non-empty text")
    if "thesis_specimens" in row and not (_is_int(row["thesis_specimens"]) and row["thesis_specimens"] >= 1):
        raise ConfigError(f"{where}.thesis_specimens = {row['thesis_specimens']!r}; must be an integer >= 1 "
                          f"(how many specimens the thesis's number comes from)")
    if "reading" in row:
        _check_reading(row["reading"], where)
    _check_converged(row["converged"], where)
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


# ------------------------------------------------------------------------------------------------ metrics
def check_metric(key, v, source="metrics"):
    """One metrics value: None, a float, or a validated ensemble dict (mean, std, n [, seeds, note])."""
    where = f"metric {key!r} in {source}"
    if v is None:
        return None
    if _is_number(v):
        return float(v)
    if not isinstance(v, dict):
        raise ConfigError(f"{where} = {v!r}; must be a number, null or an ensemble "
                          f"{{\"mean\": m, \"std\": s, \"n\": k}}")
    unknown = sorted(set(v) - set(ENSEMBLE_KEYS))
    if unknown:
        raise ConfigError(f"{where}: unknown ensemble key {unknown[0]!r}; allowed: {', '.join(ENSEMBLE_KEYS)}")
    for k in REQUIRED_KEYS:
        if k not in v:
            raise ConfigError(f"{where}: the ensemble has no key {k!r}; an ensemble needs "
                              f"{', '.join(REQUIRED_KEYS)} (seeds, note optional)")
    mean, std, n = v["mean"], v["std"], v["n"]
    if mean is not None and not _is_number(mean):
        raise ConfigError(f"{where}: mean = {mean!r}; must be a number or null")
    if not (_is_int(n) and n >= 0):
        raise ConfigError(f"{where}: n = {n!r}; must be an integer >= 0 (the seeds that gave a value)")
    if std is None:
        if n >= 2:
            raise ConfigError(f"{where}: std = null with n = {n}; the std of two or more seeds must be a number")
    elif not (_is_number(std) and (std >= 0 or not math.isfinite(std))):
        raise ConfigError(f"{where}: std = {std!r}; must be a number >= 0 or null (n <= 1)")
    if n == 0 and mean is not None and math.isfinite(mean):
        raise ConfigError(f"{where}: mean = {mean!r} with n = 0; a mean of no seed must be null or nan")
    out = {"mean": None if mean is None else float(mean), "std": None if std is None else float(std), "n": n}
    if "seeds" in v:
        s = v["seeds"]
        if not (isinstance(s, list) and all(_is_int(x) for x in s) and len(s) == n):
            raise ConfigError(f"{where}: seeds = {s!r}; must be a list of n = {n} integers")
        out["seeds"] = list(s)
    if "note" in v:
        if not isinstance(v["note"], str):
            raise ConfigError(f"{where}: note = {v['note']!r}; must be a text")
        out["note"] = v["note"]
    return out


def load_metrics(paths) -> dict:
    """Merge metrics files (id -> None, float or ensemble dict); the same id in two files is an error."""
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
            raise ConfigError(f"metrics file {path} must hold a flat JSON object (row id -> number or ensemble)")
        for k, v in data.items():
            if k in merged:
                raise ConfigError(f"metric {k!r} is in both {origin[k]} and {path}; each id has one source")
            merged[k], origin[k] = check_metric(k, v, str(path)), str(path)
    return merged


def mean_of(v):
    """The value a row is judged on: the number itself, or an ensemble's mean (None when absent)."""
    if isinstance(v, dict):
        return v.get("mean")
    return None if v is None else float(v)


# ------------------------------------------------------------------------------------------------ formatting
def format_number(v) -> str:
    if v is None:
        return ""
    if isinstance(v, str):
        return v
    if isinstance(v, int) and not isinstance(v, bool):
        return str(v)
    return f"{v:.6g}"


def format_value(v) -> str:
    """A metrics value for a reader: '0.984 ± 0.031 (n = 5)' for an ensemble, the number otherwise."""
    if not isinstance(v, dict):
        return format_number(v)
    if v["mean"] is None:
        return ""
    s = format_number(v["mean"])
    if v["std"] is not None:
        s += f" ± {v['std']:.2g}"
    return s + f" (n = {v['n']})"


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


_SENTENCE_END = re.compile(r"(?<=[a-z0-9%)\]'\"])\.\s+(?=[A-Z(\"'])")


def first_sentence(text) -> str:
    """The first sentence of a text (the Markdown's one-line reason), without its final full stop."""
    text = " ".join(str(text).split())
    m = _SENTENCE_END.search(text)
    return (text[: m.start()] if m else text).rstrip(".")


# ------------------------------------------------------------------------------------------------ rows
def verdict(row, ours) -> str:
    """PASS, FAIL or MISSING of one row by its tolerance alone (ours: a number, an ensemble or None). Pure."""
    ours = mean_of(ours)
    if ours is None:
        return MISSING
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


def status(row, ours) -> str:
    """PASS, FAIL, MISSING, or INFO for a row with an ``info`` text (whatever its value). Pure."""
    return INFO if row.get("info") else verdict(row, ours)


def converged(row, metrics) -> tuple[str, str]:
    """(yes / no / n.a., what the rate check measured) of one row from its campaign's rate-check metric."""
    c = row["converged"]
    if c == NOT_APPLICABLE:
        return NOT_APPLICABLE, ""
    m = c["metric"]
    v = mean_of(metrics.get(m))
    if v is None:
        return NO, f"{m} not computed"
    if not math.isfinite(v):
        return NO, f"{m} = {v}"
    ok = v <= c["max"]
    return (YES if ok else NO), f"{m} = {v:.3g} {'<=' if ok else '>'} {format_number(c['max'])}"


def evaluate_row(row, metrics) -> dict:
    """One scorecard line (the CSV columns, as text except ``ours``) of a reference row. Pure."""
    value = metrics.get(row["id"])
    ours = mean_of(value)
    flag, detail = converged(row, metrics)
    ens = value if isinstance(value, dict) else None
    reason = row.get("reason") or first_sentence(row.get("info") or row["why"])
    spec = row.get("thesis_specimens")
    if (spec is not None and ens and ens["std"] and ours is not None and math.isfinite(ours)
            and _is_number(row["thesis"])):
        reason += (f" [{spec} thesis specimen{'s' if spec > 1 else ''}: ours - thesis = "
                   f"{(ours - row['thesis']) / ens['std']:+.2g} seed std]")
    return {
        "id": row["id"],
        "quantity": row["quantity"],
        "unit": row["unit"],
        "thesis": format_number(row["thesis"]),
        "thesis_specimens": "" if spec is None else str(spec),
        "ours": ours,
        "ours_std": format_number(ens["std"]) if ens else "",
        "n_seeds": str(ens["n"]) if ens else "",
        "tolerance": format_tolerance(row["tolerance"], row["unit"]),
        "status": status(row, value),
        "by_tolerance": verdict(row, value),
        "converged": flag,
        "rate_check": detail,
        "section": row["section"],
        "reason": reason,
        "value": value,
    }


def evaluate(rows, metrics) -> list[dict]:
    return [evaluate_row(r, metrics) for r in rows]


def summary(results) -> dict:
    counts = {s: 0 for s in STATUSES}
    for r in results:
        counts[r["status"]] += 1
    counts["total"] = len(results)
    for flag in (YES, NO, NOT_APPLICABLE):
        counts[f"converged_{flag}"] = sum(r.get("converged") == flag for r in results)
    counts["pass_not_converged"] = [r["id"] for r in results if r["status"] == PASS and r.get("converged") == NO]
    return counts


def summary_line(results) -> str:
    c = summary(results)
    return (f"{c[PASS]} PASS, {c[FAIL]} FAIL, {c[INFO]} INFO, {c[MISSING]} MISSING of {c['total']} "
            f"thesis numbers")


def converged_line(results) -> str:
    c = summary(results)
    s = (f"Converged (each row's own rate check): {c['converged_yes']} yes, {c['converged_no']} no, "
         f"{c['converged_n.a.']} n.a.")
    bad = c["pass_not_converged"]
    return s + (f"; PASS rows not shown converged: {', '.join(f'`{b}`' for b in bad)}" if bad else
                "; every PASS row is converged or rate-independent")


def write_csv(results, out):
    io.write_csv(out, COLUMNS, ({**r, "ours": format_number(r["ours"])} for r in results))


def _md_cell(text) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _md_line(r) -> list:
    thesis = r["thesis"] + (f" ({r['thesis_specimens']} specimen{'s' if r['thesis_specimens'] != '1' else ''})"
                            if r["thesis_specimens"] else "")
    conv = r["converged"] + (f" ({r['rate_check']})" if r["rate_check"] else "")
    st = f"**{r['status']}**" if r["status"] == FAIL else r["status"]
    if r["status"] == INFO:
        st += f" (by its tolerance: {r['by_tolerance']})"
    return [r["id"], thesis, format_value(r["value"]), r["unit"], r["tolerance"], st, conv, r["reason"]]


def write_markdown(results, out, *, rows=(), metrics=None, extra_metrics=(), sources=()):
    """The scorecard table under its summary lines; the rows' readings and INFO reasons below it."""
    metrics = metrics or {}
    lines = ["# Reproduction scorecard", "", f"**{summary_line(results)}**", "", converged_line(results), ""]
    if sources:
        lines += ["Metrics from: " + ", ".join(f"`{s}`" for s in sources), ""]
    lines += ["| " + " | ".join(MD_COLUMNS) + " |", "|" + "---|" * len(MD_COLUMNS)]
    for r in results:
        lines.append("| " + " | ".join(_md_cell(c) for c in _md_line(r)) + " |")
    read = [r for r in rows if "reading" in r]
    if read:
        lines += ["", "## Readings of the thesis's sentences", ""]
        for r in read:
            rd = r["reading"]
            s = f"- `{r['id']}`: the thesis: {rd['sentence']} Tested: {rd['tested']}"
            if "other" in rd:
                s += f" Other reading: {rd['other']}"
            if "other_metric" in rd:
                v = metrics.get(rd["other_metric"])
                s += f" (`{rd['other_metric']}` = {format_value(v) if mean_of(v) is not None else 'not computed'})"
            lines.append(_md_cell(s))
    single = [r for r in rows if "single" in r]
    if single:
        lines += ["", "## Rows that are one number, not a seed ensemble", ""]
        lines += [_md_cell(f"- `{r['id']}`: {r['single']}") for r in single]
    info = [r for r in rows if "info" in r]
    if info:
        lines += ["", "## Informational rows (INFO: not counted)", ""]
        lines += [_md_cell(f"- `{r['id']}`: {r['info']}") for r in info]
    if extra_metrics:
        lines += ["", "Metrics without a reference row (not scored): " + ", ".join(f"`{m}`" for m in extra_metrics)]
    with atomic_path(out) as tmp:
        Path(tmp).write_text("\n".join(lines) + "\n")


def add_arguments(parser):
    parser.add_argument("metrics", nargs="*", metavar="METRICS.json",
                        help="flat JSON objects, scorecard row id -> number, null or ensemble {mean, std, n} "
                             "(none: every row is MISSING)")
    parser.add_argument("--reference", required=True, help="YAML list of thesis numbers (config/reference.yaml)")
    parser.add_argument("--out-csv", required=True, help="scorecard table (CSV)")
    parser.add_argument("--out-md", required=True, help="scorecard table with a summary line (Markdown)")


def main(args) -> int:
    rows = load_reference(args.reference)
    metrics = load_metrics(args.metrics)
    results = evaluate(rows, metrics)
    known = {r["id"] for r in rows}
    used = known | {r["converged"]["metric"] for r in rows if isinstance(r["converged"], dict)} | {
        r["reading"]["other_metric"] for r in rows if "other_metric" in r.get("reading", {})}
    extra = sorted(k for k in metrics if k not in used)
    for k in extra:
        print(f"warning: metric {k!r} has no row in {args.reference}; not scored", file=sys.stderr)
    write_csv(results, args.out_csv)
    write_markdown(results, args.out_md, rows=rows, metrics=metrics, extra_metrics=extra,
                   sources=[str(p) for p in args.metrics])
    print(summary_line(results))
    print(converged_line(results))
    return 0


# ------------------------------------------------------------------------------------------------ report
#: the report's colour of each status (table cells and figure markers)
STATUS_COLOURS = {PASS: "#2e7d32", FAIL: "#c62828", INFO: "#1565c0", MISSING: "#757575"}
STATUS_BACKGROUNDS = {PASS: "#dcedc8", FAIL: "#ffcdd2", INFO: "#bbdefb", MISSING: "#e0e0e0"}


def tolerance_interval(row) -> tuple[float, float]:
    """(low, high) of the values of ours that PASS by the row's tolerance, in the row's unit (+-inf: open). Pure."""
    tol, k = row["tolerance"], row["tolerance"]["kind"]
    if k == "absolute":
        return row["thesis"] - tol["value"], row["thesis"] + tol["value"]
    if k == "relative":
        half = tol["value"] * abs(row["thesis"])
        return row["thesis"] - half, row["thesis"] + half
    if k == "min":
        return float(tol["value"]), math.inf
    if k == "max":
        return -math.inf, float(tol["value"])
    return float(tol["low"]), float(tol["high"])


def report_scale(row) -> tuple[float | None, str]:
    """(the number ours is divided by in the report's figure, its name): the thesis's number when it is one
    and not zero, else the tolerance's bound (min, max: its value; range: its midpoint; absolute about 0:
    its value); None when that bound is 0 too. Pure."""
    thesis, tol = row["thesis"], row["tolerance"]
    if _is_number(thesis) and thesis != 0:
        return float(thesis), "thesis"
    if tol["kind"] == "range":
        s = 0.5 * (tol["low"] + tol["high"])
    else:
        s = tol["value"]
    return (float(s) if s != 0 else None), "bound"


def scaled_point(row, result) -> dict | None:
    """The figure's point of one row: ours / scale, the seed std / |scale| and the PASS interval / scale (its
    ends swapped for a negative scale, so that low <= high); None when the row has no scale. Pure."""
    s, name = report_scale(row)
    if s is None:
        return None
    lo, hi = (v / s for v in tolerance_interval(row))
    if s < 0:
        lo, hi = hi, lo
    ours = result["ours"]
    ens = result["value"] if isinstance(result["value"], dict) else None
    std = ens["std"] if ens and ens["std"] is not None and math.isfinite(ens["std"]) else None
    return {"id": row["id"], "scale": name, "ratio": None if ours is None else ours / s,
            "ratio_std": None if std is None else std / abs(s), "low": lo, "high": hi, "status": result["status"]}


_HTML_COLUMNS = (("id", "id"), ("quantity", "quantity"), ("thesis", "thesis"), ("ours", "ours (mean ± std, n seeds)"),
                 ("unit", "unit"), ("tolerance", "tolerance"), ("status", "status"), ("converged", "converged"),
                 ("section", "thesis section"), ("reason", "reason"))


def write_html(results, out, *, title="Reproduction scorecard"):
    """The scorecard as one self-contained HTML page: its summary lines and a table whose status cells carry
    the status's colour (:data:`STATUS_BACKGROUNDS`)."""
    from html import escape

    css = ("body{font-family:sans-serif;font-size:13px;margin:1em}table{border-collapse:collapse}"
           "th,td{border:1px solid #bbb;padding:3px 6px;vertical-align:top;text-align:left}"
           "th{background:#eee;position:sticky;top:0}td{max-width:26em}td.num{white-space:nowrap}"
           "td.small{font-size:11px;max-width:34em}"
           + "".join(f"td.{s}{{background:{STATUS_BACKGROUNDS[s]};color:{STATUS_COLOURS[s]};font-weight:bold}}"
                     for s in STATUSES))
    head = "".join(f"<th>{escape(h)}</th>" for _, h in _HTML_COLUMNS)
    body = []
    for r in results:
        cells = {"id": f"<code>{escape(r['id'])}</code>", "ours": escape(format_value(r["value"]))}
        for key, _ in _HTML_COLUMNS:
            if key not in cells:
                cells[key] = escape(str(r[key]))
        st = r["status"]
        cells["status"] = st + (f" (by its tolerance: {r['by_tolerance']})" if st == INFO else "")
        if r["rate_check"]:
            cells["converged"] += f" ({escape(r['rate_check'])})"
        tds = "".join(f'<td class="{st}">{cells[k]}</td>' if k == "status" else
                      f'<td class="num">{cells[k]}</td>' if k in ("thesis", "ours", "tolerance") else
                      f'<td class="small">{cells[k]}</td>' if k in ("quantity", "reason") else
                      f"<td>{cells[k]}</td>" for k, _ in _HTML_COLUMNS)
        body.append(f'<tr class="row-{st}">{tds}</tr>')
    page = (f'<!DOCTYPE html>\n<html><head><meta charset="utf-8"><title>{escape(title)}</title>'
            f"<style>{css}</style></head><body><h1>{escape(title)}</h1>"
            f"<p><b>{escape(summary_line(results))}</b></p><p>{escape(converged_line(results))}</p>"
            f'<table id="scorecard"><thead><tr>{head}</tr></thead><tbody>\n' + "\n".join(body)
            + "\n</tbody></table></body></html>\n")
    with atomic_path(out) as tmp:
        Path(tmp).write_text(page, encoding="utf-8")


# ------------------------------------------------------------------------------------------------ README
#: the markers of the generated scorecard summary in README.md
README_MARKERS = ("<!-- scorecard-summary -->", "<!-- /scorecard-summary -->")
#: the thesis's chapters by the first number of a row's section
CHAPTERS = {"3": "Chapter 3: packings, elastic, brittle rupture", "4": "Chapter 4: cohesive law, interface WST, DTT",
            "5": "Chapter 5: fatigue, fiber glass grids"}


def read_csv(path) -> list[dict]:
    """The rows of a scorecard CSV (:func:`write_csv`) as dicts of text; ConfigError when it is not one."""
    import csv

    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"scorecard CSV {str(path)!r}: no such file (python -m dem scorecard writes it)")
    with path.open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    missing = [c for c in ("id", "status", "converged", "section") if rows and c not in rows[0]]
    if not rows or missing:
        raise ConfigError(f"scorecard CSV {str(path)!r}: no rows or no column {missing[0] if missing else 'id'!r}")
    return rows


def chapter(section) -> str:
    """The chapter a section ("4.4.4, Table 4.1", "App. D") belongs to: a key of :data:`CHAPTERS` or "other"."""
    head = str(section).strip()[:1]
    return head if head in CHAPTERS else "other"


def readme_block(results, full="results/scorecard.md") -> str:
    """The README's scorecard summary: the summary and converged lines and a table of the statuses per
    chapter, with a link to the full scorecard ``full``. ``results``: rows with status, converged, section."""
    by = {}
    for r in results:
        by.setdefault(chapter(r["section"]), []).append(r)
    lines = [f"**{summary_line(results)}**", "", converged_line(results), "",
             "| chapter | rows | " + " | ".join(STATUSES) + " | not converged |",
             "|---|" + "---|" * (len(STATUSES) + 2)]
    for key in [*CHAPTERS, "other"]:
        rows = by.get(key, [])
        if rows:
            counts = [sum(r["status"] == s for r in rows) for s in STATUSES]
            lines.append(f"| {CHAPTERS.get(key, 'other')} | {len(rows)} | " + " | ".join(map(str, counts))
                         + f" | {sum(r['converged'] == NO for r in rows)} |")
    lines += ["", "Every row, with its thesis value, ours (mean ± std over seeds), tolerance and reason: "
              f"[{full}]({full})."]
    return "\n".join(lines)


def replace_block(text, block, markers=README_MARKERS) -> str:
    """text with what lies between the two markers replaced by block; ConfigError when they are not there once
    each, in order."""
    start, end = markers
    i, j = text.find(start), text.find(end)
    if text.count(start) != 1 or text.count(end) != 1 or j < i:
        raise ConfigError(f"the README needs the markers {start!r} and {end!r}, once each and in that order")
    return text[:i + len(start)] + "\n" + block.rstrip("\n") + "\n" + text[j:]
