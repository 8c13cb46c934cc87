#!/usr/bin/env python3
"""The layers: a library folder includes only its own headers and those of
the folders below it, as the table LAYERS says (the one place of that table;
docs/architecture.md prints it, and this check fails when the printed copy
differs). Every C++ file under src/ and controllers/ is scanned; an include
"a/b.h" names src/a/b.h or, failing that, a/b.h from the repository root,
and belongs to the longest folder of the table that holds it. apps/,
python/src/, tests/, bench/ and fuzz/ sit on top and are not scanned for
layers.

One reader: toml++ (<toml++/...>) is included by src/config/toml_reader.h
alone, in every C++ file of the repository (tests, apps and the Python
module too), and toml::parse is called by src/config/toml_reader.* alone;
every other file reads and parses TOML through src/config.

Usage: check_layers.py ROOT | --self-test | --table
(exit 0 clean, 1 findings, 2 usage)
"""
import os
import re
import sys
import tempfile

# Low to high. Each folder may include the folders listed (and itself);
# nothing it does not list, in particular nothing above it. The CMake target
# of each folder links the targets of the folders it lists.
LAYERS = [
    ("src/common", []),
    ("src/config", ["src/common"]),
    ("src/model", ["src/common", "src/config"]),
    ("src/gait", ["src/common", "src/config", "src/model"]),
    ("controllers", ["src/common", "src/config", "src/model", "src/gait"]),
    ("src/hybrid", ["src/common", "src/config", "src/model", "src/gait", "controllers"]),
    ("src/engine", ["src/common", "src/config", "src/model"]),
    ("src/render", ["src/common", "src/config", "src/model", "src/engine"]),
    ("src/harness/config", ["src/common", "src/config", "src/model", "src/gait", "controllers", "src/engine"]),
    ("src/harness/core", ["src/common", "src/model", "controllers", "src/engine"]),
    ("src/harness/disturbance", ["src/common", "src/config", "src/model", "controllers", "src/engine",
                                 "src/harness/config", "src/harness/core"]),
    ("src/harness/metrics", ["src/common", "src/config", "src/model", "src/gait", "controllers", "src/hybrid", "src/engine",
                             "src/harness/config", "src/harness/core"]),
    ("src/harness/output", ["src/common", "src/config", "src/model", "controllers", "src/engine",
                            "src/harness/config", "src/harness/core", "src/harness/metrics"]),
    ("src/harness/run", ["src/common", "src/config", "src/model", "src/gait", "controllers", "src/hybrid", "src/engine",
                         "src/render", "src/harness/config", "src/harness/core", "src/harness/disturbance",
                         "src/harness/metrics", "src/harness/output"]),
    ("src/harness/sweep", ["src/common", "src/config", "src/model", "src/gait", "controllers", "src/hybrid", "src/engine",
                           "src/harness/config", "src/harness/core", "src/harness/metrics",
                           "src/harness/output", "src/harness/run"]),
    ("src/card", ["src/common", "src/config", "src/model", "src/gait", "controllers", "src/hybrid", "src/engine",
                  "src/harness/config", "src/harness/core", "src/harness/metrics", "src/harness/output",
                  "src/harness/run", "src/harness/sweep"]),
    ("src/studies", ["src/common", "src/config", "src/model", "src/gait", "controllers", "src/hybrid", "src/engine",
                     "src/harness/config", "src/harness/core", "src/harness/metrics", "src/harness/output",
                     "src/harness/run", "src/harness/sweep", "src/card"]),
]
SCANNED = ("src", "controllers")
TOML_OWNER = "src/config/toml_reader.h"
TOML_SCANNED = ("src", "controllers", "apps", "python/src", "tests", "bench", "fuzz", "examples")
TOML_INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]toml\+\+/')
# A parse that bypasses the reader (its syntax-error messages, its empty-file check).
TOML_PARSE = re.compile(r'\btoml::parse(_file)?\s*\(')
TOML_PARSERS = ("src/config/toml_reader.h", "src/config/toml_reader.cc")
SUFFIXES = (".h", ".hpp", ".cc", ".cpp")
# "a/b.h" or <a/b.h>: an angle-bracket include of a project header compiles
# too (every library exports src/ and the root), so both forms are checked;
# a system or third-party header resolves to no file of the tree and is skipped.
INCLUDE = re.compile(r'^\s*#\s*include\s*(?:"([^"]+)"|<([^>]+)>)')


def layer_of(rel):
    """The table's folder holding repository path `rel` (longest match), or None."""
    best = None
    for folder, _ in LAYERS:
        if rel.startswith(folder + "/") and (best is None or len(folder) > len(best)):
            best = folder
    return best


def resolve(root, including_rel, name):
    """Repository path of an include: beside the including file, under src/, or from the root."""
    for rel in (os.path.join(os.path.dirname(including_rel), name), os.path.join("src", name), name):
        rel = os.path.normpath(rel).replace(os.sep, "/")
        if os.path.isfile(os.path.join(root, rel)):
            return rel
    return None


def cpp_files(root, tops):
    """The C++ files below the folders `tops` of `root` (paths relative to it, sorted; no build folders)."""
    for top in tops:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, top)):
            dirnames[:] = sorted(d for d in dirnames if not d.startswith(".") and not d.startswith("build"))
            for name in sorted(filenames):
                if name.endswith(SUFFIXES):
                    yield os.path.relpath(os.path.join(dirpath, name), root).replace(os.sep, "/")


