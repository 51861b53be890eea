// The resting-contact rule's condition on the force (docs/collision.md, section 5): a slow particle
// comes to rest on a body (a wall, a particle at rest) only when its net external acceleration (its
// kick / dt: gravity and the gas forces) presses it onto that body by more than wake_acceleration;
// otherwise the impact is an ordinary inelastic collision. And a particle at rest hit by a slow one
// that pushes it off its own support takes part as a free body. The host steps the particles the
// LIGGGHTS fix's way: every particle's kick to the engine, added to the velocities of the awake ones.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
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

EngineConfig config(int dim, double wall_mu) {
  EngineConfig c;
  c.domain = box(dim, 0.02, 0.02, 0.008, true);
  c.particle = Material{0.9, 0.3, 0.33};
  c.wall = Material{0.9, wall_mu, 0.33};
  c.warn = [](const std::string&) {};
  return c;
}

const Vec3 kGravity(0.0, -kG, 0.0);

}  // namespace

TEST(CollisionRestingContact, ASlowSphereAgainstAVerticalWallFallsAlongIt) {
  // The 3D column's front wall (z = 0) and a sphere touching it, moving onto it at 0.005 m/s (half
  // rest_velocity) under gravity along -y: gravity does not press it onto the wall, so it bounces
  // off with v_z = e v_n (one impact, Louge's operator) and falls on the kick-drift free-fall
  // curve, y(m) = y_0 - g dt^2 m (m + 1) / 2 after m steps. Frictionless wall: exactly; with wall
  // friction mu the impact's tangential impulse is at most mu (1 + e) m v_n, so the fall differs
  // from the curve by at most mu (1 + e) v_n m dt.
  const double vn = 0.005, e = 0.9, y0 = 0.01;
  for (const double mu : {0.0, 0.3}) {
    Host h(kDt, kR);
    h.add(Vec3(0.01, y0, kR), Vec3(0.0, 0.0, -vn));
    Engine eng(config(3, mu));
    ASSERT_LT(vn, eng.config().rest_velocity);  // slow: the resting-contact rule is asked
    long resting = 0, collisions = 0;
    for (int m = 1; m <= 60; ++m) {
      const StepStats& st = h.step(eng, kGravity, m - 1);
      resting += st.resting_particles;
      collisions += st.collisions;
      const double y_free = y0 - kG * kDt * kDt * m * (m + 1) / 2.0;
      const double bound = mu * (1 + e) * vn * m * kDt;
      ASSERT_NEAR(h.s.x[1], y_free, bound + 1e-15) << "mu " << mu << ", step " << m;
      ASSERT_NEAR(h.s.v[2], e * vn, 1e-15) << "mu " << mu << ", step " << m;  // away from the wall
      ASSERT_FALSE(h.asleep(0));
    }
    EXPECT_EQ(resting, 0) << "mu " << mu;
    EXPECT_EQ(collisions, 1) << "mu " << mu;
    EXPECT_LT(h.s.x[1], y0 - 0.9 * kG * kDt * kDt * 60 * 61 / 2.0);  // it fell, not stuck on the wall
  }
}

TEST(CollisionRestingContact, WithoutTheKicksTheForceIsUnknownAndTheSlowSphereRestsOnTheWall) {
  // The same sphere without ParticleArrays::kick: the engine cannot tell what presses it, and the
  // rule applies to every slow impact on a static body (the rule before the kicks; no sleeping).
  System s;
  s.add(Vec3(0.01, 0.01, kR), Vec3(0.0, -kG * kDt, -0.005), kR);
  Engine eng(config(3, 0.3));
  ParticleArrays p = s.arrays();
  const StepStats& st = eng.step(kDt, p);
  EXPECT_EQ(st.resting_particles, 1);
  EXPECT_EQ(s.vi(0).norm(), 0.0);
}

