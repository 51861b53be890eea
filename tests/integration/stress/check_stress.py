#!/usr/bin/env python3
"""Stress cases of the coupled bed (issue 7): short runs of the wachem2001 case in the conditions
that break Lagrangian-Eulerian codes, through the same run script a user runs. Every case that
runs checks, with bounds derived here rather than pasted:

* no particle lost (the particle count of every 1 ms sample of bed.csv is the initial count);
* no NaN or infinity in bed.csv or in any written gas field, and 0 < eps_g <= 1 everywhere;
* the gas fraction holds the particles: translated back by the inverse of eq. 17 (strategy A),
  every written field carries the particles' disc area N pi d_p^2 / 4 to round-off, or, where the
  clamp engaged, less (the clamp only removes solids) with exactly clampedCells cells at the floor;
* with the hard-sphere fix, the whole series of post/collisions.txt (fix hardsphere/louge outputs
  averaged over 100 steps): particles found behind a wall (output 9) and steps ended by the total
  cap (output 8) are cumulative, so they never decrease, and both stay 0; collisions per step never
  exceed what the per-particle cap allows (max_collisions x N). Without the fix (--collisions
  hertz|none) there is no such file, and the test says these checks are skipped and why;
* the physics or the message each case is about (CASES, and the case's block in main()).

usage: check_stress.py RUN_SCRIPT WORKDIR CASE    (CASE: one of CASES, or "list")
"""
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..", "..")
sys.path.insert(0, os.path.join(HERE, "..", "pylib"))
sys.path.insert(0, os.path.join(ROOT, "cases", "wachem2001", "post"))
import foamcase  # noqa: E402
import bedstats  # noqa: E402  (the case's reader of the particle dumps)

D_P = 1.545e-3           # m, Table 1
RHO_S = 1150.0           # kg/m3
G = 9.81
WIDTH, HEIGHT = 0.0898, 0.5  # m, the column
DEPTH = D_P              # the gas cells are one particle diameter deep (cases/wachem2001/run)
V_P = math.pi * D_P ** 3 / 6
M_P = RHO_S * V_P        # the sphere's mass, which the hard-sphere fix uses
MAX_COLLISIONS_PER_PARTICLE = 100  # the fix's default (docs/fix_hardsphere_louge.md)
# eq. 17: eps_3D = 1 - K (1 - eps_2D)^(3/2); the clamp floor is the FCC packing's gas fraction
HOOMANS_K = 2 / math.sqrt(math.pi * math.sqrt(3))
FCC_GAS_FRACTION = 1 - math.pi / (3 * math.sqrt(2))
DEFAULTS = {"--cells": "9", "--dt": "1e-4", "--U": "0.9", "--collisions": "hardsphere"}  # run --help
SETTLED_3110 = os.path.join(ROOT, "cases", "wachem2001", "beds", "settled-N3110-seed2001.data")

# name: run options. Loose beds of 600 particles unless the case needs the paper's dense bed;
# times long enough for the effect, short enough for the suite. Gas fields every 0.01 s (the
# checks that read them need them at the particle dumps, every 0.02 s).
LOOSE = ["--particles", "600", "--bed", "loose", "--time", "0.1", "--write-interval", "0.01"]
CASES = {
    # below minimum fluidization (docs/validation/umf.md: U_mf of strategy A is above 0.3 m/s), the
    # settled bed stays at rest: enduring contacts, the inelastic-collapse trap of hard spheres
    "resting_bed": ["--U", "0.1", "--bed", "settled", "--particles", "3110", "--time", "0.02"],
    # strongly dissipative, rough collisions; without gas flow, so that the energy balance closes
    "inelastic_rough": ["--restitution", "0.5", "--friction", "0.5", "--U", "0"] + LOOSE,
    # gas fields every 2.5 ms for the momentum balance
    "fast_gas": ["--U", "3"] + LOOSE[:-1] + ["0.0025"],
    # cells of 2 d_p: crowded cells, the gas-fraction clamp must engage and be counted
    "fine_grid": ["--cells", "29", "--bed", "settled", "--particles", "3110", "--time", "0.01"],
    # cells of 14.5 d_p: the whole bed inside the bottom row of cells
    "coarse_grid": ["--cells", "4"] + LOOSE,
    # ten times the default gas (and particle) step
    "large_gas_step": ["--dt", "1e-3"] + LOOSE,
    "no_gas_flow": ["--U", "0"] + LOOSE,
    # physically invalid input: must stop with a message that says what to change
    "overlapping_particles": ["--particles", "3110", "--time", "0.01"],  # + --bed (made in the test)
    "invalid_restitution": ["--restitution", "1.5", "--particles", "600", "--bed", "loose", "--time", "0.01"],
}


