"""Numbers the docs keep, checked against one suite output folder.

A number in README.md or docs/**/*.md is tied to the key it was read from by
an HTML comment right after it (invisible on a rendered page):

    converges to 10.73<!--src dehghani_nominal metrics.zeta0_converged--> kg·m²/s
    an offset of −1.7<!--src dehghani_nominal metrics.zeta0_offset ×100--> %

`src RUN KEY` reads OUT/RUN/summary.json; `src sweeps/NAME KEY` reads
OUT/sweeps/NAME/summary.json. A trailing `×F` multiplies the key's value by
F before the comparison. The number agrees when the key's value, rounded to
as many decimals as the docs show, equals it. A marker whose run is not in
the output folder is skipped (a small suite), and one whose key is absent
from a present run is a disagreement.
"""
import glob
import json
import os
import re

from report_claims import lookup

MARKER = re.compile(r"([−+-]?\d+(?:\.\d+)?)\s*<!--\s*src\s+(\S+)\s+(\S+)(?:\s+×\s*([0-9.eE+-]+))?\s*-->")


def doc_files(root):
    files = [os.path.join(root, "README.md")]
    files += sorted(glob.glob(os.path.join(root, "docs", "**", "*.md"), recursive=True))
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


def check(root, out_dir):
    """(checked, skipped, disagreements) where each disagreement is a dict
    with file, line, shown, run, key and this run's value (None when absent)."""
    checked, skipped, bad = 0, 0, []
    cache = {}
    for rel, line, shown, run, key, factor in markers(root):
        summary = os.path.join(out_dir, run, "summary.json")
        if not os.path.isfile(summary):
            skipped += 1
            continue
        if summary not in cache:
            with open(summary) as f:
                cache[summary] = json.load(f)
        checked += 1
        value = lookup(cache[summary], key)
        shown_v = float(shown.replace("−", "-"))
        decimals = len(shown.split(".")[1]) if "." in shown else 0
        ok = isinstance(value, (int, float)) and not isinstance(value, bool) and \
            abs(round(float(value) * factor, decimals) - shown_v) <= 0.5 * 10 ** -decimals * 1.0001
        if not ok:
            bad.append({"file": rel, "line": line, "shown": shown, "run": run, "key": key, "factor": factor,
                        "value": value * factor if isinstance(value, (int, float)) and not isinstance(value, bool)
                        else value})
    return checked, skipped, bad
