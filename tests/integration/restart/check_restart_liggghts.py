#!/usr/bin/env python3
"""The particle side of a continued run is bit-exact: LIGGGHTS alone with fix hardsphere/louge and
its defaults (the resting-contact rule on).

Runs in.restart_bed three times: 600 steps in one uninterrupted run; 300 steps that end with a
restart file; and from that file 300 steps with the atoms binned for sorting with another size, so
that they are stored in another order throughout (read_restart and LIGGGHTS' atom sort change the
order; the engine orders events at the same time by atom ID, docs/collision.md section 4.3).
Checks: the uninterrupted and the continued run end with every atom, in different storage orders,
after many resting contacts (the rule's exact ties at t = 0) and TC-model collisions, the continued
run read the fix's per-atom history from the file, and both have the same positions, velocities
and spins to the last bit (dumps at %.17g sorted by ID).

usage: check_restart_liggghts.py LECOSIM_LIGGGHTS INPUT WORKDIR
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402


def run(exe, script, work, cont):
    args = [exe, "-var", "continue", str(cont), "-var", "dir", work, "-log", os.path.join(work, "log.%d" % cont),
            "-in", script]
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    if p.returncode != 0 or "ERROR" in p.stdout:
        print(p.stdout[-3000:])
        raise SystemExit("FAILED: %s exited with %d" % (" ".join(args), p.returncode))


def snapshots(path):
    """The dump's snapshots: lists of atom lines (ID first), as text."""
    out, lines = [], open(path).read().splitlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[k + 1])
            while not lines[k].startswith("ITEM: ATOMS"):
                k += 1
            out.append(lines[k + 1:k + 1 + n])
            k += 1 + n
        else:
            k += 1
    return out


def main():
    exe, script, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run(exe, script, work, 0)  # uninterrupted
    run(exe, script, work, 2)  # the first half, ending with the restart file
    run(exe, script, work, 1)  # continued from it
    failures = []
    whole, cont = (snapshots(os.path.join(work, "%d.dump" % c)) for c in (0, 1))
    order = [snapshots(os.path.join(work, "%d.order" % c))[-1] for c in (0, 1)]
    rested = sum(float(line.split()[1]) for line in open(os.path.join(work, "1.rested"))
                 if line.strip() and not line.startswith("#"))
    n = len(whole[-1]) if whole else 0
    moved = sum(a != b for a, b in zip(*order))
    print("atoms %d; stored at another place in the continued run: %d; resting-contact stops in its 300 steps: %d"
          % (n, moved, rested))
    if n == 0 or len(cont) != len(whole) or len(cont[-1]) != n:
        failures.append("atoms lost or dumps incomplete")
    if moved == 0:
        failures.append("the continued run stores the atoms in the same order: the check proves nothing")
    if rested < 5 * n:  # (the rule asks the force since issue 21: the shaking keeps many off their supports)
        failures.append("only %d resting-contact stops: no resting bed" % rested)
    tc = sum(float(line.split()[2]) for line in open(os.path.join(work, "1.rested"))
             if line.strip() and not line.startswith("#"))
    print("TC-model collisions in its 300 steps: %d" % tc)
    if tc < 100:
        failures.append("only %d TC-model collisions: the TC history is not put to the test" % tc)
    log = open(os.path.join(work, "log.1")).read()
    if "Resetting per-atom state of Fix hs Style hardsphere/louge" not in log:
        failures.append("the continued run did not read the fix's per-atom history from the restart file")
    differing = sum(a != b for sa, sb in zip(whole, cont) for a, b in zip(sa, sb))
    print("atom lines differing between the uninterrupted and the continued run: %d" % differing)
    if differing:
        first = next((a, b) for sa, sb in zip(whole, cont) for a, b in zip(sa, sb) if a != b)
        failures.append("the continued run differs, first at\n  %s\n  %s" % first)
    return foamcase.finish(failures, "continued run bit-exact (ID x y vx vy omegaz at %.17g)")


if __name__ == "__main__":
    sys.exit(main())
