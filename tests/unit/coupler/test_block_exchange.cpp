// The exchange on blocks of a grid cut into slabs of rows (BlockExchange, issue 18 item 2) against
// the serial exchange on the whole grid, for the same particles: each block runs on its own
// particles and cells in its own thread, the halo messages pass through memory (what MPI
// point-to-point does between ranks), and every own cell's gas fraction and sources and every
// particle's force equal the serial ones to round-off (the sums differ in the order of their
// terms only). Also: what the blocks send (per cell, never per particle) and the refusals.
#include <algorithm>
#include <cstdio>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "lecosim/coupler/block_exchange.hpp"
#include "test_support.hpp"

namespace lecosim::coupler {
namespace {

using testing::cellField;
using testing::Particles;
using testing::randomParticles;

constexpr double dP = 1.545e-3;

// The blocks' halo messages in memory: block b's side 1 goes to block b + 1's side 0 and back.
// Every block with a neighbour calls exchange() the same number of times (one per halo item), so a
// barrier over all blocks pairs them.
class MemoryTransport {
 public:
  explicit MemoryTransport(std::size_t blocks) : blocks_(blocks), posted_(blocks) {}

  class Port final : public HaloTransport {
   public:
    Port(MemoryTransport& hub, std::size_t block) : hub_(hub), block_(block) {}
    void exchange(const HaloMessages& send, HaloMessages& receive) override {
      hub_.posted_[block_] = &send;
      hub_.barrier();
      if (block_ > 0) receive.side[0] = hub_.posted_[block_ - 1]->side[1];
      if (block_ + 1 < hub_.blocks_) receive.side[1] = hub_.posted_[block_ + 1]->side[0];
      hub_.barrier();  // nobody's send buffer changes before every block has read it
    }

   private:
    MemoryTransport& hub_;
    std::size_t block_;
  };

