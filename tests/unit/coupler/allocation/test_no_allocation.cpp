// One exchange allocates nothing once the sizes are stable: the buffers live in the Exchange.
// This binary replaces the global operator new to count allocations (its own executable, so the
// counter cannot disturb other tests).
#include <cstdlib>
#include <new>

#include "../test_support.hpp"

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

}  // namespace
}  // namespace lecosim::coupler
