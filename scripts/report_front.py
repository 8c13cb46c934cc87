"""The gait front section of the report: OUT/gait_front/ (front.json, front.png, gaits/).

front.json (src/studies/gait_front.h) lists `points`, one gait each, designed
with Δζ² ≤ C (eq. 22) for falling C, with Table 2's postures ("table2") or
free ones ("free"), and walked on MuJoCo from 0.8 ζ0*. The section shows
front.png, the answer (the cheapest gait converging within the named number
of touchdowns) and a table of every point with units: Δζ², work per step in
J (∫Σ_j|ω_j u_j|, the design objective), peak torque in N·m, and the steps
predicted by the map / measured on MuJoCo at each tolerance.
"""
import json
import os

from report_format import esc, sig


def is_front(path):
    doc = _read(os.path.join(path, "front.json"))
    return isinstance(doc, dict) and isinstance(doc.get("points"), list)


def _read(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _num(v, digits=3):
    return sig(v, digits) if isinstance(v, (int, float)) and not isinstance(v, bool) else "—"


def _steps(v):
    return str(int(v)) if isinstance(v, (int, float)) and not isinstance(v, bool) else "—"


def _tols(doc):
    tols = doc.get("tolerances")
    if isinstance(tols, list) and tols:
        return [float(t) for t in tols]
    return [0.01, 0.02, 0.05]


def _by_tol(table, tol):
    if not isinstance(table, dict):
        return None
    for k, v in table.items():
        try:
            if abs(float(k) - tol) < 1e-12:
                return v
        except ValueError:
            pass
    return None


def front_section(out_dir, path, href, rel):
    """HTML of the gait front folder `path` (href/rel: the report's link helpers)."""
    name = rel(out_dir, path)
    doc = _read(os.path.join(path, "front.json")) or {}
    points = [p for p in doc.get("points", []) if isinstance(p, dict)]
    parts = [f'<section class="card" id="extra-{esc(name.replace("/", "-"))}"><h3>{esc(name)}: '
             f'actuator work against convergence rate</h3>']
    if doc.get("description"):
        parts.append(f"<p>{esc(doc['description'])}</p>")
    png = os.path.join(path, "front.png")
    if os.path.isfile(png):
        parts.append(f'<figure><img src="{href(out_dir, png)}" alt="gait front: work against Δζ²">'
                     f'<figcaption>{esc(rel(out_dir, png))}: work per step against Δζ², '
                     f'steps MuJoCo/predicted beside each point</figcaption></figure>')
    ans = doc.get("answer")
    if isinstance(ans, dict):
        tol = ans.get("tolerance")
        pt = ans.get("point") or {}
        if ans.get("exists"):
            parts.append(
                f"<p><b>Answer</b> ({esc(ans.get('claim', ''))}; at {_num(100 * tol if isinstance(tol, (int, float)) else None)} %): "
                f"{esc(pt.get('postures', '?'))} #{esc(pt.get('index', '?'))}, Δζ² = {_num(ans.get('delta_zeta_sq'))}, "
                f"work {_num(ans.get('work'))} J per step = {_num(ans.get('work_relative_to_min'))}× the minimum, "
                f"steps predicted / MuJoCo {_steps(ans.get('steps_predicted'))} / {_steps(ans.get('steps_engine'))}.</p>")
        else:
            parts.append(f"<p><b>Answer</b> ({esc(ans.get('claim', ''))}): no gait of the front gets there.</p>")
    tols = _tols(doc)
    head = ("<tr><th>postures</th><th>#</th><th>bound C</th><th>Δζ²</th><th>work per step [J]</th>"
            "<th>× min work</th><th>peak torque [N·m]</th>"
            + "".join(f"<th>steps predicted / MuJoCo, {sig(100 * t)} %</th>" for t in tols)
            + "<th>gait</th><th>note</th></tr>")
    rows = []
    for p in points:
        gait = p.get("gait_file")
        gpath = os.path.join(path, gait) if isinstance(gait, str) else None
        link = (f'<a href="{href(out_dir, gpath)}">{esc(gait)}</a>' if gpath and os.path.isfile(gpath)
                else esc(gait or ""))
        steps = "".join(f"<td>{_steps(_by_tol(p.get('steps_predicted_by_tol'), t))} / "
                        f"{_steps(_by_tol(p.get('steps_engine_by_tol'), t))}</td>" for t in tols)
        rows.append(f"<tr><td>{esc(p.get('postures', ''))}</td><td>{esc(p.get('index', ''))}</td>"
                    f"<td>{_num(p.get('max_delta_zeta_sq'))}</td><td>{_num(p.get('delta_zeta_sq'))}</td>"
                    f"<td>{_num(p.get('work'))}</td><td>{_num(p.get('work_relative_to_min'))}</td>"
                    f"<td>{_num(p.get('max_abs_torque'))}</td>{steps}<td>{link}</td>"
                    f"<td>{esc(p.get('note', ''))}</td></tr>")
    parts.append(f'<div class="scroll"><table class="front"><caption>{len(points)} gaits of the front'
                 f'</caption>{head}{"".join(rows)}</table></div>')
    fj = os.path.join(path, "front.json")
    parts.append(f'<p>files: <a href="{href(out_dir, fj)}">{esc(rel(out_dir, fj))}</a></p>')
    parts.append("</section>")
    return "\n".join(parts)
