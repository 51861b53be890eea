#!/usr/bin/env python3
"""The drop-in LIGGGHTS executable runs an unmodified upstream tutorial exactly like /usr/bin/liggghts.

Copies the tutorial folder twice, runs the stock executable in one copy and lecosim-liggghts in the
other, and compares every thermo row (the numbers LIGGGHTS prints between a thermo header line and
'Loop time'), which must be identical: both executables use the same libliggghts, so any difference
means that registering lecosim's styles changed LIGGGHTS' behaviour.

usage: check_dropin.py STOCK DROPIN TUTORIAL_DIR INPUT WORKDIR
"""
import os
import shutil
import subprocess
import sys


def thermo_rows(text):
    rows, header, inside = [], None, False
    for line in text.splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            header, inside = words, True
            rows.append(("header", tuple(words)))
            continue
        if line.startswith("Loop time"):
            inside = False
            continue
        if inside and header and len(words) == len(header):
            try:
                [float(w) for w in words]
            except ValueError:
                continue
            rows.append(("row", tuple(words)))
    return rows


def run(exe, tutorial, script, work, tag):
    d = os.path.join(work, tag)
    shutil.rmtree(d, ignore_errors=True)
    shutil.copytree(tutorial, d)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    p = subprocess.run([exe, "-in", script, "-log", "log." + tag], cwd=d, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True, env=env)
    if p.returncode != 0:
        raise SystemExit("%s failed (exit %d):\n%s" % (exe, p.returncode, p.stdout[-3000:]))
    return thermo_rows(p.stdout)


def main():
    stock, dropin, tutorial, script, work = sys.argv[1:6]
    a = run(stock, tutorial, script, work, "stock")
    b = run(dropin, tutorial, script, work, "dropin")
    n_rows = sum(1 for k, _ in a if k == "row")
    print("stock: %d thermo rows, drop-in: %d thermo rows" % (n_rows, sum(1 for k, _ in b if k == "row")))
    if n_rows == 0:
        print("FAILED: the stock run printed no thermo rows; the comparison would be empty")
        return 1
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            print("FAILED: first difference at thermo line %d:\n  stock:   %s\n  drop-in: %s" % (i, " ".join(x[1]), " ".join(y[1])))
            return 1
    if len(a) != len(b):
        print("FAILED: stock printed %d thermo lines, drop-in %d" % (len(a), len(b)))
        return 1
    print("last row: " + " ".join(a[-1][1]))
    print("identical thermo output")
    return 0


if __name__ == "__main__":
    sys.exit(main())
