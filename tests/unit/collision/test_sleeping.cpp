// Sleeping across steps (EngineConfig::sleep, docs/collision.md section 5): particles brought to
// rest stay asleep, at rest and without cost, until an impact, a change of their net force, or the
// loss of their support wakes them; then they move as the physics says. The host here does what the
// LIGGGHTS fix does: it gives the engine every particle's kick dv = a dt and adds it to the velocity
// of the particles its history says are awake.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "lecosim/collision/engine.hpp"
#include "support.hpp"

using namespace lecosim::collision;
using lecosim::collision::test::System;
using lecosim::collision::test::box;

namespace {

constexpr double kG = 9.81, kDt = 1e-4, kR = 5e-4;

using Host = lecosim::collision::test::KickedHost;

EngineConfig config(double width = 0.02, double height = 0.02, double wall_mu = 0.3) {
  EngineConfig c;
  c.domain = box(2, width, height, 0, true);
  c.particle = Material{0.9, 0.3, 0.33};
  c.wall = Material{0.9, wall_mu, 0.33};
  c.warn = [](const std::string&) {};
  return c;
}

const Vec3 kGravity(0.0, -kG, 0.0);

/// A column of n touching spheres on the floor at x: centres r, 3r, 5r, ...
void column(Host& h, double x, int n) {
  for (int k = 0; k < n; ++k) h.add(Vec3(x, kR + 2 * kR * k, 0.0));
}

}  // namespace

TEST(CollisionSleeping, AColumnUnderGravityFallsAsleepAndThenCostsNothing) {
  // Eight touching spheres on the floor: in the first step the kick of gravity brings them to rest
  // from the floor up, one collision each; from then on they sleep: no collision, no list renewal,
  // positions to the bit where they came to rest, velocities zero, for 200 steps.
  Host h(kDt, kR);
  column(h, 0.01, 8);
  Engine eng(config());
  const StepStats& first = h.step(eng, kGravity, 0);
  EXPECT_EQ(first.collisions, 8);
  EXPECT_EQ(first.resting_particles, 8);
  EXPECT_EQ(first.sleeping_particles, 8);
  const std::vector<double> x0 = h.s.x;
  for (std::size_t i = 0; i < h.s.n(); ++i) EXPECT_NEAR(h.s.x[3 * i + 1], kR + 2 * kR * i, 1e-15);  // where they stood
  for (int k = 1; k <= 200; ++k) {
    const StepStats& st = h.step(eng, kGravity, k);
    ASSERT_EQ(st.collisions, 0) << k;
    ASSERT_EQ(st.list_updates, 0) << k;
    ASSERT_EQ(st.sleeping_particles, 8) << k;
  }
  EXPECT_EQ(std::memcmp(h.s.x.data(), x0.data(), x0.size() * sizeof(double)), 0);  // not a bit moved
  for (std::size_t i = 0; i < h.s.n(); ++i) {
    EXPECT_TRUE(h.asleep(i));
    EXPECT_EQ(h.s.vi(i).norm(), 0.0);
    EXPECT_EQ(h.s.wi(i).norm(), 0.0);
  }
  EXPECT_EQ(eng.total_collisions(), 8);
}

