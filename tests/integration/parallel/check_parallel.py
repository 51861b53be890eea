#!/usr/bin/env python3
"""A coupled run on two MPI ranks (`cases/wachem2001/run --np 2`) is the serial run, decomposed.

The same short run (600 particles falling from loose rows into the column, hard-sphere
collisions, U = 0.9 m/s) with --np 1 and --np 2, then the --np 2 run stopped at T/2 and continued
on two ranks. Checks, with values derived here:

* no particle lost: every bed.csv row of every run counts all 600 (the master's LIGGGHTS);
* gas continuity on the decomposed mesh: with Xu & Yu's porosity (linear in the solids volume)
  and area weighting the total gas volume is constant while the particles stay inside, so the
  outlet flux (read from the reconstructed phi) equals the superficial inflow U W depth, on one
  rank and on two;
* one rank and two agree: the two runs solve the same equations, but the linear solvers stop at
  a residual tolerance on two ranks (p: PCG to 1e-6, U: 1e-9, system/fvSolution; one rank solves
  p exactly with sparseCholesky), so each step's fields differ by about the tolerance, not by
  round-off. Over the first 10 ms (100 gas steps, before the collisions of the falling bed
  amplify any difference: the bed is chaotic) the pressures, the pressure drop, the kinetic
  energy and the bed height agree to REL_EARLY = 100 steps x 1e-6 = 1e-4, relative;
* a parallel run continues from its written time: the particles from <case>/<T/2>/liggghts.restart
  (the master's file), the gas from the reconstructed and again decomposed fields of T/2. It is
  not bit for bit the uninterrupted parallel run, as a serial continuation is
  (tests/integration/restart): each rank computes the flux through a face between ranks from its
  own side, the two values differ by round-off (1e-12 relative, seen), and reconstructPar keeps
  the owner's, so the continued run starts from fluxes perturbed at round-off, which the bed
  amplifies. So it is held to the bound of the one-rank/two-rank comparison: REL_EARLY over the
  EARLY seconds after T/2;
* the case's time folders hold the reconstructed gas fields (for ParaView and post-processing);
* bad --np values are refused with a message naming the value and what would be valid;
* the gas alone on two ranks (particles off): tests/integration/foam_channel's plane-Poiseuille
  checks (the analytic profile and pressure gradient, outflow = inflow), run by that test's own
  script on its own case, with the solver decomposed onto two ranks by a small wrapper (PCG);
  the serial sparseCholesky pressure solver is refused on two ranks with a message.

usage: check_parallel.py RUN_SCRIPT WORKDIR
"""
import os
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402

U_SUPERFICIAL = 0.9
PARTICLES = 600
T = 0.04
EARLY = 0.010   # [s] compared one rank against two
REL_EARLY = 1e-4
ROWS = 50       # gas cells along the column with the default --cells 9


def run(args, expect_ok=True):
    return foamcase.run_captured(args, expect_ok=expect_ok)


