#!/usr/bin/env python3
"""A robustness card's bar chart: python3 plot_card.py CARD.json OUT.png

CARD.json is written by `fivelink score` (src/card/card.h, docs/card.md).
One horizontal bar per family: the threshold as a multiple of the
reference card's threshold of the same family (the card's "reference";
without one, the card is its own reference and every bar is 1), so that a
bar longer than 1 is more robust than the reference in either direction
(for a family whose threshold is the smallest survived, the ratio is
reference / threshold). Each bar is labelled with the threshold, its unit
and the bracket, so the chart reads without the JSON; a family that is
non-monotone is marked "!", one that survives its whole range "≥", one
whose undisturbed walk fails "fails undisturbed". The PNG is written to a
temporary name, then renamed.
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_io import json_to_png_main, save_png  # noqa: E402


def ratio(fam, ref):
    """threshold / reference (larger is harder) or reference / threshold; None if either is missing."""
    t, r = fam.get("threshold"), (ref or {}).get("threshold")
    if not isinstance(t, (int, float)) or not isinstance(r, (int, float)):
        return None
    if fam["harder"] == "larger":
        return t / r if r > 0 else None
    return r / t if t > 0 else None


def label(fam):
    t = fam.get("threshold")
    if not isinstance(t, (int, float)):
        return "fails undisturbed" if not fam["undisturbed"]["outcome"]["survived"] else "no threshold"
    lp, ff = fam["bracket"]["last_pass"], fam["bracket"]["first_fail"]
    mark = "≥ " if fam.get("whole_range_survived") else ""
    unit = "" if fam["unit"] == "1" else " " + fam["unit"]
    text = f"{mark}{t:.4g}{unit}"
    if isinstance(ff, (int, float)):
        text += f"  (pass {lp:.4g}, fail {ff:.4g})" if isinstance(lp, (int, float)) else f"  (fail {ff:.4g})"
    if not fam.get("monotone", True):
        text += "  ! non-monotone"
    return text


def figure(doc):
    fams = doc["families"]
    ref = doc.get("reference") or {}
    ref_by_name = {f["name"]: f for f in ref.get("families", [])} if ref else {f["name"]: f for f in fams}
    fig, ax = plt.subplots(figsize=(8.5, 1.2 + 0.42 * len(fams)), dpi=110, layout="constrained")
    names = [f["name"] for f in fams]
    values = [ratio(f, ref_by_name.get(f["name"])) for f in fams]
    ys = list(range(len(fams)))[::-1]
    for y, f, v in zip(ys, fams, values):
        colour = "#5cb85c" if v is not None and v >= 1 else "#d9534f"
        if not f.get("monotone", True):
            colour = "#f0ad4e"
        ax.barh(y, v if v is not None else 0.0, color=colour, height=0.6)
        ax.text(max(v or 0.0, 0.0) + 0.02, y, label(f), va="center", fontsize=7)
    ax.set_yticks(ys, names, fontsize=8)
    ax.axvline(1.0, color="#333333", lw=0.8, ls="--")
    top = max([v for v in values if v is not None] + [1.0])
    ax.set_xlim(0, top * 1.9)
    who = f"{doc['controller']} on {doc['robot']}"
    if ref:
        ax.set_xlabel(f"threshold relative to {ref.get('controller', '?')} on {ref.get('robot', '?')} (> 1: more robust)")
    else:
        ax.set_xlabel("no reference card: every bar is 1 (the values are in the labels)")
    ax.set_title(f"robustness card: {who} ({doc['scenario'].split('/')[-1]})", fontsize=9)
    return fig


def draw(doc, out):
    save_png(figure(doc), out)


def main(argv):
    return json_to_png_main(argv, "plot_card.py", "CARD", draw)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
