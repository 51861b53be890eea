#!/usr/bin/env python3
"""A run continues from a written time and gives ONE uninterrupted run's result to the last bit:
`cases/wachem2001/run --continue`.

Runs the case (600 particles, hard-sphere collisions with the resting-contact rule and the TC
model on, its defaults) three times: to T in one go, writing only at T (the uninterrupted run); to
T/2 (writing there); and a copy of that one continued from T/2 to T. Checks: the continued run read
LIGGGHTS' restart file (with each particle's gas force, which fix couple/gas saves there, and the
collision history of fix hardsphere/louge) and the gas fields of T/2, stores the atoms in another
order than the uninterrupted run (LIGGGHTS sorts them at its set-up after read_restart), has every
particle, leaves one bed.csv row per sample time (none doubled), and ends in the uninterrupted
run's state bit for bit: every bed.csv column after T/2 but the wall times identical, the gas
fields of T (U, p, phi, gasFraction, written at 17 digits) identical, and every particle's
position, velocity and spin at T (read from both liggghts.restart, sorted by atom ID, at 17
digits) identical.

usage: check_restart.py RUN_SCRIPT LECOSIM_LIGGGHTS WORKDIR
"""
import json
import os
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402
from runs import WALL_TIMES, particles_at, run  # noqa: E402

T = 0.08   # long enough that the bed's particles change bins, so the continued run stores them in another order


def main():
    run_script, liggghts, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    whole, cont = os.path.join(work, "whole"), os.path.join(work, "continued")
    # the resting-contact rule and the TC model at their defaults (on): their speed and time
    # thresholds turn any round-off a restart leaves into other decisions, so only a bit-exact
    # restart passes
    common = ["--particles", "600", "--bed", "loose", "--U", "0.9", "--collisions", "hardsphere", "--no-post"]
    # the uninterrupted run writes nothing before T
    run([run_script, "--time", repr(T), "--write-interval", repr(T), "--out", whole] + common)
    half, end = "%g" % (T / 2), "%g" % T
    failures = []
    if os.path.exists(os.path.join(whole, half)):
        failures.append("the uninterrupted run wrote t = %s s: it is not uninterrupted" % half)
    # the first half, then its continuation
    run([run_script, "--time", repr(T / 2), "--write-interval", repr(T / 2), "--out", cont] + common)
    if not os.path.exists(os.path.join(cont, half, "liggghts.restart")):
        print("FAILED: no %s/liggghts.restart written at t = %s s" % (half, half))
        return 1
    rest_velocity = json.load(open(os.path.join(whole, "run.json")))["rest_velocity"]
    print("resting-contact rule: rest_velocity %g m/s" % rest_velocity)
    if not rest_velocity > 0:
        failures.append("the run has the resting-contact rule off (rest_velocity %g): the check needs it on"
                        % rest_velocity)
    run([run_script, "--time", repr(T), "--write-interval", repr(T / 2), "--out", cont, "--continue"] + common)
    log = open(os.path.join(cont, "log.lecosimFoam")).read()
    if "Particles continue from" not in log or "Gas fraction read from" not in log:
        failures.append("the continued run did not read the restart state of t = %s s" % half)
    liggghts_log = open(os.path.join(cont, "log.liggghts")).read()
    if "Resetting per-atom state of Fix gas Style couple/gas" not in liggghts_log:
        failures.append("the continued run did not read the particles' gas force from the restart file")
    if "Resetting per-atom state of Fix integr Style hardsphere/louge" not in liggghts_log:
        failures.append("the continued run did not read the particles' collision history from the restart file")

    rows = [np.genfromtxt(os.path.join(c, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)
            for c in (whole, cont)]
    text = [[line.split(",") for line in open(os.path.join(c, "postProcessing", "lecosim", "bed.csv"))]
            for c in (whole, cont)]
    a, b = rows
    print("bed.csv rows: %d (whole), %d (continued)" % (a.size, b.size))
    if a.size != b.size or np.any(np.diff(b["time"]) <= 0):
        failures.append("bed.csv of the continued run has missing or doubled rows")
    if not np.all(b["particles"] == 600):
        failures.append("particles lost")
    if a.size == b.size:
        header = text[0][0]
        after = [k for k in range(1, len(text[0])) if float(text[0][k][0]) > T / 2 + 1e-9]
        columns = [j for j, name in enumerate(header) if name.strip() not in WALL_TIMES]
        differing = [header[j].strip() for j in columns if any(text[0][k][j] != text[1][k][j] for k in after)]
        print("bed.csv: %d rows after T/2, columns differing whole/continued (wall times left out): %s"
              % (len(after), ", ".join(differing) or "none"))
        if differing:
            failures.append("bed.csv columns %s differ after the restart" % ", ".join(differing))

    for field in ("U", "p", "phi", "gasFraction"):
        fields = [open(os.path.join(c, end, field)).read() for c in (whole, cont)]
        if fields[0] != fields[1]:
            failures.append("the gas field %s of t = %s s differs" % (field, end))
    print("gas fields U, p, phi, gasFraction of t = %s s compared (17 digits)" % end)

    (state_w, order_w), (state_c, order_c) = (
        particles_at(liggghts, os.path.join(c, end, "liggghts.restart"), os.path.join(work, name))
        for c, name in ((whole, "whole"), (cont, "continued")))
    moved = sum(i != j for i, j in zip(order_w, order_c))
    print("particles at t = %s s: %d (whole), %d (continued); stored at another place in the continued run: %d"
          % (end, len(state_w), len(state_c), moved))
    if moved == 0:
        failures.append("the continued run stores the atoms in the same order: the check proves less")
    differing = sum(x != y for x, y in zip(state_w, state_c)) + abs(len(state_w) - len(state_c))
    print("particles whose position, velocity or spin differs at t = %s s: %d" % (end, differing))
    if len(state_w) != 600 or differing:
        first = next(((x, y) for x, y in zip(state_w, state_c) if x != y), ("", ""))
        failures.append("%d particles differ at t = %s s, first\n  %s\n  %s" % ((differing, end) + first))
    return foamcase.finish(failures, "run continued from its restart state bit for bit")


if __name__ == "__main__":
    sys.exit(main())
