#!/usr/bin/env python3
"""A short coupled run of the 3D column (cases/wachem2001/run --strategy 3D), through the run script a
user runs, with a smaller bed of the same column (the any-bed options: --particles) so that it stays
short (from loose rows, which fall and fluidize). Checks, with values derived here:

* no particle lost: every row of bed.csv counts all the particles;
* none escaped: fix hardsphere/louge's cumulative count of particles found behind a wall (output 9,
  column 5 of post/collisions.txt) stays 0;
* no NaN or inf in bed.csv;
* in the fluidized state the pressure drop carries the bed's weight on the distributor area,
  N m_p g / (W D) (532 Pa for the 17,562 spheres of the real column), by the column's momentum
  balance over each BLOCK-second block after the lift-off (AVERAGE_FROM): the block's mean pressure
  drop = the weight of the solids above the tap + the change of the particles' vertical momentum
  over the block per distributor area and block time (a bubbling bed's pressure drop swings with
  its momentum; this removes the swing, which a mean alone over so few cycles could not).
  bed.csv's pressureDrop is measured from the lowest row of cells, at dy / 2 = 5 mm (the
  experiment's lowest tap), so the gas above it carries the solids above 5 mm: that part and the
  momentum are computed here from the particle dumps (each sphere's volume above the tap; the sum
  of m v_y), the weight trapezoid-averaged over each block. The tolerance: three standard errors of
  the blocks' mean residual plus a fixed BIAS (particle friction on the front and back walls, the
  momentum the particles carry across the tap); a fixed bound on the scatter: three standard errors
  above MAX_NOISE of the weight make the check inconclusive, and it fails.
A solver that does not run 3D beds yet (lecosimFoam before the 3D support of the solver) makes the
test report SKIPPED (exit 77) with the solver's message, not pass.

usage: check_coupled_3d.py RUN_SCRIPT WORKDIR
"""
import math
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402

W, D, DP, RHO, G = 0.0898, 0.008, 1.545e-3, 1150.0, 9.81
PARTICLES = 6000          # a third of the real column's 17,562: a bed about 30 mm deep
# m/s: this shallow bed (a third of the column's) bubbles vigorously at 1.2 m/s within the run
U = 1.2
END, AVERAGE_FROM, BLOCK = 0.8, 0.3, 0.1   # s: about 1.5 bubble cycles averaged
BIAS, MAX_NOISE = 0.05, 0.25
SKIP = 77
NOT_3D = ("a 3D bed more than one", "needs a uniform Cartesian 2D mesh", "dimension 3")


def tap_weight_and_momentum(case, full_weight, run_script):
    """{dump time: (weight per distributor area of the solids above the lowest cell row's centre [Pa],
    the particles' vertical momentum [N s])}, and the tap's height, from the particle dumps."""
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(run_script)), "post"))
    import bedstats  # noqa: E402
    run = bedstats.read_run_json(case)
    tap = 0.5 * run["height"] / run["cells_y"]
    r = DP / 2
    m_p = RHO * math.pi * DP ** 3 / 6
    out = {}
    for step, path in bedstats.particle_dumps(case):
        dump = bedstats.read_particle_vtk(path)
        u = np.clip(tap - (dump["points"][:, 1] - r), 0.0, 2 * r)
        below = np.pi * u * u * (3 * r - u) / 3 / (np.pi * DP ** 3 / 6)
        out[round(step * run["particle_dt"], 9)] = ((1.0 - below.mean()) * full_weight, m_p * dump["v"][:, 1].sum())
    return out, tap


def block_residuals(bed, dumps):
    """Per BLOCK-second block from AVERAGE_FROM to END: mean pressure drop - the trapezoid mean of the
    weight above the tap - the particles' momentum change / (W D block time), with the block's
    mean weight above the tap."""
    edges = [round(AVERAGE_FROM + k * BLOCK, 9) for k in range(int(round((END - AVERAGE_FROM) / BLOCK)) + 1)]
    missing = [t for t in edges if t not in dumps]
    if missing:
        raise SystemExit("FAILED: no particle dump at t = %s s (the blocks' ends)" % missing)
    residuals, weights = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        sel = (bed["time"] > a + 1e-9) & (bed["time"] <= b + 1e-9)
        ts = sorted(t for t in dumps if a - 1e-9 <= t <= b + 1e-9)
        weight = np.trapz([dumps[t][0] for t in ts], ts) / (b - a)
        momentum_rate = (dumps[b][1] - dumps[a][1]) / (b - a) / (W * D)
        residuals.append(bed["pressureDrop"][sel].mean() - weight - momentum_rate)
        weights.append(weight)
    return np.array(residuals), float(np.mean(weights))


