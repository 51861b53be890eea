"""Many runs of cases/wachem2001/run for the study drivers (report, frequency_study, umf_sweep,
performance): each run is a RunSpec (its folder, its ./run options, its simulated time and the
settled bed it starts from).

* Beds first: a run that starts from a settled bed that does not exist gets it made by
  cases/wachem2001/settle (each bed once, however many runs share it), `jobs` at a time.
* Runs complete to their --time (run.json finished, end_time >= --time) are not run again; a run
  that stopped short with a liggghts.restart in its last time folder is continued (--continue);
  any other run is made anew. `jobs` runs at a time, one core each; each run's output goes to
  FOLDER.log.
* Cost: the CPU seconds per simulated second of the complete runs (run.json) estimate what the
  missing ones take (`estimate`), by cost class (dimension, particles, cells, gas step, collision
  model); without a complete run of the class, DEFAULT_CPU_PER_SECOND scaled by the particle count.
"""
import os
import shlex
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.dirname(HERE)
ROOT = os.path.dirname(os.path.dirname(CASE))
RUN = os.path.join(CASE, "run")
SETTLE = os.path.join(CASE, "settle")
sys.path.insert(0, CASE)
sys.path.insert(0, HERE)
import bedstats as bs  # noqa: E402
from bedcase import settings  # noqa: E402
from bedcase.options import BY_DEST, build_parser, given_options, join_negative_values  # noqa: E402
from bedcase.validation import CaseError  # noqa: E402

# CPU s per simulated s measured on this machine (2 cores, shared) with the default settings:
# 2D strategy A, 3110 particles, 9 x 50 cells, dt 1e-4 s: ~20 (docs/performance.md: 16; the
# 2026-12-14 matrix: 30-36 with two runs side by side); the 3D column, 17,562 spheres: ~350.
DEFAULT_CPU_PER_SECOND = {2: (20.0, 3110), 3: (350.0, 17562)}
# settling a bed [CPU s]: 2D about a minute, 3D hard spheres about four (README of the case)
SETTLE_SECONDS = {2: 60.0, 3: 250.0}


def say(text):
    sys.stdout.write("[lecosim] %s\n" % text)   # one write: lines of parallel workers do not interleave
    sys.stdout.flush()


def parse_run_options(options):
    """{dest: checked value} of a list of ./run options (the run's own parser and checks)."""
    ns = build_parser("", "").parse_args(join_negative_values(list(options)))
    given = given_options(ns)
    for flag in ("continue", "no_post"):
        given.pop(flag, None)
    return {dest: BY_DEST[dest].parse(text) for dest, text in given.items()}


class Bed:
    """A settled bed: its file and the ./settle arguments that make it (None: a file that must exist)."""

    def __init__(self, path, settle_args, dimension=2):
        self.path, self.settle_args, self.dimension = os.path.abspath(path), settle_args, dimension

    def exists(self):
        return os.path.isfile(self.path)

    def command(self):
        return [SETTLE] + list(self.settle_args)


def settled_bed(options):
    """The bed a run with these options starts from: the beds/ file of its count and seed for --bed
    settled (the default), the file for --bed FILE, None for --bed loose."""
    values = parse_run_options(options)
    bed = values.get("bed", BY_DEST["bed"].default)
    if bed == "loose":
        return None
    s = settings.resolve_bed(values)
    if bed != "settled":
        return Bed(bed, None, s.dimension)
    s.seed = values.get("seed", BY_DEST["seed"].default)
    s.collisions = values.get("collisions", BY_DEST["collisions"].default)
    args = shlex.split(settings.settle_command(s))[1:]
    return Bed(settings.bed_file_name(s), args, s.dimension)


class RunSpec:
    """One run: folder, ./run options (not --time, --out, --name, --continue), simulated time,
    the bed it needs (settled_bed of the options unless given) and labels for the drivers."""

    def __init__(self, folder, options, end_time, bed="auto", labels=None):
        self.folder = os.path.abspath(folder)
        self.options = [str(o) for o in options]
        self.end_time = float(end_time)
        self.labels = dict(labels or {})
        self.bed = settled_bed(self.options) if bed == "auto" else bed

    @property
    def name(self):
        return os.path.basename(self.folder)

    def state(self):
        if bs.run_complete(self.folder, self.end_time):
            return "complete"
        times = [d for d in os.listdir(self.folder) if _is_number(d) and float(d) > 0] if os.path.isdir(self.folder) else []
        if times and os.path.isfile(os.path.join(self.folder, max(times, key=float), "liggghts.restart")) \
                and os.path.isfile(os.path.join(self.folder, "run.json")):
            return "continue"
        return "new"

    def command(self, state=None):
        state = state or self.state()
        cmd = [RUN] + self.options + ["--time", repr(self.end_time), "--out", self.folder, "--name", self.name]
        return cmd + ["--continue"] if state == "continue" else cmd

    def simulated_so_far(self):
        r = bs.read_run_json(self.folder) if os.path.isdir(self.folder) else None
        try:
            return float(r["end_time"]) if r and r.get("finished") else 0.0
        except (KeyError, TypeError, ValueError):
            return 0.0

    def cost_class(self):
        v = parse_run_options(self.options)
        s = settings.resolve_bed(v)
        return (s.dimension, s.particles, v.get("cells", 9), v.get("depth_cells", 1), v.get("dt", 1e-4),
                v.get("collisions", "hardsphere"), v.get("stiffness") if v.get("collisions") == "hertz" else None)


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


