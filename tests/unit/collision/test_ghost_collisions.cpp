// The parallel fix's pieces that need no MPI (docs/parallel_collisions.md, first stage): the
// engine's record of the collisions of own particles with ghosts (ParticleArrays::ghost), and the
// comparison of two processes' records (boundary_consistency.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "lecosim/collision/boundary_consistency.hpp"
#include "lecosim/collision/engine.hpp"

using namespace lecosim::collision;

namespace {

// two spheres of 2 mm heading at each other along x at 1 m/s each, 1 mm apart: they meet after
// 0.25 ms; elastic and frictionless: they swap velocities
struct Pair {
  double x[6] = {0.010, 0.010, 0.010, 0.013, 0.010, 0.010};
  double v[6] = {1.0, 0.0, 0.0, -1.0, 0.0, 0.0};
  double w[6] = {0, 0, 0, 0, 0, 0};
  double r[2] = {0.001, 0.001};
  double m[2] = {2.0e-6, 3.0e-6};
  std::int64_t id[2] = {7, 3};
  ParticleArrays arrays(const std::uint8_t* ghost) {
    ParticleArrays p;
    p.n = 2;
    p.x = x;
    p.v = v;
    p.omega = w;
    p.radius = r;
    p.mass = m;
    p.id = id;
    p.ghost = ghost;
    return p;
  }
};

EngineConfig elastic_box() {
  EngineConfig c;
  c.domain.lo = Vec3::Zero();
  c.domain.hi = Vec3::Constant(0.03);
  c.particle = Material{1.0, 0.0, 0.0};
  c.tc = 0.0;
  return c;
}

}  // namespace

TEST(GhostCollisions, RecordsWhatTheOwnParticleReceivedAndChangesNoBit) {
  Pair plain, flagged;
  Engine a(elastic_box()), b(elastic_box());
  const std::uint8_t ghost[2] = {0, 1};
  a.step(1e-3, plain.arrays(nullptr));
  b.step(1e-3, flagged.arrays(ghost));
  EXPECT_TRUE(a.ghost_collisions().empty());
  for (int k = 0; k < 6; ++k) {  // the flags change nothing of the step
    EXPECT_EQ(plain.x[k], flagged.x[k]);
    EXPECT_EQ(plain.v[k], flagged.v[k]);
  }
  ASSERT_EQ(b.ghost_collisions().size(), 1u);
  const GhostCollision& c = b.ghost_collisions()[0];
  EXPECT_EQ(c.owned, 0u);
  EXPECT_EQ(c.ghost, 1u);
  // contact when the gap of 1 mm has closed at 2 m/s
  EXPECT_NEAR(c.time, 0.5e-3, 1e-15);
  // impulse m (v' - v) on the own particle, and its energy change, from the velocities after
  const double m0 = 2.0e-6, v_after = flagged.v[0];
  EXPECT_NEAR(c.impulse[0], m0 * (v_after - 1.0), 1e-20);
  EXPECT_EQ(c.impulse[1], 0.0);
  EXPECT_NEAR(c.energy_change, 0.5 * m0 * (v_after * v_after - 1.0), 1e-20);
  // elastic, masses 2 and 3: v1' = ((m1 - m2) v1 + 2 m2 v2) / (m1 + m2) = (-1 - 6) / 5
  EXPECT_NEAR(v_after, -7.0 / 5.0, 1e-12);
}

TEST(BoundaryConsistency, MatchedPairCountsOnceOneSidedAndDisagreeingCount) {
  BoundaryCollision a;  // process A: its atom 1 hit atom 2 (a ghost there)
  a.own = 1;
  a.other = 2;
  a.time = 1.0e-3;
  a.impulse[0] = 2.0e-6;
  BoundaryCollision b = a;  // process B: its atom 2 hit atom 1, opposite impulse
  b.own = 2;
  b.other = 1;
  b.impulse[0] = -2.0e-6;
  const ConsistencyTolerance tol{1e-13, 1e-9};
  BoundaryConsistency on_a, on_b;
  compare_boundary_collisions({a}, {b}, tol, on_a);
  compare_boundary_collisions({b}, {a}, tol, on_b);
  EXPECT_EQ(on_a.collisions + on_b.collisions, 1);  // the pair once over both processes
  EXPECT_EQ(on_a.one_sided + on_b.one_sided + on_a.disagreeing + on_b.disagreeing, 0);

  // B did not execute it: one-sided, seen by B when A's record arrives
  BoundaryConsistency none;
  compare_boundary_collisions({}, {a}, tol, none);
  EXPECT_EQ(none.collisions, 1);
  EXPECT_EQ(none.one_sided, 1);

  // the same time, an impulse 1e-6 off: disagreeing, counted once
  BoundaryCollision b_off = b;
  b_off.impulse[0] *= 1.0 + 1e-6;
  BoundaryConsistency d_a, d_b;
  compare_boundary_collisions({a}, {b_off}, tol, d_a);
  compare_boundary_collisions({b_off}, {a}, tol, d_b);
  EXPECT_EQ(d_a.disagreeing + d_b.disagreeing, 1);
  EXPECT_NEAR(d_a.max_impulse_difference, 1e-6 / (1.0 + 1e-6), 1e-12);

  // another time beyond the tolerance: not the same collision, one-sided on both sides
  BoundaryCollision b_late = b;
  b_late.time += 1e-9;
  BoundaryConsistency l_a, l_b;
  compare_boundary_collisions({a}, {b_late}, tol, l_a);
  compare_boundary_collisions({b_late}, {a}, tol, l_b);
  EXPECT_EQ(l_a.one_sided + l_b.one_sided, 2);

  // the records survive the doubles of an MPI message
  double buf[kBoundaryCollisionDoubles];
  pack(b, buf);
  const BoundaryCollision u = unpack(buf);
  EXPECT_EQ(u.own, b.own);
  EXPECT_EQ(u.other, b.other);
  EXPECT_EQ(u.time, b.time);
  EXPECT_EQ(u.impulse[0], b.impulse[0]);
}
