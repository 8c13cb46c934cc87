"""The leaderboard section of the report: OUT/cards (docs/card.md).

`fivelink suite` scores every controller-robot entry of its leaderboard
into OUT/cards/<controller>_<robot>/ (card.json, card.png) and writes
OUT/cards/leaderboard.json. This section shows that table (controllers ×
families, the best of each column within its group marked), each row
linking to its card.png and card.json and each cell to its card.json, then
every card's PNG.
"""
import json
import os

from report_format import esc, sig

CARDS = "cards"


def is_cards(path):
    return os.path.isfile(os.path.join(path, "leaderboard.json"))


def _read(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _cell(cell, href_card):
    """One threshold: "≥" when the whole range survived, "!" when not monotone, best in bold."""
    t = cell.get("threshold")
    text = sig(t) if isinstance(t, (int, float)) and not isinstance(t, bool) else "–"
    if cell.get("whole_range_survived"):
        text = "≥ " + text
    if cell.get("monotone") is False:
        text += " !"
    cls = "num best" if cell.get("best") else "num"
    shown = f"<strong>{esc(text)} ★</strong>" if cell.get("best") else esc(text)
    title = f' title="{esc(cell["note"])}"' if cell.get("note") else ""
    return (f'<td class="{cls}" data-best="{"1" if cell.get("best") else "0"}"{title}>'
            f'<a href="{href_card}">{shown}</a></td>')


def cards_section(out_dir, path, href, rel):
    """The leaderboard table and the cards' PNGs of OUT/cards."""
    lb = _read(os.path.join(path, "leaderboard.json"))
    parts = ['<section class="card" id="leaderboard"><h3>Robustness leaderboard</h3>']
    if not isinstance(lb, dict) or not isinstance(lb.get("rows"), list):
        parts.append(f'<p>{esc(rel(out_dir, path))}/leaderboard.json is not a leaderboard.</p></section>')
        return "\n".join(parts)
    cols = lb.get("columns", [])
    ref = lb.get("reference") or {}
    parts.append(
        "<p>One robustness card per controller and robot (<code>fivelink score</code>, docs/card.md): for each "
        "family of disturbance the threshold at which the walk stops surviving, found by bracketing and "
        "bisection. ★ marks the best of each column within its group (largest survived, or smallest for a "
        "↓ column); “≥” means the family's whole range survived, “!” a family whose probes were not "
        f"monotone. Every card.png is normalised to the first row ({esc(ref.get('controller', ''))} on "
        f"{esc(ref.get('robot', ''))}). Wall time of the cards: {esc(sig(lb.get('wall_s', float('nan'))))} s "
        f"on {esc(str(lb.get('jobs', '')))} threads. "
        f'<a href="{href(out_dir, os.path.join(path, "leaderboard.json"))}">leaderboard.json</a>, '
        f'<a href="{href(out_dir, os.path.join(path, "leaderboard.md"))}">leaderboard.md</a>.</p>')
    head = "".join(f'<th>{esc(c.get("family", ""))}<br><small>{esc(c.get("unit", ""))}'
                   f'{" ↓" if c.get("harder") == "smaller" else ""}</small></th>' for c in cols)
    rows = []
    for r in lb["rows"]:
        card_json = os.path.join(path, r.get("card", ""))
        card_png = os.path.join(os.path.dirname(card_json), "card.png")
        hj = href(out_dir, card_json)
        png = f' <a href="{href(out_dir, card_png)}">card.png</a>' if os.path.isfile(card_png) else ""
        cells = r.get("cells", {})
        tds = "".join(_cell(cells[c["family"]], hj) if c.get("family") in cells else "<td></td>" for c in cols)
        rows.append(f'<tr class="lb-row" data-controller="{esc(r.get("controller", ""))}" '
                    f'data-robot="{esc(r.get("robot", ""))}"><td>{esc(r.get("controller", ""))}</td>'
                    f'<td>{esc(r.get("robot", ""))}</td><td>{esc(r.get("group", ""))}</td>'
                    f'<td><a href="{hj}">card.json</a>{png}</td>{tds}</tr>')
    parts.append('<div class="scroll"><table class="leaderboard"><tr><th>controller</th><th>robot</th>'
                 f'<th>group</th><th>card</th>{head}</tr>' + "".join(rows) + "</table></div>")
    for r in lb["rows"]:
        png = os.path.join(os.path.dirname(os.path.join(path, r.get("card", ""))), "card.png")
        if os.path.isfile(png):
            parts.append(f'<figure><img src="{href(out_dir, png)}" alt="card of {esc(r.get("controller", ""))} on '
                         f'{esc(r.get("robot", ""))}"><figcaption>{esc(rel(out_dir, png))}</figcaption></figure>')
    parts.append("</section>")
    return "\n".join(parts)