TEST(CollisionRestingContact, ASphereOnTheFloorPushedUpByMoreThanItsWeightLiftsOffOnTheKickDriftCurve) {
  // A sphere on the floor still moving down at 0.005 m/s (slow), under a gas force of 1.5 g: its
  // net acceleration a = +0.5 g pulls it off the floor. It bounces (normal impact, e) instead of
  // coming to rest, and rises for good: v_1 = -e (v_0 + a dt) after the first step, then
  // y(m) = y_0 + m v_1 dt + a dt^2 m (m - 1) / 2. (With the rule regardless of the force it came to
  // rest and, its kick the same every step, slept on the floor for ever.)
  const double v0 = -0.005, e = 0.9, a = 0.5 * kG, y0 = kR;
  Host h(kDt, kR);
  h.add(Vec3(0.01, y0, 0.0), Vec3(0.0, v0, 0.0));
  Engine eng(config(2, 0.3));
  const double v1 = -e * (v0 + a * kDt);
  for (int m = 1; m <= 40; ++m) {
    const StepStats& st = h.step(eng, Vec3(0.0, a, 0.0), m - 1);
    ASSERT_EQ(st.resting_particles, 0) << m;
    ASSERT_EQ(st.collisions, m == 1 ? 1 : 0) << m;
    ASSERT_NEAR(h.s.v[1], v1 + a * kDt * (m - 1), 1e-15) << m;
    ASSERT_NEAR(h.s.x[1], y0 + m * v1 * kDt + a * kDt * kDt * m * (m - 1) / 2.0, 1e-15) << m;
  }
}

TEST(CollisionRestingContact, PressedByLessThanWakeAccelerationTheSphereBouncesPressedByMoreItRests) {
  // A sphere falling onto the floor at 0.005 m/s: with a net downward acceleration of half
  // wake_acceleration (a bed nearly carried by the gas) it bounces, v = -e (v_0 - a dt); with twice
  // it it comes to rest and falls asleep.
  for (const double factor : {0.5, 2.0}) {
    Host h(kDt, kR);
    h.add(Vec3(0.01, kR, 0.0), Vec3(0.0, -0.005, 0.0));
    Engine eng(config(2, 0.3));
    const double a = -factor * eng.config().wake_acceleration;
    const StepStats& st = h.step(eng, Vec3(0.0, a, 0.0), 0);
    EXPECT_EQ(st.collisions, 1);
    if (factor < 1.0) {
      EXPECT_EQ(st.resting_particles, 0);
      EXPECT_NEAR(h.s.v[1], -0.9 * (-0.005 + a * kDt), 1e-15);
      EXPECT_FALSE(h.asleep(0));
    } else {
      EXPECT_EQ(st.resting_particles, 1);
      EXPECT_EQ(h.s.v[1], 0.0);
      EXPECT_TRUE(h.asleep(0));
    }
  }
}

TEST(CollisionRestingContact, AnAsleepSpherePulledOffItsSupportWakesHoweverSmallTheChange) {
  // wake_acceleration = inf (never woken by a change of the force): a sphere falls asleep on the
  // floor pressed by any downward acceleration, here 0.3 m/s^2; when the force turns to 0.3 m/s^2
  // upwards (a change that never wakes it), it pulls the sphere off the floor: it wakes and rises
  // with the kick-drift curve y(m) = y_rest + a dt^2 m (m + 1) / 2.
  Host h(kDt, kR);
  h.add(Vec3(0.01, kR, 0.0), Vec3(0.0, -0.005, 0.0));
  EngineConfig c = config(2, 0.3);
  c.wake_acceleration = std::numeric_limits<double>::infinity();
  Engine eng(c);
  int k = 0;
  for (; k < 5; ++k) h.step(eng, Vec3(0.0, -0.3, 0.0), k);
  ASSERT_TRUE(h.asleep(0));
  const double y_rest = h.s.x[1];
  const StepStats& woke = h.step(eng, Vec3(0.0, 0.3, 0.0), k++);
  EXPECT_EQ(woke.woken_by_force, 1);
  for (int m = 2; m <= 20; ++m, ++k) {
    h.step(eng, Vec3(0.0, 0.3, 0.0), k);
    ASSERT_NEAR(h.s.x[1], y_rest + 0.3 * kDt * kDt * m * (m + 1) / 2.0, 1e-15) << m;
  }
}

