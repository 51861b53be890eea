// One full exchange (particles -> grid, grid -> particles, forces and gas sources) per iteration,
// for 1e3 .. 1e6 particles on one core, at the paper's particle density (~35 particles per gas
// cell; Table 1 grid 9.97 mm = 6.45 d_p), in random order or (_Sorted) in cell order.
// Figure of merit: the counter ns_per_particle (target <= 30, flat in N; issue 21).
//
// `bench_coupler_exchange --instructions ROW N [REPEATS]` runs REPEATS exchanges of one row (names
// as below without BM_, e.g. Exchange2D_Paper) for N particles between callgrind's start and stop
// of instrumentation and nothing else: under
//   valgrind --tool=callgrind --instr-atstart=no bench_coupler_exchange --instructions ...
// the total instruction count divided by N * REPEATS is the instructions per particle
// (bench/coupler/count_instructions.sh does both).
#include <benchmark/benchmark.h>
#include <valgrind/callgrind.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "lecosim/coupler/coupler.hpp"

namespace {

using namespace lecosim::coupler;

constexpr double dP = 1.545e-3, cell = 9.97e-3, particlesPerCell = 35.0;

struct Setup {
  std::vector<double> position, velocity, diameter, density, gasVelocity, pressureGradient;
};

// Particles uniformly at random in the lower `filled` part of the grid's height (y); `sorted`: in
// cell order, as LIGGGHTS keeps its atoms after `atom_modify sort` (spatial binning), otherwise in
// random order.
Setup makeSetup(const UniformGrid& grid, std::size_t n, bool sorted, double filled = 1.0) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0), speed(-1.0, 1.0);
  std::vector<std::array<double, 3>> x(n);
  for (auto& p : x)
    for (int d = 0; d < 3; ++d)
      p[d] = d < grid.dimension() ? grid.origin()[d] + unit(rng) * (d == 1 ? filled : 1.0) *
                                                           (grid.upper()[d] - grid.origin()[d])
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

/// One row: the grid's dimension (0: the 3D column), the configuration, which half, particle
/// order.
struct Row {
  int dimension;
  std::function<ExchangeConfig()> config;
  Phase phase = Phase::full;
  bool sorted = false;
};

// The real column of issue 16: 0.0898 x 0.5 x 0.008 m, cells of about 2.5 d_p (23 x 129 across
// width and height, 2 across the depth), 17,562 spheres in the lower 0.12 m (eps_s 0.39): the
// per-cell work is spread over ~3 particles per cell of the whole column.
constexpr std::size_t columnParticles = 17562;
constexpr double columnHeight = 0.5, columnBed = 0.12;

UniformGrid gridFor(int dimension, std::size_t n) {
  if (dimension == 0)
    return UniformGrid::fromBox({0, 0, 0}, {0.0898, columnHeight, 0.008}, {23, 129, 2});
  const double cells = double(n) / particlesPerCell;
  if (dimension == 2) {  // the paper's column shape, 1:2 wide:high, one cell deep
    const auto nx = std::size_t(std::max(1.0, std::round(std::sqrt(cells / 2.0))));
    return UniformGrid({0, 0, -dP / 2}, {cell, cell, dP}, {nx, 2 * nx, 1});
  }
  // 3D: the cell holds 35 particles at eps_s ~ 0.3, h = 6.08 mm = 3.9 d_p
  const auto nx = std::size_t(std::max(1.0, std::round(std::cbrt(cells))));
  const double h = std::cbrt(particlesPerCell * sphereVolume(dP) / 0.3);
  return UniformGrid({0, 0, 0}, {h, h, h}, {nx, nx, nx});
}

/// The exchange of one row on its grid and particles, ready to run.
struct Instance {
  UniformGrid grid;
  Setup setup;
  Exchange exchange;
  ParticlesView particles;
  GasFieldsView gas;

  Instance(const Row& row, std::size_t n)
      : grid(gridFor(row.dimension, n)),
        setup(makeSetup(grid, n, row.sorted, row.dimension == 0 ? columnBed / columnHeight : 1.0)),
        exchange(grid, row.config()),
        particles{setup.position, setup.velocity, setup.diameter, {}, setup.density},
        gas{setup.gasVelocity, setup.pressureGradient, {}} {
    exchange.computeGasFraction(particles);
    exchange.computeForces(particles, gas);  // sizes every buffer
  }
  void step(Phase phase) {
    if (phase != Phase::forces) exchange.computeGasFraction(particles);
    if (phase != Phase::gasFraction) exchange.computeForces(particles, gas);
  }
};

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

// smoothing: the diffusion filter with a standard deviation of 2 d_p (docs/coupler.md section 5,
// Smoothing)
template <ExchangeConfig (*base)()>
ExchangeConfig smoothed() {
  ExchangeConfig c = base();
  c.smoothing = "diffusion";
  c.smoothingLength = 2.0 * dP;
  return c;
}

// the paper's coupling (docs/coupler.md section 9) on the paper defaults
ExchangeConfig paperCoupling() {
  ExchangeConfig c;
  c.coupling = "paper";
  return c;
}

const std::map<std::string, Row>& rows() {
  static const std::map<std::string, Row> table{
      {"Exchange2D_Paper", {2, paper}},
      {"Exchange2D_Paper_Sorted", {2, paper, Phase::full, true}},
      {"Exchange2D_CloudInCell", {2, cloudInCell}},
      {"Exchange3D_CloudInCell", {3, threeD}},
      {"Exchange2D_Paper_Smoothed", {2, smoothed<paper>}},
      {"Exchange2D_Paper_PaperCoupling", {2, paperCoupling}},
      {"Exchange3D_CloudInCell_Smoothed", {3, smoothed<threeD>}},
      {"Exchange3D_Column", {0, threeD}},
      {"Exchange3D_Column_Smoothed", {0, smoothed<threeD>}},
      // the two halves of Exchange2D_Paper
      {"Step1GasFraction2D_Paper", {2, paper, Phase::gasFraction}},
      {"Step3Forces2D_Paper", {2, paper, Phase::forces}},
  };
  return table;
}

