"""fivelink.Session: stepped from Python on run()'s loop. The same summary and
zeta0 sequence as run(); a restored state continues the same way twice;
step(tau) and its errors; a Python controller starts on initial.gait as the
built-in law (40) does (Gait.start_state and the C++ run's first trace row)
and refuses initial.theta beside it; status is "running" until the run ends."""
import json
import unittest

import numpy as np

import fivelink

NOMINAL = "scenarios/dehghani_nominal.toml"
STAND = "bench/scenarios/dehghani_stand.toml"


def without_timing(summary):
    """summary.json without the keys that hold wall times (they differ per run)."""
    s = json.loads(json.dumps(summary))
    for key in ("wall_time_s", "wall_time_per_phase_s", "real_time_factor_stepping"):
        s.pop(key, None)
    return s


class SessionMatchesRun(unittest.TestCase):
    def test_step_gives_the_summary_of_run(self):
        ref = fivelink.run(NOMINAL)
        sim = fivelink.Session(NOMINAL)
        sim.reset()
        n = 0
        while not sim.done:
            sim.step()
            n += 1
        got = sim.result()
        self.assertEqual(got.status, ref.status)
        self.assertEqual(got.summary["metrics"]["zeta0"], ref.summary["metrics"]["zeta0"])
        self.assertGreater(len(ref.summary["metrics"]["zeta0"]), 5)
        self.assertEqual(without_timing(got.summary), without_timing(ref.summary))
        self.assertEqual(n, sim.engine_steps)
        for name, col in ref.trace.items():
            np.testing.assert_array_equal(got.trace[name], col, err_msg=name)

    def test_status_is_running_until_the_run_ends(self):
        for path, end in (("scenarios/baseline_muwu_stand.toml", "completed"),
                          ("scenarios/baseline_dehghani_collapse.toml", "fell")):
            sim = fivelink.Session(path)
            self.assertEqual(sim.status, "running", "before the first step")
            sim.step()
            self.assertFalse(sim.done)
            self.assertEqual(sim.status, "running", "during the run")
            while not sim.done:
                sim.step()
            self.assertEqual(sim.status, end, "after the run")
            self.assertEqual(sim.result().status, end)
            sim.reset()
            self.assertEqual(sim.status, "running", "after reset()")

    def test_result_before_done_is_an_error(self):
        sim = fivelink.Session(STAND)
        sim.reset()
        sim.step()
        with self.assertRaises(ValueError) as cm:
            sim.result()
        self.assertIn("not over", str(cm.exception))


class SessionState(unittest.TestCase):
    def continuation(self, sim, n):
        return np.array([np.concatenate([sim.step().theta, sim.observation.dtheta]) for _ in range(n)])

    def test_restored_state_continues_the_same_way_twice(self):
        sim = fivelink.Session(NOMINAL)
        sim.reset()
        # mid-run: past the first touchdown, so the controller's phase and stance matter
        while sim.touchdowns < 2:
            sim.step()
        saved = sim.state()
        first = self.continuation(sim, 3000)
        self.assertGreater(sim.touchdowns, 2)
        sim.set_state(saved)
        self.assertEqual(sim.t, saved["t"])
        self.assertEqual(sim.touchdowns, saved["touchdowns"])
        second = self.continuation(sim, 3000)
        sim.set_state(saved)
        third = self.continuation(sim, 3000)
        np.testing.assert_array_equal(first, second)
        np.testing.assert_array_equal(second, third)

    def test_restored_state_with_torques_and_a_perturbation(self):
        sim = fivelink.Session(STAND)
        sim.reset()
        rng = np.random.default_rng(1)
        ankle_free = np.array([0.0, 1, 1, 1, 1])  # the dehghani stance ankle is passive
        for _ in range(200):
            sim.step(rng.uniform(-5, 5, 5) * ankle_free)
        saved = sim.state()
        taus = rng.uniform(-5, 5, (100, 5)) * ankle_free
        a = np.array([sim.step(t).theta.copy() for t in taus])
        sim.set_state(saved)
        b = np.array([sim.step(t).theta.copy() for t in taus])
        np.testing.assert_array_equal(a, b)
        # an edited state: the plant starts from the edit
        edited = dict(saved)
        edited["qvel"] = saved["qvel"] + 0.01
        sim.set_state(edited)
        np.testing.assert_array_equal(sim.state()["qvel"], edited["qvel"])
        c = np.array([sim.step(t).theta.copy() for t in taus])
        self.assertFalse(np.array_equal(a, c))

    def test_state_of_another_session_is_refused(self):
        one, two = fivelink.Session(STAND), fivelink.Session(STAND)
        with self.assertRaises(ValueError) as cm:
            two.set_state(one.state())
        self.assertIn("another Session", str(cm.exception))


