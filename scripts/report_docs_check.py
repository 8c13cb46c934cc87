"""Numbers the docs keep, checked against one suite output folder.

A number in README.md, docs/**/*.md or models/**/*.md is tied to the key it was read from by
an HTML comment right after it (invisible on a rendered page):

    converges to 10.73<!--src dehghani_nominal metrics.zeta0_converged--> kg·m²/s
    an offset of −1.7<!--src dehghani_nominal metrics.zeta0_offset ×100--> %

`src RUN KEY` reads OUT/RUN/summary.json; `src sweeps/NAME KEY` reads
OUT/sweeps/NAME/summary.json; `src sweeps/NAME[col=v;col=v] COLUMN` reads
COLUMN of the one row of OUT/sweeps/NAME/results.csv whose columns have
those values; `src path/in/the/repo.json KEY` reads a file of the
repository (e.g. a gait file), checked on every run; a `.json` path that is
not in the repository is read from the output folder, e.g.
`src gait_front/front.json answer.work` reads OUT/gait_front/front.json,
and `src gait_front/front.json[postures=free;index=5] work` reads the one
element of its list `points` whose keys have those values (the front's
`postures` and its order `index` along the bound, both stable from run to
run). A key part may hold a dot where the JSON key does
(`steps_engine_by_tol.0.02`). A trailing `×F`
multiplies the key's value by F before the comparison. The number agrees when the key's value, rounded to
as many decimals as the docs show, equals it. A marker whose run is not in
the output folder is skipped (a small suite), and one whose key is absent
from a present run is a disagreement.
"""
import csv
import glob
import json
import os
import re

from report_claims import lookup

ROW = re.compile(r"^(sweeps/[^\[]+)\[(.*)\]$")
POINT = re.compile(r"^([^\[]+\.json)\[(.*)\]$")


def _same(cell, v):
    """A selector value against a cell or JSON value: as numbers when both are, else as text."""
    try:
        return abs(float(cell) - float(v)) <= 1e-9 * max(1.0, abs(float(v)))
    except (TypeError, ValueError):
        return str(cell) == v


def _selector(text):
    return dict(kv.split("=", 1) for kv in text.split(";") if "=" in kv)


def _row_value(out_dir, source, key):
    """(value, present) of `sweeps/NAME[col=v;...]` COLUMN; value None unless exactly one row matches."""
    m = ROW.match(source)
    path = os.path.join(out_dir, m.group(1), "results.csv")
    if not os.path.isfile(path):
        return None, False
    want = _selector(m.group(2))
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    rows = [r for r in rows if all(c in r and _same(r[c], v) for c, v in want.items())]
    if len(rows) != 1:
        return None, True
    try:
        return float(rows[0].get(key, "")), True
    except ValueError:
        return None, True


def source_value(root, out_dir, source, key, cache):
    """(value, present): present is False when the run is not in out_dir."""
    if ROW.match(source):
        return _row_value(out_dir, source, key)
    point = POINT.match(source)
    name = point.group(1) if point else source
    if not name.endswith(".json"):
        path, in_repo = os.path.join(out_dir, source, "summary.json"), False
    elif os.path.isfile(os.path.join(root, name)):
        path, in_repo = os.path.join(root, name), True
    else:
        path, in_repo = os.path.join(out_dir, name), False
    if not os.path.isfile(path):
        return None, in_repo
    if path not in cache:
        with open(path) as f:
            cache[path] = json.load(f)
    doc = cache[path]
    if point:
        want = _selector(point.group(2))
        pts = doc.get("points") if isinstance(doc, dict) else None
        found = [p for p in pts or [] if isinstance(p, dict)
                 and all(c in p and _same(p[c], v) for c, v in want.items())]
        if len(found) != 1:
            return None, True
        doc = found[0]
    return lookup(doc, key), True

MARKER = re.compile(r"([−+-]?\d+(?:\.\d+)?)\s*<!--\s*src\s+(\S+)\s+(\S+)(?:\s+×\s*([0-9.eE+-]+))?\s*-->")


def doc_files(root):
    files = [os.path.join(root, "README.md")]
    files += sorted(glob.glob(os.path.join(root, "docs", "**", "*.md"), recursive=True))
    files += sorted(glob.glob(os.path.join(root, "models", "**", "*.md"), recursive=True))
    return [f for f in files if os.path.isfile(f)]


def markers(root):
    """Every (file relative to root, line number, shown text, run, key, factor)."""
    out = []
    for path in doc_files(root):
        with open(path, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                for m in MARKER.finditer(line):
                    out.append((os.path.relpath(path, root), n, m.group(1), m.group(2), m.group(3),
                                float(m.group(4)) if m.group(4) else 1.0))
    return out


def check(root, out_dir, every=None):
    """(checked, skipped, disagreements) where each disagreement is a dict
    with file, line, shown, run, key and this run's value (None when absent).
    `every`, a list, receives the same dict for every checked number, with "ok"."""
    checked, skipped, bad = 0, 0, []
    cache = {}
    for rel, line, shown, run, key, factor in markers(root):
        value, present = source_value(root, out_dir, run, key, cache)
        if not present:
            skipped += 1
            continue
        checked += 1
        shown_v = float(shown.replace("−", "-"))
        decimals = len(shown.split(".")[1]) if "." in shown else 0
        ok = isinstance(value, (int, float)) and not isinstance(value, bool) and \
            abs(round(float(value) * factor, decimals) - shown_v) <= 0.5 * 10 ** -decimals * 1.0001
        entry = {"file": rel, "line": line, "shown": shown, "run": run, "key": key, "factor": factor, "ok": ok,
                 "value": value * factor if isinstance(value, (int, float)) and not isinstance(value, bool)
                 else value}
        if every is not None:
            every.append(entry)
        if not ok:
            bad.append(entry)
    return checked, skipped, bad
