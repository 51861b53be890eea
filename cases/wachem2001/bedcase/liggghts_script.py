"""The LIGGGHTS scripts of the case, written from the settings: in.liggghts (the coupled run's particle
side), in.collisions.<model> (the only lines that differ between collision models) and the settling
script of ./settle, which uses the same collision lines as the runs.

2D (the paper's bed): dimension 2, boundary f f p, fix enforce2d, the sphere's mass set explicitly
(LIGGGHTS would give a disc's). 3D (the column): dimension 3, boundary f f f; the front and back
box faces are walls of fix hardsphere/louge like the others, and planes of fix wall/gran for Hertz.
"""
import math

THERMO_EVERY = 10000
XI = 0.33             # tangential restitution of the hard-sphere fix (the paper gives none; docs/fix_hardsphere_louge.md)
TC_DURATION = 1e-5    # s, the fix's TC model (its default; docs/fix_hardsphere_louge.md)
POISSON = 0.33
REFERENCE_DIAMETER = 1.545e-3
# Hard spheres on several ranks (--np > 1, --particle-decomposition slabs: fix hardsphere/louge
# parallel ghosts): the ghost cutoff must hold every atom an owned atom can touch in a step,
# 2 r_max + skin + 2 v_max dt (the fix checks it every step and stops naming the value that would
# do). v_max is bounded by GHOST_SPEED_BOUND: 10 m/s, three times the free fall over the 0.5 m
# column (sqrt(2 g H) = 3.1 m/s) and eleven times the paper's largest superficial velocity (0.9 m/s);
# the cutoff is rounded up to 0.1 mm. For the paper's particles at dt = 1e-4 s:
# 1.545 + 0.4 + 2 x 10 x 1e-4 m = 3.945 mm -> 4.0 mm (2.6 d_p).
GHOST_SPEED_BOUND = 10.0    # m/s
BOUNDARY_STATS_FILE = "post/boundary_collisions.txt"


def fmt(x):
    return "%.9g" % x


def parallel_ghosts(s):
    """Whether the hard-sphere fix runs on several ranks (--np > 1 with --particle-decomposition slabs)."""
    return s.collisions == "hardsphere" and getattr(s, "particle_decomposition", None) == "slabs"


def skin(s):
    """The skin of LIGGGHTS' neighbour lists: 0.4 mm for the paper's particles, in proportion to d_p."""
    return float("%.6g" % (0.0004 * s.diameter / REFERENCE_DIAMETER))


def ghost_cutoff(s):
    """The ghost cutoff of the parallel hard-sphere fix: d_p + skin + 2 GHOST_SPEED_BOUND dt, rounded
    up to 0.1 mm (see GHOST_SPEED_BOUND)."""
    reach = s.diameter + skin(s) + 2 * GHOST_SPEED_BOUND * s.particle_dt
    return math.ceil(reach / 1e-4 - 1e-9) * 1e-4


def header(s, dimension):
    if parallel_ghosts(s):
        communicate = ["# fix hardsphere/louge parallel ghosts: ghosts within %s m of each subdomain, what an owned atom"
                       % fmt(ghost_cutoff(s)),
                       "# can touch in a step, d_p + skin + 2 v_max dt with v_max <= %s m/s (bedcase/liggghts_script.py)"
                       % fmt(GHOST_SPEED_BOUND),
                       "communicate   single cutoff %s vel yes" % fmt(ghost_cutoff(s))]
    else:
        communicate = ["communicate   single vel yes"]
    return (["atom_style    granular",
             "atom_modify   map array",
             "dimension     %d" % dimension,
             "boundary      f f %s" % ("f" if dimension == 3 else "p"),
             "newton        off"]
            + communicate
            + ["units         si"])


def sphere_mass_lines(s):
    return ["# The sphere's mass (%s kg/m3, d_p = %s m). In dimension 2 LIGGGHTS gives each atom the mass of a disk"
            % (fmt(s.density), fmt(s.diameter)),
            "# per unit depth; the paper's particles are spheres moving in a plane. (In 3D this is LIGGGHTS' own.)",
            "variable      sphereMass equal %s*PI*(%s)^3/6" % (fmt(s.density), fmt(s.diameter)),
            "set           group all mass ${sphereMass}",
            # skin of LIGGGHTS' neighbour lists: 0.4 mm for the paper's particles
            "neighbor      %s bin" % fmt(skin(s)),
            # the parallel fix needs the ghosts renewed whenever an atom moved skin/2 (every step checked)
            "neigh_modify  delay 0 every 1 check yes" if parallel_ghosts(s) else "neigh_modify  delay 0"]


