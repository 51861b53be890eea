#!/usr/bin/python3
"""Cost per collision against the number of particles, from bench_collision's JSON output.

    build/bench/collision/bench_collision --benchmark_filter='BM_EventQueue/[0-9]+/30/30/1/0/1/' \
        --benchmark_out=run1.json --benchmark_out_format=json
    bench/collision/plot_scaling.py run1.json [run2.json ...] -o docs/performance/collision_scaling.png

Each run is one set of points (the machine's speed varies between runs); the reference curve is
c log N through the fastest 1e3 point, the issue's bound for the growth (docs/collision.md, section 7).

    build/bench/collision/bench_collision --latency > latency.txt
    bench/collision/plot_scaling.py run1.json ... --latency latency.txt -o collision_scaling.png

With --latency (the machine's random-read latency against the size of the data read), a second
figure, <output>_memory.png, puts the event-phase cost against the engine's data (counter
working_set_mb) next to that latency, and the script fits cost = a + m x latency(data): a is the
cost with the data in the nearest cache, m the memory reads per collision that wait in full.
Only the size sweep is plotted: default skin, v_rms 0.3 m/s, mu 0.3, spatial order, sort on. The
lower panel shows the collisions per particle and step (counter coll_per_step / N), which tells
whether the beds of different sizes are in the same state: a cost per collision compares like with
like only where they are.
"""
import argparse
import json
import math
import os
import re
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SWEEP = re.compile(r"^BM_EventQueue/(\d+)/30/30/1/0/1/")
LATENCY = re.compile(r"^latency\s+([0-9.eE+]+) MB\s+([0-9.eE+]+) ns")


def read_run(path):
    """{particles: (ns per collision, event-phase ns per collision, collisions per particle and
    step or None, engine data MB or None)} of one benchmark run."""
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
            points[n] = (total, events if events is not None else total, per_particle, b.get("working_set_mb"))
    if not points:
        sys.exit(f"plot_scaling: no size-sweep rows (BM_EventQueue/N/30/30/1/0/1) in '{path}'")
    return points


def read_latency(paths):
    """[(MB, ns)] sorted by size, the median reading of each size over the files (lines
    'latency <MB> MB <ns> ns' of bench_collision --latency). The median, not the fastest: the share
    of a shared cache that one process gets changes from minute to minute, and the sweep's runs
    met the typical share, not the best one."""
    readings = {}
    for path in paths:
        try:
            with open(path) as f:
                lines = f.readlines()
        except OSError as e:
            sys.exit(f"plot_scaling: cannot read latency file '{path}': {e}")
        for line in lines:
            m = LATENCY.match(line)
            if m:
                readings.setdefault(float(m.group(1)), []).append(float(m.group(2)))
    if len(readings) < 2:
        sys.exit(f"plot_scaling: fewer than two 'latency <MB> MB <ns> ns' lines in {', '.join(paths)} "
                 "(the output of bench_collision --latency)")
    return sorted((mb, statistics.median(ns)) for mb, ns in readings.items())


def latency_at(curve, mb):
    """The latency curve at mb, linear in log(size) between its points, its end values beyond."""
    if mb <= curve[0][0]:
        return curve[0][1]
    for (m0, t0), (m1, t1) in zip(curve, curve[1:]):
        if mb <= m1:
            w = math.log(mb / m0) / math.log(m1 / m0)
            return t0 + w * (t1 - t0)
    return curve[-1][1]


def plot_memory(runs, curve, output):
    """Event-phase cost against the engine's data, with the latency there, and the least-squares
    fit of cost = a + m x latency over all points of all runs."""
    pts = [(p[3], p[1]) for run in runs for p in run.values() if p[3] is not None]
    data_mb = {n: p[3] for run in runs for n, p in run.items() if p[3] is not None}  # the same in every run
    if len(data_mb) < 2:
        print("fewer than two sizes with a working_set_mb counter in the runs: no memory figure")
        return
    xs = [latency_at(curve, mb) for mb, _ in pts]
    ys = [ns for _, ns in pts]
    m, a = statistics.linear_regression(xs, ys)
    rms = math.sqrt(sum((y - a - m * x) ** 2 for x, y in zip(xs, ys)) / len(xs))
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for k, run in enumerate(runs):
        ns = sorted(size for size in run if run[size][3] is not None)
        ax.plot([run[size][3] for size in ns], [run[size][1] for size in ns], "o-", color="C0",
                alpha=0.35 + 0.65 / len(runs), label="event phase, ns per collision" if k == 0 else None)
        if k == 0:
            for size in ns:
                ax.annotate(f"{size:g}", (run[size][3], run[size][1]), textcoords="offset points", xytext=(4, -10),
                            fontsize=7)
    grid = [mb for mb, _ in curve]
    ax.plot(grid, [a + m * t for _, t in curve], "k:", label=f"{a:.0f} ns + {m:.2f} x latency")
    ax.set_xscale("log")
    ax.set_xlabel("engine data, MB (Engine::working_set_bytes)")
    ax.set_ylabel("CPU ns per collision")
    ax.set_ylim(bottom=0)
    ax.grid(True, which="both", alpha=0.3)
    right = ax.twinx()
    right.plot(grid, [t for _, t in curve], "s-", color="C3", alpha=0.6, label="random-read latency")
    right.set_ylabel("random-read latency, ns", color="C3")
    right.set_ylim(bottom=0)
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = right.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, loc="upper left", fontsize=8)
    ax.set_title("event-phase cost and random-read latency against the engine's data")
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    print(f"cost = a + m x latency(data): a = {a:.1f} ns, m = {m:.3f}, rms residual {rms:.1f} ns over "
          f"{len(xs)} points")
    for n in sorted(data_mb):
        print(f"{n}: data {data_mb[n]:.1f} MB, random-read latency there {latency_at(curve, data_mb[n]):.1f} ns")
    print(f"wrote {output}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="bench_collision --benchmark_out JSON files")
    ap.add_argument("-o", "--output", default="collision_scaling.png", help="figure file (PNG)")
    ap.add_argument("--latency", nargs="+", metavar="FILE", help="bench_collision --latency outputs")
    args = ap.parse_args()
    runs = [read_run(p) for p in args.runs]
    curve = read_latency(args.latency) if args.latency else None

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
    if curve:
        stem, ext = os.path.splitext(args.output)
        plot_memory(runs, curve, f"{stem}_memory{ext or '.png'}")


if __name__ == "__main__":
    main()