def bed(case):
    return np.genfromtxt(os.path.join(case, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)


def relative_difference(a, b):
    return np.max(np.abs(a - b) / np.maximum(np.maximum(np.abs(a), np.abs(b)), 1e-300))


HERE = os.path.dirname(os.path.abspath(__file__))

# Stands in for the solver in check_channel.py: decomposes the case it runs in onto two ranks,
# runs lecosimFoam -parallel, and reconstructs the fields the check then reads.
CHANNEL_WRAPPER = """#!/bin/sh
set -e
cat > system/decomposeParDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method simple;
simpleCoeffs { n (1 2 1); delta 0.001; }
DICT
decomposePar -force > log.decomposePar 2>&1
mpirun -np 2 %s -parallel
reconstructPar > log.reconstructPar 2>&1
"""


def mpi_environment():
    """foamcase's, with Debian's system Open MPI first on the library path."""
    foamcase.mpi_environment()
    os.environ["LD_LIBRARY_PATH"] = "/usr/lib/openmpi-system" + (":" + os.environ["LD_LIBRARY_PATH"] if os.environ.get("LD_LIBRARY_PATH") else "")


def gas_alone_on_two_ranks(work):
    """foam_channel's analytic checks with the gas solved on two ranks; a list of failures."""
    solver = os.path.join(os.environ["LECOSIM_BUILD"], "bin", "lecosimFoam")
    wrapper = os.path.join(work, "lecosimFoam-np2")
    with open(wrapper, "w") as f:
        f.write(CHANNEL_WRAPPER % solver)
    os.chmod(wrapper, 0o755)
    mpi_environment()
    channel = os.path.join(HERE, "..", "foam_channel")
    p = run([sys.executable, os.path.join(channel, "check_channel.py"), wrapper, os.path.join(channel, "case"),
             os.path.join(work, "channel-np2"), "PCG"], expect_ok=False)
    print("gas alone on two ranks (foam_channel):\n  " + "\n  ".join(p.stdout.strip().splitlines()[-5:]))
    case = os.path.join(work, "channel-np2", "foam_channel-PCG")
    log = os.path.join(case, "log.lecosimFoam")
    if p.returncode != 0:
        return ["the empty column on two ranks fails foam_channel's checks"]
    if not os.path.exists(log) or "Finalising parallel run" not in open(log).read():
        return ["the empty column did not run in parallel"]
    # sparseCholesky factorises one serial mesh: on two ranks it must stop, naming the
    # processor patch and what to use instead
    direct = os.path.join(work, "channel-np2-sparseCholesky")
    foamcase.copy_case(os.path.join(channel, "case"), direct, {"@P_SOLVER@": "sparseCholesky"})
    foamcase.run(["blockMesh"], direct, "log.blockMesh")
    p = foamcase.run_captured([wrapper], cwd=direct, expect_ok=False, env=foamcase.openfoam_env())
    wanted = "cannot take the coupled boundary procBoundary0to1"
    ok = p.returncode != 0 and wanted in p.stdout and "Use solver PCG" in p.stdout
    print("%-4s sparseCholesky on two ranks refused: %s" % ("ok" if ok else "FAIL", wanted))
    return [] if ok else ["sparseCholesky on two ranks was not refused with '%s ... Use solver PCG'" % wanted]


def main():
    run_script, work = sys.argv[1:3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    failures = []

    # Bad input first (refused before anything runs)
    for np_value, pattern in (("0", "--np '0' is not a number of MPI ranks >= 1"),
                              ("two", "--np 'two' is not a number of MPI ranks >= 1"),
                              (str(ROWS + 1), "--np %d: more MPI ranks than the %d rows of gas cells" % (ROWS + 1, ROWS))):
        p = run([run_script, "--np", np_value, "--out", os.path.join(work, "bad"), "--no-post"], expect_ok=False)
        ok = p.returncode != 0 and pattern in p.stdout
        print("%-4s --np %-4s refused: %s" % ("ok" if ok else "FAIL", np_value, p.stdout.strip().splitlines()[-1][:160]))
        if not ok:
            failures.append("--np %s not refused with '%s'" % (np_value, pattern))

    common = ["--U", str(U_SUPERFICIAL), "--particles", str(PARTICLES), "--bed", "loose", "--strategy", "XuYu",
              "--averaging", "areaWeighted", "--collisions", "hardsphere", "--rest-velocity", "0",
              "--time", repr(T), "--write-interval", repr(T / 2), "--no-post"]
    serial, parallel, continued = (os.path.join(work, n) for n in ("np1", "np2", "np2-continued"))
    run([run_script, "--np", "1", "--out", serial] + common)
    # the particles on the master (the serial, exact hard-sphere fix): the gas alone is decomposed
    master = ["--particle-decomposition", "master"]
    run([run_script, "--np", "2", "--out", parallel] + master + common)
    half = "%g" % (T / 2)
    shutil.copytree(parallel, continued)
    for d in [os.path.join(continued, "%g" % T)] + [os.path.join(continued, "processor%d" % i, "%g" % T) for i in (0, 1)]:
        shutil.rmtree(d)
    run([run_script, "--np", "2", "--out", continued, "--continue"] + master + common)

    log = open(os.path.join(parallel, "log.lecosimFoam")).read()
    if "LIGGGHTS and the coupler on the master, the gas on 2 ranks" not in log:
        failures.append("the --np 2 run did not couple on two ranks")
    rows = {c: bed(c) for c in (serial, parallel, continued)}
    for c, r in rows.items():
        if not np.all(r["particles"] == PARTICLES):
            failures.append("%s: particles lost (%s)" % (os.path.basename(c), sorted(set(r["particles"]))))
    print("bed.csv rows: %s" % ", ".join("%s %d" % (os.path.basename(c), r.size) for c, r in rows.items()))
    if len({r.size for r in rows.values()}) != 1:
        failures.append("bed.csv row counts differ")

    # Gas continuity on one and on two ranks, from the case's (reconstructed) time folder
    mesh = os.path.join(serial, "system", "blockMeshDict")
    inflow = U_SUPERFICIAL * foamcase.read_dict_scalar(mesh, "width") * foamcase.read_dict_scalar(mesh, "depth")
    for c in (serial, parallel):
        t = foamcase.latest_time(c)
        if abs(float(t) - T) > 1e-9:
            failures.append("%s: latest time folder %s, not %g (reconstructPar?)" % (os.path.basename(c), t, T))
            continue
        outflow = foamcase.read_patch_field(os.path.join(c, t, "phi"), "outlet").sum()
        eps = foamcase.read_internal_field(os.path.join(c, t, "gasFraction"))
        print("%-4s outlet flux %.9e m3/s, U W depth %.9e m3/s, top-row eps_g %.6f"
              % (os.path.basename(c), outflow, inflow, eps[-9:].mean()))
        if abs(eps[-9:].mean() - 1) > 1e-12:
            failures.append("particles reached the top row; the outlet check needs eps_g = 1 there")
        if abs(outflow - inflow) > 1e-6 * inflow:
            failures.append("%s: outflow %.9e != inflow %.9e m3/s" % (os.path.basename(c), outflow, inflow))
        for name in ("U", "p", "gasFraction"):
            if not np.all(np.isfinite(foamcase.read_internal_field(os.path.join(c, t, name)))):
                failures.append("%s: non-finite %s" % (os.path.basename(c), name))
    if not os.path.exists(os.path.join(parallel, half, "liggghts.restart")):
        failures.append("no %s/liggghts.restart in the parallel case" % half)

    # One rank against two, early
    a, b = rows[serial], rows[parallel]
    if a.size == b.size:
        early = a["time"] <= EARLY + 1e-9
        for col in ("p_5mm", "p_45mm", "pressureDrop", "kineticEnergy", "bedHeight", "gasFraction_45mm"):
            d = relative_difference(a[col][early], b[col][early])
            dl = relative_difference(a[col], b[col])
            print("%-16s np1 vs np2: up to %g s %.2e (allowed %.0e); over the whole run %.2e"
                  % (col, EARLY, d, REL_EARLY, dl))
            if not d <= REL_EARLY:
                failures.append("%s differs by %.2e between --np 1 and --np 2 in the first %g s" % (col, d, EARLY))

    # The continued parallel run against the uninterrupted one
    clog = open(os.path.join(continued, "log.lecosimFoam")).read()
    if "Particles continue from" not in clog or "Gas fraction read from" not in clog:
        failures.append("the continued parallel run did not read the state of t = %s s" % half)
    b, c = rows[parallel], rows[continued]
    if b.size == c.size:
        after = b["time"] > T / 2 + 1e-9
        soon = after & (b["time"] <= T / 2 + EARLY + 1e-9)
        for col in ("p_5mm", "pressureDrop", "kineticEnergy", "bedHeight"):
            d = relative_difference(b[col][soon], c[col][soon])
            dl = relative_difference(b[col][after], c[col][after])
            print("%-16s continued vs uninterrupted (np 2): %g s after T/2 %.2e (allowed %.0e); to T %.2e"
                  % (col, EARLY, d, REL_EARLY, dl))
            if not d <= REL_EARLY:
                failures.append("%s of the continued parallel run differs by %.2e" % (col, d))
    failures += gas_alone_on_two_ranks(work)
    return foamcase.finish(failures, "parallel coupled runs agree with the serial one, conserve mass and particles, and continue")


if __name__ == "__main__":
    sys.exit(main())