void run(benchmark::State& state, const Row& row) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Instance instance(row, n);
  for (auto _ : state) {
    instance.step(row.phase);
    benchmark::DoNotOptimize(instance.exchange.particleForce().data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(n));
  state.counters["ns_per_particle"] = benchmark::Counter(
      double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["cells"] = double(instance.grid.cellCount());
}

// What LiggghtsSession (liggghts_fix/session) does around each exchange, modelled on its own
// arrays: the atoms in storage order, which LIGGGHTS keeps spatially sorted (atom_modify sort),
// their IDs a random permutation of 1..N (a mixed bed); per exchange the order by ID (slots of
// IDs, as sortById), the copies of x, v, radius, density into ID order, and the force back into
// storage order (setGasForce). `cellThenId`: ordered by (the coupler's cell, ID) instead, still
// canonical (positions and IDs only) and spatially sorted for the exchange; a counting sort.
void idOrderCopies(benchmark::State& state, bool cellThenId) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const UniformGrid grid = gridFor(2, n);
  const Setup s = makeSetup(grid, n, true);  // storage order: spatially sorted
  std::vector<int> tag(n);
  for (std::size_t i = 0; i < n; ++i) tag[i] = int(i) + 1;
  std::shuffle(tag.begin(), tag.end(), std::mt19937(5));
  std::vector<int> order(n), slot, count(grid.cellCount() + 1), sorted(n);
  std::vector<std::uint32_t> cellOf(n);
  std::vector<double> x(3 * n), v(3 * n), radius(n), density(n), force(3 * n, 1.0), back(3 * n);
  for (auto _ : state) {
    const int largest = *std::max_element(tag.begin(), tag.end());
    slot.assign(std::size_t(largest) + 1, -1);
    for (std::size_t i = 0; i < n; ++i) slot[std::size_t(tag[i])] = int(i);
    std::size_t k = 0;
    for (const int i : slot)
      if (i >= 0) order[k++] = i;
    if (cellThenId) {  // each atom's cell in storage order, then a stable counting sort by cell
      std::fill(count.begin(), count.end(), 0);
      StencilBatch cells;
      for (std::size_t first = 0; first < n; first += StencilBatch::capacity) {
        const std::size_t m = std::min(StencilBatch::capacity, n - first);
        CentreCounting().batchWeights(grid, s.position.data() + 3 * first, m, cells);
        for (std::size_t b = 0; b < m; ++b) {
          cellOf[first + b] = cells.cell[0][b];
          ++count[cells.cell[0][b] + 1];
        }
      }
      for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
      for (std::size_t j = 0; j < n; ++j)
        sorted[std::size_t(count[cellOf[std::size_t(order[j])]]++)] = order[j];
      order.swap(sorted);
    }
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t i = std::size_t(order[j]);
      for (int d = 0; d < 3; ++d) {
        x[3 * j + d] = s.position[3 * i + d];
        v[3 * j + d] = s.velocity[3 * i + d];
      }
      radius[j] = 0.5 * s.diameter[i];
      density[j] = s.density[i];
    }
    for (std::size_t j = 0; j < n; ++j)
      for (int d = 0; d < 3; ++d) back[3 * std::size_t(order[j]) + d] = force[3 * j + d];
    benchmark::DoNotOptimize(x.data());
    benchmark::DoNotOptimize(back.data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_particle"] = benchmark::Counter(
      double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void registerRows() {
  for (const bool cellThenId : {false, true})
    benchmark::RegisterBenchmark(
        cellThenId ? "BM_SessionCopies_CellThenIdOrder" : "BM_SessionCopies_IdOrder",
        [cellThenId](benchmark::State& s) { idOrderCopies(s, cellThenId); })
        ->RangeMultiplier(10)
        ->Range(10000, 1000000)
        ->Unit(benchmark::kMicrosecond);
  for (const auto& [name, row] : rows()) {
    auto* b = benchmark::RegisterBenchmark(("BM_" + name).c_str(),
                                           [row = row](benchmark::State& s) { run(s, row); });
    b->Unit(benchmark::kMicrosecond);
    if (row.dimension == 0)
      b->Arg(columnParticles);
    else if (row.phase == Phase::full)
      b->RangeMultiplier(10)->Range(1000, 1000000);
    else
      b->Arg(100000);
  }
}

int countInstructions(int argc, char** argv) {
  if (argc < 4 || !rows().count(argv[2])) {
    std::fprintf(stderr, "usage: %s --instructions ROW N [REPEATS]; rows:", argv[0]);
    for (const auto& entry : rows()) std::fprintf(stderr, " %s", entry.first.c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  const Row& row = rows().at(argv[2]);
  const auto n = static_cast<std::size_t>(std::atol(argv[3]));
  const int repeats = argc > 4 ? std::atoi(argv[4]) : 3;
  Instance instance(row, n);
  CALLGRIND_START_INSTRUMENTATION;
  for (int r = 0; r < repeats; ++r) instance.step(row.phase);
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("%s: %d exchanges of %zu particles on %zu cells (divide callgrind's total by %g)\n",
              argv[2], repeats, n, instance.grid.cellCount(), double(n) * repeats);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--instructions") return countInstructions(argc, argv);
  registerRows();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
