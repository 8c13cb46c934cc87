"""The command line shared by the repository checks: one folder argument,
one line per finding, a summary line, exit 1 on findings."""
import os
import sys


def run(argv, doc, scan, fail_message, ok_message):
    if len(argv) != 2 or not os.path.isdir(argv[1]):
        print(doc.strip().splitlines()[-1], file=sys.stderr)
        return 2
    findings = scan(argv[1])
    for f in findings:
        print(f)
    if findings:
        print(fail_message.format(n=len(findings)))
        return 1
    print(ok_message)
    return 0
