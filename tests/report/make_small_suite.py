#!/usr/bin/env python3
"""A small main job for the report tests: make_small_suite.py FIVELINK SOURCE_ROOT WORK_DIR.

Writes WORK_DIR/scenarios/: short copies of four suite scenarios (the same
names, so the claims that read them apply: at most 3 steps / 3 s each) and
suite_sweeps/dehghani_friction_sweep.toml (2 runs of 2 steps over
plant.friction = 0.5, 1.0). Runs `FIVELINK suite --scenarios WORK_DIR/scenarios
--out WORK_DIR/out` (which writes WORK_DIR/out/index.html), then adds what
later parts of the main job will write, so the page shows each kind: a
walk.gif in one run folder, a map.png in the sweep folder, and an extra
gait front WORK_DIR/out/gait_front/ (front.json of three points, front.png); and writes the report again
with scripts/report.py. Exit status of the first failing step.
"""
import json
import os
import shutil
import subprocess
import sys
import tomllib

SCENARIOS = ("dehghani_nominal", "dehghani_stair20", "muwu_dsp_nominal", "baseline_dehghani_collapse")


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
    rc = subprocess.call([fivelink, "suite", "--scenarios", scen, "--out", out, "--jobs", "2", "--quiet"])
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
    rc = subprocess.call(["/usr/bin/python3", os.path.join(root, "scripts", "report.py"), out])
    if rc != 0:
        return rc
    return check_front(os.path.join(out, "index.html"))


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
