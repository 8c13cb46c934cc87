"""fivelink.score with a Python controller: the card of the Python twin of
posture_ct (examples/python/posture_ct.py) on a standing scenario, against
the card of the C++ posture_ct on the same scenario. The twin's runs agree
with the C++ ones to 1e-9 (test_twin.py), so every probe must come out the
same: same values, same verdicts, same thresholds. The card's files are
written (card.json, families/NAME.toml)."""
import json
import os
import sys
import tempfile
import unittest

import fivelink

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "python"))
from posture_ct import PostureCT  # noqa: E402

SCENARIO = "bench/scenarios/dehghani_stand.toml"
FAMILIES = ["torque_limit", "sensor_delay"]
# Half a second of standing; no touchdowns, so a probe survives when it completes.
SET = {"stop.duration": 0.5, "stop.max_steps": 0}


class CardTest(unittest.TestCase):
    def test_python_controller_card_equals_the_cpp_card(self):
        with tempfile.TemporaryDirectory() as out:
            py = fivelink.score(SCENARIO, controller=PostureCT("dehghani", 0, 400.0, 40.0), families=FAMILIES,
                                set=SET, out=out, name="posture_ct_py")
            with open(os.path.join(out, "card.json")) as f:
                on_disk = json.load(f)
            self.assertEqual(on_disk["controller"], "posture_ct_py")
            for fam in FAMILIES:
                self.assertTrue(os.path.exists(os.path.join(out, "families", fam + ".toml")))
        cpp = fivelink.score(SCENARIO, families=FAMILIES, set=SET)
        self.assertEqual(cpp["controller"], "posture_ct")
        for a, b in zip(py["families"], cpp["families"]):
            self.assertEqual(a["name"], b["name"])
            self.assertTrue(a["undisturbed"]["outcome"]["survived"], a["name"])
            # A real threshold, bracketed on both sides.
            self.assertIsNotNone(a["bracket"]["first_fail"], a["name"])
            self.assertIsNotNone(a["threshold"], a["name"])
            self.assertEqual([(p["value"], p["survived"], p["status"]) for p in a["probes"]],
                             [(p["value"], p["survived"], p["status"]) for p in b["probes"]], a["name"])
            self.assertEqual(a["threshold"], b["threshold"])
            print(f"{a['name']}: threshold {a['threshold']:.4g} {a['unit']} ({len(a['probes'])} probes), "
                  f"the same for the Python twin and posture_ct")

    def test_bad_family_is_a_value_error(self):
        with self.assertRaises(ValueError) as e:
            fivelink.score(SCENARIO, families=["no_such_family"])
        self.assertIn("unknown family 'no_such_family'", str(e.exception))


if __name__ == "__main__":
    unittest.main()
