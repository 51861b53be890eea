// Bad input is a feature: each invalid parameter fails with a message naming it, its value and the
// rule, in the project's format "keyword = value [unit]: rule" (lecosim/coupler/error.hpp).
#include <gtest/gtest.h>

#include <functional>
#include <cstdint>
#include <string>
#include <vector>

#include "lecosim/collision/engine.hpp"
#include "lecosim/collision/error.hpp"
#include "support.hpp"

using namespace lecosim::collision;
using lecosim::collision::test::box;
using lecosim::coupler::InputError;

namespace {
void expect_parameter_error(const std::function<void(EngineConfig&)>& edit, const std::string& needle) {
  EngineConfig c;
  c.domain = box(2, 0.01, 0.01, 0, true);
  edit(c);
  try {
    Engine e(c);
    FAIL() << "no error for " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(CollisionBadInput, Materials) {
  expect_parameter_error([](EngineConfig& c) { c.particle.e = 1.1; }, "particle.e = 1.1 [-]: must lie in [0, 1]");
  expect_parameter_error([](EngineConfig& c) { c.particle.e = -0.1; }, "particle.e = -0.1");
  expect_parameter_error([](EngineConfig& c) { c.particle.mu = -0.3; }, "particle.mu = -0.3 [-]: must lie in [0, inf)");
  expect_parameter_error([](EngineConfig& c) { c.particle.xi = 1.5; }, "particle.xi = 1.5 [-]: must lie in [-1, 1]");
  expect_parameter_error([](EngineConfig& c) { c.wall.e = 2.0; }, "wall.e = 2");
  expect_parameter_error([](EngineConfig& c) { c.wall.mu = std::nan(""); }, "wall.mu = nan");
  expect_parameter_error([](EngineConfig& c) { c.wall.mu = INFINITY; }, "wall.mu = inf");
  expect_parameter_error([](EngineConfig& c) { c.wall.xi = -1.01; }, "wall.xi = -1.01");
  expect_parameter_error(
      [](EngineConfig& c) {
        c.planes.emplace_back();
        c.planes[0].material.e = 3;
      },
      "planes[0].e = 3");
}

TEST(CollisionBadInput, EngineParameters) {
  expect_parameter_error([](EngineConfig& c) { c.skin = 0.0; }, "skin = 0 [fraction of the largest diameter]: must lie in (0, 2]");
  expect_parameter_error([](EngineConfig& c) { c.tc = -1e-5; }, "tc = -1e-05 [s; 0 disables the TC model]: must lie in [0, inf)");
  expect_parameter_error([](EngineConfig& c) { c.tc_velocity = 0.0; }, "tc_velocity = 0 [m/s; inf: the plain TC model]: must lie in (0, inf]");
  expect_parameter_error([](EngineConfig& c) { c.rest_velocity = INFINITY; }, "rest_velocity = inf [m/s");
  expect_parameter_error([](EngineConfig& c) { c.wake_acceleration = 0.0; },
                         "wake_acceleration = 0 [m/s^2; inf: never woken by the force]: must lie in (0, inf]");
  expect_parameter_error([](EngineConfig& c) { c.max_collisions_per_particle = 0; }, "max_collisions_per_particle = 0: must be >= 1");
  expect_parameter_error([](EngineConfig& c) { c.max_events_per_particle = -5; }, "max_events_per_particle = -5: must be >= 1");
  expect_parameter_error([](EngineConfig& c) { c.overlap_tolerance = 0.9; }, "overlap_tolerance = 0.9 [-]: must lie in [0, 0.5]");
  expect_parameter_error([](EngineConfig& c) { c.sort_interval = -1.0; }, "sort_interval = -1 [list updates per particle");
}

TEST(CollisionBadInput, Domain) {
  expect_parameter_error([](EngineConfig& c) { c.domain.dimension = 4; }, "domain.dimension = 4: must be 2 or 3");
  expect_parameter_error([](EngineConfig& c) { c.domain.hi.x() = -1; }, "domain.hi.x = -1: must be finite and > domain.lo.x = 0");
  expect_parameter_error([](EngineConfig& c) { c.domain.periodic[1] = true; },
                         "domain.face_wall[ylo] = true: must be false on the periodic direction y");
  expect_parameter_error(
      [](EngineConfig& c) {
        c.planes.emplace_back();
        c.planes[0].normal = Vec3::Zero();
      },
      "planes[0].normal = (0, 0, 0): must be a finite non-zero vector");
  expect_parameter_error(
      [](EngineConfig& c) {
        c.planes.emplace_back();
        c.planes[0].normal = Vec3(1, 0, 1);
      },
      "planes[0].normal.z = 1: must be 0 in dimension 2");
}

namespace {
/// step() must throw an InputError whose message contains `needle`.
template <class Error = InputError>
void expect_step_error(Engine& eng, double dt, const ParticleArrays& p, const std::string& needle) {
  try {
    eng.step(dt, p);
    FAIL() << "no error for " << needle;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(CollisionBadInput, StepArguments) {
  EngineConfig c;
  c.domain = box(2, 0.01, 0.01, 0, true);
  Engine eng(c);
  lecosim::collision::test::System s;
  s.add(Vec3(0.005, 0.005, 0), Vec3::Zero(), 1e-3);
  expect_step_error(eng, 0.0, s.arrays(), "dt = 0 [s]: must lie in (0, inf)");
  expect_step_error(eng, -1e-4, s.arrays(), "dt = -0.0001 [s]: must lie in (0, inf)");
  expect_step_error(eng, INFINITY, s.arrays(), "dt = inf");
  s.r[0] = -1e-3;
  expect_step_error(eng, 1e-4, s.arrays(), "radius[0] = -0.001 [m]: must lie in (0, inf)");
  s.r[0] = 1e-3;
  s.m[0] = 0.0;
  expect_step_error(eng, 1e-4, s.arrays(), "mass[0] = 0 [kg]: must lie in (0, inf)");
  s.m[0] = 1e-6;
  ParticleArrays p = s.arrays();
  p.omega = nullptr;
  expect_step_error(eng, 1e-4, p, "particles = a null array: x, v, omega, radius and mass must all be non-null");
  EXPECT_NO_THROW(eng.step(1e-4, s.arrays()));
}

TEST(CollisionBadInput, NonFiniteStateNamesTheParticleAndChangesNothing) {
  // a NaN or infinite position, velocity or spin (of the components the engine reads; with mu = 0
  // everywhere it reads no spin) is a StateError naming the particle, thrown before the caller's
  // arrays are written
  for (const double mu : {0.3, 0.0}) {
    for (int dim : {2, 3}) {
      for (int what = 0; what < (mu > 0.0 ? 3 : 2); ++what) {
        EngineConfig c;
        c.domain = box(dim, 0.01, 0.01, 0.01, true);
        c.particle.mu = c.wall.mu = mu;
        Engine eng(c);
        lecosim::collision::test::System s;
        for (int i = 0; i < 4; ++i) s.add(Vec3(0.002 + 0.002 * i, 0.005, dim == 3 ? 0.005 : 0.0), Vec3(0.1, 0, 0), 5e-4);
        eng.step(1e-4, s.arrays());  // a good step first: lists exist, the next one is incremental
        const std::vector<double> x = s.x, v = s.v, w = s.w;
        const double bad = what == 1 ? INFINITY : std::nan("");
        const int component = dim == 2 ? (what == 2 ? 2 : 1) : 2;  // 2D: omega_z is the spin read
        (what == 0 ? s.x : what == 1 ? s.v : s.w)[3 * 2 + component] = bad;
        const char* name = what == 0 ? "position" : what == 1 ? "velocity" : "angular velocity";
        try {
          eng.step(1e-4, s.arrays());
          FAIL() << "no error for a non-finite " << name;
        } catch (const StateError& e) {
          EXPECT_NE(std::string(e.what()).find(std::string("particle 2 has a non-finite ") + name), std::string::npos)
              << e.what();
          ASSERT_EQ(e.particles().size(), 1u);
          EXPECT_EQ(e.particles()[0], 2);
        }
        for (std::size_t k = 0; k < x.size(); ++k) {  // nothing written back (the bad value stays where it was put)
          if (what != 0 || k != 3 * 2 + component) EXPECT_EQ(s.x[k], x[k]);
          if (what != 1 || k != 3 * 2 + component) EXPECT_EQ(s.v[k], v[k]);
          if (what != 2 || k != 3 * 2 + component) EXPECT_EQ(s.w[k], w[k]);
        }
        // mended, the engine goes on (from scratch)
        (what == 0 ? s.x : what == 1 ? s.v : s.w)[3 * 2 + component] = (what == 0 ? x : what == 1 ? v : w)[3 * 2 + component];
        EXPECT_NO_THROW(eng.step(1e-4, s.arrays()));
      }
    }
  }
}

TEST(CollisionBadInput, PeriodicBoxTooSmall) {
  EngineConfig c;
  c.domain = lecosim::collision::test::periodic_box(2, 0.003, 0.01, 0);
  Engine eng(c);
  lecosim::collision::test::System s;
  s.add(Vec3(0.0015, 0.005, 0), Vec3::Zero(), 1e-3);
  try {
    eng.step(1e-4, s.arrays());
    FAIL();
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("periodic length 0.003 m along x"), std::string::npos) << e.what();
  }
}

TEST(CollisionBadInput, DuplicateIds) {
  // ids break ties between events: two particles with the same id are refused, naming both
  EngineConfig c;
  c.domain = box(2, 0.01, 0.01, 0, true);
  Engine eng(c);
  lecosim::collision::test::System s;
  s.add(Vec3(0.002, 0.005, 0), Vec3::Zero(), 5e-4);
  s.add(Vec3(0.005, 0.005, 0), Vec3::Zero(), 5e-4);
  s.add(Vec3(0.008, 0.005, 0), Vec3::Zero(), 5e-4);
  std::vector<std::int64_t> id{7, 12, 7};
  ParticleArrays p = s.arrays();
  p.id = id.data();
  expect_step_error(eng, 1e-4, p, "id[2] = 7: must be unique (id[0] has the same value)");
  EXPECT_EQ(s.x[0], 0.002);  // the caller's arrays are untouched
  id[2] = 8;
  EXPECT_NO_THROW(eng.step(1e-4, p));
}