TEST(CollisionSleeping, AChangeOfTheNetForceBelowTheThresholdKeepsTheColumnAsleepAboveItLiftsIt) {
  Host h(kDt, kR);
  column(h, 0.01, 6);
  EngineConfig c = config();
  Engine eng(c);
  int k = 0;
  for (; k < 10; ++k) h.step(eng, kGravity, k);
  const std::vector<double> x_rest = h.s.x;
  // a gas force taking 0.5 m/s^2 (half the default wake threshold) of the weight away: asleep
  for (int q = 0; q < 20; ++q, ++k) {
    const StepStats& st = h.step(eng, kGravity + Vec3(0.0, 0.5 * c.wake_acceleration, 0.0), k);
    ASSERT_EQ(st.woken_by_force, 0);
    ASSERT_EQ(st.collisions, 0);
  }
  EXPECT_EQ(std::memcmp(h.s.x.data(), x_rest.data(), x_rest.size() * sizeof(double)), 0);
  // a gas force of 1.5 g, more than the weight: every particle wakes with the net 0.5 g upwards and
  // the column rises as one (no collision among them): after m steps of the kick-drift scheme
  // y = y_rest + a dt^2 m (m + 1) / 2 with a = 0.5 g
  const Vec3 lift = kGravity + Vec3(0.0, 1.5 * kG, 0.0);
  const StepStats& woke = h.step(eng, lift, k++);
  EXPECT_EQ(woke.woken_by_force, 6);
  EXPECT_EQ(woke.collisions, 0);
  for (int m = 2; m <= 10; ++m, ++k) {
    const StepStats& st = h.step(eng, lift, k);
    EXPECT_EQ(st.collisions, 0);
    EXPECT_EQ(st.sleeping_particles, 0);
    for (std::size_t i = 0; i < h.s.n(); ++i) {
      const double expected = x_rest[3 * i + 1] + 0.5 * kG * kDt * kDt * m * (m + 1) / 2.0;
      ASSERT_NEAR(h.s.x[3 * i + 1], expected, 1e-15) << "particle " << i << " after " << m << " steps";
      ASSERT_NEAR(h.s.v[3 * i + 1], 0.5 * kG * kDt * m, 1e-15);
    }
  }
}

TEST(CollisionSleeping, AnImpactWakesTheSphereItHitsAndConservesMomentum) {
  // Five spheres asleep on the floor, 3 diameters apart; a sixth shot along the floor at 0.5 m/s
  // hits the first of them head-on (its weight carried by a gas force: no kick, so it glides along
  // the floor). The two spheres' momentum is that of the shot one; for equal spheres Louge's
  // operator gives v1' = v (1 - e)/2, v2' = v (1 + e)/2 (no tangential impulse head-on). The sphere
  // hit wakes; the four others stay asleep, not a bit moved.
  Host h(kDt, kR);
  for (int k = 0; k < 5; ++k) h.add(Vec3(0.01 + 6 * kR * k, kR, 0.0));
  Engine eng(config(0.04, 0.02));
  int k = 0;
  for (; k < 5; ++k) h.step(eng, kGravity, k);
  for (std::size_t i = 0; i < 5; ++i) ASSERT_TRUE(h.asleep(i));
  const std::vector<double> x_asleep = h.s.x;
  const double v = 0.5, e = 0.9;
  h.add(Vec3(0.01 - 2 * kR - v * 0.5 * kDt, kR, 0.0), Vec3(v, 0.0, 0.0));  // hits in the middle of the next step
  // the new sphere: the engine rebuilds from scratch with the history (the others stay asleep)
  std::vector<Vec3> weightless5(h.s.n(), kGravity);
  weightless5[5] = Vec3::Zero();  // particle 5 weightless
  const StepStats& st = h.step(eng, weightless5, k++);
  EXPECT_EQ(st.woken_particles, 1);
  EXPECT_EQ(st.pair_collisions, 1);
  const double px = h.s.m[0] * h.s.v[0] + h.s.m[5] * h.s.v[3 * 5];
  EXPECT_NEAR(px, h.s.m[5] * v, 1e-15 * h.s.m[5] * v);
  EXPECT_NEAR(h.s.v[3 * 5], v * (1 - e) / 2, 1e-15);
  EXPECT_NEAR(h.s.v[0], v * (1 + e) / 2, 1e-15);
  EXPECT_EQ(h.s.v[1], 0.0);  // no vertical component: the impact was head-on
  EXPECT_EQ(h.s.v[3 * 5 + 1], 0.0);
  EXPECT_FALSE(h.asleep(0));
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_TRUE(h.asleep(i)) << i;
    for (int q = 0; q < 3; ++q) EXPECT_EQ(h.s.x[3 * i + q], x_asleep[3 * i + q]);
  }
}

