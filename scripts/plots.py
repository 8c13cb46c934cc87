#!/usr/bin/env python3
"""Plots of one fivelink run: python3 scripts/plots.py RUN_DIR [--out DIR].

Reads RUN_DIR/trace.csv, RUN_DIR/schema.json and RUN_DIR/summary.json (all
written by `fivelink run`) and writes PNG figures (matplotlib, Agg backend)
into RUN_DIR/plots/ (or --out), plus plots/manifest.json: for each PNG, the
trace columns (or summary keys) every data line in it was drawn from. Each
file is written to NAME.tmp and renamed, so a crash never leaves a
half-written one. The PNG paths written are printed to stdout, one per line.

Every trace column is selected by its schema.json entry: its "quantity" and,
where one quantity has several columns, "foot", "axis", "index", "joint" or
"coordinate"; axis labels take the entry's "unit". No column name is guessed
and no quantity stands in for another. schema.json must describe exactly the
columns of trace.csv (a column without an entry, or an entry without a
column, is an error).

Quantities every run has (an error when absent): time, link_angle (index
1..5), link_rate (index 1..5), joint_torque, ground_force (foot left/right,
axis x/z), friction_ratio (foot left/right).
Quantities of some controllers only (a figure or panel without them is
skipped): phase, reference_angle (index), tracking_error.

summary.json: "zeta0" [per step] gives the ζ0 return map when it has >= 3
entries ("zeta0_predicted", the Poincaré fixed point, and "zeta0_analytic",
the analytic replay, are drawn with it), its unit from schema.json's
"summary" entry of key "zeta0"; "mu" (friction coefficient) is drawn on the
friction-ratio panel; "scenario" and "status" name the figure titles.

Figures: joint_angles.png, torques.png, ground_forces.png,
tracking_errors.png, phase_torso.png (theta3 vs dtheta3), zeta_return_map.png.
--compare OTHER_RUN_DIR writes only grf_vs_<other scenario>.png.

Exit status: 0 on success, 2 with one line "plots.py: error: ..." on stderr
when RUN_DIR, trace.csv or schema.json is missing or malformed, or a quantity
a figure needs is absent.
"""

import argparse
import csv
import json
import math
import os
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

# figure_io sits beside this file; put its folder first also when this file
# is imported by path (importlib), not run as a script.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_io import save_png, write_json_atomic  # noqa: E402

FIGURE_NAMES = ("joint_angles", "torques", "ground_forces", "tracking_errors", "phase_torso",
                "zeta_return_map")
SCHEMA_VERSION = 1
FEET = ("left", "right")
MANIFEST = "manifest.json"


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


