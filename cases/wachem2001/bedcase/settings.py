"""From the options given (command line, --case file) to the run's complete, checked settings:
the bed preset filled in, the particle count, the gas mesh, the time steps, the run folder and the
initial bed. Every cross-check of several values is here; each refusal names the option, the value
and what would be valid. Nothing is written while settings are made.
"""
import math
import os
import subprocess
import types

from . import loose_bed, presets
from .options import BY_DEST
from .validation import CaseError, require

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))   # cases/wachem2001
ROOT = os.path.dirname(os.path.dirname(HERE))
BEDS = os.path.join(HERE, "beds")

# Densest packings: a bed that does not fit the column even at these is refused
RANDOM_CLOSE_PACKING = 0.64                   # spheres in 3D
HEXAGONAL_PACKING_2D = math.pi / (2 * math.sqrt(3))   # discs in a plane (0.9069)
HARDSPHERE_STEP_DEFAULT_SOFT = 1e-5           # s, LIGGGHTS step of the hertz and none models
BED_KEYS = ("width", "height", "depth", "diameter", "density", "gas_density", "gas_viscosity")


def sphere_volume(d):
    return math.pi * d ** 3 / 6


def build_dir():
    return os.environ.get("LECOSIM_BUILD") or os.path.join(ROOT, "build")


def strategy_count(strategy, width, diameter, depth):
    """The count of the strategy's rule for a bed of the paper's height at minimum fluidization
    (0.09 m, solids fraction 0.525): lecosim-bed-count, the coupler's arithmetic (docs/coupler.md)."""
    tool = os.path.join(build_dir(), "bin", "lecosim-bed-count")
    if not os.access(tool, os.X_OK):
        raise CaseError("%s not found: build first with ./lecosim build" % tool)
    cmd = [tool, "--strategy", strategy, "--width", repr(width), "--diameter", repr(diameter), "--depth", repr(depth)]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        raise CaseError("lecosim-bed-count failed: %s" % p.stderr.strip())
    return int(p.stdout.strip())


def monitor_sample_interval():
    """The bed monitor's sampleInterval [s] in the case's templates (the function object in
    controlDict, or the monitor dictionary of couplingProperties), or None."""
    from . import foamdict
    for rel, key in (("system/controlDict", "functions/lecosim/sampleInterval"),
                     ("constant/couplingProperties", "monitor/sampleInterval")):
        path = os.path.join(HERE, "template", rel)
        text = foamdict.get_entry(path, key) if os.path.exists(path) else None
        if text is not None:
            try:
                return float(text)
            except ValueError:
                raise CaseError("template/%s: %s '%s' is not a number" % (rel, key, text))
    return None


def bed_file_name(s):
    """beds/settled-....data for this bed: the paper's 2D beds keep their names
    (settled-N3110-seed2001.data); the 3D column's are settled-3D-N17562-seed2001.data; the
    collision model (when not the hard-sphere fix in 3D) and every bed value that differs from
    the preset's are part of the name."""
    parts = ["settled"]
    base = presets.PRESETS[s.preset]
    if s.dimension == 3:
        parts.append("3D")
        if s.collisions != "hardsphere":
            parts.append("hertz")   # hertz and none runs: LIGGGHTS' Hertz walls and contacts
    parts.append("N%d" % s.particles)
    for key, tag in (("width", "W"), ("height", "H"), ("depth", "D"), ("diameter", "d"), ("density", "rho")):
        if base.get(key) is not None and getattr(s, key) != base[key]:
            parts.append("%s%.6g" % (tag, getattr(s, key)))
    parts.append("seed%d" % s.seed)
    return os.path.join(BEDS, "-".join(parts) + ".data")


def settle_command(s):
    """The ./settle command that makes this run's settled bed."""
    cmd = ["cases/wachem2001/settle"]
    if s.dimension == 3:
        cmd += ["--strategy", "3D"]
        if s.collisions != "hardsphere":
            cmd += ["--collisions", "hertz"]
    cmd += ["--particles", str(s.particles), "--seed", str(s.seed)]
    base = presets.PRESETS[s.preset]
    for key in ("width", "height", "depth", "diameter", "density"):
        if base.get(key) is not None and getattr(s, key) != base[key]:
            cmd += ["--" + key, "%.9g" % getattr(s, key)]
    return " ".join(cmd)


