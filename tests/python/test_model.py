"""fivelink imports; Robot's model numbers equal `fivelink inspect --json`."""
import json
import os
import subprocess
import unittest

import numpy as np

import fivelink

THETA = [0.21, -0.13, 0.05, 2.9, 3.3]
DTHETA = [0.7, -1.1, 0.4, 1.9, -0.6]


def inspect(model):
    out = subprocess.run([fivelink.program(), "inspect", "--robot", model, "--json",
                          "--theta", ",".join(map(repr, THETA)), "--dtheta", ",".join(map(repr, DTHETA))],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


class ModelTest(unittest.TestCase):
    def test_import(self):
        self.assertEqual(sorted(fivelink.robot_names()), ["dehghani", "muwu2004", "rabbit"])
        self.assertTrue(os.path.isdir(os.environ["FIVELINK_DATA_DIR"]))

    def test_against_inspect(self):
        for name in ("dehghani", "muwu2004", "rabbit"):
            with self.subTest(model=name):
                ref = inspect(name)
                r = fivelink.Robot(name)
                th, dth = np.array(THETA), np.array(DTHETA)
                np.testing.assert_allclose(r.mass_matrix(th), np.array(ref["D"]), rtol=0, atol=1e-12)
                np.testing.assert_allclose(r.coriolis(th, dth), ref["C_dtheta"], rtol=0, atol=1e-12)
                np.testing.assert_allclose(r.gravity(th), ref["G"], rtol=0, atol=1e-12)
                np.testing.assert_allclose(r.bias(th, dth), np.add(ref["C_dtheta"], ref["G"]), rtol=0, atol=1e-12)
                self.assertAlmostEqual(r.kinetic_energy(th, dth), ref["kinetic_energy"], delta=1e-12)
                self.assertAlmostEqual(r.potential_energy(th), ref["potential_energy"], delta=1e-12)
                self.assertAlmostEqual(r.zeta(th, dth), ref["zeta"], delta=1e-12)
                k = r.kinematics(th)
                np.testing.assert_allclose(k["com"], ref["com"], rtol=0, atol=1e-12)
                np.testing.assert_allclose(k["hip"], ref["hip"], rtol=0, atol=1e-12)
                np.testing.assert_allclose(k["swing_foot"], ref["swing_foot"], rtol=0, atol=1e-12)
                np.testing.assert_allclose(r.com(th), ref["com"], rtol=0, atol=1e-12)
                # D theta_ddot + bias = tau_gen
                dd = r.forward_dynamics(th, dth, np.zeros(5))
                np.testing.assert_allclose(r.inverse_dynamics(th, dth, dd), np.zeros(5), atol=1e-9)

    def test_impact(self):
        r = fivelink.Robot("dehghani")
        a = 0.15
        th = np.array([a, a, 0.0, np.pi - a, np.pi - a])  # swing foot on the ground
        post = r.impact(th, np.array([-1.0, -1.0, 0.0, -1.0, -1.0]))
        self.assertEqual(post["stance"], 1)
        # the new base foot is at rest; relabelled angles per model/impact.h
        np.testing.assert_allclose(post["v_W_base"], [0.0, 0.0], atol=1e-12)
        np.testing.assert_allclose(post["theta"], [-a, -a, 0.0, np.pi + a, np.pi + a], atol=1e-12)
        self.assertEqual(post["impulse"].shape, (2,))
        # relabel twice is the identity
        back = fivelink.Robot("dehghani", "right").relabel(post["theta"], post["dtheta"])
        np.testing.assert_allclose(fivelink.Robot("dehghani").relabel(back["theta"], back["dtheta"])["theta"],
                                   post["theta"], atol=1e-12)

    def test_out_and_sequences(self):
        # out= gets the same numbers as a new array and is returned itself;
        # lists and tuples of floats (or ints) are read like arrays.
        r = fivelink.Robot("muwu2004")
        th, dth, dd = np.array(THETA), np.array(DTHETA), np.array([0.5, -0.25, 1.0, 2.0, -1.0])
        calls = {"inverse_dynamics": (th, dth, dd), "bias": (th, dth), "coriolis": (th, dth),
                 "gravity": (th,), "forward_dynamics": (th, dth, dd)}
        for name, args in calls.items():
            with self.subTest(function=name):
                f = getattr(r, name)
                fresh = f(*args)
                out = np.full(5, np.nan)
                self.assertIs(f(*args, out), out)
                np.testing.assert_array_equal(out, fresh)
                self.assertIs(f(*args, out=out), out)
                np.testing.assert_array_equal(f(*[list(a) for a in args]), fresh)
                np.testing.assert_array_equal(f(*[tuple(a.tolist()) for a in args]), fresh)
                for bad in (np.zeros(4), np.zeros(5, dtype=np.float32), np.zeros(10)[::2], [0.0] * 5):
                    with self.assertRaisesRegex(TypeError, f"{name}: out must be a writeable"):
                        f(*args, bad)
                frozen = np.zeros(5)
                frozen.flags.writeable = False
                with self.assertRaises(TypeError):
                    f(*args, frozen)
        np.testing.assert_array_equal(r.gravity([0, 0, 0, 3, 3]), r.gravity(np.array([0.0, 0.0, 0.0, 3.0, 3.0])))

    def test_bad_input(self):
        with self.assertRaises(Exception):
            fivelink.Robot("nosuch")
        with self.assertRaises(TypeError):
            fivelink.Robot("dehghani").mass_matrix([1.0, 2.0])


if __name__ == "__main__":
    unittest.main()
