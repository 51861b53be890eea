"""Instructions per gas step (callgrind), deterministic whatever the machine's load.

From a start-up state (a case written at its start time), two continued runs of lecosimFoam under
`valgrind --tool=callgrind`, `short` and `long` gas steps: the difference of the two is the cost
of `long - short` steps without the start-up (reading the mesh and restart, MPI_Init). The split
follows the calls `main` makes in its time loop:

  exchange   particleCoupling::updateGasFraction + updateExchange (the coupler: gas fraction,
             forces, momentum sources, and the translation to and from OpenFOAM)
  particles  particleCoupling::evolveParticles (LIGGGHTS: the collision fix, the force fix)
  output     Time::run (function objects: the bed monitor), Time::write, particleCoupling::write
  gas        everything else main calls, and main itself: the PIMPLE loop (momentum assembly,
             pressure solves), the gas fraction's interpolation and d/dt, the inlet velocity

(the solver's clocks put the gas-fraction interpolation and the inlet into "other"; the
instruction split counts them as gas, where they belong).
"""
import re
import shutil

from .callgrind_profile import Profile, callee_split, per_step
from .common import BenchError, foam_environment, run_logged, why_failed

PHASE_PATTERNS = {
    "exchange": r"^Foam::particleCoupling::update(GasFraction|Exchange)\(",
    "particles": r"^Foam::particleCoupling::evolveParticles\(",
    "output": r"^Foam::Time::(run|write|writeObject|writeNow)\(|^Foam::particleCoupling::write\(|"
              r"^Foam::bedMonitor::",
}
# the wrappers around main, left out of the profiles
WRAPPERS = re.compile(r"^(main|\(below main\)|0x[0-9a-f]+|__libc_start|_start$|_dl_)")


def short_name(function, width=90):
    """A function's name without its argument list and template arguments, for tables."""
    name = function.replace("(anonymous namespace)::", "")
    name = re.sub(r" \[clone [^\]]*\]$", "", name)
    # drop template arguments <...> (nested), then the argument list
    while True:
        shorter = re.sub(r"<[^<>]*>", "", name)
        if shorter == name:
            break
        name = shorter
    name = re.sub(r"\(.*\)( const)?$", "()", name)
    return name if len(name) <= width else name[:width - 3] + "..."


def _set_end_time(control_dict, end):
    text = control_dict.read_text()
    changed, n = re.subn(r"(?m)^(\s*endTime\s+)[^;]*;", lambda m: f"{m.group(1)}{end:.10g};", text)
    if n != 1:
        raise BenchError(f"{control_dict}: no single 'endTime' entry to set")
    control_dict.write_text(changed)


def _read_entry(control_dict, key):
    m = re.search(rf"(?m)^\s*{key}\s+([^;\s]+)\s*;", control_dict.read_text())
    if not m:
        raise BenchError(f"{control_dict}: no '{key}' entry")
    return float(m.group(1))


def _copy_state(case, start, target):
    """The case at its start-up time only: 0/, the start-up time folder, constant/, system/ and
    the LIGGGHTS inputs (the measured continuations' later times left out)."""
    shutil.rmtree(target, ignore_errors=True)
    target.mkdir(parents=True)
    times = [p for p in case.iterdir() if p.is_dir() and _is_time(p.name)]
    at_start = [p for p in times if abs(float(p.name) - start) <= 1e-9 + 1e-6 * start]
    if not at_start:
        raise BenchError(f"{case}: no time folder at the start-up time {start} s")
    for p in case.iterdir():
        if p.is_dir() and _is_time(p.name) and p not in at_start and p.name != "0":
            continue
        if p.name in ("postProcessing", "plots") or p.name.startswith("processor"):
            continue
        (shutil.copytree if p.is_dir() else shutil.copy2)(p, target / p.name)
    (target / "post").mkdir(exist_ok=True)


def _is_time(name):
    try:
        float(name)
        return True
    except ValueError:
        return False


def run_callgrind(case, start, steps, solver, work):
    """One continuation of `steps` gas steps of the start-up case under callgrind; its Profile."""
    target = work / f"steps{steps}"
    _copy_state(case, start, target)
    control = target / "system" / "controlDict"
    dt = _read_entry(control, "deltaT")
    _set_end_time(control, start + steps * dt)
    out = target / "callgrind.out"
    log = target / "log.callgrind"
    rc = run_logged(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", solver],
                    log, cwd=target, env=foam_environment())
    if rc != 0 or not out.is_file():
        raise BenchError(f"lecosimFoam under callgrind failed (exit {rc}): {why_failed(log, target)} (see {log})")
    return Profile(out)


