// The engine's per-particle history (ParticleArrays::history) and GlobalHistory: a host that keeps
// them can throw its engine away at any step (LIGGGHTS' init() at every run and write_restart, a
// restart in another process) and the new engine continues bit for bit where the old one would
// have gone, also with the particles stored in another order. Every comparison here is exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "lecosim/collision/engine.hpp"
#include "support.hpp"

using namespace lecosim::collision;
using lecosim::collision::test::System;
using lecosim::collision::test::box;
using lecosim::collision::test::lattice_gas;

namespace {

/// Particles with ids and their history, as a host keeps them.
struct Host {
  System s;
  std::vector<std::int64_t> id;
  std::vector<double> history;
  std::vector<double> kick;  ///< empty: no kicks given (nobody asleep across steps)
  ParticleArrays arrays() {
    ParticleArrays a = s.arrays();
    a.id = id.data();
    a.history = history.data();
    if (!kick.empty()) a.kick = kick.data();
    return a;
  }
  /// The same particles in another storage order (history moved with them).
  void permute(unsigned seed) {
    std::vector<std::size_t> p(id.size());
    std::iota(p.begin(), p.end(), std::size_t{0});
    std::mt19937_64 rng(seed);
    std::shuffle(p.begin(), p.end(), rng);
    Host to;
    for (const std::size_t i : p) {
      to.s.add(s.xi(i), s.vi(i), s.r[i], 1150.0, s.wi(i));
      to.s.m.back() = s.m[i];
      to.id.push_back(id[i]);
      to.history.insert(to.history.end(), history.begin() + kHistoryValues * i,
                        history.begin() + kHistoryValues * (i + 1));
      if (!kick.empty()) to.kick.insert(to.kick.end(), kick.begin() + 3 * i, kick.begin() + 3 * (i + 1));
    }
    *this = to;
  }
  std::size_t find(std::int64_t value) const {
    return static_cast<std::size_t>(std::find(id.begin(), id.end(), value) - id.begin());
  }
};

Host make_host(const Domain& d, double r, double spacing, double vrms, unsigned seed) {
  Host h;
  h.s = lattice_gas(d, r, spacing, vrms, seed, 50.0);
  for (std::size_t i = 0; i < h.s.n(); ++i) h.id.push_back(static_cast<std::int64_t>(3 * i + 11));
  h.history.assign(kHistoryValues * h.s.n(), std::nan(""));
  return h;
}

/// Bit-identical positions, velocities and spins, particle by particle (matched by id).
long differing(const Host& a, const Host& b) {
  long n = 0;
  for (std::size_t i = 0; i < a.id.size(); ++i) {
    const std::size_t j = b.find(a.id[i]);
    n += std::memcmp(&a.s.x[3 * i], &b.s.x[3 * j], 3 * sizeof(double)) != 0 ||
         std::memcmp(&a.s.v[3 * i], &b.s.v[3 * j], 3 * sizeof(double)) != 0 ||
         std::memcmp(&a.s.w[3 * i], &b.s.w[3 * j], 3 * sizeof(double)) != 0;
  }
  return n;
}

void kick(System& s, const Vec3& g_dt) {
  for (std::size_t i = 0; i < s.n(); ++i)
    for (int k = 0; k < 3; ++k) s.v[3 * i + k] += g_dt[k];
}

struct Case {
  std::string name;
  Domain domain;
  Vec3 gravity;
  double vrms;
};

std::vector<Case> cases() {
  Domain walls2 = box(2, 0.04, 0.02, 0, true);
  Domain periodic3 = box(3, 0.008, 0.008, 0.006, true);
  periodic3.periodic[0] = true;
  periodic3.face_wall[0] = periodic3.face_wall[1] = false;
  return {{"2D walls, settling", walls2, Vec3(0, -9.81, 0), 0.05},
          {"3D periodic x, settling", periodic3, Vec3(0, 0, -9.81), 0.05}};
}

}  // namespace

