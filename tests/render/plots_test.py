#!/usr/bin/env python3
"""Tests of scripts/plots.py on real fivelink runs (ctest render_plots_py):

    python3 plots_test.py FIVELINK_BINARY [PATH/TO/plots.py]

The binary runs a short walking scenario (law 40, from
scenarios/dehghani_nominal.toml) and a short DSP one (from
scenarios/muwu_dsp_nominal.toml) into a temporary folder, without its own
plots. plots.py then draws them in this process with Figure.savefig wrapped,
so every line of every figure is seen as it is saved. Each data line carries
its provenance as gid (x=COLUMN;y=COLUMN): the test checks that its x and y
arrays equal, element by element, the trace.csv columns it names (read here,
independently of plots.py), that those columns are in trace.csv and
schema.json, and that each panel draws exactly the columns the schema gives
for that panel's quantity. A line without a gid may have at most 2 points
(a marker, a reference line). Then the command line: the figures, their
manifest.json and the one-line errors for a schema without a needed quantity.
"""

import contextlib
import csv
import importlib.util
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.normpath(os.path.join(HERE, "..", ".."))
ARGS = sys.argv[1:]
PLOTS = next((a for a in ARGS if a.endswith(".py")), os.path.join(SOURCE, "scripts", "plots.py"))
BINARY = next((a for a in ARGS if not a.endswith(".py")), os.environ.get("FIVELINK_BIN", ""))
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
WALK_FIGURES = {"joint_angles.png", "torques.png", "ground_forces.png", "tracking_errors.png",
                "phase_torso.png", "zeta_return_map.png"}
DSP_FIGURES = WALK_FIGURES - {"zeta_return_map.png"}  # 0.1 s double support: no step, no ζ0 map


def load_module():
    spec = importlib.util.spec_from_file_location("fivelink_plots", PLOTS)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def short_scenario(src, dst, **stop):
    """A copy of scenario `src` with [stop] keys replaced (a shorter run)."""
    with open(os.path.join(SOURCE, "scenarios", src)) as f:
        text = f.read()
    head, sep, rest = text.partition("\n[stop]\n")
    assert sep, f"{src}: no [stop] table"
    body, nxt, tail = rest.partition("\n[")
    for k, v in stop.items():
        body, n = re.subn(rf"^{k}\s*=.*$", f"{k} = {v}", body, flags=re.M)
        if n == 0:
            body += f"\n{k} = {v}"
    with open(dst, "w") as f:
        f.write(head + sep + body + nxt + tail)
    return dst


