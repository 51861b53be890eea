"""run.json: the run's parameters, its bed and mesh, and its wall and CPU time, written with json
(read by post/plot_run.py, post/report.py, performance and the tests). A continued run adds its
times to those of the runs before it.
"""
import datetime
import json
import os
import subprocess

from . import liggghts_script
from .settings import ROOT


def now():
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def git_commit():
    p = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                       stderr=subprocess.DEVNULL, universal_newlines=True)
    return p.stdout.strip() if p.returncode == 0 else "unknown"


def record(s, decomposition):
    """The run.json of a new run (times filled in at the end); `decomposition`: the cut of the rows
    into the ranks' slabs (case_writer.write_decomposition; None on one rank)."""
    return {
        "name": s.name, "strategy": s.strategy, "preset": s.preset, "U": s.U, "collisions": s.collisions,
        "dimension": s.dimension,
        "particles": s.particles, "particles_from": s.count_from,
        "particles_strategy_count": s.strategy_count, "seed": s.seed,
        "bed": s.bed_file or "loose rows (bedcase/loose_bed.py)", "bed_option": s.bed,
        "width": s.width, "height": s.height, "depth": s.depth, "diameter": s.diameter, "density": s.density,
        "particle_mass": s.particle_mass, "bed_mass": s.bed_mass, "weight_per_area": s.weight_per_area,
        "gas_density": s.gas_density, "gas_viscosity": s.gas_viscosity,
        "drag": s.drag, "averaging": s.averaging, "end_time": s.time, "dt": s.dt, "particle_dt": s.particle_dt,
        "cells_x": s.cells, "cells_y": s.rows, "cells_z": s.depth_cells,
        "cell_size": [s.cell_width, s.cell_height, s.cell_depth], "front_back": s.front_back,
        "smoothing": s.smoothing if s.smoothing is not None else "solver default",
        "smoothing_length": s.smoothing_length if s.smoothing_length is not None else "solver default",
        "coupling": s.coupling if s.coupling is not None else "solver default",
        "restitution": s.restitution, "friction": s.friction, "wall_friction": s.wall_friction,
        "stiffness": s.stiffness, "rest_velocity": s.rest_velocity, "wake_acceleration": s.wake_acceleration,
        "tangential_restitution": s.tangential_restitution, "tc_duration": s.tc_duration,
        "pressure_gradient_force": s.pressure_gradient_force, "shear_force": s.shear_force,
        "momentum_predictor": s.momentum_predictor or "off", "pressure_solver": s.pressure_solver or "auto",
        "np": s.np, "decomposition": decomposition or "none (one rank)",
        "particle_decomposition": s.particle_decomposition or "none (one rank)",
        "ghost_cutoff": liggghts_script.ghost_cutoff(s) if liggghts_script.parallel_ghosts(s) else "none (serial fix)",
        "write_interval": s.write_interval, "dump_interval": s.dump_interval,
        "started": now(), "finished": "", "wall_seconds": None, "cpu_seconds": None,
        "git_commit": git_commit(),
    }


def path_of(case):
    return os.path.join(case, "run.json")


def read(case):
    with open(path_of(case)) as f:
        return json.load(f)


def write(case, r):
    with open(path_of(case), "w") as f:
        json.dump(r, f, indent=1)
        f.write("\n")


def update(case, **entries):
    """Sets entries of an existing run.json (a continued run's new decomposition)."""
    if os.path.exists(path_of(case)):
        r = read(case)
        r.update({k: (v if v is not None else "none (one rank)") for k, v in entries.items()})
        write(case, r)


def boundary_summary(case):
    """The parallel hard-sphere fix's collisions across subdomain boundaries over this part of the run
    (post/boundary_collisions.txt, one row a step: outputs 23-33 of docs/fix_hardsphere_louge.md), or
    None where there is no such file (serial, Hertz, master)."""
    path = os.path.join(case, liggghts_script.BOUNDARY_STATS_FILE)
    if not os.path.exists(path):
        return None
    rows = []
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                rows.append([float(x) for x in line.split()])
    steps = rows[1:]   # the first row is the setup (LIGGGHTS' run 0) before the first step
    if not steps:
        return {"file": liggghts_script.BOUNDARY_STATS_FILE, "steps": 0}
    n = len(steps)
    last = steps[-1]
    return {"file": liggghts_script.BOUNDARY_STATS_FILE, "steps": n,
            "cross_boundary_per_step": sum(r[1] for r in steps) / n,
            "one_sided_per_step": sum(r[2] for r in steps) / n,
            "disagreeing_per_step": sum(r[3] for r in steps) / n,
            "most_cross_boundary_in_a_step": max(r[1] for r in steps),
            "most_mismatched_in_a_step": max(r[2] + r[3] for r in steps),
            "cross_boundary_total": sum(r[1] for r in steps),
            "mismatched_total": sum(r[2] + r[3] for r in steps),
            "momentum_imbalance": last[8:11], "energy_imbalance": last[11]}


def finish(case, wall, cpu, end_time, np_):
    """Adds this part's wall and CPU time [s] (the CPU time of all ranks) and marks the finish; with the
    parallel hard-sphere fix, its collisions across the subdomain boundaries (boundary_summary)."""
    r = read(case)
    boundary = boundary_summary(case)
    if boundary is not None:
        r["cross_boundary_collisions"] = boundary
    r["wall_seconds"] = (r.get("wall_seconds") or 0) + wall
    r["cpu_seconds"] = (r.get("cpu_seconds") or 0) + cpu
    r["end_time"] = end_time
    r["np"] = np_
    r["finished"] = now()
    write(case, r)
