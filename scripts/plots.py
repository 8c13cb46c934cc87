#!/usr/bin/env python3
"""Plots of one fivelink run: python3 scripts/plots.py RUN_DIR [--out DIR].

Reads RUN_DIR/trace.csv (required) and RUN_DIR/summary.json (optional) and
writes PNG figures (matplotlib, Agg backend) into RUN_DIR/plots/ (or --out).
Each figure is written to NAME.png.tmp and renamed, so a crash never leaves a
half-written PNG. The paths written are printed to stdout, one per line.
Missing columns are skipped: every figure is drawn from what exists, and a
figure with no data is not written. Exit status: 0 on success, 2 (with one
line "plots.py: error: ..." on stderr) when RUN_DIR or trace.csv is missing or
trace.csv has no data rows.

trace.csv: one header row, then one row per control step; numbers, empty or
"nan" cells are NaN. Columns are found by name, so the harness picks exact
names within these conventions (a column may carry its unit in brackets,
"err_xh[m]", which overrides the default unit):

  t                      time, s (if absent, the row index is used)
  theta1 .. theta5       absolute link angles, rad (chain order: 1 stance
                         shank, 2 stance thigh, 3 torso, 4 swing thigh, 5
                         swing shank)
  dtheta1 .. dtheta5     link rates, rad/s
  ref_<col>              reference of <col> (e.g. ref_theta3): dashed overlay
  s                      gait phase variable, -
  tau_<joint>            joint torques, N m (e.g. tau_l_hip, tau_r_knee)
  fz_<foot> or fn_<foot> normal ground force on foot <foot>, N (e.g. fz_l)
  fx_<foot> or ft_<foot> tangential ground force on foot <foot>, N
  ratio_<foot>, fr_<foot>, mu_<foot>, friction_ratio_<foot>
                         friction ratio |Ft|/Fn, - (if absent it is computed
                         from the forces where Fn > 1 N)
  err_<name>             tracking error, unit from brackets, else rad when
                         <name> has "theta"/"q" (rad/s for "dtheta"/"dq"),
                         m when it starts with x/y/z/p/h, else "-"

summary.json (optional): "zeta0": [ζ0 per step, kg m²/s] gives the ζ0 return
map (ζ0[k+1] vs ζ0[k] with the identity line) when it has >= 3 entries;
"zeta0_star" (cyclic value) is marked if present; "mu" (friction coefficient)
is drawn on the friction-ratio plot; "scenario" names the figure titles.

Figures: joint_angles.png, torques.png, ground_forces.png,
tracking_errors.png, phase_torso.png (theta3 vs dtheta3), zeta_return_map.png.
"""

import argparse
import csv
import json
import math
import os
import re
import sys

try:
    import matplotlib
except ImportError:  # e.g. a pyenv shim python3 without Debian's python3-matplotlib
    _SYS_PY = "/usr/bin/python3"
    if (__name__ == "__main__" and os.path.exists(_SYS_PY)
            and os.path.realpath(sys.executable) != os.path.realpath(_SYS_PY)):
        os.execv(_SYS_PY, [_SYS_PY] + sys.argv)
    sys.stderr.write("plots.py: error: matplotlib is not available (Debian package python3-matplotlib)\n")
    sys.exit(2)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FIGURE_NAMES = ("joint_angles", "torques", "ground_forces", "tracking_errors", "phase_torso",
                "zeta_return_map")


class PlotError(Exception):
    """A user-facing error: printed as one line, exit status 2."""


# ----------------------------------------------------------------------------- input

