// One full exchange (particles -> grid, grid -> particles, forces and gas sources) per iteration,
// for 1e3 .. 1e6 particles on one core, at the paper's particle density (~35 particles per gas
// cell; Table 1 grid 9.97 mm = 6.45 d_p), in random order or (_Sorted) in cell order.
// Figure of merit: the counter ns_per_particle (target <= 100, flat in N).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "lecosim/coupler/coupler.hpp"

namespace {

using namespace lecosim::coupler;

constexpr double dP = 1.545e-3, cell = 9.97e-3, particlesPerCell = 35.0;

struct Setup {
  std::vector<double> position, velocity, diameter, density, gasVelocity, pressureGradient;
};

// Particles uniformly at random; `sorted`: in cell order, as LIGGGHTS keeps its atoms after
// `atom_modify sort` (spatial binning), otherwise in random order.
Setup makeSetup(const UniformGrid& grid, std::size_t n, bool sorted) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0), speed(-1.0, 1.0);
  std::vector<std::array<double, 3>> x(n);
  for (auto& p : x)
    for (int d = 0; d < 3; ++d)
      p[d] = d < grid.dimension()
                 ? grid.origin()[d] + unit(rng) * (grid.upper()[d] - grid.origin()[d])
                 : 0.0;
  if (sorted) {
    const auto cellOf = [&](const std::array<double, 3>& p) {
      Stencil s;
      CentreCounting().weights(grid, p.data(), s);
      return s.cell[0];
    };
    std::sort(x.begin(), x.end(),
              [&](const auto& a, const auto& b) { return cellOf(a) < cellOf(b); });
  }
  Setup s;
  for (const auto& p : x) {
    for (int d = 0; d < 3; ++d) {
      s.position.push_back(p[d]);
      s.velocity.push_back(d < grid.dimension() ? speed(rng) : 0.0);
    }
    s.diameter.push_back(dP);
    s.density.push_back(1150.0);
  }
  for (std::size_t c = 0; c < grid.cellCount(); ++c) {
    const Eigen::Vector3d x = grid.cellCentre(c);
    s.gasVelocity.insert(s.gasVelocity.end(),
                         {0.2 * std::sin(50 * x.y()), 0.9 + 0.1 * std::cos(40 * x.x()), 0.0});
    s.pressureGradient.insert(s.pressureGradient.end(), {0.0, -5000.0, 0.0});
  }
  return s;
}

enum class Phase { full, gasFraction, forces };

void run(benchmark::State& state, int dimension, const ExchangeConfig& config,
         Phase phase = Phase::full, bool sorted = false) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double cells = double(n) / particlesPerCell;
  UniformGrid grid = [&] {
    if (dimension == 2) {  // the paper's column shape, 1:2 wide:high, one cell deep
      const auto nx = std::size_t(std::max(1.0, std::round(std::sqrt(cells / 2.0))));
      return UniformGrid({0, 0, -dP / 2}, {cell, cell, dP}, {nx, 2 * nx, 1});
    }
    // 3D: the cell holds 35 particles at the 2D areal density times 5 d_p of depth
    const auto nx = std::size_t(std::max(1.0, std::round(std::cbrt(cells))));
    const double h = std::cbrt(particlesPerCell * sphereVolume(dP) / 0.3);  // eps_s ~ 0.3
    return UniformGrid({0, 0, 0}, {h, h, h}, {nx, nx, nx});
  }();
  const Setup s = makeSetup(grid, n, sorted);
  Exchange exchange(grid, config);
  const ParticlesView particles{s.position, s.velocity, s.diameter, {}, s.density};
  const GasFieldsView gas{s.gasVelocity, s.pressureGradient, {}};
  exchange.computeGasFraction(particles);
  for (auto _ : state) {
    if (phase != Phase::forces) exchange.computeGasFraction(particles);
    if (phase != Phase::gasFraction) exchange.computeForces(particles, gas);
    benchmark::DoNotOptimize(exchange.particleForce().data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(n));
  state.counters["ns_per_particle"] = benchmark::Counter(
      double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["cells"] = double(grid.cellCount());
}

ExchangeConfig paper() { return ExchangeConfig{}; }  // WenYu, A, centre counting, area-weighted

ExchangeConfig cloudInCell() {
  ExchangeConfig c;
  c.solidsAveraging = "areaWeighted";
  return c;
}

ExchangeConfig threeD() {
  ExchangeConfig c;
  c.porosity = "3D";
  c.solidsAveraging = "areaWeighted";
  return c;
}

void BM_Exchange2D_Paper(benchmark::State& s) { run(s, 2, paper()); }
void BM_Exchange2D_Paper_Sorted(benchmark::State& s) { run(s, 2, paper(), Phase::full, true); }
void BM_Exchange2D_CloudInCell(benchmark::State& s) { run(s, 2, cloudInCell()); }
void BM_Exchange3D_CloudInCell(benchmark::State& s) { run(s, 3, threeD()); }
// the two halves of BM_Exchange2D_Paper
void BM_Step1GasFraction2D_Paper(benchmark::State& s) { run(s, 2, paper(), Phase::gasFraction); }
void BM_Step3Forces2D_Paper(benchmark::State& s) { run(s, 2, paper(), Phase::forces); }

BENCHMARK(BM_Exchange2D_Paper)
    ->RangeMultiplier(10)
    ->Range(1000, 1000000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Exchange2D_Paper_Sorted)
    ->RangeMultiplier(10)
    ->Range(1000, 1000000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Exchange2D_CloudInCell)
    ->RangeMultiplier(10)
    ->Range(1000, 1000000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Exchange3D_CloudInCell)
    ->RangeMultiplier(10)
    ->Range(1000, 1000000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step1GasFraction2D_Paper)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Step3Forces2D_Paper)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace
