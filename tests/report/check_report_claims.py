#!/usr/bin/env python3
"""Each claims row of a report agrees with the file it came from.

    check_report_claims.py INDEX_HTML CLAIMS_TOML

Parses the report's <tr class="claim"> rows (html.parser) and, for each,
reads its source again without scripts/report_claims.py: OUT/<run>/
summary.json by the dotted key, or OUT/sweeps/<name>/results.csv filtered
by `where` and reduced by `agg`. Fails (exit 1, one line per problem) when
- a claim of the file has no row, or a row no claim;
- the row's data-value differs from the source value (beyond 1e-12
  relative: the JSON round trip), or its shown number is not the source
  value to the 3 significant figures shown;
- the row's verdict is not what the claim's rule gives on the source value
  ("not applicable" exactly when the run's folder is absent).
Then it alters one number of a measured row in a copy of the page and
checks that the same comparison catches it (the check can fail).
"""
import csv
import html.parser
import json
import math
import os
import re
import sys
import tomllib


class Rows(html.parser.HTMLParser):
    """The claims rows: their data-* attributes and the text of their cells."""

    def __init__(self):
        super().__init__()
        self.rows, self.cell, self.row = [], None, None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "tr" and "claim" in (a.get("class") or "").split():
            self.row = {"attrs": a, "cells": []}
        elif tag == "td" and self.row is not None:
            self.cell = []
            self.row["cells"].append(self.cell)

    def handle_endtag(self, tag):
        if tag == "tr" and self.row is not None:
            self.rows.append(self.row)
            self.row = None
        elif tag == "td":
            self.cell = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell.append(data)


def dotted(doc, key):
    for part in key.split("."):
        if part == "*":
            return None  # not used by these claims' checks; report_claims handles it
        if isinstance(doc, dict) and part in doc:
            doc = doc[part]
        elif isinstance(doc, list) and part.isdigit() and int(part) < len(doc):
            doc = doc[int(part)]
        else:
            return None
    return doc


def source_value(out, c):
    """(value, folder present) read straight from the output files."""
    if "run" in c or "file" in c:
        path = os.path.join(out, c["run"], "summary.json") if "run" in c else os.path.join(out, c["file"])
        if not os.path.isfile(path):
            return None, False
        with open(path) as f:
            v = dotted(json.load(f), c["key"])
    else:
        folder = os.path.join(out, "sweeps", c["sweep"])
        if not os.path.isdir(folder):
            return None, False
        if "key" in c:
            with open(os.path.join(folder, "summary.json")) as f:
                v = dotted(json.load(f), c["key"])
        else:
            with open(os.path.join(folder, "results.csv"), newline="") as f:
                rows = list(csv.DictReader(f))
            for col, want in c.get("where", {}).items():
                rows = [r for r in rows if (r[col] == want if isinstance(want, str)
                                            else r[col] != "" and math.isclose(float(r[col]), want))]
            if c["agg"] == "survival":
                v = sum(r["status"] == "completed" for r in rows) / len(rows) if rows else None
            elif c["agg"] == "count":
                v = float(len(rows))
            else:
                vals = [float(r[c["column"]]) for r in rows
                        if r["status"] == "completed" and r[c["column"]] not in ("", "nan")]
                vals = [x for x in vals if math.isfinite(x)]
                v = {"max": max, "min": min}[c["agg"]](vals) if vals else None
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        v = float(v) * float(c.get("scale", 1.0))
    return v, True


def shown_number(text):
    """The first number in a cell's text, reading 1.25×10⁻⁵ and the minus sign."""
    t = text.replace("−", "-").translate(str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789"))
    m = re.search(r"(-?\d+(?:\.\d+)?)(?:×10(-?\d+))?", t)
    if not m:
        return None
    return float(m.group(1)) * (10.0 ** int(m.group(2)) if m.group(2) else 1.0)


def problems_of(page, claims, out):
    parser = Rows()
    parser.feed(page)
    by_id = {r["attrs"].get("data-claim"): r for r in parser.rows}
    problems = []
    for extra in set(by_id) - {c["id"] for c in claims}:
        problems.append(f"row {extra} names no claim of the file")
    for c in claims:
        row = by_id.get(c["id"])
        if row is None:
            problems.append(f"{c['id']}: no row in the report")
            continue
        value, present = source_value(out, c)
        for src in c.get("inputs", {}).values():
            present = present and source_value(out, src)[1]
        shown_value = json.loads(row["attrs"]["data-value"])
        verdict = row["attrs"]["data-verdict"]
        cell = "".join(row["cells"][2]) if len(row["cells"]) > 2 else ""
        if not present:
            if verdict != "not applicable":
                problems.append(f"{c['id']}: its run is absent but the verdict is '{verdict}'")
            continue
        if isinstance(value, float):
            if not isinstance(shown_value, (int, float)) or not math.isclose(shown_value, value, rel_tol=1e-12,
                                                                             abs_tol=1e-300):
                problems.append(f"{c['id']}: data-value {shown_value} but the source has {value}")
            n = shown_number(cell)
            if n is None or not math.isclose(n, value, rel_tol=5e-3, abs_tol=0 if value else 1e-300):
                problems.append(f"{c['id']}: shows '{cell.strip()}' but the source has {value:.6g}")
        elif shown_value != value:
            problems.append(f"{c['id']}: data-value {shown_value!r} but the source has {value!r}")
        names = {"x": value}
        for name, src in c.get("inputs", {}).items():
            names[name], _ = source_value(out, src)
        if any(v is None for v in names.values()):
            if verdict != "not reproduced":
                problems.append(f"{c['id']}: a value is absent but the verdict is '{verdict}'")
            continue
        want = "reproduced" if eval(c["rule"], {"__builtins__": {"abs": abs, "min": min, "max": max}},  # noqa: S307
                                    names) else "not reproduced"
        if verdict != want:
            problems.append(f"{c['id']}: verdict '{verdict}' but the rule {c['rule']} gives '{want}'")
    return problems, len(parser.rows)


def main(argv):
    index, claims_path = argv
    out = os.path.dirname(os.path.abspath(index))
    with open(index, encoding="utf-8") as f:
        page = f.read()
    with open(claims_path, "rb") as f:
        claims = tomllib.load(f)["claim"]
    problems, n = problems_of(page, claims, out)
    measured = 0
    for c in claims:
        v, present = source_value(out, c)
        measured += present
    for p in problems:
        print(f"check_report_claims.py: {p}")
    print(f"{n} claims rows checked against their sources ({measured} measured in this output)")
    # The comparison must catch an altered number: change the first measured row's data-value.
    m = re.search(r'data-value="(-?[0-9][0-9.e+-]*)"', page)
    if not m:
        print("check_report_claims.py: no numeric claims row to alter")
        return 1
    bad = page[:m.start(1)] + repr(float(m.group(1)) * 1.01 + 1.0) + page[m.end(1):]
    caught, _ = problems_of(bad, claims, out)
    if not caught:
        print("check_report_claims.py: an altered claims value went unnoticed")
        return 1
    return 1 if problems or measured == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