def load_trace(path):
    """Reads trace.csv into (names, {name: float array}); names keep header order."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise PlotError(f"cannot read {path}: {e.strerror}")
    if not rows or not any(c.strip() for c in rows[0]):
        raise PlotError(f"{path}: empty file, expected a header row")
    names = [c.strip() for c in rows[0]]
    data_rows = [r for r in rows[1:] if any(c.strip() for c in r)]
    if not data_rows:
        raise PlotError(f"{path}: header only, no data rows")
    cols = {n: np.full(len(data_rows), np.nan) for n in names}
    for i, r in enumerate(data_rows):
        for j, n in enumerate(names):
            if j < len(r):
                try:
                    cols[n][i] = float(r[j])
                except ValueError:
                    pass  # non-numeric cell (e.g. a label): NaN
    return names, cols


def load_summary(path):
    """summary.json as a dict, {} when absent; a malformed file is an error."""
    if not os.path.exists(path):
        return {}
    try:
        with open(path) as f:
            out = json.load(f)
    except (OSError, ValueError) as e:
        raise PlotError(f"{path}: not valid JSON: {e}")
    return out if isinstance(out, dict) else {}


# ----------------------------------------------------------------------------- naming

_UNIT_RE = re.compile(r"^(.*?)\s*\[([^\]]*)\]\s*$")


def split_unit(name):
    """'err_xh[m]' -> ('err_xh', 'm'); 'tau_l' -> ('tau_l', None)."""
    m = _UNIT_RE.match(name)
    return (m.group(1), m.group(2)) if m else (name, None)


def base(name):
    return split_unit(name)[0]


def find(names, key):
    """The column whose base name is `key`, or None."""
    for n in names:
        if base(n) == key:
            return n
    return None


def with_prefix(names, prefix):
    """Columns whose base name starts with `prefix`, in header order."""
    return [n for n in names if base(n).startswith(prefix)]


def error_unit(name):
    b, unit = split_unit(name)
    if unit is not None:
        return unit
    stem = b[len("err_"):].lower()
    if "dtheta" in stem or stem.startswith("dq"):
        return "rad/s"
    if "theta" in stem or stem.startswith("q"):
        return "rad"
    if stem[:1] in ("x", "y", "z", "p", "h"):
        return "m"
    return "-"


FN_PREFIXES = ("fz_", "fn_")
FT_PREFIXES = ("fx_", "ft_")
RATIO_PREFIXES = ("friction_ratio_", "ratio_", "fr_", "mu_")


def feet(names):
    """{foot: {'fn': col|None, 'ft': col|None, 'ratio': col|None}} by suffix."""
    out = {}
    for kind, prefixes in (("fn", FN_PREFIXES), ("ft", FT_PREFIXES), ("ratio", RATIO_PREFIXES)):
        for n in names:
            b = base(n)
            for p in prefixes:
                if b.startswith(p) and len(b) > len(p):
                    foot = b[len(p):]
                    out.setdefault(foot, {"fn": None, "ft": None, "ratio": None})
                    if out[foot][kind] is None:
                        out[foot][kind] = n
                    break
    return out


# ----------------------------------------------------------------------------- output

def save(fig, out_dir, name, written):
    """Writes out_dir/name.png atomically (tmp then rename)."""
    path = os.path.join(out_dir, name + ".png")
    tmp = path + ".tmp"
    fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    written.append(path)


def finish_column(fig, axes, xlabel, heading, out_dir, name, written):
    """A column of subplots (axes[i, 0]): x label at the bottom, title on top, save."""
    axes[-1, 0].set_xlabel(xlabel)
    axes[0, 0].set_title(heading)
    fig.tight_layout()
    save(fig, out_dir, name, written)


def finite(a):
    return a is not None and np.isfinite(a).any()


def time_axis(names, cols):
    t = find(names, "t")
    if t is not None and finite(cols[t]):
        return cols[t], "t (s)"
    n = len(next(iter(cols.values())))
    return np.arange(n, dtype=float), "sample (-)"


def title(summary, what):
    name = summary.get("scenario")
    return f"{what}: {name}" if isinstance(name, str) and name else what


# ----------------------------------------------------------------------------- figures

def plot_joint_angles(names, cols, summary, out_dir, written):
    t, tlabel = time_axis(names, cols)
    th = [c for c in (find(names, f"theta{i}") for i in range(1, 6)) if c and finite(cols[c])]
    dth = [c for c in (find(names, f"dtheta{i}") for i in range(1, 6)) if c and finite(cols[c])]
    s = find(names, "s")
    panels = [p for p in (("theta", th), ("dtheta", dth)) if p[1]]
    if s is not None and finite(cols[s]):
        panels.append(("s", [s]))
    if not panels:
        return
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 2.6 * len(panels) + 0.6), squeeze=False)
    ylabels = {"theta": "link angle θ (rad)", "dtheta": "link rate θ̇ (rad/s)", "s": "phase s (-)"}
    for ax, (kind, cs) in zip(axes[:, 0], panels):
        for c in cs:
            line, = ax.plot(t, cols[c], label=base(c))
            ref = find(names, "ref_" + base(c))
            if ref is not None and finite(cols[ref]):
                ax.plot(t, cols[ref], "--", color=line.get_color(), label=base(ref))
        ax.set_ylabel(ylabels[kind])
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8, ncol=2)
    finish_column(fig, axes, tlabel, title(summary, "Joint angles"), out_dir, "joint_angles", written)


def plot_torques(names, cols, summary, out_dir, written):
    cs = [c for c in with_prefix(names, "tau_") if finite(cols[c])]
    if not cs:
        return
    t, tlabel = time_axis(names, cols)
    fig, ax = plt.subplots(figsize=(8, 3.6))
    for c in cs:
        ax.plot(t, cols[c], label=base(c))
    units = {split_unit(c)[1] for c in cs} - {None}
    ax.set_ylabel(f"torque ({units.pop() if len(units) == 1 else 'N·m'})")
    ax.set_xlabel(tlabel)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8, ncol=2)
    ax.set_title(title(summary, "Joint torques"))
    fig.tight_layout()
    save(fig, out_dir, "torques", written)


def plot_ground_forces(names, cols, summary, out_dir, written):
    ft = feet(names)
    ft = {k: v for k, v in ft.items() if any(v[x] is not None and finite(cols[v[x]]) for x in v)}
    if not ft:
        return
    t, tlabel = time_axis(names, cols)
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 8.4))
    ratio_drawn = False
    for foot in sorted(ft):
        cfg = ft[foot]
        fn = cols[cfg["fn"]] if cfg["fn"] else None
        tang = cols[cfg["ft"]] if cfg["ft"] else None
        if fn is not None:
            axes[0].plot(t, fn, label=f"Fn {foot} ({base(cfg['fn'])})")
        if tang is not None:
            axes[1].plot(t, tang, label=f"Ft {foot} ({base(cfg['ft'])})")
        if cfg["ratio"] is not None and finite(cols[cfg["ratio"]]):
            axes[2].plot(t, cols[cfg["ratio"]], label=f"|Ft|/Fn {foot} ({base(cfg['ratio'])})")
            ratio_drawn = True
        elif fn is not None and tang is not None:
            # Computed only where the foot carries load: Fn > 1 N (below it the
            # ratio is noise from contact onset).
            with np.errstate(divide="ignore", invalid="ignore"):
                r = np.where(fn > 1.0, np.abs(tang) / fn, np.nan)
            if finite(r):
                axes[2].plot(t, r, label=f"|Ft|/Fn {foot} (computed, Fn > 1 N)")
                ratio_drawn = True
    mu = summary.get("mu")
    if isinstance(mu, (int, float)) and math.isfinite(mu):
        axes[2].axhline(mu, color="k", ls=":", label=f"μ = {mu:g}")
        ratio_drawn = True
    axes[0].set_ylabel("normal force Fn (N)")
    axes[1].set_ylabel("tangential force Ft (N)")
    axes[2].set_ylabel("friction ratio |Ft|/Fn (-)")
    axes[2].set_xlabel(tlabel)
    for ax in axes:
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize=8)
    if not ratio_drawn:
        axes[2].text(0.5, 0.5, "no friction-ratio data", ha="center", va="center", transform=axes[2].transAxes)
    axes[0].set_title(title(summary, "Ground reaction forces per foot"))
    fig.tight_layout()
    save(fig, out_dir, "ground_forces", written)


def plot_tracking_errors(names, cols, summary, out_dir, written):
    cs = [c for c in with_prefix(names, "err_") if finite(cols[c])]
    if not cs:
        return
    t, tlabel = time_axis(names, cols)
    groups = {}
    for c in cs:
        groups.setdefault(error_unit(c), []).append(c)
    fig, axes = plt.subplots(len(groups), 1, sharex=True, figsize=(8, 2.8 * len(groups) + 0.6), squeeze=False)
    for ax, (unit, gcs) in zip(axes[:, 0], sorted(groups.items())):
        for c in gcs:
            ax.plot(t, cols[c], label=base(c))
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_ylabel(f"tracking error ({unit})")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8, ncol=2)
    finish_column(fig, axes, tlabel, title(summary, "Tracking errors"), out_dir, "tracking_errors", written)


def plot_phase_torso(names, cols, summary, out_dir, written):
    th, dth = find(names, "theta3"), find(names, "dtheta3")
    if th is None or dth is None or not (finite(cols[th]) and finite(cols[dth])):
        return
    x, y = cols[th], cols[dth]
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.plot(x, y, lw=0.9, label="θ3, θ̇3 (torso)")
    ok = np.isfinite(x) & np.isfinite(y)
    idx = np.flatnonzero(ok)
    ax.plot(x[idx[0]], y[idx[0]], "go", label="start")
    ax.plot(x[idx[-1]], y[idx[-1]], "rs", label="end")
    rth, rdth = find(names, "ref_theta3"), find(names, "ref_dtheta3")
    if rth is not None and rdth is not None and finite(cols[rth]) and finite(cols[rdth]):
        ax.plot(cols[rth], cols[rdth], "k--", lw=0.8, label="reference")
    ax.set_xlabel("torso angle θ3 (rad)")
    ax.set_ylabel("torso rate θ̇3 (rad/s)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title(summary, "Torso phase portrait"))
    fig.tight_layout()
    save(fig, out_dir, "phase_torso", written)


def zeta_series(summary):
    z = summary.get("zeta0")
    if not isinstance(z, list):
        return None
    try:
        v = np.array([float("nan") if e is None else float(e) for e in z])
    except (TypeError, ValueError):
        return None
    return v


def plot_zeta_return_map(summary, out_dir, written):
    z = zeta_series(summary)
    if z is None or len(z) < 3 or np.isfinite(z).sum() < 3:
        return
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(10, 4.6))
    zk, zk1 = z[:-1], z[1:]
    ax0.plot(zk, zk1, "o-", ms=4, label="ζ0[k] → ζ0[k+1]")
    ax0.plot(zk[0], zk1[0], "go", label="first step")
    lo, hi = np.nanmin(z), np.nanmax(z)
    pad = 0.1 * (hi - lo) if hi > lo else max(1.0, abs(hi)) * 0.1
    ax0.plot([lo - pad, hi + pad], [lo - pad, hi + pad], "k--", lw=0.8, label="identity ζ0[k+1] = ζ0[k]")
    # ζ0*: the gait's Poincaré fixed point (fivelink writes zeta0_predicted).
    star = summary.get("zeta0_predicted", summary.get("zeta0_star"))
    if isinstance(star, (int, float)) and math.isfinite(star):
        ax0.plot(star, star, "r*", ms=12, label=f"Poincaré fixed point ζ0* = {star:.4g}")
        ax1.axhline(star, color="r", ls=":", label="ζ0*")
    # The same start in the analytic hybrid simulation (rigid impacts, pinned foot).
    za = summary.get("zeta0_analytic")
    if isinstance(za, list) and len(za) >= 3:
        a = np.array([float("nan") if e is None else float(e) for e in za])
        ax0.plot(a[:-1], a[1:], "s", ms=3, color="0.5", label="analytic replay")
        ax1.plot(np.arange(len(a)), a, "s-", ms=3, color="0.5", lw=0.8, label="analytic replay")
    ax0.set_xlabel("ζ0[k] (kg·m²/s)")
    ax0.set_ylabel("ζ0[k+1] (kg·m²/s)")
    ax0.set_aspect("equal", adjustable="datalim")
    ax0.grid(True, alpha=0.3)
    ax0.legend(loc="best", fontsize=8)
    ax0.set_title(title(summary, "ζ0 return map"))
    ax1.plot(np.arange(len(z)), z, "o-", ms=4, label="ζ0 per step")
    ax1.set_xlabel("step k (-)")
    ax1.set_ylabel("ζ0 (kg·m²/s)")
    ax1.grid(True, alpha=0.3)
    ax1.legend(loc="best", fontsize=8)
    fig.tight_layout()
    save(fig, out_dir, "zeta_return_map", written)


# ----------------------------------------------------------------------------- main

def walked_steps(summary):
    """summary.json's per_step list (top level or under metrics), [] if absent."""
    return summary.get("per_step") or summary.get("metrics", {}).get("per_step") or []


