#!/usr/bin/env python3
"""The function object bedMonitor on imposed analytic fields: lecosimFoam -postProcess reads p and
gasFraction from the 0 folder (written here), runs the function object on them and writes
postProcessing/lecosim/0/bed.csv, whose values are computed here from the formulas:

    p(x, y, z)  = P0 + A (H - y) + B x + C (z - D/2)^2
    eps(x,y,z)  = 1 - s(y) (1 + 0.2 cos(2 pi x / W) + 0.2 cos(pi z / D)),
    s(y)        = S0 below y1, falling linearly to 0 at y2, 0 above (y1, y2 row centres)

on the mesh's cells (6 x 20 cells of 10 mm, nz across the 8 mm depth):

* side-wall pressure at height h: the first column of cells (x0 = dx/2) at mid-depth: the middle
  cell (odd nz: z = D/2, no C term) or the two cells next to mid-depth (even nz: C (dz/2)^2), linear
  in y between row centres, exact for this p: P0 + A (H - h) + B x0 + C m(nz);
* pressure drop: the lowest tap minus the outlet's 1.013e5 Pa;
* gas fraction at voidageHeight averaged over width and depth: 1 - s(h) (each cosine has zero mean
  over the cell centres, across the width and across the depth; a monitor that read only the
  first column or the front cells would see them);
* bed height: the plane-averaged solids fraction is s(y) at the row centres, linear between them,
  so the height where it reaches 0.2625 is y1 + (1 - 0.2625 / S0) (y2 - y1);
* particle columns and timings 0 (nothing runs under -postProcess).

Meshes: nz = 1 with empty front and back (2D), nz = 3 and nz = 4 with wall front and back (3D);
nz = 4 also decomposed onto two ranks (lecosimFoam -postProcess -parallel: the master gathers the
grid), which must give the same row.

Also: a case without the function object runs (the gas alone, a few steps) and writes no bed.csv;
with it, a run writes one row every sampleInterval (2 gas steps here) at the right times.

usage: check_monitor.py SOLVER CASE_TEMPLATE WORKDIR
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402

W, H, D = 0.06, 0.2, 0.008
NX, NY = 6, 20
P0, A, B, C = 101300.0, 5000.0, 300.0, 4e6
S0, Y1, Y2 = 0.5, 0.085, 0.145
HEIGHTS = (0.005, 0.045, 0.0855, 0.15)
VOIDAGE_HEIGHT = 0.1
SURFACE = 0.2625
DT = 1e-4

MONITOR = """functions
{
    lecosim
    {
        type                     bedMonitor;
        sampleInterval           %r;
        wallPressureHeights      (%s);
        voidageHeight            %r;
        bedSurfaceSolidsFraction %r;
        outletPatch              outlet;
    }
}
"""


def solids(y):
    return np.clip(S0 * (Y2 - y) / (Y2 - Y1), 0.0, S0)


def centres(nz):
    """Cell centres in blockMesh's order, cell = i + NX (j + NY k)."""
    dx, dy, dz = W / NX, H / NY, D / nz
    k, j, i = np.meshgrid(np.arange(nz), np.arange(NY), np.arange(NX), indexing="ij")
    return ((i + 0.5) * dx).ravel(), ((j + 0.5) * dy).ravel(), ((k + 0.5) * dz).ravel()


def scalar_list(values):
    return "nonuniform List<scalar> %d\n(\n%s\n)" % (len(values), "\n".join(repr(float(v)) for v in values))


def make_case(template, case, nz, end_time="0", functions=None, sample_interval=DT):
    empty = nz == 1
    foamcase.copy_case(template, case, {
        "@NX@": str(NX), "@NY@": str(NY), "@NZ@": str(nz),
        "@FRONT_BACK@": "empty" if empty else "wall",
        "@U_FRONT_BACK@": "empty" if empty else "slip",
        "@P_FRONT_BACK@": "empty" if empty else "zeroGradient",
        "@EPS_FRONT_BACK@": "empty" if empty else "zeroGradient",
        "@END_TIME@": end_time,
        "@FUNCTIONS@": (MONITOR % (sample_interval, " ".join(repr(h) for h in HEIGHTS), VOIDAGE_HEIGHT, SURFACE))
                       if functions else "",
        "@P_INTERNAL@": "@P_INTERNAL@", "@EPS_INTERNAL@": "@EPS_INTERNAL@"})
    x, y, z = centres(nz)
    p = P0 + A * (H - y) + B * x + C * (z - D / 2) ** 2
    eps = 1 - solids(y) * (1 + 0.2 * np.cos(2 * math.pi * x / W) + 0.2 * np.cos(math.pi * z / D))
    for name, field in (("p", p), ("gasFraction", eps)):
        path = os.path.join(case, "0", name)
        text = open(path).read().replace("@P_INTERNAL@" if name == "p" else "@EPS_INTERNAL@", scalar_list(field))
        open(path, "w").write(text)
    foamcase.run(["blockMesh"], case, "log.blockMesh")


