#!/usr/bin/python3
"""Cost per collision against the number of particles, from bench_collision's JSON output.

    build/bench/collision/bench_collision --benchmark_filter='BM_EventQueue/[0-9]+/30/30/1/0/1/' \
        --benchmark_out=run1.json --benchmark_out_format=json
    bench/collision/plot_scaling.py run1.json [run2.json ...] -o docs/performance/collision_scaling.png

Each run is one set of points (the machine's speed varies between runs); the reference curve is
c log N through the fastest 1e3 point, the issue's bound for the growth (docs/collision.md, section 7).
Only the size sweep is plotted: default skin, v_rms 0.3 m/s, mu 0.3, spatial order, sort on. The
lower panel shows the collisions per particle and step (counter coll_per_step / N), which tells
whether the beds of different sizes are in the same state: a cost per collision compares like with
like only where they are.
"""
import argparse
import json
import math
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SWEEP = re.compile(r"^BM_EventQueue/(\d+)/30/30/1/0/1/")


def read_run(path):
    """{particles: (ns per collision, event-phase ns per collision, collisions per particle and
    step or None)} of one benchmark run."""
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_scaling: cannot read benchmark JSON '{path}': {e}")
    points = {}
    for b in data.get("benchmarks", []):
        m = SWEEP.match(b.get("name", ""))
        if not m or b.get("run_type", "iteration") != "iteration":
            continue
        n = int(m.group(1))
        total, events = b.get("ns_per_coll"), b.get("event_ns_per_coll")
        if total is None:
            sys.exit(f"plot_scaling: '{path}' has no ns_per_coll counter in {b['name']}")
        best = points.get(n)
        per_particle = b["coll_per_step"] / n if "coll_per_step" in b else None
        if best is None or total < best[0]:
            points[n] = (total, events if events is not None else total, per_particle)
    if not points:
        sys.exit(f"plot_scaling: no size-sweep rows (BM_EventQueue/N/30/30/1/0/1) in '{path}'")
    return points


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="bench_collision --benchmark_out JSON files")
    ap.add_argument("-o", "--output", default="collision_scaling.png", help="figure file (PNG)")
    args = ap.parse_args()
    runs = [read_run(p) for p in args.runs]

    fig, (ax, ax_state) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 6.0), height_ratios=(2.2, 1))
    for k, run in enumerate(runs):
        ns = sorted(run)
        ax.plot(ns, [run[n][1] for n in ns], "o-", color="C0", alpha=0.35 + 0.65 / len(runs),
                label="event phase" if k == 0 else None)
        ax.plot(ns, [run[n][0] for n in ns], "s--", color="C1", alpha=0.35 + 0.65 / len(runs),
                label="with the copy out" if k == 0 else None)
    smallest = min(min(run) for run in runs)
    base = min(run[smallest][1] for run in runs if smallest in run)
    largest = max(max(run) for run in runs)
    grid = [smallest * (largest / smallest) ** (i / 40) for i in range(41)]
    ax.plot(grid, [base * math.log(n) / math.log(smallest) for n in grid], "k:",
            label=f"log N growth from N = {smallest}")
    # the state of the bed is the same in every run (deterministic), so one curve
    state = {n: p[2] for run in runs for n, p in run.items() if p[2] is not None}
    if state:
        ns = sorted(state)
        ax_state.plot(ns, [state[n] for n in ns], "o-", color="C2")
    ax_state.set_ylabel("collisions per\nparticle and step")
    ax_state.set_ylim(bottom=0)
    ax_state.grid(True, which="both", alpha=0.3)
    ax_state.set_xscale("log")
    ax_state.set_xlabel("particles N (dense 2D bed, area fraction 0.72)")
    ax.set_ylabel("CPU ns per collision")
    ax.set_ylim(bottom=0)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title(f"lecosim collision engine, {len(runs)} run(s)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    # the range (1e3 to 1e5), and the whole sweep when it reaches further
    ends = sorted({n for n in (100000, largest) if n > smallest})
    for k, run in enumerate(runs):
        for n in ends:
            ratio = run[n][1] / run[smallest][1] if smallest in run and n in run else float("nan")
            print(f"run {k + 1}: event phase {n}/{smallest} = {ratio:.2f} (log N: "
                  f"{math.log(n) / math.log(smallest):.2f})")
    if state:
        print("collisions per particle and step: " + ", ".join(f"{n}: {state[n]:.3f}" for n in sorted(state)))
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
