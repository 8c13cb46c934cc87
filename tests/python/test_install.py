"""`cmake --install` puts the module in <prefix>/lib/python3/dist-packages
(FIVELINK_PYTHON_INSTALL_DIR); it imports from there and finds the installed
data folder and program without FIVELINK_DATA_DIR."""
import os
import subprocess
import sys
import tempfile
import unittest


class InstallTest(unittest.TestCase):
    def test_installed_module_runs(self):
        build = os.environ["FIVELINK_BUILD_DIR"]
        with tempfile.TemporaryDirectory() as prefix:
            subprocess.run([os.environ.get("FIVELINK_CMAKE", "cmake"), "--install", build, "--prefix", prefix], check=True, capture_output=True)
            env = {k: v for k, v in os.environ.items() if k not in ("FIVELINK_DATA_DIR", "FIVELINK_PROGRAM")}
            env["PYTHONPATH"] = os.path.join(prefix, "lib", "python3", "dist-packages")
            code = ("import fivelink, os; "
                    "r = fivelink.run(os.path.join(os.environ['FIVELINK_DATA_DIR'], 'scenarios', "
                    "'baseline_muwu_stand.toml')); "
                    "print(fivelink.__file__, os.environ['FIVELINK_DATA_DIR'], fivelink.program(), r.status)")
            out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True,
                                 env=env, cwd=prefix).stdout.split()
            self.assertTrue(out[0].startswith(prefix), out)
            self.assertEqual(out[1], os.path.join(prefix, "share", "fivelink"))
            self.assertEqual(out[2], os.path.join(prefix, "bin", "fivelink"))
            self.assertEqual(out[3], "completed")


if __name__ == "__main__":
    unittest.main()
