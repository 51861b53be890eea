"""The options of cases/wachem2001/run: one table of every option with its valid range or choices,
its default and its meaning, from which the command line (argparse, --help) and the checks are
made. Values are read as text and checked here, so that a bad value gets the project's message
("--np '0' is not a number of MPI ranks >= 1") rather than argparse's.

Defaults marked "preset" come from the bed preset (presets.py) or from --case FILE.
"""
import argparse
import json
import re

from .presets import DEFAULT_DEPTH_CELLS_3D, PRESETS, STRATEGIES
from .validation import CaseError, Range, parse_choice

INF = float("inf")


class Option:
    """One option: its flag, a Range or a list of choices (or kind 'flag', 'text', 'path'), its
    default (None: from the preset or derived, as `default_text` says) and a line of help.
    `on_continue`: whether --continue may change it (otherwise it must be the run's own value);
    `settle`: an option of ./settle too (the bed and its collision model)."""

    def __init__(self, flag, spec, default, help, default_text=None, on_continue=False, settle=False):
        self.flag, self.spec, self.default, self.help = flag, spec, default, help
        self.dest = flag[2:].replace("-", "_")
        self.default_text = default_text
        self.on_continue, self.settle = on_continue, settle

    @property
    def kind(self):
        if isinstance(self.spec, Range):
            return "range"
        if isinstance(self.spec, (list, tuple)):
            return "choice"
        return self.spec  # 'flag', 'text', 'path'

    def valid_text(self):
        if self.kind == "range":
            return self.spec.describe()
        if self.kind == "choice":
            return "one of " + ", ".join(str(c) for c in self.spec)
        return {"flag": "a switch", "text": "a name", "path": "a path"}[self.kind]

    def parse(self, raw):
        """The checked value of `raw` (text from the command line, or a value of a --case file)."""
        if self.kind == "range":
            return self.spec.parse(self.flag, raw)
        if self.kind == "choice":
            text = parse_choice(self.flag, raw, [str(c) for c in self.spec], self.help_what())
            return int(text) if all(isinstance(c, int) for c in self.spec) else text
        if self.kind == "flag":
            if not isinstance(raw, bool):
                raise CaseError("%s: %r is not true or false" % (self.flag, raw))
            return raw
        text = str(raw)
        if not text.strip():
            raise CaseError("%s '%s' is empty; give %s" % (self.flag, text, self.valid_text()))
        if self.kind == "text" and any(c in text for c in "/\\\n\"'"):
            raise CaseError("%s '%s' is not a name: no slashes, quotes or newlines" % (self.flag, text))
        return text

    def help_what(self):
        """What the value is, for messages: the help's first words ('porosity strategy')."""
        return self.help.split(":")[0].split(" (")[0].split(";")[0]


ON_OFF = ("on", "off")

