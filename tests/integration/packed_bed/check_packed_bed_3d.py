#!/usr/bin/env python3
"""The packed bed held still in 3D: lecosimFoam on a 3D mesh (the column's 8 mm depth, one or two
gas cells across it, front and back gas walls slip or noSlip) with LIGGGHTS in dimension 3. The
pressure gradient across the frozen bed equals what the drag law predicts for it, evaluated here
(check_packed_bed.py's formulas, with the true 3D volume fraction of the cells).

The bed: spheres of d_p = 1.545 mm on a lattice of 6 x 6 per 10 x 10 mm and 4 across the 8 mm
depth (1.667 x 1.667 x 2 mm, no sphere on a cell face) between y = 0.1 and 0.2 m: 144 spheres per
10 x 10 x 8 mm, the same solids volume fraction in every bed cell whether the depth is one cell or
two. Slip side walls (x), so the flow is one-dimensional (periodic sides would do, but sparseCholesky
takes no cyclic patch). In steady state the gas momentum balance
(eq. 22) in a bed cell, per unit volume, is

    0 = -eps dp/dy - (n K_p / V_c) u + eps rho_g g_y + W,   u = U / eps,

with the wall term W of the front and back walls. Slip walls carry no shear: W = 0, and the
gradient is the drag law's (Wen-Yu; Gidaspow gives Ergun for eps < 0.8). NoSlip walls add the
viscous shear of the discrete Laplacian at the wall faces, each face eps mu u / (dz / 2) per face
area: W = -eps mu u 2 n_w / dz^2 with n_w walls on the cell, i.e. dp/dy gains -4 mu u / D^2 with
one cell across the depth D (both walls on the cell) and -8 mu u / D^2 with two (dz = D / 2, one
wall each). The test checks both gradients against the law and the noSlip - slip difference
against this wall term.

The gas velocity the particles see: in every cell, the bed's end rows (and the gas rows next to
them) included, eps_g U_y equals U_s and U_x, U_z are 0, to 1e-5 of U_s, as in
check_packed_bed.py (whose periodic sides give 1e-8). Here the cells on the slip side walls carry
a steady antisymmetric cross flow of about 5e-7 m/s at the bed's ends, where U_y jumps across a
face (the discretisation's at the wall; the solver before its face-momentum form had the same),
which moves eps_g U_y by up to 2.7e-6 of U_s.

Solvers: sparseCholesky (serial, direct) and PCG; one case also on two MPI ranks (decomposed into
two slabs of rows, PCG), against its serial run.

usage: check_packed_bed_3d.py SOLVER CASE_TEMPLATE WORKDIR
"""
import math
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "pylib"))
sys.path.insert(0, HERE)
import foamcase  # noqa: E402
from check_packed_bed import D_P, RHO_G, MU_G, G_Y, V_P, beta, ergun_gradient  # noqa: E402

WIDTH, HEIGHT, DEPTH = 0.09, 0.5, 0.008
NX, NY = 9, 50
DX = DY = 0.01
LATTICE = (6, 6, 4)                 # spheres per 10 mm (x), 10 mm (y), 8 mm (z)
BED = (0.1, 0.2)                    # [m]
N_PER_BED_VOLUME = LATTICE[0] * LATTICE[1] * LATTICE[2] / (DX * DY * DEPTH)   # [1/m^3]
EPS = 1 - N_PER_BED_VOLUME * V_P    # the 3D gas fraction of every bed cell


def write_bed(path):
    """LIGGGHTS data file (atom_style granular: id type diameter density x y z)."""
    sx, sy, sz = DX / LATTICE[0], DY / LATTICE[1], DEPTH / LATTICE[2]
    atoms = []
    for j in range(int(round((BED[1] - BED[0]) / sy))):
        for i in range(int(round(WIDTH / sx))):
            for k in range(LATTICE[2]):
                atoms.append(((i + 0.5) * sx, BED[0] + (j + 0.5) * sy, (k + 0.5) * sz))
    with open(path, "w") as f:
        f.write("LIGGGHTS data file: 3D packed bed held still\n\n%d atoms\n1 atom types\n\n" % len(atoms))
        f.write("0 %r xlo xhi\n0 %r ylo yhi\n0 %r zlo zhi\n\nAtoms\n\n" % (WIDTH, HEIGHT, DEPTH))
        for n, (x, y, z) in enumerate(atoms, 1):
            f.write("%d 1 %r 1150 %r %r %r\n" % (n, D_P, x, y, z))
    return len(atoms)


