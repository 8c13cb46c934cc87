#!/usr/bin/env python3
"""A robustness map's heat map: python3 plot_map.py MAP.json OUT.png

MAP.json is written by `fivelink suite` (src/studies/robustness_map.h): the
x and y axes (each its dotted key, and the key's meaning and unit from the
key tables), and per cell its status and steps_to_recover. A survival map
colours survived cells green; a run that did not survive is drawn by how it
ended: fell red with "×", diverged (engine warning, non-finite state) purple
with "D", error (set-up failure, exception) grey with "E". A
steps_to_recover map colours the count (touchdowns until ζ0 is back
within 2 % of the undisturbed fixed point), leaves the cells that did not
survive uncoloured with the same marks, and writes "–" for completed runs
not back by the end of the run. With [map.limits], a completed run over a
limit does not survive: its cell is marked "L" (orange in a survival map,
uncoloured in a steps_to_recover map). Axis labels are the keys'
meanings and units (the dotted key when the JSON has none); the title sits
above everything (the colour bar included), so no text overlaps. The PNG is
written to a temporary name, then renamed. One-line error and exit 1 on a
bad file.
"""

import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

from figure_io import json_to_png_main, save_png  # noqa: E402

# How a cell that did not survive ended: (mark, mark colour, survival-map fill).
ENDINGS = {
    "fell": ("×", "#b00000", "#d9534f"),
    "diverged": ("D", "#5b2c83", "#9b59b6"),
    "error": ("E", "#333333", "#a0a0a0"),
}
SURVIVED, OVER_LIMIT = "#5cb85c", "#f0ad4e"


def label(v):
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def axis_label(axis, width):
    """The key's meaning and unit ("push: force magnitude (N)"), wrapped; else the key."""
    meaning = axis.get("meaning") or axis["key"]
    unit = axis.get("unit") or ""
    text = f"{meaning} ({unit})" if unit and not unit.startswith("(") else f"{meaning} {unit}".strip()
    return "\n".join(textwrap.wrap(text, width))


def ending(c):
    """'survived', 'over_limit' or the status of a run that did not survive."""
    if c["survived"]:
        return "survived"
    if c["status"] == "completed":
        return "over_limit"
    return c["status"] if c["status"] in ENDINGS else "error"


def figure(doc):
    """The map's figure (not saved): the tests measure its text."""
    xs, ys = doc["x"]["values"], doc["y"]["values"]
    cells = doc["cells"]
    if len(cells) != len(ys) or any(len(r) != len(xs) for r in cells):
        raise ValueError("cells do not match the axes")
    width_in = 1.6 + 0.62 * max(len(xs), 5)
    fig, ax = plt.subplots(figsize=(width_in, 2.4 + 0.45 * max(len(ys), 3)), dpi=110, layout="constrained")
    survival = doc["metric"] == "survival"
    fixed = doc.get("undisturbed", {}).get("zeta0_fixed")
    walking = isinstance(fixed, (int, float))
    limits = doc.get("limits") or []
    ends = [[ending(c) for c in row] for row in cells]
    present = {e for row in ends for e in row}

    if survival:
        # One colour per ending that occurs, in a fixed order.
        order = [e for e in ("fell", "diverged", "error", "over_limit", "survived") if e in present]
        fills = {"survived": SURVIVED, "over_limit": OVER_LIMIT, **{k: v[2] for k, v in ENDINGS.items()}}
        index = {e: i for i, e in enumerate(order)}
        grid = np.array([[index[e] for e in row] for row in ends], dtype=float)
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap=ListedColormap([fills[e] for e in order]),
                       vmin=-0.5, vmax=len(order) - 0.5)
    else:
        grid = np.full((len(ys), len(xs)), np.nan)
        for iy, row in enumerate(cells):
            for ix, c in enumerate(row):
                if ends[iy][ix] == "survived" and c["steps_to_recover"] is not None:
                    grid[iy, ix] = c["steps_to_recover"]
        finite = grid[np.isfinite(grid)]
        vmax = max(1.0, float(finite.max())) if finite.size else 1.0
        cmap = plt.get_cmap("viridis_r").copy()
        cmap.set_bad("#dddddd")
        im = ax.imshow(np.ma.masked_invalid(grid), origin="lower", aspect="auto", cmap=cmap, vmin=0, vmax=vmax)
        bar = fig.colorbar(im, ax=ax)
        bar.set_label("touchdowns to within 2 %\nof the undisturbed ζ0", fontsize=8)
    for iy, row in enumerate(cells):
        for ix, c in enumerate(row):
            e = ends[iy][ix]
            if e == "over_limit":
                ax.text(ix, iy, "L", ha="center", va="center", color="black", fontsize=9)
            elif e in ENDINGS:
                mark, colour, _ = ENDINGS[e]
                ax.text(ix, iy, mark, ha="center", va="center", color="black" if survival else colour,
                        fontsize=12 if mark == "×" else 9, fontweight="bold" if mark != "×" else "normal")
            elif survival:
                k = c["steps_to_recover"]
                if walking:  # no ζ0 (e.g. a double support): no count
                    ax.text(ix, iy, "–" if k is None else str(k), ha="center", va="center", fontsize=8)
            else:
                k = c["steps_to_recover"]
                ax.text(ix, iy, "–" if k is None else str(k), ha="center", va="center", fontsize=8,
                        color="white" if k is not None and k > 0.5 * im.get_clim()[1] else "black")
    ax.set_xticks(range(len(xs)), [label(v) for v in xs], rotation=45 if len(xs) > 6 else 0)
    ax.set_yticks(range(len(ys)), [label(v) for v in ys])
    chars = int(width_in * 110 / 7)  # about 7 px per character at fontsize 8
    ax.set_xlabel(axis_label(doc["x"], chars), fontsize=8)
    ax.set_ylabel(axis_label(doc["y"], 40), fontsize=8)
    marks = ", ".join(f"{ENDINGS[e][0]} {e}" for e in ENDINGS if e in present) or "none fell"
    sub = f"survived {doc['survived']}/{doc['runs']}; {marks}"
    if limits:
        bounds = ", ".join(f"{lim['key']} ≤ {lim['max']:g}" for lim in limits)
        sub += f"; L completed over a limit (survive: {bounds})"
    if walking:
        sub += f"; numbers: touchdowns until ζ0 is back within 2 % of {fixed:.3f}, – not back by the end"
    fig.suptitle((doc.get("title") or doc["name"]) + "\n" + "\n".join(textwrap.wrap(sub, chars)), fontsize=8)
    return fig


def draw(doc, out):
    save_png(figure(doc), out)


def main(argv):
    return json_to_png_main(argv, "plot_map.py", "MAP", draw)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
