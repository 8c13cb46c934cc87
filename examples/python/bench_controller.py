"""Cost of a Python controller in the harness: median thread-CPU time per
harness step (Session::step with the Python posture_ct twin) over a bare
engine step, beside the same numbers for the C++ posture_ct, in one run
(timed as `fivelink bench` does; see harness::timeSessionSteps).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/bench_controller.py [--json]
"""
import json
import os
import sys
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fivelink  # noqa: E402
from posture_ct import PostureCT  # noqa: E402


def main(argv):
    scenario = os.path.join(os.environ.get("FIVELINK_DATA_DIR", "."), "bench", "scenarios", "dehghani_stand.toml")
    with open(scenario, "rb") as f:
        table = tomllib.load(f)
    opts = table["controller"]["options"]
    cpp = fivelink.bench_step(scenario, None, batches=21, steps=200)
    py = fivelink.bench_step(scenario, PostureCT(table["plant"]["params"], 0, opts["kp"], opts["kd"]),
                             batches=21, steps=200)
    rows = [("posture_ct (C++)", cpp), ("posture_ct (Python twin)", py)]
    if "--json" in argv:
        print(json.dumps({name: r for name, r in rows}, indent=2))
        return
    print(f"scenario {cpp['scenario']}: median ns per step over {py['batches']} batches of {py['steps_per_batch']}")
    print(f"{'controller':28s} {'bare step':>10s} {'harness step':>13s} {'ratio':>7s}")
    for name, r in rows:
        print(f"{name:28s} {r['bare_step_ns']:10.0f} {r['harness_step_ns']:13.0f} {r['ratio']:7.2f}")
    print(f"Python controller over C++ harness step: {py['harness_step_ns'] / cpp['harness_step_ns']:.2f}x")


if __name__ == "__main__":
    main(sys.argv)
