#!/usr/bin/env python3
"""docs/results.md's pandas example, run as it is written there.

Runs the reference drive (no series), then the example's lines in the
directory above results/, and checks that what it prints is summary.csv's
greatest AC->Crank force of each point of the sweep, and its unit.
"""
import csv
import os
import re
import subprocess
import sys


def main():
    beltc, source, work = sys.argv[1], sys.argv[2], sys.argv[3]
    with open(os.path.join(source, "docs/results.md")) as f:
        doc = f.read()
    after = doc.index("With pandas")
    block = re.search(r"```python\n(.*?)```", doc[after:], re.S).group(1)
    lines = block.strip().splitlines()
    if len(lines) != 5:
        sys.exit("FAIL: the example has %d lines, docs/results.md says five" % len(lines))
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "results", "reference")
    env = dict(os.environ, BELTC_CACHE_DIR=os.path.join(work, "cache"))
    r = subprocess.run([beltc, "run", os.path.join(source, "examples/reference.belt"), "--out",
                        out, "--no-series", "--quiet", "-j2"], env=env, capture_output=True,
                       text=True)
    if r.returncode != 0:
        sys.exit("FAIL: beltc run: " + r.stdout + r.stderr)
    r = subprocess.run([sys.executable, "-c", block], cwd=work, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("FAIL: the example failed:\n" + r.stderr)
    print(r.stdout)
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        rows = list(csv.reader(f))
    column = rows[0].index("AC->Crank.force.max [N]")
    expected = {float(row[1]): float(row[column]) for row in rows[1:] if row[0] == "Sweep"}
    printed = {}
    for line in r.stdout.splitlines():
        row = re.match(r"\s*\d+\s+(\S+)\s+(\S+)", line)
        if row:
            printed[float(row.group(1))] = float(row.group(2))
    if sorted(printed) != sorted(expected):
        sys.exit("FAIL: it printed the speeds %s, the sweep has %s" %
                 (sorted(printed), sorted(expected)))
    for speed, value in expected.items():
        if abs(printed[speed] - value) > 1e-5 * abs(value):
            sys.exit("FAIL: at %g rpm it printed %g, summary.csv has %g" %
                     (speed, printed[speed], value))
    if not r.stdout.rstrip().endswith(" N"):
        sys.exit("FAIL: it did not print the unit N")
    print("the example prints summary.csv's numbers")


if __name__ == "__main__":
    main()
