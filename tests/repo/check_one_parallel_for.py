#!/usr/bin/env python3
"""One parallel-for: sweeps and studies share src/common/parallel_for.cc, so no
other C++ file of the program (src/, apps/, controllers/, python/src/) starts a
pool of std::thread workers or hands out work from a std::atomic counter.
The self-test (--self-test) checks that a pool written into a file is found.

Usage: check_one_parallel_for.py REPO_ROOT | --self-test
"""
import os
import re
import sys

SCANNED = ["src", "apps", "controllers", os.path.join("python", "src")]
OWNER = os.path.join("src", "common", "parallel_for.cc")
# A vector of threads is a pool; an atomic integer, or fetch_add whose
# result is compared with a bound or taken as an index, hands out work.
# The engine's two statistics counters (MuJoCo warnings, compiled models) are
# the only atomic integers allowed, by name.
INTEGRAL = (r"(?:unsigned\s+|signed\s+)?(?:long\s+long|long|int|short|char|unsigned|size_t|ptrdiff_t|"
            r"u?int(?:8|16|32|64)_t|u?intptr_t)")
ALLOWED_COUNTERS = re.compile(r"\b(g_warning_count|g_compiled)\b")
PATTERNS = [
    (re.compile(r"std::vector<\s*std::j?thread\s*>"), "a pool of std::thread workers"),
    (re.compile(r"std::atomic<\s*(std::)?" + INTEGRAL + r"\s*>"), "an atomic work counter"),
    (re.compile(r"std::atomic_(?:u?int|u?long|u?llong|size_t|ptrdiff_t|u?int\d+_t|u?intptr_t)\b"),
     "an atomic work counter"),
    (re.compile(r"fetch_add\s*\([^)]*\)\s*\)?\s*<"), "a work index taken with fetch_add"),
    (re.compile(r"size_t\s+\w+\s*=\s*\w+\.fetch_add"), "a work index taken with fetch_add"),
]


def problems_in(path, text):
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        code = line.split("//", 1)[0]
        if ALLOWED_COUNTERS.search(code):
            continue
        for pattern, what in PATTERNS:
            if pattern.search(code):
                out.append(f"{path}:{n}: {what}; use common::parallelFor (src/common/parallel_for.h)")
    return out


def scan(root):
    found = []
    for top in SCANNED:
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith((".cc", ".h", ".cpp")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                if rel == OWNER:
                    continue
                with open(path, encoding="utf-8", errors="replace") as f:
                    found += problems_in(rel, f.read())
    return found


def self_test():
    pool = ("std::atomic<size_t> next{0};\nstd::vector<std::thread> pool;\n"
            "for (size_t i; (i = next.fetch_add(1)) < n;) {}\nconst size_t slot = next.fetch_add(1);\n")
    found = problems_in("x.cc", pool)
    counters = ("std::atomic<int> a;\nstd::atomic<long> b;\nstd::atomic<unsigned> c;\nstd::atomic_size_t d;\n"
                "std::atomic<std::uint32_t> e;\nstd::atomic<unsigned long long> f;\n")
    fine = ("// std::vector<std::thread> in a comment\ng_warnings.fetch_add(1);\n"
            "std::atomic<long> g_warning_count{0};\nstd::atomic<bool> stop{false};\n")
    ok = (len(found) == 4 and len(problems_in("z.cc", counters)) == 6 and not problems_in("y.cc", fine))
    print("self-test: " + ("finds a hand-written pool and atomic integer counters" if ok
                           else f"FAILED: {found} {problems_in('z.cc', counters)} {problems_in('y.cc', fine)}"))
    return 0 if ok else 1


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    found = scan(argv[1])
    for p in found:
        print(p)
    if not found:
        print("one parallel-for: no other thread pool or atomic work counter")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
