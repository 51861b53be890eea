#!/usr/bin/env python3
"""A single sphere settling in still gas follows the drag law's equation of motion and reaches its
terminal velocity, on a 2D gas mesh (one cell deep, particles in dimension 2) and in the 3D column
(the experiment's 0.09 x 0.008 m cross-section, LIGGGHTS in dimension 3, gas walls all round).

The particle's equation of motion (eq. 1 with the hydrostatic gas at rest: -V_p grad p is the
buoyancy V_p rho_g g):

    rho_s dv/dt = (rho_s - rho_g) g - beta(eps, v) v / eps_s,

with Wen & Yu's beta (eqs. 4-6, Rowe's C_D) at the gas fraction of a lone particle, eps_g -> 1,
where it is the single-sphere drag 3/4 C_D rho_g v^2 / d_p. Integrated here (RK4, 1e-4 s steps)
from rest; its limit is the terminal velocity v_t, found here by bisection of
3/4 C_D rho_g v_t^2 / d_p = (rho_s - rho_g) g. The run's particle speed comes from its kinetic
energy in postProcessing/lecosim/bed.csv (sampled every 10 ms).

Checked: the whole speed history against the integrated one (the solver couples explicitly: the
gas force of each 1 ms gas step is that of the step's start, a lag of half a step, dt g / 2 =
5e-3 m/s at the start, 1e-3 of v_t); the run's own terminal velocity against v_t: near v_t the
speed approaches it exponentially, v = v_inf - A exp(-t / tau) with tau = 1 / (d drag / dv) at
v_t (computed here), so the last two samples 0.5 s apart give v_inf (at 2.5 s the speed itself is
still 2e-3 below v_t); and the change over the last 0.5 s against the integrated change (the
approach to v_t, not a drift, within 5 %).

usage: check_settling.py SOLVER CASE_TEMPLATE_2D CASE_TEMPLATE_3D WORKDIR
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402

D_P, RHO_S, RHO_G, MU_G, G = 1.545e-3, 1150.0, 1.28, 1.7e-5, 9.81
TRAJECTORY_TOLERANCE = 5e-3   # of v_t, largest difference over the run
FINAL_TOLERANCE = 1e-3        # of v_t


def cd_rowe(re):
    return 24 / re * (1 + 0.15 * re**0.687) if re < 1000 else 0.44


def drag_per_mass(v):
    """Drag acceleration [m/s^2] of a lone sphere at speed v: 3/4 C_D rho_g v^2 / (rho_s d_p)."""
    if v <= 0:
        return 0.0
    re = D_P * RHO_G * v / MU_G
    return 0.75 * cd_rowe(re) * RHO_G * v * v / (RHO_S * D_P)


def net_gravity():
    return (1 - RHO_G / RHO_S) * G


def terminal_velocity():
    lo, hi = 1e-6, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if drag_per_mass(mid) < net_gravity() else (lo, mid)
    return 0.5 * (lo + hi)


def relaxation_time(v_t):
    """1 / (d drag_per_mass / dv) at v_t [s]: the time constant of the approach to v_t."""
    h = 1e-6 * v_t
    return 2 * h / (drag_per_mass(v_t + h) - drag_per_mass(v_t - h))


def asymptote(t, v, v_t, span=0.5):
    """v_inf of v = v_inf - A exp(-t / tau) through the last sample and the one `span` earlier."""
    earlier = np.argmin(np.abs(t - (t[-1] - span)))
    q = math.exp(-(t[-1] - t[earlier]) / relaxation_time(v_t))
    return (v[-1] - q * v[earlier]) / (1 - q)


def integrated_speed(times, dt=1e-4):
    """The equation of motion from rest by RK4: the speed at each of `times`."""
    f = lambda v: net_gravity() - drag_per_mass(v)  # noqa: E731
    out, t, v = [], 0.0, 0.0
    for target in times:
        while t < target - 1e-12:
            h = min(dt, target - t)
            k1 = f(v)
            k2 = f(v + 0.5 * h * k1)
            k3 = f(v + 0.5 * h * k2)
            k4 = f(v + h * k3)
            v += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6
            t += h
        out.append(v)
    return np.array(out)


def check(solver, template, case, label, failures):
    foamcase.copy_case(template, case, {"@DRAG@": "WenYu"})
    foamcase.run(["blockMesh"], case, "log.blockMesh")
    foamcase.run([solver], case, "log.lecosimFoam")
    d = np.genfromtxt(os.path.join(case, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)
    m = RHO_S * math.pi * D_P**3 / 6
    speed = np.sqrt(2 * d["kineticEnergy"] / m)
    t = d["time"]
    v_t = terminal_velocity()
    ode = integrated_speed(t)
    worst = np.max(np.abs(speed - ode)) / v_t
    v_inf = asymptote(t, speed, v_t)
    final = abs(v_inf - v_t) / v_t
    late = t > t[-1] - 0.5
    change, change_ode = speed[late][-1] - speed[late][0], ode[late][-1] - ode[late][0]
    print("%s: v_t (Wen-Yu/Rowe) %.5f m/s, Re_p %.0f; speed at t = %.2f s %.5f m/s (equation of motion %.5f)"
          % (label, v_t, D_P * RHO_G * v_t / MU_G, t[-1], speed[-1], ode[-1]))
    print("%s: largest difference from the equation of motion %.2e of v_t (tolerance %.0e); the run's terminal"
          " velocity %.5f m/s (tau %.3f s; the equation of motion's by the same formula %.5f m/s), %.2e from v_t"
          " (tolerance %.0e); change over the last 0.5 s %.2e of v_t (equation of motion %.2e)"
          % (label, worst, TRAJECTORY_TOLERANCE, v_inf, relaxation_time(v_t), asymptote(t, ode, v_t), final,
             FINAL_TOLERANCE, change / v_t, change_ode / v_t))
    if not np.all(np.isfinite(speed)) or np.any(d["particles"] != 1):
        failures.append("%s: particle lost or speed not finite" % label)
    if worst > TRAJECTORY_TOLERANCE:
        failures.append("%s: speed history" % label)
    if final > FINAL_TOLERANCE:
        failures.append("%s: terminal velocity" % label)
    if abs(change - change_ode) > 0.05 * abs(change_ode):
        failures.append("%s: approach to v_t over the last 0.5 s" % label)


def main():
    solver, template2d, template3d, work = sys.argv[1:5]
    failures = []
    check(solver, template2d, os.path.join(work, "settling"), "2D", failures)
    check(solver, template3d, os.path.join(work, "settling3d"), "3D", failures)
    return foamcase.finish(failures, "a settling sphere follows the drag law to its terminal velocity, in 2D and in 3D")


if __name__ == "__main__":
    sys.exit(main())
