#!/usr/bin/env python3
"""A single particle settling in still gas reaches the terminal velocity of the drag law.

The terminal velocity v_t balances weight, buoyancy (the particle's -V_p grad p in the hydrostatic
gas) and drag (eq. 1): (rho_s - rho_g) V_p g = K_p v_t, K_p = V_p beta / eps_s. For a lone particle
eps_g -> 1, where Wen & Yu (eqs. 4-6) reduce to the single-sphere drag with Rowe's C_D:
3/4 C_D rho_g v_t^2 / d_p = (rho_s - rho_g) g. Solved here by bisection; the run's final particle
speed comes from its kinetic energy in postProcessing/lecosim/bed.csv.

usage: check_settling.py SOLVER CASE_TEMPLATE WORKDIR
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402

D_P, RHO_S, RHO_G, MU_G, G = 1.545e-3, 1150.0, 1.28, 1.7e-5, 9.81


def cd_rowe(re):
    return 24 / re * (1 + 0.15 * re**0.687) if re < 1000 else 0.44


def terminal_velocity():
    def excess(v):  # drag minus net weight, per unit particle volume
        re = D_P * RHO_G * v / MU_G
        return 0.75 * cd_rowe(re) * RHO_G * v * v / D_P - (RHO_S - RHO_G) * G
    lo, hi = 1e-6, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if excess(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def main():
    solver, template, work = sys.argv[1:4]
    case = os.path.join(work, "settling")
    foamcase.copy_case(template, case, {"@DRAG@": "WenYu"})
    foamcase.run(["blockMesh"], case, "log.blockMesh")
    foamcase.run([solver], case, "log.lecosimFoam")
    d = np.genfromtxt(os.path.join(case, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)
    m = RHO_S * math.pi * D_P**3 / 6
    speed = np.sqrt(2 * d["kineticEnergy"] / m)
    v_t = terminal_velocity()
    re = D_P * RHO_G * v_t / MU_G
    # v(t) = v_t tanh(g t / v_t) for quadratic drag: 2.5 s is 4 time constants v_t / g: tanh(4.06) = 0.9994
    print("terminal velocity of Wen-Yu/Rowe: %.5f m/s (Re_p %.0f); particle speed at t = %.2f s: %.5f m/s"
          % (v_t, re, d["time"][-1], speed[-1]))
    err = abs(speed[-1] - v_t) / v_t
    late = d["time"] > d["time"][-1] - 0.5
    drift = (speed[late].max() - speed[late].min()) / v_t
    print("relative error %.2e (tolerance 1e-2); speed change over the last 0.5 s: %.2e of v_t" % (err, drift))
    if err > 1e-2 or not np.all(np.isfinite(speed)):
        print("FAILED")
        return 1
    print("settling particle reaches the drag law's terminal velocity")
    return 0


if __name__ == "__main__":
    sys.exit(main())