def count(case, start, solver, work, steps=(2, 12), particles=None, top=30):
    """Instructions per gas step of the window between `steps[0]` and `steps[1]` steps after the
    start-up state in `case`; per phase, per particle for the exchange, and the profile."""
    if shutil.which("valgrind") is None:
        raise BenchError("valgrind not found (Debian package valgrind): no instruction counts")
    short_steps, long_steps = steps
    if not 0 < short_steps < long_steps:
        raise BenchError(f"instruction windows {steps}: need 0 < short < long gas steps")
    short = run_callgrind(case, start, short_steps, solver, work)
    long = run_callgrind(case, start, long_steps, solver, work)
    window = long_steps - short_steps
    mains = long.find(r"^main$")
    if not mains:
        raise BenchError(f"{long.path}: no function 'main' (is lecosimFoam built with symbols?)")
    loop = callee_split(short, long, "main", window)
    main_self = (long.self_cost.get("main", 0) - short.self_cost.get("main", 0)) / window
    phases = {name: 0.0 for name in PHASE_PATTERNS}
    phases["gas"] = main_self
    found = {name: [] for name in PHASE_PATTERNS}
    for callee, cost in loop.items():
        for name, pattern in PHASE_PATTERNS.items():
            if re.search(pattern, callee or ""):
                phases[name] += cost
                if cost:
                    found[name].append(callee)
                break
        else:
            phases["gas"] += cost
    for name in ("exchange", "particles"):
        if not found[name]:
            raise BenchError(f"{long.path}: main calls no function matching {PHASE_PATTERNS[name]}; "
                             f"the phase split of bench/bed/bedbench/instructions.py needs updating")
    functions = per_step(short, long, window)
    total = sum(phases.values())
    result = {
        "steps": [short_steps, long_steps],
        "start_time": start,
        "per_step": {"total": total, **phases},
        "phase_functions": {k: sorted(short_name(f) for f in v) for k, v in found.items()},
        "profile_inclusive": top_functions(functions, "inclusive", top),
        "profile_self": top_functions(functions, "self", top),
        "callgrind_files": [str(short.path), str(long.path)],
    }
    if particles:
        result["particles"] = particles
        result["exchange_per_particle"] = phases["exchange"] / particles
        result["particles_per_particle"] = phases["particles"] / particles
    return result, functions


def top_functions(functions, key, top):
    rows = [(f, v[key], v["calls"]) for f, v in functions.items()
            if f and not WRAPPERS.match(f) and v[key] > 0]
    rows.sort(key=lambda r: -r[1])
    return [{"function": short_name(f), "full_name": f, "per_step": round(c, 1), "calls_per_step": round(n, 3)}
            for f, c, n in rows[:top]]


# a function evaluated only with a term on counts as the term's when it costs at least this per step
ONLY_THRESHOLD = 50000.0


def is_term_function(row):
    """A row of compare()'s only_with_term that is the term's work (not lazy symbol binding or a
    few events of the bed's motion that fell into one window)."""
    return row["per_step_on"] >= ONLY_THRESHOLD and not WRAPPERS.match(row["function"])


def compare(off, on, watch=None, top=12, threshold=1000.0, only_threshold=ONLY_THRESHOLD):
    """What a switched term costs per gas step: the functions evaluated with the term on and not
    at all with it off (calls per step 0 off, at least `only_threshold` instructions per step on:
    a few wall collisions that happen in one window and not in the other are the bed's motion, not
    the term), the largest differences of self cost, the work per call, and the functions `watch`
    (a regular expression: where the term is computed) on and off. `off`, `on`: the per-function
    figures of count()."""
    only_on = []
    for f, v in on.items():
        if not f or WRAPPERS.match(f):
            continue
        calls_off = off.get(f, {}).get("calls", 0.0)
        if v["calls"] > 0 and calls_off == 0 and v["inclusive"] >= only_threshold:
            only_on.append({"function": short_name(f), "calls_per_step_on": round(v["calls"], 3),
                            "calls_per_step_off": 0, "per_step_on": round(v["inclusive"], 1)})
    only_on.sort(key=lambda r: -r["per_step_on"])
    # keep the outermost: a function whose cost is all inside another listed one adds nothing new
    differences = []
    for f in set(on) | set(off):
        if not f or WRAPPERS.match(f):
            continue
        d = on.get(f, {}).get("self", 0.0) - off.get(f, {}).get("self", 0.0)
        if abs(d) >= threshold:
            differences.append({"function": short_name(f), "self_per_step_difference": round(d, 1),
                                "calls_per_step_on": round(on.get(f, {}).get("calls", 0.0), 3),
                                "calls_per_step_off": round(off.get(f, {}).get("calls", 0.0), 3)})
    differences.sort(key=lambda r: -abs(r["self_per_step_difference"]))
    # work per call: a term computed inline changes what a call costs, the bed's motion how many
    # calls there are (collisions, re-predictions)
    per_call = []
    for f in set(on) & set(off):
        a, b = off[f], on[f]
        if not f or WRAPPERS.match(f) or a["calls"] < 1 or b["calls"] < 1:
            continue
        d = b["self"] / b["calls"] - a["self"] / a["calls"]
        if abs(d * b["calls"]) >= threshold:
            per_call.append({"function": short_name(f), "self_per_call_on": round(b["self"] / b["calls"], 2),
                             "self_per_call_off": round(a["self"] / a["calls"], 2),
                             "calls_per_step_on": round(b["calls"], 3), "calls_per_step_off": round(a["calls"], 3)})
    per_call.sort(key=lambda r: -abs((r["self_per_call_on"] - r["self_per_call_off"]) * r["calls_per_step_on"]))
    watched = []
    if watch:
        rx = re.compile(watch)
        for f in sorted(set(on) | set(off)):
            if not f or not rx.search(f):
                continue
            a, b = off.get(f, {}), on.get(f, {})
            if not a.get("calls") and not b.get("calls"):
                continue

            def call_cost(v):
                return round(v["self"] / v["calls"], 2) if v.get("calls") else None
            watched.append({"function": short_name(f), "calls_per_step_on": round(b.get("calls", 0.0), 3),
                            "calls_per_step_off": round(a.get("calls", 0.0), 3),
                            "self_per_call_on": call_cost(b), "self_per_call_off": call_cost(a),
                            "inclusive_per_step_on": round(b.get("inclusive", 0.0), 1),
                            "inclusive_per_step_off": round(a.get("inclusive", 0.0), 1)})
    return {"only_with_term": only_on[:top], "self_differences": differences[:top], "per_call": per_call[:top],
            "watched": watched}