# Where a default is None the text says where it comes from.
OPTIONS = [
    # --- the case and its bed
    Option("--preset", sorted(PRESETS), None, "bed preset: " + "; ".join("%s: %s" % (k, v["what"]) for k, v in sorted(PRESETS.items())),
           "column-3D for --strategy 3D or --dimension 3, else paper-2D", settle=True),
    Option("--case", "path", None, "a case dictionary (JSON object) whose keys are option names without the "
           "dashes (\"width\": 0.05, \"particles\": 5000, ...); options on the command line override it",
           "none", settle=True),
    Option("--strategy", list(STRATEGIES), None, "porosity strategy: A (eq. 17), B (eq. 19, nu 0.89), C (eq. 17, "
           "ideal packing count), XuYu (eq. 18), 3D (true volume fraction of the spheres, the 3D column)",
           "the preset's: A (paper-2D), C (paper-C-4080), 3D (column-3D)", settle=True),
    Option("--dimension", [2, 3], None, "dimension of the particles: 2 (centres in a plane, the paper's bed) or 3",
           "3 for strategy 3D, else 2", settle=True),
    Option("--width", Range("a column width", 0, 10, "m", low_open=True), None, "column width (x) [m]", "preset: 0.0898", settle=True),
    Option("--height", Range("a column height", 0, 100, "m", low_open=True), None, "column height (y) [m]", "preset: 0.5", settle=True),
    Option("--depth", Range("a column depth", 0, 10, "m", low_open=True), None,
           "column depth (z) [m], 3D only (the 2D bed is one particle diameter deep)", "preset: 0.008 in 3D", settle=True),
    Option("--diameter", Range("a particle diameter", 0, 1, "m", low_open=True), None, "particle diameter d_p [m]", "preset: 1.545e-3", settle=True),
    Option("--density", Range("a particle density", 0, 1e5, "kg/m3", low_open=True), None, "particle density [kg/m3]", "preset: 1150", settle=True),
    Option("--particles", Range("a particle count", 1, 10**8, integer=True), None,
           "number of particles (or give --mass)",
           "preset: 3110 (A, B, XuYu), the ideal packing's 3910 (C), 4080 (paper-C-4080), 17562 = 39 g (3D)", settle=True),
    Option("--mass", Range("a bed mass", 0, 1e4, "kg", low_open=True), None,
           "total particle mass [kg]: the count is mass / (density pi d_p^3 / 6), rounded", "preset: 0.039 in 3D", settle=True),
    Option("--gas-density", Range("a gas density", 0, 1e4, "kg/m3", low_open=True), None, "gas density [kg/m3]", "preset: 1.28 (air)"),
    Option("--gas-viscosity", Range("a gas viscosity", 0, 10, "Pa s", low_open=True), None, "gas dynamic viscosity [Pa s]", "preset: 1.7e-5"),
    Option("--seed", Range("a seed", 0, 2**31 - 1, integer=True), 2001, "seed of the loose rows the settled (or loose) bed comes from", settle=True),
    Option("--bed", "path", "settled", "initial bed: settled (beds/settled-....data, made by ./settle), loose (rows "
           "that fall at the start of the run) or a LIGGGHTS data file"),
    # --- the gas
    Option("--U", Range("a superficial velocity", 0, 30, "m/s"), 0.9,
           "superficial gas velocity at the distributor [m/s] (incompressible gas: below Mach 0.1)"),
    Option("--cells", Range("a number of gas cells across the column", 1, 10000, integer=True), 9,
           "gas cells across the width (9: the paper's 9.97 mm); rows chosen for square cells in x-y"),
    Option("--depth-cells", Range("a number of gas cells across the depth", 1, 1000, integer=True), None,
           "gas cells across the depth, 3D only (the 2D bed has one)", "%d in 3D (presets.DEFAULT_DEPTH_CELLS_3D)" % DEFAULT_DEPTH_CELLS_3D),
    Option("--front-back", ["noSlip", "slip"], None, "gas condition on the front and back walls, 3D only",
           "noSlip in 3D (2D: empty)"),
    Option("--drag", ["WenYu", "Gidaspow"], "WenYu", "drag law (WenYu: eqs. 4-6)"),
    Option("--averaging", ["areaWeighted", "centreCounting"], "areaWeighted",
           "solids averaging (area weighting by default: centre counting's jumps give ten times the pressure noise)"),
    Option("--smoothing", ["none", "diffusion"], None, "smoothing of the solids fraction and exchange fields "
           "(couplingProperties smoothing; written only when given)", "the solver's"),
    Option("--smoothing-length", Range("a smoothing length", 0, 1, "m", low_open=True), None,
           "smoothing length [m] of --smoothing diffusion (couplingProperties smoothingLength)", "the solver's"),
    Option("--coupling", ["conservative", "paper"], None, "momentum coupling: conservative (the gas receives minus "
           "the particles' force) or paper (section 2.3; couplingProperties coupling; written only when given)", "the solver's"),
    Option("--pressure-gradient-force", list(ON_OFF), "on", "the -V grad p term of the particle force (eq. 1)"),
    Option("--shear-force", list(ON_OFF), "off", "the V div(tau) term of the particle force (negligible, section 2.1)"),
    Option("--momentum-predictor", list(ON_OFF), None, "PIMPLE's momentumPredictor (off: the velocity from the two "
           "pressure correctors, 30 % less gas time, docs/performance.md)", "off (a continued run keeps its own)", on_continue=True),
    Option("--pressure-solver", ["sparseCholesky", "PCG"], None, "p solver: sparseCholesky (direct, one rank) or PCG "
           "(DIC to 1e-6 Pa; the only choice with --np > 1)", "sparseCholesky on one rank, PCG on more", on_continue=True),
    # --- the particles
    Option("--collisions", ["hardsphere", "hertz", "none"], "hardsphere",
           "collision model: hardsphere (fix hardsphere/louge, the paper's), hertz (LIGGGHTS' Hertz), none (walls only)", settle=True),
    Option("--restitution", Range("a coefficient of restitution", 0, 1), 0.9, "e of particle-particle and particle-wall collisions", settle=True),
    Option("--friction", Range("a friction coefficient", 0, 10), 0.3, "mu of particle-particle and particle-wall collisions", settle=True),
    Option("--wall-friction", Range("a friction coefficient", 0, 10), None,
           "mu of particle-wall collisions of the hard-sphere fix", "--friction", settle=True),
    Option("--rest-velocity", Range("a resting-contact speed", 0, 1, "m/s"), 0.01,
           "resting-contact speed of the hard-sphere fix [m/s]; 0 turns the rule off", settle=True),
    Option("--wake-acceleration", Range("a wake-up acceleration", 0, 1e3, "m/s^2", low_open=True), 1.0,
           "wake_acceleration of the hard-sphere fix [m/s^2]: a particle comes to rest only where its net acceleration "
           "presses it onto its support by more than this, and wakes when that acceleration changes by more"),
    Option("--tangential-restitution", Range("a tangential restitution", 0, 1), 0.33,
           "xi of particle-particle and particle-wall collisions of the hard-sphere fix (the paper gives none)"),
    Option("--tc-duration", Range("a TC-model contact duration", 0, 1e-2, "s"), 1e-5,
           "contact duration of the hard-sphere fix's TC model [s] (a collision within it of the last is elastic); 0 turns it off"),
    Option("--stiffness", Range("a Young's modulus", 0, 1e12, "Pa", low_open=True), 1e7,
           "Young's modulus of the hertz (and none) model [Pa]"),
    Option("--particle-dt", Range("a particle time step", 0, 1e-2, "s", low_open=True), None,
           "LIGGGHTS step of the hertz and none models [s]; a whole fraction of --dt",
           "1e-5 (hertz, none); the gas step for hardsphere"),
    # --- time and output
    Option("--time", Range("a simulated time", 0, 1e4, "s", low_open=True), 4.0, "simulated time [s]", on_continue=True),
    Option("--dt", Range("a gas time step", 0, 1e-2, "s", low_open=True), 1e-4,
           "gas time step [s]; also the particle step of the hard-sphere fix (the paper's 1e-4)"),
    Option("--write-interval", Range("a write interval", 0, 1e4, "s", low_open=True), None,
           "OpenFOAM write interval [s] (fields and liggghts.restart)", "a tenth of --time, at least 0.01 s"),
    Option("--dump-interval", Range("a dump interval", 0, 1e4, "s", low_open=True), 0.02,
           "interval of LIGGGHTS' particle dumps, post/particles_*.vtk [s]; a whole number of particle steps"),
    Option("--np", Range("a number of MPI ranks", 1, integer=True), 1,
           "MPI ranks (decomposePar into slabs of whole rows, --decomposition); LIGGGHTS on every rank in "
           "its slab (--particle-decomposition)", on_continue=True),
    Option("--particle-decomposition", ["slabs", "master"], None,
           "placement of the particles on --np N > 1 ranks (couplingProperties particleDecomposition): slabs (LIGGGHTS on every rank, "
           "in the gas's slabs of rows; the hard-sphere fix with parallel ghosts, not exact: its cross-boundary "
           "mismatches are counted, docs/parallel_collisions.md) or master (rank 0 alone, the gas alone decomposed: "
           "the serial fix, exact)", "with --np > 1: slabs for --collisions hertz, master for the hard-sphere fix (the exact "
           "placement of each)", on_continue=True),
    Option("--decomposition", ["balanced", "equal"], None,
           "cut of the gas rows into the slabs of --np N > 1 ranks (decomposePar method manual, whole rows, rank 0 at "
           "the bottom): balanced (each slab about 1/N of the initial bed's particles, as LIGGGHTS runs on every rank "
           "with the particles of its slab) or equal (equal numbers of rows)",
           "balanced with --np > 1; equal with --particle-decomposition master", on_continue=True),
    Option("--name", "text", None, "run name", "STRATEGY-U<U>-COLLISIONS (C4080-... for paper-C-4080)"),
    Option("--out", "path", None, "run folder", "cases/wachem2001/runs/NAME"),
    Option("--continue", "flag", False, "go on from the last written time of the run in NAME/--out up to --time", on_continue=True),
    Option("--no-post", "flag", False, "no plots at the end", on_continue=True),
]

