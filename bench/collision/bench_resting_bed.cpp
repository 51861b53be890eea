// Resting dense bed: the cost of enduring contacts (docs/collision.md, section 5 and 7).
//
// A packed bed at rest (a LIGGGHTS data file, e.g. the paper's 3110 particles or the 3D column's
// 17,562 written by cases/wachem2001/settle; 3D when the box is deeper than two diameters) under
// gravity, walls all round, the kick-drift step of the fix: the kick dv = -g dt to the awake
// particles, then Engine::step with the kicks and the history, so that particles at rest sleep
// across steps (--sleep no: every particle kicked at every step, the resting-contact rule per step
// only). Prints, per configuration: CPU ms per step, collisions per step, the largest count of one
// particle, particles brought to rest by the resting-contact rule and by the per-particle cap,
// particles asleep, kinetic energy, and the bed height before and after (2 <y> and max(y + r), in
// diameters).
//
//   bench_resting_bed FILE.data [--steps N] [--rest-velocity V] [--tc TC] [--max-collisions K] [--sleep yes|no]
//   bench_resting_bed FILE.data --compare      (rest_velocity 0, per-step rule, sleeping across steps)
//   bench_resting_bed FILE.data --fraction 0.33  (only the lowest third: a shallower bed)
//   bench_resting_bed FILE.data --steps 3000 --write compacted.data   (settle first, 0.3 s)
//
// A benchmark, not a test: the figures are written into docs/collision.md by hand.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "lecosim/collision/engine.hpp"
#include "resting_bed.hpp"

using namespace lecosim::collision;

