// Replay hash of the collision engine: fixed beds run through lecosim::collision::Engine for a few
// hundred steps, one FNV-1a hash over the exact bits of every particle's x, v and omega after
// every step and of the step's collision counts. A refactoring of the engine must reproduce the
// printed hashes bit for bit; a change of trajectories shows as a different hash (and the per-bed
// counts say roughly where). Not a test: the hashes of a commit are compared with those of its
// parent by hand (`build/bench/collision/replay_hash`, a few seconds).
//
// The beds cover the engine's branches: 2D and 3D, walls, planes and periodic directions, friction on and off, the TC model, the resting-contact rule,
// particles at the per-particle cap, the caller reordering its particles (ids followed), the
// spatial sort, exit events of fast particles and the reference scheduler.
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "lecosim/collision/engine.hpp"

using namespace lecosim::collision;

namespace {

struct Hash {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= c[k];
      h *= 1099511628211ull;
    }
  }
  void value(long v) { bytes(&v, sizeof v); }
};

struct Bed {
  std::string name;
  EngineConfig cfg;
  std::vector<double> x, v, w, r, m;
  std::vector<std::int64_t> id;
  Vec3 gravity = Vec3::Zero();
  int steps = 300;
  int reorder_every = 0;  // > 0: the caller permutes its arrays (ids kept) every this many steps
  bool sleeping = false;  // the caller gives kicks (to the awake particles) and keeps the history
  int rebuild_every = 0;  // > 0: a new Engine from the history every this many steps
  double noise = 0.0;     // m/s^2 of random force per component (sleeping beds)
  std::vector<double> kick, history;
  std::size_t n() const { return r.size(); }
  ParticleArrays arrays() {
    ParticleArrays p{n(), x.data(), v.data(), w.data(), r.data(), m.data()};
    p.id = id.empty() ? nullptr : id.data();
    if (sleeping) {
      p.kick = kick.data();
      p.history = history.data();
    }
    return p;
  }
  void add(const Vec3& xi, const Vec3& vi, const Vec3& wi, double radius) {
    for (int k = 0; k < 3; ++k) {
      x.push_back(xi[k]);
      v.push_back(vi[k]);
      w.push_back(wi[k]);
    }
    r.push_back(radius);
    m.push_back(sphere_mass(1150.0, radius));
  }
  void permute(std::mt19937_64& rng) {
    std::vector<std::size_t> p(n());
    std::iota(p.begin(), p.end(), 0);
    std::shuffle(p.begin(), p.end(), rng);
    auto apply3 = [&](std::vector<double>& a) {
      std::vector<double> b(a.size());
      for (std::size_t i = 0; i < n(); ++i)
        for (int k = 0; k < 3; ++k) b[3 * i + k] = a[3 * p[i] + k];
      a.swap(b);
    };
    apply3(x);
    apply3(v);
    apply3(w);
    if (sleeping) {
      apply3(kick);
      std::vector<double> h2(history.size());
      for (std::size_t i = 0; i < n(); ++i)
        for (int k = 0; k < kHistoryValues; ++k) h2[kHistoryValues * i + k] = history[kHistoryValues * p[i] + k];
      history.swap(h2);
    }
    std::vector<double> r2(n()), m2(n());
    std::vector<std::int64_t> id2(n());
    for (std::size_t i = 0; i < n(); ++i) {
      r2[i] = r[p[i]];
      m2[i] = m[p[i]];
      id2[i] = id[p[i]];
    }
    r.swap(r2);
    m.swap(m2);
    id.swap(id2);
  }
};

Domain box(int dim, const Vec3& hi) {
  Domain d;
  d.dimension = dim;
  d.lo = Vec3::Zero();
  d.hi = hi;
  for (int f = 0; f < 2 * dim; ++f) d.face_wall[f] = true;
  return d;
}

/// Particles on a jittered lattice of spacing a in [lo, hi), Gaussian velocities of vrms per axis.
void fill(Bed& b, const Vec3& lo, const Vec3& hi, double radius, double a, double vrms, double wrms,
          unsigned seed, int dim) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double jitter = 0.49 * (a - 2.0 * radius);
  const int nx = static_cast<int>((hi.x() - lo.x()) / a), ny = static_cast<int>((hi.y() - lo.y()) / a);
  const int nz = dim == 2 ? 1 : static_cast<int>((hi.z() - lo.z()) / a);
  for (int c = 0; c < nz; ++c)
    for (int bb = 0; bb < ny; ++bb)
      for (int aa = 0; aa < nx; ++aa) {
        Vec3 xi = lo + a * Vec3(aa + 0.5, bb + 0.5, c + 0.5) + jitter * Vec3(u(rng), u(rng), u(rng));
        Vec3 vi = vrms * Vec3(g(rng), g(rng), g(rng)), wi = wrms * Vec3(g(rng), g(rng), g(rng));
        if (dim == 2) {
          xi.z() = 0.0;
          vi.z() = 0.0;
          wi.x() = wi.y() = 0.0;
        }
        b.add(xi, vi, wi, radius);
      }
}