TEST(CollisionHistory, AnEngineRebuiltFromTheHistoryContinuesBitForBit) {
  // A settling bed (TC model, resting contacts, friction; 2D walls and 3D with a periodic
  // direction) run by one engine for 600 steps, and by the same engine for 150 steps and then by
  // engines rebuilt from the host's history every 50 steps, with the particles stored in another
  // order each time. Both must agree to the last bit after every step.
  const double r = 5e-4, dt = 1e-4;
  for (const Case& c : cases()) {
    EngineConfig cfg;
    cfg.domain = c.domain;
    cfg.warn = [](const std::string&) {};
    Host a = make_host(c.domain, r, 2.2 * r, c.vrms, 7);
    Host b = a;
    Engine whole(cfg);
    auto split = std::make_unique<Engine>(cfg);
    long tc = 0, resting = 0, rebuilt = 0, collisions = 0;
    for (int k = 1; k <= 600; ++k) {
      kick(a.s, c.gravity * dt);
      kick(b.s, c.gravity * dt);
      if (k > 150 && k % 50 == 0) {  // a new engine, as after LIGGGHTS' init() or a restart
        const GlobalHistory g = split->global_history();
        split = std::make_unique<Engine>(cfg);
        split->resume(g);
        b.permute(static_cast<unsigned>(k));
        ++rebuilt;
      }
      // the host's clock: k dt (not a sum of steps), as LIGGGHTS' simulation time
      const double t0 = (k - 1) * dt;
      whole.step(dt, a.arrays(), t0);
      split->step(dt, b.arrays(), t0);
      ASSERT_EQ(differing(a, b), 0) << c.name << ", step " << k;
      ASSERT_EQ(whole.last().collisions, split->last().collisions) << c.name << ", step " << k;
      tc += whole.last().tc_activations;
      resting += whole.last().resting_particles;
      collisions += whole.last().collisions;
    }
    EXPECT_EQ(rebuilt, 9) << c.name;
    EXPECT_GT(tc, 100) << c.name;        // the TC model mattered
    EXPECT_GT(resting, 1000) << c.name;  // and so did the resting-contact rule
    EXPECT_GT(collisions, 10000) << c.name;
  }
}

TEST(CollisionHistory, WithoutTheHistoryARebuiltEngineDiverges) {
  // The check above has teeth: engines rebuilt every 50 steps without the history (no TC times,
  // centres at the positions), or with the centres alone forgotten, send the same bed elsewhere
  // (in this dense bed within a few steps of the first rebuild).
  const double r = 5e-4, dt = 1e-4;
  const Case c = cases()[0];
  EngineConfig cfg;
  cfg.domain = c.domain;
  cfg.warn = [](const std::string&) {};
  for (const bool keep_tc_times : {false, true}) {
    Host a = make_host(c.domain, r, 2.2 * r, c.vrms, 7);
    Host b = a;
    Engine whole(cfg);
    auto split = std::make_unique<Engine>(cfg);
    long worst = 0;
    for (int k = 1; k <= 300; ++k) {
      kick(a.s, c.gravity * dt);
      kick(b.s, c.gravity * dt);
      ParticleArrays pb = b.arrays();
      if (k > 150 && k % 50 == 0) {
        split = std::make_unique<Engine>(cfg);
        if (keep_tc_times) {
          for (std::size_t i = 0; i < b.s.n(); ++i)
            for (int q = 0; q < 3; ++q) b.history[kHistoryValues * i + kHistoryCentre + q] = std::nan("");
        } else {
          pb.history = nullptr;
        }
      }
      const double t0 = (k - 1) * dt;
      whole.step(dt, a.arrays(), t0);
      split->step(dt, pb, t0);
      worst = std::max(worst, differing(a, b));
    }
    EXPECT_GT(worst, 10) << (keep_tc_times ? "centres forgotten" : "no history");
  }
}