def option(options, name):
    return options[options.index(name) + 1] if name in options else DEFAULTS[name]


def run(run_script, case, options):
    cmd = [run_script] + options + ["--out", case, "--no-post"]
    print("$ " + " ".join(cmd))
    # LIGGGHTS' log may hold bytes that are not UTF-8
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                       errors="replace")
    print(p.stdout[-3000:])
    return p.returncode, p.stdout


def read_bed_csv(case):
    return np.genfromtxt(os.path.join(case, "postProcessing", "lecosim", "bed.csv"), delimiter=",", names=True)


def sample_at(bed, column, t):
    """bed.csv's value of column at time t (a 1 ms sample), or None if there is none."""
    k = np.flatnonzero(np.abs(bed["time"] - t) < 1e-9)
    return bed[column][k[0]] if len(k) else None


def dumps(case, dt):
    """[(t, {'points', 'v', 'omegaz', 'radius', ...})] of the case's particle dumps, by time."""
    return [(round(step * dt, 9), bedstats.read_particle_vtk(path)) for step, path in bedstats.particle_dumps(case)]


def field(case, t, name):
    return foamcase.read_internal_field(os.path.join(case, t, name))


class Grid:
    """The case's uniform gas grid: nx from --cells, rows from the field's cell count."""

    def __init__(self, nx, cells):
        if cells % nx:
            raise ValueError("%d gas cells are not whole rows of --cells %d" % (cells, nx))
        self.nx, self.ny = nx, cells // nx
        self.dx, self.dy = WIDTH / nx, HEIGHT / self.ny
        self.cell_volume = self.dx * self.dy * DEPTH


# ------------------------------------------------------------------------------ common checks
def check_fields(case, grid_x, bed, particles, failures):
    """Finite fields, 0 < eps <= 1, and the disc area of the particles in every written eps field."""
    disc_area = particles * math.pi * D_P ** 2 / 4
    times = foamcase.time_dirs(case)
    if not times:
        failures.append("no gas fields were written")
    for t, name in times:
        for f in ("U", "p", "gasFraction"):
            if not np.all(np.isfinite(field(case, name, f))):
                failures.append("non-finite values in %s/%s" % (name, f))
        eps = field(case, name, "gasFraction")
        grid = Grid(grid_x, len(eps))
        if eps.min() <= 0 or eps.max() > 1:
            failures.append("gas fraction at t = %s outside (0, 1]: [%g, %g]" % (name, eps.min(), eps.max()))
            continue
        area = (((1 - eps) / HOOMANS_K) ** (2.0 / 3.0) * grid.dx * grid.dy).sum()
        floor = int(np.sum(np.abs(eps - FCC_GAS_FRACTION) < 1e-12))
        clamped = sample_at(bed, "clampedCells", t)
        print("t = %s s: the eps field holds %.9e m2 of disc area, the particles %.9e m2 (%+.1e); %d cells at "
              "the clamp floor, clampedCells %s" % (name, area, disc_area, area / disc_area - 1, floor, clamped))
        if clamped is not None and floor != clamped:
            failures.append("t = %s: %d cells at the floor eps = %.6f, but bed.csv reports clampedCells = %d"
                            % (name, floor, FCC_GAS_FRACTION, clamped))
        if floor == 0 and abs(area / disc_area - 1) > 1e-9:
            failures.append("t = %s: the gas fraction holds %.6e m2 of disc area (inverse of eq. 17), not the "
                            "particles' %.6e m2" % (name, area, disc_area))
        if floor > 0 and area > disc_area * (1 + 1e-9):
            failures.append("t = %s: clamped cells, yet the field holds more disc area (%.6e m2) than the "
                            "particles (%.6e m2)" % (name, area, disc_area))


