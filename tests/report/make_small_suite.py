#!/usr/bin/env python3
"""A small main job for the report tests: make_small_suite.py FIVELINK SOURCE_ROOT WORK_DIR.

Writes WORK_DIR/scenarios/: short copies of five suite scenarios (the same
names, so the claims that read them apply: at most 3 steps / 3 s each) and
suite_sweeps/dehghani_friction_sweep.toml (2 runs of 2 steps over
plant.friction = 0.5, 1.0). Runs `FIVELINK suite --scenarios WORK_DIR/scenarios
--out WORK_DIR/out --no-cards` (which writes WORK_DIR/out/index.html), then adds what
later parts of the main job will write, so the page shows each kind: a
walk.gif in one run folder, a map.png in the sweep folder, an extra
gait front WORK_DIR/out/gait_front/ (front.json of three points, front.png),
and a leaderboard WORK_DIR/out/cards/ of two rows (leaderboard.json in the
schema of src/card/leaderboard.h, each card's card.json and card.png); and
writes the report again with scripts/report.py, then checks the gait front,
the leaderboard and the law (40) against HZD sections. Exit status of the
first failing step.
"""
import json
import os
import shutil
import subprocess
import sys
import tomllib

SCENARIOS = ("dehghani_nominal", "dehghani_stair20", "muwu_dsp_nominal", "baseline_dehghani_collapse", "dehghani_hzd")


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(e) for e in v) + "]"
    raise TypeError(v)


def toml_dump(doc, prefix=""):
    """TOML for nested tables of scalars and arrays (what scenario files hold)."""
    lines = [f"{k} = {toml_value(v)}" for k, v in doc.items() if not isinstance(v, dict)]
    for k, v in doc.items():
        if isinstance(v, dict):
            name = f"{prefix}.{k}" if prefix else k
            lines += ["", f"[{name}]", toml_dump(v, name)]
    return "\n".join(lines)


def shorten(doc):
    stop = doc.setdefault("stop", {})
    stop["duration"] = min(float(stop.get("duration", 3.0)), 3.0)
    if "max_steps" in stop:
        stop["max_steps"] = min(int(stop["max_steps"]), 3)
    opts = doc.get("controller", {}).get("options", {})
    if "analytic_steps" in opts:
        opts["analytic_steps"] = min(int(opts["analytic_steps"]), 3)
    doc["suite"] = True
    doc.pop("record", {}).get("compare_with")  # no comparison with a run left out
    doc["record"] = {"trace_every": 8, "frame_fps": 4, "stick_dt": 0.15}
    return doc


def front_point(postures, index, bound, dzeta_sq, work, torque, predicted, engine, note=""):
    """One point of gait_front/front.json as src/studies/gait_front.h writes it (the keys the report reads)."""
    tols = ("0.01", "0.02", "0.05")
    p = {"postures": postures, "index": index, "max_delta_zeta_sq": bound, "delta_zeta_sq": dzeta_sq,
         "work": work, "work_relative_to_min": work / 2.3009, "max_abs_torque": torque,
         "steps_predicted": predicted[1], "steps_engine": engine[1],
         "steps_predicted_by_tol": dict(zip(tols, predicted)), "steps_engine_by_tol": dict(zip(tols, engine)),
         "gait_file": f"gaits/{postures}_{index:02d}.json"}
    if note:
        p["note"] = note
    return p


# A front of three gaits (values of a main job's front, shortened): the table,
# the missing MuJoCo count of a fallen run and the answer all appear.
FRONT = {
    "description": "test front: gait design with delta_zeta_sq <= C, each gait walked on MuJoCo",
    "tolerance": 0.02, "tolerances": [0.01, 0.02, 0.05], "zeta_scale": 0.8, "work_unit": "J per step",
    "points": [front_point("table2", 0, 0.95, 0.8107, 3.57, 62.0, (14, 11, 7), (13, 10, 6)),
               front_point("free", 5, 0.5484, 0.5484, 6.712, 357.9, (5, 4, 3), (5, 4, 3)),
               front_point("free", 12, 0.2234, 0.2234, 60.22, 105.5, (2, 2, 1), (None, None, None),
                           "1 %: no count (engine run fell)")],
    "answer": {"claim": "converges within 4 touchdowns from 0.8 zeta0*", "exists": True, "tolerance": 0.02,
               "point": {"postures": "free", "index": 5, "gait_file": "gaits/free_05.json"},
               "delta_zeta_sq": 0.5484, "work": 6.712, "work_relative_to_min": 6.712 / 2.3009,
               "steps_predicted": 4, "steps_engine": 4},
}

