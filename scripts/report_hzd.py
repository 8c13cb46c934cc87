"""The law (40) against HZD section of the report (docs/results/hzd.md).

Side by side on the same robot and step length, from the main job's own
outputs: the nominal walks (OUT/<robot>_nominal, OUT/<robot>_hzd), their
gait files (the run's scenario.resolved.toml names them), the stair and
soft-ground runs, and the leaderboard's cards (OUT/cards/leaderboard.json).
A run that is not in the output folder shows as an en dash.
"""
import json
import os
import tomllib

from report_format import esc, sig, with_unit

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (robot, law (40) run, HZD run) of the nominal walks.
PAIRS = (("dehghani", "dehghani_nominal", "dehghani_hzd"), ("rabbit", "rabbit_nominal", "rabbit_hzd"))
# (label, law (40) run, HZD run): the disturbed walks of both laws.
DISTURBED = (("dehghani, unexpected 20 mm up-step", "dehghani_stair20", "dehghani_hzd_stair20"),
             ("dehghani, soft ground (~3 mm)", "dehghani_soft_native", "dehghani_hzd_soft"))
# (label, unit, summary key, scale) of a nominal walk on MuJoCo.
RUN_ROWS = (("peak |τ| of any joint", "N·m", "metrics.peak_torque", 1.0),
            ("actuator work per step", "J", "metrics.actuator_work_per_step", 1.0),
            ("cost of transport", "1", "metrics.cost_of_transport", 1.0),
            ("step length (MuJoCo, mean)", "m", "step_length_mean", 1.0),
            ("speed (MuJoCo)", "m/s", "speed", 1.0),
            ("fixed point's offset on MuJoCo", "%", "metrics.zeta0_offset", 100.0))
# The gait's map rate: seed 002's Δζ² for law (40), δ²_zero for HZD.
RATE_KEYS = {"law40": "predicted.delta_zeta_sq", "hzd": "predicted.delta_sq_zero"}


def _read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _lookup(doc, key):
    for p in key.split("."):
        if isinstance(doc, dict) and p in doc:
            doc = doc[p]
        elif isinstance(doc, list) and p.isdigit() and int(p) < len(doc):
            doc = doc[int(p)]
        else:
            return None
    return doc


def _steps(summary):
    return _lookup(summary, "metrics.per_step") or []


def walk_value(summary, key):
    """A summary key, or a number derived from its steps (mean step length, speed)."""
    if summary is None:
        return None
    steps = _steps(summary)
    if key == "step_length_mean":
        return sum(s.get("length", 0.0) for s in steps) / len(steps) if steps else None
    if key == "speed":
        t = sum(s.get("duration", 0.0) for s in steps)
        return sum(s.get("length", 0.0) for s in steps) / t if t > 0 else None
    v = _lookup(summary, key)
    return v if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def gait_of(run_dir):
    """(controller type, gait file path) of a run, from its scenario.resolved.toml."""
    try:
        with open(os.path.join(run_dir, "scenario.resolved.toml"), "rb") as f:
            sc = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError):
        return None, None
    ctype = sc.get("controller", {}).get("type")
    gait = sc.get("controller", {}).get("options", {}).get("gait") or sc.get("initial", {}).get("gait")
    if not gait:
        return ctype, None
    return ctype, gait if os.path.isabs(gait) else os.path.join(ROOT, gait)


def map_rate(run_dir):
    """The gait's predicted map rate (Δζ² or δ²_zero) of a run, or None."""
    ctype, gait = gait_of(run_dir)
    if ctype not in RATE_KEYS or not gait:
        return None
    return _lookup(_read_json(gait), RATE_KEYS[ctype])


def card_counts(lb, robot):
    """{controller: number of families it survives more of than the other}, law40 vs hzd on `robot`."""
    rows = {r.get("controller"): r for r in (lb or {}).get("rows", []) if r.get("robot") == robot}
    if "law40" not in rows or "hzd" not in rows:
        return None
    better = {"law40": 0, "hzd": 0, "tie": 0}
    harder = {c["family"]: c.get("harder") for c in lb.get("columns", [])}
    for fam, cell in rows["law40"].get("cells", {}).items():
        other = rows["hzd"].get("cells", {}).get(fam)
        a, b = cell.get("threshold"), (other or {}).get("threshold")
        if not isinstance(a, (int, float)) or not isinstance(b, (int, float)):
            continue
        if a == b:
            better["tie"] += 1
        elif (a > b) == (harder.get(fam) == "larger"):
            better["law40"] += 1
        else:
            better["hzd"] += 1
    return better


def _families(n):
    return f"{n} family" if n == 1 else f"{n} families"


def _survival(summary):
    if summary is None:
        return "–"
    n = summary.get("steps", "?")
    text = f"{summary.get('status', '?')}, {n} step{'' if n == 1 else 's'}"
    if summary.get("fall_detail"):
        text += f" ({summary['fall_detail']})"
    re = _lookup(summary, "metrics.steps_to_reconverge")
    if isinstance(re, (int, float)):
        text += f", re-converged in {re} touchdowns"
    off = _lookup(summary, "metrics.zeta0_offset")
    if isinstance(off, (int, float)):
        text += f", offset {sig(off * 100)} %"
    return text


def hzd_section(out_dir, href):
    """The side-by-side table, or "" when neither HZD walk is in the output."""
    runs = {n: _read_json(os.path.join(out_dir, n, "summary.json"))
            for pair in PAIRS + DISTURBED for n in pair[1:]}
    if not any(runs[h] for _, _, h in PAIRS):
        return ""

    def link(name, text):
        p = os.path.join(out_dir, name, "summary.json")
        return f'<a href="{href(out_dir, p)}">{esc(text)}</a>' if os.path.isfile(p) else esc(text)

    head = "".join(f"<th>{link(law, 'law (40)')}<br><small>{esc(robot)}</small></th>"
                   f"<th>{link(hzd, 'HZD')}<br><small>{esc(robot)}</small></th>" for robot, law, hzd in PAIRS)
    rows = []
    for label, unit, key, scale in RUN_ROWS:
        cells = ""
        for _, law, hzd in PAIRS:
            for n in (law, hzd):
                v = walk_value(runs[n], key)
                cells += f'<td class="num" data-run="{esc(n)}" data-key="{esc(key)}">' \
                         f'{esc(with_unit(None if v is None else v * scale, unit))}</td>'
        rows.append(f"<tr><td>{esc(label)}</td>{cells}</tr>")
    cells = ""
    for _, law, hzd in PAIRS:
        for n in (law, hzd):
            v = map_rate(os.path.join(out_dir, n))
            cells += f'<td class="num" data-run="{esc(n)}" data-key="map_rate">{esc(sig(v))}</td>'
    rows.append("<tr><td>convergence rate of the map (law (40): Δζ², HZD: δ²_zero; smaller is faster)</td>"
                f"{cells}</tr>")
    lb = _read_json(os.path.join(out_dir, "cards", "leaderboard.json"))
    cells = ""
    for robot, _, _ in PAIRS:
        c = card_counts(lb, robot)
        if c is None:
            cells += "<td>–</td><td>–</td>"
        else:
            cells += (f'<td class="num" data-card="law40_{esc(robot)}">{_families(c["law40"])}</td>'
                      f'<td class="num" data-card="hzd_{esc(robot)}">{_families(c["hzd"])}'
                      f'{" (" + str(c["tie"]) + " tied)" if c["tie"] else ""}</td>')
    rows.append('<tr><td>robustness card: families survived further than the other law '
                '(<a href="#leaderboard">leaderboard</a>)</td>' + cells + "</tr>")
    table = ('<div class="scroll"><table class="hzd-compare"><tr><th></th>' + head + "</tr>"
             + "".join(rows) + "</table></div>")
    drows = "".join(f"<tr><td>{esc(label)}</td><td>{link(law, _survival(runs[law]))}</td>"
                    f"<td>{link(hzd, _survival(runs[hzd]))}</td></tr>" for label, law, hzd in DISTURBED)
    disturbed = ('<div class="scroll"><table class="hzd-disturbed"><tr><th>disturbance</th><th>law (40)</th>'
                 f"<th>HZD</th></tr>{drows}</table></div>")
    return ('<p>Law (40) (seed 002) against hybrid zero dynamics (Bézier virtual constraints, '
            'input-output linearisation; docs/hzd.md) on the same robot and step length, measured on MuJoCo '
            '(docs/results/hzd.md). Work counts every actuator\'s positive and negative work, '
            '∑∫|τω|dt; the cost of transport divides it by the weight times the distance walked.</p>'
            + table + disturbed)
