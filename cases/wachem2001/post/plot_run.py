#!/usr/bin/env python3
"""Plots of one wachem2001 run: pressure drop and pressure fluctuation at 45 mm (the paper's Fig. 6),
translational and rotational energy of the particles (Fig. 4). Writes CASE/plots/*.png and
CASE/plots/summary.txt. Runs at the end of cases/wachem2001/run and on its own over existing output:

    /usr/bin/python3 cases/wachem2001/post/plot_run.py cases/wachem2001/runs/NAME [--transient 0.5]
"""
import argparse
import glob
import os
import re
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_probes(case):
    """Time and pressure per probe of the wallPressure function object, with probe heights."""
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "wallPressure", "*", "p")))
    if not files:
        raise SystemExit("plot_run.py: no postProcessing/wallPressure/*/p in %s (did the solver run?)" % case)
    heights, rows = [], []
    for f in files:  # one folder per (re)start time
        for line in open(f):
            m = re.match(r"#\s*Probe\s+\d+\s+\(([^)]*)\)", line)
            if m and f == files[0]:
                heights.append(float(m.group(1).split()[1]))
            elif line.strip() and not line.startswith("#"):
                rows.append([float(v) for v in line.split()])
    data = np.array(rows)
    return data[:, 0], data[:, 1:], np.array(heights)


def read_energies(case):
    """Step, translational and rotational kinetic energy from LIGGGHTS' thermo rows in log.liggghts."""
    path = os.path.join(case, "log.liggghts")
    if not os.path.exists(path):
        return None
    header, rows = None, []
    for line in open(path):
        w = line.split()
        if w[:1] == ["Step"]:
            header = w
        elif header and len(w) == len(header):
            try:
                rows.append([float(v) for v in w])
            except ValueError:
                pass
    if not rows:
        return None
    data = np.unique(np.array(rows), axis=0)
    return {name: data[:, i] for i, name in enumerate(header)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--transient", type=float, default=None,
                    help="start-up time discarded before averaging [s] (default: 0.5 s or a quarter of the run)")
    a = ap.parse_args()
    out = os.path.join(a.case, "plots")
    os.makedirs(out, exist_ok=True)

    t, p, h = read_probes(a.case)
    end = t[-1]
    transient = a.transient if a.transient is not None else min(0.5, 0.25 * end)
    keep = t >= transient
    i5, i45, itop = int(np.argmin(abs(h - 0.005))), int(np.argmin(abs(h - 0.045))), int(np.argmax(h))
    drop = p[:, i5] - p[:, itop]
    lines = ["run: %s" % os.path.abspath(a.case),
             "simulated time: %.3f s; start-up transient discarded: %.3f s" % (end, transient)]
    if keep.sum() > 1:
        lines.append("time-averaged pressure drop (5 mm to top): %.1f Pa (std %.1f Pa); experiment 480 Pa"
                     % (drop[keep].mean(), drop[keep].std()))
        fluct = p[keep, i45] - p[keep, i45].mean()
        lines.append("pressure fluctuation at 45 mm: std %.1f Pa" % fluct.std())

    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].plot(t, drop, lw=0.8)
    ax[0].axhline(480, color="k", ls="--", lw=0.8, label="experiment 480 Pa")
    ax[0].axvspan(0, transient, color="0.9", label="start-up (discarded)")
    ax[0].set_ylabel("pressure drop [Pa]")
    ax[0].legend(loc="best", fontsize=8)
    ax[1].plot(t, p[:, i45] - p[keep, i45].mean() if keep.any() else p[:, i45], lw=0.8)
    ax[1].set_ylabel("p(45 mm) - mean [Pa]")
    ax[1].set_xlabel("time [s]")
    fig.suptitle("wall pressure (Fig. 6 of van Wachem et al. 2001)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "pressure.png"), dpi=120)

    e = read_energies(a.case)
    if e and "KinEng" in e:
        dt = 1e-5
        m = re.search(r"^\s*timestep\s+(\S+)", open(os.path.join(a.case, "in.liggghts")).read() +
                      "".join(open(f).read() for f in glob.glob(os.path.join(a.case, "in.collisions.*"))), re.M)
        if m:
            dt = float(m.group(1))
        fig, ax = plt.subplots(figsize=(8, 3.5))
        ax.semilogy(e["Step"] * dt, np.maximum(e["KinEng"], 1e-30), label="translational")
        if "c_rke" in e:
            ax.semilogy(e["Step"] * dt, np.maximum(e["c_rke"], 1e-30), label="rotational")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("energy [J]")
        ax.legend()
        ax.set_title("particle energies (Fig. 4)")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "energy.png"), dpi=120)

    with open(os.path.join(out, "summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print("plots in %s" % out)


if __name__ == "__main__":
    sys.exit(main())
