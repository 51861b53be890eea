// Figures of the collision engine (docs/collision.md): collisions per second on a dense 2D bed,
// cost per collision from 1e3 to 1e5 particles (and on to 1e6), the per-step prediction rebuild,
// the speed-up over the paper's recompute-everything scheme at 3110 particles, what the engine's
// spatial sort does when the caller stores the particles in random order, and the 3D engine on a
// cube at volume fraction 0.45 (1e3 to 1e5). `--state N STEPS [GAMMA]` follows one bed for longer
// (GAMMA: driven locally, see Bed::langevin());
// `--latency` measures this machine's random-read latency against the size of the data read.
//
// Bed: spheres of d = 1.545 mm (paper), area fraction 0.72 (3110 particles in 0.0898 x 0.09 m),
// walls all round, e = 0.9, mu = 0.3, xi = 0.33, dt = 1e-4 s. The "caller's kick" of every step is
// a thermostat that rescales the translational energy back to v_rms (default 0.3 m/s) and gives
// particles left at rest a fresh Maxwellian velocity, standing in for the gas forces; it is not
// timed (the timed region is Engine::step alone). Times are CPU time of the thread
// (StepStats::*_cpu_seconds), so that other processes on a shared core do not inflate them.
//
// Storage order: the bed is built row by row, so the caller's order is spatial (as LIGGGHTS keeps
// it with atom_modify sort); "shuffled" rows store the same bed in random order (e.g. atoms
// inserted at random places and never sorted). "sort off" rows set sort_interval = 0.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <tuple>
#include <random>
#include <string>
#include <vector>

#include "lecosim/collision/engine.hpp"
#include "lecosim/coupler/clock.hpp"
#include "resting_bed.hpp"

using namespace lecosim::collision;

namespace {

constexpr double kD = 1.545e-3, kPhi = 0.72, kDt = 1e-4;

struct Bed {
  int dim = 2;
  Domain domain;
  std::vector<double> x, v, w, r, m;
  double target_ke = 0.0;
  ParticleArrays arrays() { return ParticleArrays{r.size(), x.data(), v.data(), w.data(), r.data(), m.data()}; }
  std::mt19937_64 rng{7};
  /// The same particles stored in random order.
  void shuffle() {
    std::vector<std::size_t> p(r.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = i;
    std::mt19937_64 g(11);
    std::shuffle(p.begin(), p.end(), g);
    std::vector<double> x2(x.size()), v2(v.size()), w2(w.size());
    for (std::size_t a = 0; a < p.size(); ++a)
      for (int k = 0; k < 3; ++k) {
        x2[3 * a + k] = x[3 * p[a] + k];
        v2[3 * a + k] = v[3 * p[a] + k];
        w2[3 * a + k] = w[3 * p[a] + k];
      }
    x.swap(x2);
    v.swap(v2);
    w.swap(w2);
  }
  void thermostat() {
    // Particles left at rest (resting-contact rule, per-particle cap) would stay at rest under a
    // rescaling: the gas would set them moving again, so they get a fresh Maxwellian velocity.
    std::normal_distribution<double> g(0.0, std::sqrt(target_ke / (0.5 * m[0] * r.size())) / std::sqrt(double(dim)));
    for (std::size_t i = 0; i < r.size(); ++i) {
      bool at_rest = true;
      for (int k = 0; k < dim; ++k) at_rest = at_rest && v[3 * i + k] == 0.0;
      if (at_rest) {
        for (int k = 0; k < dim; ++k) v[3 * i + k] = g(rng);
      }
    }
    double ke = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      double v2 = 0;
      for (int k = 0; k < dim; ++k) v2 += v[3 * i + k] * v[3 * i + k];
      ke += 0.5 * m[i] * v2;
    }
    const double f = std::sqrt(target_ke / ke);
    for (double& vi : v) vi *= f;
  }
  /// Local driving instead of thermostat(): every velocity component relaxes at rate gamma (1/s)
  /// towards a Maxwellian of v_rms, independently (an Ornstein-Uhlenbeck step, exact over dt), as
  /// a drag and random gas forces would. Unlike the global rescaling it drives every particle by
  /// itself, so a cluster is not left cold while the rest of the bed is heated to make up for it.
  void langevin(double gamma, double dt) {
    const double a = std::exp(-gamma * dt);
    const double sigma = std::sqrt(2.0 * target_ke / (m[0] * r.size() * dim) * (1.0 - a * a));
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t i = 0; i < r.size(); ++i)
      for (int k = 0; k < dim; ++k) v[3 * i + k] = a * v[3 * i + k] + sigma * g(rng);
  }
  /// The caller's kick of every step: langevin(gamma) if gamma > 0, else thermostat().
  void drive(double gamma, double dt) {
    if (gamma > 0.0) langevin(gamma, dt);
    else thermostat();
  }
};