BY_DEST = {o.dest: o for o in OPTIONS}


def build_parser(description, epilog, options=OPTIONS, prog="cases/wachem2001/run"):
    """argparse with every option as text (checked afterwards) and defaults of None, so that the
    options given are known (a --continue must not change the run's settings)."""
    ap = argparse.ArgumentParser(prog=prog, usage="%(prog)s [options]", description=description, epilog=epilog,
                                 formatter_class=argparse.RawDescriptionHelpFormatter, allow_abbrev=False)
    for o in options:
        default = o.default_text if o.default is None else o.default
        text = "%s; valid: %s; default: %s" % (o.help, o.valid_text(), "off" if o.kind == "flag" else default)
        if o.kind == "flag":
            ap.add_argument(o.flag, dest=o.dest, action="store_true", default=None, help=text)
        else:
            ap.add_argument(o.flag, dest=o.dest, metavar=o.dest.upper(), default=None, help=text.replace("%", "%%"))
    return ap


def join_negative_values(argv, options=OPTIONS):
    """['--diameter', '-1e-3'] as ['--diameter=-1e-3']: argparse takes '-1e-3' for an option, and the
    value must reach the range check ("--diameter '-1e-3' is not a particle diameter in (0, 1] m")."""
    valued = {o.flag for o in options if o.kind != "flag"}
    out, i = [], 0
    while i < len(argv):
        if argv[i] in valued and i + 1 < len(argv) and re.match(r"^-[\d.]", argv[i + 1]):
            out.append("%s=%s" % (argv[i], argv[i + 1]))
            i += 2
        else:
            out.append(argv[i])
            i += 1
    return out


def given_options(namespace, options=OPTIONS):
    """{dest: raw text} of the options given on the command line."""
    return {o.dest: getattr(namespace, o.dest) for o in options if getattr(namespace, o.dest) is not None}


def read_case_file(path, options=OPTIONS):
    """{dest: value} of a --case JSON file; unknown keys are an error listing the valid ones."""
    try:
        with open(path) as f:
            data = json.load(f)
    except OSError as e:
        raise CaseError("--case '%s': cannot read it (%s)" % (path, e.strerror))
    except ValueError as e:
        raise CaseError("--case '%s' is not valid JSON: %s" % (path, e))
    if not isinstance(data, dict):
        raise CaseError("--case '%s': the file must hold one JSON object of option names and values" % path)
    valid = {o.dest: o for o in options if o.dest not in ("case", "continue", "out", "name")}
    out = {}
    for key, value in data.items():
        dest = key.lstrip("-").replace("-", "_")
        if dest not in valid:
            raise CaseError("--case '%s': unknown key '%s'; valid: %s" % (path, key, ", ".join(sorted(valid))))
        out[dest] = value
    return out