constexpr double kD = 1.545e-3;

std::vector<Bed> beds() {
  std::vector<Bed> out;
  {  // a 2D bed falling onto the floor: friction, TC, resting contacts, the cap; caller reorders
    Bed b;
    b.name = "2d-walls-rest-cap";
    b.cfg.domain = box(2, Vec3(0.03, 0.06, 1.0));
    b.cfg.max_collisions_per_particle = 20;
    fill(b, Vec3(0, 0, 0), Vec3(0.03, 0.03, 0), kD / 2, 1.62e-3, 0.05, 20.0, 1, 2);
    b.id.resize(b.n());
    std::mt19937_64 g(3);
    for (std::size_t i = 0; i < b.n(); ++i) b.id[i] = static_cast<std::int64_t>(7 * i + 5);
    std::shuffle(b.id.begin(), b.id.end(), g);
    b.gravity = Vec3(0, -9.81, 0);
    b.steps = 600;
    b.reorder_every = 60;
    out.push_back(std::move(b));
  }
  {  // 3D, x periodic (positions continuous across the faces, as LIGGGHTS keeps them), an inclined plane
    Bed b;
    b.name = "3d-periodic-plane";
    b.cfg.domain = box(3, Vec3(0.012, 0.008, 0.03));
    b.cfg.domain.periodic[0] = true;
    b.cfg.domain.face_wall[0] = b.cfg.domain.face_wall[1] = false;
    Plane pl;
    pl.point = Vec3(0, 0.004, 0.003);
    pl.normal = Vec3(0, 0.3, 1.0);
    pl.material = Material{0.8, 0.2, 0.1};
    pl.name = "slope";
    b.cfg.planes.push_back(pl);
    fill(b, Vec3(0, 0, 0.004), Vec3(0.012, 0.008, 0.02), kD / 2, 1.7e-3, 0.1, 30.0, 2, 3);
    for (std::size_t i = 0; i < b.n(); ++i) b.v[3 * i] += 0.05;  // drift across the periodic faces
    b.id.resize(b.n());
    std::iota(b.id.begin(), b.id.end(), 1);
    b.gravity = Vec3(0, 0, -9.81);
    b.steps = 500;
    out.push_back(std::move(b));
  }
  {  // 2D frictionless, periodic x, the reference scheduler, no ids
    Bed b;
    b.name = "2d-mu0-reference";
    b.cfg.domain = box(2, Vec3(0.02, 0.02, 1.0));
    b.cfg.domain.periodic[0] = true;
    b.cfg.domain.face_wall[0] = b.cfg.domain.face_wall[1] = false;
    b.cfg.particle = b.cfg.wall = Material{0.7, 0.0, 0.33};
    b.cfg.scheduler = Scheduler::RecomputeAll;
    fill(b, Vec3(0, 0, 0), Vec3(0.02, 0.012, 0), kD / 2, 2.2e-3, 0.3, 0.0, 3, 2);
    b.gravity = Vec3(0.5, -9.81, 0);
    b.steps = 150;
    out.push_back(std::move(b));
  }
  {  // a fast 3D gas: exit events, list renewals, frequent spatial sorts; TC and resting off
    Bed b;
    b.name = "3d-fast-gas-sort";
    b.cfg.domain = box(3, Vec3(0.016, 0.016, 0.016));
    b.cfg.tc = 0.0;
    b.cfg.rest_velocity = 0.0;
    b.cfg.sort_interval = 0.5;
    fill(b, Vec3(0, 0, 0), Vec3(0.016, 0.016, 0.016), kD / 2, 2.0e-3, 1.0, 100.0, 4, 3);
    b.id.resize(b.n());
    std::iota(b.id.begin(), b.id.end(), 100);
    b.steps = 200;
    b.reorder_every = 70;
    out.push_back(std::move(b));
  }
  return out;
}

/// Beds with particles asleep across steps (the kicks given, the history kept and engines rebuilt
/// from it): hashed apart, so that the hash of the beds above stays comparable with older commits.
std::vector<Bed> sleeping_beds() {
  std::vector<Bed> out;
  {  // 2D bed settling under gravity with a noisy force, reordered, engines rebuilt from the history
    Bed b;
    b.name = "2d-sleeping-history";
    b.cfg.domain = box(2, Vec3(0.03, 0.03, 1.0));
    fill(b, Vec3(0, 0, 0), Vec3(0.03, 0.02, 0), kD / 2, 1.62e-3, 0.05, 20.0, 5, 2);
    b.id.resize(b.n());
    std::iota(b.id.begin(), b.id.end(), 1);
    b.gravity = Vec3(0, -9.81, 0);
    b.steps = 800;
    b.reorder_every = 90;
    b.rebuild_every = 100;
    b.noise = 0.4;
    b.sleeping = true;
    out.push_back(std::move(b));
  }
  {  // 3D, x periodic, the same with a support-losing event: the floor tilted by a plane
    Bed b;
    b.name = "3d-sleeping-periodic";
    b.cfg.domain = box(3, Vec3(0.012, 0.008, 0.02));
    b.cfg.domain.periodic[0] = true;
    b.cfg.domain.face_wall[0] = b.cfg.domain.face_wall[1] = false;
    fill(b, Vec3(0, 0, 0.002), Vec3(0.012, 0.008, 0.012), kD / 2, 1.7e-3, 0.05, 30.0, 6, 3);
    b.id.resize(b.n());
    std::iota(b.id.begin(), b.id.end(), 1);
    b.gravity = Vec3(0, 0, -9.81);
    b.steps = 600;
    b.rebuild_every = 77;
    b.noise = 0.3;
    b.sleeping = true;
    out.push_back(std::move(b));
  }
  return out;
}

