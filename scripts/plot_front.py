#!/usr/bin/env python3
"""Plot of the gait front: python3 scripts/plot_front.py DIR.

Reads DIR/front.json (written by `fivelink gait front` and the main job) and
writes DIR/front.png: top, the actuator work per step against Δζ² for each
posture mode, each point labelled "engine/predicted" steps at the named
tolerance; bottom, the steps to converge against Δζ² (predicted as lines,
MuJoCo-measured as markers, at every reported tolerance) with the seed's
"about 4 steps" as a horizontal line. The PNG is written to a temporary
name and renamed.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_io import save_png  # noqa: E402

COLORS = {"table2": "tab:blue", "free": "tab:orange"}


def main(argv):
    if len(argv) != 2:
        print("usage: plot_front.py DIR", file=sys.stderr)
        return 2
    d = argv[1]
    path = os.path.join(d, "front.json")
    try:
        with open(path) as f:
            front = json.load(f)
    except (OSError, ValueError) as e:
        print(f"plot_front.py: {path}: {e}", file=sys.stderr)
        return 1
    tol = front["tolerance"]
    key = f"{tol:g}"
    fig, (ax_w, ax_s) = plt.subplots(2, 1, figsize=(8, 8), sharex=True)
    for mode in ("table2", "free"):
        pts = sorted((p for p in front["points"] if p["postures"] == mode),
                     key=lambda p: p["delta_zeta_sq"])
        if not pts:
            continue
        c = COLORS[mode]
        dz = [p["delta_zeta_sq"] for p in pts]
        ax_w.plot(dz, [p["work"] for p in pts], "o-", color=c, label=f"{mode} postures")
        for p in pts:
            e, s = p["steps_engine"], p["steps_predicted"]
            ax_w.annotate(f"{'-' if e is None else e}/{'-' if s is None else s}",
                          (p["delta_zeta_sq"], p["work"]), textcoords="offset points",
                          xytext=(4, 4), fontsize=7, color=c)
        for t, mk in zip(front["tolerances"], ("v", "o", "^")):
            k = f"{t:g}"
            sp = [p["steps_predicted_by_tol"][k] for p in pts]
            se = [p["steps_engine_by_tol"][k] for p in pts]
            lw = 1.8 if k == key else 0.8
            ax_s.plot(dz, [float("nan") if v is None else v for v in sp], "-", color=c, lw=lw,
                      label=f"{mode}: predicted, {100 * t:g} %")
            ax_s.plot(dz, [float("nan") if v is None else v for v in se], mk, color=c, mfc="none",
                      label=f"{mode}: MuJoCo, {100 * t:g} %")
    ax_s.axhline(4, color="k", ls=":", lw=1, label="seed 002: about 4 steps")
    ax_w.set_ylabel("actuator work per step (J)")
    ax_w.set_title(f"gait front: labels = MuJoCo/predicted steps within {100 * tol:g} % "
                   f"from {front['zeta_scale']:g} zeta0*", fontsize=9)
    ax_w.legend(fontsize=8)
    ax_w.grid(alpha=0.3)
    ax_s.set_xlabel("Δζ² (Poincaré map slope)")
    ax_s.set_ylabel("touchdowns to converge")
    ax_s.legend(fontsize=6, ncol=2)
    ax_s.grid(alpha=0.3)
    fig.tight_layout()
    out = os.path.join(d, "front.png")
    save_png(fig, out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
