"""The Python twin of posture_ct (fivelink.posture_ct, run by
examples/python/posture_ct.py) against the C++ controller.

- Same states: the C++ controller runs a transient with a trace row per
  engine step; the twin is handed each row's state and must return the
  torques (and tracking errors) the C++ controller applied over the next
  step, with the ankle passive (dehghani) and actuated (muwu2004).
- Same runs: the twin drives the scenario itself and the two in-memory
  traces agree to 1e-9.
- The closed-form joint-torque maps of the twin equal S^-1 and the least
  squares through pinv(S[:, 1:]) built from fivelink.joint_torque_map().
"""
import os
import sys
import tomllib
import unittest

import numpy as np

import fivelink

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "python"))
from posture_ct import PostureCT  # noqa: E402

SCENARIO = "bench/scenarios/dehghani_stand.toml"
# Chain order of the joint torques, stance leg left: stance ankle, knee, hip, swing hip, knee.
JOINT_COLUMNS = ["tau_l_ankle", "tau_l_knee", "tau_l_hip", "tau_r_hip", "tau_r_knee"]
# The twin computes a and tau_gen with the same floating-point operations
# as the C++ controller (the same C++ model functions through the binding),
# so only the joint-torque map differs: the closed form against Eigen's
# matrix-vector product with S^-1 or pinv(S_int), equal in exact arithmetic.
# Each output is a sum of at most five terms with coefficients <= 1 in
# magnitude, pinv's entries carry their own rounding (~1e-16), so the two
# agree to a few units of 2^-52 of max |tau_gen|; 1e-13 of it is ~450x that.
TORQUE_TOL = 1e-13


class Obs:
    def __init__(self, theta, dtheta):
        self.theta = np.ascontiguousarray(theta, dtype=float)
        self.dtheta = np.ascontiguousarray(dtheta, dtype=float)


def transient(path, duration, controller=None):
    with open(path, "rb") as f:
        d = tomllib.load(f)
    d["stop"]["duration"] = duration
    d["record"] = {"trace_every": 1}
    d.setdefault("initial", {})["dtheta"] = [0.3, -0.2, 0.4, 0.1, -0.3]  # a transient to track, not a rest state
    if controller:
        d["controller"] = controller
    return d


def states(trace, k):
    return Obs([trace[f"theta{i}"][k] for i in range(1, 6)], [trace[f"dtheta{i}"][k] for i in range(1, 6)])


class TwinTest(unittest.TestCase):
    def check_same_states(self, d, ankle):
        cpp = fivelink.run(d)
        tr = cpp.trace
        self.assertEqual(int(np.max(tr["stance"])), 0, "the stance stays left")
        opts = d["controller"]["options"]
        twin = PostureCT(d["plant"]["robot"], 0, opts["kp"], opts["kd"], ankle_torque=ankle)
        twin.reset(states(tr, 0))
        rows = len(tr["t"])
        self.assertGreater(rows, 100)
        worst = 0.0
        for k in range(rows - 1):
            # Row k holds the state after engine step k; row k + 1 the
            # torques computed from it and applied over step k + 1.
            obs = states(tr, k)
            tau = twin.compute(obs, 0.0)
            # what the C++ controller was given and applied (ankle column absent: passive ankle)
            applied = [tr[c][k + 1] if c in tr else 0.0 for c in JOINT_COLUMNS]
            tau_gen = twin.robot.inverse_dynamics(obs.theta, obs.dtheta, [
                twin.kp * (twin.theta_d[i] - obs.theta[i]) - twin.kd * obs.dtheta[i] for i in range(5)])
            scale = max(1.0, float(np.max(np.abs(tau_gen))))
            for j in range(5):
                worst = max(worst, abs(tau[j] - applied[j]) / scale)
                self.assertLessEqual(abs(tau[j] - applied[j]), TORQUE_TOL * scale, f"row {k}, joint {j}")
            for i in range(5):
                name = f"err_theta{i + 1}"
                self.assertEqual(twin.signal_values()[i], tr[name][k + 1], f"row {k}, {name}")
        self.assertGreater(np.max(np.abs(tr["tau_l_hip"])), 1.0, "the controller did work")
        if ankle:
            self.assertGreater(np.max(np.abs(tr["tau_l_ankle"])), 1.0, "the stance ankle carried torque")
        return worst

    def test_same_states_passive_ankle(self):
        d = transient(SCENARIO, 0.1)
        worst = self.check_same_states(d, ankle=False)
        print(f"twin vs C++ posture_ct (dehghani, passive ankle): worst |difference| / max|tau_gen| = {worst:.1e}")

    def test_same_states_actuated_ankle(self):
        d = transient("scenarios/baseline_muwu_stand.toml", 0.05,
                      {"type": "posture_ct", "options": {"kp": 400.0, "kd": 40.0, "ankle_torque": True}})
        self.assertIn("tau_l_ankle", fivelink.run(dict(d, stop=dict(d["stop"], duration=0.001))).trace)
        worst = self.check_same_states(d, ankle=True)
        print(f"twin vs C++ posture_ct (muwu2004, actuated ankle): worst |difference| / max|tau_gen| = {worst:.1e}")

    def test_closed_form_maps(self):
        # The twin's maps against S^-1 and pinv(S[:, 1:]): with zero gains and
        # zero rates tau_gen = G(theta), so random postures give tau_gen in
        # many directions, each compared with the matrices.
        S = np.asarray(fivelink.joint_torque_map())
        rng = np.random.default_rng(7)
        for ankle in (False, True):
            twin = PostureCT("dehghani", 0, 0.0, 0.0, theta_desired=[0.0] * 5, ankle_torque=ankle)
            for _ in range(200):
                obs = Obs(rng.uniform(-np.pi, np.pi, 5), np.zeros(5))
                tau = np.array(twin.compute(obs, 0.0))
                g = twin.robot.inverse_dynamics(obs.theta, obs.dtheta, np.zeros(5))
                want = np.linalg.solve(S, g) if ankle else np.concatenate([[0.0], np.linalg.pinv(S[:, 1:]) @ g])
                np.testing.assert_allclose(tau, want, rtol=0, atol=TORQUE_TOL * max(1.0, np.max(np.abs(g))))
                if not ankle:  # least squares: S tau misses tau_gen by its mean on every angle
                    np.testing.assert_allclose(g - S @ tau, np.full(5, np.mean(g)), rtol=0, atol=1e-12 * np.max(np.abs(g)))

    def test_twin_traces_agree(self):
        d = transient(SCENARIO, 0.5)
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
