#!/usr/bin/env python3
"""Markdown table of a sweep: survival and metric percentiles per value of
one column.

    sweep_table.py SWEEP_DIR|RESULTS.csv GROUP_COL|- METRIC...

Reads results.csv and the summary.json `fivelink sweep` writes beside it.
The "all runs" row is taken from summary.json as it stands (its
status_counts.completed, "runs" and metrics.<METRIC>.p50 / .max, computed by the harness,
src/harness/sweep/stats.cc). A per-group row cannot come from summary.json (it
holds the whole sweep only), so it is computed here by the same definition:
the completed runs (status == "completed"), the finite values of the metric,
numpy.percentile with its default method "linear" (Hyndman-Fan type 7, the
interpolation stats.cc uses). The script checks that this computation over
all runs reproduces summary.json's p50 and max, and fails if it does not.
GROUP_COL "-" prints the "all runs" row only.
"""
import csv
import json
import math
import os
import sys

try:
    import numpy as np
except ImportError:  # e.g. a pyenv shim python3 without Debian's python3-numpy
    if __name__ == "__main__" and os.path.exists("/usr/bin/python3") and \
            os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    sys.exit("sweep_table.py: error: numpy is not available (Debian package python3-numpy)")


def fail(msg):
    sys.exit(f"sweep_table.py: error: {msg}")


def survived(row):
    return row.get("status") == "completed"


def values(rows, metric):
    """Finite values of `metric` in the completed rows (as stats.cc takes them)."""
    out = []
    for r in rows:
        if not survived(r):
            continue
        try:
            v = float(r.get(metric, "") or "nan")
        except ValueError:
            continue
        if math.isfinite(v):
            out.append(v)
    return np.array(out)


def p50_max(vals):
    """(p50, max): numpy's default percentile, linear interpolation (type 7)."""
    return (float(np.percentile(vals, 50.0)), float(vals.max())) if len(vals) else None


def cell(stats):
    return f"{stats[0]:.4g} / {stats[1]:.4g}" if stats else "-"


def shown(value):
    """A group value as the table shows it: numbers to 6 significant digits."""
    try:
        return f"{float(value):.6g}"
    except ValueError:
        return value


def close(a, b):
    return a == b or abs(a - b) <= 1e-12 * max(abs(a), abs(b))


def main():
    if len(sys.argv) < 4:
        sys.exit("usage: sweep_table.py SWEEP_DIR|RESULTS.csv GROUP_COL|- METRIC...")
    path, group, metrics = sys.argv[1], sys.argv[2], sys.argv[3:]
    if os.path.isdir(path):
        path = os.path.join(path, "results.csv")
    summary_path = os.path.join(os.path.dirname(os.path.abspath(path)), "summary.json")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        with open(summary_path) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{getattr(e, 'filename', None) or summary_path}: {e}")
    if group != "-" and rows and group not in rows[0]:
        fail(f"{path}: no column {group!r}")
    for m in metrics:
        if rows and m not in rows[0]:
            fail(f"{path}: no column {m!r}")
    stats_all = {}
    for m in metrics:
        s = summary.get("metrics", {}).get(m)
        if not isinstance(s, dict) or s.get("count", 0) == 0:
            stats_all[m] = None
            if len(values(rows, m)):
                fail(f"{summary_path}: no statistics of {m!r}, yet {path} has values")
            continue
        stats_all[m] = (float(s["p50"]), float(s["max"]))
        mine = p50_max(values(rows, m))
        if mine is None or not (close(mine[0], stats_all[m][0]) and close(mine[1], stats_all[m][1])):
            fail(f"{m}: p50 / max over all runs here {mine} differ from {summary_path} {stats_all[m]}")

    head = [group if group != "-" else "runs of", "runs", "completed"] + [f"{m} p50 / max" for m in metrics]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    if group != "-":
        groups = {}
        for r in rows:
            groups.setdefault(r[group], []).append(r)
        for g, rs in groups.items():
            ok = sum(survived(r) for r in rs)
            cells = [shown(g), str(len(rs)), f"{ok} ({100.0 * ok / len(rs):.0f} %)"]
            cells += [cell(p50_max(values(rs, m))) for m in metrics]
            print("| " + " | ".join(cells) + " |")
    runs, ok = int(summary.get("runs", len(rows))), int(summary.get("status_counts", {}).get("completed", 0))
    cells = ["all (summary.json)", str(runs), f"{ok} ({100.0 * ok / runs:.0f} %)" if runs else "0"]
    cells += [cell(stats_all[m]) for m in metrics]
    print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
