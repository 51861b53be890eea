#!/usr/bin/python3
"""Helpers of cases/wachem2001/dpmfoam/run (OpenFOAM's DPMFoam on the van Wachem et al. 2001 bed).

  tsuji-alpha E            the damping coefficient alpha of pairSpringSliderDashpot whose normal
                           impact rebounds with restitution E
  box BED                  the bed file's box: "width zlo zhi" (xlo must be 0), for the 3D column
  positions BED OUT --diameter D [--dimension 2|3]
                           LIGGGHTS data file (lines "id type diameter density x y z ..." after
                           "Atoms") -> OpenFOAM kinematicCloudPositions: in 2D the centres in the
                           plane z = 0, in 3D as they are
  benchmark CASE ...       OUT/benchmark.json from the run's log and function-object output
"""
import argparse
import json
import math
import os
import re
import sys

import numpy as np


def fail(msg):
    sys.exit("dpmfoam_case.py: ERROR: " + msg)


# --- restitution -> Tsuji's alpha ---------------------------------------------------------------
def restitution_of_alpha(alpha):
    """Restitution of a normal impact under F = k d^1.5 - alpha sqrt(M k) d^0.25 d' (OpenFOAM's
    pairSpringSliderDashpot and wallSpringSliderDashpot with b = 1.5). With d = L x, t = T s,
    T^2 = M / (k L^0.5) and L/T the impact speed the equation is x'' = -x^1.5 - alpha x^0.25 x',
    x(0) = 0, x'(0) = 1, so e depends on alpha only (the point of Tsuji's d^0.25)."""
    from scipy.integrate import solve_ivp

    def rhs(_, y):
        x = max(y[0], 0.0)
        return [y[1], -x ** 1.5 - alpha * x ** 0.25 * y[1]]

    def separated(_, y):
        return y[0]
    separated.terminal = True
    separated.direction = -1
    sol = solve_ivp(rhs, [0.0, 100.0], [0.0, 1.0], events=separated, rtol=1e-10, atol=1e-12,
                    max_step=0.01)
    if not sol.t_events[0].size:
        return 0.0  # overdamped: never separates within the window
    return -sol.y_events[0][0][1]


def tsuji_alpha(e):
    from scipy.optimize import brentq
    if not 0.0 < e < 1.0:
        fail("restitution %g: must be in (0, 1) (Table 1: 0.9)" % e)
    lo, hi = 1e-6, 5.0
    if restitution_of_alpha(hi) > e:
        fail("restitution %g is below what alpha <= %g gives" % (e, hi))
    return brentq(lambda a: restitution_of_alpha(a) - e, lo, hi, xtol=1e-10)


# --- bed file -> kinematicCloudPositions ----------------------------------------------------------
def read_liggghts_atoms(path):
    try:
        lines = open(path).read().splitlines()
    except OSError as err:
        fail("--bed %s: cannot read it (%s)" % (path, err))
    count = None
    for line in lines[:50]:
        m = re.match(r"\s*(\d+)\s+atoms\s*$", line)
        if m:
            count = int(m.group(1))
    try:
        start = next(i for i, l in enumerate(lines) if l.strip().split("#")[0].strip() == "Atoms")
    except StopIteration:
        fail("--bed %s: no 'Atoms' section; expected a LIGGGHTS data file with lines "
             "'id type diameter density x y z' after 'Atoms'" % path)
    rows = []
    for n, line in enumerate(lines[start + 1:], start + 2):
        words = line.split("#")[0].split()
        if not words:
            if rows:
                break  # blank line after the atoms: next section
            continue
        if not re.match(r"^-?\d", words[0]):
            break  # the next section's title (Velocities, ...)
        if len(words) < 7:
            fail("--bed %s line %d: '%s' has %d columns; expected 'id type diameter density x y z'"
                 % (path, n, line.strip(), len(words)))
        rows.append([float(w) for w in words[:7]])
    atoms = np.array(rows)
    if count is None:
        fail("--bed %s: no 'N atoms' header line" % path)
    if len(atoms) != count:
        fail("--bed %s: header says %d atoms, the Atoms section has %d" % (path, count, len(atoms)))
    return atoms


def read_box(path):
    """(xlo, xhi), (ylo, yhi), (zlo, zhi) of a LIGGGHTS data file's header."""
    box = {}
    try:
        for line in open(path).read().splitlines()[1:60]:
            words = line.split("#")[0].split()
            if len(words) == 4 and words[2][1:] == "lo" and words[3][1:] == "hi":
                box[words[2][0]] = (float(words[0]), float(words[1]))
    except (OSError, ValueError) as err:
        fail("--bed %s: cannot read its box (%s)" % (path, err))
    missing = [a for a in "xyz" if a not in box]
    if missing:
        fail("--bed %s: no '%s' line in its header" % (path, " ".join("%slo %shi" % (a, a) for a in missing)))
    return box


