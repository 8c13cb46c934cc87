#!/usr/bin/env python3
"""Group a sweep's results.csv by one column and print a Markdown table of
survival and metric percentiles:  sweep_table.py RESULTS.csv GROUP_COL METRIC..."""
import csv
import statistics
import sys


def pct(values, q):
    if not values:
        return float("nan")
    v = sorted(values)
    return v[min(len(v) - 1, int(round(q * (len(v) - 1))))]


def main():
    if len(sys.argv) < 4:
        sys.exit("usage: sweep_table.py RESULTS.csv GROUP_COL METRIC...")
    path, group, metrics = sys.argv[1], sys.argv[2], sys.argv[3:]
    rows = list(csv.DictReader(open(path)))
    groups = {}
    for r in rows:
        groups.setdefault(r[group], []).append(r)
    head = [group, "runs", "survived"] + [f"{m} p50 / max" for m in metrics]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for g, rs in groups.items():
        ok = [r for r in rs if r["fell"] == "0"]
        cells = [g, str(len(rs)), f"{len(ok)} ({100.0 * len(ok) / len(rs):.0f} %)"]
        for m in metrics:
            vals = [float(r[m]) for r in ok if r.get(m, "") not in ("", "nan")]
            cells.append(f"{pct(vals, 0.5):.4g} / {max(vals):.4g}" if vals else "-")
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
