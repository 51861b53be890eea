#!/usr/bin/env python3
"""fix hardsphere/louge on 2 and 3 MPI processes (keyword parallel ghosts, the first, non-iterated
stage of docs/parallel_collisions.md) against the serial fix, LIGGGHTS alone (lecosim-liggghts).

elastic: elastic frictionless spheres (e = 1, mu = 0, no force) in a periodic box (in.periodic_spheres,
  1000 spheres, solid fraction 0.155, STEPS steps), serial and in slabs along x on 2 and 3 processes.
  What the scheme guarantees, computed here from the run's own outputs:
  * serial: kinetic energy and momentum constant to round-off (REL_ROUNDOFF);
  * parallel: every collision a process executes conserves the energy and momentum of its pair
    (owned-owned) or gives its owned atom the change it computes (owned-ghost): the change of the
    total kinetic energy and momentum over the run equals the sum of the changes the owned atoms
    received in cross-boundary collisions (the fix's outputs 31-33), to round-off. When both sides
    of every cross-boundary collision agree these sums vanish; what is left is the scheme's error,
    printed with the mismatch counts (outputs 23-29) and the energy against the serial run;
  * enough cross-boundary collisions to mean something (MIN_BOUNDARY).
haff: the same box with e = 0.9 (homogeneous cooling): the granular temperature T = 2 KE / (3 N m)
  follows Haff's law, T^(-1/2) linear in time with the slope (1 - e^2) (2/3) n g0 d^2 sqrt(pi)
  (Enskog's collision frequency 4 n g0 d^2 sqrt(pi T), g0 Carnahan-Starling; independent of T0).
  Fitted over STEPS_HAFF steps: each serial seed within REL_HAFF of the theory; the slope on 2 and 3
  processes (narrow ghost cutoff, the scheme's largest error) within the serial seeds' scatter
  (their mean +- 3 standard deviations).
closed_box: fast particles (about 5 m/s, ~1.5 mm a step, d = 2 mm) in a box with walls on every
  face, gravity, e = 0.9, mu = 0.3 (in.fast_closed_box), serial and on 2 and 3 processes: the atom
  count never changes (thermo_modify lost error), the last dump holds every ID 1..N once (none lost,
  none duplicated across migration) and every sphere inside the box (none escaped), the fix's
  escape count 0.

usage: check_parallel_hardsphere.py {elastic|haff|closed_box} LIGGGHTS_EXE INPUT_DIR WORKDIR
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "pylib"))
import foamcase  # noqa: E402  (mpi_environment: mpirun as root, local transports)

REL_ROUNDOFF = 1e-10   # a sum of ~1e5 collisions' round-off (1e-16 each) stays far below it
MIN_BOUNDARY = 1000    # cross-boundary collisions over the run on each decomposition
STEPS_ELASTIC = 500
STEPS_BOX = 300
BOX = 0.03             # m, both inputs
N_BOX = 1000          # 10^3 lattice sites of in.fast_closed_box
# the ghost cutoff: the narrowest the fix accepts (2 r + skin + 2 v_max dt = 3.1 mm, rounded up),
# and one that holds a second ring of partners (two diameters more)
CUTOFF_NARROW, CUTOFF_WIDE = "0.004", "0.008"
RUNS_ELASTIC = ((1, "serial", CUTOFF_NARROW), (2, "ghosts", CUTOFF_NARROW), (2, "ghosts", CUTOFF_WIDE),
                (3, "ghosts", CUTOFF_NARROW), (3, "ghosts", CUTOFF_WIDE))
SEED = 1  # the phase of the velocity hash
STEPS_HAFF = 400       # 0.04 s: T falls to ~1/9 of T0
HAFF_SEEDS = (1, 2, 3, 4)
REL_HAFF = 0.08        # Enskog's theory at solid fraction 0.155 with molecular chaos: a few per cent
N_GAS, D, RHO = 1000, 0.002, 1150.0


def run(exe, inp, workdir, np_, mode, steps, extra=(), seed=SEED):
    os.makedirs(workdir, exist_ok=True)
    cmd = ([] if np_ == 1 else ["mpirun", "--oversubscribe", "--mca", "mpi_yield_when_idle", "1", "-np", str(np_)])
    cmd += [exe, "-log", "none", "-in", inp, "-var", "np", str(np_), "-var", "mode", mode,
            "-var", "seed", str(seed), "-var", "steps", str(steps)]
    for k, v in extra:
        cmd += ["-var", k, v]
    p = subprocess.run(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    if p.returncode != 0:
        sys.stdout.write(p.stdout[-4000:])
        raise SystemExit("FAIL: %s exited with %d" % (" ".join(cmd), p.returncode))
    return p.stdout


def thermo(out):
    """The thermo table of the last run command: a list of dicts by column name."""
    lines = out.splitlines()
    start = max(i for i, l in enumerate(lines) if l.split()[:2] == ["Step", "Atoms"])
    names = lines[start].split()
    rows = []
    for l in lines[start + 1:]:
        f = l.split()
        if len(f) != len(names):
            break
        try:
            rows.append(dict(zip(names, map(float, f))))
        except ValueError:
            break
    return rows


def elastic(exe, indir, work):
    inp = os.path.join(indir, "in.periodic_spheres")
    failures = []
    serial_ke = None
    mismatches = {}
    for np_, mode, cutoff in RUNS_ELASTIC:
        rows = thermo(run(exe, inp, os.path.join(work, "elastic-np%d-%s" % (np_, cutoff)), np_, mode, STEPS_ELASTIC,
                          extra=[("cutoff", cutoff), ("e", "1.0")]))
        first, last = rows[0], rows[-1]
        ke0, ke1 = first["ke"], last["ke"]
        p_scale = first["psum[4]"]  # sum m |v|
        dke = ke1 - ke0
        dp = [last["psum[%d]" % k] - first["psum[%d]" % k] for k in (1, 2, 3)]
        e_imb = last["hs[33]"]
        p_imb = [last["hs[%d]" % k] for k in (30, 31, 32)]
        boundary = last["hs[28]"]
        mismatched = last["hs[29]"]
        steps = last["Step"] - first["Step"]
        if mode == "serial":
            serial_ke = ke1
            ok = abs(dke) <= REL_ROUNDOFF * ke0 and all(abs(d) <= REL_ROUNDOFF * p_scale for d in dp) and boundary == 0
            print("%-4s serial: dKE/KE0 = %.2e, |dP|/sum m|v| = %.2e (round-off: <= %g)"
                  % ("ok" if ok else "FAIL", dke / ke0, max(abs(d) for d in dp) / p_scale, REL_ROUNDOFF))
            if not ok:
                failures.append("serial run does not conserve energy and momentum to round-off")
            continue
        ok_e = abs(dke - e_imb) <= REL_ROUNDOFF * ke0
        ok_p = all(abs(d - i) <= REL_ROUNDOFF * p_scale for d, i in zip(dp, p_imb))
        ok_n = boundary >= MIN_BOUNDARY
        mismatches[(np_, cutoff)] = mismatched
        print("%-4s %d ranks, ghost cutoff %s m: dKE/KE0 = %.3e = cross-boundary imbalance %.3e (difference %.1e); "
              "|dP - imbalance|/sum m|v| = %.1e"
              % ("ok" if ok_e and ok_p else "FAIL", np_, cutoff, dke / ke0, e_imb / ke0, (dke - e_imb) / ke0,
                 max(abs(d - i) for d, i in zip(dp, p_imb)) / p_scale))
        print("     %d ranks: %d cross-boundary collisions (%.1f per step), %d mismatched (%.2f%%: one-sided or "
              "disagreeing), momentum imbalance |P_imb|/sum m|v| = %.2e; KE against serial %.3e"
              % (np_, boundary, boundary / steps, mismatched, 100.0 * mismatched / max(boundary, 1),
                 max(abs(i) for i in p_imb) / p_scale, (ke1 - serial_ke) / ke0))
        if not (ok_e and ok_p):
            failures.append("%d ranks: the energy or momentum drift is not what the cross-boundary collisions explain" % np_)
        if not ok_n:
            failures.append("%d ranks: only %d cross-boundary collisions (need %d)" % (np_, boundary, MIN_BOUNDARY))
    # a wider ghost region holds more of each ghost's own partners: fewer ghosts move wrongly
    for np_ in (2, 3):
        narrow, wide = mismatches[(np_, CUTOFF_NARROW)], mismatches[(np_, CUTOFF_WIDE)]
        ok = wide <= narrow
        print("%-4s %d ranks: mismatched with the ghost cutoff %s m: %d, with %s m: %d"
              % ("ok" if ok else "FAIL", np_, CUTOFF_NARROW, narrow, CUTOFF_WIDE, wide))
        if not ok:
            failures.append("%d ranks: more mismatches with the wider ghost region" % np_)
    return failures


def haff(exe, indir, work):
    import math
    inp = os.path.join(indir, "in.periodic_spheres")
    e = 0.9
    mass = math.pi * D ** 3 * RHO / 6
    phi = N_GAS * math.pi * D ** 3 / 6 / BOX ** 3
    g0 = (1 - phi / 2) / (1 - phi) ** 3
    theory = (1 - e * e) * 2.0 / 3.0 * (N_GAS / BOX ** 3) * g0 * D * D * math.sqrt(math.pi)

    def slope(rows):
        t = [r["Step"] * 1e-4 for r in rows]
        y = [(2 * r["ke"] / (3 * N_GAS * mass)) ** -0.5 for r in rows]
        tm, ym = sum(t) / len(t), sum(y) / len(y)
        return sum((a - tm) * (b - ym) for a, b in zip(t, y)) / sum((a - tm) ** 2 for a in t)

    failures = []
    serial = []
    for seed in HAFF_SEEDS:
        rows = thermo(run(exe, inp, os.path.join(work, "haff-np1-seed%d" % seed), 1, "serial", STEPS_HAFF,
                          extra=[("cutoff", CUTOFF_NARROW), ("e", repr(e))], seed=seed))
        s = slope(rows)
        serial.append(s)
        ok = abs(s / theory - 1) <= REL_HAFF
        print("%-4s serial seed %d: d(T^-1/2)/dt = %.3f s/m/s, Enskog-Haff %.3f (ratio %.4f)" % ("ok" if ok else "FAIL", seed, s, theory, s / theory))
        if not ok:
            failures.append("serial seed %d: cooling rate %.3f not within %g of Enskog-Haff %.3f" % (seed, s, REL_HAFF, theory))
    mean = sum(serial) / len(serial)
    std = (sum((s - mean) ** 2 for s in serial) / (len(serial) - 1)) ** 0.5
    for np_ in (2, 3):
        rows = thermo(run(exe, inp, os.path.join(work, "haff-np%d" % np_), np_, "ghosts", STEPS_HAFF,
                          extra=[("cutoff", CUTOFF_NARROW), ("e", repr(e))]))
        s = slope(rows)
        ok = abs(s - mean) <= 3 * std
        print("%-4s %d ranks: d(T^-1/2)/dt = %.3f, serial %.3f +- %.3f (seeds), Enskog-Haff %.3f; %d cross-boundary "
              "collisions, %d mismatched" % ("ok" if ok else "FAIL", np_, s, mean, std, theory, rows[-1]["hs[28]"],
                                             rows[-1]["hs[29]"]))
        if not ok:
            failures.append("%d ranks: cooling rate %.3f outside the serial scatter %.3f +- 3 x %.3f" % (np_, s, mean, std))
    return failures


def closed_box(exe, indir, work):
    inp = os.path.join(indir, "in.fast_closed_box")
    failures = []
    for np_, mode in ((1, "serial"), (2, "ghosts"), (3, "ghosts")):
        wd = os.path.join(work, "box-np%d" % np_)
        out = run(exe, inp, wd, np_, mode, STEPS_BOX, extra=[("dump", "final.dump")])
        rows = thermo(out)
        counts = set(r["Atoms"] for r in rows)
        escapes = rows[-1]["hs[9]"]
        lines = open(os.path.join(wd, "final.dump")).read().splitlines()
        at = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
        atoms = [l.split() for l in lines[at + 1:] if l.strip()]
        ids = sorted(int(a[0]) for a in atoms)
        outside = 0
        for a in atoms:
            x = list(map(float, a[1:4]))
            r = float(a[4])
            outside += any(c - r < -1e-12 or c + r > BOX + 1e-12 for c in x)
        ok = counts == {N_BOX} and ids == list(range(1, N_BOX + 1)) and outside == 0 and escapes == 0
        extra = ""
        if mode == "ghosts":
            extra = "; %d cross-boundary collisions (%.1f per step), %d mismatched" % (
                rows[-1]["hs[28]"], rows[-1]["hs[28]"] / (rows[-1]["Step"] - rows[0]["Step"]), rows[-1]["hs[29]"])
        print("%-4s %d rank(s): atoms %s, IDs 1..%d each once: %s, outside the box %d, escapes %d%s"
              % ("ok" if ok else "FAIL", np_, sorted(counts), N_BOX, ids == list(range(1, N_BOX + 1)), outside,
                 escapes, extra))
        if not ok:
            failures.append("%d rank(s): particles lost, duplicated or escaped" % np_)
    return failures


def main():
    if len(sys.argv) != 5 or sys.argv[1] not in ("elastic", "haff", "closed_box"):
        raise SystemExit(__doc__)
    what, exe, indir, work = sys.argv[1:]
    foamcase.mpi_environment()
    failures = {"elastic": elastic, "haff": haff, "closed_box": closed_box}[what](exe, indir, work)
    if failures:
        print("\n".join("FAIL: " + f for f in failures))
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