class Schema:
    """schema.json of a run: the trace columns by quantity, the summary keys' units."""

    SELECTORS = ("foot", "axis", "index", "joint", "coordinate")

    def __init__(self, path, trace_names):
        if not os.path.isfile(path):
            raise PlotError(f"{path} is missing (written by `fivelink run`; plots select trace columns by it)")
        try:
            with open(path) as f:
                doc = json.load(f)
        except (OSError, ValueError) as e:
            raise PlotError(f"{path}: not valid JSON: {e}")
        if not isinstance(doc, dict) or doc.get("schema_version") != SCHEMA_VERSION:
            got = doc.get("schema_version") if isinstance(doc, dict) else None
            raise PlotError(f"{path}: schema_version {got!r}, this script reads {SCHEMA_VERSION}")
        trace = doc.get("trace")
        if not isinstance(trace, list):
            raise PlotError(f"{path}: \"trace\" is not a list")
        self.path = path
        self.entries = []
        self.by_column = {}
        for i, e in enumerate(trace):
            if not (isinstance(e, dict) and isinstance(e.get("column"), str) and isinstance(e.get("quantity"), str)
                    and isinstance(e.get("unit"), str)):
                raise PlotError(f"{path}: trace[{i}] needs string \"column\", \"quantity\" and \"unit\"")
            if e["column"] in self.by_column:
                raise PlotError(f"{path}: column {e['column']!r} is described twice")
            self.entries.append(e)
            self.by_column[e["column"]] = e
        missing = [n for n in trace_names if n not in self.by_column]
        if missing:
            raise PlotError(f"{path}: trace.csv column {missing[0]!r} has no entry"
                            + (f" (nor {len(missing) - 1} more)" if len(missing) > 1 else ""))
        extra = [e["column"] for e in self.entries if e["column"] not in set(trace_names)]
        if extra:
            raise PlotError(f"{path}: column {extra[0]!r} is not in trace.csv")
        self.summary_units = {}
        for e in doc.get("summary", []) or []:
            if isinstance(e, dict) and isinstance(e.get("key"), str) and isinstance(e.get("unit"), str):
                self.summary_units[e["key"]] = e["unit"]

    def select(self, quantity, **attrs):
        """Entries of `quantity` whose selector attributes equal `attrs`, in schema order."""
        return [e for e in self.entries
                if e["quantity"] == quantity and all(e.get(k) == v for k, v in attrs.items())]

    def require(self, quantity, why, **attrs):
        """Like select, but an absent quantity is an error naming what needs it."""
        out = self.select(quantity, **attrs)
        if not out:
            what = quantity + "".join(f" {k}={v}" for k, v in attrs.items())
            raise PlotError(f"{self.path}: no column of quantity {what} ({why} needs it)")
        return out

    def one(self, quantity, why, **attrs):
        out = self.require(quantity, why, **attrs)
        if len(out) > 1:
            raise PlotError(f"{self.path}: {len(out)} columns of quantity {quantity} {attrs} "
                            f"({', '.join(e['column'] for e in out)}), {why} needs one")
        return out[0]

    def summary_unit(self, key, why):
        if key not in self.summary_units:
            raise PlotError(f"{self.path}: no \"summary\" entry for key {key!r} ({why} needs its unit)")
        return self.summary_units[key]


def unit_text(unit):
    """The unit as an axis label shows it: dimensionless as "-"."""
    return "-" if unit in ("", "1") else unit


def label(text, unit):
    return f"{text} ({unit_text(unit)})"


def one_unit(entries, what):
    units = {e["unit"] for e in entries}
    if len(units) != 1:
        raise PlotError(f"{what}: columns with different units {sorted(units)} on one axis")
    return units.pop()


# ----------------------------------------------------------------------------- selection

def select_columns(schema):
    """Every column the figures draw, by quantity; raises for an absent required one."""
    sel = {"time": schema.one("time", "every figure")}
    for q, fig in (("link_angle", "joint_angles"), ("link_rate", "joint_angles")):
        sel[q] = [schema.one(q, fig, index=i) for i in range(1, 6)]
    sel["joint_torque"] = schema.require("joint_torque", "torques")
    sel["fn"] = [schema.one("ground_force", "ground_forces", foot=f, axis="z") for f in FEET]
    sel["ft"] = [schema.one("ground_force", "ground_forces", foot=f, axis="x") for f in FEET]
    sel["ratio"] = [schema.one("friction_ratio", "ground_forces", foot=f) for f in FEET]
    # Controller quantities: absent for controllers without them.
    sel["phase"] = schema.select("phase")
    sel["reference_angle"] = {i: schema.select("reference_angle", index=i) for i in range(1, 6)}
    sel["tracking_error"] = schema.select("tracking_error")
    for q in ("phase",):
        if len(sel[q]) > 1:
            raise PlotError(f"{schema.path}: {len(sel[q])} columns of quantity {q}, joint_angles needs one")
    return sel


# ----------------------------------------------------------------------------- output

def gid(**parts):
    """A line's provenance, recorded on the artist and in manifest.json:
    x=COLUMN;y=COLUMN (COLUMN may be A+B, a sum; summary:KEY[:-1] a slice of a
    summary list)."""
    return ";".join(f"{k}={v}" for k, v in parts.items())