/// n spheres in a square (2D, area fraction kPhi) or a cube (3D, volume fraction kPhi3) with walls
/// all round, on a jittered square or simple cubic lattice (spacing >= d at these fractions).
constexpr double kPhi3 = 0.45;
Bed make_bed(int n, double vrms, int dim = 2, unsigned seed = 1) {
  Bed b;
  b.dim = dim;
  const double volume = dim == 2 ? n * M_PI * kD * kD / 4.0 / kPhi : n * M_PI * kD * kD * kD / 6.0 / kPhi3;
  const int nx = static_cast<int>(std::ceil(dim == 2 ? std::sqrt(static_cast<double>(n)) : std::cbrt(static_cast<double>(n))));
  const double side = dim == 2 ? std::sqrt(volume) : std::cbrt(volume);
  const double a = side / nx;  // lattice spacing
  b.domain.dimension = dim;
  b.domain.lo = Eigen::Vector3d::Zero();
  b.domain.hi = Eigen::Vector3d(nx * a, nx * a, dim == 2 ? 1.0 : nx * a);
  for (int f = 0; f < 2 * dim; ++f) b.domain.face_wall[f] = true;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double jitter = 0.49 * (a - kD);  // per axis: lattice neighbours differ along one axis
  for (int k = 0; k < n; ++k) {
    const int site[3] = {k % nx, (k / nx) % nx, k / (nx * nx)};
    for (int c = 0; c < 3; ++c) b.x.push_back(c < dim ? (site[c] + 0.5) * a + jitter * u(rng) : 0.0);
    for (int c = 0; c < 3; ++c) b.v.push_back(c < dim ? vrms * g(rng) / std::sqrt(double(dim)) : 0.0);
    b.w.insert(b.w.end(), {0.0, 0.0, 0.0});
    b.r.push_back(kD / 2);
    b.m.push_back(sphere_mass(1150.0, kD / 2));
  }
  b.target_ke = 0.5 * n * b.m[0] * vrms * vrms;
  return b;
}

// friction: 1 = mu 0.3 (the paper), 0 = mu 0 (no angular bookkeeping), 2 = mu 1e-300: the same
// frictionless dynamics through the full operator with spins, to measure what skipping them saves
EngineConfig bed_config(const Bed& b, Scheduler s, double skin, int friction = 1) {
  EngineConfig c;
  c.skin = skin;
  c.domain = b.domain;
  c.particle = c.wall = Material{0.9, friction == 1 ? 0.3 : (friction == 2 ? 1e-300 : 0.0), 0.33};
  c.scheduler = s;
  // LECOSIM_BENCH_REST_VELOCITY=0 measures without the resting-contact rule (before/after figures)
  if (const char* rv = std::getenv("LECOSIM_BENCH_REST_VELOCITY")) c.rest_velocity = std::atof(rv);
  
  return c;
}

/// Sums of the engine's per-step figures over a run of steps (CPU time of the thread).
struct Tally {
  long steps = 0, collisions = 0, renewals = 0, stale = 0;
  double step = 0, rebuild = 0, write_back = 0;  // seconds
  void add(const StepStats& s) {
    ++steps;
    collisions += s.collisions;
    renewals += s.list_updates;
    stale += s.stale_events;
    step += s.step_cpu_seconds;
    rebuild += s.rebuild_cpu_seconds;
    write_back += s.write_back_cpu_seconds;
  }
  double per_collision(double x) const { return x / static_cast<double>(std::max(collisions, 1L)); }
  double event_ns_per_collision() const { return 1e9 * per_collision(step - rebuild - write_back); }
};

