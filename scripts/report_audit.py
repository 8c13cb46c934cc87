"""The audit of a walking run as an HTML table for its run card: each
quantity the gait's analysis predicts beside the value the plant measured,
the ratio, the band and the verdict (summary.json metrics.audit, written by
src/harness/metrics/gait_audit.cc; docs/metrics.md says why each band), and
the measured return map's fixed point and rate (metrics.convergence)."""
from report_format import esc, sig

# The report's verdict colours (report.py STYLE), with a mark for a black-and-white print.
VERDICT_CLASS = {"ok": ("v-reproduced", "✓"), "outside": ("v-not-reproduced", "✗")}


def _num(v, digits=4):
    return sig(v, digits) if isinstance(v, (int, float)) and not isinstance(v, bool) else "–"


def convergence_line(conv):
    """One sentence on the return map fit: state, fixed point and rate with errors, or the reason."""
    if not isinstance(conv, dict):
        return ""
    words = [f"return map: {esc(conv.get('state', '?'))}"]
    if isinstance(conv.get("fixed_point"), (int, float)):
        words.append(f"fixed point {_num(conv['fixed_point'])} ± {_num(conv.get('fixed_point_se'), 2)} kg·m²/s")
    if isinstance(conv.get("rate"), (int, float)):
        words.append(f"rate {_num(conv['rate'], 3)} ± {_num(conv.get('rate_se'), 2)}"
                     f" (predicted {_num(conv.get('rate_predicted'), 3)})")
    if conv.get("reason"):
        words.append(esc(conv["reason"]))
    return "<p>" + "; ".join(words) + "</p>"


def audit_table(summary):
    """The run card's audit block ("" for a run without one: not walking)."""
    m = summary.get("metrics") or {}
    audit = m.get("audit")
    if not isinstance(audit, dict):
        return ""
    parts = [convergence_line(m.get("convergence"))]
    if not audit.get("predicted"):
        parts.append(f"<p>audit: no prediction ({esc(audit.get('analysis', ''))})</p>")
        return "\n".join(p for p in parts if p)
    fails = audit.get("analysis_failures") or []
    if fails:
        parts.append(f'<p><span class="verdict v-not-reproduced">✗ gait analysis fails</span> {esc("; ".join(fails))}</p>')
    rows = []
    for name, q in (audit.get("quantities") or {}).items():
        verdict = q.get("verdict", "")
        cls, mark = VERDICT_CLASS.get(verdict, ("v-not-applicable", "–"))
        unit = f" {esc(q['unit'])}" if q.get("unit") else ""
        rows.append(f"<tr><td>{esc(name)}</td><td class=\"num\">{_num(q.get('predicted'))}{unit}</td>"
                    f"<td class=\"num\">{_num(q.get('measured'))}{unit}</td><td class=\"num\">{_num(q.get('ratio'), 3)}</td>"
                    f"<td>{esc(q.get('band', ''))}</td><td><span class=\"verdict {cls}\">{mark} {esc(verdict)}</span></td></tr>")
    parts.append(f"<table><caption>prediction against engine ({esc(audit.get('analysis', ''))})</caption>"
                 "<tr><th>quantity</th><th>predicted</th><th>measured</th><th>ratio</th><th>band</th><th>verdict</th></tr>"
                 + "".join(rows) + "</table>")
    return "\n".join(p for p in parts if p)
