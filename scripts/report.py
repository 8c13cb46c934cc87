#!/usr/bin/env python3
"""The main job's report: python3 scripts/report.py OUT_DIR [--claims FILE] [--docs ROOT].

Writes OUT_DIR/index.html, one static page (no server, no network: every
image and link is a relative path into OUT_DIR, the stylesheet is inline)
from what `fivelink suite` wrote there:

- the header: commit (git, of the repository this script is in), date,
  machine, and the wall time per section (the "time per section" block of
  suite.txt, so every section the suite times appears);
- the suite table (suite.json, and each run's summary.json / schema.json):
  status, key numbers with units, a stick-diagram thumbnail;
- a card per run folder (a folder with summary.json naming a `scenario`):
  stick diagram, walk.mp4 / walk.webm / walk.gif when present, plots/*.png
  (captioned from plots/manifest.json), a strip of frames;
- a section per sweep (every folder under OUT_DIR with results.csv and
  summary.json): counts, the tables of docs/report_views.toml
  (scripts/report_views.py), the metric percentiles, the per-run table,
  every PNG in the folder, and a robustness map's DIR.png beside the folder
  (OUT_DIR/maps/NAME.png next to OUT_DIR/maps/NAME/);
- the gait front (OUT_DIR/gait_front, scripts/report_front.py): front.png and
  a table of its points with units;
- the robustness leaderboard (OUT_DIR/cards, scripts/report_cards.py): the
  table of controllers × families, the best of each column marked, each row
  and cell linking to its card, and every card.png;
- law (40) against HZD (scripts/report_hzd.py): peak torque, work, cost of
  transport, the maps' rates, the fixed point's offset, the stair and soft
  runs and the cards, side by side;
- every other folder or JSON file under OUT_DIR as a generic section
  (its JSON flattened to a table, its PNGs, links to the rest);
- the papers' claims (docs/claims.toml, scripts/report_claims.py), each
  with the paper's value, this run's value, the rule and the verdict;
- the docs numbers this run disagrees with (scripts/report_docs_check.py).

Prints the disagreeing docs numbers (one per line, "docs: ...") and then
the path of index.html. Exit status 0; 2 with one line "report.py: error:
..." on stderr when OUT_DIR or the claims file cannot be read.
"""
import argparse
import csv
import datetime
import glob
import json
import os
import platform
import re
import socket
import subprocess
import sys
import tomllib
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import report_audit  # noqa: E402
import report_cards  # noqa: E402
import report_claims  # noqa: E402
import report_docs_check  # noqa: E402
import report_front  # noqa: E402
import report_hzd  # noqa: E402
import report_views  # noqa: E402
from report_format import esc, plain, sig, with_unit  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VIDEO_NAMES = ("walk.mp4", "walk.webm", "walk.gif")
FRAMES_SHOWN = 8
NOT_OUTPUTS = ("reference",)  # renders/reference: the repository's reference images, not this run's
RESULTS_ROWS_INLINE = 40  # larger sweeps put their per-run table in a collapsed <details>

# Key numbers of the suite table: (key in summary.json, label, scale, unit when
# schema.json gives none, unit after scaling). The first four present are shown.
KEY_NUMBERS = (
    ("metrics.zeta0_converged", "ζ0 converged", 1.0, "kg·m²/s", None),
    ("metrics.zeta0_offset", "ζ0 − ζ0*", 100.0, "1", "%"),
    ("metrics.steps_to_converge", "steps to converge", 1.0, "steps", None),
    ("metrics.steps_to_reconverge", "steps to re-converge", 1.0, "steps", None),
    ("metrics.max_abs_error.x_h", "max |e x_h|", 1000.0, "m", "mm"),
    ("metrics.max_abs_error.y_h", "max |e y_h|", 1000.0, "m", "mm"),
    ("metrics.max_abs_error.theta3", "max |e θ3|", 1.0, "rad", None),
    ("metrics.max_friction_ratio_steady", "needed μ (steady)", 1.0, "1", None),
    ("metrics.max_friction_ratio_single_support", "needed μ (single support)", 1.0, "1", None),
    ("metrics.min_hip_height", "min hip height", 1.0, "m", None),
)