struct Figures {
  double coll_per_s = 0, ns_per_coll = 0, rebuild_ms = 0, coll_per_step = 0, step_ms = 0;
  double event_ns_per_coll = 0, write_back_ms = 0;  // the event phase alone; the copy out per step
  double working_set_mb = 0;  // Engine::working_set_bytes(), 1e6 bytes
};
// (dimension, driving: 0 rescaling thermostat, 1 local (Bed::langevin), scheduler: 0 event queue,
// 1 reference, particles, v_rms in cm/s, skin in % of d, friction, shuffled, sort) -> fastest repetition
using Key = std::tuple<int, int, int, int, int, int, int, int, int>;
/// Relaxation rate of the local driving, 1/s: the beds of 1e3 to 1e5 particles then reach one
/// stationary state within about 600 steps (docs/collision.md, section 7).
constexpr double kGamma = 1000.0;
std::map<Key, Figures>& results() {
  static std::map<Key, Figures> r;
  return r;
}

/// local: the bed is driven by Bed::langevin() (warm-up 600 steps) instead of the rescaling
/// thermostat (warm-up 300 steps).
void run_bed(benchmark::State& state, Scheduler sched, int dim = 2, bool local = false) {
  const int n = static_cast<int>(state.range(0));
  const double vrms = state.range(1) / 100.0;
  Bed bed = make_bed(n, vrms, dim);
  const double skin = state.range(2) / 100.0;
  const int friction = static_cast<int>(state.range(3));  // see bed_config
  const int shuffled = state.range(4) > 0 ? static_cast<int>(state.range(4)) : 0;
  const int sorted = state.range(5) >= 0 ? static_cast<int>(state.range(5)) : 1;
  const double gamma = local ? kGamma : 0.0;
  {  // equilibrate (untimed, 30 or 60 ms of bed time) with the event queue: lattice -> dense fluid
    Engine warmup(bed_config(bed, Scheduler::EventQueue, 0.3, friction));
    for (int k = 0; k < (local ? 600 : 300); ++k) {
      warmup.step(kDt, bed.arrays());
      bed.drive(gamma, kDt);
    }
  }
  if (shuffled) bed.shuffle();
  EngineConfig cfg = bed_config(bed, sched, skin, friction);
  if (!sorted) cfg.sort_interval = 0.0;
  Engine eng(cfg);
  Tally t;
  for (auto _ : state) {
    const StepStats& s = eng.step(kDt, bed.arrays());
    state.SetIterationTime(s.step_cpu_seconds);
    t.add(s);
    bed.drive(gamma, kDt);
  }
  Figures f;
  f.coll_per_s = t.collisions / t.step;
  f.ns_per_coll = 1e9 * t.per_collision(t.step - t.rebuild);
  f.rebuild_ms = 1e3 * t.rebuild / t.steps;
  f.event_ns_per_coll = t.event_ns_per_collision();
  f.write_back_ms = 1e3 * t.write_back / t.steps;
  f.step_ms = 1e3 * t.step / t.steps;
  f.coll_per_step = static_cast<double>(t.collisions) / t.steps;
  f.working_set_mb = 1e-6 * static_cast<double>(eng.working_set_bytes());
  state.counters["coll_per_s"] = f.coll_per_s;
  state.counters["ns_per_coll"] = f.ns_per_coll;
  state.counters["rebuild_ms"] = f.rebuild_ms;
  state.counters["event_ns_per_coll"] = f.event_ns_per_coll;
  state.counters["write_back_ms"] = f.write_back_ms;
  state.counters["coll_per_step"] = f.coll_per_step;
  state.counters["working_set_mb"] = f.working_set_mb;
  state.counters["exits_per_coll"] = t.per_collision(t.renewals);
  state.counters["stale_per_coll"] = t.per_collision(t.stale);
  // Keep the fastest repetition: on a shared machine the minimum is the least disturbed estimate.
  const Key key{dim, local ? 1 : 0, sched == Scheduler::EventQueue ? 0 : 1, n, static_cast<int>(state.range(1)),
                static_cast<int>(state.range(2)), friction, shuffled, sorted};
  auto it = results().find(key);
  if (it == results().end() || f.step_ms < it->second.step_ms) results()[key] = f;
}