def parse_gid(text):
    return dict(p.split("=", 1) for p in text.split(";"))


def figure_sources(fig):
    """[{axes, x, y, ...}] of every line in `fig` that carries a gid."""
    out = []
    for i, ax in enumerate(fig.axes):
        for line in ax.get_lines():
            g = line.get_gid()
            if g:
                out.append(dict(axes=i, **parse_gid(g)))
    return out


def save(fig, out_dir, name, written, manifest):
    """Writes out_dir/name.png atomically (tmp then rename); notes its sources."""
    path = os.path.join(out_dir, name + ".png")
    manifest[name + ".png"] = figure_sources(fig)
    save_png(fig, path, dpi=110)
    written.append(path)


def update_manifest(out_dir, manifest, drop=()):
    """Merges `manifest` into out_dir/manifest.json (--compare adds to a run's)."""
    path = os.path.join(out_dir, MANIFEST)
    old = {}
    if os.path.isfile(path):
        try:
            with open(path) as f:
                old = json.load(f).get("figures", {})
        except (OSError, ValueError, AttributeError):
            old = {}
    for name in drop:
        old.pop(name, None)
    old.update(manifest)
    write_json_atomic(path, {"schema_version": SCHEMA_VERSION, "figures": old})


def finite(a):
    return a is not None and np.isfinite(a).any()


def title(summary, what):
    name = summary.get("scenario")
    out = f"{what}: {name}" if isinstance(name, str) and name else what
    status = summary.get("status")
    if isinstance(status, str) and status and status != "completed":
        cat = summary.get("fall_category")
        out += f" ({status}{', ' + cat if isinstance(cat, str) and cat else ''})"
    return out


def draw(ax, cols, x, y, *args, **kw):
    """ax.plot of column y against column x, the line tagged with both."""
    line, = ax.plot(cols[x["column"]], cols[y["column"]], *args, gid=gid(x=x["column"], y=y["column"]), **kw)
    return line


def finish(fig, axes, xlabel, heading, out_dir, name, written, manifest):
    """A column of subplots: x label at the bottom, title on top, grid and legends, save."""
    for ax in axes:
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize=8, ncol=2)
    axes[-1].set_xlabel(xlabel)
    axes[0].set_title(heading)
    fig.tight_layout()
    save(fig, out_dir, name, written, manifest)


# ----------------------------------------------------------------------------- figures

def time_label(sel):
    return label("t", sel["time"]["unit"])


def plot_joint_angles(sel, cols, summary, out_dir, written, manifest):
    t = sel["time"]
    panels = [("link angle θ", sel["link_angle"]), ("link rate θ̇", sel["link_rate"])]
    if sel["phase"]:
        panels.append(("phase s", sel["phase"]))
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 2.6 * len(panels) + 0.6), squeeze=False)
    axes = axes[:, 0]
    for ax, (text, entries) in zip(axes, panels):
        for e in entries:
            line = draw(ax, cols, t, e, label=e["column"])
            if e["quantity"] == "link_angle":
                for ref in sel["reference_angle"][e["index"]]:
                    draw(ax, cols, t, ref, "--", color=line.get_color(), label=ref["column"])
        refs = [r for e in entries if e["quantity"] == "link_angle" for r in sel["reference_angle"][e["index"]]]
        ax.set_ylabel(label(text, one_unit(entries + refs, "joint_angles")))
    finish(fig, axes, time_label(sel), title(summary, "Joint angles"), out_dir, "joint_angles", written, manifest)


def plot_torques(sel, cols, summary, out_dir, written, manifest):
    cs = sel["joint_torque"]
    fig, ax = plt.subplots(figsize=(8, 3.6))
    for e in cs:
        draw(ax, cols, sel["time"], e, label=e.get("joint", e["column"]))
    ax.set_ylabel(label("joint torque", one_unit(cs, "torques")))
    finish(fig, [ax], time_label(sel), title(summary, "Joint torques"), out_dir, "torques", written, manifest)


