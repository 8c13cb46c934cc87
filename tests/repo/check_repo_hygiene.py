#!/usr/bin/env python3
"""The repository stands alone.

Every text file tracked by git (git ls-files; binary files skipped) is checked
for two kinds of finding, printed as FILE:LINE:
  - a pointer outside the repository: "../shared", "SEED-NOTES.md",
    "MUJOCO-NOTES.md", "HOUSE-STYLE.md" (a comment cites the paper equation
    or a section of docs/conventions.md instead);
  - a work-item citation: "Issue 6", "issue 5 §4", "issues 5 and 6", "(#12)",
    "work item" (a comment, test name or scenario header says what the code
    does, not which ticket asked for it).
Only this file is exempt (it has to spell the patterns).

Usage: check_repo_hygiene.py REPO_ROOT   (exit 0 clean, 1 findings, 2 usage)
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import repo_check_main  # noqa: E402

SELF = "tests/repo/check_repo_hygiene.py"
PATTERNS = [
    ("points outside the repository", re.compile(r"\.\./shared|SEED-NOTES|MUJOCO-NOTES|HOUSE-STYLE")),
    ("cites a work item", re.compile(r"\bissues? ?#?\d|\(#\d+\)|\bwork[ -]items?\b", re.IGNORECASE)),
]


def tracked_files(root):
    out = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True, check=True).stdout
    return [p for p in out.decode("utf-8", "replace").split("\0") if p]


def is_binary(data):
    return b"\0" in data[:8192]


def scan(root):
    findings = []
    for rel in tracked_files(root):
        if rel == SELF:
            continue
        path = os.path.join(root, rel)
        if not os.path.isfile(path):
            continue  # deleted in the work tree, not yet committed
        with open(path, "rb") as f:
            data = f.read()
        if is_binary(data):
            continue
        for n, line in enumerate(data.decode("utf-8", "replace").splitlines(), 1):
            for what, pattern in PATTERNS:
                m = pattern.search(line)
                if m:
                    findings.append(f"{rel}:{n}: {what} ('{m.group(0)}'): {line.strip()[:160]}")
    return findings


def main(argv):
    return repo_check_main.run(argv, __doc__, scan, "{n} finding(s): cite the paper equation or docs/conventions.md instead", "no pointer outside the repository and no work-item citation")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