# ---------------------------------------------------------------------------------- cost
def measured_costs(specs):
    """{cost class: CPU s per simulated s} from the complete runs among specs (their run.json)."""
    sums = {}
    for spec in specs:
        r = bs.read_run_json(spec.folder) if os.path.isdir(spec.folder) else None
        if not (r and r.get("finished") and r.get("cpu_seconds") and r.get("end_time")):
            continue
        key = spec.cost_class()
        c, t = sums.get(key, (0.0, 0.0))
        sums[key] = (c + float(r["cpu_seconds"]), t + float(r["end_time"]))
    return {k: c / t for k, (c, t) in sums.items() if t > 0}


def cpu_per_second(spec, costs):
    key = spec.cost_class()
    if key in costs:
        return costs[key], "measured"
    base, count = DEFAULT_CPU_PER_SECOND[key[0]]
    scale = key[1] / float(count) * (key[2] * key[3] / 9.0) ** 0.3 * (1e-4 / key[4])
    return base * max(scale, 0.05), "default"


def estimate(specs, jobs):
    """What running specs costs: {'done_cpu_s', 'done_wall_s' (of the complete runs), 'todo_cpu_s',
    'todo_runs', 'settle_cpu_s', 'wall_estimate_s' (todo / jobs), 'measured_classes'}."""
    costs = measured_costs(specs)
    done_cpu = done_wall = todo = 0.0
    todo_runs = 0
    for spec in specs:
        r = bs.read_run_json(spec.folder) if os.path.isdir(spec.folder) else None
        if r and r.get("finished"):
            done_cpu += float(r.get("cpu_seconds") or 0)
            done_wall += float(r.get("wall_seconds") or 0)
        left = spec.end_time - spec.simulated_so_far()
        if spec.state() != "complete" and left > 0:
            todo += left * cpu_per_second(spec, costs)[0]
            todo_runs += 1
    beds = missing_beds(specs)
    settle = sum(SETTLE_SECONDS[b.dimension] for b in beds)
    return {"done_cpu_s": done_cpu, "done_wall_s": done_wall, "todo_cpu_s": todo, "todo_runs": todo_runs,
            "settle_cpu_s": settle, "beds_to_settle": len(beds),
            "wall_estimate_s": (todo + settle) / max(1, jobs), "measured_classes": len(costs)}


def hours(seconds):
    return "%.1f h" % (seconds / 3600.0) if seconds >= 5400 else "%.0f min" % (seconds / 60.0)


# ------------------------------------------------------------------------------------ running
def missing_beds(specs):
    seen, out = set(), []
    for spec in specs:
        b = spec.bed
        if b is None or b.exists() or b.path in seen or spec.state() == "complete":
            continue
        seen.add(b.path)
        out.append(b)
    return out


