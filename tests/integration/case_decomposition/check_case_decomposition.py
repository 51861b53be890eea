#!/usr/bin/env python3
"""The slabs of the MPI ranks of cases/wachem2001/run --np 2 (no solver runs): the case of
`--np 2 --collisions hertz` on the paper's settled bed is written by the run script's own modules
(bedcase), its mesh made by blockMesh and its cell centres by OpenFOAM's writeCellCentres; then,
from the bed file the run uses (read here) and those centres:

* the decomposition is slabs of whole rows: every row of cells (cells of one centre height) on one
  rank, each rank at least one row, the ranks rising with y (rank 0 at the bottom);
* --decomposition balanced (the default with particles on every rank): each rank's cells hold the
  centres of a number of particles within one row's worth (the most particles any row holds) of
  P / 2;
* --decomposition equal: each rank has rows / 2 rows;
* decomposePar accepts constant/cellDecomposition (method manual) and gives each processor the
  cells the file gives its rank (processorN/constant/polyMesh/owner's nCells);
* run.json's decomposition entry (bedcase/run_record) names the same rows and counts.
The refusals of bad --decomposition values are in tests/integration/case_bad_input.

usage: check_case_decomposition.py CASE_DIR WORKDIR     (CASE_DIR: cases/wachem2001)
"""
import os
import re
import shutil
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "pylib"))
import foamcase  # noqa: E402

RANKS = 2


def write_case(case_dir, args, out):
    """The case of `run args` written by the run script's own modules, without running it; the
    settings and run.json's record."""
    sys.path.insert(0, case_dir)
    from bedcase import case_writer, options, run_record, settings  # noqa: E402
    values = {k: options.BY_DEST[k].parse(v) for k, v in args.items()}
    values["out"] = out
    s = settings.resolve(values, args, {"continue": False, "no_post": True})
    cut = case_writer.write_case(s)
    return s, run_record.record(s, cut)


def bed_heights(path):
    """y of every particle centre of a LIGGGHTS data file (atom_style granular: id type d rho x y z)."""
    lines = open(path).read().split("\n")
    atoms = next(int(l.split()[0]) for l in lines[1:] if re.match(r"\s*\d+\s+atoms\b", l))
    start = next(i for i, l in enumerate(lines) if l.strip() == "Atoms") + 1
    rows = [l.split("#")[0].split() for l in lines[start:] if l.split("#")[0].strip()][:atoms]
    return np.array([float(r[5]) for r in rows])


def label_list(path):
    text = open(path).read().split("\n(\n", 1)
    count = int(text[0].split()[-1])
    labels = [int(w) for w in text[1].split(")")[0].split()]
    return count, np.array(labels)


def tool(args, case):
    """An OpenFOAM tool in the case, its output to log.<tool>; raises with the log's tail on failure."""
    foamcase.run(args, case, "log." + args[0])


def check(case_dir, work, decomposition, failures):
    case = os.path.join(work, decomposition)
    shutil.rmtree(case, ignore_errors=True)
    args = {"np": str(RANKS), "collisions": "hertz"}
    if decomposition != "balanced":
        args["decomposition"] = decomposition
    s, record = write_case(case_dir, args, case)
    tool(["blockMesh"], case)
    tool(["postProcess", "-func", "writeCellCentres", "-time", "0"], case)
    centres = np.array(foamcase.read_internal_field(os.path.join(case, "0", "C")))
    count, ranks = label_list(os.path.join(case, "constant", "cellDecomposition"))
    tag = "--decomposition %s" % decomposition
    if not (count == len(ranks) == len(centres)):
        failures.append("%s: %d labels (header %d) for %d cells" % (tag, len(ranks), count, len(centres)))
        return
    # rows: the distinct centre heights
    heights = np.unique(np.round(centres[:, 1], 12))
    dy = float(heights[1] - heights[0])
    row_of_cell = np.rint((centres[:, 1] - heights[0]) / dy).astype(int)
    rank_of_row = []
    for j in range(len(heights)):
        on = set(ranks[row_of_cell == j].tolist())
        if len(on) != 1:
            failures.append("%s: row %d on ranks %s (not a whole row)" % (tag, j, sorted(on)))
            return
        rank_of_row.append(on.pop())
    rank_of_row = np.array(rank_of_row)
    rows_of = [int(np.sum(rank_of_row == r)) for r in range(RANKS)]
    if np.any(np.diff(rank_of_row) < 0) or min(rows_of) < 1 or set(rank_of_row.tolist()) != set(range(RANKS)):
        failures.append("%s: ranks of the rows from the bottom %s: not rising with y, one row each at least"
                        % (tag, rank_of_row.tolist()))
    # the particles of each rank's cells, from the bed file and the cell centres
    y = bed_heights(s.bed_file)
    row_of_particle = np.clip(np.floor(y / dy).astype(int), 0, len(heights) - 1)
    per_row = np.bincount(row_of_particle, minlength=len(heights))
    per_rank = [int(per_row[rank_of_row == r].sum()) for r in range(RANKS)]
    share, row_worth = len(y) / float(RANKS), int(per_row.max())
    print("%s: rows per rank %s, particles per rank %s of %d (share %.1f, one row's worth %d)"
          % (tag, rows_of, per_rank, len(y), share, row_worth))
    if decomposition == "balanced":
        if max(abs(n - share) for n in per_rank) > row_worth:
            failures.append("%s: particles per rank %s, not within %d (one row) of %.1f" % (tag, per_rank, row_worth, share))
    elif rows_of != [len(heights) // RANKS] * RANKS:
        failures.append("%s: rows per rank %s, not %d each" % (tag, rows_of, len(heights) // RANKS))
    # run.json's record of the cut
    slabs = record["decomposition"]["slabs"] if isinstance(record.get("decomposition"), dict) else []
    recorded = [(sl["rows"][1] - sl["rows"][0] + 1, sl["particles"]) for sl in slabs]
    if record.get("decomposition", {}).get("method") != decomposition or recorded != list(zip(rows_of, per_rank)):
        failures.append("%s: run.json's decomposition %s, not rows and particles %s"
                        % (tag, record.get("decomposition"), list(zip(rows_of, per_rank))))
    # decomposePar takes the file and gives each processor its cells
    tool(["decomposePar", "-force"], case)
    for r in range(RANKS):
        owner = open(os.path.join(case, "processor%d" % r, "constant", "polyMesh", "owner")).read(2000)
        n = int(re.search(r"nCells:\s*(\d+)", owner).group(1))
        if n != int(np.sum(ranks == r)):
            failures.append("%s: decomposePar gave processor%d %d cells, the file %d" % (tag, r, n, int(np.sum(ranks == r))))


def main():
    case_dir, work = sys.argv[1:3]
    os.makedirs(work, exist_ok=True)
    failures = []
    for decomposition in ("balanced", "equal"):
        check(case_dir, work, decomposition, failures)
    return foamcase.finish(failures, "--np 2 slabs of whole rows rising with y: balanced within a row's particles "
                           "of P/2, equal rows with --decomposition equal; decomposePar accepts them")


if __name__ == "__main__":
    sys.exit(main())
