// One exchange allocates nothing once the sizes are stable: the buffers live in the Exchange.
// This binary replaces the global operator new to count allocations (its own executable, so the
// counter cannot disturb other tests).
#include <cstdlib>
#include <new>

#include "../test_support.hpp"
#include "lecosim/coupler/block_exchange.hpp"

namespace {
long allocations = 0;  // test instrumentation only
}  // namespace

void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace lecosim::coupler {
namespace {

TEST(Allocation, RepeatedExchangesAllocateNothing) {
  const UniformGrid flat = testing::paperGrid();
  const UniformGrid cube({0, 0, 0}, {0.01, 0.01, 0.01}, {4, 4, 4});
  for (const UniformGrid* g : {&flat, &cube})
    for (const auto& scheme : averagingSchemes().names())
      for (const auto& smoothing : smoothings().names()) {
        ExchangeConfig config;
        config.porosity = g->is2D() ? "B" : "3D";
        config.solidsAveraging = scheme;
        config.interpolation = scheme;
        config.smoothing = smoothing;
        config.smoothingLength = 0.012;  // three steps per direction on both grids
        config.coupling = smoothing == "none" ? "conservative" : "paper";
        config.shearForce = true;
        Exchange e(*g, config);
        const testing::Particles p = testing::randomParticles(*g, 2000, 1.5e-3);
        const auto u = testing::cellField(*g, [](const Eigen::Vector3d& x) { return x; });
        const ParticlesView particles = p.view();
        const GasFieldsView gas{u, u, u};
        e.exchange(particles, gas);  // sizes the per-particle buffers
        const long before = allocations;
        for (int step = 0; step < 5; ++step) e.exchange(particles, gas);
        EXPECT_EQ(allocations - before, 0) << scheme << " " << smoothing;
      }
}

// A block between two neighbours (their messages: zeros of the same length) allocates nothing per
// step either: its messages and halo fields live in the BlockExchange.
TEST(Allocation, RepeatedBlockExchangesAllocateNothing) {
  struct Zeros final : HaloTransport {
    void exchange(const HaloMessages&, HaloMessages& receive) override {
      for (auto& side : receive.side) std::fill(side.begin(), side.end(), 0.0);
    }
  } transport;
  const UniformGrid g = testing::paperGrid();
  for (const auto& smoothing : smoothings().names()) {
    ExchangeConfig config;
    config.smoothing = smoothing;
    config.smoothingLength = 0.012;
    config.coupling = smoothing == "none" ? "conservative" : "paper";
    BlockExchange block(g, {10, 20}, config);
    const UniformGrid own({0.0, 10 * g.spacing().y(), g.origin().z()}, g.spacing(), {9, 20, 1});
    const testing::Particles p = testing::randomParticles(own, 2000, 1.5e-3);
    const auto u = testing::cellField(own, [](const Eigen::Vector3d& x) { return x; });
    const GasFieldsView gas{u, u, {}};
    block.computeGasFraction(p.view(), transport);  // sizes the buffers
    block.computeForces(p.view(), gas, transport);
    const long before = allocations;
    for (int step = 0; step < 5; ++step) {
      block.computeGasFraction(p.view(), transport);
      block.computeForces(p.view(), gas, transport);
    }
    EXPECT_EQ(allocations - before, 0) << smoothing;
  }
}

}  // namespace
}  // namespace lecosim::coupler
