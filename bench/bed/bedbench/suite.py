"""The benchmark of the 3D column (issue 21): what is measured, in which windows, in one run.

Parts (--parts):
  column        the 3D column of cases/wachem2001/run --strategy 3D (17,562 hard spheres,
                0.0898 x 0.008 x 0.5 m, dt 1e-4 s, the default 3D mesh), started up untimed, then
                timed `repeat` times: best and median, per phase in wall and CPU time, peak memory
  instructions  callgrind on the column's start-up state: instructions per gas step and phase,
                and the profile (bedbench/instructions.py); with terms and scaling, theirs too
  baselines     LIGGGHTS Hertz at E = 1e7 Pa (particle step 1e-5 s) and at polystyrene's 3e9 Pa
                (1.25e-6 s; short: cost only), from the same settled bed; DPMFoam on the same
                column and bed (cost only); as ratios to the column
  terms         each switchable term in its other state (smoothing, shear force,
                pressure-gradient force, friction, wall friction) against the column in the same
                windows (the reference): timed, and with instructions the functions that run only
                with the term on
  scaling       the same bed in columns 0.5x, 1x, 2x and 4x as wide (bedbench/beds.py): cost per
                simulated second against the particle count, with the fitted exponent
  bed2d         the paper's 2D bed (the default of cases/wachem2001/run), timed in the same run
"""
import json
import math
from dataclasses import dataclass

from . import beds, dpmfoam, instructions, timing
from .common import BEDS, BenchError, say

COLUMN_WIDTH = 0.0898
COLUMN_CELLS = 9                    # the run script's default --cells
SETTLED_3D = BEDS / "settled-3D-N17562-seed2001.data"
COLUMN_OPTIONS = ["--strategy", "3D"]
PARTS = ("column", "instructions", "baselines", "terms", "scaling", "bed2d")
SMOOTHING_LENGTH = 1.5e-3           # m: Lethe's and CFDEM's 1.5 mm (about one d_p)

# name: (label, run options, which state is the term's "on": the variant's or the column's, the
# functions that compute the term (a regular expression over callgrind's names: shown on and off))
TERMS = {
    "smoothing": ("smoothing of the solids and exchange fields, diffusion over L = 1.5 mm",
                  ["--smoothing", "diffusion", "--smoothing-length", f"{SMOOTHING_LENGTH:g}"], "variant",
                  r"[Ss]moothing"),
    "shear_force": ("shear force V div(tau) on the particles", ["--shear-force", "on"], "variant",
                    r"Exchange::computeForces\(|fvc::laplacian<|fvc::div<Foam::Vector"),
    "pressure_gradient_force": ("pressure-gradient force -V grad p off (on in the column)",
                                ["--pressure-gradient-force", "off"], "column",
                                r"Exchange::computeForces\(|fvc::grad<double>"),
    "friction": ("particle-particle friction off: mu 0 (walls keep 0.3)",
                 ["--friction", "0", "--wall-friction", "0.3"], "column", r"louge_impulse|collision::collide\("),
    "wall_friction": ("particle-wall friction off: wall mu 0 (particles keep 0.3)",
                      ["--wall-friction", "0"], "column", r"louge_impulse|do_wall\("),
}
SCALING_FACTORS = (0.5, 1, 2, 4)


@dataclass
class Windows:
    """Simulated seconds of the start-ups and measured parts, and the callgrind windows (gas steps
    after the start-up: the difference of the two runs is counted)."""
    column_start: float = 0.3
    column_time: float = 0.2
    column_repeat: int = 5
    instruction_steps: tuple = (2, 12)
    hertz_start: float = 0.3
    hertz_time: float = 0.1
    hertz_repeat: int = 3
    stiff_start: float = 0.01
    stiff_time: float = 0.01
    dpmfoam_time: float = 0.003
    term_start: float = 0.1
    term_time: float = 0.1
    term_repeat: int = 3
    term_instruction_steps: tuple = (1, 4)
    scaling_start: float = 0.1
    scaling_time: float = 0.1
    scaling_repeat: int = 1
    scaling_instruction_steps: tuple = (1, 4)
    bed2d_start: float = 0.3
    bed2d_time: float = 1.0
    bed2d_repeat: int = 5


SHORT = Windows(column_start=0.02, column_time=0.02, column_repeat=1, instruction_steps=(1, 3),
                hertz_start=0.005, hertz_time=0.005, hertz_repeat=1, stiff_start=0.0005,
                stiff_time=0.0005, dpmfoam_time=0.0003, term_start=0.01, term_time=0.01,
                term_repeat=1, term_instruction_steps=(1, 2), scaling_start=0.01, scaling_time=0.01,
                scaling_repeat=1, scaling_instruction_steps=(1, 2), bed2d_start=0.02, bed2d_time=0.02,
                bed2d_repeat=1)


def fit_exponent(counts, costs):
    """Least-squares b of cost = a N^b over the points (log-log); None with fewer than 2."""
    pts = [(math.log(n), math.log(c)) for n, c in zip(counts, costs) if n and c and c > 0]
    if len(pts) < 2:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    b = sum((x - mx) * (y - my) for x, y in pts) / sxx
    return {"exponent": b, "prefactor": math.exp(my - b * mx), "points": len(pts)}


class Suite:
    def __init__(self, out, solver, windows, parts, bed=SETTLED_3D, extra_options=(), announce=say):
        self.out, self.solver, self.w, self.parts = out, solver, windows, parts
        self.bed, self.extra = bed, list(extra_options)
        self.announce = announce
        self.results = {}
        self.failures = {}
        self._timed = {}          # (options, start, time, repeat) -> timing result
        self._counted = {}        # (name, steps) -> (summary, per-function figures)

    # -- helpers --------------------------------------------------------------------------------
    def attempt(self, key, function):
        """Runs one measurement; a failure is recorded under its key (and reported), not fatal."""
        try:
            return function()
        except BenchError as e:
            self.failures[key] = str(e)
            self.announce(f"[bench] {key}: NOT MEASURED: {e}")
            return None

    def timed(self, key, name, label, options, start, time, repeat, dimension3=True):
        """The timing result of a configuration; one measured once is reused (same options and
        windows: the terms' reference and the scaling's 1x point, say)."""
        options = (COLUMN_OPTIONS if dimension3 else []) + list(options) + self.extra
        cache = (tuple(options), start, time, repeat)
        if cache not in self._timed:
            result = self.attempt(key, lambda: timing.measure(
                timing.Configuration(name, label, options, start, time, repeat), self.out, self.announce))
            if result is None:
                return None
            self._timed[cache] = result
        return self._timed[cache]

    def counted(self, key, measured, steps):
        """Instructions of `measured` (a timing result) from its start-up state, once per state."""
        from pathlib import Path
        cache = (measured["case"], tuple(steps))
        if cache not in self._counted:
            def count():
                name = Path(measured["case"]).parent.name
                result = instructions.count(Path(measured["case"]), measured["start"], self.solver,
                                            self.out / name / f"callgrind-{steps[0]}-{steps[1]}", steps,
                                            measured["best"]["particles"])
                ps = result[0]["per_step"]
                self.announce(f"[bench] {name}: {ps['total'] / 1e6:.1f} M instructions per gas step (exchange "
                              f"{ps['exchange'] / 1e6:.1f} M, particles {ps['particles'] / 1e6:.1f} M, gas "
                              f"{ps['gas'] / 1e6:.1f} M)")
                return result
            result = self.attempt(key, count)
            if result is None:
                return None
            self._counted[cache] = result
        return self._counted[cache]

    # -- parts ----------------------------------------------------------------------------------
    def run(self):
        w = self.w
        column = self.timed("column", "column", "the 3D column: hard spheres (fix hardsphere/louge)", [],
                            w.column_start, w.column_time, w.column_repeat)
        if column:
            self.results["column"] = column
        if "instructions" in self.parts and column:
            counted = self.counted("instructions", column, w.instruction_steps)
            if counted:
                self.results["instructions"] = counted[0]
        if "baselines" in self.parts:
            self.baselines()
        if "terms" in self.parts:
            self.terms()
        if "scaling" in self.parts:
            self.scaling()
        if "bed2d" in self.parts:
            bed2d = self.timed("bed2d", "bed2d", "the paper's 2D bed: strategy A, hard spheres, 3110 particles", [],
                               w.bed2d_start, w.bed2d_time, w.bed2d_repeat, dimension3=False)
            if bed2d:
                self.results["bed2d"] = bed2d
        return self.results, self.failures

    def baselines(self):
        w = self.w
        bed = ["--bed", str(self.bed)]
        runs = {
            "hertz_1e7": ("LIGGGHTS Hertz, E = 1e7 Pa, particle step 1e-5 s",
                          ["--collisions", "hertz", "--stiffness", "1e7", "--particle-dt", "1e-5"] + bed,
                          w.hertz_start, w.hertz_time, w.hertz_repeat),
            "hertz_3e9": ("LIGGGHTS Hertz, E = 3e9 Pa (polystyrene), particle step 1.25e-6 s, cost only",
                          ["--collisions", "hertz", "--stiffness", "3e9", "--particle-dt", "1.25e-6"] + bed,
                          w.stiff_start, w.stiff_time, 1),
        }
        base = self.results.setdefault("baselines", {})
        for name, (label, options, start, time, repeat) in runs.items():
            result = self.timed(f"baselines.{name}", name, label, options, start, time, repeat)
            if result:
                base[name] = result
        result = self.attempt("baselines.dpmfoam", lambda: dpmfoam.measure(
            self.out, self.bed, w.dpmfoam_time, announce=self.announce))
        if result:
            base["dpmfoam"] = result

    def terms(self):
        """Each term against the column measured in the same windows (the reference)."""
        w = self.w
        windows = (w.term_start, w.term_time, w.term_repeat)
        count = "instructions" in self.parts
        reference = self.timed("terms.reference", "term-reference", "the 3D column (the terms' reference)", [],
                               *windows)
        out = self.results.setdefault("terms", {})
        if not reference:
            return
        out["reference"] = {"timed": reference}
        ref_counted = self.counted("terms.reference.instructions", reference, w.term_instruction_steps) \
            if count else None
        if ref_counted:
            out["reference"]["instructions"] = ref_counted[0]
        for name, (label, options, on_in, watch) in TERMS.items():
            entry = {"label": label, "run_options": options, "on_in": on_in}
            timed = self.timed(f"terms.{name}", f"term-{name}", label, options, *windows)
            if not timed:
                entry["failed"] = self.failures[f"terms.{name}"]
                out[name] = entry
                continue
            entry["timed"] = timed
            if ref_counted:
                counted = self.counted(f"terms.{name}.instructions", timed, w.term_instruction_steps)
                if counted:
                    entry["instructions"] = counted[0]
                    off, on = (ref_counted[1], counted[1]) if on_in == "variant" else (counted[1], ref_counted[1])
                    entry["comparison"] = instructions.compare(off, on, watch)
            out[name] = entry

    def scaling(self):
        w = self.w
        windows = (w.scaling_start, w.scaling_time, w.scaling_repeat)
        points = []
        work = self.out / "scaling"
        work.mkdir(parents=True, exist_ok=True)
        for factor in SCALING_FACTORS:
            key = f"scaling.{factor:g}x"
            if factor == 1:
                options, width = [], COLUMN_WIDTH
            else:
                bed_file = work / f"bed-{factor:g}x.data"
                try:
                    particles, width = beds.scaled_bed(self.bed, factor, bed_file)
                except BenchError as e:
                    self.failures[key] = str(e)
                    continue
            cells = max(1, math.ceil(COLUMN_CELLS * factor - 1e-9))
            if factor != 1:
                options = ["--width", f"{width:.10g}", "--particles", str(particles), "--cells", str(cells),
                           "--bed", str(bed_file)]
            result = self.timed(key, f"scale-{factor:g}x", f"the column {factor:g}x as wide", options, *windows)
            if not result:
                continue
            point = {"factor": factor, "width": width, "cells": cells, "particles": result["best"]["particles"],
                     "timed": result}
            if "instructions" in self.parts:
                counted = self.counted(f"{key}.instructions", result, w.scaling_instruction_steps)
                if counted:
                    point["instructions"] = counted[0]
            points.append(point)
        fits = {
            "wall_best": fit_exponent([p["particles"] for p in points],
                                      [p["timed"]["best"]["wall_per_simulated_second"] for p in points]),
            "cpu_best": fit_exponent([p["particles"] for p in points],
                                     [p["timed"]["best"]["cpu_per_simulated_second"] for p in points]),
        }
        if points and all("instructions" in p for p in points):
            fits["instructions"] = fit_exponent([p["particles"] for p in points],
                                                [p["instructions"]["per_step"]["total"] for p in points])
            for phase in ("particles", "exchange", "gas"):
                fits[f"instructions_{phase}"] = fit_exponent(
                    [p["particles"] for p in points], [p["instructions"]["per_step"][phase] for p in points])
        self.results["scaling"] = {"points": points, "fits": fits}


def dump(path, document):
    path.write_text(json.dumps(document, indent=1, default=str) + "\n")
