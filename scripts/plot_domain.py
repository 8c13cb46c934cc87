#!/usr/bin/env python3
"""The Poincaré domain against the engine: python3 plot_domain.py DOMAIN.json OUT.png

DOMAIN.json is written by `fivelink suite` (src/studies/poincare_domain.h).
One row per ground: every evaluated start initial.zeta_scale (green dot:
completed, red cross: fell), the measured boundaries (black ticks), and the
domain `gait analyze` predicts (blue band, the same for every ground: the
map knows no ground). The PNG is written to a temporary name, then renamed.
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_io import json_to_png_main, save_png  # noqa: E402


def draw(doc, out):
    grounds = doc["grounds"]
    pred = doc.get("predicted") or {}
    fig, ax = plt.subplots(figsize=(8, 1.2 + 0.8 * len(grounds)), dpi=110)
    lo, hi = pred.get("zeta_scale_lo"), pred.get("zeta_scale_hi")
    if isinstance(lo, (int, float)) and isinstance(hi, (int, float)):
        ax.axvspan(lo, hi, color="#9ecae1", alpha=0.5, label=f"predicted D_p: ({lo:.3f}, {hi:.3f})")
    ax.axvline(1.0, color="#555555", lw=0.8, ls=":")
    labelled_mu = False
    for i, g in enumerate(grounds):
        ok = [r["zeta_scale"] for r in g["runs"] if r["status"] == "completed"]
        bad = [r["zeta_scale"] for r in g["runs"] if r["status"] != "completed"]
        ax.plot(ok, [i] * len(ok), "o", color="#2ca02c", ms=4, label="completed" if i == 0 else None)
        ax.plot(bad, [i] * len(bad), "x", color="#d62728", ms=5, label="fell" if i == 0 else None)
        at_mu = g.get("predicted_at_plant_mu") or {}
        if isinstance(at_mu.get("zeta_scale_hi"), (int, float)) and at_mu.get("mu") != pred.get("mu"):
            ax.plot([at_mu["zeta_scale_hi"]] * 2, [i - 0.25, i + 0.25], color="#3182bd", ls="--", lw=1.5,
                    label="predicted upper bound at the plant's μ" if not labelled_mu else None)
            labelled_mu = True
        for b in g["boundaries"]:
            ax.plot([b["zeta_scale"]] * 2, [i - 0.3, i + 0.3], "k-", lw=2)
            ax.annotate(f"{b['zeta_scale']:.3f}", (b["zeta_scale"], i + 0.32), ha="center", fontsize=7)
    ax.set_yticks(range(len(grounds)), [g["ground"] for g in grounds])
    ax.set_ylim(-0.6, len(grounds) - 0.3)
    ax.set_xlabel("initial.zeta_scale = ζ0 / ζ0*  (ζ0/ζ0* = √(η/η*))")
    ax.set_title(f"Poincaré domain vs MuJoCo: law (40), survive {doc['max_steps']} steps, "
                 f"boundaries to {doc['resolution']}", fontsize=9)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=4)
    fig.tight_layout()
    save_png(fig, out)


def main(argv):
    return json_to_png_main(argv, "plot_domain.py", "DOMAIN", draw)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