TEST(CollisionSleeping, ASphereDroppedOnASleepingBedWakesWhatItHits) {
  // A 2D bed of 40 spheres asleep (four touching rows) and, apart from it, a column of three; a
  // sphere dropped onto the middle of the bed at 1 m/s: the sphere it hits wakes, the impact
  // travels through the bed, the column apart stays asleep (not a bit moved).
  Host h(kDt, kR);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 10; ++col) h.add(Vec3(0.002 + 2 * kR * col + (row % 2) * kR, kR + 2 * kR * row * 0.8660254037844386, 0.0));
  column(h, 0.03, 3);  // spheres 40, 41, 42
  Engine eng(config(0.04, 0.03));
  int k = 0;
  long resting = 0;
  for (; k < 30; ++k) resting += h.step(eng, kGravity, k).resting_particles;
  long asleep = 0;
  for (std::size_t i = 0; i < h.s.n(); ++i) asleep += h.asleep(i);
  ASSERT_EQ(asleep, 43);
  const std::vector<double> x_asleep = h.s.x;
  const double top = h.s.x[3 * 35 + 1];
  h.add(Vec3(h.s.x[3 * 35], top + 2 * kR + 1e-5, 0.0), Vec3(0.0, -1.0, 0.0));  // 1 m/s onto sphere 35
  long woken = 0;
  for (int q = 0; q < 3; ++q, ++k) woken += h.step(eng, kGravity, k).woken_particles;
  EXPECT_GE(woken, 1);
  EXPECT_FALSE(h.asleep(35));                             // the sphere it hit
  EXPECT_NE(h.s.x[3 * 35 + 1], x_asleep[3 * 35 + 1]);     // and it moved
  for (std::size_t i = 40; i < 43; ++i) {                 // the column apart: asleep, unmoved
    EXPECT_TRUE(h.asleep(i));
    for (int q = 0; q < 3; ++q) EXPECT_EQ(h.s.x[3 * i + q], x_asleep[3 * i + q]);
  }
}

TEST(CollisionSleeping, ASupportMovedAwayLetsTheSpheresItCarriedFallFreely) {
  // A column of three asleep; the caller moves the bottom sphere out sideways (gives it 0.2 m/s).
  // Once it has gone farther than rest_velocity dt the middle sphere wakes and falls with g: the
  // kick-drift fall y(m) = y_w - g dt^2 m (m + 1) / 2 after m steps awake; the top one wakes once
  // the middle one has moved away, and falls too.
  Host h(kDt, kR);
  column(h, 0.01, 3);
  EngineConfig c = config(0.02, 0.02, 0.0);
  c.particle.mu = 0.0;  // the bottom sphere slides out from under the middle one without friction
  Engine eng(c);
  int k = 0;
  for (; k < 5; ++k) h.step(eng, kGravity, k);
  for (std::size_t i = 0; i < 3; ++i) ASSERT_TRUE(h.asleep(i));
  h.s.v[0] = 0.2;  // the bottom sphere, moved by the caller
  long by_support = 0;
  int woke_middle = -1;
  double y_woke = 0.0;
  for (int q = 0; q < 40; ++q, ++k) {
    const double y_before = h.s.x[3 * 1 + 1];
    const StepStats& st = h.step(eng, kGravity, k);
    by_support += st.woken_by_support;
    if (woke_middle < 0 && !h.asleep(1)) {
      woke_middle = q;
      y_woke = y_before;
    }
    if (woke_middle >= 0) {
      const int m = q - woke_middle + 1;
      const double y = y_woke - kG * kDt * kDt * m * (m + 1) / 2.0;
      if (y < kR) break;  // on the floor by now
      ASSERT_NEAR(h.s.x[3 * 1 + 1], y, 1e-14) << "middle sphere, " << m << " steps after waking";
      ASSERT_NEAR(h.s.v[3 * 1 + 1], -kG * kDt * m, 1e-14);
    }
  }
  EXPECT_GE(woke_middle, 0);
  EXPECT_GE(by_support, 2);  // the middle sphere and then the top one
  EXPECT_FALSE(h.asleep(2));
}