class SessionTorques(unittest.TestCase):
    def test_step_tau_applies_the_torques(self):
        sim = fivelink.Session(STAND)
        sim.reset()
        sim.step(np.zeros(5))
        np.testing.assert_array_equal(sim.state()["ctrl"], np.zeros(4))  # 4 motors: the ankle is passive
        sim.step([0.0, 1.0, 2.0, 3.0, 4.0])
        self.assertEqual(sorted(sim.state()["ctrl"]), [1.0, 2.0, 3.0, 4.0])
        with self.assertRaises(ValueError) as cm:  # the plant's own check: no ankle motor
            sim.step([1.0, 0, 0, 0, 0])
        self.assertIn("no ankle actuators", str(cm.exception))

    def test_bad_torques_are_one_line_errors(self):
        sim = fivelink.Session(STAND)
        sim.reset()
        for bad, kind in (([1.0, 2.0], ValueError), (np.zeros((5, 1)), ValueError),
                          ([0, 0, float("nan"), 0, 0], ValueError), ("five", (TypeError, ValueError))):
            with self.assertRaises(kind) as cm:
                sim.step(bad)
            self.assertNotIn("\n", str(cm.exception))
            self.assertIn("5 joint torques" if "nan" not in repr(bad) else "finite", str(cm.exception))
        self.assertEqual(sim.engine_steps, 0)

    def test_seed_sets_the_sensor_noise(self):
        d = {"name": "noisy", "plant": {"robot": "dehghani"},
             "controller": {"type": "posture_ct", "options": {"kp": 400.0, "kd": 40.0}},
             "initial": {"theta": [0.15, 0.15, 0.0, 2.991592653589793, 2.991592653589793]},
             "stop": {"duration": 0.05},
             "disturbance": [{"kind": "sensor_noise", "angle_std": 0.01}]}

        def torques(seed):
            sim = fivelink.Session(d)
            sim.reset(seed=seed)
            while not sim.done:
                sim.step()
            r = sim.result()
            return np.stack([r.trace[k] for k in r.trace if k.startswith("tau_")])

        np.testing.assert_array_equal(torques(3), torques(3))
        self.assertFalse(np.array_equal(torques(3), torques(4)))
        self.assertFalse(np.array_equal(torques(None), torques(4)))


class GaitStart(unittest.TestCase):
    def test_python_controller_starts_on_the_gait(self):
        class Zero:
            def stance(self):
                return 0

            def reset(self, obs):
                self.theta0 = np.array(obs.theta)
                self.dtheta0 = np.array(obs.dtheta)

            def compute(self, obs, dt):
                return np.zeros(5)

        g = fivelink.Gait("models/gaits/dehghani_step035.json")
        theta, dtheta = g.start_state()
        np.testing.assert_allclose(theta, g.q(0.0), rtol=0, atol=0)
        np.testing.assert_allclose(dtheta, g.dq_ds(0.0) * g.sdot0, rtol=1e-15, atol=0)
        c = Zero()
        r = fivelink.run(NOMINAL, controller=c)
        np.testing.assert_array_equal(c.theta0, theta)
        np.testing.assert_array_equal(c.dtheta0, dtheta)
        ref = fivelink.run(NOMINAL)  # law (40) in C++
        for i in range(1, 6):
            self.assertEqual(ref.trace[f"theta{i}"][0], theta[i - 1], i)
            self.assertEqual(r.trace[f"theta{i}"][0], theta[i - 1], i)
            self.assertEqual(ref.trace[f"dtheta{i}"][0], dtheta[i - 1], i)
        sim = fivelink.Session(NOMINAL, controller=Zero())
        obs = sim.reset()
        np.testing.assert_array_equal(obs.theta, theta)
        # Starting on the gait, it refuses a given initial.theta (one line: the key and what to use).
        d = {"name": "both", "plant": {"robot": "dehghani"},
             "initial": {"gait": "models/gaits/dehghani_step035.json", "theta": list(theta)},
             "stop": {"duration": 0.01}}
        with self.assertRaises(ValueError) as cm:
            fivelink.Session(d, controller=Zero())
        self.assertIn("key 'initial.theta'", str(cm.exception))
        self.assertIn("initial.zeta_scale", str(cm.exception))
        self.assertNotIn("\n", str(cm.exception))

    def test_gait_evaluation(self):
        g = fivelink.Gait("models/gaits/dehghani_step035.json")
        self.assertEqual(g.robot, "dehghani")
        a = g.coefficients
        s = 0.3
        # Horner (the C++) against the power sum: a few ulps of values of order 1-10
        powers = np.array([s ** k for k in range(6)])
        np.testing.assert_allclose(g.q(s), a @ powers, rtol=1e-12, atol=1e-12)
        d = np.array([k * s ** (k - 1) if k else 0.0 for k in range(6)])
        np.testing.assert_allclose(g.dq_ds(s), a @ d, rtol=1e-12, atol=1e-12)
        dd = np.array([k * (k - 1) * s ** (k - 2) if k > 1 else 0.0 for k in range(6)])
        np.testing.assert_allclose(g.ddq_ds2(s), a @ dd, rtol=1e-12, atol=1e-12)
        # q' against a central difference (h = 1e-6: truncation ~1e-12, rounding ~1e-10)
        h = 1e-6
        np.testing.assert_allclose(g.dq_ds(s), (g.q(s + h) - g.q(s - h)) / (2 * h), atol=1e-8)
        with self.assertRaises(ValueError):
            g.start_state(zeta_scale=-1.0)
        with self.assertRaises(ValueError) as cm:
            fivelink.Gait("models/gaits/no_such_gait.json")
        self.assertIn("no_such_gait.json", str(cm.exception))


if __name__ == "__main__":
    unittest.main()