def resolve_bed(values):
    """The bed of `values` ({dest: checked value} of the options given): preset, strategy,
    dimension, column, particles, gas, with the checks of the bed alone. Shared by run and settle."""
    s = types.SimpleNamespace()
    strategy, dimension = values.get("strategy"), values.get("dimension")
    dimension = int(dimension) if dimension is not None else None
    s.preset = values.get("preset") or presets.preset_for(strategy, dimension)
    base = presets.PRESETS[s.preset]
    s.preset_what = base["what"]
    s.strategy = strategy or base["strategy"]
    s.dimension = dimension if dimension is not None else (3 if s.strategy == "3D" else base["dimension"])
    if s.dimension == 3:
        require(s.strategy == "3D", "--strategy %s: strategies A, B, C and XuYu translate the bed of a 2D plane "
                "(eqs. 17-19); with --dimension 3 the only strategy is 3D (the spheres' true volume fraction)" % s.strategy)
    else:
        require(s.strategy != "3D", "--strategy 3D: the true volume fraction needs the spheres in 3D; it runs with "
                "--dimension 3 (the real column); for the 2D bed use A, B, C or XuYu")
    for key in BED_KEYS:
        setattr(s, key, values[key] if key in values else base[key])
    d = s.diameter
    if s.dimension == 2:
        require("depth" not in values, "--depth %.6g: the 2D bed is one particle diameter deep (the gas cells' depth is "
                "d_p); --depth applies to --dimension 3" % values.get("depth", 0))
        s.depth = d
    else:
        require(s.depth > d, "--depth %.6g: below one particle diameter (%.6g m) in 3D; valid: > %.6g m"
                % (s.depth, d, d))
    require(d < s.width, "--diameter %.6g: a particle wider than the column (--width %.6g m); valid: < %.6g m"
            % (d, s.width, s.width))
    s.particle_mass = s.density * sphere_volume(d)

    # the count: --particles or --mass, else the preset's, else the strategy's rule
    require(not ("particles" in values and "mass" in values),
            "--particles %s and --mass %s: give one of them (the count is mass / (density pi d_p^3 / 6))"
            % (values.get("particles"), values.get("mass")))
    changed = [k for k in ("width", "diameter") if k in values and values[k] != base[k]]
    s.count_from = None
    if "particles" in values:
        s.particles, s.count_from = values["particles"], "--particles"
    elif "mass" in values:
        s.particles, s.count_from = int(round(values["mass"] / s.particle_mass)), "--mass %.6g kg" % values["mass"]
    elif base["particles"] is not None:
        s.particles, s.count_from = base["particles"], "preset %s" % s.preset
    elif base["mass"] is not None:
        s.particles = int(round(base["mass"] / s.particle_mass))
        s.count_from = "preset %s: %.6g kg" % (s.preset, base["mass"])
    else:
        first = (changed or ["width"])[0]
        require(not changed, "--%s %.6g: a 2D bed other than the paper's needs its particle count; give --particles or "
                "--mass" % (first.replace("_", "-"), values.get(first, 0)))
        if s.strategy == "C":
            s.particles = strategy_count("C", s.width, d, s.depth)
            s.count_from = "strategy C: the ideal 2D packing of the paper's bed (lecosim-bed-count)"
        else:
            s.particles, s.count_from = presets.PARTICLES_2D, "Table 1 (3110 for strategies A and B)"
    require(s.particles >= 1, "--mass %.6g kg holds no particle of %.6g kg; valid: >= %.6g kg"
            % (values.get("mass", 0), s.particle_mass, 0.5 * s.particle_mass))
    s.bed_mass = s.particles * s.particle_mass

    # the bed must fit the column at its densest packing
    if s.dimension == 3:
        fill = s.particles * sphere_volume(d) / (RANDOM_CLOSE_PACKING * s.width * s.depth)
        most = int(RANDOM_CLOSE_PACKING * s.width * s.depth * s.height / sphere_volume(d))
        packing = "the densest random packing of spheres (solids fraction %.2f)" % RANDOM_CLOSE_PACKING
        column = "%.6g x %.6g m" % (s.width, s.depth)
    else:
        fill = s.particles * math.pi * d ** 2 / 4 / (HEXAGONAL_PACKING_2D * s.width)
        most = int(HEXAGONAL_PACKING_2D * s.width * s.height / (math.pi * d ** 2 / 4))
        packing = "the hexagonal packing of discs (area fraction %.4f)" % HEXAGONAL_PACKING_2D
        column = "%.6g m wide" % s.width
    require(fill <= s.height, "--particles %d: %d particles of %.6g m fill %.3g m of the %s column at %s, more than "
            "its height %.6g m; valid: at most %d" % (s.particles, s.particles, d, fill, column, packing, s.height, most))
    s.weight_per_area = s.bed_mass * 9.81 / (s.width * s.depth)   # N m_p g / (W D); 2D: D = d_p
    # the count of the strategy's rule for this column (run.json shows it beside the count used)
    s.strategy_count = strategy_count(s.strategy, s.width, d, s.depth if s.dimension == 3 else presets.COLUMN_DEPTH_3D)
    return s


