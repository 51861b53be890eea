"""The cut of the gas rows into the slabs of the MPI ranks of a run with --np N > 1: slabs of whole
rows (x-z planes of cells), at least one row each, rank 0 at the bottom and the ranks rising with
y, as lecosimFoam's particleDecomposition slabs requires (foam_solver/README.md "Parallel runs").

* equal: the rows shared out as evenly as whole rows allow (the first rows % N ranks from the bottom
  get one row more); the gas's work is per cell, so this balances the gas alone (hard spheres: the
  particles run on the master, particleDecomposition master).
* balanced: each slab holds about a 1/N share of the particles of the initial bed (LIGGGHTS' work
  per rank goes with its particles): cut k (k = 1 .. N-1) is the row boundary whose count of
  particles below is nearest k P / N (P the bed's particles), kept above the cut before it and low
  enough to leave one row for each rank above. A cut then misses its share by at most half a row's
  particles, unless the one-row-per-rank rule moves it.

The slabs are written as decomposePar's method manual: constant/<DATA_FILE>, a labelList of the
rank of every cell in blockMesh's order (x fastest, then y, then z; the case's single hex block).
"""
from .validation import CaseError

DATA_FILE = "cellDecomposition"
CHOICES = ("balanced", "equal")


def equal_rows(rows, ranks):
    """[first row of each rank] of the equal cut of `rows` rows into `ranks` slabs."""
    base, extra = divmod(rows, ranks)
    firsts, row = [], 0
    for r in range(ranks):
        firsts.append(row)
        row += base + (1 if r < extra else 0)
    return firsts


def row_counts(y, rows, cell_height):
    """Particles per row of gas cells, from the particle centres' heights y [m]; a centre on a row
    boundary counts in the row above; a centre below 0 or above the column is an error."""
    counts = [0] * rows
    for h in y:
        j = int(h // cell_height)
        if j == rows and h <= rows * cell_height * (1 + 1e-12):
            j = rows - 1   # a centre on the top boundary
        if not 0 <= j < rows:
            raise CaseError("bed: a particle centre at y = %.6g m lies outside the column's %d rows of %.6g m"
                            % (h, rows, cell_height))
        counts[j] += 1
    return counts


def balanced_rows(counts, ranks):
    """[first row of each rank] of the cut of the rows (their particle counts `counts`) into
    `ranks` slabs of about equal particle counts, at least one row each."""
    rows, total = len(counts), sum(counts)
    if not 1 <= ranks <= rows:
        raise CaseError("--np %d: cannot cut %d rows into %d slabs of at least one row" % (ranks, rows, ranks))
    below = [0]
    for c in counts:
        below.append(below[-1] + c)   # below[b]: the particles of rows 0 .. b-1
    firsts = [0]
    for k in range(1, ranks):
        target = k * total / float(ranks)
        lowest, highest = firsts[-1] + 1, rows - (ranks - k)
        firsts.append(min(range(lowest, highest + 1), key=lambda b: (abs(below[b] - target), b)))
    return firsts


def slab_counts(counts, firsts):
    """Particles of each rank's slab."""
    ends = firsts[1:] + [len(counts)]
    return [sum(counts[a:b]) for a, b in zip(firsts, ends)]


def cell_ranks(firsts, cells, rows, depth_cells):
    """The rank of every cell in blockMesh's order (x fastest, then y, then z)."""
    rank_of_row, r = [], 0
    for j in range(rows):
        while r + 1 < len(firsts) and j >= firsts[r + 1]:
            r += 1
        rank_of_row.append(r)
    return [rank_of_row[j] for _ in range(depth_cells) for j in range(rows) for _ in range(cells)]


def slabs(firsts, rows, cell_height, counts):
    """run.json's description of the cut: per rank its rows [first, last], heights [m] and
    particles of the initial bed."""
    ends = firsts[1:] + [rows]
    return [{"rank": r, "rows": [a, b - 1], "y": [a * cell_height, b * cell_height], "particles": n}
            for r, (a, b, n) in enumerate(zip(firsts, ends, slab_counts(counts, firsts)))]