def wall_planes(s, dimension, model="hertz"):
    """fix wall/gran planes on the box faces (the walls of LIGGGHTS' own contact models)."""
    planes = [("wx1", "xplane", 0.0), ("wx2", "xplane", s.width), ("wy1", "yplane", 0.0), ("wy2", "yplane", s.height)]
    if dimension == 3:
        planes += [("wz1", "zplane", -s.depth / 2), ("wz2", "zplane", s.depth / 2)]
    return ["fix           %s all wall/gran model hertz tangential history primitive type 1 %s %s" % (n, axis, fmt(at))
            for n, axis, at in planes]


def collision_lines(s, dimension, timestep, stats_file, stiffness=None):
    """The collision model's lines: contact, walls, integrator, timestep (and dumpEvery)."""
    stiffness = s.stiffness if stiffness is None else stiffness
    e, mu = fmt(s.restitution), fmt(s.friction)
    # run options --tangential-restitution and --tc-duration (the settling uses the defaults)
    xi, tc = fmt(getattr(s, "tangential_restitution", XI)), fmt(getattr(s, "tc_duration", TC_DURATION))
    # run option --wake-acceleration (the settling leaves the fix its own default)
    wake = getattr(s, "wake_acceleration", None)
    wake_keyword = " wake_acceleration %s" % fmt(wake) if wake is not None else ""
    if s.collisions == "hardsphere":
        faces = "all six box faces (front and back included)" if dimension == 3 else "the four box faces of x and y"
        lines = ["# lecosim's hard-sphere collisions (fix hardsphere/louge, the paper's model): e = %s, mu = %s" % (e, mu),
                 "# (Table 1: 0.9, 0.3), xi = %s (the paper gives none; see docs/fix_hardsphere_louge.md), TC model %s s." % (xi, tc),
                 "# Event-driven inside each step, so the particle step is the gas step. The walls are %s" % faces,
                 "# (boundary f), with wall_e, wall_mu, wall_xi. Hard spheres never overlap, so no pair style computes",
                 "# contact forces: pair_style none, which also spares LIGGGHTS its neighbour lists (the fix keeps its own).",
                 "pair_style    none",
                 "# LIGGGHTS sizes its atom-sorting bins from the pair cutoff, which is now zero: give them a size",
                 "# (about one diameter; sorted every 1000 steps as by default, which keeps neighbours close in memory).",
                 "atom_modify   sort 1000 %s" % fmt(float("%.2g" % s.diameter)),
                 "# rest_velocity: a particle slower than this that hits a wall or a particle at rest stops for the",
                 "# rest of the step (resting contacts; docs/fix_hardsphere_louge.md; run option --rest-velocity),",
                 "# if its net acceleration presses it onto what it hits by more than wake_acceleration, which also",
                 "# wakes it when that acceleration changes by more (run option --wake-acceleration).",
                 "timestep      %s" % fmt(timestep),
                 "fix           integr all hardsphere/louge e %s mu %s xi %s wall_e %s wall_mu %s wall_xi %s rest_velocity %s tc %s%s%s"
                 % (e, mu, xi, e, fmt(s.wall_friction), xi, fmt(s.rest_velocity), tc, wake_keyword,
                    " parallel ghosts overlap allow" if parallel_ghosts(s) else ""),
                 "# The collision statistics, averaged over blocks of 100 steps (docs/fix_hardsphere_louge.md, outputs):",
                 "# collisions per step, the most collisions of one particle, steps cut by the total cap and",
                 "# particles found behind a wall (both cumulative), particles brought to rest by the per-particle cap."]
        if parallel_ghosts(s):
            lines.insert(lines.index(next(l for l in lines if l.startswith("fix           integr"))),
                         "# --np > 1: parallel ghosts, the first, non-iterated stage of docs/parallel_collisions.md (not\n"
                         "# exact). A collision across a subdomain boundary executed on one side only can leave two spheres\n"
                         "# overlapping (seen in the 3D column at step 38): overlap allow lets them collide at once instead of\n"
                         "# stopping the run; the one-sided collisions are counted (post/boundary_collisions.txt).")
            lines += ["# With parallel ghosts these are every rank's engine's, ghosts' events included, summed over the",
                      "# ranks: a collision across a subdomain boundary counts on both sides, one between two ghosts on",
                      "# each rank that holds both (docs/fix_hardsphere_louge.md, outputs)."]
        lines += ["fix           collisionStats all ave/time 1 100 100 f_integr[1] f_integr[4] f_integr[8] f_integr[9] "
                  "f_integr[12] file %s" % stats_file]
        if parallel_ghosts(s):
            lines += ["# Every step, the collisions across the subdomain boundaries (outputs 23-33): cross-boundary",
                      "# collisions, one-sided, disagreeing, largest time and relative impulse difference of a matched",
                      "# pair, cross-boundary and mismatched (cumulative), and what the owned atoms received in them",
                      "# (momentum x, y, z and kinetic energy, summed over the run: 0 where every one matched).",
                      "fix           boundaryStats all ave/time 1 1 1 %s file %s"
                      % (" ".join("f_integr[%d]" % k for k in range(23, 34)), BOUNDARY_STATS_FILE)]
        return lines
    lines = ["# LIGGGHTS' native soft-sphere contact (Hertz with tangential history), e = %s, mu = %s" % (e, mu),
             "# (Table 1: 0.9, 0.3). Young's modulus %s Pa (run option --stiffness, with --particle-dt), by default" % fmt(stiffness),
             "# reduced from polystyrene's ~3 GPa so that a particle step of 1e-5 s resolves a contact; see",
             "# docs/performance.md. Walls: planes of fix wall/gran on the box faces.",
             "# LIGGGHTS refuses a Young's modulus above 1e9 Pa in SI units unless told: polystyrene's is 3e9",
             "hard_particles yes",
             "fix           m1 all property/global youngsModulus peratomtype %s" % fmt(stiffness),
             "fix           m2 all property/global poissonsRatio peratomtype %s" % POISSON,
             "fix           m3 all property/global coefficientRestitution peratomtypepair 1 %s" % e,
             "fix           m4 all property/global coefficientFriction peratomtypepair 1 %s" % mu,
             "pair_style    gran model hertz tangential history",
             "pair_coeff    * *"]
    if s.collisions == "none":
        lines = ["# No particle-particle collisions: the particles pass through each other and meet only the walls",
                 "# (LIGGGHTS' Hertz wall contact, fix nve/sphere). Not a physical bed: the scene that shows what the",
                 "# collision operator costs and what it changes (docs/performance.md)."] + lines[5:]
        lines += ["# every pair of atoms excluded from the neighbour lists: no contact between particles",
                  "neigh_modify  exclude type 1 1"]
    lines += ["timestep      %s" % fmt(timestep)] + wall_planes(s, dimension) + ["fix           integr all nve/sphere"]
    return lines


