"""The Python twin of posture_ct (examples/python/posture_ct.py) and the C++
controller on the same scenario: their in-memory traces agree to 1e-9."""
import os
import sys
import tomllib
import unittest

import numpy as np

import fivelink

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "python"))
from posture_ct import PostureCT  # noqa: E402

SCENARIO = "bench/scenarios/dehghani_stand.toml"


class TwinTest(unittest.TestCase):
    def test_twin_traces_agree(self):
        with open(SCENARIO, "rb") as f:
            d = tomllib.load(f)
        d["stop"]["duration"] = 0.5
        d["record"] = {"trace_every": 1}
        d["initial"]["dtheta"] = [0.3, -0.2, 0.4, 0.1, -0.3]  # a transient to track, not a rest state
        opts = d["controller"]["options"]
        cpp = fivelink.run(d)
        py = fivelink.run(d, controller=PostureCT(d["plant"]["robot"], 0, opts["kp"], opts["kd"]))
        self.assertEqual(cpp.status, "completed")
        self.assertEqual(py.status, cpp.status)
        self.assertEqual(list(py.trace), list(cpp.trace))
        self.assertGreater(len(cpp.trace["t"]), 400)
        worst = 0.0
        for name in cpp.trace:
            diff = np.max(np.abs(py.trace[name] - cpp.trace[name]))
            scale = max(1.0, np.max(np.abs(cpp.trace[name])))
            worst = max(worst, diff / scale)
            self.assertLessEqual(diff, 1e-9 * scale, name)
        # the run moved: the errors are not all zero
        self.assertGreater(np.max(np.abs(cpp.trace["err_theta1"])), 1e-4)
        print(f"twin: {len(cpp.trace)} columns x {len(cpp.trace['t'])} rows, worst relative difference {worst:.2e}")


if __name__ == "__main__":
    unittest.main()
