#!/usr/bin/env python3
"""Tests of scripts/plots.py on synthetic run directories (run by ctest as
render_plots_py: python3 plots_test.py PATH/TO/plots.py)."""

import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

PLOTS = sys.argv[1] if len(sys.argv) > 1 and sys.argv[1].endswith(".py") else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "plots.py")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def load_module():
    spec = importlib.util.spec_from_file_location("fivelink_plots", PLOTS)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def write_trace(run_dir, columns, n=400, dt=0.005):
    """A synthetic trace: every column a distinct smooth function of t."""
    os.makedirs(run_dir, exist_ok=True)
    with open(os.path.join(run_dir, "trace.csv"), "w") as f:
        f.write(",".join(columns) + "\n")
        for i in range(n):
            t = i * dt
            row = []
            for j, c in enumerate(columns):
                if c == "t":
                    row.append(t)
                elif c.startswith("fz_"):
                    row.append(75.0 + 60.0 * math.sin(2 * math.pi * t + j))
                else:
                    row.append(0.1 * (j + 1) * math.sin(2 * math.pi * (j + 1) * t / 2.0))
            f.write(",".join(f"{v:.6g}" for v in row) + "\n")


def run(run_dir, *extra):
    return subprocess.run([sys.executable, PLOTS, run_dir, *extra], capture_output=True, text=True, timeout=90)


FULL_COLUMNS = (["t"] + [f"theta{i}" for i in range(1, 6)] + [f"dtheta{i}" for i in range(1, 6)]
                + ["ref_theta3", "s", "tau_l_hip", "tau_l_knee", "tau_r_hip", "tau_r_knee",
                   "fx_l", "fz_l", "fx_r", "fz_r", "ratio_l", "err_theta3", "err_xh[m]", "err_dtheta3"])


class PlotsScript(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="fivelink_plots_")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def assert_real_png(self, path):
        with open(path, "rb") as f:
            head = f.read(8)
        self.assertEqual(head, PNG_MAGIC, path)
        import matplotlib.image as mpimg
        img = mpimg.imread(path)
        # A figure is at least a few hundred px each way and not uniform:
        # lines, ticks and text make the pixel std clearly > 0 (observed ~0.1-0.2).
        self.assertGreater(img.shape[0], 300)
        self.assertGreater(img.shape[1], 300)
        self.assertGreater(float(img[..., :3].std()), 0.02)

    def test_full_run_writes_every_figure(self):
        run_dir = os.path.join(self.dir, "run")
        write_trace(run_dir, FULL_COLUMNS)
        with open(os.path.join(run_dir, "summary.json"), "w") as f:
            json.dump({"scenario": "synthetic", "mu": 0.6, "zeta0_star": -8.01,
                       "zeta0": [-7.0, -7.6, -7.85, -7.95, -7.99, -8.0]}, f)
        r = run(run_dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(run_dir, "plots")
        expected = sorted(["joint_angles.png", "torques.png", "ground_forces.png", "tracking_errors.png",
                           "phase_torso.png", "zeta_return_map.png"])
        self.assertEqual(sorted(os.listdir(out)), expected)  # and no *.tmp left behind
        self.assertEqual(sorted(os.path.basename(p) for p in r.stdout.split()), expected)
        for name in expected:
            self.assert_real_png(os.path.join(out, name))

    def test_missing_columns_plot_what_exists(self):
        run_dir = os.path.join(self.dir, "sparse")
        write_trace(run_dir, ["t", "theta1", "theta2", "theta3", "tau_hip"])
        with open(os.path.join(run_dir, "summary.json"), "w") as f:
            json.dump({"zeta0": [-7.0, -7.5]}, f)  # < 3 entries: no return map
        out = os.path.join(self.dir, "elsewhere")
        r = run(run_dir, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(out)), ["joint_angles.png", "torques.png"])

    def test_missing_run_dir_or_trace_fails_with_one_line(self):
        r = run(os.path.join(self.dir, "does_not_exist"))
        self.assertNotEqual(r.returncode, 0)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn("does_not_exist", r.stderr)
        empty = os.path.join(self.dir, "empty")
        os.makedirs(empty)
        r = run(empty)
        self.assertNotEqual(r.returncode, 0)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn("trace.csv", r.stderr)
        with open(os.path.join(empty, "trace.csv"), "w") as f:
            f.write("t,theta1\n")  # header only
        r = run(empty)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no data rows", r.stderr)


    def test_compare_writes_only_the_grf_overlay(self):
        runs = {}
        for name in ("soft", "rigid"):
            d = os.path.join(self.dir, name)
            write_trace(d, ["t", "fx_l", "fz_l", "fx_r", "fz_r"])
            steps = [{"t_touchdown": 0.4 * k + 0.1} for k in range(4)]
            with open(os.path.join(d, "summary.json"), "w") as f:
                json.dump({"scenario": name, "metrics": {"per_step": steps}}, f)
            runs[name] = d
        r = run(runs["soft"], "--compare", runs["rigid"])
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(runs["soft"], "plots")
        self.assertEqual(os.listdir(out), ["grf_vs_rigid.png"])
        self.assert_real_png(os.path.join(out, "grf_vs_rigid.png"))
        # A run without two walked steps cannot be compared: one-line error.
        with open(os.path.join(runs["rigid"], "summary.json"), "w") as f:
            json.dump({"scenario": "rigid"}, f)
        r = run(runs["soft"], "--compare", runs["rigid"])
        self.assertNotEqual(r.returncode, 0)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn("fewer than 2 walked steps", r.stderr)


class PlotsNaming(unittest.TestCase):
    """Column-name conventions, checked on the module's own helpers."""

    @classmethod
    def setUpClass(cls):
        cls.m = load_module()

    def test_feet_grouping(self):
        names = ["t", "fx_l", "fz_l", "fn_r", "ft_r", "ratio_l", "mu_r", "tau_l"]
        self.assertEqual(self.m.feet(names), {
            "l": {"fn": "fz_l", "ft": "fx_l", "ratio": "ratio_l"},
            "r": {"fn": "fn_r", "ft": "ft_r", "ratio": "mu_r"},
        })

    def test_error_units(self):
        self.assertEqual(self.m.error_unit("err_theta3"), "rad")
        self.assertEqual(self.m.error_unit("err_dtheta3"), "rad/s")
        self.assertEqual(self.m.error_unit("err_xh"), "m")
        self.assertEqual(self.m.error_unit("err_foo[N]"), "N")
        self.assertEqual(self.m.split_unit("err_xh [m]"), ("err_xh", "m"))

    def test_trace_parsing_tolerates_blank_and_nan_cells(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "trace.csv")
            with open(p, "w") as f:
                f.write("t,theta1,label\n0,1.5,a\n0.1,,b\n0.2,nan\n")
            names, cols = self.m.load_trace(p)
            self.assertEqual(names, ["t", "theta1", "label"])
            self.assertEqual(list(cols["t"]), [0.0, 0.1, 0.2])
            self.assertEqual(cols["theta1"][0], 1.5)
            self.assertTrue(math.isnan(cols["theta1"][1]) and math.isnan(cols["theta1"][2]))
            self.assertTrue(all(math.isnan(v) for v in cols["label"]))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