def box(args):
    b = read_box(args.bed)
    if abs(b["x"][0]) > 1e-12:
        fail("--bed %s: xlo = %g m; the column starts at x = 0" % (args.bed, b["x"][0]))
    print("%.10g %.10g %.10g" % (b["x"][1], b["z"][0], b["z"][1]))


def positions(args):
    atoms = read_liggghts_atoms(args.bed)
    d, x, y, z = atoms[:, 2], atoms[:, 4], atoms[:, 5], atoms[:, 6]
    # manualInjection gives every parcel one diameter (sizeDistribution fixedValue).
    bad = np.abs(d - args.diameter) > 1e-6 * args.diameter
    if bad.any():
        i = int(np.argmax(bad))
        fail("--bed %s: particle id %d has diameter %g m; this case injects one diameter, %g m"
             % (args.bed, int(atoms[i, 0]), d[i], args.diameter))
    r = 0.5 * args.diameter
    # Every centre at least one radius inside the column: a particle overlapping a wall at t = 0
    # would be pushed out with the spring's full force.
    inside = r * (1 - 1e-6)
    outside = (x < inside) | (x > args.width - inside) | (y < inside) | (y > args.height - inside)
    if args.dimension == 3:
        outside |= (z < args.zlo + inside) | (z > args.zhi - inside)
    elif np.abs(z).max() > 1e-12:
        fail("--bed %s: centres off the plane z = 0 (a 3D bed?); give --dimension 3" % args.bed)
    if outside.any():
        i = int(np.argmax(outside))
        fail("--bed %s: particle id %d at (%g, %g, %g) m is closer than one radius (%g m) to the walls of "
             "the %g m x %g m column (z from %g to %g m in 3D)"
             % (args.bed, int(atoms[i, 0]), x[i], y[i], z[i], r, args.width, args.height, args.zlo, args.zhi))
    with open(args.out, "w") as f:
        where = "centres as in the file" if args.dimension == 3 else "centres in the mid-plane z = 0"
        f.write("/*  kinematicCloudPositions: the %d particles of %s, %s */\n"
                % (len(atoms), os.path.abspath(args.bed), where))
        f.write("FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
                "    class       vectorField;\n    object      kinematicCloudPositions;\n}\n\n")
        f.write("%d\n(\n" % len(atoms))
        for xi, yi, zi in zip(x, y, z if args.dimension == 3 else np.zeros_like(z)):
            f.write("(%.10e %.10e %.10e)\n" % (xi, yi, zi))
        f.write(")\n")
    print(len(atoms))


# --- benchmark.json ----------------------------------------------------------------------------
def read_table(path):
    """OpenFOAM function-object .dat: '#' header lines, whitespace columns."""
    rows = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        rows.append([float(w) for w in line.replace("(", " ").replace(")", " ").split()])
    return np.array(rows)


def function_object_file(case, name, file_name):
    base = os.path.join(case, "postProcessing", name)
    if not os.path.isdir(base):
        fail("no %s: the function object %s wrote nothing" % (base, name))
    # One folder per (re)start time; concatenate them in time order.
    starts = sorted(os.listdir(base), key=float)
    tables = [read_table(os.path.join(base, s, file_name)) for s in starts
              if os.path.isfile(os.path.join(base, s, file_name))]
    tables = [t for t in tables if t.size]
    if not tables:
        fail("%s: no %s with data" % (base, file_name))
    return np.vstack(tables)


_NUM = r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"
NUMBER_TRIPLE = r"\(\s*" + _NUM + r"\s+" + _NUM + r"\s+" + _NUM + r"\s*\)"


def particle_heights(case):
    """Particle centre heights at each written time, from lagrangian/kinematicCloud/positions."""
    out = []
    for t in sorted((d for d in os.listdir(case) if re.match(r"^[0-9.eE+-]+$", d)), key=float):
        path = os.path.join(case, t, "lagrangian", "kinematicCloud", "positions")
        if float(t) == 0 or not os.path.isfile(path):
            continue
        text = open(path).read()
        body = text[text.index("(", text.index("}")):]
        ys = [float(m.group(2)) for m in re.finditer(NUMBER_TRIPLE, body)]
        out.append((float(t), np.array(ys)))
    return out


