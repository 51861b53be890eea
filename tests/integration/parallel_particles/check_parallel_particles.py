#!/usr/bin/env python3
"""Particles on every rank (issue 18 items 1, 2, 4): the paper's settled bed (3110 particles, LIGGGHTS'
Hertz, strategy A, area weighting, U = 0.9 m/s) coupled on one rank, on two and on three, LIGGGHTS on
every rank in the gas's slabs of rows (couplingProperties particleDecomposition slabs, the default),
each rank's BlockExchange on its own particles and cells with halo messages to its neighbours only.

The case is the run script's (cases/wachem2001/run --np 2 --collisions hertz, which also runs it once
on two ranks: the case script's own parallel path). Copies of it are then run here on one rank and,
decomposed by hand (decomposePar method manual) at rows inside the bed (CUTS), on two and three, so
that particles sit on both sides of each cut and the halos carry their solids and reactions. Checks,
for each decomposition against the serial run:

* the particles are on more than one rank (the log's per-rank line), the cuts not LIGGGHTS' uniform
  split;
* exact: every bed.csv row counts all 3110 particles on both runs; the last particle dump (LIGGGHTS'
  own dump, gathered over the ranks, sorted by ID) holds each ID 1..3110 once: none lost, none
  duplicated across migration; the gas fraction's solids volume sum((1 - eps_g) V) over the
  reconstructed field equals the serial one to REL_SUM (the same particles; measured equal to the
  last digit), and no particle lies on different sides of the cut in the two runs;
* one rank and several give the same gas and particles over STEPS gas steps, to round-off: the pressure
  is solved exactly on one rank (sparseCholesky) and by PCG to a residual of 1e-13 on two (set here;
  the case's 1e-6 would differ by the tolerance, not by round-off), so the gas fields may differ by
  the solver's 1e-13 times the matrix's conditioning (measured on two ranks 2.7e-12 in p, 5e-13 in
  U and phi; on three 6.6e-13 in p, 3.1e-12 in U);
  LIGGGHTS on two ranks computes each contact that straddles the cut on both ranks (newton off) and
  the coupler's per-cell sums take their terms in another order, each a round-off of 1e-16 relative
  that the bed's contacts carry from step to step (measured after 20 gas steps on two ranks:
  positions 2.8e-17 m, velocities 4.2e-13 of the largest speed, eps_g 1.8e-15; on three 1.7e-16 m,
  3.8e-12, 3.6e-15). Allowed: REL_FIELDS for the gas fields,
  ABS_POSITION and REL_VELOCITY for the particles, a hundred times and more above what was measured
  and far below what a coupling error gives: with the halo messages received as zeros the same
  comparison gives eps_g 8e-2, U 9e-2, positions 1.5e-5 m, velocities 0.14 (tried);
* a gas decomposition the coupling cannot follow (columns: simple n (2 1 1)) is refused with a
  message naming the decomposition that would work;
* fix hardsphere/louge without parallel ghosts (serial): the run script's --np 2
  --particle-decomposition master run puts LIGGGHTS on the master; with slabs the fix refuses two
  processes (log.liggghts) and the solver's log names particleDecomposition master (the fix on
  every rank, parallel ghosts: tests/integration/parallel_hardsphere_coupled).
The peak resident memory per rank and the halo messages per rank and gas step are printed (the
solver's log).

usage: check_parallel_particles.py RUN_SCRIPT WORKDIR
"""
import os
import re
import shutil
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "pylib"))
import foamcase  # noqa: E402

PARTICLES = 3110
NX, NY = 9, 50          # the run script's default grid: 0.0898 x 0.5 m
DX, DY = 0.0898 / NX, 0.5 / NY
# the gas decompositions (decomposePar method manual): the first row of every rank but the first,
# inside the settled bed (0.105 m high): two ranks cut at 0.08 m, three at 0.05 and 0.09 m (the
# middle rank has a neighbour on each side)
CUTS = ([8], [5, 9])
DT = 1e-4
STEPS = 20
T = STEPS * DT
REL_FIELDS = 1e-10      # gas fields and bed.csv columns, relative to the field's largest value
ABS_POSITION = 1e-12     # m (1e-9 d_p)
REL_VELOCITY = 1e-10     # of the largest particle speed
REL_SUM = 1e-13          # the solids volume over all cells