def scan(root):
    allowed = {folder: set(deps) | {folder} for folder, deps in LAYERS}
    findings = []
    for rel in cpp_files(root, SCANNED):
        own = layer_of(rel)
        if own is None:
            findings.append(f"{rel}:0: in no layer of the table (tests/repo/check_layers.py LAYERS)")
            continue
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
            for n, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = resolve(root, rel, m.group(1) or m.group(2))
                if target is None:
                    continue  # a system or third-party header
                other = layer_of(target)
                if other is not None and other not in allowed[own]:
                    findings.append(f"{rel}:{n}: {own} includes {target} of {other}, which it may not "
                                    f"(allowed: {', '.join(sorted(allowed[own] - {own})) or 'nothing'})")
    return findings


def toml_findings(root):
    findings = []
    for rel in cpp_files(root, TOML_SCANNED):
        if rel == TOML_OWNER:
            continue
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
            for n, line in enumerate(f, 1):
                if TOML_INCLUDE.match(line):
                    findings.append(f"{rel}:{n}: includes toml++; read TOML through {TOML_OWNER}")
                if rel not in TOML_PARSERS and TOML_PARSE.search(line.split("//")[0]):
                    findings.append(f"{rel}:{n}: calls toml::parse; parse TOML with {TOML_OWNER} "
                                    "(readTomlFile, parseTomlText)")
    return findings


def table_markdown():
    lines = ["| folder (low to high) | may include |", "| --- | --- |"]
    for folder, deps in LAYERS:
        lines.append(f"| `{folder}` | {', '.join(f'`{d}`' for d in deps) or '(nothing of this project)'} |")
    return "\n".join(lines) + "\n"


def docs_findings(root):
    path = os.path.join(root, "docs", "architecture.md")
    if not os.path.isfile(path):
        return []
    with open(path, encoding="utf-8") as f:
        if table_markdown() not in f.read():
            return ["docs/architecture.md:0: the layer table differs from tests/repo/check_layers.py LAYERS "
                    "(print it with check_layers.py --table)"]
    return []


def write(root, rel, text):
    path = os.path.join(root, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def self_test():
    failures = []
    with tempfile.TemporaryDirectory() as root:
        write(root, "src/harness/sweep/sweep.h", "#pragma once\n")
        write(root, "src/harness/core/step_observer.h", "#pragma once\n")
        write(root, "src/harness/metrics/ok.h", '#include "harness/core/step_observer.h"\n#include <vector>\n')
        if scan(root):
            failures.append(f"a clean tree has findings: {scan(root)}")
        write(root, "src/harness/metrics/bad.cc", '// a metric\n#include "harness/sweep/sweep.h"\n')
        found = scan(root)
        if len(found) != 1 or not found[0].startswith("src/harness/metrics/bad.cc:2:"):
            failures.append(f"a metric including a sweep header is not found as bad.cc:2: {found}")
        write(root, "src/harness/metrics/bad.cc", '// a metric\n#include <vector>\n#include <harness/sweep/sweep.h>\n')
        found = scan(root)
        if len(found) != 1 or not found[0].startswith("src/harness/metrics/bad.cc:3:"):
            failures.append(f"an angle-bracket include of a sweep header is not found as bad.cc:3: {found}")
        os.remove(os.path.join(root, "src/harness/metrics/bad.cc"))
        write(root, TOML_OWNER, "#include <toml++/toml.h>\n")
        if toml_findings(root):
            failures.append(f"the reader's own toml++ include is flagged: {toml_findings(root)}")
        write(root, "tests/x/t.cc", "// a test\n#include <vector>\n#include <toml++/toml.h>\n")
        found = toml_findings(root)
        if len(found) != 1 or not found[0].startswith("tests/x/t.cc:3:"):
            failures.append(f"a second toml++ include is not found as tests/x/t.cc:3: {found}")
        write(root, "src/config/toml_reader.cc", "auto t = toml::parse(text, source);\n")
        write(root, "tests/x/t.cc", "// a test\nauto t = toml::parse(\"a = 1\");  // toml::parse( in a comment\n")
        found = toml_findings(root)
        if len(found) != 1 or not found[0].startswith("tests/x/t.cc:2:"):
            failures.append(f"a toml::parse call outside the reader is not found as tests/x/t.cc:2: {found}")
    print("self-test: " + ("finds an include of a higher layer (quoted or angle-bracket), a second toml++ include and a toml::parse call"
                           if not failures
                           else "FAILED: " + "; ".join(failures)))
    return 1 if failures else 0


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    if len(argv) == 2 and argv[1] == "--table":
        sys.stdout.write(table_markdown())
        return 0
    if len(argv) != 2 or not os.path.isdir(argv[1]):
        print(__doc__.strip().splitlines()[-2], file=sys.stderr)
        return 2
    findings = scan(argv[1]) + toml_findings(argv[1]) + docs_findings(argv[1])
    for f in findings:
        print(f)
    if findings:
        print(f"{len(findings)} include(s) or parse call(s) against the layer table or the one toml++ reader")
        return 1
    print(f"layers: every include goes down the table; toml++ is included by {TOML_OWNER} alone")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
