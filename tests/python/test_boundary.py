"""What the Python boundary tells a user: a dict scenario without a name gets
the default name; compute() returning None, the wrong length, a non-1-D
array or NaN ends the run with one line naming the controller, what came
back and what was expected; results as pandas tables."""
import os
import tempfile
import unittest

import numpy as np

import fivelink

STAND = "bench/scenarios/dehghani_stand.toml"


def returning(value):
    class Returns:
        def stance(self):
            return 0

        def reset(self, obs):
            pass

        def compute(self, obs, dt):
            return value

    return Returns()


class DictScenario(unittest.TestCase):
    def test_default_name(self):
        r = fivelink.run({"plant": {"robot": "dehghani"}, "stop": {"duration": 0.02}})
        self.assertEqual(r.summary["scenario"], fivelink.DICT_SCENARIO_NAME)
        r = fivelink.run({"name": "mine", "plant": {"robot": "dehghani"}, "stop": {"duration": 0.02}})
        self.assertEqual(r.summary["scenario"], "mine")
        sim = fivelink.Session({"plant": {"robot": "dehghani"}, "stop": {"duration": 0.02}})
        self.assertEqual(sim.name, fivelink.DICT_SCENARIO_NAME)


class ComputeReturns(unittest.TestCase):
    def check(self, value, came_back):
        r = fivelink.run(STAND, controller=returning(value))
        self.assertEqual(r.status, "error")
        self.assertNotIn("\n", r.error)
        self.assertIn("controller 'Returns'", r.error)
        self.assertIn(came_back, r.error)
        self.assertIn("expected 5 finite joint torques", r.error)
        return r.error

    def test_none(self):
        self.assertTrue(self.check(None, "returned None").startswith("TypeError: "))

    def test_wrong_length(self):
        self.check([1.0, 2.0], "returned 2 values ([1.0, 2.0])")

    def test_not_one_dimensional(self):
        self.check(np.zeros((5, 1)), "shape (5, 1)")
        self.check([[0.0] * 5], "shape (1, 5)")

    def test_nan(self):
        self.check(np.array([0.0, np.nan, 0.0, 0.0, 0.0]), "non-finite torque")
        self.check([0.0, float("inf"), 0.0, 0.0, 0.0], "non-finite torque")

    def test_not_numbers(self):
        self.check("abcde", "returned a str ('abcde')")

    def test_good_returns(self):
        for ok in (np.zeros(5), [0.0] * 5, (0, 0, 0, 0, 0), np.zeros(5, dtype=np.float32), np.zeros(10)[::2]):
            r = fivelink.run(STAND, controller=returning(ok))
            self.assertNotEqual(r.status, "error", (ok, r.error))


class Tables(unittest.TestCase):
    def setUp(self):
        if not fivelink.pandas_available():
            self.skipTest("pandas is not importable (Debian python3-pandas, installed by the bootstrap)")

    def test_trace_and_steps_frames(self):
        r = fivelink.run("scenarios/dehghani_nominal.toml")
        df = r.to_pandas()
        self.assertEqual(list(df.columns), [c["name"] for c in r.trace_columns])
        self.assertEqual(len(df), len(r.trace["t"]))
        np.testing.assert_array_equal(df["theta1"].to_numpy(), r.trace["theta1"])
        steps = r.steps_frame()
        self.assertEqual(len(steps), len(r.steps))
        self.assertEqual(len(steps), r.summary["steps"])
        first = r.steps[0]
        for key, value in first.items():
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                self.assertEqual(steps[key].iloc[0], value, key)

    def test_sweep_table(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            s = fivelink.sweep("scenarios/sweeps/baseline_small.toml", out, jobs=1)
            self.assertEqual(sum(s["status_counts"].values()), 6)
            self.assertEqual(len(s.table), 6)
            self.assertEqual(list(s.table["index"]), list(range(6)))
            self.assertIn("seed", s.table.columns)


if __name__ == "__main__":
    unittest.main()