def check_collision_series(case, options, particles, failures):
    collisions = option(options, "--collisions")
    path = os.path.join(case, "post", "collisions.txt")
    if collisions != "hardsphere":
        print("collision statistics skipped: --collisions %s has no fix hardsphere/louge, so no %s"
              % (collisions, path))
        return
    if not os.path.exists(path):
        failures.append("the hard-sphere fix ran but wrote no %s" % path)
        return
    # step, collisions per step, most collisions of one particle, steps ended by the total cap
    # (cumulative), particles found behind a wall (cumulative), particles stopped by the per-particle cap
    stats = np.loadtxt(path, comments="#", ndmin=2)
    if len(stats) == 0:
        failures.append("%s has no rows" % path)
        return
    bound = MAX_COLLISIONS_PER_PARTICLE * particles
    print("%s: %d rows; collisions per step: mean %.1f, largest 100-step mean %.1f (bound %d); most of one "
          "particle %.1f; total-cap steps %g, escapes %g at the end" % (path, len(stats), stats[:, 1].mean(),
                                                                     stats[:, 1].max(), bound, stats[:, 2].max(),
                                                                     stats[-1, 3], stats[-1, 4]))
    if stats[:, 1].max() > bound:
        failures.append("collisions per step %.0f above the per-particle bound %d" % (stats[:, 1].max(), bound))
    for col, what in ((3, "steps ended early by the total cap"), (4, "particles found behind a wall")):
        series = stats[:, col]
        drop = np.flatnonzero(np.diff(series) < 0)
        if len(drop):
            k = drop[0]
            failures.append("%s is cumulative but fell from %g (step %d) to %g (step %d)"
                            % (what, series[k], stats[k, 0], series[k + 1], stats[k + 1, 0]))
        if series.max() != 0:
            k = np.flatnonzero(series)[0]
            failures.append("%s: %g by step %d (must stay 0)" % (what, series[k], stats[k, 0]))


def common_checks(case, options, particles, failures):
    bed = read_bed_csv(case)
    for name in bed.dtype.names:
        if not np.all(np.isfinite(bed[name])):
            failures.append("bed.csv column %s has non-finite values" % name)
    lost = bed["particles"] != particles
    if lost.any():
        failures.append("particle count changed: %s instead of %d at t = %.4f s"
                        % (bed["particles"][lost][0], particles, bed["time"][lost][0]))
    check_fields(case, int(option(options, "--cells")), bed, particles, failures)
    check_collision_series(case, options, particles, failures)
    print("simulated %.4f s; pressure drop %.1f .. %.1f Pa; clamped cells at most %d"
          % (bed["time"][-1], bed["pressureDrop"].min(), bed["pressureDrop"].max(), bed["clampedCells"].max()))
    return bed


# ------------------------------------------------------------------------------ physics per case
def bed_weight_per_area(particles):
    """N m_p g / (W d_p): the 2D bed's weight on the distributor, the fluidized pressure drop."""
    return particles * M_P * G / (WIDTH * DEPTH)


def gas_density(case):
    return foamcase.read_dict_scalar(os.path.join(case, "constant", "transportProperties"), "rhoGas")


