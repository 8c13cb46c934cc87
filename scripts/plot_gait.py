#!/usr/bin/env python3
"""Plots of a seed 002 gait analysis (called by `fivelink gait analyze --plots DIR`).

Reads DIR/gait_samples.csv and DIR/return_map.csv written by
gait::writeGaitCsv and writes, in DIR:
  q_d.png        q_d(s) for all five absolute angles (rad)
  phi2.png       phi2(s) of seed eq. (15)
  sdot.png       sdot(s) on the periodic orbit, eq. (26)
  forces.png     F_t(s), F_n(s) and |F_t|/F_n, eqs. (23)-(29)
  return_map.png eta_{k+1} = p(eta_k) with the identity line (seed Fig. 3)
Usage: plot_gait.py DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_io import save_png  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"plot_gait.py: {path}: no rows")
    return {k: [float(r[k]) if r[k] not in ("", "nan") else float("nan") for r in rows]
            for k in rows[0]}


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    save_png(fig, path, dpi=110)


def main():
    if len(sys.argv) != 2:
        raise SystemExit("usage: plot_gait.py DIR")
    d = sys.argv[1]
    g = read_csv(os.path.join(d, "gait_samples.csv"))
    rm = read_csv(os.path.join(d, "return_map.csv"))
    s = g["s"]

    fig, ax = plt.subplots(figsize=(6, 4))
    names = ["stance shank", "stance thigh", "torso", "swing thigh", "swing shank"]
    for i, n in enumerate(names):
        ax.plot(s, g[f"q{i + 1}"], label=f"θ{i + 1} {n}")
    ax.set_xlabel("s")
    ax.set_ylabel("q_d(s) (rad, absolute)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    save(fig, d, "q_d.png")

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(s, g["phi2"])
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("s")
    ax.set_ylabel("φ2(s) ((kg m²/s)²)")
    ax.set_title("seed 002 eq. (15)")
    ax.grid(alpha=0.3)
    save(fig, d, "phi2.png")

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(s, g["sdot"])
    ax.set_xlabel("s")
    ax.set_ylabel("ṡ (1/s) on the orbit η*")
    ax.grid(alpha=0.3)
    save(fig, d, "sdot.png")

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    a1.plot(s, g["Ft"], label="F_t")
    a1.plot(s, g["Fn"], label="F_n")
    a1.set_ylabel("ground reaction (N)")
    a1.legend()
    a1.grid(alpha=0.3)
    ratio = [abs(t) / n if n > 0 else float("nan") for t, n in zip(g["Ft"], g["Fn"])]
    a2.plot(s, ratio)
    a2.set_xlabel("s")
    a2.set_ylabel("|F_t| / F_n")
    a2.grid(alpha=0.3)
    save(fig, d, "forces.png")

    fig, ax = plt.subplots(figsize=(5, 5))
    ax.plot(rm["eta_k"], rm["eta_k1"], label="p(η) = Δζ² η − φ2(1)")
    ax.plot(rm["eta_k"], rm["eta_k"], "k--", lw=0.8, label="identity")
    es = rm["eta_star"][0]
    if es == es:
        ax.plot([es], [es], "ro", label=f"η* = {es:.2f}")
    lo, hi = rm["domain_lo"][0], rm["domain_hi"][0]
    if lo == lo:
        ax.axvspan(max(lo, 0.0), min(hi, max(rm["eta_k"])), color="g", alpha=0.08, label="D_p")
    ax.set_xlabel("η_k")
    ax.set_ylabel("η_{k+1}")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, d, "return_map.png")


if __name__ == "__main__":
    main()
