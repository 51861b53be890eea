#!/usr/bin/env python3
"""The same poured packing (cases/packing/in.packing) with the collision lines swapped: lecosim's
hard spheres against LIGGGHTS' native Hertz soft spheres, both e = 0.9, mu = 0.3.

Both beds must keep every particle and come to rest (kinetic energy below 1e-3 of m g d per
particle), and settle to about the same bed: heights within 5 % and area packing fractions within
0.04 of each other, both between the loosest stable 2D packing of discs, the square lattice
(pi/4 = 0.785), less a margin for the walls and the rough top, and the densest, the hexagonal
one (pi / (2 sqrt 3) = 0.907).

usage: check_packing.py LIGGGHTS_DROPIN CASE_DIR WORKDIR
"""
import math
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402

N, D, RHO, G = 288, 0.002, 1150.0, 9.81


def run(exe, case, work, model):
    d = os.path.join(work, model)
    shutil.rmtree(d, ignore_errors=True)
    shutil.copytree(case, d)
    p = subprocess.run([exe, "-in", "in.packing", "-var", "model", model, "-log", "log." + model], cwd=d,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    m = re.search(r"RESULT model (\S+) atoms (\d+) height (\S+) packing (\S+) ke (\S+)", p.stdout)
    if p.returncode != 0 or not m:
        raise SystemExit("FAILED: %s model %s (exit %d):\n%s" % (exe, model, p.returncode, p.stdout[-2000:]))
    return {"atoms": int(m.group(2)), "height": float(m.group(3)), "packing": float(m.group(4)), "ke": float(m.group(5))}


def main():
    exe, case, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    r = {m: run(exe, case, work, m) for m in ("hardsphere", "hertz")}
    m = RHO * math.pi * D**3 / 6
    failures = []
    for model, v in r.items():
        print("%-10s atoms %d  height %.4f m  packing %.4f  kinetic energy %.2e J" % (model, v["atoms"], v["height"], v["packing"], v["ke"]))
        if v["atoms"] != N:
            failures.append("%s lost particles" % model)
        if not v["ke"] < 1e-3 * N * m * G * D:
            failures.append("%s bed not at rest" % model)
        if not 0.70 < v["packing"] < math.pi / (2 * math.sqrt(3)):
            failures.append("%s packing %.3f outside (0.70, 0.907)" % (model, v["packing"]))
    dh = abs(r["hardsphere"]["height"] - r["hertz"]["height"]) / r["hertz"]["height"]
    dp = abs(r["hardsphere"]["packing"] - r["hertz"]["packing"])
    print("height differs by %.1f %%, packing fraction by %.3f" % (100 * dh, dp))
    if dh > 0.05:
        failures.append("heights differ by %.1f %%" % (100 * dh))
    if dp > 0.04:
        failures.append("packing fractions differ by %.3f" % dp)
    return foamcase.finish(failures, "hard-sphere and soft-sphere packings agree")


if __name__ == "__main__":
    sys.exit(main())