def run(args, cwd=None, expect_ok=True, log=None):
    return foamcase.run_captured(args, cwd=cwd, expect_ok=expect_ok, log=log, env=foamcase.openfoam_env())


def header(cls, obj):
    return "FoamFile { version 2.0; format ascii; class %s; object %s; }\n" % (cls, obj)


def fresh_copy(base, case):
    """The run script's case without its results."""
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    for name in ["0", "constant", "system", "bed.data", "in.liggghts"] + \
            [f for f in os.listdir(base) if f.startswith("in.collisions.")]:
        src = os.path.join(base, name)
        (shutil.copytree if os.path.isdir(src) else shutil.copy)(src, os.path.join(case, name))
    os.makedirs(os.path.join(case, "post"))
    shutil.rmtree(os.path.join(case, "constant", "polyMesh"), ignore_errors=True)
    with open(os.path.join(case, "in.liggghts"), "a") as f:  # the particles, text, sorted by ID
        f.write("\ndump ptest all custom %d atoms_*.txt id x y z vx vy vz\ndump_modify ptest sort id format "
                "\"%%d %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g\"\n" % (STEPS * 10))


def set_solver(case, solver):
    path = os.path.join(case, "system", "fvSolution")
    text = open(path).read()
    text = re.sub(r"solver\s+PCG;", "solver %s;" % solver, text, count=1)
    text = re.sub(r"tolerance\s+1e-6;", "tolerance 1e-13;", text, count=1)
    text = re.sub(r"relTol\s+0\.01;", "relTol 0;", text, count=1)
    open(path, "w").write(text)


def decompose(case, ranks, method):
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write(header("dictionary", "decomposeParDict") + "numberOfSubdomains %d;\n" % ranks + method)
    run(["decomposePar", "-force"], cwd=case, log="log.decomposePar")


def solve(case, ranks, expect_ok=True):
    solver = os.path.join(os.environ["LECOSIM_BUILD"], "bin", "lecosimFoam")
    cmd = ["mpirun", "-np", str(ranks), solver] + (["-parallel"] if ranks > 1 else [])
    return run(cmd, cwd=case, expect_ok=expect_ok, log="log.lecosimFoam")


def atoms(case):
    files = sorted((int(re.findall(r"\d+", f)[0]), f) for f in os.listdir(case) if re.match(r"atoms_\d+\.txt$", f))
    rows = open(os.path.join(case, files[-1][1])).read().split("ITEM: ATOMS")[1].strip().splitlines()[1:]
    return np.array([r.split() for r in rows], float)


def relative(a, b):
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(a)), np.max(np.abs(b)), 1e-300))