def _pool(items, jobs, work):
    """work(item) for every item, `jobs` at a time (threads around subprocesses)."""
    items = list(items)
    lock = threading.Lock()
    results = []

    def worker():
        while True:
            with lock:
                if not items:
                    return
                item = items.pop(0)
            r = work(item)
            with lock:
                results.append((item, r))

    threads = [threading.Thread(target=worker) for _ in range(max(1, min(jobs, len(items) or 1)))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    return results


def settle_beds(beds, jobs, log_dir):
    """Makes the missing beds (each ./settle's output in log_dir/<bed>.settle.log); returns the ones
    that failed."""
    failed = []
    for b in beds:
        if b.settle_args is None:
            raise CaseError("bed %s does not exist and no ./settle command makes it" % b.path)

    def work(b):
        os.makedirs(os.path.dirname(b.path), exist_ok=True)
        os.makedirs(log_dir, exist_ok=True)
        log = os.path.join(log_dir, os.path.splitext(os.path.basename(b.path))[0] + ".settle.log")
        say("settling %s: %s" % (os.path.relpath(b.path, ROOT), " ".join(b.command()[1:])))
        t0 = time.time()
        with open(log, "w") as f:
            rc = subprocess.call(b.command(), stdout=f, stderr=subprocess.STDOUT, cwd=ROOT)
        say("  %s %s in %.0f s (log %s)" % (os.path.basename(b.path), "settled" if rc == 0 else "FAILED", time.time() - t0, log))
        return rc

    for b, rc in _pool(beds, jobs, work):
        if rc != 0 or not b.exists():
            failed.append(b)
    return failed


def run_all(specs, jobs, dry_run=False):
    """Settles the missing beds, then makes every run not complete, `jobs` at a time (module
    docstring). Returns {'ran': [...], 'failed': [...], 'complete': [...], 'skipped': [...]} of
    RunSpecs (skipped: their bed could not be made)."""
    specs = list(specs)
    complete = [s for s in specs if s.state() == "complete"]
    todo = [s for s in specs if s.state() != "complete"]
    beds = missing_beds(todo)
    est = estimate(specs, jobs)
    say("%d run(s): %d complete, %d to make (%d to continue); %d bed(s) to settle; estimated %s of wall time "
        "with --jobs %d (%s CPU)" % (len(specs), len(complete), len(todo), sum(1 for s in todo if s.state() == "continue"),
                                      len(beds), hours(est["wall_estimate_s"]), jobs, hours(est["todo_cpu_s"] + est["settle_cpu_s"])))
    if dry_run:
        for b in beds:
            print("  " + " ".join(shlex.quote(c) for c in [os.path.relpath(b.command()[0], ROOT)] + b.command()[1:]))
        for s in todo:
            cmd = s.command()
            print("  " + " ".join(shlex.quote(c) for c in [os.path.relpath(cmd[0], ROOT)] + cmd[1:]))
        return {"ran": [], "failed": [], "complete": complete, "skipped": []}
    log_dir = os.path.dirname(todo[0].folder) if todo else ROOT
    failed_beds = {b.path for b in settle_beds(beds, jobs, log_dir)}
    skipped = [s for s in todo if s.bed is not None and s.bed.path in failed_beds]
    todo = [s for s in todo if s not in skipped]
    # the longest first, so that the last runs do not leave a core idle for long
    costs = measured_costs(specs)
    todo.sort(key=lambda s: -(s.end_time - s.simulated_so_far()) * cpu_per_second(s, costs)[0])
    counter = {"n": 0}

    def work(spec):
        state = spec.state()
        os.makedirs(os.path.dirname(spec.folder), exist_ok=True)
        t0 = time.time()
        with open(spec.folder + ".log", "a" if state == "continue" else "w") as log:
            rc = subprocess.call(spec.command(state), stdout=log, stderr=subprocess.STDOUT, cwd=ROOT)
        counter["n"] += 1
        say("  [%d/%d] %s: %s in %.0f s%s" % (counter["n"], len(todo), spec.name, "done" if rc == 0 else "FAILED",
                                             time.time() - t0, "" if rc == 0 else " (log %s.log)" % spec.folder))
        return rc

    results = _pool(todo, jobs, work)
    failed = [s for s, rc in results if rc != 0]
    for b in failed_beds:
        say("bed %s could not be settled: its runs were skipped" % b)
    return {"ran": [s for s, rc in results if rc == 0], "failed": failed, "complete": complete, "skipped": skipped}


def seeds_argument(text, option="--seeds"):
    """'2001 2002 2003' or '2001,2002' as a list of ints (a clear error otherwise)."""
    parts = text.replace(",", " ").split()
    try:
        seeds = [int(p) for p in parts]
    except ValueError:
        raise CaseError("%s '%s': not a list of whole numbers (e.g. \"2001 2002 2003\")" % (option, text))
    if not seeds or any(s < 0 or s > 2 ** 31 - 1 for s in seeds) or len(set(seeds)) != len(seeds):
        raise CaseError("%s '%s': give distinct seeds in [0, 2147483647]" % (option, text))
    return seeds


def numbers_argument(text, option, low=None, high=None):
    parts = text.replace(",", " ").split()
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise CaseError("%s '%s': not a list of numbers" % (option, text))
    if not values:
        raise CaseError("%s '%s': empty" % (option, text))
    for v in values:
        if (low is not None and v < low) or (high is not None and v > high):
            raise CaseError("%s '%s': %g lies outside [%s, %s]" % (option, text, v, low, high))
    return values


def velocity_text(U):
    """U as run folders name it: 0.9, 1.0 (at least one decimal), 0.05."""
    text = "%g" % U
    return text if "." in text or "e" in text else text + ".0"