def plot_grf_comparison(run_dir, other_dir, out_dir, written, step=5):
    """Seed 002 Fig. 12: total ground force of this run over one step (from a
    touchdown to the next), overlaid on another run's (e.g. the rigid one),
    time from the touchdown. The same touchdown index in both runs."""
    runs = []
    for d in (run_dir, other_dir):
        trace = os.path.join(d, "trace.csv")
        if not os.path.isfile(trace):
            raise PlotError(f"{trace} is missing (--compare needs two run directories)")
        names, cols = load_trace(trace)
        summary = load_summary(os.path.join(d, "summary.json"))
        steps = walked_steps(summary)
        if len(steps) < 2:
            raise PlotError(f"{d}: fewer than 2 walked steps, nothing to compare")
        ft = feet(names)
        fn_cols = [v["fn"] for v in ft.values() if v["fn"]]
        ft_cols = [v["ft"] for v in ft.values() if v["ft"]]
        if not fn_cols or not ft_cols:
            raise PlotError(f"{trace}: no per-foot force columns (fz_*, fx_*) to compare")
        label = summary.get("scenario", os.path.basename(os.path.normpath(d)))
        runs.append((label, names, cols, steps, fn_cols, ft_cols))
    k = min(step, min(len(r[3]) for r in runs) - 2)  # one touchdown index for both
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 6.4))
    for label, names, cols, steps, fn_cols, ft_cols in runs:
        t0, t1 = steps[k]["t_touchdown"], steps[k + 1]["t_touchdown"]
        t, _ = time_axis(names, cols)
        fn = np.sum([cols[c] for c in fn_cols], axis=0)
        tang = np.sum([cols[c] for c in ft_cols], axis=0)
        sel = (t >= t0 - 0.05) & (t <= t1)
        # The trace keeps every record.trace_every-th engine step, so a short
        # impact peak is undersampled; the legend gives the exact one: the
        # per-step peaks of the step ending at this touchdown (the impact
        # before its detection) and of the plotted step.
        peaks = [st.get("peak_normal_force") for st in (steps[k], steps[k + 1])]
        peaks = [p for p in peaks if isinstance(p, (int, float))]
        peak = max(peaks) if peaks else None
        extra = f", peak Fn {peak:.0f} N" if isinstance(peak, (int, float)) else ""
        axes[0].plot(t[sel] - t0, fn[sel], label=label + extra)
        axes[1].plot(t[sel] - t0, tang[sel], label=label)
    axes[0].set_ylabel("vertical ground force, both feet (N)")
    axes[1].set_ylabel("horizontal ground force, both feet (N)")
    axes[1].set_xlabel(f"t since touchdown {k + 1} (s); traces decimated, peaks exact in the legend")
    for ax in axes:
        ax.axvline(0.0, color="k", ls=":", lw=0.8)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[0].set_title(f"Ground reaction forces over one step (seed 002 Fig. 12)\n{runs[0][0]} vs {runs[1][0]}")
    fig.tight_layout()
    save(fig, out_dir, "grf_vs_" + runs[1][0], written)