/// The 3D column's packed bed at rest (17,562 spheres, cases/wachem2001/beds/settled-3D-N17562-
/// seed2001.data; issue 21): gravity kicks every step, 50 untimed steps first. range(0): 1 the
/// particles at rest sleep across steps (the engine's default), 0 every particle kicked and
/// brought to rest again in every step (the resting-contact rule per step only).
void BM_RestingBed3D(benchmark::State& state) {
  const bool sleeping = state.range(0) != 0;
  bench::RestingBed bed;
  try {
    bed = bench::read_resting_bed(LECOSIM_BED3D_FILE);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  EngineConfig c = bed.config();
  c.sleep = sleeping;
  Engine eng(c);
  int k = 0;
  for (; k < 50; ++k) {
    bed.apply_gravity(9.81, kDt, sleeping);
    eng.step(kDt, bed.arrays(sleeping), k * kDt);
  }
  long collisions = 0, max_one = 0, capped = 0, asleep = 0, steps = 0;
  double cpu = 0.0;
  for (auto _ : state) {
    bed.apply_gravity(9.81, kDt, sleeping);
    const StepStats& s = eng.step(kDt, bed.arrays(sleeping), k++ * kDt);
    state.SetIterationTime(s.step_cpu_seconds);
    cpu += s.step_cpu_seconds;
    collisions += s.collisions;
    max_one = std::max(max_one, s.max_collisions_one_particle);
    capped += s.capped_particles;
    asleep += s.sleeping_particles;
    ++steps;
  }
  state.counters["coll_per_step"] = static_cast<double>(collisions) / steps;
  state.counters["max_one"] = static_cast<double>(max_one);
  state.counters["capped_per_step"] = static_cast<double>(capped) / steps;
  state.counters["asleep_per_step"] = static_cast<double>(asleep) / steps;
  std::printf("resting 3D bed, %zu particles, %s: %.3f ms per step (CPU), %.1f collisions per step, most of one "
              "particle %ld, capped per step %.1f, asleep %.0f\n",
              bed.n(), sleeping ? "asleep across steps" : "resting rule per step", 1e3 * cpu / steps,
              static_cast<double>(collisions) / steps, max_one, static_cast<double>(capped) / steps,
              static_cast<double>(asleep) / steps);
}

void BM_EventQueue(benchmark::State& state) { run_bed(state, Scheduler::EventQueue); }
void BM_Reference(benchmark::State& state) { run_bed(state, Scheduler::RecomputeAll); }
void BM_EventQueue3D(benchmark::State& state) { run_bed(state, Scheduler::EventQueue, 3); }
void BM_EventQueueDriven(benchmark::State& state) { run_bed(state, Scheduler::EventQueue, 2, true); }

}  // namespace