def step_costs(log):
    """Per gas step of log.DPMFoam: (time, move-collide sub-cycles, CPU seconds of the step), the CPU
    seconds from the differences of OpenFOAM's ExecutionTime (the process's CPU time) after each
    step. A step without a sub-cycle line moved the cloud once."""
    steps = []
    for block in re.split(r"^Time = ", log, flags=re.M)[1:]:
        t = float(block.split(None, 1)[0])
        sub = re.search(r"^\s*(\d+) move-collide subCycles", block, re.M)
        cpu = re.search(r"^ExecutionTime = (\S+) s", block, re.M)
        if cpu:
            steps.append((t, int(sub.group(1)) if sub else 1, float(cpu.group(1))))
    return [(t, n, c - (steps[i - 1][2] if i else 0.0)) for i, (t, n, c) in enumerate(steps)]


def step_summary(steps, particles):
    """Cost per gas step over the second half of the run (the first steps start the cloud at rest)."""
    if len(steps) < 2:
        return {}
    half = steps[len(steps) // 2:]
    cpu = np.array([c for _, _, c in half])
    sub = np.array([n for _, n, _ in half])
    per_sub = cpu.sum() / sub.sum()
    return {
        "steps_measured": len(half),
        "steps_measured_from": half[0][0],
        "cpu_ms_per_gas_step": 1e3 * float(cpu.mean()),
        "cpu_ms_per_gas_step_median": 1e3 * float(np.median(cpu)),
        "subcycles_per_gas_step_mean": float(sub.mean()),
        "subcycles_per_gas_step_range": [int(sub.min()), int(sub.max())],
        "cpu_ms_per_subcycle": 1e3 * per_sub,
        "cpu_ns_per_particle_per_subcycle": 1e9 * per_sub / particles,
    }


def benchmark(args):
    case = args.case
    log = open(os.path.join(case, "log.DPMFoam"), errors="replace").read()
    times = [float(t) for t in re.findall(r"^Time = (\S+)", log, re.M)]
    if not times:
        fail("%s/log.DPMFoam has no 'Time =' line: DPMFoam did not step" % case)
    simulated = times[-1]
    parcels = re.findall(r"Current number of parcels\s*=\s*(\d+)", log)
    final_parcels = int(parcels[-1]) if parcels else 0
    lost = args.particles - final_parcels

    # Pressure drop: area-averaged kinematic p on the distributor minus the outlet value, in Pa.
    inlet = function_object_file(case, "inletPressure", "surfaceFieldValue.dat")
    t, p_in = inlet[:, 0], inlet[:, 1]
    dp = args.rho_gas * (p_in - args.p_out_kinematic)
    gas_head = args.rho_gas * 9.81 * args.height  # the gas's own weight, inside DPMFoam's p
    transient = args.transient if args.transient is not None else min(0.5, 0.25 * simulated)
    keep = t >= transient
    if keep.sum() < 2:
        fail("only %d pressure samples after the transient %g s: run longer than %g s"
             % (keep.sum(), transient, simulated))
    dp_mean, dp_std = float(dp[keep].mean()), float(dp[keep].std())

    # The probes sample every millisecond: a run shorter than that (a cost measurement) has none.
    sampled = simulated >= args.probe_interval * (1 - 1e-9)
    if sampled:
        probes = function_object_file(case, "wallPressures", "p")
        dp5 = args.rho_gas * (probes[:, 1] - args.p_out_kinematic)
        pk = probes[:, 0] >= transient
        alpha = function_object_file(case, "wallPressures", "alpha.air")
        eps45 = alpha[alpha[:, 0] >= transient, 2]
    else:
        dp5, pk, eps45 = np.zeros(0), np.zeros(0, bool), np.zeros(0)

    # The bed's weight per unit area of the column, N m_p g / (W D), D = d_p in 2D.
    m_p = args.rho_solid * math.pi * args.diameter ** 3 / 6
    depth = args.depth if args.dimension == 3 else args.diameter
    weight = args.particles * m_p * 9.81 / (args.width * depth)

    heights = [(tt, ys) for tt, ys in particle_heights(case) if tt >= transient and ys.size]
    bed = None
    if heights:
        # The bed surface as the height below which 95 % of the particle centres lie.
        h95 = np.array([np.percentile(ys, 95) for _, ys in heights])
        bed = {"samples": len(h95), "mean_m": float(h95.mean()), "std_m": float(h95.std()),
               "max_particle_height_m": float(max(ys.max() for _, ys in heights))}

    wall = args.wall_seconds
    # CPU time of the solver (GNU time's user + system): the machine may be shared, wall time not.
    cpu = None
    tpath = os.path.join(case, "time.txt")
    if os.path.isfile(tpath):
        ttxt = open(tpath).read()
        parts = [re.search(r"%s time \(seconds\): (\S+)" % k, ttxt) for k in ("User", "System")]
        if all(parts):
            cpu = sum(float(m.group(1)) for m in parts)
    res = {
        "solver": "DPMFoam",
        "dimension": args.dimension,
        "column_m": [args.width, args.height, depth],
        "U": args.U,
        "particles": args.particles,
        "simulated_time": simulated,
        "wall_seconds": wall,
        "wall_per_simulated_second": wall / simulated if simulated > 0 else None,
        "cpu_seconds": cpu,
        "cpu_per_simulated_second": cpu / simulated if cpu is not None and simulated > 0 else None,
        "peak_memory_mb": args.peak_memory_mb,
        "peak_memory_source": args.peak_memory_source,
        "pressure_drop_mean": dp_mean,
        "pressure_drop_std": dp_std,
        "pressure_drop_definition": "rho_g (area-average p on the distributor - p_outlet) [Pa], "
                                    "includes the gas head rho_g g H = %.1f Pa" % gas_head,
        "pressure_drop_5mm_mean": float(dp5[pk].mean()) if pk.any() else None,
        "transient_discarded": transient,
        "particles_lost": lost,
        "particles_final": final_parcels,
        "bed_weight_per_area": weight,
        "gas_fraction_45mm_mean": float(eps45.mean()) if eps45.size else None,
        "gas_fraction_45mm_std": float(eps45.std()) if eps45.size else None,
        "bed_height_95pct": bed,
        "collision_model": "pairCollision: pairSpringSliderDashpot + wallSpringSliderDashpot",
        "load_average_1min": os.getloadavg()[0],
    }
    res.update(step_summary(step_costs(log), args.particles))
    fluid = "bed height (95 %% of centres) %.3f +- %.3f m" % (bed["mean_m"], bed["std_m"]) if bed else \
        "no particle positions written after the transient"
    res["summary"] = (
        "DPMFoam, U = %g m/s, %d particles, %.4g s simulated in %.0f s wall (%.0f s per simulated s, "
        "%s CPU s per simulated s); "
        "pressure drop %.1f +- %.1f Pa after %.2f s (experiment 480 Pa, bed weight %.1f Pa + gas head "
        "%.1f Pa); %s; %d particles lost; peak memory %s MB."
        % (args.U, args.particles, simulated, wall, res["wall_per_simulated_second"] or 0,
           "%.0f" % res["cpu_per_simulated_second"] if cpu is not None else "unknown", dp_mean,
           dp_std, transient, weight, gas_head, fluid, lost,
           "%.0f" % args.peak_memory_mb if args.peak_memory_mb is not None else "unknown"))
    with open(os.path.join(case, "benchmark.json"), "w") as f:
        json.dump(res, f, indent=2)
        f.write("\n")
    print(res["summary"])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("tsuji-alpha")
    a.add_argument("e", type=float)
    p = sub.add_parser("positions")
    p.add_argument("bed")
    p.add_argument("out")
    p.add_argument("--diameter", type=float, required=True)
    p.add_argument("--width", type=float, default=0.0898)
    p.add_argument("--height", type=float, default=0.5)
    p.add_argument("--dimension", type=int, choices=(2, 3), default=2)
    p.add_argument("--zlo", type=float, default=0.0, help="front of the column [m] (3D)")
    p.add_argument("--zhi", type=float, default=0.0, help="back of the column [m] (3D)")
    x = sub.add_parser("box")
    x.add_argument("bed")
    b = sub.add_parser("benchmark")
    b.add_argument("case")
    b.add_argument("--U", type=float, required=True)
    b.add_argument("--particles", type=int, required=True)
    b.add_argument("--wall-seconds", type=float, required=True)
    b.add_argument("--peak-memory-mb", type=float, default=None)
    b.add_argument("--peak-memory-source", default="unknown")
    b.add_argument("--p-out-kinematic", type=float, required=True)
    b.add_argument("--rho-gas", type=float, default=1.28)
    b.add_argument("--rho-solid", type=float, default=1150.0)
    b.add_argument("--diameter", type=float, default=1.545e-3)
    b.add_argument("--width", type=float, default=0.0898)
    b.add_argument("--height", type=float, default=0.5)
    b.add_argument("--depth", type=float, default=None, help="column depth [m] (3D)")
    b.add_argument("--dimension", type=int, choices=(2, 3), default=2)
    b.add_argument("--probe-interval", type=float, default=1e-3,
                   help="sampling interval of the wall probes [s] (the template's 1000 Hz)")
    b.add_argument("--transient", type=float, default=None,
                   help="start-up time discarded [s]; default min(0.5, a quarter of the run)")
    args = ap.parse_args()
    if args.cmd == "tsuji-alpha":
        print("%.6g" % tsuji_alpha(args.e))
    elif args.cmd == "positions":
        positions(args)
    elif args.cmd == "box":
        box(args)
    else:
        benchmark(args)


if __name__ == "__main__":
    main()