def make_plots(run_dir, out_dir=None):
    """Writes every figure the data allows; returns the list of paths written."""
    if not os.path.isdir(run_dir):
        raise PlotError(f"run directory {run_dir} does not exist")
    trace = os.path.join(run_dir, "trace.csv")
    if not os.path.isfile(trace):
        raise PlotError(f"{trace} is missing (expected a run directory written by `fivelink run`)")
    names, cols = load_trace(trace)
    summary = load_summary(os.path.join(run_dir, "summary.json"))
    out_dir = out_dir or os.path.join(run_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    written = []
    plot_joint_angles(names, cols, summary, out_dir, written)
    plot_torques(names, cols, summary, out_dir, written)
    plot_ground_forces(names, cols, summary, out_dir, written)
    plot_tracking_errors(names, cols, summary, out_dir, written)
    plot_phase_torso(names, cols, summary, out_dir, written)
    plot_zeta_return_map(summary, out_dir, written)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(prog="plots.py", description="PNG plots of a fivelink run directory.")
    ap.add_argument("run_dir", help="directory holding trace.csv and (optionally) summary.json")
    ap.add_argument("--out", help="output directory (default RUN_DIR/plots)")
    ap.add_argument("--compare", metavar="OTHER_RUN_DIR",
                    help="only write plots/grf_vs_<other>.png: this run's ground forces over one step "
                         "next to another run's (seed 002 Fig. 12)")
    args = ap.parse_args(argv)
    try:
        if args.compare:
            out_dir = args.out or os.path.join(args.run_dir, "plots")
            os.makedirs(out_dir, exist_ok=True)
            written = []
            plot_grf_comparison(args.run_dir, args.compare, out_dir, written)
            paths = written
        else:
            paths = make_plots(args.run_dir, args.out)
        for p in paths:
            print(p)
    except PlotError as e:
        sys.stderr.write(f"plots.py: error: {e}\n")
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