def plot_ground_forces(sel, cols, summary, out_dir, written, manifest):
    t = sel["time"]
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 8.4))
    panels = (("fn", "normal force Fz on the foot"), ("ft", "tangential force Fx on the foot"),
              ("ratio", "friction ratio |Ft|/Fn"))
    for ax, (key, text) in zip(axes, panels):
        for e in sel[key]:
            draw(ax, cols, t, e, label=f"{e['foot']} ({e['column']})")
        ax.set_ylabel(label(text, one_unit(sel[key], "ground_forces")))
    mu = summary.get("mu")
    if isinstance(mu, (int, float)) and math.isfinite(mu):
        axes[2].axhline(mu, color="k", ls=":", label=f"μ = {mu:g}")
    finish(fig, axes, time_label(sel), title(summary, "Ground reaction forces per foot"), out_dir,
           "ground_forces", written, manifest)


def plot_tracking_errors(sel, cols, summary, out_dir, written, manifest):
    cs = sel["tracking_error"]
    if not cs:
        return  # a controller without a tracked reference
    groups = {}
    for e in cs:
        groups.setdefault(e["unit"], []).append(e)
    fig, axes = plt.subplots(len(groups), 1, sharex=True, figsize=(8, 2.8 * len(groups) + 0.6), squeeze=False)
    axes = axes[:, 0]
    for ax, (unit, entries) in zip(axes, sorted(groups.items())):
        for e in entries:
            draw(ax, cols, sel["time"], e, label=e["column"])
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_ylabel(label("tracking error", unit))
    finish(fig, axes, time_label(sel), title(summary, "Tracking errors"), out_dir, "tracking_errors", written,
           manifest)


def plot_phase_torso(sel, cols, summary, out_dir, written, manifest):
    th, dth = sel["link_angle"][2], sel["link_rate"][2]  # index 3: the torso
    x, y = cols[th["column"]], cols[dth["column"]]
    ok = np.flatnonzero(np.isfinite(x) & np.isfinite(y))
    if not len(ok):
        raise PlotError(f"trace.csv: {th['column']} and {dth['column']} have no finite row (phase_torso)")
    fig, ax = plt.subplots(figsize=(6, 5))
    draw(ax, cols, th, dth, lw=0.9, label=f"{th['column']}, {dth['column']} (torso)")
    ax.plot(x[ok[0]], y[ok[0]], "go", label="start")
    ax.plot(x[ok[-1]], y[ok[-1]], "rs", label="end")
    ax.set_xlabel(label("torso angle θ3", th["unit"]))
    ax.set_ylabel(label("torso rate θ̇3", dth["unit"]))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title(summary, "Torso phase portrait"))
    fig.tight_layout()
    save(fig, out_dir, "phase_torso", written, manifest)


def summary_series(summary, key):
    z = summary.get(key)
    if not isinstance(z, list):
        return None
    try:
        return np.array([float("nan") if e is None else float(e) for e in z])
    except (TypeError, ValueError):
        raise PlotError(f"summary.json: {key!r} is not a list of numbers")


