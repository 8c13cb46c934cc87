#!/usr/bin/env python3
"""Unit tests of the report's parts: test_report_units.py SOURCE_ROOT.

Number formatting, the claims file's checks and rules, claim measurement on
a made-up output folder, the docs-number markers, and that the repository's
docs/claims.toml loads.
"""
import json
import os
import sys
import tempfile
import unittest

ROOT = os.path.abspath(sys.argv.pop(1)) if len(sys.argv) > 1 else os.getcwd()
sys.path.insert(0, os.path.join(ROOT, "scripts"))

import report_claims  # noqa: E402
import report_docs_check  # noqa: E402
import report_hzd  # noqa: E402
from report_format import sig  # noqa: E402


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


CLAIM = '''[papers]
p = "a paper"
[[claim]]
id = "c1"
paper = "p"
claim = "the walk converges"
paper_value = "4 steps"
run = "walk"
key = "metrics.steps"
rule = "x <= 6"
'''


class Format(unittest.TestCase):
    def test_significant_figures(self):
        self.assertEqual(sig(10.7253), "10.7")
        self.assertEqual(sig(0.0172086), "0.0172")
        self.assertEqual(sig(-0.0172086), "−0.0172")
        self.assertEqual(sig(1.2516e-5), "1.25×10⁻⁵")
        self.assertEqual(sig(25.0), "25")
        self.assertEqual(sig(1909.4), "1909")
        self.assertEqual(sig(None), "–")
        self.assertEqual(sig(True), "yes")


