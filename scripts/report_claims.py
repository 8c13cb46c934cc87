"""The papers' claims (docs/claims.toml) measured on one suite output folder.

Each [[claim]] names where its value comes from and the rule that decides
its verdict:

    [[claim]]
    id = "s002-stair-recovery"          # unique, [a-z0-9-]+
    paper = "seed002"                   # a key of [papers]
    claim = "..."                       # what the paper says, in words
    paper_value = "about 5 steps"       # the paper's number, as text
    run = "dehghani_stair20"            # a run folder: OUT/<run>/summary.json
    key = "metrics.steps_to_reconverge" # dotted path into it
    unit = "steps"                      # unit of x as shown (after `scale`)
    scale = 1.0                         # x = value * scale (e.g. 1000: m -> mm)
    rule = "x <= 7"                     # Python expression of x (and inputs)
    why = "..."                         # why this rule, shown beside it

Instead of `run`, `file = "PATH.json"` reads OUT/PATH.json (a section's
JSON, e.g. "gait_front/front.json") with `key`. Instead of `run`, `sweep = "NAME"` reads OUT/sweeps/NAME/: with `key` its
summary.json, with `column` its results.csv, the rows chosen by `where`
({column = value}, values compared as text or numbers) and reduced by `agg`:
max, min, mean, p50 (the completed rows' finite values, as the harness's
stats.cc takes them), count (rows), survival (fraction of rows with status
"completed"). A key may hold one `*` to take every element of a list
(e.g. "metrics.per_step.*.peak_swing_height"); `agg` then reduces it.
[claim.inputs] gives further names for the rule, each a table with the same
source keys (run / sweep, key / column, where, agg, scale).

Verdicts: "reproduced" (rule true), "not reproduced" (rule false, or the
run exists and the value is absent), "not applicable" (the run or sweep is
not in this output folder, e.g. a small suite).
"""
import ast
import csv
import json
import math
import os
import tomllib

VERDICTS = ("reproduced", "not reproduced", "not applicable")
ALLOWED_FUNCS = {"abs": abs, "min": min, "max": max}
AGGS = ("max", "min", "mean", "p50", "count", "survival")


class ClaimsError(Exception):
    """A malformed claims file: one line naming the file, the claim and the key."""


# ----------------------------------------------------------------------------- rules

_ALLOWED_NODES = (ast.Expression, ast.BoolOp, ast.And, ast.Or, ast.UnaryOp, ast.Not, ast.USub, ast.UAdd,
                  ast.BinOp, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Compare, ast.Eq, ast.NotEq, ast.Lt,
                  ast.LtE, ast.Gt, ast.GtE, ast.Name, ast.Load, ast.Constant, ast.Call)


def check_rule(rule, names):
    """Parses `rule`; raises ValueError unless it is a plain expression over `names`."""
    tree = ast.parse(rule, mode="eval")
    for node in ast.walk(tree):
        if not isinstance(node, _ALLOWED_NODES):
            raise ValueError(f"'{type(node).__name__}' is not allowed in a rule")
        if isinstance(node, ast.Name) and node.id not in names and node.id not in ALLOWED_FUNCS:
            raise ValueError(f"unknown name '{node.id}' (known: {', '.join(sorted(names))})")
        if isinstance(node, ast.Call) and not (isinstance(node.func, ast.Name) and node.func.id in ALLOWED_FUNCS):
            raise ValueError("only abs, min and max may be called")
    return compile(tree, "<rule>", "eval")


def eval_rule(code, values):
    return bool(eval(code, {"__builtins__": {}}, {**ALLOWED_FUNCS, **values}))  # noqa: S307 (checked AST)


# ----------------------------------------------------------------------------- values

def lookup(doc, key):
    """Dotted path into JSON; a `*` part maps over a list; None when absent."""
    parts = key.split(".")

    def go(o, i):
        if i == len(parts):
            return o
        p = parts[i]
        if p == "*":
            if not isinstance(o, list):
                return None
            out = [go(e, i + 1) for e in o]
            return [v for v in out if v is not None]
        if isinstance(o, dict):
            if p in o:
                return go(o[p], i + 1)
            for j in range(i + 1, len(parts)):  # a key holding a dot, e.g. "0.02"
                joined = ".".join(parts[i:j + 1])
                if joined in o:
                    return go(o[joined], j + 1)
            return None
        if isinstance(o, list) and p.isdigit() and int(p) < len(o):
            return go(o[int(p)], i + 1)
        return None
    return go(doc, 0)


def percentile50(vals):
    """numpy.percentile(vals, 50) with its default linear interpolation (type 7)."""
    s = sorted(vals)
    pos = 0.5 * (len(s) - 1)
    lo = math.floor(pos)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (pos - lo)


def reduce_values(vals, agg):
    finite = [float(v) for v in vals if isinstance(v, (int, float)) and not isinstance(v, bool)
              and math.isfinite(v)]
    if not finite:
        return None
    if agg == "max":
        return max(finite)
    if agg == "min":
        return min(finite)
    if agg == "mean":
        return sum(finite) / len(finite)
    if agg == "p50":
        return percentile50(finite)
    raise ValueError(agg)


def _as_number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def _matches(cell, want):
    if isinstance(want, str):
        return cell == want
    n = _as_number(cell)
    return n is not None and abs(n - float(want)) <= 1e-9 * max(1.0, abs(float(want)))


