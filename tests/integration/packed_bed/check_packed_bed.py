#!/usr/bin/env python3
"""Packed bed held still: lecosimFoam's pressure gradient across a bed of frozen particles equals what
the selected drag law predicts for that bed, evaluated here independently from the paper's formulas.

The bed: 25 particles (d_p = 1.545 mm) in every 10 mm cell between y = 0.1 and 0.2 m, cells one
particle diameter deep, periodic sides, so the flow is one-dimensional. In steady state the gas
momentum balance of eq. 22 in a bed cell is

    0 = -eps dp/dy - (n K_p / V_c) u + eps rho_g g_y,   u = U / eps (interstitial),

with K_p = V_p beta / eps_s the drag coefficient of one particle (eq. 1), n particles per cell, and
eps the gas fraction the porosity strategy gives the cell. beta: Wen & Yu (eqs. 4-6) or
Gidaspow (Ergun for eps < 0.8, Wen & Yu above). With Gidaspow on the 3D volume fraction the
expected gradient is the Ergun equation itself, which the script also reports beside Wen & Yu.

The gas velocity the particles see: in every cell, the bed's end rows and the gas rows next to
the bed included, eps_g U_y equals the superficial velocity U_s and U_x is 0, to 1e-6 of U_s (the
flow is one-dimensional and steady, so continuity gives every face the flux U_s; what is left is
the pressure solver's tolerance, 1e-10 of its normalised residual, measured 1e-8). This catches
an odd-even wiggle, or end rows carrying less than U_s (the cell velocity of the momentum
equation did both before the solver's face-momentum form: end rows 13 % low, the rows next to the
bed alternating 0.51 / 0.35 / 0.41 m/s for 0.4).

usage: check_packed_bed.py SOLVER CASE_TEMPLATE WORKDIR
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402

D_P, RHO_G, MU_G, G_Y = 1.545e-3, 1.28, 1.7e-5, -9.81
DX = DY = 0.01
DEPTH = 1.545e-3
N_PER_CELL = 25
NU_B = 0.89
V_P = math.pi * D_P**3 / 6


def gas_fraction(strategy):
    """eps the gas sees in a bed cell: eq. 17 (A), eq. 19 (B), eq. 18 (XuYu, depth d_p), 3D volume fraction."""
    solids2d = N_PER_CELL * math.pi * D_P**2 / 4 / (DX * DY)
    prefactor = 2 / math.sqrt(math.pi * math.sqrt(3))
    return {
        "A": 1 - prefactor * solids2d**1.5,
        "B": 1 - NU_B * prefactor * solids2d**1.5,
        "XuYu": 1 - N_PER_CELL * V_P / (DX * DY * D_P),
        "3D": 1 - N_PER_CELL * V_P / (DX * DY * DEPTH),
    }[strategy]


def beta_wen_yu(eps, slip):
    """eqs. 4-6 with eps_s = 1 - eps."""
    eps_s = 1 - eps
    re = D_P * RHO_G * slip / MU_G
    cd = 24 / (eps * re) * (1 + 0.15 * (eps * re) ** 0.687) if eps * re < 1000 else 0.44
    return 0.75 * cd * eps * eps_s * RHO_G * slip / D_P * eps**-2.65


def beta_ergun(eps, slip):
    eps_s = 1 - eps
    return 150 * eps_s**2 * MU_G / (eps * D_P**2) + 1.75 * eps_s * RHO_G * slip / D_P


def beta(law, eps, slip):
    if law == "WenYu":
        return beta_wen_yu(eps, slip)
    return beta_ergun(eps, slip) if eps < 0.8 else beta_wen_yu(eps, slip)


def expected_gradient(law, strategy, U):
    eps = gas_fraction(strategy)
    u = U / eps
    K_p = V_P * beta(law, eps, u) / (1 - eps)
    return -(N_PER_CELL * K_p / (DX * DY * DEPTH)) * u / eps + RHO_G * G_Y


def ergun_gradient(eps, U):
    """The Ergun equation for a bed of gas fraction eps at superficial velocity U (plus gas weight)."""
    return -(150 * (1 - eps) ** 2 * MU_G * U / (eps**3 * D_P**2) + 1.75 * (1 - eps) * RHO_G * U**2 / (eps**3 * D_P)) + RHO_G * G_Y


def run_case(solver, template, case, law, strategy, U):
    foamcase.copy_case(template, case, {"@U@": repr(U), "@DRAG@": law, "@STRATEGY@": strategy})
    foamcase.run(["blockMesh"], case, "log.blockMesh")
    foamcase.run([solver], case, "log.lecosimFoam")
    t = foamcase.latest_time(case)
    nx, ny = 9, 50
    p = foamcase.read_internal_field(os.path.join(case, t, "p")).reshape(ny, nx).mean(axis=1)
    eps = foamcase.read_internal_field(os.path.join(case, t, "gasFraction")).reshape(ny, nx)
    y = (np.arange(ny) + 0.5) * DY
    inner = (y > 0.125) & (y < 0.175)  # two cells away from the bed's ends
    u = foamcase.read_internal_field(os.path.join(case, t, "U"))
    superficial_error = max(np.max(np.abs(eps.ravel() * u[:, 1] - U)), np.max(np.abs(u[:, 0]))) / U
    return np.polyfit(y[inner], p[inner], 1)[0], eps[inner].mean(), superficial_error


def main():
    solver, template, work = sys.argv[1:4]
    runs = [("WenYu", s, U) for s in ("A", "B", "XuYu", "3D") for U in (0.1, 0.4, 0.7)]
    runs += [("Gidaspow", "3D", U) for U in (0.1, 0.7)]
    failures = []
    print("%-9s %-5s %5s %8s %14s %14s %9s %14s %12s" % ("drag", "eps", "U", "eps_g", "dp/dy solver", "dp/dy law",
                                                        "rel.err", "Ergun", "eps_g U-U_s"))
    for law, strategy, U in runs:
        case = os.path.join(work, "packed_%s_%s_%g" % (law, strategy, U))
        got, eps_solver, superficial_error = run_case(solver, template, case, law, strategy, U)
        eps = gas_fraction(strategy)
        want = expected_gradient(law, strategy, U)
        err = abs(got - want) / abs(want)
        ok = err < 0.01 and abs(eps_solver - eps) < 1e-9 and superficial_error < 1e-6
        print("%-9s %-5s %5.2f %8.5f %14.2f %14.2f %9.2e %14.2f %12.2e %s" % (
            law, strategy, U, eps_solver, got, want, err, ergun_gradient(eps, U), superficial_error,
            "ok" if ok else "FAIL"))
        if not ok:
            failures.append("%s/%s/U=%g%s" % (law, strategy, U, " (eps_g U against U_s)" if superficial_error >= 1e-6 else ""))
    # Wen-Yu against Ergun in a packed bed (reported, not asserted: they are different laws)
    eps3d = gas_fraction("3D")
    for U in (0.1, 0.7):
        print("3D bed, eps_g %.4f, U %.1f m/s: Wen-Yu / Ergun pressure gradient = %.3f"
              % (eps3d, U, expected_gradient("WenYu", "3D", U) / ergun_gradient(eps3d, U)))
    return foamcase.finish(failures, "packed-bed pressure gradients agree with the drag laws within 1 %")


if __name__ == "__main__":
    sys.exit(main())
