#!/usr/bin/env python3
"""cases/wachem2001/run and settle refuse bad values before anything runs: for each kind of refused
value (a number outside its range, a word not in its list, a bad --case file, and the bed
cross-checks: a zero or negative size, particles that do not fit the column at the packing limit,
a gas cell smaller than a particle, a depth below one particle diameter in 3D, ...), the script
exits non-zero, its message names the option and the value, and says what is valid (the limits
here are computed in this test from the bed's geometry), and nothing was written: no run folder,
no bed file, no case file.

usage: check_case_bad_input.py CASE_DIR WORKDIR     (CASE_DIR: cases/wachem2001)
"""
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402

W, H, D3, DP, RHO = 0.0898, 0.5, 0.008, 1.545e-3, 1150.0
V_P = math.pi * DP ** 3 / 6
# the densest packings the run script allows (spheres in 3D, discs in a plane)
MAX_3D = int(0.64 * W * D3 * H / V_P)
MAX_2D = int(math.pi / (2 * math.sqrt(3)) * W * H / (math.pi * DP ** 2 / 4))
# a 3D bed that fits at the packing limit but not on the loose rows of --bed loose (1.1 d_p apart,
# 2 % of d_p from the walls): one layer more than the column holds
PER_LAYER = (int((W - 1.04 * DP) // (1.1 * DP)) + 1) * (int((D3 - 1.04 * DP) // (1.1 * DP)) + 1)
LOOSE_3D = PER_LAYER * (int((H - 1.04 * DP) // (1.1 * DP)) + 2)
assert LOOSE_3D < MAX_3D


def cases(work):
    bad_json = os.path.join(work, "bad.json")
    with open(bad_json, "w") as f:
        json.dump({"width": 0.05, "widht": 0.06}, f)
    not_json = os.path.join(work, "not.json")
    with open(not_json, "w") as f:
        f.write("{width: 0.05")
    # (arguments, substrings the message must hold): the option, the value, what is valid
    return [
        # a number outside its range: one of each kind of range
        (["--time", "0"], ["--time '0'", "(0, 10000] s"]),
        (["--time", "-1"], ["--time '-1'", "(0, 10000] s"]),
        (["--U", "-0.1"], ["--U '-0.1'", "[0, 30] m/s"]),
        (["--U", "nan"], ["--U 'nan'", "[0, 30] m/s"]),
        (["--dt", "0"], ["--dt '0'", "(0, 0.01] s"]),
        (["--restitution", "1.5"], ["--restitution '1.5'", "[0, 1]"]),
        (["--friction", "-0.3"], ["--friction '-0.3'", "[0, 10]"]),
        (["--wake-acceleration", "0"], ["--wake-acceleration '0'", "(0, 1000] m/s^2"]),
        (["--np", "0"], ["--np '0'", ">= 1"]),
        (["--np", "two"], ["--np 'two'", ">= 1"]),
        (["--cells", "4.5"], ["--cells '4.5'", "[1, 10000]"]),
        (["--particles", "0"], ["--particles '0'", "[1, 100000000]"]),
        (["--seed", "-1"], ["--seed '-1'", "[0, 2147483647]"]),
        (["--stiffness", "0"], ["--stiffness '0'", "(0, 1e+12] Pa"]),
        (["--write-interval", "1e-5"], ["--write-interval 1e-05", ">= 0.0001 s"]),
        (["--time", "5e-5"], ["--time 5e-05", ">= 0.0001 s"]),
        # a word not in its list
        (["--strategy", "D3"], ["--strategy 'D3'", "A, B, C, XuYu, 3D"]),
        (["--collisions", "soft"], ["--collisions 'soft'", "hardsphere, hertz, none"]),
        (["--front-back", "free"], ["--front-back 'free'", "noSlip, slip"]),
        (["--smoothing", "gauss"], ["--smoothing 'gauss'", "none, diffusion"]),
        (["--coupling", "exact"], ["--coupling 'exact'", "conservative, paper"]),
        (["--dimension", "1"], ["--dimension '1'", "2, 3"]),
        (["--preset", "lethe"], ["--preset 'lethe'", "column-3D, paper-2D, paper-C-4080"]),
        # the bed: zero or negative sizes
        (["--width", "0"], ["--width '0'", "(0, 10] m"]),
        (["--diameter", "-1e-3"], ["--diameter '-1e-3'", "(0, 1] m"]),
        (["--density", "0"], ["--density '0'", "(0, 100000] kg/m3"]),
        (["--strategy", "3D", "--depth", "0"], ["--depth '0'", "(0, 10] m"]),
        (["--gas-viscosity", "0"], ["--gas-viscosity '0'", "(0, 10] Pa s"]),
        (["--strategy", "3D", "--mass", "-0.039"], ["--mass '-0.039'", "(0, 10000] kg"]),
        # the bed: particles that do not fit the column at the packing limit (limits computed here)
        (["--strategy", "3D", "--particles", str(MAX_3D + 1)], ["--particles %d" % (MAX_3D + 1), "at most %d" % MAX_3D]),
        (["--particles", str(MAX_2D + 1)], ["--particles %d" % (MAX_2D + 1), "at most %d" % MAX_2D]),
        (["--strategy", "3D", "--mass", "1"], ["--particles %d" % round(1 / (RHO * V_P)), "at most %d" % MAX_3D]),
        (["--diameter", "0.1"], ["--diameter 0.1", "< 0.0898 m"]),
        # a gas cell smaller than a particle
        (["--cells", str(int(W // DP) + 1)], ["--cells %d" % (int(W // DP) + 1), "at most %d" % int(W // DP)]),
        (["--strategy", "3D", "--depth-cells", str(int(D3 // DP) + 1)],
         ["--depth-cells %d" % (int(D3 // DP) + 1), "at most %d" % int(D3 // DP)]),
        # a depth below one particle diameter in 3D; 2D-only and 3D-only options
        (["--strategy", "3D", "--depth", "1e-3"], ["--depth 0.001", "> 0.001545 m"]),
        (["--depth", "0.008"], ["--depth 0.008", "--dimension 3"]),
        (["--front-back", "slip"], ["--front-back slip", "--dimension 3"]),
        (["--strategy", "3D", "--dimension", "2"], ["--strategy 3D", "--dimension 3"]),
        (["--strategy", "B", "--dimension", "3"], ["--strategy B", "the only strategy is 3D"]),
        # other cross-checks
        (["--particles", "10", "--mass", "0.01"], ["--particles 10 and --mass", "give one of them"]),
        (["--width", "0.05"], ["--width 0.05", "--particles or --mass"]),
        (["--np", "51"], ["--np 51", "--np 1 to 50"]),
        (["--collisions", "hertz", "--particle-dt", "3e-5"], ["--particle-dt 3e-05", "--dt / n"]),
        (["--dt", "3e-4"], ["--dt 0.0003", "whole number of gas steps", "0.001 / n"]),
        (["--smoothing-length", "0.003"], ["--smoothing-length 0.003", "--smoothing diffusion"]),
        (["--pressure-solver", "sparseCholesky", "--np", "2"], ["--pressure-solver sparseCholesky", "PCG"]),
        (["--decomposition", "even", "--np", "2", "--collisions", "hertz"], ["--decomposition 'even'", "balanced, equal"]),
        (["--decomposition", "balanced"], ["--decomposition balanced", "--np 1"]),
        (["--decomposition", "balanced", "--np", "2", "--particle-decomposition", "master"],
         ["--decomposition balanced", "--particle-decomposition master", "use equal"]),
        (["--particle-decomposition", "master"], ["--particle-decomposition master", "--np 1"]),
        (["--particle-decomposition", "rank0", "--np", "2"], ["--particle-decomposition 'rank0'", "slabs, master"]),
        (["--seed", "12345"], ["--bed settled", "cases/wachem2001/settle --particles 3110 --seed 12345"]),
        (["--strategy", "3D", "--particles", str(LOOSE_3D), "--bed", "loose"], ["--bed loose", "above the column's 0.5 m"]),
        # a case dictionary
        (["--case", bad_json], ["unknown key 'widht'", "valid:", "width"]),
        (["--case", not_json], ["--case '%s' is not valid JSON" % not_json]),
        (["--case", os.path.join(work, "missing.json")], ["--case '%s'" % os.path.join(work, "missing.json"), "cannot read"]),
    ]


SETTLE_CASES = [
    (["--strategy", "3D", "--depth", "1e-3"], ["--depth 0.001", "> 0.001545 m"]),
    (["--strategy", "3D", "--particles", str(MAX_3D + 1)], ["--particles %d" % (MAX_3D + 1), "at most %d" % MAX_3D]),
    (["--time", "0"], ["--time '0'", "(0, 100] s"]),
    (["--spacing", "1"], ["--spacing '1'", "[1.05, 10]"]),
    (["--collisions", "none"], ["--collisions 'none'", "hardsphere, hertz"]),
]


def listing(folder):
    """The files under the case folder, but not under its runs/: that is where a user's runs and
    campaigns write (possibly while this test runs); every command here gets --out in the test's
    work folder, and that it is not created is checked per command."""
    out = set()
    runs = os.path.join(folder, "runs")
    for root, dirs, files in os.walk(folder):
        if root == folder and "runs" in dirs:
            dirs.remove("runs")
        out |= {os.path.join(root, f) for f in files if "__pycache__" not in root and not root.startswith(runs + os.sep)}
    return out


def main():
    case_dir, work = sys.argv[1:3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    before = listing(case_dir)
    failures = []
    checked = 0
    for script, table in (("run", cases(work)), ("settle", SETTLE_CASES)):
        for args, wanted in table:
            out = os.path.join(work, "out")
            extra = ["--out", out] + (["--no-post"] if script == "run" else [])
            if script == "settle":
                extra = ["--out", os.path.join(out, "bed.data")]
            p = subprocess.run([os.path.join(case_dir, script)] + args + extra, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, universal_newlines=True)
            last = p.stdout.strip().splitlines()[-1] if p.stdout.strip() else ""
            missing = [w for w in wanted if w not in p.stdout]
            ok = p.returncode != 0 and not missing and "Traceback" not in p.stdout and not os.path.exists(out)
            checked += 1
            print("%-4s %s %s\n     %s" % ("ok" if ok else "FAIL", script, " ".join(args), last[:300]))
            if p.returncode == 0:
                failures.append("%s %s was accepted" % (script, " ".join(args)))
            elif missing:
                failures.append("%s %s: the message lacks %s" % (script, " ".join(args), missing))
            if "Traceback" in p.stdout:
                failures.append("%s %s: a Python traceback instead of a message" % (script, " ".join(args)))
            if os.path.exists(out):
                failures.append("%s %s wrote %s" % (script, " ".join(args), out))
                shutil.rmtree(out, ignore_errors=True)
    written = listing(case_dir) - before
    if written:
        failures.append("files written in %s: %s" % (case_dir, sorted(written)[:5]))
    print("%d refusals checked" % checked)
    return foamcase.finish(failures, "every bad value refused with its option and valid range; nothing written")


if __name__ == "__main__":
    sys.exit(main())