def write_run_scripts(case_dir, s):
    """in.liggghts and in.collisions.<model> of a coupled run."""
    dump_columns = "omegax omegay omegaz" if s.dimension == 3 else "omegaz"
    collisions = collision_lines(s, s.dimension, s.particle_dt, "post/collisions.txt")
    collisions.insert(collisions.index("timestep      %s" % fmt(s.particle_dt)) + 1,
                      "variable      dumpEvery equal %d" % s.dump_every)
    main = (["# lecosim: %s, particle side. Written by cases/wachem2001/run" % describe(s),
             "# (bedcase/liggghts_script.py). The gas (lecosimFoam) runs this script, then advances it one gas step",
             "# at a time; the gas acts through fix couple/gas."]
            + header(s, s.dimension)
            + ["",
               "# %d spheres of %s m and %s kg/m3, initial bed from bed.data; a run that continues from a" % (s.particles, fmt(s.diameter), fmt(s.density)),
               "# written time reads the particles lecosimFoam saved there.",
               "variable      restart index 0",
               "variable      restartFile index none",
               'if "${restart} == 1" then "read_restart ${restartFile}" else "read_data bed.data"']
            + sphere_mass_lines(s)
            + ["", "# Collisions: the only lines that differ between collision models (in.collisions.*)",
               "include       in.collisions.%s" % s.collisions, "",
               "fix           grav all gravity 9.81 vector 0 -1 0"]
            + (["fix           plane all enforce2d"] if s.dimension == 2 else [])
            + ["fix           gas all couple/gas", "",
               "compute       rke all erotate/sphere",
               "thermo_style  custom step atoms ke c_rke f_gas[1] f_gas[2]",
               "thermo        %d" % THERMO_EVERY,
               "thermo_modify lost error norm no", "",
               "# every %s s of simulated time (dumpEvery: steps, set with the timestep in in.collisions.*)." % fmt(s.dump_interval),
               "# Binary legacy VTK (ParaView reads it; post/bedstats.py too, with VTK's reader): the ASCII writer's",
               "# number formatting cost ~67 M instructions per dump, 2.7 % of the main job's time.",
               "dump          particles all custom/vtk ${dumpEvery} post/particles_*.vtk id type x y z vx vy vz %s radius" % dump_columns,
               "dump_modify   particles binary yes"])
    with open("%s/in.liggghts" % case_dir, "w") as f:
        f.write("\n".join(main) + "\n")
    with open("%s/in.collisions.%s" % (case_dir, s.collisions), "w") as f:
        f.write("\n".join(collisions) + "\n")


