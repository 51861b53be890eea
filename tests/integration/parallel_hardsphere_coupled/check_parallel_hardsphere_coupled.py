#!/usr/bin/env python3
"""The hard-sphere fix on every rank of a coupled run (issue 18): the paper's settled bed (3110 spheres,
cases/wachem2001/beds/settled-N3110-seed2001.data, strategy A, U = 0.9 m/s) for T = 0.01 s (100 gas
steps) with `cases/wachem2001/run --np 2` (particleDecomposition slabs, fix hardsphere/louge
parallel ghosts: the first, non-iterated stage of docs/parallel_collisions.md, not exact) and the
same run serially (--np 1). The two runs are not the same trajectories (a collision across the
subdomain boundary computed on both sides can disagree, and the bed is chaotic), so they are
compared through what each must satisfy. Checks:

* the run script's parallel path: log "LIGGGHTS and the coupler on every rank", the fix line with
  `parallel ghosts`, run.json particle_decomposition slabs and its cross_boundary_collisions;
* exact: the last dump (t = T, LIGGGHTS' dump gathered over the ranks) holds each ID 1..3110 once,
  every centre inside the box; every bed.csv row counts 3110; the fix's particles found behind a
  wall (output 9, cumulative, post/collisions.txt) stay 0;
* the vertical momentum of the bed over the run: the gas's pressure drop across the bed on the
  column's cross-section A, integrated over the run (bed.csv, every 10 steps), less the weight's
  impulse W T, must equal the particles' momentum at T (they start at rest):
  B = int dp A dt - W T - sum m v_y(T). B is not zero in either run: the test does not see the
  5 mm below the lower pressure tap, the floor's impulse, the gas's own momentum and the 1 kHz
  quadrature. The serial run measures that part of the balance, |B_serial|. The parallel run has
  unmeasured parts of the same kind and size, and the parallel fix adds the momentum its
  mismatched cross-boundary collisions did not conserve (output 31, y, cumulative: J_y). Allowed:
  |B_parallel - B_serial| <= |B_serial| + |J_y|;
* the collisions across the subdomain boundary (post/boundary_collisions.txt, every step): printed
  (per step, one-sided, disagreeing); every count finite and >= 0, the mismatched of a step never
  more than its cross-boundary collisions (a mismatch is a cross-boundary collision), and the
  cumulative columns the sums of the per-step ones. The first stage is not exact in a dense bed
  (docs/parallel_collisions.md): the test bounds the count by these identities, not by a rate.

usage: check_parallel_hardsphere_coupled.py RUN_SCRIPT WORKDIR
"""
import json
import os
import re
import shutil
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "pylib"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "cases", "wachem2001", "post"))
import bedstats  # noqa: E402
import foamcase  # noqa: E402

PARTICLES = 3110
DT = 1e-4
T = 0.01          # also the dump interval: the dump at T is the last
G = 9.81


def run_case(run_script, case, np_):
    args = [run_script, "--np", str(np_), "--time", repr(T), "--write-interval", repr(T), "--dump-interval", repr(T),
            "--out", case, "--no-post"] + (["--particle-decomposition", "slabs"] if np_ > 1 else [])
    return foamcase.run_captured(args, expect_ok=False)


def last_dump(case):
    dumps = bedstats.particle_dumps(case)
    return dumps[-1] if dumps else (None, None)


