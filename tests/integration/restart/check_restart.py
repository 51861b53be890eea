#!/usr/bin/env python3
"""A run continues from a written time: `cases/wachem2001/run --continue`.

Runs the case (600 particles, soft-sphere contacts) to T with a write at T/2, continues a copy of
it from T/2 to T, and checks what a continued run must do: it reads LIGGGHTS' restart file and the
gas fields of T/2, has every particle, reproduces the uninterrupted run's first sample after T/2
closely, and leaves one bed.csv row per sample time (the rows after T/2 replaced, none doubled).

Not asserted: particle-by-particle equality at T. A dense bed with contacts is chaotic, and
LIGGGHTS rebuilds and sorts its neighbour lists after a restart, which changes the order of
floating-point sums; the script prints how far the two runs have drifted apart by T
(docs/architecture.md). The gas alone continues bit for bit (checked by hand on the empty column).

usage: check_restart.py RUN_SCRIPT WORKDIR
"""
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402

T = 0.04


def run(args):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    if p.returncode != 0:
        print(p.stdout[-3000:])
        raise SystemExit("FAILED: %s exited with %d" % (" ".join(args), p.returncode))
    return p.stdout


def main():
    run_script, work = sys.argv[1:3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    whole, cont = os.path.join(work, "whole"), os.path.join(work, "continued")
    common = ["--particles", "600", "--U", "0.9", "--no-post"]
    run([run_script, "--time", repr(T), "--write-interval", repr(T / 2), "--out", whole] + common)
    half = "%g" % (T / 2)
    failures = []
    if not os.path.exists(os.path.join(whole, half, "liggghts.restart")):
        print("FAILED: no %s/liggghts.restart written at t = %s s" % (half, half))
        return 1
    shutil.copytree(whole, cont)
    shutil.rmtree(os.path.join(cont, "%g" % T))
    run([run_script, "--time", repr(T), "--out", cont, "--continue"] + common)
    log = open(os.path.join(cont, "log.lecosimFoam")).read()
    if "Particles continue from" not in log or "Gas fraction read from" not in log:
        failures.append("the continued run did not read the restart state of t = %s s" % half)

    rows = [np.genfromtxt(os.path.join(c, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)
            for c in (whole, cont)]
    a, b = rows
    print("bed.csv rows: %d (whole), %d (continued)" % (a.size, b.size))
    if a.size != b.size or np.any(np.diff(b["time"]) <= 0):
        failures.append("bed.csv of the continued run has missing or doubled rows")
    if not np.all(b["particles"] == 600):
        failures.append("particles lost")
    first = np.argmax(b["time"] > T / 2 + 1e-9)
    d_first = abs(a["pressureDrop"][first] - b["pressureDrop"][first]) / abs(a["pressureDrop"][first])
    d_end = abs(a["kineticEnergy"][-1] - b["kineticEnergy"][-1]) / a["kineticEnergy"][-1]
    print("first sample after T/2 (t = %.3f s): pressure drop differs by %.2e (relative)" % (b["time"][first], d_first))
    print("at T: kinetic energy differs by %.2e (relative), the drift of a chaotic bed" % d_end)
    if not d_first < 1e-3:
        failures.append("the first sample after the restart differs by %.2e" % d_first)
    return foamcase.finish(failures, "run continued from its restart state")


if __name__ == "__main__":
    sys.exit(main())
