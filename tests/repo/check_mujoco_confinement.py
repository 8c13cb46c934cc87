#!/usr/bin/env python3
"""MuJoCo stays inside src/engine and src/render.

Scans every C++ source (.h, .hpp, .cc, .cpp) under ROOT except src/engine/,
src/render/, tests/engine/, tests/render/ and build folders, and reports
FILE:LINE for each line that includes a MuJoCo header, calls an mj_/mju_/
mjr_/mjv_/mjs_ function, or names a MuJoCo type or constant (mjModel,
mjData, mjtNum, mjvScene, mjOBJ_..., i.e. mj[tvrsu]?[A-Z]...). Comments are
scanned too: code outside the two layers talks about the Plant, not mjData.

Usage: check_mujoco_confinement.py ROOT   (exit 0 clean, 1 findings, 2 usage)
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import repo_check_main  # noqa: E402

ALLOWED = ("src/engine/", "src/render/", "tests/engine/", "tests/render/")
SUFFIXES = (".h", ".hpp", ".cc", ".cpp")
PATTERNS = [
    ("MuJoCo include", re.compile(r'#\s*include\s*[<"]mujoco/')),
    ("MuJoCo call", re.compile(r"\bmj[ruvs]?_\w+\s*\(")),
    ("MuJoCo type or constant", re.compile(r"\bmj[tvrsu]?[A-Z]\w*")),
]


def skipped_dir(rel_dir, name):
    return name.startswith(".") or name == "build" or name.startswith("build-") or name.startswith("cmake-build")


def scan(root):
    findings = []
    for dirpath, dirnames, filenames in os.walk(root):
        rel_dir = os.path.relpath(dirpath, root)
        rel_dir = "" if rel_dir == "." else rel_dir.replace(os.sep, "/") + "/"
        dirnames[:] = sorted(d for d in dirnames if not skipped_dir(rel_dir, d))
        if rel_dir.startswith(ALLOWED):
            dirnames[:] = []
            continue
        for name in sorted(filenames):
            if not name.endswith(SUFFIXES):
                continue
            rel = rel_dir + name
            try:
                with open(os.path.join(dirpath, name), encoding="utf-8", errors="replace") as f:
                    lines = f.readlines()
            except OSError as e:
                findings.append(f"{rel}:0: unreadable: {e}")
                continue
            for n, line in enumerate(lines, 1):
                for what, pattern in PATTERNS:
                    m = pattern.search(line)
                    if m:
                        findings.append(f"{rel}:{n}: {what} '{m.group(0).strip()}': {line.strip()}")
                        break
    return findings


def main(argv):
    return repo_check_main.run(argv, __doc__, scan, "{n} MuJoCo use(s) outside src/engine and src/render (move them behind an engine:: or render:: API)", "MuJoCo is confined to src/engine, src/render, tests/engine and tests/render")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