def run_binary(scenario, out_dir):
    r = subprocess.run([BINARY, "run", scenario, "--out", out_dir, "--quiet", "--no-plots"],
                       capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        raise RuntimeError(f"{BINARY} run {scenario}: exit {r.returncode}: {r.stderr.strip()}")
    if not os.path.isfile(os.path.join(out_dir, "schema.json")):
        raise RuntimeError(f"{BINARY} run {scenario} wrote no schema.json in {out_dir}")


def read_trace(run_dir):
    """trace.csv as (header, {column: float array}): "" and non-numbers are NaN."""
    with open(os.path.join(run_dir, "trace.csv"), newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    header = rows[0]

    def num(s):
        try:
            return float(s)
        except ValueError:
            return float("nan")
    data = np.array([[num(c) for c in r] for r in rows[1:]])
    return header, {c: data[:, j] for j, c in enumerate(header)}


def read_json(path):
    with open(path) as f:
        return json.load(f)


def schema_columns(schema, quantity, **attrs):
    return [e["column"] for e in schema["trace"]
            if e["quantity"] == quantity and all(e.get(k) == v for k, v in attrs.items())]


def unit_text(unit):
    return "-" if unit in ("", "1") else unit


def expected_panels(schema):
    """{figure: [set of y columns per axes]} for the figures drawn from the trace."""
    q = lambda quantity, **a: set(schema_columns(schema, quantity, **a))  # noqa: E731
    angles = [q("link_angle") | q("reference_angle"), q("link_rate")] + ([q("phase")] if q("phase") else [])
    out = {"joint_angles.png": angles, "torques.png": [q("joint_torque")],
           "ground_forces.png": [q("ground_force", axis="z"), q("ground_force", axis="x"), q("friction_ratio")],
           "phase_torso.png": [q("link_rate", index=3)]}
    by_unit = {}
    for e in schema["trace"]:
        if e["quantity"] == "tracking_error":
            by_unit.setdefault(e["unit"], set()).add(e["column"])
    if by_unit:
        out["tracking_errors.png"] = [by_unit[u] for u in sorted(by_unit)]
    return out


class Capture:
    """Wraps Figure.savefig: keeps, per PNG saved, each axes' labels and lines."""

    def __init__(self):
        self.figures = {}

    def __enter__(self):
        from matplotlib.figure import Figure
        self.orig = Figure.savefig
        cap = self

        def savefig(fig, fname, *a, **kw):
            name = os.path.basename(str(fname))  # NAME.png.tmp.png: the temporary of NAME.png
            name = name[:-len(".tmp.png")] if name.endswith(".tmp.png") else name
            cap.figures[name] = [
                {"xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel(),
                 "lines": [(ln.get_gid(), np.asarray(ln.get_xdata(orig=True), dtype=float).copy(),
                            np.asarray(ln.get_ydata(orig=True), dtype=float).copy()) for ln in ax.get_lines()],
                 "collections": len(ax.collections)}
                for ax in fig.axes]
            return cap.orig(fig, fname, *a, **kw)
        Figure.savefig = savefig
        return self

    def __exit__(self, *exc):
        from matplotlib.figure import Figure
        Figure.savefig = self.orig


def parse_gid(g):
    return dict(p.split("=", 1) for p in g.split(";"))


@unittest.skipUnless(BINARY and os.access(BINARY, os.X_OK), "needs the fivelink binary as argument")
class PlotsOfRealRuns(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="fivelink_plots_")
        d = cls.tmp.name
        cls.walk = os.path.join(d, "walk")
        cls.dsp = os.path.join(d, "dsp")
        # 4 steps: >= 3 ζ0 values (the return map) and >= 2 touchdowns (--compare).
        run_binary(short_scenario("dehghani_nominal.toml", os.path.join(d, "walk.toml"),
                                  duration="3.0", max_steps="4"), cls.walk)
        run_binary(short_scenario("muwu_dsp_nominal.toml", os.path.join(d, "dsp.toml"), duration="0.05"),
                   cls.dsp)
        cls.m = load_module()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def copy_run(self, src, name):
        dst = os.path.join(self.tmp.name, name)
        shutil.rmtree(dst, ignore_errors=True)
        shutil.copytree(src, dst)
        return dst

    def cli(self, run_dir, *extra):
        return subprocess.run([sys.executable, PLOTS, run_dir, *extra], capture_output=True, text=True,
                              timeout=90)

    def assert_one_line_error(self, r, *needles):
        self.assertNotEqual(r.returncode, 0, r.stdout)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertTrue(lines[0].startswith("plots.py: error: "), lines[0])
        for n in needles:
            self.assertIn(n, lines[0])

    def assert_real_png(self, path):
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), PNG_MAGIC, path)
        import matplotlib.image as mpimg
        img = mpimg.imread(path)
        self.assertGreater(min(img.shape[:2]), 300, path)
        self.assertGreater(float(img[..., :3].std()), 0.02, path)  # not a blank canvas

    # ------------------------------------------------------------------ provenance

    def source(self, spec, header, cols, schema, summary):
        """The array a gid part names: COLUMN, A+B (a sum), summary:KEY[slice], step."""
        if spec == "step":
            return None
        if spec.startswith("summary:"):
            key, sl = re.fullmatch(r"summary:(\w+)(\[.*\])?", spec).groups()
            v = np.array([np.nan if e is None else e for e in summary[key]], dtype=float)
            return {None: v, "[:-1]": v[:-1], "[1:]": v[1:]}[sl]
        names = spec.split("+")
        described = {e["column"] for e in schema["trace"]}
        for n in names:
            self.assertIn(n, header, f"{n}: drawn, not in trace.csv")
            self.assertIn(n, described, f"{n}: drawn, not in schema.json")
        return np.sum([cols[n] for n in names], axis=0)

    def check_run(self, run_dir, figures):
        header, cols = read_trace(run_dir)
        schema = read_json(os.path.join(run_dir, "schema.json"))
        summary = read_json(os.path.join(run_dir, "summary.json"))
        out = os.path.join(run_dir, "plots_inproc")
        with Capture() as cap:
            written = self.m.make_plots(run_dir, out)
        self.assertEqual({os.path.basename(p) for p in written}, figures)
        self.assertEqual(set(cap.figures), figures)
        time_col, = schema_columns(schema, "time")
        unit_of = {e["column"]: e["unit"] for e in schema["trace"]}
        expected = expected_panels(schema)
        for name, axes in cap.figures.items():
            for i, ax in enumerate(axes):
                self.assertEqual(ax["collections"], 0, f"{name}: scatter data is not checked")
                ys = set()
                for g, x, y in ax["lines"]:
                    if not g:
                        self.assertLessEqual(len(y), 2, f"{name} axes {i}: a data line without provenance")
                        continue
                    src = parse_gid(g)
                    want_y = self.source(src["y"], header, cols, schema, summary)
                    want_x = self.source(src["x"], header, cols, schema, summary)
                    if want_x is None:
                        want_x = np.arange(len(want_y), dtype=float)
                    self.assertTrue(np.isfinite(want_y).any(), f"{name}: {src['y']} has no finite value")
                    np.testing.assert_array_equal(y, want_y, err_msg=f"{name} axes {i}: y is not {src['y']}")
                    np.testing.assert_array_equal(x, want_x, err_msg=f"{name} axes {i}: x is not {src['x']}")
                    ys.add(src["y"])
                    if not src["y"].startswith("summary:"):
                        # Units from the schema: the axis label ends with the y column's unit,
                        # a time series has the time column on x.
                        self.assertTrue(ax["ylabel"].endswith(f"({unit_text(unit_of[src['y']])})"),
                                        f"{name}: ylabel {ax['ylabel']!r}, {src['y']} is in {unit_of[src['y']]!r}")
                        if name == "phase_torso.png":
                            self.assertEqual(src["x"], schema_columns(schema, "link_angle", index=3)[0])
                            self.assertTrue(ax["xlabel"].endswith(f"({unit_text(unit_of[src['x']])})"))
                        else:
                            self.assertEqual(src["x"], time_col, f"{name}: x of {src['y']}")
                if name in expected:
                    self.assertEqual(ys, expected[name][i],
                                     f"{name} axes {i}: drawn columns differ from the schema's for its quantity")
            if name in expected:
                self.assertEqual(len(axes), len(expected[name]), name)
        if "zeta_return_map.png" in figures:
            ys = {parse_gid(g)["y"] for ax in cap.figures["zeta_return_map.png"] for g, _, _ in ax["lines"] if g}
            self.assertIn("summary:zeta0", ys)
            self.assertIn("summary:zeta0[1:]", ys)
        return cap

    def test_walking_run_every_line_is_its_column(self):
        self.check_run(self.walk, WALK_FIGURES)

    def test_dsp_run_every_line_is_its_column(self):
        cap = self.check_run(self.dsp, DSP_FIGURES)
        # The DSP errors: a length and an angle, one panel each.
        self.assertEqual(len(cap.figures["tracking_errors.png"]), 2)

    # ------------------------------------------------------------------ command line

    def test_command_line_writes_figures_and_manifest(self):
        run = self.copy_run(self.walk, "cli")
        r = self.cli(run)
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(run, "plots")
        self.assertEqual({os.path.basename(p) for p in r.stdout.split()}, WALK_FIGURES)
        self.assertEqual(set(os.listdir(out)), WALK_FIGURES | {"manifest.json"})  # no *.tmp left
        for name in WALK_FIGURES:
            self.assert_real_png(os.path.join(out, name))
        manifest = read_json(os.path.join(out, "manifest.json"))["figures"]
        self.assertEqual(set(manifest), WALK_FIGURES)
        header, _ = read_trace(run)
        described = {e["column"] for e in read_json(os.path.join(run, "schema.json"))["trace"]}
        for name, lines in manifest.items():
            self.assertTrue(lines, name)
            for line in lines:
                for col in (line["x"] + "+" + line["y"]).split("+"):
                    if col != "step" and not col.startswith("summary:"):
                        self.assertIn(col, header, name)
                        self.assertIn(col, described, name)

    def test_missing_schema_is_a_one_line_error(self):
        run = self.copy_run(self.dsp, "no_schema")
        os.remove(os.path.join(run, "schema.json"))
        self.assert_one_line_error(self.cli(run), "schema.json")
        self.assertFalse(os.path.exists(os.path.join(run, "plots")))

    def edit(self, run, drop_quantity, from_trace):
        """Drops the entries of `drop_quantity` from schema.json (and their columns from trace.csv)."""
        path = os.path.join(run, "schema.json")
        schema = read_json(path)
        gone = set(schema_columns(schema, drop_quantity))
        self.assertTrue(gone, drop_quantity)
        schema["trace"] = [e for e in schema["trace"] if e["column"] not in gone]
        with open(path, "w") as f:
            json.dump(schema, f)
        if from_trace:
            tpath = os.path.join(run, "trace.csv")
            with open(tpath, newline="") as f:
                rows = list(csv.reader(f))
            keep = [j for j, c in enumerate(rows[0]) if c not in gone]
            with open(tpath, "w", newline="") as f:
                csv.writer(f, lineterminator="\n").writerows([[r[j] for j in keep] for r in rows if r])
        return sorted(gone)

    def test_schema_without_friction_ratio_is_a_one_line_error(self):
        run = self.copy_run(self.walk, "no_friction_both")
        self.edit(run, "friction_ratio", from_trace=True)
        self.assert_one_line_error(self.cli(run), "friction_ratio", "ground_forces")
        self.assertFalse(os.path.exists(os.path.join(run, "plots")))  # checked before any figure

    def test_trace_column_the_schema_does_not_describe_is_an_error(self):
        run = self.copy_run(self.walk, "no_friction_schema")
        gone = self.edit(run, "friction_ratio", from_trace=False)
        self.assert_one_line_error(self.cli(run), gone[0], "no entry")

    def test_controller_without_tracking_errors_skips_that_figure(self):
        run = self.copy_run(self.dsp, "no_errors")
        self.edit(run, "tracking_error", from_trace=True)
        r = self.cli(run)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(set(os.listdir(os.path.join(run, "plots"))),
                         (DSP_FIGURES - {"tracking_errors.png"}) | {"manifest.json"})

    def test_compare_draws_the_summed_force_columns(self):
        run = self.copy_run(self.walk, "soft")
        other = self.copy_run(self.walk, "rigid")
        header, cols = read_trace(run)
        schema = read_json(os.path.join(run, "schema.json"))
        name = read_json(os.path.join(other, "summary.json"))["scenario"]
        with Capture() as cap, contextlib.redirect_stdout(io.StringIO()):
            self.assertEqual(self.m.main([run, "--compare", other]), 0)
        png = f"grf_vs_{name}.png"
        self.assertEqual(set(os.listdir(os.path.join(run, "plots"))), {png, "manifest.json"})
        self.assert_real_png(os.path.join(run, "plots", png))
        t = cols[schema_columns(schema, "time")[0]]
        for ax, axis in zip(cap.figures[png], ("z", "x")):
            lines = [(parse_gid(g), x, y) for g, x, y in ax["lines"] if g]
            self.assertEqual(len(lines), 2)  # this run and the other
            for src, x, y in lines:
                self.assertEqual(set(src["y"].split("+")), set(schema_columns(schema, "ground_force", axis=axis)))
                total = np.sum([cols[c] for c in src["y"].split("+")], axis=0)
                # A contiguous window of the summed columns, time from a touchdown.
                i0 = [i for i in range(len(t) - len(y) + 1) if np.array_equal(total[i:i + len(y)], y)]
                self.assertTrue(len(y) > 2 and i0, f"{png}: the {axis} line is not a window of {src['y']}")
                np.testing.assert_allclose(np.diff(x), np.diff(t[i0[0]:i0[0] + len(y)]), rtol=0, atol=1e-12)
        # A run without two walked steps cannot be compared: one-line error.
        self.assert_one_line_error(self.cli(run, "--compare", self.copy_run(self.dsp, "dsp_cmp")),
                                   "fewer than 2 walked steps")

    def test_trace_parsing_tolerates_blank_and_nan_cells(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "trace.csv")
            with open(p, "w") as f:
                f.write("t,theta1,label\n0,1.5,a\n0.1,,b\n0.2,nan\n")
            names, cols = self.m.load_trace(p)
            self.assertEqual(names, ["t", "theta1", "label"])
            self.assertEqual(list(cols["t"]), [0.0, 0.1, 0.2])
            self.assertEqual(cols["theta1"][0], 1.5)
            self.assertTrue(np.isnan(cols["theta1"][1]) and np.isnan(cols["theta1"][2]))
            self.assertTrue(np.isnan(cols["label"]).all())


if __name__ == "__main__":
    if not (BINARY and os.access(BINARY, os.X_OK)):
        sys.exit(f"plots_test.py: error: the fivelink binary (first argument) is not executable: {BINARY!r}")
    unittest.main(argv=[sys.argv[0]])