BENCHMARK(BM_EventQueue)  // the size sweep (spatial storage order, sort on: the defaults)
    ->ArgsProduct({{1000, 3110, 10000, 20000, 31100, 50000, 100000}, {30}, {30}, {1}, {0}, {1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(300);
BENCHMARK(BM_EventQueue)  // the size sweep beyond the caches (engine data ~90 MB and ~290 MB)
    ->ArgsProduct({{316000, 1000000}, {30}, {30}, {1}, {0}, {1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(100);
BENCHMARK(BM_EventQueue)  // storage order: random order with and without the sort, spatial order without it
    ->ArgsProduct({{3110, 100000}, {30}, {30}, {1}, {1}, {0, 1}})
    ->Args({3110, 30, 30, 1, 0, 0})
    ->Args({100000, 30, 30, 1, 0, 0})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(300);
BENCHMARK(BM_EventQueue)  // a more agitated bed: v_rms = 1 m/s
    ->Args({3110, 100, 30, 1, 0, 1})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(300);
BENCHMARK(BM_EventQueue)  // skin sweep at 3110 (the default skin is 0.3)
    ->ArgsProduct({{3110}, {30}, {10, 20, 40, 60}, {1}, {0}, {1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(300);
BENCHMARK(BM_EventQueue)  // frictionless (mu = wall_mu = 0): no angular bookkeeping
    ->ArgsProduct({{3110, 100000}, {30}, {30}, {0, 2}, {0}, {1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(300);
BENCHMARK(BM_EventQueue3D)  // the 3D bed (volume fraction 0.45), default settings
    ->ArgsProduct({{1000, 10000, 100000}, {30}, {30}, {1}, {0}, {1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(300);
BENCHMARK(BM_EventQueueDriven)  // the size sweep with the beds in one stationary state (local driving)
    ->ArgsProduct({{1000, 10000, 100000}, {30}, {30}, {1}, {0}, {1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(300);
BENCHMARK(BM_Reference)->Args({3110, 30, 30, 1, 0, 1})->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_RestingBed3D)  // the 3D column's packed bed at rest: asleep across steps, and per step
    ->Arg(1)->Iterations(300)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RestingBed3D)->Arg(0)->Iterations(30)->UseManualTime()->Unit(benchmark::kMillisecond);

namespace {
/// `bench_collision --state N STEPS [GAMMA]`: the sweep's bed of N particles run for STEPS steps with the
/// benchmark's thermostat, one line per 300 steps: collisions per particle and step, list renewals
/// per collision, event-phase CPU ns per collision, rebuild ms. It shows how the bed's state drifts
/// and what the cost per collision does with it (docs/collision.md, section 7, "Beyond 1e5").
/// GAMMA > 0 (1/s): the local driving Bed::langevin() instead of the rescaling thermostat.
int state_probe(const char* n_arg, const char* steps_arg, const char* gamma_arg) {
  const int n = std::atoi(n_arg), steps = std::atoi(steps_arg);
  const double gamma = gamma_arg ? std::atof(gamma_arg) : 0.0;
  if (n < 2 || steps < 300 || !(gamma >= 0.0) || !std::isfinite(gamma)) {
    std::fprintf(stderr,
                 "bench_collision --state N STEPS [GAMMA]: N = '%s' must be >= 2, STEPS = '%s' >= 300 and GAMMA = '%s' "
                 ">= 0 (1/s; 0 or none: the rescaling thermostat)\n",
                 n_arg, steps_arg, gamma_arg ? gamma_arg : "");
    return 2;
  }
  Bed bed = make_bed(n, 0.3);
  Engine eng(bed_config(bed, Scheduler::EventQueue, 0.3));
  Tally t;
  for (int k = 1; k <= steps; ++k) {
    const StepStats& st = eng.step(kDt, bed.arrays());
    t.add(st);
    bed.drive(gamma, kDt);
    if (k % 300 == 0) {
      // v_rms after the window's last step, before its kick: the bed's temperature
      std::printf("particles %d steps %5d-%5d: collisions per particle and step %.3f, v_rms %.3f m/s, renewals per "
                  "collision %.3f, event phase %.0f ns per collision, rebuild %.3f ms\n",
                  n, k - 299, k, t.collisions / (300.0 * n), std::sqrt(2.0 * st.ke_translational / (n * bed.m[0])),
                  t.per_collision(t.renewals), t.event_ns_per_collision(), 1e3 * t.rebuild / 300);
      std::fflush(stdout);
      t = Tally{};
    }
  }
  return 0;
}

/// `bench_collision --latency`: the time of one dependent read at a random place (a pointer chase
/// through all 64-byte lines of a buffer in one random cycle) against the size of the buffer, 0.5
/// to 128 MB. Events read the data of random places of the bed, so this curve, read at the
/// engine's working set (the sweep's "data MB"), says what one of its memory accesses costs on
/// this machine: where the caches end, the cost per collision rises (docs/collision.md, section 7).
int latency_probe() {
  struct alignas(64) Line {
    std::uint32_t next;
  };
  std::printf("random-read latency on this machine (one thread, CPU time, 64-byte lines):\n");
  for (const double mb : {0.5, 1.0, 2.0, 4.0, 8.0, 12.0, 16.0, 24.0, 32.0, 48.0, 64.0, 128.0}) {
    const auto n = static_cast<std::uint32_t>(mb * 1e6 / sizeof(Line));
    std::vector<std::uint32_t> order(n);
    for (std::uint32_t k = 0; k < n; ++k) order[k] = k;
    std::mt19937_64 g(5);
    std::shuffle(order.begin(), order.end(), g);
    std::vector<Line> lines(n);
    for (std::uint32_t k = 0; k < n; ++k) lines[order[k]].next = order[(k + 1) % n];  // one cycle
    std::uint32_t at = order[0];
    for (std::uint32_t k = 0; k < n; ++k) at = lines[at].next;  // into the caches as far as they go
    const long reads = std::max<long>(4000000, 2L * n);
    const double t0 = lecosim::coupler::threadCpuSeconds();
    for (long k = 0; k < reads; ++k) at = lines[at].next;
    const double ns = 1e9 * (lecosim::coupler::threadCpuSeconds() - t0) / static_cast<double>(reads);
    volatile std::uint32_t sink = at;  // the chase is not optimised away
    (void)sink;
    std::printf("latency %8.1f MB %8.1f ns\n", mb, ns);
    std::fflush(stdout);
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--latency") return latency_probe();
  if (argc >= 2 && std::string(argv[1]) == "--state") {
    if (argc != 4 && argc != 5) {
      std::fprintf(stderr, "usage: bench_collision --state N STEPS [GAMMA]\n");
      return 2;
    }
    return state_probe(argv[2], argv[3], argc == 5 ? argv[4] : nullptr);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nlecosim collision engine, dense 2D bed (area fraction %.2f, d = %.4g m, dt = %g s; the 3D rows: "
              "volume fraction %.2f), CPU time of one thread, fastest repetition\n", kPhi, kD, kDt, kPhi3);
  // coll./part.: collisions per particle and step, which tells whether beds of different sizes are
  // in the same state (docs/collision.md, section 7)
  std::printf("%-12s %9s %7s %5s %6s %8s %4s %13s %12s %11s %11s %11s %9s %13s %13s %8s\n", "scheduler", "particles", "v_rms", "skin", "mu",
              "order", "sort", "collisions/s", "ns/collision", "rebuild ms", "coll./step", "coll./part.", "step ms", "events ns/c.",
              "write-back ms", "data MB");
  for (const auto& [key, f] : results()) {
    const auto [dim, local, sched, n, vrms, skin, friction, shuffled, sorted] = key;
    const char* name = sched ? "reference" : (dim == 3 ? "event-q. 3D" : (local ? "ev.-q. drive" : "event-queue"));
    std::printf("%-12s %9d %7.2f %5.2f %6s %8s %4s %13.3g %12.0f %11.4f %11.0f %11.3f %9.3f %13.0f %13.4f %8.1f\n", name, n,
                vrms / 100.0, skin / 100.0, friction == 1 ? "0.3" : (friction == 2 ? "1e-300" : "0"),
                shuffled ? "shuffled" : "spatial", sorted ? "on" : "off", f.coll_per_s, f.ns_per_coll, f.rebuild_ms,
                f.coll_per_step, f.coll_per_step / n, f.step_ms, f.event_ns_per_coll, f.write_back_ms, f.working_set_mb);
  }
  const auto q = results().find({2, 0, 0, 3110, 30, 30, 1, 0, 1}), r = results().find({2, 0, 1, 3110, 30, 30, 1, 0, 1});
  if (q != results().end() && r != results().end()) {
    std::printf("speed-up of the event queue over the reference scheme at 3110 particles: %.0fx per step, "
                "%.0fx per collision\n",
                r->second.step_ms / q->second.step_ms, q->second.coll_per_s > 0 ? q->second.coll_per_s / r->second.coll_per_s : 0.0);
  }
  for (const int local : {0, 1}) {
    const auto small = results().find({2, local, 0, 1000, 30, 30, 1, 0, 1});
    const auto large = results().find({2, local, 0, 100000, 30, 30, 1, 0, 1});
    if (small == results().end() || large == results().end()) continue;
    std::printf("cost per collision 1e5 / 1e3 particles%s: %.2f (log N: %.2f); the event phase alone: %.2f\n",
                local ? ", beds driven locally (one stationary state)" : "",
                large->second.ns_per_coll / small->second.ns_per_coll, std::log(1e5) / std::log(1e3),
                large->second.event_ns_per_coll / small->second.event_ns_per_coll);
  }
  return 0;
}