class Claims(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def load(self, text):
        path = os.path.join(self.dir, "claims.toml")
        write(path, text)
        return report_claims.load_claims(path)

    def test_bad_files_name_the_claim_and_key(self):
        cases = {
            CLAIM.replace('rule = "x <= 6"', 'rule = "__import__(\'os\')"'): "rule",
            CLAIM.replace('rule = "x <= 6"', 'rule = "y <= 6"'): "unknown name 'y'",
            CLAIM.replace('paper = "p"', 'paper = "q"'): "paper = 'q'",
            CLAIM.replace('run = "walk"', 'sweep = "s"\nrun = "walk"'): "exactly one of 'run', 'sweep' and 'file'",
            CLAIM.replace('key = "metrics.steps"', 'kee = "metrics.steps"'): "unknown key(s) kee",
            CLAIM + 'agg = "median"\n': "agg = 'median'",
            CLAIM + CLAIM.split("[[claim]]")[1].join(["[[claim]]", ""]): "duplicate id",
        }
        for text, words in cases.items():
            with self.assertRaises(report_claims.ClaimsError) as e:
                self.load(text)
            self.assertIn(words, str(e.exception))
            self.assertIn("claim[", str(e.exception))

    def test_verdicts(self):
        _, claims = self.load(CLAIM)
        c = claims[0]
        self.assertEqual(report_claims.evaluate(self.dir, c)["verdict"], "not applicable")
        write(os.path.join(self.dir, "walk", "summary.json"), json.dumps({"metrics": {"steps": 10}}))
        e = report_claims.evaluate(self.dir, c)
        self.assertEqual((e["value"], e["verdict"]), (10.0, "not reproduced"))
        write(os.path.join(self.dir, "walk", "summary.json"), json.dumps({"metrics": {"steps": 4}}))
        self.assertEqual(report_claims.evaluate(self.dir, c)["verdict"], "reproduced")
        write(os.path.join(self.dir, "walk", "summary.json"), json.dumps({"metrics": {}}))
        self.assertEqual(report_claims.evaluate(self.dir, c)["verdict"], "not reproduced")

    def test_sweep_rows_where_agg_and_inputs(self):
        write(os.path.join(self.dir, "sweeps", "s", "summary.json"), "{}")
        write(os.path.join(self.dir, "sweeps", "s", "results.csv"),
              "index,seed,kind,status,ratio\n0,1,a,completed,0.3\n1,2,a,completed,0.42\n"
              "2,3,a,fell,0.9\n3,4,b,completed,0.1\n")
        write(os.path.join(self.dir, "walk", "summary.json"), json.dumps({"per_step": [{"h": 0.04}, {"h": 0.05}]}))
        text = CLAIM.replace('run = "walk"\nkey = "metrics.steps"',
                             'sweep = "s"\ncolumn = "ratio"\nagg = "max"\nwhere = { kind = "a" }')
        c = self.load(text)[1][0]
        self.assertAlmostEqual(report_claims.evaluate(self.dir, c)["value"], 0.42)  # the fall is left out
        c = self.load(text.replace('column = "ratio"\nagg = "max"', 'column = "status"\nagg = "survival"'))[1][0]
        self.assertAlmostEqual(report_claims.evaluate(self.dir, c)["value"], 2 / 3)
        text = CLAIM.replace('key = "metrics.steps"', 'key = "per_step.*.h"\nagg = "mean"\nscale = 1000.0') \
                    .replace('rule = "x <= 6"', 'rule = "abs(x - ref) <= 5"\ninputs.ref = { run = "walk", '
                             'key = "per_step.1.h", scale = 1000.0 }')
        e = report_claims.evaluate(self.dir, self.load(text)[1][0])
        self.assertAlmostEqual(e["value"], 45.0)
        self.assertAlmostEqual(e["inputs"]["ref"], 50.0)
        self.assertEqual(e["verdict"], "reproduced")

    def test_section_json_file(self):
        text = CLAIM.replace('run = "walk"\nkey = "metrics.steps"', 'file = "front/front.json"\nkey = "answer.work"') \
                    .replace('rule = "x <= 6"', 'rule = "steps <= 4 and x >= 1"\ninputs.steps = '
                             '{ file = "front/front.json", key = "answer.by_tol.0.02" }')
        c = self.load(text)[1][0]
        self.assertEqual(report_claims.evaluate(self.dir, c)["verdict"], "not applicable")
        write(os.path.join(self.dir, "front", "front.json"),
              json.dumps({"answer": {"work": 2.9, "by_tol": {"0.01": 5, "0.02": 4}}}))
        e = report_claims.evaluate(self.dir, c)
        self.assertEqual((e["value"], e["inputs"]["steps"], e["verdict"]), (2.9, 4, "reproduced"))
        write(os.path.join(self.dir, "front", "front.json"), json.dumps({"answer": {"work": 2.9, "by_tol": {"0.02": 5}}}))
        self.assertEqual(report_claims.evaluate(self.dir, c)["verdict"], "not reproduced")
        with self.assertRaises(report_claims.ClaimsError):
            self.load(text.replace('file = "front/front.json"', 'file = "front/front.csv"'))

    def test_repository_claims_file_loads(self):
        papers, claims = report_claims.load_claims(os.path.join(ROOT, "docs", "claims.toml"))
        self.assertEqual(set(papers), {"seed000", "seed002", "rabbit2003", "hzd2003"})
        self.assertGreaterEqual(sum(c["paper"] == "seed000" for c in claims), 5)
        self.assertGreaterEqual(sum(c["paper"] == "seed002" for c in claims), 5)
        self.assertGreaterEqual(sum(c["paper"] == "rabbit2003" for c in claims), 5)


class DocsNumbers(unittest.TestCase):
    def test_markers_agree_and_disagree(self):
        with tempfile.TemporaryDirectory() as root:
            write(os.path.join(root, "README.md"), "converges to 10.73<!--src walk metrics.z--> kg·m²/s\n")
            write(os.path.join(root, "docs", "a.md"),
                  "offset −1.7<!--src walk metrics.off ×100--> % and 3<!--src gone metrics.z--> and "
                  "4.0<!--src walk metrics.missing-->\n")
            out = os.path.join(root, "out")
            write(os.path.join(out, "walk", "summary.json"), json.dumps({"metrics": {"z": 10.7253, "off": -0.0172}}))
            checked, skipped, bad = report_docs_check.check(root, out)
            self.assertEqual((checked, skipped), (3, 1))
            self.assertEqual([b["key"] for b in bad], ["metrics.missing"])
            write(os.path.join(out, "walk", "summary.json"), json.dumps({"metrics": {"z": 10.74, "off": -0.0172}}))
            _, _, bad = report_docs_check.check(root, out)
            self.assertEqual(sorted(b["key"] for b in bad), ["metrics.missing", "metrics.z"])

    def test_sweep_rows_and_repository_files(self):
        with tempfile.TemporaryDirectory() as root:
            write(os.path.join(root, "models", "g.json"), json.dumps({"predicted": {"dz": 0.8107}}))
            write(os.path.join(root, "README.md"),
                  "Δζ² = 0.811<!--src models/g.json predicted.dz--> and 11<!--src sweeps/s[h=-0.03;c=a] n--> "
                  "and 9<!--src sweeps/s[h=-0.02] n--> and 4<!--src sweeps/s[h=0.5] n-->\n")
            out = os.path.join(root, "out")
            write(os.path.join(out, "sweeps", "s", "results.csv"),
                  "index,h,c,n\n0,-0.03,a,11\n1,-0.03,b,12\n2,-0.02,a,9\n")
            checked, skipped, bad = report_docs_check.check(root, out)
            self.assertEqual((checked, skipped), (4, 0))
            self.assertEqual([b["run"] for b in bad], ["sweeps/s[h=0.5]"])  # no such row
            write(os.path.join(root, "models", "g.json"), json.dumps({"predicted": {"dz": 0.85}}))
            self.assertEqual(len(report_docs_check.check(root, out)[2]), 2)

    def test_points_of_an_output_json(self):
        with tempfile.TemporaryDirectory() as root:
            write(os.path.join(root, "README.md"),
                  "Δζ² = 0.548<!--src front/front.json[postures=free;index=5] dz--> and "
                  "4<!--src front/front.json[postures=free;index=5] by_tol.0.02--> / "
                  "2.92<!--src front/front.json answer.rel--> and 1<!--src front/front.json[index=5] dz-->\n")
            out = os.path.join(root, "out")
            self.assertEqual(report_docs_check.check(root, out)[:2], (0, 4))  # no front in this output
            pts = [{"postures": "table2", "index": 5, "dz": 0.748, "by_tol": {"0.02": 8}},
                   {"postures": "free", "index": 5, "dz": 0.5484, "by_tol": {"0.02": 4}}]
            write(os.path.join(out, "front", "front.json"), json.dumps({"points": pts, "answer": {"rel": 2.917}}))
            checked, skipped, bad = report_docs_check.check(root, out)
            self.assertEqual((checked, skipped), (4, 0))
            self.assertEqual([b["run"] for b in bad], ["front/front.json[index=5]"])  # two points match
            pts[1]["by_tol"]["0.02"] = 5
            write(os.path.join(out, "front", "front.json"), json.dumps({"points": pts, "answer": {"rel": 2.917}}))
            self.assertEqual(len(report_docs_check.check(root, out)[2]), 2)


class HzdComparison(unittest.TestCase):
    def test_card_counts_follow_each_columns_direction(self):
        def row(ctrl, robot, push, torque):
            return {"controller": ctrl, "robot": robot,
                    "cells": {"push": {"threshold": push}, "torque": {"threshold": torque}}}
        lb = {"columns": [{"family": "push", "harder": "larger"}, {"family": "torque", "harder": "smaller"}],
              "rows": [row("law40", "r", 6.0, 70.0), row("hzd", "r", 3.0, 8.0), row("hzd", "other", 9.0, 1.0)]}
        # law (40) survives the larger push, HZD the smaller torque limit; the other robot's row is not compared.
        self.assertEqual(report_hzd.card_counts(lb, "r"), {"law40": 1, "hzd": 1, "tie": 0})
        lb["rows"][1]["cells"]["torque"]["threshold"] = 70.0
        self.assertEqual(report_hzd.card_counts(lb, "r"), {"law40": 1, "hzd": 0, "tie": 1})
        self.assertIsNone(report_hzd.card_counts(lb, "other"))

    def test_speed_and_mean_step_from_the_steps(self):
        s = {"metrics": {"per_step": [{"length": 0.3, "duration": 0.5}, {"length": 0.4, "duration": 0.5}]}}
        self.assertAlmostEqual(report_hzd.walk_value(s, "step_length_mean"), 0.35)
        self.assertAlmostEqual(report_hzd.walk_value(s, "speed"), 0.7)
        self.assertIsNone(report_hzd.walk_value({"metrics": {}}, "speed"))


if __name__ == "__main__":
    unittest.main(verbosity=1)