def momentum_balance(case, record):
    """B = int dp A dt - W T - sum m v_y(T) [N s], with its terms; and the particles at T."""
    bed = np.genfromtxt(os.path.join(case, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)
    area = record["width"] * (record["depth"] if record["dimension"] == 3 else record["diameter"])
    t, dp = np.atleast_1d(bed["time"]), np.atleast_1d(bed["pressureDrop"])
    # each sample stands for the interval of sampleInterval ending at it (the first starts at 0)
    widths = np.diff(np.concatenate([[0.0], t]))
    impulse_gas = float(np.sum(dp * widths)) * area
    weight = record["bed_mass"] * G
    step, path = last_dump(case)
    frame = bedstats.read_particle_vtk(path)
    momentum = record["particle_mass"] * float(np.sum(frame["v"][:, 1])) if "v" in frame else \
        record["particle_mass"] * float(np.sum(frame["vy"]))
    return {"B": impulse_gas - weight * T - momentum, "gas": impulse_gas, "weight": weight * T,
            "particles": momentum, "dp_over_weight": float(np.mean(dp)) * area / weight, "bed": bed,
            "frame": frame, "step": step, "end": float(t[-1]) if t.size else 0.0}


def check_particles(name, case, record, result, failures):
    frame = result["frame"]
    ids = np.sort(frame["id"].astype(int)) if "id" in frame else np.array([])
    x = frame["points"]
    height = record["height"]
    inside = np.all((x[:, 0] >= 0) & (x[:, 0] <= record["width"]) & (x[:, 1] >= 0) & (x[:, 1] <= height))
    ok = ids.size == PARTICLES and np.array_equal(ids, np.arange(1, PARTICLES + 1)) and inside
    print("%-4s %s: the dump of step %s holds each ID 1..%d once (%d rows), all centres inside the box: %s"
          % ("ok" if ok else "FAIL", name, result["step"], PARTICLES, ids.size, bool(inside)))
    if not ok:
        failures.append("%s: the last dump does not hold each ID once inside the box" % name)
    counts = set(np.atleast_1d(result["bed"]["particles"]).astype(int))
    if counts != {PARTICLES}:
        failures.append("%s: bed.csv particle counts %s" % (name, sorted(counts)))
    stats = np.loadtxt(os.path.join(case, "post", "collisions.txt"), comments="#", ndmin=2)
    behind = float(stats[-1, 4]) if stats.size else float("nan")
    print("%-4s %s: particles found behind a wall (fix output 9): %g" % ("ok" if behind == 0 else "FAIL", name, behind))
    if behind != 0:
        failures.append("%s: %g particles found behind a wall" % (name, behind))
    if abs(result["end"] - T) > 1e-9:
        failures.append("%s: bed.csv ends at %g s, not %g s" % (name, result["end"], T))


def check_boundary(case, failures):
    """The per-step counts of post/boundary_collisions.txt; J_y, the cumulative y momentum imbalance."""
    path = os.path.join(case, "post", "boundary_collisions.txt")
    if not os.path.exists(path):
        failures.append("np2: no %s" % path)
        return 0.0
    rows = np.loadtxt(path, comments="#", ndmin=2)
    rows = rows[rows[:, 0] > 0]
    cross, one_sided, disagreeing = rows[:, 1], rows[:, 2], rows[:, 3]
    mismatched = one_sided + disagreeing
    finite = bool(np.all(np.isfinite(rows)))
    identities = (finite and np.all(rows[:, 1:4] >= 0) and np.all(mismatched <= cross)
                  and np.allclose(np.cumsum(cross), rows[:, 6]) and np.allclose(np.cumsum(mismatched), rows[:, 7]))
    print("%-4s np2: collisions across the subdomain boundary over %d steps: %d (%.1f per step, at most %d in a step), "
          "%d one-sided and %d disagreeing (%.1f mismatched per step, %.1f %%); momentum the mismatches did not "
          "conserve (x, y) %.3e, %.3e N s, energy %.3e J"
          % ("ok" if identities else "FAIL", rows.shape[0], cross.sum(), cross.mean(), cross.max(), one_sided.sum(),
             disagreeing.sum(), mismatched.mean(), 100 * mismatched.sum() / max(cross.sum(), 1),
             rows[-1, 8], rows[-1, 9], rows[-1, 11]))
    if not identities:
        failures.append("np2: the cross-boundary counts are not finite, non-negative, mismatched <= cross-boundary "
                        "per step, cumulative = sum of per step")
    if rows.shape[0] != int(round(T / DT)):
        failures.append("np2: %d rows of boundary statistics for %d steps" % (rows.shape[0], int(round(T / DT))))
    return float(rows[-1, 9])


def main():
    run_script, work = sys.argv[1:3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    foamcase.mpi_environment()
    failures = []
    cases = {n: os.path.join(work, "np%d" % n) for n in (1, 2)}
    for n, case in cases.items():
        p = run_case(run_script, case, n)
        if p.returncode != 0:
            print(p.stdout[-3000:])
            return foamcase.finish(["the --np %d run failed" % n], "")

    # the run script's parallel path
    par = cases[2]
    log = open(os.path.join(par, "log.lecosimFoam")).read()
    fix = open(os.path.join(par, "in.collisions.hardsphere")).read()
    record = json.load(open(os.path.join(par, "run.json")))
    held = {int(r): int(k) for r, k in re.findall(r"\[(\d)\] Particles of rows \[\d+, \d+\): (\d+),", log)}
    ok = ("LIGGGHTS and the coupler on every rank, in the gas's 2 slabs of rows" in log
          and re.search(r"^fix\s+integr all hardsphere/louge .* parallel ghosts", fix, re.M) is not None
          and record.get("particle_decomposition") == "slabs" and "cross_boundary_collisions" in record
          and sorted(held) == [0, 1] and sum(held.values()) == PARTICLES and min(held.values()) > 0)
    print("%-4s cases/wachem2001/run --np 2: the hard-sphere fix with parallel ghosts on both ranks, particles per "
          "rank at the start %s, ghost cutoff %s m" % ("ok" if ok else "FAIL", [held.get(r) for r in (0, 1)],
                                                       record.get("ghost_cutoff")))
    if not ok:
        failures.append("the run script's --np 2 run did not run the hard-sphere fix on both ranks")

    results = {}
    for n, case in cases.items():
        rec = json.load(open(os.path.join(case, "run.json")))
        results[n] = momentum_balance(case, rec)
        check_particles("np%d" % n, case, rec, results[n], failures)
    j_y = check_boundary(par, failures)

    s, p = results[1], results[2]
    allowed = abs(s["B"]) + abs(j_y)
    ok = abs(p["B"] - s["B"]) <= allowed
    for n, r in results.items():
        print("     np%d: int dp A dt %.4e, W T %.4e, particles' momentum at T %.4e N s: B = %.3e N s (%.2f %% of W T); "
              "mean dp A / W %.3f" % (n, r["gas"], r["weight"], r["particles"], r["B"], 100 * r["B"] / r["weight"],
                                     r["dp_over_weight"]))
    print("%-4s momentum balance: |B_np2 - B_np1| = %.3e N s, allowed |B_np1| + |J_y| = %.3e + %.3e N s"
          % ("ok" if ok else "FAIL", abs(p["B"] - s["B"]), abs(s["B"]), abs(j_y)))
    if not ok:
        failures.append("the momentum balance of the run on two ranks differs from the serial one by %.3e N s, "
                        "more than %.3e" % (abs(p["B"] - s["B"]), allowed))
    return foamcase.finish(failures, "the hard-sphere fix on two ranks: every particle once, none escaped, the bed's "
                                     "momentum balance within the serial run's")


if __name__ == "__main__":
    sys.exit(main())
