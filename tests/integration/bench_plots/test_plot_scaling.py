#!/usr/bin/python3
"""bench/collision/plot_scaling.py on synthetic bench_collision JSON: the growth it prints is the
ratio of the event-phase costs given to it (the fastest of repeated rows per size), the figure is
written, and a file without size-sweep rows is refused with a message naming it. With a latency
file: the latency it reads off at each engine data size is the log-linear interpolation, and its
fit cost = a + m x latency is the least-squares line (numpy here), and a file without latency
lines is refused."""
import json
import math
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "..", "bench", "collision", "plot_scaling.py")
out = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(out, exist_ok=True)


MB = {1000: 0.3, 10000: 3.0, 100000: 30.0, 1000000: 300.0}


def row(n, total, events, name_tail="30/30/1/0/1/iterations:300/manual_time", coll_per_step=None):
    r = {"name": f"BM_EventQueue/{n}/{name_tail}", "run_type": "iteration",
         "ns_per_coll": total, "event_ns_per_coll": events}
    if coll_per_step is not None:
        r["coll_per_step"] = coll_per_step
        r["working_set_mb"] = MB[n]
    return r


# two repetitions at 1e3 (the faster one counts), one at 1e4 and 1e5, and rows of other
# benchmarks (another skin, the reference scheme) that must be ignored
# The sweep reaches 1e6: the script reports the range (1e5 / 1e3) and the whole sweep, and
# the collisions per particle and step (the bed's state) as coll_per_step / N.
events = {1000: 300.0, 10000: 410.0, 100000: 620.0, 1000000: 900.0}
per_step = {1000: 420.0, 10000: 4900.0, 100000: 36000.0, 1000000: 250000.0}
rows = [row(1000, 330.0, 300.0, coll_per_step=per_step[1000]), row(1000, 390.0, 350.0, coll_per_step=per_step[1000]),
        row(10000, 450.0, 410.0, coll_per_step=per_step[10000]),
        row(100000, 700.0, 620.0, coll_per_step=per_step[100000]),
        row(1000000, 990.0, 900.0, "30/30/1/0/1/iterations:100/manual_time", coll_per_step=per_step[1000000]),
        row(100000, 50.0, 40.0, "30/10/1/0/1/iterations:300/manual_time"),
        {"name": "BM_Reference/3110/30/30/1/0/1/iterations:10/manual_time", "run_type": "iteration",
         "ns_per_coll": 1e5, "event_ns_per_coll": 1e5}]
good = os.path.join(out, "sweep.json")
with open(good, "w") as f:
    json.dump({"benchmarks": rows}, f)
png = os.path.join(out, "scaling.png")
if os.path.exists(png):
    os.remove(png)
r = subprocess.run([sys.executable, SCRIPT, good, "-o", png], capture_output=True, text=True)
assert r.returncode == 0, r.stderr
expected = f"event phase 100000/1000 = {events[100000] / events[1000]:.2f} (log N: {math.log(1e5) / math.log(1e3):.2f})"
assert expected in r.stdout, (expected, r.stdout)
whole = f"event phase 1000000/1000 = {events[1000000] / events[1000]:.2f} (log N: {math.log(1e6) / math.log(1e3):.2f})"
assert whole in r.stdout, (whole, r.stdout)
state = "collisions per particle and step: " + ", ".join(f"{n}: {per_step[n] / n:.3f}" for n in sorted(per_step))
assert state in r.stdout, (state, r.stdout)
assert os.path.getsize(png) > 1000, "figure not written"

# the memory figure: latency readings at 1, 4, 16, 64 MB in three files (the median counts)
lat = {1.0: 5.0, 4.0: 20.0, 16.0: 60.0, 64.0: 160.0}
lat_files = []
for k, scale in enumerate((1.5, 1.0, 0.8)):
    path = os.path.join(out, f"latency{k}.txt")
    with open(path, "w") as f:
        f.write("random-read latency on this machine (one thread, CPU time, 64-byte lines):\n")
        for mb, ns in lat.items():
            f.write(f"latency {mb:8.1f} MB {ns * scale:8.1f} ns\n")
    lat_files.append(path)
mem_png = os.path.join(out, "scaling_memory.png")
if os.path.exists(mem_png):
    os.remove(mem_png)
r = subprocess.run([sys.executable, SCRIPT, good, "-o", png, "--latency", *lat_files], capture_output=True, text=True)
assert r.returncode == 0, r.stderr
sizes, lats = np.array(sorted(lat)), np.array([lat[m] for m in sorted(lat)])


def expected_latency(mb):  # linear in log(size), the end values beyond the measured sizes
    return float(np.interp(np.log(mb), np.log(sizes), lats))


for n in events:
    line = f"{n}: data {MB[n]:.1f} MB, random-read latency there {expected_latency(MB[n]):.1f} ns"
    assert line in r.stdout, (line, r.stdout)
x = np.array([expected_latency(MB[n]) for n in sorted(events)])
y = np.array([events[n] for n in sorted(events)])
m_fit, a_fit = np.polyfit(x, y, 1)
fit = f"cost = a + m x latency(data): a = {a_fit:.1f} ns, m = {m_fit:.3f}"
assert fit in r.stdout, (fit, r.stdout)
assert os.path.getsize(mem_png) > 1000, "memory figure not written"
no_lat = os.path.join(out, "no_latency.txt")
with open(no_lat, "w") as f:
    f.write("nothing measured\n")
r = subprocess.run([sys.executable, SCRIPT, good, "-o", png, "--latency", no_lat], capture_output=True, text=True)
assert r.returncode != 0 and "no_latency.txt" in r.stderr and "bench_collision --latency" in r.stderr, r.stderr

bad = os.path.join(out, "no_sweep.json")
with open(bad, "w") as f:
    json.dump({"benchmarks": rows[-2:]}, f)
r = subprocess.run([sys.executable, SCRIPT, bad, "-o", png], capture_output=True, text=True)
assert r.returncode != 0 and "no size-sweep rows" in r.stderr and "no_sweep.json" in r.stderr, (r.returncode, r.stderr)
print("plot_scaling: growth", expected, "; bad input refused:", r.stderr.strip())