 private:
  void barrier() {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::size_t generation = generation_;
    if (++waiting_ == blocks_) {
      waiting_ = 0;
      ++generation_;
      wake_.notify_all();
    } else {
      wake_.wait(lock, [&] { return generation_ != generation; });
    }
  }
  std::size_t blocks_;
  std::vector<const HaloMessages*> posted_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::size_t waiting_ = 0, generation_ = 0;
};

// A field of the whole grid (`per` values per cell) restricted to a block's own cells
std::vector<double> ownPart(const UniformGrid& g, const GridBlock& b, const std::vector<double>& f,
                            int per = 3) {
  std::vector<double> out;
  const auto& n = g.cells();
  for (std::size_t k = 0; k < n[2]; ++k)
    for (std::size_t j = b.firstRow; j < b.firstRow + b.rows; ++j)
      for (std::size_t i = 0; i < n[0]; ++i) {
        const std::size_t c = g.cellIndex(i, j, k);
        out.insert(out.end(), f.begin() + per * c, f.begin() + per * (c + 1));
      }
  return out;
}

// The whole grid's cell of a block's own cell o
std::size_t globalCell(const UniformGrid& g, const GridBlock& b, std::size_t o) {
  const std::size_t nx = g.cells()[0];
  const std::size_t i = o % nx, j = (o / nx) % b.rows, k = o / (nx * b.rows);
  return g.cellIndex(i, b.firstRow + j, k);
}

struct Split {
  std::vector<GridBlock> blocks;
  std::vector<Particles> particles;      // per block
  std::vector<std::vector<std::size_t>> index;  // per block: the particles' serial indices
};

// Each particle to the block holding its row; with `drift`, those within drift * h of a cut go to
// the block on the other side (a particle past its subdomain before the host migrates it)
Split split(const UniformGrid& g, const Particles& p, const std::vector<std::size_t>& firstRows,
            double drift = 0.0) {
  Split s;
  const std::size_t ny = g.cells()[1];
  for (std::size_t b = 0; b < firstRows.size(); ++b) {
    const std::size_t end = b + 1 < firstRows.size() ? firstRows[b + 1] : ny;
    s.blocks.push_back({firstRows[b], end - firstRows[b]});
  }
  s.particles.resize(s.blocks.size());
  s.index.resize(s.blocks.size());
  const double h = g.spacing().y();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double row = (p.x(i).y() - g.origin().y()) / h;
    std::size_t b = 0;
    while (b + 1 < s.blocks.size() && row >= double(s.blocks[b + 1].firstRow)) ++b;
    // near a cut: to the other side
    if (b + 1 < s.blocks.size() && row > double(s.blocks[b + 1].firstRow) - drift) ++b;
    else if (b > 0 && row < double(s.blocks[b].firstRow) + drift) --b;
    s.particles[b].add(p.x(i), p.v(i), p.diameter[i], p.density[i]);
    s.index[b].push_back(i);
  }
  return s;
}

struct Comparison {
  double gasFraction = 0, solids = 0, implicit = 0, explicitSource = 0, force = 0;
  std::size_t clamped = 0, serialClamped = 0, doubles = 0, messages = 0;
};

double relative(double a, double b, double scale) { return std::abs(a - b) / scale; }

double largest(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m > 0.0 ? m : 1.0;
}

// The blocks of `s` in threads against the serial exchange of all particles
Comparison compare(const UniformGrid& g, const ExchangeConfig& config, const Particles& all,
                   const Split& s) {
  const auto u = cellField(g, [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(0.3 + 20.0 * x.y(), 1.0 - 15.0 * x.x() + 40.0 * x.x() * x.y(),
                           0.1 * std::sin(200.0 * x.x()));
  });
  const auto gradP = cellField(g, [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(50.0 * x.x(), -5000.0 + 3000.0 * x.y() * x.y(), 2.0);
  });
  const auto stress = cellField(g, [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(0.01 * x.y(), -0.02 * x.x(), 0.0);
  });
  Exchange serial(g, config);
  serial.exchange(all.view(), {u, gradP, stress});

  const std::size_t nb = s.blocks.size();
  MemoryTransport hub(nb);
  std::vector<std::unique_ptr<BlockExchange>> blocks;
  for (const GridBlock& b : s.blocks) blocks.push_back(std::make_unique<BlockExchange>(g, b, config));
  std::vector<std::exception_ptr> errors(nb);
  std::vector<std::thread> threads;
  for (std::size_t b = 0; b < nb; ++b)
    threads.emplace_back([&, b] {
      try {
        MemoryTransport::Port port(hub, b);
        const auto ownU = ownPart(g, s.blocks[b], u), ownP = ownPart(g, s.blocks[b], gradP),
                   ownS = ownPart(g, s.blocks[b], stress);
        blocks[b]->computeGasFraction(s.particles[b].view(), port);
        blocks[b]->computeForces(s.particles[b].view(), {ownU, ownP, ownS}, port);
      } catch (...) {
        errors[b] = std::current_exception();
      }
    });
  for (auto& t : threads) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);

  Comparison c;
  const double kScale = largest(serial.implicitCoefficient());
  const double sScale = largest(serial.explicitSource());
  const double fScale = largest(serial.particleForce());
  c.serialClamped = serial.clampedCellCount();
  for (std::size_t b = 0; b < nb; ++b) {
    const BlockExchange& e = *blocks[b];
    EXPECT_EQ(e.ownCellCount(), s.blocks[b].rows * g.cells()[0] * g.cells()[2]);
    for (std::size_t o = 0; o < e.ownCellCount(); ++o) {
      const std::size_t cell = globalCell(g, s.blocks[b], o);
      c.gasFraction = std::max(c.gasFraction, relative(e.gasFraction()[o], serial.gasFraction()[cell], 1.0));
      c.solids = std::max(c.solids, relative(e.solidsFraction2D()[o], serial.solidsFraction2D()[cell], 1.0));
      c.implicit = std::max(c.implicit, relative(e.implicitCoefficient()[o], serial.implicitCoefficient()[cell], kScale));
      for (int d = 0; d < 3; ++d)
        c.explicitSource = std::max(c.explicitSource, relative(e.explicitSource()[3 * o + d],
                                                               serial.explicitSource()[3 * cell + d], sScale));
    }
    for (std::size_t k = 0; k < s.index[b].size(); ++k)
      for (int d = 0; d < 3; ++d)
        c.force = std::max(c.force, relative(e.particleForce()[3 * k + d],
                                             serial.particleForce()[3 * s.index[b][k] + d], fScale));
    c.clamped += e.clampedCellCount();
    c.doubles += e.doublesSent();
    c.messages += e.messagesSent();
  }
  return c;
}

