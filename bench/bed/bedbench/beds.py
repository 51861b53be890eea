"""Wider columns of the same bed, for how the cost grows with the particle count: the settled 3D
column (0.0898 m wide) tiled side by side (2x, 4x: the same packing repeated, width x factor) or
cut (0.5x: the particles wholly inside the left half). Same bed height, depth and packing, at
rest, no overlaps: every particle of a tile lies inside its own copy of the column, one radius
or more from its walls; those of a cut lie one radius or more inside the narrower column.

A LIGGGHTS data file (atom_style granular): title, "N atoms", "1 atom types", the box, "Atoms"
with "id type diameter density x y z 0 0 0", as the case's settled beds.
"""
import math
from pathlib import Path

from .common import BenchError


def read_bed(path):
    """(title, box {axis: (lo, hi)}, rows [id type d rho x y z]) of a data file."""
    try:
        lines = Path(path).read_text().splitlines()
    except OSError as e:
        raise BenchError(f"bed file {path}: cannot read it ({e.strerror})")
    box, count, start = {}, None, None
    for i, line in enumerate(lines[1:], 1):
        words = line.split("#")[0].split()
        if not words:
            continue
        if words[0] == "Atoms":
            start = i + 1
            break
        if len(words) == 2 and words[1] == "atoms":
            count = int(words[0])
        if len(words) == 4 and words[2].endswith("lo") and words[3].endswith("hi"):
            box[words[2][0]] = (float(words[0]), float(words[1]))
    if start is None or count is None or set(box) != set("xyz"):
        raise BenchError(f"bed file {path}: not a LIGGGHTS data file with 'N atoms', the box and 'Atoms'")
    rows = []
    for line in lines[start:]:
        words = line.split("#")[0].split()
        if not words:
            if rows:
                break
            continue
        if not words[0].isdigit():
            break
        rows.append([float(w) for w in words[:7]])
    if len(rows) != count:
        raise BenchError(f"bed file {path}: {count} atoms in the header, {len(rows)} rows in Atoms")
    return lines[0], box, rows


def write_bed(path, title, box, rows, comments):
    out = [title, *[f"# {c}" for c in comments], "", f"{len(rows)} atoms", "1 atom types", ""]
    for axis in "xyz":
        lo, hi = box[axis]
        out.append(f"{lo:.16e} {hi:.16e} {axis}lo {axis}hi")
    out += ["", "Atoms", ""]
    for k, r in enumerate(rows, 1):
        out.append(f"{k} {int(r[1])} {r[2]:.16e} {r[3]:.16e} {r[4]:.16e} {r[5]:.16e} {r[6]:.16e} 0 0 0")
    Path(path).write_text("\n".join(out) + "\n")


def scaled_bed(source, factor, out):
    """The bed of `source` in a column `factor` times as wide (factor 0.5, or a whole number);
    written to `out`. Returns (particles, width)."""
    title, box, rows = read_bed(source)
    xlo, xhi = box["x"]
    if xlo != 0.0:
        raise BenchError(f"bed file {source}: xlo = {xlo} m; the column starts at x = 0")
    width = xhi
    if factor == 0.5:
        new_width = 0.5 * width
        kept = [r for r in rows if r[4] + 0.5 * r[2] <= new_width]
        how = f"the particles of {Path(source).name} wholly inside its left half (x + r <= {new_width:.6g} m)"
    elif factor >= 1 and float(factor).is_integer():
        new_width = factor * width
        kept = [[r[0], r[1], r[2], r[3], r[4] + k * width, r[5], r[6]]
                for k in range(int(factor)) for r in rows]
        how = f"{int(factor)} copies of {Path(source).name} side by side"
    else:
        raise BenchError(f"scaling factor {factor}: valid are 0.5 and whole numbers >= 1")
    for r in kept:
        radius = 0.5 * r[2]
        if not (radius * (1 - 1e-9) <= r[4] <= new_width - radius * (1 - 1e-9)):
            raise BenchError(f"scaled bed: particle at x = {r[4]} m is closer than a radius to the walls")
    new_box = dict(box)
    new_box["x"] = (0.0, new_width)
    mass = sum(r[3] * math.pi * r[2] ** 3 / 6 for r in kept)
    write_bed(out, f"LIGGGHTS data file: {len(kept)} particles, the 3D column's settled bed "
                   f"{factor:g} times as wide (bench/bed, scaling)",
              new_box, kept, [how, f"column {new_width:.6g} m wide; {mass * 1e3:.4g} g"])
    return len(kept), new_width