def compare(base, serial, parallel, cuts, t):
    """The serial run against the case run on len(cuts) + 1 ranks cut at the rows `cuts`; failures."""
    failures = []
    ranks = len(cuts) + 1
    name = "np%d" % ranks
    fresh_copy(base, parallel)
    run(["blockMesh"], cwd=parallel, log="log.blockMesh")
    set_solver(parallel, "PCG")
    owner = ["%d" % sum(j >= c for c in cuts) for j in range(NY) for i in range(NX)]
    with open(os.path.join(parallel, "constant", "cellDecomposition"), "w") as f:
        f.write(header("labelList", "cellDecomposition") + "%d\n(\n%s\n)\n" % (len(owner), "\n".join(owner)))
    decompose(parallel, ranks, 'method manual;\nmanualCoeffs { dataFile "cellDecomposition"; }\n')
    solve(parallel, ranks)
    run(["reconstructPar"], cwd=parallel, log="log.reconstructPar")

    plog = open(os.path.join(parallel, "log.lecosimFoam")).read()
    held = {int(r): int(n) for r, n in re.findall(r"\[(\d)\] Particles of rows \[\d+, \d+\): (\d+),", plog)}
    halo = {int(r): (int(m), int(d)) for r, m, d in
            re.findall(r"\[(\d)\] Halo of the coupling of rows \[\d+, \d+\), last gas step: (\d+) messages, (\d+) doubles", plog)}
    memory = re.findall(r"peak memory \(resident\) per rank: ([0-9. ]+) MB", plog)
    print("%s, cuts at rows %s (y = %s m): particles per rank at the start %s; halo messages, doubles per rank "
          "and gas step %s; peak resident memory per rank %s MB"
          % (name, cuts, ", ".join("%.3f" % (c * DY) for c in cuts), [held.get(r) for r in range(ranks)],
             [halo.get(r) for r in range(ranks)], memory[-1].strip() if memory else "?"))
    if sorted(held) != list(range(ranks)) or sum(held.values()) != PARTICLES or \
            sum(1 for n in held.values() if n > 0) < 2:
        failures.append("%s: the particles are not on several ranks: %s" % (name, held))

    # Exact: counts, IDs, solids volume
    beds = [np.genfromtxt(os.path.join(c, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)
            for c in (serial, parallel)]
    for c, b in zip(("np1", name), beds):
        if b.size < 1 or not np.all(b["particles"] == PARTICLES):
            failures.append("%s: bed.csv particle counts %s" % (c, sorted(set(np.atleast_1d(b["particles"])))))
    a, b = atoms(serial), atoms(parallel)
    for c, x in (("np1", a), (name, b)):
        if x.shape[0] != PARTICLES or not np.array_equal(x[:, 0], np.arange(1, PARTICLES + 1)):
            failures.append("%s: the last dump does not hold each ID 1..%d once (%d rows)" % (c, PARTICLES, x.shape[0]))
    if foamcase.latest_time(parallel) != t:
        return failures + ["%s: latest time %s, not %s" % (name, foamcase.latest_time(parallel), t)]
    depth = foamcase.read_dict_scalar(os.path.join(serial, "system", "blockMeshDict"), "depth")
    solids = [np.sum(1 - foamcase.read_internal_field(os.path.join(c, t, "gasFraction"))) * DX * DY * depth
              for c in (serial, parallel)]
    d_solids = abs(solids[0] - solids[1]) / solids[0]
    print("  solids volume sum((1 - eps_g) V): np1 %.15e, %s %.15e m3, relative difference %.1e (allowed %.0e)"
          % (solids[0], name, solids[1], d_solids, REL_SUM))
    if not d_solids <= REL_SUM:
        failures.append("%s: the solids volume over the ranks differs from the serial one by %.1e" % (name, d_solids))

    # Gas and particles to round-off
    if a.shape == b.shape:
        dpos = float(np.max(np.abs(a[:, 1:4] - b[:, 1:4])))
        dvel = relative(a[:, 4:7], b[:, 4:7])
        crossed = sum(int(np.sum((a[:, 2] < c * DY) != (b[:, 2] < c * DY))) for c in cuts)
        print("  particles after %d gas steps: positions differ by up to %.2e m (allowed %.0e), velocities %.2e "
              "relative (allowed %.0e)" % (STEPS, dpos, ABS_POSITION, dvel, REL_VELOCITY))
        if crossed:
            failures.append("%s: %d particles on different sides of a cut than serially" % (name, crossed))
        if not dpos <= ABS_POSITION:
            failures.append("%s: particle positions differ by %.2e m" % (name, dpos))
        if not dvel <= REL_VELOCITY:
            failures.append("%s: particle velocities differ by %.2e relative" % (name, dvel))
    for field in ("U", "p", "gasFraction", "phi"):
        fa, fb = (foamcase.read_internal_field(os.path.join(c, t, field)) for c in (serial, parallel))
        d = relative(fa - (fa.mean() if field == "p" else 0), fb - (fa.mean() if field == "p" else 0))
        print("  %-16s np1 vs %s at t = %s s: %.2e (allowed %.0e)" % (field, name, t, d, REL_FIELDS))
        if not d <= REL_FIELDS:
            failures.append("%s: %s differs by %.2e from the serial run" % (name, field, d))
    for col in ("pressureDrop", "kineticEnergy", "bedHeight", "gasFraction_45mm"):
        d = relative(beds[0][col], beds[1][col])
        print("  %-16s np1 vs %s (bed.csv): %.2e (allowed %.0e)" % (col, name, d, REL_FIELDS))
        if not d <= REL_FIELDS:
            failures.append("%s: bed.csv %s differs by %.2e" % (name, col, d))
    return failures


def main():
    run_script, work = sys.argv[1:3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    foamcase.mpi_environment()
    failures = []

    base = os.path.join(work, "run-np2")
    p = run([run_script, "--collisions", "hertz", "--np", "2", "--time", repr(T), "--write-interval", repr(T),
             "--out", base, "--no-post"], expect_ok=False)
    log = open(os.path.join(base, "log.lecosimFoam")).read() if os.path.exists(os.path.join(base, "log.lecosimFoam")) else ""
    ok = p.returncode == 0 and "LIGGGHTS and the coupler on every rank, in the gas's 2 slabs of rows" in log
    print("%-4s cases/wachem2001/run --np 2 --collisions hertz: particles on both ranks" % ("ok" if ok else "FAIL"))
    if not ok:
        print(p.stdout[-2000:])
        return foamcase.finish(["the run script's --np 2 Hertz run did not couple on every rank"], "")

    serial = os.path.join(work, "np1")
    fresh_copy(base, serial)
    run(["blockMesh"], cwd=serial, log="log.blockMesh")
    set_solver(serial, "sparseCholesky")
    solve(serial, 1)
    smemory = re.findall(r"peak memory \(resident\): ([0-9.]+) MB", open(os.path.join(serial, "log.lecosimFoam")).read())
    print("peak resident memory on one rank: %s MB" % (smemory[-1] if smemory else "?"))
    t = foamcase.latest_time(serial)
    if abs(float(t) - T) > 1e-12:
        failures.append("np1: latest time %s, not %g" % (t, T))
    for cuts in CUTS:
        failures += compare(base, serial, os.path.join(work, "np%d" % (len(cuts) + 1)), cuts, t)

    # A decomposition the coupling cannot follow
    columns = os.path.join(work, "columns")
    fresh_copy(base, columns)
    run(["blockMesh"], cwd=columns, log="log.blockMesh")
    set_solver(columns, "PCG")
    decompose(columns, 2, "method simple;\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n")
    p = solve(columns, 2, expect_ok=False)
    wanted = "particleDecomposition slabs needs the gas decomposed into slabs of whole rows"
    ok = p.returncode != 0 and wanted in p.stdout and "n (1 2 1)" in p.stdout
    print("%-4s columns (simple n (2 1 1)) refused: %s" % ("ok" if ok else "FAIL", wanted))
    if not ok:
        failures.append("the decomposition into columns was not refused with '%s ... n (1 2 1)'" % wanted)

    # fix hardsphere/louge without parallel ghosts is serial: --particle-decomposition master runs it on
    # the master; with slabs on two ranks it refuses, and the solver's log says what to set
    hard = os.path.join(work, "hardsphere-np2")
    p = run([run_script, "--collisions", "hardsphere", "--np", "2", "--particle-decomposition", "master", "--time",
             repr(2 * DT), "--write-interval", repr(2 * DT), "--out", hard, "--no-post"], expect_ok=False)
    log = open(os.path.join(hard, "log.lecosimFoam")).read() if os.path.exists(os.path.join(hard, "log.lecosimFoam")) else ""
    ok = p.returncode == 0 and "LIGGGHTS and the coupler on the master, the gas on 2 ranks" in log
    print("%-4s cases/wachem2001/run --np 2 --collisions hardsphere --particle-decomposition master: LIGGGHTS on the "
          "master" % ("ok" if ok else "FAIL"))
    if not ok:
        failures.append("the run script's hard-sphere run on two ranks did not run LIGGGHTS on the master")
    slabs = os.path.join(work, "hardsphere-slabs")
    fresh_copy(hard, slabs)
    path = os.path.join(slabs, "constant", "couplingProperties")
    text = open(path).read()
    open(path, "w").write(re.sub(r"\n\s*particleDecomposition\s+master;[^\n]*", "\n", text))
    run(["blockMesh"], cwd=slabs, log="log.blockMesh")
    decompose(slabs, 2, "method simple;\nsimpleCoeffs { n (1 2 1); delta 0.001; }\n")
    p = solve(slabs, 2, expect_ok=False)
    fix = "Fix hardsphere/louge runs on one MPI process only (this run has 2)"
    liggghts = open(os.path.join(slabs, "log.liggghts"), errors="replace").read() if os.path.exists(os.path.join(slabs, "log.liggghts")) else ""
    ok = p.returncode != 0 and fix in liggghts and "without it use particleDecomposition master" in p.stdout
    print("%-4s hard spheres with particleDecomposition slabs on two ranks refused: %s" % ("ok" if ok else "FAIL", fix))
    if not ok:
        failures.append("hard spheres on two ranks were not refused with '%s' (log.liggghts) and the solver's hint" % fix)
    return foamcase.finish(failures, "one rank, two and three with the particles on every rank agree; no particle lost")


if __name__ == "__main__":
    sys.exit(main())
