#!/usr/bin/env python3
"""Empty column with the lecosimFoam built by CMake: meshes the case with blockMesh, runs the solver
and checks the developed flow against plane-Poiseuille flow between the side walls, computed here:

    u(x) = 6 Ubar x (W - x) / W^2,   dp/dy = -12 mu Ubar / W^2 + rho g_y,

and mass conservation (outflow = inflow).

usage: check_channel.py SOLVER CASE_TEMPLATE WORKDIR
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402


def main():
    solver, template, work = sys.argv[1:4]
    case = os.path.join(work, "foam_channel")
    foamcase.copy_case(template, case)

    foamcase.run(["blockMesh"], case, "log.blockMesh")
    foamcase.run([solver], case, "log.lecosimFoam")

    mesh_dict = os.path.join(case, "system", "blockMeshDict")
    W = foamcase.read_dict_scalar(mesh_dict, "width")
    H = foamcase.read_dict_scalar(mesh_dict, "height")
    nx = int(foamcase.read_dict_scalar(mesh_dict, "nx"))
    ny = int(foamcase.read_dict_scalar(mesh_dict, "ny"))
    tp = os.path.join(case, "constant", "transportProperties")
    rho = foamcase.read_dict_scalar(tp, "rhoGas")
    mu = foamcase.read_dict_scalar(tp, "muGas")
    g_y = -9.81
    Ubar = 0.01  # inlet velocity in 0/U

    t = foamcase.latest_time(case)
    U = foamcase.read_internal_field(os.path.join(case, t, "U")).reshape(ny, nx, 3)
    p = foamcase.read_internal_field(os.path.join(case, t, "p")).reshape(ny, nx)
    dx, dy = W / nx, H / ny
    x = (np.arange(nx) + 0.5) * dx
    y = (np.arange(ny) + 0.5) * dy

    failures = []

    def check(name, got, want, rtol):
        err = abs(got - want) / abs(want)
        status = "ok" if err <= rtol else "FAIL"
        print("%-40s got %+.6e  want %+.6e  rel.err %.2e (tol %.1e) %s" % (name, got, want, err, rtol, status))
        if err > rtol:
            failures.append(name)

    # Developed region: from 0.4 H up to 0.8 H (entrance length ~ (0.6 + 0.06 Re) W ~ 0.06 m here).
    rows = (y > 0.4 * H) & (y < 0.8 * H)
    u_exact = 6 * Ubar * x * (W - x) / W**2
    u_num = U[rows, :, 1].mean(axis=0)
    # Second-order finite volumes; the half-cell wall gradient gives an O((dx/W)^2) error in the profile.
    tol_profile = 4 * (dx / W) ** 2
    check("centreline velocity", u_num[nx // 2 - 1 : nx // 2 + 1].mean(), u_exact[nx // 2 - 1 : nx // 2 + 1].mean(), tol_profile)
    check("profile L2 (relative to Ubar)", 1 + np.sqrt(np.mean((u_num - u_exact) ** 2)) / Ubar, 1.0, tol_profile)

    # Wall-averaged pressure gradient over the developed region (linear fit of the row means)
    pr = p[rows, :].mean(axis=1)
    dpdy = np.polyfit(y[rows], pr, 1)[0]
    check("pressure gradient dp/dy [Pa/m]", dpdy, -12 * mu * Ubar / W**2 + rho * g_y, tol_profile)

    # Mass: mean outflow velocity in the top row equals the inlet velocity
    check("mean velocity in the top row", U[-1, :, 1].mean(), Ubar, 1e-6)

    if not np.all(np.isfinite(U)) or not np.all(np.isfinite(p)):
        failures.append("non-finite values in U or p")
    return foamcase.finish(failures, "plane-Poiseuille checks passed")


if __name__ == "__main__":
    sys.exit(main())
