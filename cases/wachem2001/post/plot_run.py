#!/usr/bin/env python3
"""Plots of one wachem2001 run from postProcessing/lecosim/bed.csv: pressure drop and pressure
fluctuation at 45 mm (the paper's Fig. 6), horizontally averaged gas fraction at 45 mm (Fig. 8),
bed height (Fig. 9), translational and rotational energy of the particles (Fig. 4), and where the
wall time goes. Writes CASE/plots/*.png and CASE/plots/summary.txt. Runs at the end of
cases/wachem2001/run and on its own over existing output:

    /usr/bin/python3 cases/wachem2001/post/plot_run.py cases/wachem2001/runs/NAME [--transient 0.5]
"""
import argparse
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_bed_csv(case):
    path = os.path.join(case, "postProcessing", "lecosim", "bed.csv")
    if not os.path.exists(path):
        raise SystemExit("plot_run.py: %s not found (did lecosimFoam run in %s?)" % (path, case))
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.size < 2:
        raise SystemExit("plot_run.py: %s has fewer than two samples" % path)
    return data


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--transient", type=float, default=None,
                    help="start-up time discarded before averaging [s] (default: 0.5 s or a quarter of the run)")
    a = ap.parse_args()
    out = os.path.join(a.case, "plots")
    os.makedirs(out, exist_ok=True)

    d = read_bed_csv(a.case)
    t = d["time"]
    end = t[-1]
    transient = a.transient if a.transient is not None else min(0.5, 0.25 * end)
    keep = t >= transient
    p45 = d["p_45mm"]
    lines = ["run: %s" % os.path.abspath(a.case),
             "simulated time: %.3f s; start-up transient discarded: %.3f s" % (end, transient)]
    if keep.sum() > 1:
        lines += [
            "time-averaged pressure drop: %.1f Pa (std %.1f Pa); experiment 480 Pa" % (d["pressureDrop"][keep].mean(), d["pressureDrop"][keep].std()),
            "pressure fluctuation at 45 mm: std %.1f Pa" % p45[keep].std(),
            "bed height: mean %.4f m, std %.4f m; experiment at 0.9 m/s 0.120 +- 0.019 m" % (d["bedHeight"][keep].mean(), d["bedHeight"][keep].std()),
            "gas fraction at 45 mm: mean %.3f" % d["gasFraction_45mm"][keep].mean(),
        ]
    wall = {k: d[k][keep if keep.sum() > 1 else slice(None)].mean() for k in ("wallGas", "wallParticles", "wallExchange")}
    per_step = sum(wall.values())
    lines.append("wall time per gas step: %.3f ms (gas %.3f, particles %.3f, exchange %.3f ms)"
                 % (1e3 * per_step, 1e3 * wall["wallGas"], 1e3 * wall["wallParticles"], 1e3 * wall["wallExchange"]))

    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    ax[0].plot(t, d["pressureDrop"], lw=0.8)
    ax[0].axhline(480, color="k", ls="--", lw=0.8, label="experiment 480 Pa")
    ax[0].set_ylabel("pressure drop [Pa]")
    ax[1].plot(t, p45 - (p45[keep].mean() if keep.any() else p45.mean()), lw=0.8)
    ax[1].set_ylabel("p(45 mm) - mean [Pa]")
    ax[2].plot(t, d["gasFraction_45mm"], lw=0.8)
    ax[2].set_ylabel("gas fraction at 45 mm")
    ax[3].plot(t, d["bedHeight"], lw=0.8)
    ax[3].set_ylabel("bed height [m]")
    ax[3].set_xlabel("time [s]")
    for x in ax:
        x.axvspan(t[0], transient, color="0.92", lw=0)
    ax[0].legend(loc="best", fontsize=8)
    fig.suptitle("wachem2001 bed: Figs. 6, 8, 9 of van Wachem et al. (2001); grey: start-up, not averaged")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "bed.png"), dpi=110)

    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.semilogy(t, np.maximum(d["kineticEnergy"], 1e-30), label="translational")
    ax.semilogy(t, np.maximum(d["rotationalEnergy"], 1e-30), label="rotational")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("energy [J]")
    ax.legend()
    ax.set_title("particle energies (Fig. 4)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "energy.png"), dpi=110)

    with open(os.path.join(out, "summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print("plots in %s" % out)


if __name__ == "__main__":
    sys.exit(main())