def describe(s):
    if s.dimension == 3:
        return "the %s x %s x %s m column in 3D" % (fmt(s.width), fmt(s.depth), fmt(s.height))
    return "the pseudo-2D bed of van Wachem et al. (2001), %s x %s m" % (fmt(s.width), fmt(s.height))


# Hertz settling (the paper's 2D beds): stiff enough that the bottom row's overlap with the floor stays
# below 0.5 % of d_p; the spheres settle 1 % larger and get their true diameter at the end, so the bed
# written has no overlaps (the hard-sphere fix refuses overlapping particles).
SETTLE_HERTZ_STIFFNESS = 1e8
SETTLE_HERTZ_STEP = 4e-6
SETTLE_ENLARGEMENT = 1.01
SETTLE_HARDSPHERE_STEP = 1e-4


def settle_script(s, settle_time):
    """The script of ./settle: the loose rows (loose.data) fall without gas and come to rest with the
    collision model of the runs; written to settled.data."""
    hertz = s.collisions != "hardsphere"
    step = SETTLE_HERTZ_STEP if hertz else SETTLE_HARDSPHERE_STEP
    steps = int(round(settle_time / step))
    lines = (["# lecosim: the settling run of ./settle (%s): loose rows fall under gravity without gas" % describe(s),
              "# and come to rest with the collision model of the runs (%s)." % s.collisions,
              "# Written by cases/wachem2001/settle (bedcase/liggghts_script.py)."]
             + header(s, s.dimension)
             + ["read_data     loose.data"])
    if hertz:
        lines += ["# Hertz: the spheres settle %g %% larger and get their true diameter at the end (no overlaps)"
                  % (100 * (SETTLE_ENLARGEMENT - 1)),
                  "set           group all diameter %s" % fmt(SETTLE_ENLARGEMENT * s.diameter)]
    lines += sphere_mass_lines(s)
    lines += collision_lines(s, s.dimension, step, "collisions.txt", stiffness=SETTLE_HERTZ_STIFFNESS if hertz else None)
    lines += ["fix           grav all gravity 9.81 vector 0 -1 0"]
    lines += ["fix           plane all enforce2d"] if s.dimension == 2 else []
    lines += ["compute       top all reduce max y",
              "compute       ke1 all ke/atom",
              "compute       kemax all reduce max c_ke1",
              "thermo_style  custom step time atoms ke c_top c_kemax",
              "thermo_modify lost error norm no",
              "thermo        %d" % max(1, steps // 20),
              "run           %d" % steps,
              "variable      keEnd equal ke",
              "variable      keMaxEnd equal c_kemax",
              'print         "SETTLED_KINETIC total ${keEnd} J, largest of one particle ${keMaxEnd} J"',
              "# at rest: no velocities carried into the coupled run; true diameter and the sphere's mass",
              "velocity      all set 0 0 0",
              "set           group all diameter %s" % fmt(s.diameter),
              "# write_data turns mass into density with the sphere's volume, so the file holds the density",
              "set           group all mass ${sphereMass}",
              "run           0 post no",
              "variable      natoms equal count(all)",
              "variable      top equal c_top",
              'print         "SETTLED atoms ${natoms} top of the highest centre ${top} m"',
              "write_data    settled.data"]
    return "\n".join(lines) + "\n", steps


def kinetic_speed(ke, mass):
    """Speed of a particle of `mass` with kinetic energy ke (for the settle report)."""
    return math.sqrt(2 * ke / mass) if ke > 0 else 0.0
