#!/usr/bin/env python3
"""U_mf from the runs of cases/wachem2001/umf_sweep: the time-averaged pressure drop of each run
(after 0.5 s of start-up) against U. Fixed-bed branch: a line through the origin fitted to the
points below 90 % of the plateau; plateau: the mean of the points at and above the velocity
where the pressure drop first reaches 90 % of its highest value. U_mf is where they meet.

usage: umf.py SWEEP_DIR U1 U2 ...
"""
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    out, names = sys.argv[1], sys.argv[2:]  # the velocities as written, also the run folders' names
    U, dp, sd = [], [], []
    for name in names:
        d = np.genfromtxt(os.path.join(out, "U" + name, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)
        k = d["time"] >= 0.5
        U.append(float(name))
        dp.append(d["pressureDrop"][k].mean())
        sd.append(d["pressureDrop"][k].std())
    U, dp, sd = map(np.array, (U, dp, sd))
    top = dp.max()
    fluid = dp >= 0.9 * top
    first = np.argmax(fluid)
    plateau = dp[first:].mean()
    fixed = np.arange(len(U)) < first
    if fixed.sum() < 1:
        raise SystemExit("umf.py: no point below the plateau; start the sweep at a lower velocity")
    slope = np.sum(U[fixed] * dp[fixed]) / np.sum(U[fixed] ** 2)
    umf = plateau / slope
    lines = ["# Minimum fluidization velocity, cases/wachem2001/umf_sweep", "",
             "| U [m/s] | pressure drop [Pa] | std [Pa] |", "|---|---|---|"]
    lines += ["| %.2f | %.1f | %.1f |" % row for row in zip(U, dp, sd)]
    lines += ["", "plateau %.1f Pa, fixed-bed slope %.1f Pa s/m: **U_mf = %.3f m/s** "
              "(paper: 0.74 m/s from Ergun, 0.72 m/s measured)" % (plateau, slope, umf)]
    open(os.path.join(out, "umf.md"), "w").write("\n".join(lines) + "\n")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.errorbar(U, dp, yerr=sd, fmt="o", label="lecosim (mean, std)")
    x = np.linspace(0, umf, 10)
    ax.plot(x, slope * x, "k--", lw=0.8)
    ax.axhline(plateau, color="k", ls=":", lw=0.8)
    ax.axvline(umf, color="C3", lw=0.8, label="U_mf = %.3f m/s" % umf)
    ax.axvline(0.72, color="0.5", lw=0.8, ls="-.", label="measured 0.72 m/s")
    ax.set_xlabel("superficial velocity U [m/s]")
    ax.set_ylabel("pressure drop [Pa]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "umf.png"), dpi=110)
    print("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