namespace {

using Bed = bench::RestingBed;

[[noreturn]] void die(const std::string& msg) {
  std::cerr << "bench_resting_bed: " << msg << "\n";
  std::exit(2);
}

Bed read_data(const std::string& path) {
  try {
    return bench::read_resting_bed(path);
  } catch (const std::exception& e) {
    die(e.what());
  }
}

struct Heights {
  double mean2 = 0.0, top = 0.0;  // 2 <y> and max(y + r), m
};
Heights heights(const Bed& b) {
  Heights h;
  for (std::size_t i = 0; i < b.n(); ++i) {
    h.mean2 += 2.0 * b.x[3 * i + 1] / static_cast<double>(b.n());
    h.top = std::max(h.top, b.x[3 * i + 1] + b.r[i]);
  }
  return h;
}

struct Options {
  int steps = 1000;
  int warmup = 0;               // untimed steps first (the bed comes to rest, falls asleep)
  double rest_velocity = -1.0;  // < 0: the engine's default
  double tc = -1.0;
  long max_collisions = -1;
  bool sleep = true;            // particles at rest asleep across steps (the engine's default)
  int every = 0;                // > 0: print the step's figures every `every` steps
  std::string write;            // non-empty: write the bed after the run (positions, velocities 0)
};

void write_data(const Bed& b, const std::string& path) {
  std::ofstream out(path);
  if (!out) die("cannot write '" + path + "'");
  out.precision(17);
  out << "LIGGGHTS data file written by bench_resting_bed (lecosim)\n\n" << b.n() << " atoms\n1 atom types\n\n"
      << b.lo.x() << " " << b.hi.x() << " xlo xhi\n" << b.lo.y() << " " << b.hi.y() << " ylo yhi\n"
      << b.lo.z() << " " << b.hi.z() << " zlo zhi\n\nAtoms\n\n";
  for (std::size_t i = 0; i < b.n(); ++i) {
    const double rho = b.m[i] / sphere_mass(1.0, b.r[i]);
    out << b.id[i] << " 1 " << 2.0 * b.r[i] << " " << rho << " " << b.x[3 * i] << " " << b.x[3 * i + 1] << " "
        << b.x[3 * i + 2] << " 0 0 0\n";
  }
}

void run(const Bed& bed0, const Options& o, const char* label) {
  Bed bed = bed0;
  const double dt = 1e-4, g = 9.81, d = 2.0 * bed.r[0];
  EngineConfig c = bed.config();
  if (o.rest_velocity >= 0.0) c.rest_velocity = o.rest_velocity;
  if (o.tc >= 0.0) c.tc = o.tc;
  if (o.max_collisions > 0) c.max_collisions_per_particle = o.max_collisions;
  c.sleep = o.sleep;
  long warnings = 0;
  c.warn = [&warnings](const std::string&) { ++warnings; };
  Engine eng(c);
  const Heights h0 = heights(bed);
  double cpu = 0.0, rebuild = 0.0, ke_last = 0.0;
  long coll = 0, maxone = 0, capped = 0, rested = 0, caps = 0, asleep = 0, woken = 0;
  for (int k = 0; k < o.warmup + o.steps; ++k) {
    bed.apply_gravity(g, dt, o.sleep);
    const StepStats& s = eng.step(dt, bed.arrays(o.sleep), k * dt);
    ke_last = s.ke_translational + s.ke_rotational;
    if (o.every > 0 && (k + 1) % o.every == 0) {
      std::printf("  step %5d  %8.3f ms  %7ld collisions  max one %4ld  rested %5ld  capped %4ld  woken %4ld+%ld+%ld  "
                  "asleep %6ld  tc %6ld  KE %.3e J\n",
                  k + 1, 1e3 * s.step_cpu_seconds, s.collisions, s.max_collisions_one_particle, s.resting_particles,
                  s.capped_particles, s.woken_particles, s.woken_by_force, s.woken_by_support, s.sleeping_particles,
                  s.tc_activations, ke_last);
    }
    if (k < o.warmup) continue;
    cpu += s.step_cpu_seconds;
    rebuild += s.rebuild_cpu_seconds;
    coll += s.collisions;
    maxone = std::max(maxone, s.max_collisions_one_particle);
    capped += s.capped_particles;
    rested += s.resting_particles;
    caps += s.cap_reached ? 1 : 0;
    asleep += s.sleeping_particles;
    woken += s.woken_particles + s.woken_by_force + s.woken_by_support;
  }
  if (!o.write.empty()) write_data(bed, o.write);
  const Heights h1 = heights(bed);
  double mg_d = 0.0;
  for (double m : bed.m) mg_d += m * g * d;
  std::printf("%-34s steps %5d (after %d)  %8.3f ms/step (rebuild %.3f)  %9.1f coll/step  %6.2f coll/particle/step"
              "  max one %4ld  rested/step %7.1f  capped/step %7.1f  asleep/step %8.1f  woken/step %6.1f  cap hits %ld\n",
              label, o.steps, o.warmup, 1e3 * cpu / o.steps, 1e3 * rebuild / o.steps, double(coll) / o.steps,
              double(coll) / o.steps / double(bed.n()), maxone, double(rested) / o.steps, double(capped) / o.steps,
              double(asleep) / o.steps, double(woken) / o.steps, caps);
  std::printf("%-34s height 2<y>: %.4f -> %.4f d (change %+.4f d);  max(y+r): %.4f -> %.4f d;  "
              "KE after last step %.3e J = %.2e N m g d\n",
              "", h0.mean2 / d, h1.mean2 / d, (h1.mean2 - h0.mean2) / d, h0.top / d, h1.top / d, ke_last,
              ke_last / mg_d);
}

/// The lowest fraction f of the particles (by height): a shallower bed of the same packing.
Bed lowest(const Bed& b, double f) {
  std::vector<double> ys;
  for (std::size_t i = 0; i < b.n(); ++i) ys.push_back(b.x[3 * i + 1]);
  std::sort(ys.begin(), ys.end());
  const std::size_t keep = std::max<std::size_t>(1, static_cast<std::size_t>(f * b.n()));
  const double ycut = ys[keep - 1];
  Bed out;
  out.dimension = b.dimension;
  out.lo = b.lo;
  out.hi = b.hi;
  for (std::size_t i = 0; i < b.n(); ++i) {
    if (b.x[3 * i + 1] > ycut) continue;
    out.x.insert(out.x.end(), {b.x[3 * i], b.x[3 * i + 1], b.x[3 * i + 2]});
    out.v.insert(out.v.end(), {b.v[3 * i], b.v[3 * i + 1], b.v[3 * i + 2]});
    out.w.insert(out.w.end(), {b.w[3 * i], b.w[3 * i + 1], b.w[3 * i + 2]});
    out.r.push_back(b.r[i]);
    out.m.push_back(b.m[i]);
    out.id.push_back(b.id[i]);
  }
  out.kick.assign(3 * out.n(), 0.0);
  out.history.assign(kHistoryValues * out.n(), std::nan(""));
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::cout << "usage: bench_resting_bed FILE.data [--steps N] [--warmup N] [--rest-velocity V] [--tc TC] "
                 "[--max-collisions K] [--sleep yes|no] [--fraction F] [--every K] [--write OUT.data] [--compare]\n";
    return argc < 2 ? 2 : 0;
  }
  const Bed full = read_data(argv[1]);
  Options o;
  bool compare = false;
  double fraction = 1.0;
  for (int a = 2; a < argc; ++a) {
    const std::string key = argv[a];
    auto value = [&](const char* what) {
      if (a + 1 >= argc) die(key + " needs a value (" + what + ")");
      return std::string(argv[++a]);
    };
    if (key == "--steps") o.steps = std::atoi(value("count >= 1").c_str());
    else if (key == "--warmup") o.warmup = std::atoi(value("count >= 0").c_str());
    else if (key == "--rest-velocity") o.rest_velocity = std::atof(value("m/s >= 0").c_str());
    else if (key == "--tc") o.tc = std::atof(value("s >= 0").c_str());
    else if (key == "--max-collisions") o.max_collisions = std::atol(value("count >= 1").c_str());
    else if (key == "--sleep") {
      const std::string v = value("yes or no");
      if (v != "yes" && v != "no") die("--sleep must be yes or no, not '" + v + "'");
      o.sleep = v == "yes";
    } else if (key == "--compare") compare = true;
    else if (key == "--every") o.every = std::atoi(value("steps >= 1").c_str());
    else if (key == "--write") o.write = value("output data file");
    else if (key == "--fraction") fraction = std::atof(value("fraction of the particles, (0, 1]").c_str());
    else die("unknown option '" + key + "'; valid: --steps, --warmup, --rest-velocity, --tc, --max-collisions, --sleep, "
             "--fraction, --every, --write, --compare");
  }
  if (o.steps < 1) die("--steps must be >= 1");
  if (o.warmup < 0) die("--warmup must be >= 0");
  if (!(fraction > 0.0 && fraction <= 1.0)) die("--fraction must be in (0, 1]");
  const Bed bed = fraction < 1.0 ? lowest(full, fraction) : full;
  std::printf("bed: %zu particles, %dD, d = %.4g m, box %.4g x %.4g x %.4g m, dt = 1e-4 s, g = 9.81, e 0.9 mu 0.3 xi 0.33\n",
              bed.n(), bed.dimension, 2.0 * bed.r[0], bed.hi.x() - bed.lo.x(), bed.hi.y() - bed.lo.y(),
              bed.hi.z() - bed.lo.z());
  if (compare) {
    Options old = o;
    old.rest_velocity = 0.0;
    old.sleep = false;
    run(bed, old, "TC + cap only (rest_velocity 0)");
    Options per_step = o;
    per_step.sleep = false;
    run(bed, per_step, "resting-contact rule, per step");
    Options sleeping = o;
    sleeping.sleep = true;
    run(bed, sleeping, "resting rule, asleep across steps");
  } else {
    run(bed, o, o.sleep ? "configuration given (sleeping)" : "configuration given (no sleeping)");
  }
  return 0;
}