def expected_row(nz):
    dz = D / nz
    mid = 0.0 if nz % 2 else C * (dz / 2) ** 2
    wall = [P0 + A * (H - h) + B * (W / NX / 2) + mid for h in HEIGHTS]
    return {"p_%dmm" % round(1000 * h): v for h, v in zip(HEIGHTS, wall)} | {
        "pressureDrop": wall[0] - P0,
        "gasFraction_%dmm" % round(1000 * VOIDAGE_HEIGHT): 1 - float(solids(VOIDAGE_HEIGHT)),
        "bedHeight": Y1 + (1 - SURFACE / S0) * (Y2 - Y1),
        "kineticEnergy": 0.0, "rotationalEnergy": 0.0, "particles": 0.0, "clampedCells": 0.0,
        "wallGas": 0.0, "wallParticles": 0.0, "wallExchange": 0.0}


def compare(label, csv, nz, failures):
    d = np.genfromtxt(csv, delimiter=",", names=True)
    want = expected_row(nz)
    names = list(d.dtype.names)
    if names[0] != "time" or set(names[1:]) != set(want) or d.size != 1:
        failures.append("%s: columns %s, %d rows" % (label, names, d.size))
        return
    worst = max(abs(float(d[k]) - v) / max(abs(v), 1.0) for k, v in want.items())
    print("%-28s p_5mm %.6f (want %.6f), pressureDrop %.6f, gasFraction %.6f (want %.6f), bedHeight %.6f"
          " (want %.6f); largest relative difference %.1e" % (
              label, float(d["p_5mm"]), want["p_5mm"], float(d["pressureDrop"]), float(d["gasFraction_100mm"]),
              want["gasFraction_100mm"], float(d["bedHeight"]), want["bedHeight"], worst))
    if worst > 1e-12:
        failures.append(label)


def main():
    solver, template, work = sys.argv[1:4]
    failures = []
    for nz in (1, 3, 4):
        label = "nz = %d (%s)" % (nz, "2D, empty front/back" if nz == 1 else "3D, wall front/back")
        case = os.path.join(work, "monitor_nz%d" % nz)
        make_case(template, case, nz, functions=True)
        foamcase.run([solver, "-postProcess", "-time", "0"], case, "log.postProcess")
        compare(label, os.path.join(case, "postProcessing", "lecosim", "0", "bed.csv"), nz, failures)
        if nz == 4:
            with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
                f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                        "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (1 2 1); delta 0.001; }\n")
            foamcase.run(["decomposePar", "-force"], case, "log.decomposePar")
            os.remove(os.path.join(case, "postProcessing", "lecosim", "0", "bed.csv"))
            foamcase.run(["mpirun", "--oversubscribe", "--mca", "mpi_yield_when_idle", "1", "-np", "2",
                          solver, "-postProcess", "-parallel", "-time", "0"], case, "log.postProcess.parallel")
            compare(label + ", two ranks", os.path.join(case, "postProcessing", "lecosim", "0", "bed.csv"),
                    nz, failures)

    # A run without the function object: runs, and writes no bed.csv
    case = os.path.join(work, "no_monitor")
    make_case(template, case, 3, end_time="0.0005")
    foamcase.run([solver], case, "log.lecosimFoam")
    written = os.path.exists(os.path.join(case, "postProcessing", "lecosim", "bed.csv"))
    print("run without the function object: %s" % ("wrote a bed.csv" if written else "ran, no bed.csv"))
    if written:
        failures.append("a run without the function object wrote bed.csv")

    # A run with it: a row every sampleInterval = 2 gas steps, at t = 2, 4, ... steps
    case = os.path.join(work, "monitor_run")
    make_case(template, case, 4, end_time="0.001", functions=True, sample_interval=2 * DT)
    foamcase.run([solver], case, "log.lecosimFoam")
    d = np.genfromtxt(os.path.join(case, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)
    times = np.atleast_1d(d["time"])
    want = 2 * DT * np.arange(1, 6)
    print("run with it (sampleInterval 2 gas steps, 10 steps): rows at %s" % times)
    if times.size != want.size or np.max(np.abs(times - want)) > 1e-12 or not np.all(np.atleast_1d(d["wallGas"]) > 0):
        failures.append("rows of a run")
    return foamcase.finish(failures, "bedMonitor gives the analytic side-wall pressures, plane averages and bed height"
                           " in 2D and 3D, on one rank and two")


if __name__ == "__main__":
    sys.exit(main())
