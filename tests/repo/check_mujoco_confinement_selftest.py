#!/usr/bin/env python3
"""Shows the confinement checker works: in a temporary tree, a MuJoCo include
in controllers/x.cc must fail the check (exit != 0) naming controllers/x.cc:1,
while the same include in src/engine/ok.cc and a clean controllers file pass.

Usage: check_mujoco_confinement_selftest.py CHECKER
"""
import os
import subprocess
import sys
import tempfile


def run(checker, root):
    p = subprocess.run([sys.executable, checker, root], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def write(root, rel, text):
    path = os.path.join(root, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def main(argv):
    checker = argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as root:
        write(root, "src/engine/ok.cc", "#include <mujoco/mujoco.h>\nvoid f(mjModel* m) { mj_step(m, 0); }\n")
        write(root, "controllers/clean.cc", "// law (40): no MuJoCo here; mjcf_path is a file name\nint x = 1;\n")
        rc, out = run(checker, root)
        if rc != 0:
            failures.append(f"clean tree failed (rc {rc}):\n{out}")
        write(root, "controllers/x.cc", "#include <mujoco/mujoco.h>\nint y = 2;\n")
        write(root, "src/harness/y.h", "struct S { const mjData* d; };\n")
        rc, out = run(checker, root)
        if rc == 0:
            failures.append(f"checker passed a tree with controllers/x.cc including MuJoCo:\n{out}")
        for expect in ("controllers/x.cc:1", "src/harness/y.h:1"):
            if expect not in out:
                failures.append(f"checker output does not name {expect}:\n{out}")
        if "src/engine/ok.cc" in out or "controllers/clean.cc" in out:
            failures.append(f"checker flagged an allowed or clean file:\n{out}")
    for f in failures:
        print("FAIL:", f)
    if not failures:
        print("confinement checker: fails on controllers/x.cc, passes src/engine and clean files")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