TEST(CollisionRestingContact, ASphereLiftedFromBelowPushesTheAsleepOneAboveOffItsSupport) {
  // Two touching spheres asleep on the floor, one on the other. Then the gas lifts the bottom one
  // with a net 1.5 g (it wakes, slow) while the top one has its weight only: the bottom one's
  // force presses it onto the top one, but its impact pushes the top one off its support (the
  // bottom one itself), so the top one is not a static ceiling: it is woken and both move as
  // free bodies. From the step after the wake on, their collisions conserve momentum, so the
  // pair's centre of mass accelerates with the mean force, (1.5 g - g) / 2 = g / 4, and rises.
  Host h(kDt, kR);
  h.add(Vec3(0.01, kR, 0.0));
  h.add(Vec3(0.01, 3 * kR, 0.0));
  Engine eng(config(2, 0.3));
  int k = 0;
  for (; k < 5; ++k) h.step(eng, kGravity, k);
  ASSERT_TRUE(h.asleep(0) && h.asleep(1));
  const std::vector<Vec3> lift{Vec3(0.0, 1.5 * kG, 0.0), kGravity};
  const StepStats& woke = h.step(eng, lift, k++);
  EXPECT_EQ(woke.woken_by_force, 1);
  EXPECT_EQ(woke.woken_particles, 1);  // the top one, by the impact
  EXPECT_EQ(woke.resting_particles, 0);
  const double vcm0 = 0.5 * (h.s.v[1] + h.s.v[4]);
  const double ycm0 = 0.5 * (h.s.x[1] + h.s.x[4]);
  long collisions = 0;
  for (int m = 1; m <= 50; ++m, ++k) {
    const StepStats& st = h.step(eng, lift, k);
    collisions += st.pair_collisions;
    ASSERT_EQ(st.wall_collisions, 0) << m;
    ASSERT_EQ(st.resting_particles, 0) << m;
    ASSERT_FALSE(h.asleep(0) || h.asleep(1)) << m;
    ASSERT_NEAR(0.5 * (h.s.v[1] + h.s.v[4]), vcm0 + 0.25 * kG * kDt * m, 1e-12) << m;
    ASSERT_GE(h.s.x[4] - h.s.x[1], 2 * kR * (1 - 1e-9)) << m;  // no overlap
  }
  EXPECT_GE(collisions, 1);  // the bottom one keeps pushing the top one
  EXPECT_NEAR(0.5 * (h.s.x[1] + h.s.x[4]), ycm0 + 50 * vcm0 * kDt + 0.25 * kG * kDt * kDt * 50 * 51 / 2.0, 1e-12);
  EXPECT_GT(0.5 * (h.s.x[1] + h.s.x[4]), ycm0);
}

TEST(CollisionRestingContact, ASlowSphereRattlingBetweenTwoWallsIsStoppedForTheStepAndThenFallsFreely) {
  // A sphere between the front and back walls of a box a gap of 1e-8 m deeper than its diameter,
  // moving across at 0.005 m/s under gravity along -y (frictionless walls): neither wall is pressed.
  // It bounces off the back wall at t_1 = gap / v and reaches the front wall at
  // t_2 = t_1 + gap / (e v): caged between static bodies, it is stopped there for the rest of the
  // step (one bounce and one stop, instead of a sequence up to the per-particle cap), at
  // y_0 - g dt t_2. Not asleep: from the next step on it falls freely,
  // y = y_stop - g dt^2 k (k + 1) / 2 after k more steps.
  const double gap = 1e-8, vz = 0.005, e = 0.9, y0 = 0.01;
  Host h(kDt, kR);
  h.add(Vec3(0.01, y0, kR), Vec3(0.0, 0.0, vz));
  EngineConfig c = config(3, 0.0);
  c.domain.hi.z() = 2 * kR + gap;
  Engine eng(c);
  const StepStats& first = h.step(eng, kGravity, 0);
  EXPECT_EQ(first.wall_collisions, 2);
  EXPECT_EQ(first.caged_particles, 1);
  EXPECT_EQ(first.resting_particles, 0);
  EXPECT_FALSE(h.asleep(0));
  const double t2 = gap / vz + gap / (e * vz);
  const double y_stop = y0 - kG * kDt * t2;
  EXPECT_NEAR(h.s.x[1], y_stop, 1e-15);
  EXPECT_EQ(h.s.vi(0).norm(), 0.0);
  for (int k = 1; k <= 30; ++k) {
    const StepStats& st = h.step(eng, kGravity, k);
    ASSERT_EQ(st.collisions, 0) << k;
    ASSERT_NEAR(h.s.x[1], y_stop - kG * kDt * kDt * k * (k + 1) / 2.0, 1e-15) << k;
  }
}