def check_energy_never_grows(case, dt, failures):
    """Without gas flow nothing feeds the particles: collisions and drag only dissipate. So the
    particles' kinetic, rotational and potential energy (buoyant weight, I = m d^2 / 10) plus the
    gas's kinetic energy never grows from one dump to the next, and friction spins the particles."""
    rho_g = gas_density(case)
    energies = []
    for t, d in dumps(case, dt):
        d_i = 2 * d["radius"]
        m = RHO_S * math.pi * d_i ** 3 / 6
        kinetic = 0.5 * np.sum(m * np.sum(d["v"] ** 2, axis=1))
        rotational = 0.5 * np.sum(m * d_i ** 2 / 10 * d["omegaz"] ** 2)
        potential = np.sum(m * (1 - rho_g / RHO_S) * G * d["points"][:, 1])
        gas = 0.0
        name = "%g" % t
        if t > 0:
            if not os.path.isdir(os.path.join(case, name)):
                failures.append("no gas fields at t = %s, the time of a particle dump" % name)
                return
            eps, u = field(case, name, "gasFraction"), field(case, name, "U")
            cell_volume = WIDTH * HEIGHT * DEPTH / len(eps)  # a uniform grid
            gas = 0.5 * rho_g * np.sum(eps * np.sum(u ** 2, axis=1)) * cell_volume
        energies.append((t, kinetic, rotational, potential, gas))
        print("t = %.3f s: particles' kinetic %.4e J, rotational %.4e J, potential %.8e J; gas kinetic %.3e J"
              % (t, kinetic, rotational, potential, gas))
    if len(energies) < 3:
        failures.append("%d particle dumps; the energy balance needs at least 3" % len(energies))
        return
    total = [k + r + p + g for _, k, r, p, g in energies]
    # float32 positions in the dumps: 1e-7 of the potential energy is their rounding
    tolerance = 1e-7 * energies[0][3]
    for (t0, *_), (t1, *_), e0, e1 in zip(energies, energies[1:], total, total[1:]):
        if e1 > e0 + tolerance:
            failures.append("the energy grew from %.8e J at t = %.3f s to %.8e J at t = %.3f s without gas flow"
                            % (e0, t0, e1, t1))
    released = total[0] - total[-1]
    print("energy dissipated over the run %.4e J, kinetic energy left %.3e J" % (released, energies[-1][1]))
    if max(r for _, _, r, _, _ in energies) <= 0:
        failures.append("friction never spun a particle (rotational energy stays 0)")
    # the loose rows fall about a tenth of a diameter per row and come to rest: what is left moving
    # is a small part of what the fall released
    if energies[-1][1] > 0.01 * released:
        failures.append("the bed is still moving at the end: kinetic energy %.3e J, more than 1 %% of the %.3e J "
                        "the fall released" % (energies[-1][1], released))