def expected_gradient(law, U, nz, walls):
    """dp/dy in the bed [Pa/m]: drag law, gas weight and, with noSlip walls, the wall shear."""
    u = U / EPS
    K_p = V_P * beta(law, EPS, u) / (1 - EPS)
    drag = -(N_PER_BED_VOLUME * K_p) * u / EPS + RHO_G * G_Y
    return drag + wall_gradient(U, nz, walls)


def wall_gradient(U, nz, walls):
    """The front and back walls' share of dp/dy [Pa/m] (see the module's text)."""
    if walls == "slip":
        return 0.0
    dz = DEPTH / nz
    walls_per_cell = 2 if nz == 1 else 1
    return -2 * walls_per_cell * MU_G * (U / EPS) / dz**2


def measured_gradient(case, nz):
    t = foamcase.latest_time(case)
    p = foamcase.read_internal_field(os.path.join(case, t, "p")).reshape(nz, NY, NX).mean(axis=(0, 2))
    eps = foamcase.read_internal_field(os.path.join(case, t, "gasFraction")).reshape(nz, NY, NX)
    y = (np.arange(NY) + 0.5) * DY
    inner = (y > BED[0] + 0.025) & (y < BED[1] - 0.025)  # two cells away from the bed's ends
    return np.polyfit(y[inner], p[inner], 1)[0], eps[:, inner, :], p


def superficial_error(case, U):
    """Largest |eps_g U_y - U_s| and |U_x|, |U_z| over all cells, relative to U_s."""
    t = foamcase.latest_time(case)
    u = foamcase.read_internal_field(os.path.join(case, t, "U"))
    eps = foamcase.read_internal_field(os.path.join(case, t, "gasFraction"))
    return max(np.max(np.abs(eps * u[:, 1] - U)), np.max(np.abs(u[:, [0, 2]]))) / U


def make_case(template, case, law, U, nz, walls, p_solver, end_time=None):
    foamcase.copy_case(template, case, {"@U@": repr(U), "@DRAG@": law, "@STRATEGY@": "3D",
                                        "@NZ@": str(nz), "@FRONT_BACK@": walls, "@P_SOLVER@": p_solver})
    if end_time:
        path = os.path.join(case, "system", "controlDict")
        text = open(path).read()
        for key in ("endTime", "writeInterval"):
            text = text.replace("%-16s0.02;" % key, "%-16s%r;" % (key, end_time))
        open(path, "w").write(text)
    write_bed(os.path.join(case, "bed.data"))
    foamcase.run(["blockMesh"], case, "log.blockMesh")


def run_parallel(solver, case):
    """The case on two MPI ranks (two slabs of rows), reconstructed into its time folders."""
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (1 2 1); delta 0.001; }\n")
    foamcase.run(["decomposePar", "-force"], case, "log.decomposePar")
    # ranks that wait yield the core (this machine's two cores are shared)
    foamcase.run(["mpirun", "--oversubscribe", "--mca", "mpi_yield_when_idle", "1", "-np", "2", solver, "-parallel"],
                 case, "log.lecosimFoam")
    foamcase.run(["reconstructPar", "-latestTime"], case, "log.reconstructPar")