TEST(CollisionHistory, HistoryHoldsCentresAndCollisionTimes) {
  // after a step: every centre within skin/2 of its particle's position (the bounding sphere), the
  // last collision times absolute (in [t0, t0 + dt] for the particles that collided in the step,
  // -inf for the others if none before); a new particle (NaN history) starts afresh
  const double r = 5e-4, dt = 1e-4, t0 = 12.5;
  const Domain d = box(2, 0.01, 0.01, 0, true);
  EngineConfig cfg;
  cfg.domain = d;
  Host h = make_host(d, r, 2.2 * r, 0.5, 3);
  Engine eng(cfg);
  eng.step(dt, h.arrays(), t0);
  EXPECT_DOUBLE_EQ(eng.time(), t0 + dt);
  const double half_skin = 0.5 * cfg.skin * 2.0 * r;
  long collided = 0;
  for (std::size_t i = 0; i < h.s.n(); ++i) {
    const double* row = &h.history[kHistoryValues * i];
    const Vec3 c(row[0], row[1], row[2]);
    EXPECT_EQ(c.z(), 0.0);
    EXPECT_LE((c - h.s.xi(i)).head(2).norm(), half_skin * (1 + 1e-12));
    const double last = row[kHistoryLastCollision];
    if (std::isinf(last)) {
      EXPECT_LT(last, 0.0);
    } else {
      EXPECT_GE(last, t0);
      EXPECT_LE(last, t0 + dt);
      ++collided;
    }
  }
  EXPECT_GT(collided, 10);
}

TEST(CollisionHistory, ASleepingBedRebuiltFromTheHistoryContinuesBitForBit) {
  // Sleeping across steps (the caller's kicks given, applied to the awake particles only, as the
  // LIGGGHTS fix does) with a noisy force (some asleep particles woken by its changes, others kept)
  // on a settling 2D bed: engines rebuilt from the history every 7 or every 50 steps, the
  // particles re-stored in another order each time, agree with one engine to the last bit.
  const double r = 5e-4, dt = 1e-4;
  const Case c = cases()[0];
  EngineConfig cfg;
  cfg.domain = c.domain;
  cfg.warn = [](const std::string&) {};
  for (const int every : {7, 50}) {
    Host a = make_host(c.domain, r, 2.2 * r, c.vrms, 7);
    a.kick.assign(3 * a.s.n(), 0.0);
    Host b = a;
    Engine whole(cfg);
    auto split = std::make_unique<Engine>(cfg);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, 0.5);  // m/s^2, half the wake threshold
    long asleep = 0, by_force = 0, steps_mostly_asleep = 0;
    for (int k = 1; k <= 600; ++k) {
      for (std::size_t i = 0; i < a.s.n(); ++i) {
        const Vec3 kick = (c.gravity + Vec3(noise(rng), noise(rng), 0.0)) * dt;
        for (Host* h : {&a, &b}) {
          const std::size_t j = h->find(a.id[i]);
          for (int q = 0; q < 3; ++q) h->kick[3 * j + q] = kick[q];
          if (h->history[kHistoryValues * j + kHistoryAsleep] != 1.0)
            for (int q = 0; q < 3; ++q) h->s.v[3 * j + q] += kick[q];
        }
      }
      if (k % every == 0) {
        const GlobalHistory g = split->global_history();
        split = std::make_unique<Engine>(cfg);
        split->resume(g);
        b.permute(static_cast<unsigned>(k));
      }
      const double t0 = (k - 1) * dt;
      whole.step(dt, a.arrays(), t0);
      split->step(dt, b.arrays(), t0);
      ASSERT_EQ(differing(a, b), 0) << "rebuilt every " << every << ", step " << k;
      asleep = whole.last().sleeping_particles;
      by_force += whole.last().woken_by_force;
      steps_mostly_asleep += 2 * whole.last().sleeping_particles > static_cast<long>(a.s.n());
    }
    EXPECT_GT(asleep, static_cast<long>(a.s.n() / 2)) << every;  // the bed fell asleep
    EXPECT_GT(by_force, 10) << every;                            // the noise woke some
    EXPECT_GT(steps_mostly_asleep, 50) << every;                 // and left most asleep
  }
}