def check_momentum_balance(case, options, particles, dt, failures):
    """The column's vertical momentum balance (particles + gas), between the particle dumps after
    the bed has left the distributor: the change of the particles' and the gas's momentum equals
    the impulse of the pressure on the inlet and the outlet, of the momentum the gas carries in and
    out (the inlet gives U / eps of the bottom cells, template/0/U), of the weight of both, and of
    the part of the pressure-gradient force that the gas does not give: the particles get
    -V_p grad p (the solver's particlePressureGradient field), the gas gives -(1 - eps) grad p per volume, and eq. 17 makes 1 - eps a translated
    area fraction rather than the particles' volume fraction (3 to 5 % of the weight here).
    Left out: the side walls' friction on particles and gas, and the trapezoid rule over samples
    0.0025 s (forces) and 0.02 s (the pressure-gradient term, at the dumps) apart; 3 % of the
    weight's impulse bounds them."""
    rho_g, nx, U = gas_density(case), int(option(options, "--cells")), float(option(options, "--U"))
    area = WIDTH * DEPTH
    weight = particles * M_P * G
    times, force, gas_momentum = [], [], {}
    for t, name in foamcase.time_dirs(case):
        p_in = foamcase.read_patch_field(os.path.join(case, name, "p"), "inlet").mean()
        p_out = foamcase.read_patch_field(os.path.join(case, name, "p"), "outlet").mean()
        eps, u = field(case, name, "gasFraction"), field(case, name, "U")
        grid = Grid(nx, len(eps))
        gas_mass = rho_g * eps.sum() * grid.cell_volume
        flux_in = rho_g * np.mean(U ** 2 / eps[:nx]) * area
        flux_out = rho_g * np.mean(eps[-nx:] * u[-nx:, 1] ** 2) * area
        times.append(t)
        force.append((p_in - p_out) * area + flux_in - flux_out - (gas_mass + particles * M_P) * G)
        gas_momentum[round(t, 9)] = rho_g * np.sum(eps * u[:, 1]) * grid.cell_volume
    times, force = np.array(times), np.array(force)
    print("net vertical force on the column / the bed's weight: %.3f at t = %g s .. %.3f at t = %g s (%d samples)"
          % (force[0] / weight, times[0], force[-1] / weight, times[-1], len(times)))
    if len(force) == 0 or force[0] <= 0:
        failures.append("the gas does not lift the bed at the first written time (net force %s N)"
                        % (force[0] if len(force) else "none"))
        return
    series = dumps(case, dt)
    lifted = [(t, d) for t, d in series if t > 0 and (d["points"][:, 1] - d["radius"]).min() > 0.25 * D_P]
    if len(lifted) < 2:
        failures.append("the bed never left the distributor (lowest particle within d_p/4 of it at every dump)")
        return
    momentum, unbalanced = {}, {}
    for t, d in lifted:
        name = "%g" % t
        eps = field(case, name, "gasFraction")
        grid = Grid(nx, len(eps))
        # the vertical pressure gradient each cell's particles feel, as the solver gave it to them
        # (particlePressureGradient.H: at a jump of the drag it is not the central difference of p)
        dpdy = field(case, name, "particlePressureGradient")[:, 1].reshape(grid.ny, grid.nx)
        # the particles' volume per cell with the interpolation's (cloud-in-cell) weights
        volume = cloud_in_cell_solids(d["points"], grid) * grid.dx * grid.dy / (math.pi * D_P ** 2 / 4) * V_P
        unbalanced[t] = -np.sum((volume - (1 - eps.reshape(grid.ny, grid.nx)) * grid.cell_volume) * dpdy)
        momentum[t] = M_P * np.sum(d["v"][:, 1])
    print("pressure-gradient force the particles get beyond what the gas gives / weight: %s"
          % " ".join("%.3f" % (unbalanced[t] / weight) for t in sorted(unbalanced)))
    t_a = lifted[0][0]
    for k in range(1, len(lifted)):
        t_b = lifted[k][0]
        sel = (times >= t_a - 1e-9) & (times <= t_b + 1e-9)
        at = [t for t, _ in lifted[:k + 1]]
        impulse = np.trapz(force[sel], times[sel]) + np.trapz([unbalanced[t] for t in at], at)
        change = momentum[t_b] - momentum[t_a] + gas_momentum[round(t_b, 9)] - gas_momentum[round(t_a, 9)]
        bound = 0.03 * weight * (t_b - t_a)
        print("t = %.2f .. %.2f s: momentum change %.4e N s, impulse %.4e N s, difference %.1f %% of the "
              "weight's impulse (bound 3 %%)" % (t_a, t_b, change, impulse,
                                                  100 * (change - impulse) / (weight * (t_b - t_a))))
        if abs(change - impulse) > bound:
            failures.append("t = %.2f .. %.2f s: the column's momentum changed by %.4e N s, the forces on it gave "
                            "%.4e N s (more than 3 %% of the weight's impulse apart)" % (t_a, t_b, change, impulse))
    y0, y1 = series[0][1]["points"][:, 1].mean(), series[-1][1]["points"][:, 1].mean()
    print("centre of mass %.4f m at the start, %.4f m at the end" % (y0, y1))
    if y1 < y0 + D_P:
        failures.append("the bed's centre of mass rose by %.2e m only (less than d_p)" % (y1 - y0))


def cloud_in_cell_solids(points, grid):
    """The 2D solids (disc-area) fraction of each cell from the particles' centres: each particle's
    cell-sized square spread over the four cells it overlaps by overlapping area, the part outside
    the grid folded back onto the wall cell (docs/coupler.md, areaWeighted); row-major (y, x)."""
    area = np.zeros((grid.ny, grid.nx))
    disc = math.pi * D_P ** 2 / 4
    sx, sy = points[:, 0] / grid.dx - 0.5, points[:, 1] / grid.dy - 0.5
    ix, iy = np.floor(sx).astype(int), np.floor(sy).astype(int)
    fx, fy = sx - ix, sy - iy
    for ox, wx in ((0, 1 - fx), (1, fx)):
        for oy, wy in ((0, 1 - fy), (1, fy)):
            np.add.at(area, (np.clip(iy + oy, 0, grid.ny - 1), np.clip(ix + ox, 0, grid.nx - 1)), wx * wy * disc)
    return area / (grid.dx * grid.dy)