def main():
    run_script, work = sys.argv[1:3]
    case = os.path.join(work, "coupled_3d")
    shutil.rmtree(case, ignore_errors=True)
    cmd = [run_script, "--strategy", "3D", "--U", str(U), "--time", repr(END), "--particles", str(PARTICLES),
           "--bed", "loose", "--out", case, "--no-post"]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, errors="replace")
    print(p.stdout[-2500:])
    if p.returncode != 0:
        log = open(os.path.join(case, "log.lecosimFoam"), errors="replace").read() if os.path.exists(
            os.path.join(case, "log.lecosimFoam")) else ""
        if any(m in log for m in NOT_3D):
            print("SKIPPED: this build's lecosimFoam does not run 3D beds yet")
            return SKIP
        return foamcase.finish(["%s exited with %d" % (" ".join(cmd), p.returncode)], "")
    failures = []
    bed = np.genfromtxt(os.path.join(case, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)
    for name in bed.dtype.names:
        if not np.all(np.isfinite(bed[name])):
            failures.append("bed.csv column %s has non-finite values" % name)
    counts = set(int(n) for n in bed["particles"])
    print("particles in bed.csv: %s (of %d)" % (sorted(counts), PARTICLES))
    if counts != {PARTICLES}:
        failures.append("particle count %s != %d" % (sorted(counts), PARTICLES))
    stats = np.loadtxt(os.path.join(case, "post", "collisions.txt"), comments="#", ndmin=2)
    print("hard-sphere fix: %.0f collisions per step (mean), escapes at most %d" % (stats[:, 1].mean(), stats[:, 4].max()))
    if stats[:, 4].max() != 0:
        failures.append("%d particles found behind a wall" % stats[:, 4].max())

    full_weight = PARTICLES * RHO * math.pi * DP ** 3 / 6 * G / (W * D)
    dumps, tap = tap_weight_and_momentum(case, full_weight, run_script)
    residuals, weight = block_residuals(bed, dumps)
    print("N m_p g / (W D) = %.1f Pa (%.0f Pa for the 17,562 spheres); above the %.1f mm tap on average %.1f Pa"
          % (full_weight, full_weight * 17562 / PARTICLES, 1e3 * tap, weight))
    late = bed["time"] >= AVERAGE_FROM
    stderr = residuals.std(ddof=1) / math.sqrt(len(residuals))
    tolerance = 3 * stderr + BIAS * weight
    print("pressure drop over %.2f-%.2f s: %.1f Pa; per %.2f s block, pressure drop - weight above the tap - momentum "
          "change per area and time: %s Pa, mean %.1f Pa (standard error %.1f Pa); tolerance 3 x %.1f + %.0f %% = %.1f Pa"
          % (AVERAGE_FROM, END, bed["pressureDrop"][late].mean(), BLOCK, " ".join("%.1f" % r for r in residuals),
             residuals.mean(), stderr, stderr, 100 * BIAS, tolerance))
    if 3 * stderr > MAX_NOISE * weight:
        failures.append("inconclusive: three standard errors %.1f Pa exceed %.0f %% of the weight" % (3 * stderr, 100 * MAX_NOISE))
    if abs(residuals.mean()) > tolerance:
        failures.append("the pressure drop differs from the weight above the tap plus the momentum change by %.1f Pa, "
                        "more than %.1f Pa" % (residuals.mean(), tolerance))
    return foamcase.finish(failures, "3D coupled run: no particle lost or escaped, finite, the bed's weight carried")


if __name__ == "__main__":
    sys.exit(main())