TINY_SWEEP = '''base = "../dehghani_nominal.toml"
name = "dehghani_friction_sweep"
seed = 50

[set]
suite = false
stop.max_steps = 2
controller.options.analytic_steps = 0

[[axis]]
key = "plant.friction"
values = [0.5, 1.0]
'''


def main(argv):
    fivelink, root, work = argv
    scen = os.path.join(work, "scenarios")
    out = os.path.join(work, "out")
    for d in (scen, out):
        shutil.rmtree(d, ignore_errors=True)
    os.makedirs(os.path.join(scen, "suite_sweeps"))
    for name in SCENARIOS:
        with open(os.path.join(root, "scenarios", name + ".toml"), "rb") as f:
            doc = shorten(tomllib.load(f))
        with open(os.path.join(scen, name + ".toml"), "w") as f:
            f.write(toml_dump(doc) + "\n")
    with open(os.path.join(scen, "suite_sweeps", "dehghani_friction_sweep.toml"), "w") as f:
        f.write(TINY_SWEEP)
    rc = subprocess.call([fivelink, "suite", "--scenarios", scen, "--out", out, "--jobs", "2", "--quiet",
                          "--no-cards"])
    if rc != 0:
        print(f"make_small_suite.py: fivelink suite exited with {rc}")
        return rc
    if not os.path.isfile(os.path.join(out, "index.html")):
        print("make_small_suite.py: fivelink suite wrote no index.html")
        return 1
    # What later parts of the main job add: a video, a sweep map, an extra JSON section.
    from PIL import Image
    frames = sorted(os.listdir(os.path.join(out, "dehghani_nominal", "frames")))[:3]
    imgs = [Image.open(os.path.join(out, "dehghani_nominal", "frames", f)).convert("P") for f in frames]
    imgs[0].save(os.path.join(out, "dehghani_nominal", "walk.gif"), save_all=True, append_images=imgs[1:],
                 duration=250, loop=0)
    shutil.copy(os.path.join(out, "dehghani_nominal", "stick.png"),
                os.path.join(out, "sweeps", "dehghani_friction_sweep", "map.png"))
    os.makedirs(os.path.join(out, "gait_front"), exist_ok=True)
    with open(os.path.join(out, "gait_front", "front.json"), "w") as f:
        json.dump(FRONT, f)
    shutil.copy(os.path.join(out, "dehghani_nominal", "stick.png"), os.path.join(out, "gait_front", "front.png"))
    write_leaderboard(out, os.path.join(out, "dehghani_nominal", "stick.png"))
    rc = subprocess.call(["/usr/bin/python3", os.path.join(root, "scripts", "report.py"), out])
    if rc != 0:
        return rc
    index = os.path.join(out, "index.html")
    return check_front(index) or check_leaderboard(index) or check_hzd(index)


def lb_cell(threshold, best, card, whole=False, monotone=True):
    return {"threshold": threshold, "monotone": monotone, "whole_range_survived": whole, "note": "",
            "best": best, "card": card}


# Two rows of a leaderboard (values of a main job's, shortened): a best cell in
# each row, a family the whole range of which survived, a non-monotone one.
LEADERBOARD = {
    "schema": "fivelink-leaderboard/1", "reference": {"controller": "law40", "robot": "dehghani"},
    "columns": [{"family": "push_forward", "unit": "N·s", "harder": "larger", "threshold_is": "largest survived"},
                {"family": "torque_limit", "unit": "N·m", "harder": "smaller", "threshold_is": "smallest survived"}],
    "rows": [{"controller": "law40", "robot": "dehghani", "scenario": "scenarios/dehghani_nominal.toml",
              "card": "law40_dehghani/card.json", "group": "walking", "wall_s": 40.0,
              "cells": {"push_forward": lb_cell(6.25, True, "law40_dehghani/card.json"),
                        "torque_limit": lb_cell(70.0, False, "law40_dehghani/card.json", monotone=False)}},
             {"controller": "hzd", "robot": "dehghani", "scenario": "scenarios/dehghani_hzd.toml",
              "card": "hzd_dehghani/card.json", "group": "walking", "wall_s": 50.0,
              "cells": {"push_forward": lb_cell(3.5, False, "hzd_dehghani/card.json"),
                        "torque_limit": lb_cell(8.0, True, "hzd_dehghani/card.json", whole=True)}}],
    "best": {"push_forward": [0], "torque_limit": [1]}, "wall_s": 90.0, "jobs": 2,
}