def check_coarse_cells(case, options, dt, failures):
    """Cells of 14.5 d_p hold the whole bed in the bottom rows: each cell's gas fraction is eq. 17 of
    the cloud-in-cell disc area of the particles, recomputed here from the last particle dump."""
    t, d = dumps(case, dt)[-1]
    name = "%g" % t
    eps = field(case, name, "gasFraction")
    grid = Grid(int(option(options, "--cells")), len(eps))
    expected = 1 - HOOMANS_K * cloud_in_cell_solids(d["points"], grid).ravel() ** 1.5
    worst = np.abs(eps - expected).max()
    rows = int(np.ceil((d["points"][:, 1].max() + grid.dy / 2) / grid.dy))
    print("t = %s s: %d of %d rows hold particles; largest |eps - eq. 17 of the cloud-in-cell solids| = %.2e; "
          "bottom row's eps %s" % (name, rows, grid.ny, worst, np.round(eps[:grid.nx], 4)))
    # the particles move by less than 1e-6 m in the step between the dump and the field at rest
    if worst > 1e-4:
        failures.append("t = %s: the coarse cells' gas fraction differs from eq. 17 of the cloud-in-cell "
                        "solids of the particles by up to %.2e" % (name, worst))
    if np.any(eps.reshape(grid.ny, grid.nx)[rows:] != 1):
        failures.append("t = %s: cells above row %d, which no particle's square reaches, have eps < 1" % (name, rows))


def check_same_fall_as_default_step(run_script, work, case, options, dt, failures):
    """The same bed with the default step: the centre of mass agrees at every dump within the
    kick-drift scheme's first-order error, which for a fall under gravity is g dt t / 2 per run."""
    reference = case + "_reference"
    ref_options = [o for k, o in enumerate(options) if o != "--dt" and (k == 0 or options[k - 1] != "--dt")]
    shutil.rmtree(reference, ignore_errors=True)
    rc, _ = run(run_script, reference, ref_options)
    if rc != 0:
        failures.append("the reference run with the default step failed (exit %d)" % rc)
        return
    dt_ref = float(DEFAULTS["--dt"])
    big = {t: d["points"][:, 1].mean() for t, d in dumps(case, dt)}
    small = {t: d["points"][:, 1].mean() for t, d in dumps(reference, dt_ref)}
    common = sorted(set(big) & set(small))
    if len(common) < 3:
        failures.append("only %d particle dumps at common times" % len(common))
    for t in common:
        bound = G * (dt - dt_ref) * t / 2
        print("t = %.3f s: centre of mass %.6f m (dt %g s), %.6f m (dt %g s), difference %.2e m, bound %.2e m"
              % (t, big[t], dt, small[t], dt_ref, big[t] - small[t], bound))
        if abs(big[t] - small[t]) > bound + 1e-12:
            failures.append("t = %.3f s: the centre of mass with dt = %g s is %.2e m from the default step's, more "
                            "than the scheme's g dt t / 2 = %.2e m" % (t, dt, big[t] - small[t], bound))


def overlapping_bed(path):
    """The settled bed with atom 2 moved onto atom 1, a quarter diameter apart (same height)."""
    lines = open(SETTLED_3110).read().split("\n")
    start = lines.index("Atoms") + 2
    rows = {lines[k].split()[0]: k for k in range(start, start + 3110)}
    # atom_style granular: atom-ID atom-type diameter density x y z
    x1 = lines[rows["1"]].split()
    w = lines[rows["2"]].split()
    w[4] = repr(float(x1[4]) + 0.25 * D_P)
    w[5] = x1[5]
    lines[rows["2"]] = " ".join(w)
    open(path, "w").write("\n".join(lines))


def check_overlap_message(rc, out, failures):
    """The fix refuses the pair: it names atom IDs 1 and 2, their centre distance (a quarter of d_p,
    as moved here) against the sum of radii (d_p), and the remedy (the overlap keyword)."""
    if rc == 0:
        failures.append("a bed with overlapping particles ran without an error")
    lines = [l for l in out.splitlines() if re.search(r"\boverlap", l, re.I)]
    ids = [l for l in lines if re.search(r"\batom IDs? 1 and 2\b", l)]
    if not ids:
        failures.append("no error line names the overlapping atom IDs 1 and 2")
        return
    numbers = [float(x) for x in re.findall(r"[-+]?\d+\.?\d*(?:[eE][-+]?\d+)?", ids[0])]
    for value, what in ((0.25 * D_P, "centre distance d_p/4"), (D_P, "sum of radii d_p")):
        if not any(abs(x - value) <= 1e-6 * value for x in numbers):
            failures.append("the error does not give the %s = %g m: %s" % (what, value, ids[0].strip()))
    if not re.search(r"\ballow\b", ids[0], re.I):
        failures.append("the error does not name the remedy (overlap allow): %s" % ids[0].strip())


