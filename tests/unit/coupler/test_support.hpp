// Helpers of the coupler unit tests: synthetic particles and gas fields (the "solver dummies").
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "lecosim/coupler/coupler.hpp"

namespace lecosim::coupler::testing {

/// Particles owned by the test, viewed as the hosts pass them.
struct Particles {
  std::vector<double> position, velocity, diameter, density;

  void add(const Eigen::Vector3d& x, const Eigen::Vector3d& v, double d, double rho = 1150.0) {
    position.insert(position.end(), {x.x(), x.y(), x.z()});
    velocity.insert(velocity.end(), {v.x(), v.y(), v.z()});
    diameter.push_back(d);
    density.push_back(rho);
  }
  std::size_t size() const { return diameter.size(); }
  ParticlesView view() const { return {position, velocity, diameter, {}, density}; }
  Eigen::Vector3d x(std::size_t i) const {
    return {position[3 * i], position[3 * i + 1], position[3 * i + 2]};
  }
  Eigen::Vector3d v(std::size_t i) const {
    return {velocity[3 * i], velocity[3 * i + 1], velocity[3 * i + 2]};
  }
};

/// n particles uniformly in the grid box (z = 0 plane on a 2D grid), random velocities.
inline Particles randomParticles(const UniformGrid& grid, std::size_t n, double d,
                                 unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), speed(-2.0, 2.0);
  Particles p;
  const Eigen::Vector3d lo = grid.origin(), hi = grid.upper();
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d x;
    for (int k = 0; k < 3; ++k) x[k] = lo[k] + unit(rng) * (hi[k] - lo[k]);
    if (grid.is2D()) x.z() = 0.0;
    p.add(x, {speed(rng), speed(rng), grid.is2D() ? 0.0 : speed(rng)}, d);
  }
  return p;
}

/// A gas field of 3 per cell from a function of the cell centre.
template <class F>
std::vector<double> cellField(const UniformGrid& grid, F f) {
  std::vector<double> out;
  out.reserve(3 * grid.cellCount());
  for (std::size_t c = 0; c < grid.cellCount(); ++c) {
    const Eigen::Vector3d value = f(grid.cellCentre(c));
    out.insert(out.end(), {value.x(), value.y(), value.z()});
  }
  return out;
}

inline bool allFinite(const std::vector<double>& values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

/// Expects `f()` to throw InputError whose message contains every one of `parts`.
template <class F>
void expectInputError(F f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const auto& part : parts)
      EXPECT_NE(message.find(part), std::string::npos)
          << "message: " << message << "\nlacks: " << part;
  }
}

/// The paper's gas grid (Table 1): 9 x 50 cells of 9.97 mm, one cell deep (depth d_p).
inline UniformGrid paperGrid() {
  return UniformGrid({0.0, 0.0, -0.5 * 1.545e-3}, {9.97e-3, 9.97e-3, 1.545e-3}, {9, 50, 1});
}

/// An exchange with the named porosity strategy and averaging schemes, the rest at its defaults.
inline ExchangeConfig exchangeConfig(const std::string& porosity, const std::string& solidsAveraging,
                                     const std::string& interpolation = "areaWeighted") {
  ExchangeConfig c;
  c.porosity = porosity;
  c.solidsAveraging = solidsAveraging;
  c.interpolation = interpolation;
  return c;
}

/// A smooth gas velocity whose three components all vary across the grid (no symmetry a wrong
/// weight could hide behind).
inline std::vector<double> swirlVelocity(const UniformGrid& g) {
  return cellField(g, [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(0.3 + 20.0 * x.y(), 1.0 - 15.0 * x.x() + 40.0 * x.x() * x.y(),
                           0.1 * std::sin(200.0 * x.x()));
  });
}

}  // namespace lecosim::coupler::testing