def resolve(values, raw, flags):
    """The run's settings from the checked option values given ({dest: value}), their texts as
    given (for the run's name) and the flags (continue, no_post)."""
    s = resolve_bed(values)
    get = lambda key: values[key] if key in values else BY_DEST[key].default  # noqa: E731
    for key in ("U", "seed", "cells", "drag", "averaging", "pressure_gradient_force", "shear_force", "collisions",
                "restitution", "friction", "rest_velocity", "wake_acceleration", "tangential_restitution", "tc_duration",
                "stiffness", "time", "dt", "np", "bed"):
        setattr(s, key, get(key))
    s.U_text = str(raw.get("U", BY_DEST["U"].default))
    s.continue_run, s.post = flags["continue"], not flags["no_post"]
    d = s.diameter

    # the gas mesh: square cells in x-y; in 3D --depth-cells across the depth
    s.cell_width = s.width / s.cells
    s.rows = max(1, int(math.floor(s.height / s.cell_width + 0.5)))
    s.cell_height = s.height / s.rows
    require(s.cell_width >= d, "--cells %d: cells of %.4g m across the %.6g m column, smaller than a particle (%.6g m); "
            "valid: at most %d" % (s.cells, s.cell_width, s.width, d, int(s.width // d)))
    if s.dimension == 3:
        s.depth_cells = values.get("depth_cells", presets.DEFAULT_DEPTH_CELLS_3D)
        s.cell_depth = s.depth / s.depth_cells
        require(s.cell_depth >= d, "--depth-cells %d: cells of %.4g m across the %.6g m depth, smaller than a particle "
                "(%.6g m); valid: at most %d" % (s.depth_cells, s.cell_depth, s.depth, d, int(s.depth // d)))
        s.front_back = values.get("front_back", "noSlip")
    else:
        for key in ("depth_cells", "front_back"):
            require(key not in values, "--%s %s: the 2D bed is one gas cell deep with empty front and back patches; "
                    "--%s applies to --dimension 3" % (key.replace("_", "-"), values.get(key), key.replace("_", "-")))
        s.depth_cells, s.cell_depth, s.front_back = 1, d, "empty"
    require(s.np <= s.rows, "--np %d: more MPI ranks than the %d rows of gas cells (--cells %d); decomposePar gives each "
            "rank a slab of whole rows, so use --np 1 to %d" % (s.np, s.rows, s.cells, s.rows))

    # where LIGGGHTS runs with --np > 1: slabs (every rank; the hard-sphere fix with parallel ghosts,
    # not exact) or master (rank 0 alone; the serial fix); None on one rank. The default is the exact
    # one: slabs for LIGGGHTS' own contacts, master for the hard-sphere fix
    given_particles = values.get("particle_decomposition")
    require(given_particles is None or s.np > 1, "--particle-decomposition %s: where LIGGGHTS runs on --np N > 1 "
            "ranks; with --np 1 leave it out" % given_particles)
    s.particle_decomposition = None if s.np == 1 else \
        (given_particles or ("master" if s.collisions == "hardsphere" else "slabs"))

    # the slabs of the ranks: balanced by the particles where LIGGGHTS runs on every rank; the gas
    # alone (equal rows) where it runs on the master
    given = values.get("decomposition")
    require(given is None or s.np > 1, "--decomposition %s: the cut of the gas rows between MPI ranks; with --np 1 "
            "leave it out" % given)
    require(not (given == "balanced" and s.particle_decomposition == "master"),
            "--decomposition balanced: with --particle-decomposition master the particles run on the master alone, "
            "the gas alone is decomposed; use equal (or leave the option out)")
    s.decomposition = None if s.np == 1 else (given or ("equal" if s.particle_decomposition == "master" else "balanced"))

    # coupling models of the coupler (written into couplingProperties only when given)
    s.smoothing = values.get("smoothing")
    s.smoothing_length = values.get("smoothing_length")
    s.coupling = values.get("coupling")
    if s.smoothing_length is not None:
        require(s.smoothing == "diffusion", "--smoothing-length %.6g: a length of --smoothing diffusion; give "
                "--smoothing diffusion with it" % s.smoothing_length)
        require(s.smoothing_length <= s.width, "--smoothing-length %.6g: longer than the column is wide (%.6g m); "
                "valid: <= %.6g m" % (s.smoothing_length, s.width, s.width))

    # the particle step: the gas step for hard spheres; a whole fraction of it for soft spheres
    if s.collisions == "hardsphere":
        pdt = values.get("particle_dt")
        require(pdt is None or pdt == s.dt, "--particle-dt %.6g: the hard-sphere fix steps with the gas (--dt %.6g); "
                "leave --particle-dt out" % (pdt or 0, s.dt))
        s.particle_dt = s.dt
    else:
        s.particle_dt = values.get("particle_dt", HARDSPHERE_STEP_DEFAULT_SOFT)
        ratio = s.dt / s.particle_dt
        require(ratio >= 1 - 1e-9 and abs(ratio - round(ratio)) <= 1e-6 * ratio,
                "--particle-dt %.6g: not a whole fraction of the gas step --dt %.6g (ratio %.6g); valid: --dt / n for "
                "a whole n >= 1" % (s.particle_dt, s.dt, ratio))
    s.wall_friction = values.get("wall_friction", s.friction)
    require(s.wall_friction == s.friction or s.collisions == "hardsphere",
            "--wall-friction %.6g: only the hard-sphere fix has a separate wall friction; with --collisions %s use "
            "--friction" % (s.wall_friction, s.collisions))
    for key in ("tangential_restitution", "tc_duration"):
        require(key not in values or s.collisions == "hardsphere",
                "--%s %.6g: a parameter of the hard-sphere fix; with --collisions %s leave it out"
                % (key.replace("_", "-"), values.get(key, 0), s.collisions))
    # LIGGGHTS' particle dumps every --dump-interval (0.02 s) of simulated time
    # (given: a whole number of particle steps; the default is rounded to the nearest)
    s.dump_interval = values.get("dump_interval", BY_DEST["dump_interval"].default)
    ratio = s.dump_interval / s.particle_dt
    require("dump_interval" not in values or (ratio >= 1 - 1e-9 and abs(ratio - round(ratio)) <= 1e-6 * ratio),
            "--dump-interval %.6g: not a whole number of particle steps (%.6g s; ratio %.6g); valid: n x %.6g s"
            % (s.dump_interval, s.particle_dt, ratio, s.particle_dt))
    s.dump_every = max(1, int(s.dump_interval / s.particle_dt + 0.5))

    # the bed monitor samples every sampleInterval of the templates, a whole number of gas steps
    sample = monitor_sample_interval()
    if sample is not None:
        ratio = sample / s.dt
        require(abs(ratio - round(ratio)) <= 1e-6 * ratio and round(ratio) >= 1,
                "--dt %.6g: the bed monitor samples every %.6g s (template sampleInterval), which must be a whole "
                "number of gas steps (here %.6g); valid: %.6g / n for a whole n >= 1" % (s.dt, sample, ratio, sample))

    # time
    require(s.time >= s.dt * (1 - 1e-9), "--time %.6g: shorter than one gas step (--dt %.6g s); valid: >= %.6g s"
            % (s.time, s.dt, s.dt))
    s.write_interval = values.get("write_interval", float("%.4g" % max(0.01, s.time / 10)))
    require(s.write_interval >= s.dt * (1 - 1e-9), "--write-interval %.6g: shorter than one gas step (--dt %.6g s); "
            "valid: >= %.6g s" % (s.write_interval, s.dt, s.dt))
    s.momentum_predictor = values.get("momentum_predictor")
    s.pressure_solver = values.get("pressure_solver")
    require(not (s.pressure_solver == "sparseCholesky" and s.np > 1),
            "--pressure-solver sparseCholesky factorises one serial mesh; with --np %d use PCG (or leave the option out)"
            % s.np)
    s.p_solver = "PCG" if s.np > 1 else (s.pressure_solver or "sparseCholesky")

    # the run folder
    first = presets.PRESETS[s.preset].get("run_name") if s.strategy == presets.PRESETS[s.preset]["strategy"] else None
    s.name = values.get("name") or "%s-U%s-%s" % (first or s.strategy, s.U_text, s.collisions)
    out = values.get("out")
    s.case_dir = os.path.abspath(out) if out else os.path.join(HERE, "runs", s.name)

    # the initial bed
    if s.bed == "settled":
        s.bed_file = bed_file_name(s)
        require(os.path.isfile(s.bed_file) or s.continue_run,
                "--bed settled: no settled bed of %d particles with seed %d (%s); make it with: %s (about a minute%s), "
                "or start from falling rows with --bed loose" % (s.particles, s.seed, os.path.relpath(s.bed_file, ROOT),
                                                                 settle_command(s), "; in 3D four with hard spheres, 25 with Hertz" if s.dimension == 3 else ""))
    elif s.bed == "loose":
        s.bed_file = None
        lattice = loose_bed.Lattice(s.particles, d, s.width, s.height, s.depth, s.dimension)
        require(lattice.fits(), "--bed loose: %d particles on loose rows of %d reach %.3g m, above the column's %.6g m; "
                "use --bed settled or fewer particles" % (s.particles, lattice.per_layer, lattice.top, s.height))
    else:
        s.bed_file = os.path.abspath(s.bed)
        require(os.path.isfile(s.bed_file), "--bed '%s': not settled, loose or an existing LIGGGHTS data file" % s.bed)
    return s