def read_results(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def source_path(out_dir, src):
    """(the file the value comes from, relative to out_dir, and the folder that must exist)."""
    if "run" in src:
        return os.path.join(src["run"], "summary.json"), src["run"]
    if "file" in src:
        return src["file"], os.path.dirname(src["file"]) or "."
    folder = os.path.join("sweeps", src["sweep"])
    return os.path.join(folder, "results.csv" if "column" in src else "summary.json"), folder


def measure(out_dir, src):
    """(value or None, source file relative to out_dir, present): `present` is False
    when the run or sweep folder is not in out_dir."""
    rel, folder = source_path(out_dir, src)
    path = os.path.join(out_dir, rel)
    if not os.path.isdir(os.path.join(out_dir, folder)) or not os.path.isfile(path):
        return None, rel, False
    agg = src.get("agg")
    if "column" in src:
        rows = read_results(path)
        for col, want in src.get("where", {}).items():
            if rows and col not in rows[0]:
                raise ClaimsError(f"{rel}: no column '{col}' (claims 'where')")
            rows = [r for r in rows if _matches(r.get(col, ""), want)]
        if agg == "count":
            value = float(len(rows))
        elif agg == "survival":
            value = sum(r.get("status") == "completed" for r in rows) / len(rows) if rows else None
        else:
            done = [r for r in rows if r.get("status") == "completed"]
            value = reduce_values([_as_number(r.get(src["column"])) for r in done], agg or "max")
    else:
        with open(path) as f:
            value = lookup(json.load(f), src["key"])
        if isinstance(value, list):
            value = reduce_values(value, agg) if agg else None
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        value = float(value) * float(src.get("scale", 1.0))
    return value, rel, True


# ----------------------------------------------------------------------------- file

SOURCE_KEYS = ("run", "sweep", "file", "key", "column", "where", "agg", "scale")
CLAIM_KEYS = {"id", "paper", "claim", "paper_value", "unit", "rule", "why", "inputs"} | set(SOURCE_KEYS)


def _check_source(where, src):
    if sum(k in src for k in ("run", "sweep", "file")) != 1:
        raise ClaimsError(f"{where}: give exactly one of 'run', 'sweep' and 'file'")
    if "file" in src and not (isinstance(src["file"], str) and src["file"].endswith(".json")):
        raise ClaimsError(f"{where}.file: a .json path inside the output folder")
    for k in ("run", "file"):
        if k in src and "key" not in src:
            raise ClaimsError(f"{where}: '{k}' needs 'key'")
    if "sweep" in src and ("key" in src) == ("column" in src or src.get("agg") in ("count", "survival")):
        raise ClaimsError(f"{where}: 'sweep' needs one of 'key' and 'column'/'agg'")
    if "agg" in src and src["agg"] not in AGGS:
        raise ClaimsError(f"{where}.agg = '{src['agg']}' is not one of {', '.join(AGGS)}")


def load_claims(path):
    """(papers {id: title}, [claim dicts]) after checking every key."""
    try:
        with open(path, "rb") as f:
            doc = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise ClaimsError(f"{path}: {e}")
    papers = doc.get("papers", {})
    claims = doc.get("claim", [])
    seen = set()
    for i, c in enumerate(claims):
        where = f"{path}: claim[{i}] ({c.get('id', '?')})"
        for k in ("id", "paper", "claim", "paper_value", "rule"):
            if not isinstance(c.get(k), str) or not c[k]:
                raise ClaimsError(f"{where}: '{k}' must be a non-empty string")
        unknown = set(c) - CLAIM_KEYS
        if unknown:
            raise ClaimsError(f"{where}: unknown key(s) {', '.join(sorted(unknown))} (allowed: "
                              f"{', '.join(sorted(CLAIM_KEYS))})")
        if c["id"] in seen:
            raise ClaimsError(f"{where}: duplicate id")
        seen.add(c["id"])
        if c["paper"] not in papers:
            raise ClaimsError(f"{where}.paper = '{c['paper']}' is not in [papers] ({', '.join(papers)})")
        _check_source(where, c)
        for name, src in c.get("inputs", {}).items():
            _check_source(f"{where}.inputs.{name}", src)
        try:
            c["_code"] = check_rule(c["rule"], {"x"} | set(c.get("inputs", {})))
        except (SyntaxError, ValueError) as e:
            raise ClaimsError(f"{where}.rule = '{c['rule']}': {e}")
    return papers, claims


def evaluate(out_dir, claim):
    """The claim measured on out_dir: dict with value, source, inputs, verdict, note."""
    value, rel, present = measure(out_dir, claim)
    inputs, note = {}, ""
    all_present = present
    for name, src in claim.get("inputs", {}).items():
        v, _, p = measure(out_dir, src)
        inputs[name] = v
        all_present = all_present and p
    if not all_present:
        verdict, note = "not applicable", "run not in this output"
    elif value is None or any(v is None for v in inputs.values()):
        verdict, note = "not reproduced", "no value (the run ended before it was measured)"
    else:
        try:
            verdict = "reproduced" if eval_rule(claim["_code"], {"x": value, **inputs}) else "not reproduced"
        except (TypeError, ZeroDivisionError) as e:
            verdict, note = "not reproduced", f"rule could not be evaluated: {e}"
    return {"value": value, "source": rel, "inputs": inputs, "verdict": verdict, "note": note}