/// Runs a bed, returns its hash; prints one line.
std::uint64_t run_bed(Bed& b) {
  long warnings = 0;
  b.cfg.warn = [&warnings](const std::string&) { ++warnings; };
  auto eng = std::make_unique<Engine>(b.cfg);
  Hash h;
  std::mt19937_64 rng(17), force(29);
  std::normal_distribution<double> g(0.0, 1.0);
  long coll = 0, pair = 0, wall = 0, tc = 0, frozen = 0, resting = 0, woken = 0, maxone = 0, updates = 0, asleep = 0;
  const double dt = 1e-4;
  const int dim = b.cfg.domain.dimension;
  if (b.sleeping) {
    b.kick.assign(3 * b.n(), 0.0);
    b.history.assign(kHistoryValues * b.n(), std::nan(""));
  }
  for (int s = 1; s <= b.steps; ++s) {
    if (b.reorder_every > 0 && s % b.reorder_every == 0) b.permute(rng);
    if (b.rebuild_every > 0 && s % b.rebuild_every == 0) {
      const GlobalHistory gh = eng->global_history();
      eng = std::make_unique<Engine>(b.cfg);
      eng->resume(gh);
    }
    for (std::size_t i = 0; i < b.n(); ++i) {
      for (int k = 0; k < dim; ++k) {
        const double dv = (b.gravity[k] + b.noise * g(force)) * dt;
        if (b.sleeping) b.kick[3 * i + k] = dv;
        if (!b.sleeping || b.history[kHistoryValues * i + kHistoryAsleep] != 1.0) b.v[3 * i + k] += dv;
      }
    }
    const StepStats& st = eng->step(dt, b.arrays(), (s - 1) * dt);
    h.bytes(b.x.data(), b.x.size() * sizeof(double));
    h.bytes(b.v.data(), b.v.size() * sizeof(double));
    h.bytes(b.w.data(), b.w.size() * sizeof(double));
    for (long c : {st.collisions, st.pair_collisions, st.wall_collisions, st.sliding_collisions,
                   st.max_collisions_one_particle, st.tc_activations, st.capped_particles, st.resting_particles,
                   st.woken_particles, st.escapes, static_cast<long>(st.cap_reached)})
      h.value(c);
    if (b.sleeping) {
      h.value(st.sleeping_particles);
      h.value(st.woken_by_force);
      h.value(st.woken_by_support);
    }
    coll += st.collisions;
    pair += st.pair_collisions;
    wall += st.wall_collisions;
    tc += st.tc_activations;
    frozen += st.capped_particles;
    resting += st.resting_particles;
    woken += st.woken_particles + st.woken_by_force + st.woken_by_support;
    updates += st.list_updates;
    asleep += st.sleeping_particles;
    maxone = std::max(maxone, st.max_collisions_one_particle);
  }
  std::printf("%-20s %5zu particles %4d steps  hash %016" PRIx64
              "  collisions %ld (pair %ld, wall %ld), tc %ld, capped %ld, resting %ld, woken %ld, max one %ld, "
              "list updates %ld, escapes %ld, warnings %ld%s\n",
              b.name.c_str(), b.n(), b.steps, h.h, coll, pair, wall, tc, frozen, resting, woken, maxone, updates,
              eng->total_escapes(), warnings,
              b.sleeping ? (", asleep (particle-steps) " + std::to_string(asleep)).c_str() : "");
  return h.h;
}

}  // namespace

int main() {
  Hash all;
  std::printf("lecosim collision replay hash (FNV-1a over x, v, omega and the collision counts after every step)\n");
  for (Bed& b : beds()) all.value(static_cast<long>(run_bed(b)));
  std::printf("replay hash %016" PRIx64 "\n", all.h);
  Hash asleep;
  for (Bed& b : sleeping_beds()) asleep.value(static_cast<long>(run_bed(b)));
  std::printf("replay hash (asleep across steps, engines rebuilt from the history) %016" PRIx64 "\n", asleep.h);
  return 0;
}