def check_restitution_message(rc, out, case, failures):
    """--restitution 1.5 is refused before anything runs, naming the option, the value and [0, 1]."""
    if rc == 0:
        failures.append("--restitution 1.5 was accepted")
    named = [l for l in out.splitlines() if "--restitution" in l and re.search(r"(?<![\d.])1\.5(?![\d.])", l)]
    if not named:
        failures.append("no message line names --restitution and the value 1.5")
    elif not any(re.search(r"\[0, ?1\]", l) for l in named):
        failures.append("the message does not give the valid range [0, 1]: %s" % named[0].strip())
    if os.path.exists(os.path.join(case, "log.lecosimFoam")):
        failures.append("the solver started although --restitution was invalid")


def main():
    run_script, work, name = sys.argv[1:4]
    if name == "list":
        print(" ".join(CASES))
        return 0
    if name not in CASES:
        print("unknown case %r; one of: %s" % (name, " ".join(CASES)))
        return 2
    options = list(CASES[name])
    case = os.path.join(work, name)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    particles = int(options[options.index("--particles") + 1])
    dt = float(option(options, "--dt"))
    failures = []

    if name == "overlapping_particles":
        bed_file = os.path.join(work, "overlapping.data")
        overlapping_bed(bed_file)
        rc, out = run(run_script, case, options + ["--bed", bed_file])
        check_overlap_message(rc, out, failures)
        return foamcase.finish(failures, "overlapping particles stopped with a clear message")
    if name == "invalid_restitution":
        rc, out = run(run_script, case, options)
        check_restitution_message(rc, out, case, failures)
        return foamcase.finish(failures, "invalid restitution refused with a clear message")

    rc, out = run(run_script, case, options)
    if rc != 0:
        return foamcase.finish(["the run failed (exit %d)" % rc], "")
    bed = common_checks(case, options, particles, failures)
    late = bed["time"] >= 0.5 * bed["time"][-1]

    if name == "resting_bed":
        # at rest the bed keeps its height: it may close the gaps of 1 % of d_p the settling run
        # leaves between the spheres (cases/wachem2001/in.settle), and its surface may move by less
        # than one diameter
        h0, h = bed["bedHeight"][0], bed["bedHeight"]
        bound = 0.01 * h0 + D_P
        print("bed height %.5f m at the start, %.5f .. %.5f m after (bound %.5f m)" % (h0, h.min(), h.max(), bound))
        if np.abs(h - h0).max() > bound:
            failures.append("the resting bed moved by %.2e m, more than %.2e m" % (np.abs(h - h0).max(), bound))
    elif name == "fine_grid":
        # the count is checked against the cells at the floor of each written field (check_fields);
        # the log holds "clamp" in the settings it prints whether or not a cell was clamped
        if bed["clampedCells"].max() < 1:
            failures.append("cells of 2 d_p in the packed bed, yet no cell was clamped (clampedCells stays 0)")
    elif name == "fast_gas":
        check_momentum_balance(case, options, particles, dt, failures)
    elif name == "coarse_grid":
        check_coarse_cells(case, options, dt, failures)
    elif name == "large_gas_step":
        check_same_fall_as_default_step(run_script, work, case, options, dt, failures)
    elif name in ("inelastic_rough", "no_gas_flow"):
        check_energy_never_grows(case, dt, failures)
    if name == "no_gas_flow":
        # no flow: the bed falls and rests on the distributor, and the gas carries none of its
        # weight: the pressure drop from 5 mm to the outlet is the gas's own hydrostatic head
        head = gas_density(case) * G * (HEIGHT - 0.005)
        w = bed_weight_per_area(particles)
        dp = np.abs(bed["pressureDrop"][late] - head).max()
        print("second half: largest |pressure drop - gas head %.2f Pa| = %.2f Pa; bed weight %.1f Pa" % (head, dp, w))
        if dp > 0.05 * w:
            failures.append("without gas flow the pressure drop strayed %.1f Pa from the gas's head %.2f Pa, more "
                            "than 5 %% of the bed weight %.1f Pa" % (dp, head, w))
    return foamcase.finish(failures, "stress case %s passed" % name)


if __name__ == "__main__":
    sys.exit(main())