def plot_zeta_return_map(schema, summary, out_dir, written, manifest):
    z = summary_series(summary, "zeta0")
    if z is None or len(z) < 3 or np.isfinite(z).sum() < 3:
        return  # fewer than 3 steps (or not a walking run): no map
    unit = unit_text(schema.summary_unit("zeta0", "zeta_return_map"))
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(10, 4.6))
    ax0.plot(z[:-1], z[1:], "o-", ms=4, label="ζ0[k] → ζ0[k+1]", gid=gid(x="summary:zeta0[:-1]", y="summary:zeta0[1:]"))
    ax0.plot(z[0], z[1], "go", label="first step")
    lo, hi = np.nanmin(z), np.nanmax(z)
    pad = 0.1 * (hi - lo) if hi > lo else max(1.0, abs(hi)) * 0.1
    ax0.plot([lo - pad, hi + pad], [lo - pad, hi + pad], "k--", lw=0.8, label="identity ζ0[k+1] = ζ0[k]")
    # ζ0*: the gait's Poincaré fixed point.
    star = summary.get("zeta0_predicted")
    if isinstance(star, (int, float)) and math.isfinite(star):
        ax0.plot(star, star, "r*", ms=12, label=f"Poincaré fixed point ζ0* = {star:.4g}")
        ax1.axhline(star, color="r", ls=":", label="ζ0*")
    # The same start in the analytic hybrid simulation (rigid impacts, pinned foot).
    a = summary_series(summary, "zeta0_analytic")
    if a is not None and len(a) >= 3:
        ax0.plot(a[:-1], a[1:], "s", ms=3, color="0.5", label="analytic replay",
                 gid=gid(x="summary:zeta0_analytic[:-1]", y="summary:zeta0_analytic[1:]"))
        ax1.plot(np.arange(len(a)), a, "s-", ms=3, color="0.5", lw=0.8, label="analytic replay",
                 gid=gid(x="step", y="summary:zeta0_analytic"))
    ax0.set_xlabel(f"ζ0[k] ({unit})")
    ax0.set_ylabel(f"ζ0[k+1] ({unit})")
    ax0.set_aspect("equal", adjustable="datalim")
    ax0.grid(True, alpha=0.3)
    ax0.legend(loc="best", fontsize=8)
    ax0.set_title(title(summary, "ζ0 return map"))
    ax1.plot(np.arange(len(z)), z, "o-", ms=4, label="ζ0 per step", gid=gid(x="step", y="summary:zeta0"))
    ax1.set_xlabel("step k (-)")
    ax1.set_ylabel(f"ζ0 ({unit})")
    ax1.grid(True, alpha=0.3)
    ax1.legend(loc="best", fontsize=8)
    fig.tight_layout()
    save(fig, out_dir, "zeta_return_map", written, manifest)


# ----------------------------------------------------------------------------- runs

def load_run(run_dir):
    """(names, cols, schema, summary) of a run directory; errors are PlotError."""
    if not os.path.isdir(run_dir):
        raise PlotError(f"run directory {run_dir} does not exist")
    trace = os.path.join(run_dir, "trace.csv")
    if not os.path.isfile(trace):
        raise PlotError(f"{trace} is missing (expected a run directory written by `fivelink run`)")
    names, cols = load_trace(trace)
    schema = Schema(os.path.join(run_dir, "schema.json"), names)
    summary = load_summary(os.path.join(run_dir, "summary.json"))
    return names, cols, schema, summary


def walked_steps(summary):
    """summary.json's per_step list (top level or under metrics), [] if absent."""
    return summary.get("per_step") or summary.get("metrics", {}).get("per_step") or []


