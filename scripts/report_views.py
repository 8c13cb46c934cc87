"""Tables of a sweep's runs by its swept values (docs/report_views.toml).

    [[view]]
    sweep = "dehghani_stair_sweep"      # the sweep's name (its folder under OUT/sweeps)
    kind = "grid"                       # or "groups"
    title = "..."                       # what a cell shows
    rows = "controller.options.late_touchdown"   # a results.csv column
    columns = "plant.step.height"       # grid only: a second results.csv column
    columns_scale = 1000.0              # header value = value * scale (optional)
    columns_unit = "mm"                 # (optional)
    cells = [{ column = "steps_to_reconverge", scale = 1.0, unit = "" , label = "" }]

grid: one row per value of `rows`, one column per value of `columns`; a cell
holds the `cells` values of the runs there (separated by " / "), or the
run's status when it did not complete. groups: one row per value of `rows`
(or one row of all runs without `rows`) with the runs, how many completed, and the p50 / max of each cell over the
completed runs (numpy's default percentile, as the harness's stats.cc).
A view of a sweep that is not in the output, or a column results.csv does
not have, is left out with a note.
"""
import tomllib

from report_claims import percentile50
from report_format import esc, plain, sig


class ViewsError(Exception):
    pass


def load_views(path):
    try:
        with open(path, "rb") as f:
            views = tomllib.load(f).get("view", [])
    except FileNotFoundError:
        return []
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise ViewsError(f"{path}: {e}")
    for i, v in enumerate(views):
        where = f"{path}: view[{i}]"
        for k in ("sweep", "cells") + (("rows",) if v.get("kind", "grid") == "grid" else ()):
            if k not in v:
                raise ViewsError(f"{where}: '{k}' is missing")
        if v.get("kind", "grid") not in ("grid", "groups"):
            raise ViewsError(f"{where}.kind = '{v['kind']}' is not 'grid' or 'groups'")
        if v.get("kind", "grid") == "grid" and "columns" not in v:
            raise ViewsError(f"{where}: a grid needs 'columns'")
    return views


def _num(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def _order(values):
    """Distinct values in numeric order when they are numbers, else as first seen."""
    seen = list(dict.fromkeys(values))
    if all(_num(v) is not None for v in seen):
        return sorted(seen, key=float)
    return seen


def _label(value, scale=1.0, unit=""):
    n = _num(value)
    text = plain(n * scale) if n is not None else value
    return f"{text} {unit}".strip()


def _cell_value(row, cell):
    n = _num(row.get(cell["column"]))
    return None if n is None else n * float(cell.get("scale", 1.0))


def _cell_head(cell):
    name = cell.get("label") or cell["column"]
    return f"{name} ({cell['unit']})" if cell.get("unit") else name


def render(view, cols, rows):
    """HTML of one view over results.csv (cols, rows as dicts); '' with a note when it cannot apply."""
    grouped = bool(view.get("rows"))
    needed = [view.get("rows")] * grouped + ([view["columns"]] if view.get("kind", "grid") == "grid" else []) + \
        [c["column"] for c in view["cells"]]
    missing = [c for c in needed if c not in cols]
    if missing:
        return f"<p><small>view left out: results.csv has no column {esc(', '.join(missing))}</small></p>"
    title = f"<h4>{esc(view.get('title', ''))}</h4>" if view.get("title") else ""
    row_vals = _order([r[view["rows"]] for r in rows]) if grouped else ["all runs"]
    if view.get("kind", "grid") == "groups":
        head = "<tr><th>" + esc(view.get("rows", "")) + "</th><th>runs</th><th>completed</th>" + "".join(
            f"<th>{esc(_cell_head(c))} p50 / max</th>" for c in view["cells"]) + "</tr>"
        body = []
        for rv in row_vals:
            group = [r for r in rows if not grouped or r[view["rows"]] == rv]
            done = [r for r in group if r.get("status") == "completed"]
            cells = []
            for c in view["cells"]:
                vals = [v for v in (_cell_value(r, c) for r in done) if v is not None and v == v]
                cells.append(f"{sig(percentile50(vals))} / {sig(max(vals))}" if vals else "–")
            body.append(f"<tr><td>{esc(rv)}</td><td class=\"num\">{len(group)}</td>"
                        f"<td class=\"num\">{len(done)} ({sig(100.0 * len(done) / len(group))} %)</td>"
                        + "".join(f'<td class="num">{esc(x)}</td>' for x in cells) + "</tr>")
        return f'{title}<div class="scroll"><table class="view">{head}{"".join(body)}</table></div>'
    col_vals = _order([r[view["columns"]] for r in rows])
    cs, cu = float(view.get("columns_scale", 1.0)), view.get("columns_unit", "")
    cells_head = ", ".join(_cell_head(c) for c in view["cells"])
    head = (f"<tr><th>{esc(view['rows'])} \\ {esc(view['columns'])}</th>"
            + "".join(f"<th>{esc(_label(cv, cs, cu))}</th>" for cv in col_vals) + "</tr>")
    body = []
    for rv in row_vals:
        tds = []
        for cv in col_vals:
            here = [r for r in rows if r[view["rows"]] == rv and r[view["columns"]] == cv]
            parts = []
            for r in here:
                if r.get("status", "completed") != "completed":
                    parts.append(f'<span class="status status-{esc(r["status"])}">{esc(r["status"])}</span>')
                else:
                    parts.append(esc(", ".join(sig(_cell_value(r, c)) for c in view["cells"])))
            tds.append(f'<td class="num">{" / ".join(parts) if parts else "–"}</td>')
        body.append(f"<tr><th>{esc(_label(rv))}</th>{''.join(tds)}</tr>")
    return (f'{title}<p><small>cell: {esc(cells_head)}</small></p><div class="scroll"><table class="view">'
            f'{head}{"".join(body)}</table></div>')
