#!/usr/bin/env python3
"""Empty column with the lecosimFoam built by CMake: meshes the case with blockMesh, runs the solver
and checks the developed flow against plane-Poiseuille flow between the side walls, computed here:

    u(x) = 6 Ubar x (W - x) / W^2,   dp/dy = -12 mu Ubar / W^2 + rho g_y,

and mass conservation (outflow = inflow); once with OpenFOAM's PCG for p and once with lecosimFoam's
direct sparseCholesky, which must solve exactly (final residual at round-off, one solve per
corrector) and agree with PCG to its tolerance.

usage: check_channel.py SOLVER CASE_TEMPLATE WORKDIR [P_SOLVERS]
P_SOLVERS: comma-separated pressure solvers to run, default PCG,sparseCholesky (both are compared
when both run)
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402


def run_channel(solver, template, work, p_solver, failures, p_relaxation=None):
    """Runs the channel with the given pressure solver (and, if given, the pressure field
    under-relaxed by that factor) and checks it against the analytic flow. Returns U, p of the
    last time."""
    label = p_solver + ("-p-relaxed" if p_relaxation else "")
    print("--- pressure solver %s%s" % (p_solver, ", p relaxed by %g" % p_relaxation if p_relaxation else ""))
    case = os.path.join(work, "foam_channel-" + label)
    foamcase.copy_case(template, case, {"@P_SOLVER@": p_solver})
    if p_relaxation:
        # p.relax() needs p's previous iteration, which lecosimFoam stores only for a relaxed p.
        # OpenFOAM relaxes with the 'p' factor in the outer iterations before the last (the last
        # uses 'pFinal', default 1): two outer iterations make the first one relax.
        path = os.path.join(case, "system", "fvSolution")
        text = open(path).read().replace("nOuterCorrectors    1;", "nOuterCorrectors    2;")
        open(path, "w").write(text + "\nrelaxationFactors { fields { p %g; } }\n" % p_relaxation)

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

    def check(name, got, want, rtol):
        err = abs(got - want) / abs(want)
        status = "ok" if err <= rtol else "FAIL"
        print("%-40s got %+.6e  want %+.6e  rel.err %.2e (tol %.1e) %s" % (name, got, want, err, rtol, status))
        if err > rtol:
            failures.append("%s (%s)" % (name, label))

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
        failures.append("non-finite values in U or p (%s)" % p_solver)

    if p_solver == "sparseCholesky":
        # A direct solve: one per corrector, its residual at round-off
        log = open(os.path.join(case, "log.lecosimFoam")).read()
        solves = re.findall(r"^sparseCholesky:  Solving for p, Initial residual = (\S+), "
                            r"Final residual = (\S+), No Iterations (\d+)", log, re.M)
        if not solves:
            failures.append("no 'sparseCholesky:  Solving for p' lines in the log")
        else:
            final = max(float(f) for i, f, n in solves if int(n) > 0)
            iterations = set(int(n) for i, f, n in solves)
            print("sparseCholesky: %d pressure solves, largest final residual %.2e, iterations %s"
                  % (len(solves), final, sorted(iterations)))
            # The final residual is recomputed from the solution (PCG reports its recursive one), so
            # it carries the round-off of A p with p ~ 1e5 Pa absolute against the few Pa that vary
            roundoff = 1e4 * np.finfo(float).eps * np.max(np.abs(p)) / (np.max(p) - np.min(p))
            print("round-off level of the residual: %.2e" % roundoff)
            if final > roundoff or not iterations <= {0, 1}:
                failures.append("sparseCholesky is not exact: final residual %.2e (round-off %.2e), iterations %s"
                                % (final, roundoff, sorted(iterations)))
    return U, p


def main():
    solver, template, work = sys.argv[1:4]
    p_solvers = (sys.argv[4] if len(sys.argv) > 4 else "PCG,sparseCholesky").split(",")
    failures = []
    fields = {name: run_channel(solver, template, work, name, failures) for name in p_solvers}
    if "sparseCholesky" in p_solvers:
        # the steady flow is the same with an under-relaxed pressure
        run_channel(solver, template, work, "sparseCholesky", failures, p_relaxation=0.7)
    if "PCG" in fields and "sparseCholesky" in fields:
        # The two pressure solvers agree to PCG's tolerance (1e-10, relTol 0.01 on the first corrector)
        (U_pcg, p_pcg), (U_direct, p_direct) = fields["PCG"], fields["sparseCholesky"]
        dU = np.max(np.abs(U_direct - U_pcg)) / np.max(np.abs(U_pcg))
        dp = np.max(np.abs(p_direct - p_pcg)) / np.max(np.abs(p_pcg - p_pcg.mean()))
        print("sparseCholesky against PCG: largest difference in U %.2e of max |U|, in p %.2e of the p range" % (dU, dp))
        if not (dU < 1e-6 and dp < 1e-6):
            failures.append("sparseCholesky and PCG disagree: U %.2e, p %.2e" % (dU, dp))
    return foamcase.finish(failures, "plane-Poiseuille checks passed (pressure solvers: %s)" % ", ".join(p_solvers))


if __name__ == "__main__":
    sys.exit(main())