STYLE = """
:root { --ok: #1a7f37; --bad: #b3261e; --na: #6b6b6b; --line: #d0d7de; --bg2: #f6f8fa; }
body { font: 15px/1.45 system-ui, sans-serif; max-width: 78rem; margin: 0 auto; padding: 1rem 1.5rem; color: #1f2328; }
h1 { font-size: 1.6rem; margin-bottom: .2rem; } h2 { border-bottom: 1px solid var(--line); padding-bottom: .2rem; margin-top: 2rem; }
h3 { margin-bottom: .3rem; }
table { border-collapse: collapse; margin: .5rem 0 1rem; font-size: .9rem; }
caption { text-align: left; font-weight: 600; padding: .2rem 0; }
th, td { border: 1px solid var(--line); padding: .25rem .5rem; text-align: left; vertical-align: top; }
th { background: var(--bg2); } td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.scroll { overflow-x: auto; max-width: 100%; }
img { max-width: 100%; height: auto; } img.thumb { max-width: 14rem; max-height: 6rem; }
figure { display: inline-block; margin: .3rem; vertical-align: top; max-width: 24rem; }
figure.wide { display: block; max-width: 100%; } figure.wide img { max-height: 22rem; width: auto; }
figure.media { max-width: 48%; } figure.media img, figure.media video { max-height: 20rem; width: auto; max-width: 100%; } figcaption { font-size: .8rem; color: #57606a; }
.frames img { width: 9rem; margin: .1rem; }
.card { border: 1px solid var(--line); border-radius: 6px; padding: .2rem 1rem .8rem; margin: 1rem 0; break-inside: avoid-page; }
.status, .verdict { font-weight: 600; padding: 0 .35rem; border-radius: 3px; white-space: nowrap; }
.status-completed, .v-reproduced { color: #fff; background: var(--ok); }
.status-fell, .status-diverged, .status-error, .v-not-reproduced { color: #fff; background: var(--bad); }
.v-not-applicable, .status-unknown { color: #fff; background: var(--na); }
code { font-size: .85em; background: var(--bg2); padding: 0 .2rem; }
nav ul { columns: 3 16rem; } dl.meta { display: grid; grid-template-columns: max-content 1fr; gap: 0 1rem; }
dl.meta dt { font-weight: 600; }
@media print {
  @page { size: A4; margin: 12mm; }
  body { max-width: none; font-size: 9pt; padding: 0; } nav { display: none; }
  .scroll { overflow: visible; } table { font-size: 7.5pt; width: 100%; } th, td { padding: .1rem .25rem; }
  tr, figure, h2, h3, h4 { break-inside: avoid; } h2, h3, h4 { break-after: avoid; }
  img.thumb { max-width: 7rem; max-height: 4rem; } figure { max-width: 45%; } .frames img { width: 6rem; }
  .card { border: none; padding: 0; } a { color: inherit; text-decoration: none; }
  .status, .verdict { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
}
"""


class ReportError(Exception):
    pass


# ----------------------------------------------------------------------------- small readers

def read_json(path, default=None):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return default


def rel(out_dir, path):
    return os.path.relpath(path, out_dir).replace(os.sep, "/")


def href(out_dir, path):
    """A relative URL for path (percent-encoding what a file name may hold)."""
    return urllib.parse.quote(rel(out_dir, path))


def lookup(doc, key):
    return report_claims.lookup(doc, key) if isinstance(doc, dict) else None


def summary_units(schema):
    """{summary key: unit} from a run's schema.json (its "summary" entries)."""
    units = {}
    entries = (schema or {}).get("summary", [])
    if isinstance(entries, dict):
        entries = [dict(v, key=k) for k, v in entries.items() if isinstance(v, dict)]
    for e in entries if isinstance(entries, list) else []:
        if isinstance(e, dict) and "key" in e:
            units[e["key"]] = e.get("unit", "")
    return units


def status_of(summary):
    s = summary.get("status")
    if isinstance(s, str):
        return s
    if "fell" in summary:
        return "fell" if summary["fell"] else "completed"
    return "unknown"


def note_of(summary):
    """Why a run ended early, in the harness's words ('' for a completed run)."""
    for k in ("error", "status_detail", "fall_detail", "fall_reason"):
        if isinstance(summary.get(k), str) and summary[k]:
            return summary[k]
    return ""


def status_badge(status):
    return f'<span class="status status-{esc(status)}">{esc(status)}</span>'


def verdict_badge(verdict, words=None):
    """The verdict by colour and by word (a mark for a black-and-white print); `words` renames
    (reproduced, not reproduced) for other checks."""
    marks = {"reproduced": "✓", "not reproduced": "✗", "not applicable": "–"}
    word = verdict if not words else dict(zip(("reproduced", "not reproduced"), words)).get(verdict, verdict)
    return f'<span class="verdict v-{verdict.replace(" ", "-")}">{marks[verdict]} {esc(word)}</span>'



