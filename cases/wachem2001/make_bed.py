#!/usr/bin/env python3
"""Writes the initial particle bed of the wachem2001 case as a LIGGGHTS data file (read_data).

The particles start on loose rows above the distributor, with a seeded random jitter, and settle
under gravity in the first tenths of a second of the run. Every particle lies inside the column
with a clearance of 2 % of its diameter from the walls, and no two overlap.

usage: make_bed.py --count N --diameter D --density RHO --width W --height H --depth Z --seed S OUT
"""
import argparse
import math
import random
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, required=True)
    ap.add_argument("--diameter", type=float, default=1.545e-3)
    ap.add_argument("--density", type=float, default=1150.0)
    ap.add_argument("--width", type=float, default=0.0898)
    ap.add_argument("--height", type=float, default=0.5)
    ap.add_argument("--depth", type=float, default=1.6e-3, help="LIGGGHTS box depth in z (periodic, 2D)")
    ap.add_argument("--seed", type=int, default=2001)
    ap.add_argument("out")
    a = ap.parse_args()
    d = a.diameter
    if a.count < 1:
        sys.exit("make_bed.py: --count must be >= 1, got %d" % a.count)
    spacing = 1.1 * d
    clearance = 0.02 * d
    per_row = int((a.width - d - 2 * clearance) // spacing) + 1
    rows = math.ceil(a.count / per_row)
    top = clearance + d / 2 + (rows - 1) * spacing + d / 2
    if top > a.height:
        sys.exit("make_bed.py: %d particles need %.3f m of column, more than its height %.3f m" % (a.count, top, a.height))
    rng = random.Random(a.seed)
    jitter = 0.45 * (spacing - d)  # keeps neighbours apart: |dx| <= spacing - d - 2*jitter... > 0
    atoms = []
    for k in range(a.count):
        row, col = divmod(k, per_row)
        x = clearance + d / 2 + col * spacing + rng.uniform(-jitter, jitter)
        x = min(max(x, clearance + d / 2), a.width - clearance - d / 2)
        y = clearance + d / 2 + row * spacing
        atoms.append((k + 1, x, y))
    with open(a.out, "w") as f:
        f.write("LIGGGHTS data file: %d particles of the wachem2001 bed, seed %d (make_bed.py)\n\n" % (a.count, a.seed))
        f.write("%d atoms\n1 atom types\n\n" % a.count)
        f.write("0 %.9g xlo xhi\n0 %.9g ylo yhi\n%.9g %.9g zlo zhi\n\n" % (a.width, a.height, -a.depth / 2, a.depth / 2))
        f.write("Atoms\n\n")
        for i, x, y in atoms:
            # atom_style granular: atom-ID atom-type diameter density x y z
            f.write("%d 1 %.9g %.9g %.9g %.9g 0\n" % (i, d, a.density, x, y))
    print("make_bed.py: %d particles in %d rows of %d, bed top at %.4f m -> %s" % (a.count, rows, per_row, top, a.out))


if __name__ == "__main__":
    main()