def write_leaderboard(out, png):
    cards = os.path.join(out, "cards")
    for r in LEADERBOARD["rows"]:
        d = os.path.join(cards, os.path.dirname(r["card"]))
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "card.json"), "w") as f:
            json.dump({"controller": r["controller"], "robot": r["robot"], "families": []}, f)
        shutil.copy(png, os.path.join(d, "card.png"))
    with open(os.path.join(cards, "leaderboard.json"), "w") as f:
        json.dump(LEADERBOARD, f)
    with open(os.path.join(cards, "leaderboard.md"), "w") as f:
        f.write("| controller | robot |\n")


def check_leaderboard(index):
    """The leaderboard shows as its own section: one row per entry, each row linking to its card.json and
    card.png, each cell to its card.json, the best cell of each column marked, every card.png shown."""
    with open(index, encoding="utf-8") as f:
        page = f.read()
    want = ['id="leaderboard"', '<table class="leaderboard">', '<a href="cards/law40_dehghani/card.json">card.json</a>',
            '<a href="cards/hzd_dehghani/card.png">card.png</a>', '<img src="cards/law40_dehghani/card.png"',
            '<img src="cards/hzd_dehghani/card.png"', "<strong>6.25 ★</strong>", "<strong>≥ 8 ★</strong>", "70 !",
            '<a href="cards/leaderboard.json">leaderboard.json</a>', 'href="#leaderboard"']
    missing = [w for w in want if w not in page]
    rows, best = page.count('<tr class="lb-row"'), page.count('data-best="1"')
    cell_links = page.count('<a href="cards/hzd_dehghani/card.json">')
    if missing or rows != 2 or best != 2 or cell_links != 3:
        print(f"make_small_suite.py: {index}: leaderboard section wrong: missing {missing}, {rows} rows, "
              f"{best} best cells, {cell_links} links to the HZD card (want 2, 2, 3)")
        return 1
    return 0


def check_hzd(index):
    """The law (40) against HZD section: its table with both dehghani walks' numbers, the stair row with both
    runs, the cards row from the leaderboard (law (40) survives the push further, HZD the torque limit)."""
    with open(index, encoding="utf-8") as f:
        page = f.read()
    want = ['id="hzd"', '<table class="hzd-compare">', 'data-run="dehghani_hzd" data-key="metrics.peak_torque"',
            'data-run="dehghani_nominal" data-key="metrics.cost_of_transport"',
            'data-run="dehghani_hzd" data-key="map_rate">0.808<', 'data-run="dehghani_nominal" data-key="map_rate">0.811<',
            '<table class="hzd-disturbed">', '<a href="dehghani_stair20/summary.json">completed',
            'data-card="law40_dehghani">1 family', 'data-card="hzd_dehghani">1 family']
    missing = [w for w in want if w not in page]
    if missing:
        print(f"make_small_suite.py: {index}: law (40) against HZD section wrong: missing {missing}")
        return 1
    return 0


def check_front(index):
    """The front shows as its own section: front.png, one table row per point with units, the answer."""
    with open(index, encoding="utf-8") as f:
        page = f.read()
    want = ['<img src="gait_front/front.png"', '<table class="front">', "work per step [J]",
            "peak torque [N·m]", "steps predicted / MuJoCo, 2 %", "<td>free</td><td>5</td>",
            "<td>4 / 4</td>", "<td>2 / —</td>", "Answer", 'data-claim="s002-fast-gait-work" data-source="gait_front/front.json"']
    missing = [w for w in want if w not in page]
    rows = page.count("<tr><td>table2</td>") + page.count("<tr><td>free</td>")
    if missing or rows != len(FRONT["points"]):
        print(f"make_small_suite.py: {index}: gait front section wrong: missing {missing}, "
              f"{rows} rows for {len(FRONT['points'])} points")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