def git(*args):
    try:
        return subprocess.run(["git", "-C", ROOT, *args], capture_output=True, text=True, timeout=10,
                              check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def machine():
    cpu = ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem = ""
    try:
        with open("/proc/meminfo") as f:
            kb = int(f.readline().split()[1])
            mem = f"{kb / 1024 ** 2:.0f} GiB"
    except (OSError, ValueError, IndexError):
        pass
    return ", ".join(x for x in (socket.gethostname(), platform.system() + " " + platform.machine(),
                                 cpu, f"{os.cpu_count()} cores", mem) if x)


SECTION_LINE = re.compile(r"^\s+(.+?)\s+([0-9.]+)\s+s\s*$")


def sections(out_dir):
    """[(section, seconds)] from the "time per section" block of suite.txt."""
    out, inside = [], False
    try:
        with open(os.path.join(out_dir, "suite.txt")) as f:
            for line in f:
                if line.strip() == "time per section":
                    inside = True
                    continue
                if inside:
                    m = SECTION_LINE.match(line)
                    if not m:
                        break
                    out.append((m.group(1), float(m.group(2))))
    except OSError:
        pass
    return out


def is_run_dir(d):
    s = read_json(os.path.join(d, "summary.json"))
    return isinstance(s, dict) and isinstance(s.get("scenario"), str)


def is_sweep_dir(d):
    return os.path.isfile(os.path.join(d, "results.csv")) and os.path.isfile(os.path.join(d, "summary.json"))


# ----------------------------------------------------------------------------- sections

def header(out_dir):
    commit = git("rev-parse", "--short=12", "HEAD") or "unknown (not a git checkout)"
    if commit and git("status", "--porcelain", "--untracked-files=no"):
        commit += " (with uncommitted changes)"
    subject = git("log", "-1", "--format=%s")
    suite_json = os.path.join(out_dir, "suite.json")
    when = datetime.datetime.fromtimestamp(os.path.getmtime(suite_json), datetime.timezone.utc) \
        if os.path.exists(suite_json) else datetime.datetime.now(datetime.timezone.utc)
    secs = sections(out_dir)
    rows = "".join(f'<tr><td>{esc(n)}</td><td class="num">{sig(t)} s</td></tr>' for n, t in secs)
    parts = [f"<dl class=\"meta\"><dt>commit</dt><dd><code>{esc(commit)}</code> {esc(subject)}</dd>",
             f"<dt>date</dt><dd>{esc(when.strftime('%Y-%m-%d %H:%M UTC'))}</dd>",
             f"<dt>machine</dt><dd>{esc(machine())}</dd>",
             f"<dt>output</dt><dd><code>{esc(os.path.abspath(out_dir))}</code>: "
             f"<a href=\"suite.txt\">suite.txt</a>, <a href=\"suite.json\">suite.json</a></dd></dl>"]
    if secs:
        parts.append(f"<table><caption>wall time per section</caption><tr><th>section</th><th>wall time</th></tr>"
                     f"{rows}</table>")
    return "\n".join(parts)


def key_numbers(summary, units):
    out = []
    for key, label, scale, default_unit, scaled_unit in KEY_NUMBERS:
        v = lookup(summary, key)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            continue
        unit = scaled_unit or units.get(key) or units.get(key.removeprefix("metrics.")) or default_unit
        out.append((label, v * scale, unit))
        if len(out) == 4:
            break
    return out


def suite_table(out_dir, runs):
    head = "<tr><th>scenario</th><th>status</th><th>simulated</th><th>steps</th><th>wall</th>" \
           "<th>key numbers</th><th>stick diagram</th></tr>"
    rows = []
    for r in runs:
        s = r["summary"]
        nums = "<br>".join(f"{esc(label)}: {esc(with_unit(v, u))}" for label, v, u in r["keys"])
        stick = os.path.join(r["dir"], "stick.png")
        thumb = (f'<a href="{href(out_dir, stick)}"><img class="thumb" src="{href(out_dir, stick)}" '
                 f'alt="stick diagram of {esc(r["name"])}"></a>') if os.path.isfile(stick) else "–"
        wall = lookup(s, "wall_time_s")
        wall = wall if isinstance(wall, (int, float)) else lookup(s, "wall.total_s")
        note = note_of(s)
        rows.append(f'<tr id="row-{esc(r["name"])}"><td><a href="#run-{esc(r["name"])}">{esc(r["name"])}</a></td>'
                    f'<td>{status_badge(r["status"])}{"<br><small>" + esc(note) + "</small>" if note else ""}</td>'
                    f'<td class="num">{with_unit(lookup(s, "duration_s"), "s")}</td>'
                    f'<td class="num">{sig(lookup(s, "steps"))}</td>'
                    f'<td class="num">{with_unit(wall if isinstance(wall, (int, float)) else None, "s", 2)}</td>'
                    f'<td>{nums or "–"}</td><td>{thumb}</td></tr>')
    return f'<div class="scroll"><table>{head}{"".join(rows)}</table></div>'


def manifest_captions(plots_dir):
    m = read_json(os.path.join(plots_dir, "manifest.json"), {})
    out = {}
    items = m.get("figures", m) if isinstance(m, dict) else {}
    if isinstance(items, list):
        items = {e.get("file", e.get("png", "")): e for e in items if isinstance(e, dict)}
    for name, entry in (items.items() if isinstance(items, dict) else []):
        cols = set()

        def collect(o):
            if isinstance(o, dict):
                for k, v in o.items():
                    if k == "x" and v == "t":
                        continue  # time is on every plot's x axis
                    if k in ("x", "y", "column", "columns", "key", "keys", "source", "sources"):
                        cols.update([v] if isinstance(v, str) else [x for x in v if isinstance(x, str)]
                                    if isinstance(v, list) else [])
                    else:
                        collect(v)
            elif isinstance(o, list):
                for e in o:
                    collect(e)
        collect(entry)
        out[os.path.basename(str(name))] = sorted(cols)
    return out


def resolved_description(d):
    """The scenario's `description` from its scenario.resolved.toml ('' when absent)."""
    try:
        with open(os.path.join(d, "scenario.resolved.toml"), "rb") as f:
            return str(tomllib.load(f).get("description", ""))
    except (OSError, tomllib.TOMLDecodeError):
        return ""


def frames_strip(out_dir, d):
    frames = sorted(glob.glob(os.path.join(d, "frames", "*.png")))
    if not frames:
        return ""
    n = len(frames)
    pick = sorted({round(i * (n - 1) / max(1, FRAMES_SHOWN - 1)) for i in range(min(FRAMES_SHOWN, n))})
    imgs = "".join(f'<a href="{href(out_dir, frames[i])}"><img src="{href(out_dir, frames[i])}" '
                   f'alt="frame {i}"></a>' for i in pick)
    return f'<h4>frames ({n}, {len(pick)} shown)</h4><div class="frames">{imgs}</div>'


def video(out_dir, d):
    for name in VIDEO_NAMES:
        p = os.path.join(d, name)
        if os.path.isfile(p):
            u = href(out_dir, p)
            if name.endswith(".gif"):
                return f'<figure class="media"><img src="{u}" alt="video of the run"><figcaption>{name}</figcaption></figure>'
            return (f'<figure class="media"><video src="{u}" controls muted preload="metadata"></video>'
                    f'<figcaption><a href="{u}">{name}</a></figcaption></figure>')
    return ""


def run_card(out_dir, r):
    d, s = r["dir"], r["summary"]
    files = [f for f in ("summary.json", "trace.csv", "schema.json", "scenario.resolved.toml")
             if os.path.isfile(os.path.join(d, f))]
    links = ", ".join(f'<a href="{href(out_dir, os.path.join(d, f))}">{f}</a>' for f in files)
    desc = s.get("description") or resolved_description(d)
    parts = [f'<section class="card" id="run-{esc(r["name"])}"><h3>{esc(r["name"])} {status_badge(r["status"])}</h3>']
    if desc:
        parts.append(f"<p>{esc(desc)}</p>")
    if note_of(s):
        parts.append(f"<p><strong>{esc(r['status'])}:</strong> {esc(note_of(s))}</p>")
    phases = s.get("wall_time_per_phase_s")
    if isinstance(phases, dict) and phases:
        links += "; wall time per phase: " + ", ".join(
            f"{esc(k)} {sig(v, 2)} s" for k, v in phases.items() if isinstance(v, (int, float)))
    parts.append(f"<p>files: {links}</p>")
    parts.append(report_audit.audit_table(s))
    stick = os.path.join(d, "stick.png")
    if os.path.isfile(stick):
        parts.append(f'<figure class="media"><img src="{href(out_dir, stick)}" alt="stick diagram of {esc(r["name"])}">'
                     f'<figcaption>stick diagram</figcaption></figure>')
    parts.append(video(out_dir, d))
    plots_dir = os.path.join(d, "plots")
    captions = manifest_captions(plots_dir)
    for p in sorted(glob.glob(os.path.join(plots_dir, "*.png"))):
        name = os.path.basename(p)
        src = captions.get(name)
        cap = esc(name[:-4].replace("_", " ")) + (f" <small>(from {esc(', '.join(src[:6]))}"
                                                  f"{', …' if len(src) > 6 else ''})</small>" if src else "")
        parts.append(f'<figure><a href="{href(out_dir, p)}"><img src="{href(out_dir, p)}" alt="{esc(name)}"></a>'
                     f'<figcaption>{cap}</figcaption></figure>')
    parts.append(frames_strip(out_dir, d))
    parts.append("</section>")
    return "\n".join(x for x in parts if x)


MAX_AXIS_VALUES = 20  # a swept column with more distinct values is a Monte Carlo draw, left out of the table


def sweep_axes(d, header_cols):
    """The swept columns of results.csv: sweep.json's "params", else those between "seed" and "status"."""
    spec = read_json(os.path.join(d, "sweep.json"), {})
    axes = [a for a in spec.get("params", []) if isinstance(a, str)] if isinstance(spec, dict) else []
    if axes and all(a in header_cols for a in axes):
        return axes
    if "seed" in header_cols and "status" in header_cols:
        return header_cols[header_cols.index("seed") + 1:header_cols.index("status")]
    return []


def sweep_section(out_dir, d, views):
    name = rel(out_dir, d)
    sm = read_json(os.path.join(d, "summary.json"), {}) or {}
    with open(os.path.join(d, "results.csv"), newline="") as f:
        reader = csv.reader(f)
        cols = next(reader, [])
        rows = list(reader)
    counts = sm.get("status_counts") if isinstance(sm.get("status_counts"), dict) else {}
    if not counts and rows and "status" in cols:
        for r in rows:
            counts[r[cols.index("status")]] = counts.get(r[cols.index("status")], 0) + 1
    facts = [("runs", sig(sm.get("runs", len(rows))))]
    facts += [(k, sig(v)) for k, v in sorted(counts.items())]
    for k, label in (("survival_rate", "survival"), ("completed_settled", "settled"), ("wall_s", "wall")):
        if isinstance(sm.get(k), (int, float)):
            facts.append((label, sig(sm[k]) + (" s" if k == "wall_s" else "")))
    parts = [f'<section class="card" id="sweep-{esc(os.path.basename(d))}"><h3>{esc(os.path.basename(d))}</h3>',
             f'<p><code>{esc(name)}</code>: '
             + ", ".join(f'<a href="{href(out_dir, p)}">{esc(os.path.basename(p))}</a>'
                         for p in sorted(glob.glob(os.path.join(d, "*"))) if os.path.isfile(p)) + "</p>",
             "<table><tr>" + "".join(f"<th>{esc(k)}</th>" for k, _ in facts) + "</tr><tr>"
             + "".join(f'<td class="num">{esc(v)}</td>' for _, v in facts) + "</tr></table>"]
    # A robustness map's sweep folder DIR has its heat map beside it: DIR.png, DIR.json.
    beside = [p for p in (d + ".png", d + ".json") if os.path.isfile(p)]
    if beside:
        parts.append("<p>map: " + ", ".join(f'<a href="{href(out_dir, p)}">{esc(os.path.basename(p))}</a>'
                                            for p in beside) + "</p>")
    for p in [q for q in beside if q.endswith(".png")] + sorted(glob.glob(os.path.join(d, "*.png"))):
        parts.append(f'<figure class="wide"><img src="{href(out_dir, p)}" alt="{esc(os.path.basename(p))}">'
                     f'<figcaption>{esc(os.path.basename(p))}</figcaption></figure>')
    metrics = sm.get("metrics") if isinstance(sm.get("metrics"), dict) else {}
    if metrics:
        stats = ("p5", "p50", "p95", "max")
        body = "".join(f"<tr><td><code>{esc(k)}</code></td>"
                       + "".join(f'<td class="num">{sig(v.get(s)) if isinstance(v, dict) else "–"}</td>' for s in stats)
                       + f'<td class="num">{sig(v.get("count")) if isinstance(v, dict) else "–"}</td></tr>'
                       for k, v in sorted(metrics.items()))
        over = sm.get("metrics_over", "completed runs")
        parts.append(f'<details><summary>metric percentiles over {esc(over)} ({len(metrics)} metrics)</summary>'
                     f'<div class="scroll"><table><tr><th>metric</th>' + "".join(f"<th>{s}</th>" for s in stats)
                     + f"<th>count</th></tr>{body}</table></div></details>")
    dict_rows = [dict(zip(cols, r)) for r in rows]
    for v in views:
        if v["sweep"] == os.path.basename(d):
            parts.append(report_views.render(v, cols, dict_rows))
    axes = [a for a in sweep_axes(d, cols)
            if len({r[cols.index(a)] for r in rows if cols.index(a) < len(r)}) <= MAX_AXIS_VALUES]
    show = ["index"] * ("index" in cols) + axes + ["status"] * ("status" in cols)
    show += [k for k, *_ in KEY_NUMBERS if k.removeprefix("metrics.") in cols and k not in show][:4]
    show = [c if c in cols else c.removeprefix("metrics.") for c in show]
    idx = [cols.index(c) for c in show if c in cols]
    body = "".join("<tr>" + "".join((f'<td>{status_badge(r[i])}</td>' if cols[i] == "status" else
                                     f'<td class="num">{esc(fmt_cell(r[i], cols[i] in axes))}</td>')
                                    for i in idx if i < len(r))
                   + "</tr>" for r in rows)
    table = ('<div class="scroll"><table><tr>' + "".join(f"<th>{esc(cols[i])}</th>" for i in idx)
             + f"</tr>{body}</table></div>")
    if len(rows) <= RESULTS_ROWS_INLINE:
        parts.append(table)
    else:
        parts.append(f"<details><summary>all {len(rows)} runs</summary>{table}</details>")
    parts.append("</section>")
    return "\n".join(parts)


def fmt_cell(text, is_set_value=False):
    try:
        return plain(float(text)) if is_set_value else sig(float(text))
    except ValueError:
        return text


def flatten(o, prefix="", out=None, limit=300):
    out = [] if out is None else out
    if len(out) >= limit:
        return out
    if isinstance(o, dict):
        for k, v in o.items():
            flatten(v, f"{prefix}.{k}" if prefix else str(k), out, limit)
    elif isinstance(o, list) and o and all(isinstance(e, (int, float)) for e in o) and len(o) > 8:
        out.append((prefix, f"[{len(o)} numbers: {sig(min(o))} … {sig(max(o))}]"))
    elif isinstance(o, list):
        for i, v in enumerate(o):
            flatten(v, f"{prefix}.{i}", out, limit)
    else:
        out.append((prefix, sig(o) if isinstance(o, (int, float)) else str(o)))
    return out


def extra_section(out_dir, path):
    """Any other output: a folder's JSON files as tables, its PNGs, links to the rest
    (the gait front: scripts/report_front.py)."""
    if os.path.isdir(path) and report_front.is_front(path):
        return report_front.front_section(out_dir, path, href, rel)
    name = rel(out_dir, path)
    files = [path] if os.path.isfile(path) else sorted(
        p for p in glob.glob(os.path.join(path, "**", "*"), recursive=True) if os.path.isfile(p))
    parts = [f'<section class="card" id="extra-{esc(name.replace("/", "-"))}"><h3>{esc(name)}</h3>']
    others = []
    for p in files:
        if p.endswith(".json"):
            doc = read_json(p)
            items = flatten(doc) if doc is not None else [("", "not valid JSON")]
            body = "".join(f"<tr><td><code>{esc(k)}</code></td><td>{esc(v)}</td></tr>" for k, v in items)
            parts.append(f'<details><summary><a href="{href(out_dir, p)}">{esc(rel(out_dir, p))}</a> '
                         f'({len(items)} values)</summary><div class="scroll"><table>{body}</table></div></details>')
        elif p.endswith(".png") and len(others) < 50:
            parts.append(f'<figure><img src="{href(out_dir, p)}" alt="{esc(os.path.basename(p))}">'
                         f'<figcaption>{esc(rel(out_dir, p))}</figcaption></figure>')
        else:
            others.append(p)
    if others:
        parts.append("<p>files: " + ", ".join(f'<a href="{href(out_dir, p)}">{esc(rel(out_dir, p))}</a>'
                                               for p in others[:50])
                     + (f" and {len(others) - 50} more" if len(others) > 50 else "") + "</p>")
    parts.append("</section>")
    return "\n".join(parts)


def claims_section(out_dir, claims_path):
    if not os.path.isfile(claims_path):
        return f"<p>No claims file at <code>{esc(claims_path)}</code>.</p>", []
    papers, claims = report_claims.load_claims(claims_path)
    results = []
    parts = ["<p>Every claim of the two papers that the project tests, from <code>docs/claims.toml</code>: "
             "the paper's value, the value this run measured, and the verdict of the rule written next to "
             "the claim (<em>x</em> is the measured value in the unit shown). "
             "A claim whose run is not in this output is not applicable.</p>"]
    for pid, title in papers.items():
        rows = []
        for c in (c for c in claims if c["paper"] == pid):
            e = report_claims.evaluate(out_dir, c)
            results.append((c, e))
            unit = c.get("unit", "")
            src = os.path.join(out_dir, e["source"])
            where = c.get("key") or c.get("column") or ""
            if c.get("agg"):
                where = f"{c['agg']} of {where}".strip()
            if c.get("where"):
                where += " where " + ", ".join(f"{k} = {v}" for k, v in c["where"].items())
            if c.get("scale", 1.0) != 1.0:
                where += f", ×{sig(float(c['scale']))}"
            run = c.get("run") or c.get("file") or "sweeps/" + c["sweep"]
            link = (f'<a href="{href(out_dir, src)}">{esc(run)}</a>' if os.path.isfile(src) else esc(run))
            inputs = "".join(f"<br><small>{esc(k)} = {esc(sig(v))}</small>" for k, v in e["inputs"].items())
            raw = json.dumps(e["value"])  # full precision, for tests/report/check_report_claims.py
            rows.append(
                f'<tr class="claim" data-claim="{esc(c["id"])}" data-source="{esc(e["source"])}" '
                f'data-key="{esc(c.get("key") or c.get("column") or "")}" data-value="{esc(raw)}" '
                f'data-verdict="{esc(e["verdict"])}">'
                f'<td>{esc(c["claim"])}</td><td>{esc(c["paper_value"])}</td>'
                f'<td class="num measured">{esc(with_unit(e["value"], unit))}{inputs}</td>'
                f'<td>{link}<br><small><code>{esc(where)}</code></small></td>'
                f'<td><code>{esc(c["rule"])}</code>{"<br><small>" + esc(c["why"]) + "</small>" if c.get("why") else ""}</td>'
                f'<td>{verdict_badge(e["verdict"])}{"<br><small>" + esc(e["note"]) + "</small>" if e["note"] else ""}</td></tr>')
        counts = {v: sum(1 for c, e in results if c["paper"] == pid and e["verdict"] == v)
                  for v in report_claims.VERDICTS}
        parts.append(f'<h3 id="claims-{esc(pid)}">{esc(title)}</h3><p>'
                     + ", ".join(f"{n} {verdict_badge(v)}" for v, n in counts.items()) + "</p>")
        parts.append('<div class="scroll"><table class="claims"><tr><th>claim</th><th>paper</th><th>this run</th>'
                     '<th>measured from</th><th>rule</th><th>verdict</th></tr>' + "".join(rows) + "</table></div>")
    return "\n".join(parts), results


def docs_table(entries):
    rows = "".join(f"<tr><td><code>{esc(b['file'])}:{b['line']}</code></td><td class=\"num\">{esc(b['shown'])}</td>"
                   f"<td class=\"num\">{esc(sig(b['value'], 6))}</td>"
                   f"<td><code>{esc(b['run'])} {esc(b['key'])}</code>"
                   f"{' ×' + sig(b['factor']) if b['factor'] != 1.0 else ''}</td>"
                   f"<td>{verdict_badge('reproduced' if b['ok'] else 'not reproduced', ('agrees', 'disagrees'))}</td></tr>"
                   for b in entries)
    return (f"<div class=\"scroll\"><table><tr><th>where</th><th>docs say</th><th>this run</th><th>source key</th>"
            f"<th></th></tr>{rows}</table></div>")


def docs_section(out_dir, docs_root):
    every = []
    checked, skipped, bad = report_docs_check.check(docs_root, out_dir, every)
    skip = f" ({skipped} tied to runs not in this output were skipped)" if skipped else ""
    intro = ("<p>README.md, docs/ and models/ tie each number they keep to the key it was read from "
             "(<code>&lt;!--src RUN KEY--&gt;</code>, scripts/report_docs_check.py). ")
    if not bad:
        return (intro + f"All {checked} agree with this run{skip}.</p>"
                f"<details><summary>every checked number</summary>{docs_table(every)}</details>"), bad
    return (intro + f"<strong>{len(bad)} of {checked} disagree with this run</strong>{skip}:</p>{docs_table(bad)}"
            f"<details><summary>every checked number</summary>{docs_table(every)}</details>"), bad


# ----------------------------------------------------------------------------- page

def build(out_dir, claims_path, docs_root, views_path):
    if not os.path.isdir(out_dir):
        raise ReportError(f"{out_dir}: no such folder (run `fivelink suite --out {out_dir}` first)")
    suite = read_json(os.path.join(out_dir, "suite.json"), [])
    order = [r.get("scenario") for r in suite if isinstance(r, dict) and r.get("scenario")] \
        if isinstance(suite, list) else []
    runs, sweeps, extras = [], [], []
    cards_dir = os.path.join(out_dir, report_cards.CARDS)
    cards_html = report_cards.cards_section(out_dir, cards_dir, href, rel) if report_cards.is_cards(cards_dir) else ""
    for entry in sorted(os.listdir(out_dir)):
        p = os.path.join(out_dir, entry)
        if entry in NOT_OUTPUTS or (cards_html and entry == report_cards.CARDS):
            continue
        if os.path.isdir(p) and is_run_dir(p):
            s = read_json(os.path.join(p, "summary.json"))
            units = summary_units(read_json(os.path.join(p, "schema.json")))
            runs.append({"name": s["scenario"], "dir": p, "summary": s, "status": status_of(s),
                         "keys": key_numbers(s, units)})
        elif os.path.isdir(p) and is_sweep_dir(p):
            sweeps.append(p)
        elif os.path.isdir(p):
            inner = [os.path.join(p, e) for e in sorted(os.listdir(p))]
            found = [q for q in inner if os.path.isdir(q) and is_sweep_dir(q)]
            sweeps += found
            rest = [q for q in inner if q not in found
                    and os.path.splitext(q)[0] not in found]  # a map's DIR.png / DIR.json: its sweep shows them
            if rest:
                extras.append(p)
        elif entry.endswith(".json") and entry != "suite.json":
            extras.append(p)
    runs.sort(key=lambda r: (order.index(r["name"]) if r["name"] in order else len(order), r["name"]))
    views = report_views.load_views(views_path)
    claims_html, results = claims_section(out_dir, claims_path)
    docs_html, bad = docs_section(out_dir, docs_root)
    hzd_html = report_hzd.hzd_section(out_dir, href)
    counts = {s: sum(1 for r in runs if r["status"] == s) for s in sorted({r["status"] for r in runs})}
    nav = ["<nav><h2>Contents</h2><ul>", '<li><a href="#suite">suite table</a></li>',
           '<li><a href="#claims">papers\' claims</a></li>', '<li><a href="#docs">docs numbers</a></li>']
    if hzd_html:
        nav.append('<li><a href="#hzd">law (40) against HZD</a></li>')
    if cards_html:
        nav.append('<li><a href="#leaderboard">robustness leaderboard</a></li>')
    nav += [f'<li><a href="#run-{esc(r["name"])}">{esc(r["name"])}</a></li>' for r in runs]
    nav += [f'<li><a href="#sweep-{esc(os.path.basename(d))}">sweep {esc(os.path.basename(d))}</a></li>' for d in sweeps]
    nav += [f'<li><a href="#extra-{esc(rel(out_dir, e).replace("/", "-"))}">{esc(rel(out_dir, e))}</a></li>' for e in extras]
    nav.append("</ul></nav>")
    body = [f"<header><h1>fivelink main job report</h1>{header(out_dir)}</header>", "\n".join(nav),
            '<main><section id="suite"><h2>Suite</h2>',
            "<p>" + ", ".join(f"{n} {status_badge(s)}" for s, n in counts.items()) + f" of {len(runs)} runs.</p>",
            suite_table(out_dir, runs), "</section>",
            f'<section id="claims"><h2>The papers\' claims</h2>{claims_html}</section>',
            f'<section id="docs"><h2>Docs numbers against this run</h2>{docs_html}</section>']
    if hzd_html:
        body.append(f'<section id="hzd"><h2>Law (40) against HZD</h2>{hzd_html}</section>')
    if cards_html:
        body += ['<section id="cards"><h2>Robustness cards</h2>', cards_html, "</section>"]
    body += ['<section id="runs"><h2>Runs</h2>', *[run_card(out_dir, r) for r in runs], "</section>"]
    if sweeps:
        body += ['<section id="sweeps"><h2>Sweeps</h2>', *[sweep_section(out_dir, d, views) for d in sweeps], "</section>"]
    if extras:
        body += ['<section id="extras"><h2>Other outputs</h2>', *[extra_section(out_dir, e) for e in extras],
                 "</section>"]
    body.append("</main>")
    page = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
            "<title>fivelink report</title>"
            "<link rel=\"icon\" href=\"data:,\">"
            f"<style>{STYLE}</style></head><body>\n" + "\n".join(body) + "\n</body></html>\n")
    return page, bad


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    ap.add_argument("--claims", default=os.path.join(ROOT, "docs", "claims.toml"))
    ap.add_argument("--views", default=os.path.join(ROOT, "docs", "report_views.toml"))
    ap.add_argument("--docs", default=ROOT, help="folder with README.md and docs/ (numbers tied to keys)")
    a = ap.parse_args(argv)
    try:
        page, bad = build(a.out_dir, a.claims, a.docs, a.views)
    except (ReportError, report_claims.ClaimsError, report_views.ViewsError, OSError) as e:
        sys.stderr.write(f"report.py: error: {e}\n")
        return 2
    path = os.path.join(a.out_dir, "index.html")
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(path + ".tmp", path)
    for b in bad:
        print(f"docs: {b['file']}:{b['line']}: {b['shown']} but this run has {sig(b['value'], 6)} "
              f"({b['run']} {b['key']})")
    print(os.path.abspath(path))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