void expectRoundOff(const Comparison& c) {
  std::printf("largest difference from the serial exchange: gas fraction %.1e, solids %.1e, implicit %.1e,"
              " explicit %.1e, forces %.1e (relative to the largest of each)\n",
              c.gasFraction, c.solids, c.implicit, c.explicitSource, c.force);
  EXPECT_LT(c.gasFraction, 1e-14);
  EXPECT_LT(c.solids, 1e-14);
  EXPECT_LT(c.implicit, 1e-13);
  EXPECT_LT(c.explicitSource, 1e-13);
  EXPECT_LT(c.force, 1e-13);
  EXPECT_EQ(c.clamped, c.serialClamped);
}

ExchangeConfig configOf(const std::string& porosity, const std::string& averaging,
                        const std::string& interpolation) {
  ExchangeConfig c;
  c.porosity = porosity;
  c.solidsAveraging = averaging;
  c.interpolation = interpolation;
  return c;
}

// A dense 2D bed: 9 x 50 cells of 9.97 mm (the paper's grid), 3000 particles in the lower 30 rows
Particles bed2D(const UniformGrid& g, std::size_t n = 3000, unsigned seed = 5) {
  const UniformGrid lower({g.origin().x(), g.origin().y(), g.origin().z()}, g.spacing(),
                          {g.cells()[0], 30, 1});
  return randomParticles(lower, n, dP, seed);
}

TEST(BlockExchange, TwoAndThreeBlocksOf2DGridEqualTheSerialExchange) {
  const UniformGrid g = testing::paperGrid();
  const Particles p = bed2D(g);
  for (const auto& cuts : std::vector<std::vector<std::size_t>>{{0, 25}, {0, 11, 23}, {0, 7, 8, 20}})
    for (const auto& averaging : averagingSchemes().names())
      for (const auto& interpolation : averagingSchemes().names()) {
        SCOPED_TRACE(averaging + " / " + interpolation + ", " + std::to_string(cuts.size()) + " blocks");
        const Comparison c = compare(g, configOf("A", averaging, interpolation), p, split(g, p, cuts));
        expectRoundOff(c);
      }
}

TEST(BlockExchange, ParticlesPastTheirBlocksCutUpToHalfACellAreCoupledAsSerially) {
  const UniformGrid g = testing::paperGrid();
  const Particles p = bed2D(g);
  for (const auto& averaging : averagingSchemes().names()) {
    SCOPED_TRACE(averaging);
    const Split s = split(g, p, {0, 10, 20}, 0.45);  // up to 0.45 cells past the cuts
    expectRoundOff(compare(g, configOf("B", averaging, "areaWeighted"), p, s));
  }
}

TEST(BlockExchange, SmoothingPaperCouplingAndShearAcrossTheCutsEqualTheSerialExchange) {
  const UniformGrid g = testing::paperGrid();
  const Particles p = bed2D(g);
  for (double length : {2.0 * dP, 6.0 * dP, 12.0 * dP}) {  // 1, 2 and 6 steps across rows
    ExchangeConfig config = configOf("A", "areaWeighted", "areaWeighted");
    config.smoothing = "diffusion";
    config.smoothingLength = length;
    config.coupling = "paper";
    config.shearForce = true;
    const std::size_t halo = BlockExchange::haloRows(g, config);
    SCOPED_TRACE("L = " + std::to_string(length) + " m, halo " + std::to_string(halo) + " rows");
    EXPECT_GT(halo, 1u);
    expectRoundOff(compare(g, config, p, split(g, p, {0, 16, 33}, 0.3)));
  }
}

TEST(BlockExchange, ThreeBlocksOfA3DColumnEqualTheSerialExchange) {
  const double h = 4.0 * dP;  // the 3D column's kind of grid: cells of 4 d_p, two across the depth
  const UniformGrid g({0, 0, 0}, {h, h, 0.004}, {12, 30, 2});
  const Particles p = randomParticles(g, 4000, dP, 9);
  for (double length : {0.0, 6.0 * dP}) {
    ExchangeConfig config = configOf("3D", "areaWeighted", "areaWeighted");
    if (length > 0) {
      config.smoothing = "diffusion";
      config.smoothingLength = length;
    }
    SCOPED_TRACE("L = " + std::to_string(length));
    expectRoundOff(compare(g, config, p, split(g, p, {0, 10, 20}, 0.4)));
  }
}

TEST(BlockExchange, SendsPerCellOfTheHaloNeverPerParticle) {
  const UniformGrid g = testing::paperGrid();
  const std::size_t nx = g.cells()[0];
  const ExchangeConfig config = configOf("A", "centreCounting", "areaWeighted");
  // per cut and direction, each of the halo's nx cells: solids (2 values: area, volume), gas (U,
  // grad P, eps: 7), drag reaction (4); one halo row without smoothing; two cuts, both ways
  const std::size_t expected = 2 * 2 * nx * 1 * (2 + 7 + 4);
  for (std::size_t n : {100u, 3000u}) {
    const Particles p = bed2D(g, n);
    const Comparison c = compare(g, config, p, split(g, p, {0, 15, 30}));
    EXPECT_EQ(c.doubles, expected) << n << " particles";
    EXPECT_EQ(c.messages, 2u * 2u * 3u);  // two cuts, both ways, three items per step
  }
}

TEST(BlockExchange, OneBlockIsTheSerialExchangeBitForBit) {
  const UniformGrid g = testing::paperGrid();
  const Particles p = bed2D(g);
  const Comparison c = compare(g, configOf("A", "areaWeighted", "areaWeighted"), p, split(g, p, {0}));
  EXPECT_EQ(c.gasFraction, 0.0);
  EXPECT_EQ(c.implicit, 0.0);
  EXPECT_EQ(c.explicitSource, 0.0);
  EXPECT_EQ(c.force, 0.0);
  EXPECT_EQ(c.messages, 0u);
}

TEST(BlockExchange, RefusesAParticleBeyondHalfACellPastItsBlockAndTooThinABlock) {
  const UniformGrid g = testing::paperGrid();
  const ExchangeConfig config = configOf("A", "centreCounting", "areaWeighted");
  BlockExchange lower(g, {0, 25}, config);
  Particles p;
  p.add({0.04, 25.6 * g.spacing().y(), 0.0}, {0, 0, 0}, dP);  // 0.6 cells past the cut at row 25
  struct NoTransport final : HaloTransport {
    void exchange(const HaloMessages&, HaloMessages&) override {}
  } none;
  testing::expectInputError([&] { lower.computeGasFraction(p.view(), none); },
                            {"particle 0", "more than half a cell beyond", "[0, 25)", "migrate"});
  ExchangeConfig smoothed = config;
  smoothed.smoothing = "diffusion";
  smoothed.smoothingLength = 12.0 * dP;  // 7 diffusion steps across rows: a halo of 8
  const std::size_t halo = BlockExchange::haloRows(g, smoothed);
  EXPECT_EQ(halo, 1u + std::size_t(std::ceil(2.0 * std::pow(12.0 * dP / g.spacing().y(), 2))));
  testing::expectInputError([&] { BlockExchange(g, {20, 5}, smoothed); },
                            {"rows of the block [20, 25)", "5", "halo of " + std::to_string(halo) + " rows"});
  testing::expectInputError([&] { BlockExchange(g, {45, 6}, config); }, {"block rows", "[45, 51)"});
}

}  // namespace
}  // namespace lecosim::coupler
