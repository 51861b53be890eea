#!/usr/bin/env python3
"""A bed resting on the distributor, free to move (fix hardsphere/louge): below the minimum
fluidization velocity that Wen & Yu's drag gives for its gas fraction it stays at rest; above it
the whole bed accelerates upwards with the acceleration of that drag, its bottom rows (on the
distributor) included.

The bed: a lattice of touching spheres (d_p = 1.545 mm), 4 x 4 in every gas cell of 4 d_p
(2D: centres in a plane, cells one d_p deep; 3D: 4 x 4 x 2 in cells 2 d_p deep), 2 cells wide
with periodic sides, 4 cells high on the distributor, 6 empty cells above. Every bed cell holds the
same spheres, and the coupler counts and interpolates cell by cell (centre counting both ways), so
every sphere feels the same gas force and the bed would move as one block. In steady flow through
the bed at rest the gas momentum balance (eq. 22) in a bed cell is

    0 = -eps dp/dy - (n K_p) u + eps rho_g g_y,   u = U / eps,

n spheres per unit volume, K_p = V_p beta / (1 - eps) (eq. 1), beta of Wen & Yu (eqs. 4-6), eps
the gas fraction the porosity strategy gives the cell. The net upward force on one sphere,
drag plus pressure gradient (-V_p dp/dy) minus its weight, is then

    F(U) = K_p u (1 + phi / eps) - V_p (rho_p - rho_g) g,   phi = n V_p,

and U_mf is the root of F. Both are computed here from the formulas (check_packed_bed.py's beta).
Runs at 0.8 and 1.25 U_mf:

* 0.8 U_mf: after 0.02 s no sphere has moved by more than 1e-3 d_p (the bed stays at rest);
* 1.25 U_mf: the bed leaves the distributor, and its centre-of-mass acceleration over the 10
  gas steps after the last collision with the distributor equals F / m_p within the
  change of F over those steps (the spheres' own velocity v lowers the slip to U/eps - v; F is
  taken at the window's mean v), plus the pressure recovery of the gas leaving the bed,
  rho_g U^2 (1/eps - 1) over the bed's area per unit of its mass (the gas decelerates from U/eps
  to U at the bed's surface, and the pressure rises by that across the face between the top row
  and the free gas, half of which the top row's spheres feel), plus 1 % (the gas's inertia in
  time, eps_g rho_g du/dt, and the one-step lag of the explicit exchange). In the first steps the gas starts from uniform U
  and p (it accelerates into the bed at step 1, the exchange lags a step) and the bottom row
  bounces on the distributor, which gives and takes momentum. A bed whose rows on the
  distributor, or under the free gas, felt less gas velocity or pressure gradient than the bed's
  interior gets less acceleration: the 4-row bed here 10-25 % less with the cell velocity of the
  momentum equation (the solver before its face-momentum form) or with the Gauss pressure
  gradient alone at the bed's top row.

The hard-sphere fix runs with its defaults (rest_velocity 0.01, sleep yes): below U_mf the bed
sleeps; above it the resting-contact rule must not hold it back (a slow sphere comes to rest only
on a body its force presses it onto, docs/collision.md section 5; the spheres' forces differ in the
last digits, so they collide). Before that condition the rule froze 3D beds at their walls.

usage: check_resting_bed.py SOLVER CASE_TEMPLATE WORKDIR
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "pylib"))
sys.path.insert(0, HERE)
import foamcase  # noqa: E402
from check_packed_bed import D_P, RHO_G, MU_G, V_P, beta  # noqa: E402

RHO_P, G = 1150.0, 9.81
M_P = RHO_P * V_P
PER_CELL = 4            # spheres per cell side (x, y)
NX, BED_ROWS, NY = 2, 4, 10
DX = PER_CELL * D_P     # square cells of 4 d_p
DT = 1e-4
WINDOW = 10             # gas steps over which the acceleration is measured
PRIME = 2 / math.sqrt(math.pi * math.sqrt(3))   # eq. 17's constant


def geometry(dimension):
    """(depth of the cells, spheres per cell, z of the sphere layers)"""
    if dimension == 2:
        return D_P, PER_CELL**2, [0.0]
    return 2 * D_P, 2 * PER_CELL**2, [0.5 * D_P, 1.5 * D_P]


def gas_fraction(strategy, dimension):
    """eps the gas sees in a bed cell, and phi = n V_p (the spheres' volume fraction of the cell)."""
    depth, n, _ = geometry(dimension)
    phi = n * V_P / (DX * DX * depth)
    if strategy == "3D":
        return 1 - phi, phi
    solids2d = n * math.pi * D_P**2 / 4 / (DX * DX)
    return 1 - PRIME * solids2d**1.5, phi      # strategy A, eq. 17


def net_force(U, eps, phi, v=0.0):
    """Upward gas force minus weight on one sphere moving up at v through the bed at superficial U."""
    slip = U / eps - v
    K_p = V_P * beta("WenYu", eps, slip) / (1 - eps)
    return K_p * slip * (1 + phi / eps) - V_P * (RHO_P - RHO_G) * G


def minimum_fluidization(eps, phi):
    lo, hi = 1e-4, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if net_force(mid, eps, phi) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def write_bed(path, dimension):
    depth, _, layers = geometry(dimension)
    width, height = NX * DX, NY * DX
    atoms = []
    for j in range(BED_ROWS * PER_CELL):
        for i in range(NX * PER_CELL):
            for z in layers:
                atoms.append(((i + 0.5) * D_P, (j + 0.5) * D_P, z))
    zlo, zhi = (-depth / 2, depth / 2) if dimension == 2 else (0.0, depth)
    with open(path, "w") as f:
        f.write("LIGGGHTS data file: a bed of touching spheres resting on the distributor\n\n")
        f.write("%d atoms\n1 atom types\n\n0 %r xlo xhi\n0 %r ylo yhi\n%r %r zlo zhi\n\nAtoms\n\n"
                % (len(atoms), width, height, zlo, zhi))
        for n, (x, y, z) in enumerate(atoms, 1):
            f.write("%d 1 %r %r %r %r %r\n" % (n, D_P, RHO_P, x, y, z))
    return zlo, zhi


def run(solver, template, case, dimension, strategy, U, end_time):
    depth, _, _ = geometry(dimension)
    zlo, zhi = (-depth / 2, depth / 2) if dimension == 2 else (0.0, depth)
    three = dimension == 3
    foamcase.copy_case(template, case, {
        "@U@": repr(U), "@STRATEGY@": strategy, "@END_TIME@": repr(end_time),
        "@NX@": str(NX), "@NY@": str(NY), "@NZ@": "1", "@WIDTH@": repr(NX * DX), "@HEIGHT@": repr(NY * DX),
        "@ZLO@": repr(zlo), "@ZHI@": repr(zhi), "@DIMENSION@": str(dimension),
        "@ZBOUNDARY@": "f" if three else "p", "@ENFORCE2D@": "" if three else "fix          plane all enforce2d",
        "@FRONT_BACK_MESH@": "wall" if three else "empty", "@FRONT_BACK_U@": "slip" if three else "empty",
        "@FRONT_BACK_P@": "fixedFluxPressure" if three else "empty"})
    write_bed(os.path.join(case, "bed.data"), dimension)
    foamcase.run(["blockMesh"], case, "log.blockMesh")
    foamcase.run([solver], case, "log.lecosimFoam")
    rows = [line.split() for line in open(os.path.join(case, "motion.txt")) if line[0].isdigit()]
    return np.array(rows, dtype=float)   # step, vy, y of the centre of mass, largest displacement, wall collisions


def main():
    solver, template, work = sys.argv[1:4]
    failures = []
    for dimension, strategy in ((2, "3D"), (2, "A"), (3, "3D")):
        eps, phi = gas_fraction(strategy, dimension)
        umf = minimum_fluidization(eps, phi)
        print("%dD, strategy %s: bed gas fraction %.4f, spheres' volume fraction %.4f, U_mf (Wen-Yu) = %.4f m/s"
              % (dimension, strategy, eps, phi, umf))
        name = "resting_%dd_%s" % (dimension, strategy)

        # Below U_mf: at rest
        U = 0.8 * umf
        m = run(solver, template, os.path.join(work, name + "_below"), dimension, strategy, U, 0.02)
        moved = m[:, 3].max()
        ok = moved < 1e-3 * D_P
        print("  U = %.4f m/s (0.8 U_mf): largest displacement in %d steps %.3e m (%.2e d_p) %s"
              % (U, len(m), moved, moved / D_P, "ok" if ok else "FAIL"))
        if not ok:
            failures.append("%s below U_mf: moved %.3e m" % (name, moved))

        # Above U_mf: the whole bed accelerates with F / m_p
        U = 1.25 * umf
        m = run(solver, template, os.path.join(work, name + "_above"), dimension, strategy, U, 0.004)
        wall_steps = np.nonzero(m[:, 4] > 0)[0]
        first = (wall_steps[-1] + 1) if len(wall_steps) else 0
        if first + WINDOW >= len(m):
            failures.append("%s above U_mf: the bed did not leave the distributor (wall collisions up to step %d of %d)"
                            % (name, int(m[first - 1, 0]), len(m)))
            continue
        v_first, v_last = m[first, 1], m[first + WINDOW, 1]
        got = (v_last - v_first) / (WINDOW * DT)
        want = net_force(U, eps, phi, 0.5 * (v_first + v_last)) / M_P
        depth, n_cell, _ = geometry(dimension)
        bed_mass = NX * BED_ROWS * n_cell * M_P
        recovery = RHO_G * U**2 * (1 / eps - 1) * NX * DX * depth / bed_mass
        tolerance = (abs(net_force(U, eps, phi, v_last) - net_force(U, eps, phi, v_first)) / M_P + recovery) / want + 0.01
        err = abs(got - want) / want
        rise = m[-1, 2] - m[0, 2]
        ok = err < tolerance and rise > 0
        print("  U = %.4f m/s (1.25 U_mf): off the distributor from step %d; bed acceleration over steps %d-%d"
              " %.4f m/s2, F/m_p %.4f m/s2 (rel.err %.2e, tol %.2e); centre of mass %.3e m higher after %d steps %s"
              % (U, int(m[first, 0]), int(m[first, 0]), int(m[first + WINDOW, 0]), got, want, err, tolerance,
                 rise, len(m), "ok" if ok else "FAIL"))
        if not ok:
            failures.append("%s above U_mf: acceleration %.4f against %.4f" % (name, got, want))
    return foamcase.finish(failures, "the resting bed stays below U_mf and lifts with the drag law's force above it")


if __name__ == "__main__":
    sys.exit(main())
