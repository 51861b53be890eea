"""A callgrind output file (valgrind --tool=callgrind, event Ir) read into self costs, call edges
and inclusive costs per function, and the difference of two such profiles per gas step.

Why the file and not callgrind_annotate: the phase split of a gas step needs the costs of the
calls `main` makes (the time loop's statements), which callgrind_annotate's per-function totals
mix up when a phase function is also called from elsewhere (a monitor inside Time::run, say).
The file holds every call edge with its inclusive cost (format: valgrind's callgrind format
specification, "Calltree Profile Format").
"""
import re
from collections import defaultdict

_NAME = re.compile(r"^\((\d+)\)(?:\s(.*))?$")


class Profile:
    """self_cost[f], calls[(caller, callee)] = [count, inclusive cost], inclusive(f)."""

    def __init__(self, path):
        self.path = path
        self.self_cost = defaultdict(int)
        self.calls = defaultdict(lambda: [0, 0])
        self.total = None
        self._read(path)
        self._inclusive = None
        self._call_counts = None

    def _read(self, path):
        names = {}

        def name(text):
            m = _NAME.match(text)
            if not m:
                return text
            if m.group(2) is not None:
                names[m.group(1)] = m.group(2)
            return names.get(m.group(1), text)

        fn, cfn, pending_call = None, None, None
        with open(path, errors="replace") as f:
            for line in f:
                line = line.rstrip("\n")
                if not line:
                    continue
                c = line[0]
                if c.isdigit() or c in "+-*":
                    cost = line.split()
                    value = int(cost[1]) if len(cost) > 1 else 0
                    if pending_call is not None:
                        edge = self.calls[(fn, cfn)]
                        edge[0] += pending_call
                        edge[1] += value
                        pending_call = None
                    else:
                        self.self_cost[fn] += value
                elif line.startswith("fn="):
                    fn = name(line[3:])
                elif line.startswith("cfn="):
                    cfn = name(line[4:])
                elif line.startswith("calls="):
                    pending_call = int(line[6:].split()[0])
                elif line.startswith("totals:") or line.startswith("summary:"):
                    self.total = int(line.split()[1])
                # ob=, fl=, fi=, fe=, cob=, cfi=, cfl=: files and objects, not needed here

    def inclusive(self, function):
        """Self cost plus the inclusive cost of every call it makes (recursive calls counted once:
        the callee's edge already holds them)."""
        if self._inclusive is None:
            inc = defaultdict(int, self.self_cost)
            for (caller, callee), (_, cost) in self.calls.items():
                if caller != callee:
                    inc[caller] += cost
            self._inclusive = inc
        return self._inclusive.get(function, 0)

    def functions(self):
        return set(self.self_cost) | {c for _, c in self.calls}

    def callees(self, caller):
        """{callee: (calls, inclusive cost)} of the calls `caller` makes."""
        return {callee: tuple(v) for (c, callee), v in self.calls.items() if c == caller}

    def call_count(self, function):
        """Calls of `function` from other functions (recursive calls left out)."""
        if self._call_counts is None:
            counts = defaultdict(int)
            for (caller, callee), (n, _) in self.calls.items():
                if caller != callee:
                    counts[callee] += n
            self._call_counts = counts
        return self._call_counts.get(function, 0)

    def find(self, pattern):
        """The functions whose name matches the regular expression `pattern`."""
        rx = re.compile(pattern)
        return sorted(f for f in self.functions() if f and rx.search(f))


def per_step(short, long, steps):
    """Per-step figures of the window between two runs from the same state, `steps` gas steps
    apart: a function -> (calls, self, inclusive) per step, and the edges of main."""
    def diff(a, b):
        return (b - a) / steps
    out = {}
    for f in short.functions() | long.functions():
        out[f] = {
            "calls": diff(short.call_count(f), long.call_count(f)),
            "self": diff(short.self_cost.get(f, 0), long.self_cost.get(f, 0)),
            "inclusive": diff(short.inclusive(f), long.inclusive(f)),
        }
    return out


def callee_split(short, long, caller, steps):
    """{callee: inclusive cost per step} of the calls `caller` makes, window of `steps` steps."""
    a, b = short.callees(caller), long.callees(caller)
    return {callee: (b.get(callee, (0, 0))[1] - a.get(callee, (0, 0))[1]) / steps
            for callee in set(a) | set(b)}