def plot_grf_comparison(run_dir, other_dir, out_dir, written, manifest, step=5):
    """Seed 002 Fig. 12: total ground force of this run over one step (from a
    touchdown to the next), overlaid on another run's (e.g. the rigid one),
    time from the touchdown. The same touchdown index in both runs."""
    runs = []
    for src, d in (("run", run_dir), ("other", other_dir)):
        _, cols, schema, summary = load_run(d)
        steps = walked_steps(summary)
        if len(steps) < 2:
            raise PlotError(f"{d}: fewer than 2 walked steps, nothing to compare")
        t = schema.one("time", "--compare")
        fn = [schema.one("ground_force", "--compare", foot=f, axis="z") for f in FEET]
        ft = [schema.one("ground_force", "--compare", foot=f, axis="x") for f in FEET]
        label_ = summary.get("scenario", os.path.basename(os.path.normpath(d)))
        runs.append((src, label_, cols, steps, t, fn, ft))
    k = min(step, min(len(r[3]) for r in runs) - 2)  # one touchdown index for both
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 6.4))
    for src, label_, cols, steps, t, fn, ft in runs:
        t0, t1 = steps[k]["t_touchdown"], steps[k + 1]["t_touchdown"]
        tt = cols[t["column"]]
        sel = (tt >= t0 - 0.05) & (tt <= t1)
        # The trace keeps every record.trace_every-th engine step, so a short
        # impact peak is undersampled; the legend gives the exact one: the
        # per-step peaks of the step ending at this touchdown (the impact
        # before its detection) and of the plotted step.
        peaks = [st.get("peak_normal_force") for st in (steps[k], steps[k + 1])]
        peaks = [p for p in peaks if isinstance(p, (int, float))]
        extra = f", peak Fn {max(peaks):.0f} {fn[0]['unit']}" if peaks else ""
        for ax, es in ((axes[0], fn), (axes[1], ft)):
            total = np.sum([cols[e["column"]] for e in es], axis=0)
            ax.plot(tt[sel] - t0, total[sel], label=label_ + (extra if es is fn else ""),
                    gid=gid(src=src, x=f"{t['column']}-t_touchdown[{k}]",
                            y="+".join(e["column"] for e in es)))
    axes[0].set_ylabel(label("vertical ground force, both feet", one_unit(runs[0][5] + runs[1][5], "--compare")))
    axes[1].set_ylabel(label("horizontal ground force, both feet", one_unit(runs[0][6] + runs[1][6], "--compare")))
    axes[1].set_xlabel(f"t since touchdown {k + 1} ({unit_text(runs[0][4]['unit'])}); "
                       "traces decimated, peaks exact in the legend")
    for ax in axes:
        ax.axvline(0.0, color="k", ls=":", lw=0.8)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[0].set_title(f"Ground reaction forces over one step (seed 002 Fig. 12)\n{runs[0][1]} vs {runs[1][1]}")
    fig.tight_layout()
    save(fig, out_dir, "grf_vs_" + runs[1][1], written, manifest)


def make_plots(run_dir, out_dir=None):
    """Writes every figure of the run; returns the list of paths written."""
    _, cols, schema, summary = load_run(run_dir)
    sel = select_columns(schema)  # every needed column before any figure is drawn
    if not finite(cols[sel["time"]["column"]]):
        raise PlotError(f"trace.csv: time column {sel['time']['column']!r} has no finite value")
    out_dir = out_dir or os.path.join(run_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    written, manifest = [], {}
    plot_joint_angles(sel, cols, summary, out_dir, written, manifest)
    plot_torques(sel, cols, summary, out_dir, written, manifest)
    plot_ground_forces(sel, cols, summary, out_dir, written, manifest)
    plot_tracking_errors(sel, cols, summary, out_dir, written, manifest)
    plot_phase_torso(sel, cols, summary, out_dir, written, manifest)
    plot_zeta_return_map(schema, summary, out_dir, written, manifest)
    update_manifest(out_dir, manifest, drop=[n + ".png" for n in FIGURE_NAMES])
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(prog="plots.py", description="PNG plots of a fivelink run directory.")
    ap.add_argument("run_dir", help="directory holding trace.csv, schema.json and summary.json")
    ap.add_argument("--out", help="output directory (default RUN_DIR/plots)")
    ap.add_argument("--compare", metavar="OTHER_RUN_DIR",
                    help="only write plots/grf_vs_<other>.png: this run's ground forces over one step "
                         "next to another run's (seed 002 Fig. 12)")
    args = ap.parse_args(argv)
    try:
        if args.compare:
            out_dir = args.out or os.path.join(args.run_dir, "plots")
            written, manifest = [], {}
            if not os.path.isdir(args.run_dir):
                raise PlotError(f"run directory {args.run_dir} does not exist")
            os.makedirs(out_dir, exist_ok=True)
            plot_grf_comparison(args.run_dir, args.compare, out_dir, written, manifest)
            update_manifest(out_dir, manifest)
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
