"""Timed runs of one configuration of the bed through cases/wachem2001/run, on one core.

A start-up run to `start` is not timed (the bed leaves its initial packing); the run then goes on
for `time` simulated seconds from it, `repeat` times from copies of the same start-up state, and
each continuation is measured: the solver's own clocks (postProcessing/lecosim/performance.json:
wall and CPU time of the time loop and of each phase per gas step, peak resident memory), the
collision statistics of the hard-sphere fix (post/collisions.txt), the load average before and
after. The best run (least wall time) is the figure least disturbed by other work; the median is
what to expect (the project's VM varies by up to 1.35x between runs by itself).
"""
import json
import os
import shutil
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from .common import RUN, BenchError, say, load_average, median, run_logged, why_failed

PHASES = ("gas", "exchange", "particles", "other")
# performance.json keys copied into every run's figures
SOLVER_KEYS = ["wall_per_simulated_second", "peak_memory_mb", "gas_steps", "simulated_time",
               "wall_seconds", "cpu_seconds"] + \
              [f"{p}_ms" for p in PHASES] + [f"{p}_cpu_ms" for p in PHASES]


@dataclass
class Configuration:
    """One configuration of the bed: options of cases/wachem2001/run and the measuring windows."""
    name: str                     # key in the results (e.g. "column", "hertz_1e7")
    label: str                    # what it is, for the report
    run_options: list = field(default_factory=list)
    start: float = 0.3            # untimed start-up [s]
    time: float = 1.0             # measured simulated time per run [s]
    repeat: int = 1


def solver_processes(case):
    """lecosimFoam processes running in the case directory."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            if (entry / "comm").read_text().strip() != "lecosimFoam":
                continue
            if Path(os.readlink(entry / "cwd")).resolve() == case.resolve():
                found.append(entry)
        except OSError:
            continue
    return found


class PeakMemoryPoll(threading.Thread):
    """Largest VmHWM [MB] of lecosimFoam in `case`, polled from /proc: a check on the figure the
    solver reports itself."""

    def __init__(self, case):
        super().__init__(daemon=True)
        self.case, self.peak_mb, self.done = case, 0.0, threading.Event()

    def run(self):
        while not self.done.is_set():
            for proc in solver_processes(self.case):
                try:
                    for line in (proc / "status").read_text().splitlines():
                        if line.startswith("VmHWM:"):
                            self.peak_mb = max(self.peak_mb, float(line.split()[1]) / 1024.0)
                except OSError:
                    pass
            self.done.wait(0.5)


def collision_statistics(case, start_step):
    """Means over the measured window of the hard-sphere fix's statistics (post/collisions.txt,
    blocks of 100 particle steps): collisions per step, the most collisions of one particle in a
    step, particles brought to rest by the per-particle cap per step. None without the file (the
    soft-sphere models have no collision events)."""
    path = case / "post" / "collisions.txt"
    if not path.is_file():
        return None
    rows = {}
    for line in path.read_text().splitlines():
        words = line.split()
        if not words or line.startswith("#"):
            continue
        step = int(float(words[0]))
        if step > start_step + 99:   # blocks wholly after the start-up
            rows[step] = [float(w) for w in words[1:]]
    if not rows:
        return None
    blocks = list(rows.values())
    return {
        "collisions_per_step": sum(b[0] for b in blocks) / len(blocks),
        "most_collisions_of_one_particle": max(b[1] for b in blocks),
        "cap_rests_per_step": sum(b[4] for b in blocks) / len(blocks) if len(blocks[0]) > 4 else None,
        "blocks": len(blocks),
    }


def measure_continuation(case, start, end, log):
    """One measured continuation of the start-up case in `case` up to `end`; its figures."""
    poll = PeakMemoryPoll(case)
    poll.start()
    load_before = load_average()
    t0 = time.monotonic()
    rc = run_logged([RUN, "--continue", "--time", f"{end:.10g}", "--out", case, "--no-post"], log)
    wall_total = time.monotonic() - t0
    poll.done.set()
    poll.join()
    if rc != 0:
        raise BenchError(f"the measured run failed (exit {rc}): {why_failed(log, case)} (see {log})")
    performance_file = case / "postProcessing" / "lecosim" / "performance.json"
    if not performance_file.is_file():
        raise BenchError(f"{performance_file} missing: the solver wrote no performance summary")
    solver = json.loads(performance_file.read_text())
    if abs(solver["start_time"] - start) > 1e-9 + 1e-6 * start:
        raise BenchError(f"{performance_file}: the run started at t = {solver['start_time']} s, "
                         f"not at the start-up's {start} s")
    record = json.loads((case / "run.json").read_text()) if (case / "run.json").is_file() else {}
    particle_dt = record.get("particle_dt") or record.get("dt") or 1e-4
    figures = {key: solver.get(key) for key in SOLVER_KEYS}
    simulated = figures["simulated_time"]
    figures.update({
        "cpu_per_simulated_second": solver["cpu_seconds"] / simulated if simulated else None,
        "peak_memory_polled_mb": round(poll.peak_mb, 1),
        "wall_seconds_with_startup": round(wall_total, 2),
        "particles": record.get("particles"),
        "collisions": collision_statistics(case, round(start / particle_dt)),
        "load_average_before": load_before,
        "load_average_after": load_average(),
    })
    return figures


def measure(config, out, announce=say):
    """The start-up and `config.repeat` measured continuations of `config`, in `out`/<name>/;
    the figures of every run, the best run and the medians."""
    base = out / config.name
    case = base / "case"
    base.mkdir(parents=True, exist_ok=True)
    end = config.start + config.time
    announce(f"[bench] {config.name}: start-up 0 -> {config.start:g} s (not timed): {config.label}")
    startup = ["--time", f"{config.start:.10g}", "--write-interval", f"{config.start:.10g}",
               "--out", case, "--no-post"] + config.run_options
    t0 = time.monotonic()
    rc = run_logged([RUN] + startup, base / "log.startup")
    if rc != 0:
        raise BenchError(f"the start-up run failed (exit {rc}): {why_failed(base / 'log.startup', case)} "
                         f"(see {base / 'log.startup'})")
    startup_wall = time.monotonic() - t0
    runs = []
    for k in range(config.repeat):
        # each measured run in a copy: the start-up state stays as it was (for callgrind)
        measured = base / f"case-run{k + 1}"
        shutil.rmtree(measured, ignore_errors=True)
        shutil.copytree(case, measured)
        label = "" if config.repeat == 1 else f" (run {k + 1} of {config.repeat})"
        announce(f"[bench] {config.name}: measured {config.start:g} -> {end:g} s{label}")
        figures = measure_continuation(measured, config.start, end, base / f"log.measured{k + 1}")
        runs.append(figures)
        announce(f"[bench]   {figures['wall_per_simulated_second']:.2f} s wall, "
                 f"{figures['cpu_per_simulated_second']:.2f} s CPU per simulated second, "
                 f"load {figures['load_average_before'][0]:.2f} before")
    return summarize(config, runs, startup_wall, case)


def summarize(config, runs, startup_wall, case):
    best = min(runs, key=lambda r: r["wall_per_simulated_second"])
    numeric = [k for k, v in runs[0].items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
    medians = {k: median([r[k] for r in runs]) for k in numeric}
    return {
        "name": config.name,
        "label": config.label,
        "run_options": [str(o) for o in config.run_options],
        "start": config.start,
        "time": config.time,
        "repeat": config.repeat,
        "startup_wall_seconds": round(startup_wall, 2),
        "case": str(case),
        "best": best,
        "median": medians,
        "runs": runs,
    }