def main():
    solver, template, work = sys.argv[1:4]
    runs = [  # law, U, nz, front/back walls, p solver
        ("WenYu", 0.3, 1, "slip", "sparseCholesky"),
        ("WenYu", 0.3, 1, "noSlip", "sparseCholesky"),
        ("WenYu", 0.3, 2, "slip", "PCG"),
        ("WenYu", 0.3, 2, "noSlip", "PCG"),
        ("Gidaspow", 0.7, 2, "slip", "sparseCholesky"),
    ]
    failures = []
    got = {}
    print("bed gas fraction eps_g = %.5f (3D volume fraction of %d spheres per 10 x 10 x 8 mm)"
          % (EPS, LATTICE[0] * LATTICE[1] * LATTICE[2]))
    print("%-9s %5s %3s %-7s %-15s %14s %14s %9s %12s %12s" % (
        "drag", "U", "nz", "walls", "p solver", "dp/dy solver", "dp/dy law", "rel.err", "wall term", "eps_g U-U_s"))
    for law, U, nz, walls, p_solver in runs:
        case = os.path.join(work, "packed3d_%s_%g_nz%d_%s_%s" % (law, U, nz, walls, p_solver))
        make_case(template, case, law, U, nz, walls, p_solver)
        foamcase.run([solver], case, "log.lecosimFoam")
        g, eps, _ = measured_gradient(case, nz)
        want = expected_gradient(law, U, nz, walls)
        err = abs(g - want) / abs(want)
        eps_ok = np.all(np.abs(eps - EPS) < 1e-9)
        flux_error = superficial_error(case, U)
        ok = err < 1e-3 and eps_ok and flux_error < 1e-5
        print("%-9s %5.2f %3d %-7s %-15s %14.3f %14.3f %9.2e %12.4f %12.2e %s" % (
            law, U, nz, walls, p_solver, g, want, err, wall_gradient(U, nz, walls), flux_error, "ok" if ok else "FAIL"))
        if not ok:
            failures.append("%s U=%g nz=%d %s %s%s%s" % (law, U, nz, walls, p_solver, "" if eps_ok else " (gas fraction)",
                                                       "" if flux_error < 1e-5 else " (eps_g U against U_s)"))
        got[(law, U, nz, walls)] = g

    # The front/back no-slip walls' share: noSlip minus slip against the wall term
    for nz in (1, 2):
        d = got[("WenYu", 0.3, nz, "noSlip")] - got[("WenYu", 0.3, nz, "slip")]
        want = wall_gradient(0.3, nz, "noSlip")
        rel = abs(d - want) / abs(want)
        print("nz = %d: noSlip - slip = %.4f Pa/m, wall shear term %.4f Pa/m (%.2e relative), %.2e of the bed's gradient"
              % (nz, d, want, rel, abs(want / got[("WenYu", 0.3, nz, "slip")])))
        if rel > 0.05:
            failures.append("noSlip - slip at nz=%d" % nz)

    # Gidaspow below eps 0.8 is the Ergun equation itself
    g = got[("Gidaspow", 0.7, 2, "slip")]
    print("Gidaspow at U = 0.7: %.3f Pa/m, Ergun %.3f Pa/m" % (g, ergun_gradient(EPS, 0.7)))

    # Two MPI ranks (PCG) against one, 50 gas steps (the same equations; PCG stops at its
    # tolerance, 1e-10 Pa, on both)
    law, U, nz, walls = "WenYu", 0.3, 2, "noSlip"
    fields = []
    for ranks in (1, 2):
        case = os.path.join(work, "packed3d_ranks%d" % ranks)
        make_case(template, case, law, U, nz, walls, "PCG", end_time=0.005)
        if ranks == 1:
            foamcase.run([solver], case, "log.lecosimFoam")
        else:
            run_parallel(solver, case)
        t = foamcase.latest_time(case)
        fields.append([foamcase.read_internal_field(os.path.join(case, t, f)) for f in ("p", "U", "gasFraction")])
    (p1, u1, e1), (p2, u2, e2) = fields
    dp, du = np.max(np.abs(p2 - p1)), np.max(np.abs(u2 - u1))
    print("two ranks against one at t = 0.005 s: largest difference of p %.2e Pa, of U %.2e m/s, of eps_g %.1e"
          % (dp, du, np.max(np.abs(e2 - e1))))
    if dp > 1e-6 * np.ptp(p1) or du > 1e-6 * np.max(np.abs(u1)) or np.max(np.abs(e2 - e1)) > 1e-12:
        failures.append("two ranks against one")
    return foamcase.finish(failures, "3D packed-bed pressure gradients agree with the drag laws and the wall term")


if __name__ == "__main__":
    sys.exit(main())
