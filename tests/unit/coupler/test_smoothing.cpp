// The smoothing of the solids and of the momentum exchange (issue 16 item 5): conservation to
// round-off, nothing through a wall, a uniform field stays uniform, the second moment the length
// promises, the symmetry that keeps the exchange momentum-conserving.
#include <numeric>

#include "test_support.hpp"

namespace lecosim::coupler {
namespace {

using testing::cellField;
using testing::exchangeConfig;
using testing::swirlVelocity;
using testing::Particles;
using testing::randomParticles;

constexpr double dP = 1.545e-3;

ExchangeConfig smoothed(const std::string& porosity, const std::string& solidsAveraging,
                        double length) {
  ExchangeConfig c = exchangeConfig(porosity, solidsAveraging);
  c.smoothing = "diffusion";
  c.smoothingLength = length;
  return c;
}

std::vector<double> zeros(const UniformGrid& g) { return std::vector<double>(3 * g.cellCount()); }

// the 3D column's kind of grid: 4 d_p cells, two across the depth
UniformGrid thinColumn() {
  const double h = 4.0 * dP;
  return UniformGrid({0, 0, 0}, {h, h, 0.004}, {12, 30, 2});
}

// sum_c (solids volume of cell c) from the exchange's solids fraction
double solidsVolume(const Exchange& e) {
  const UniformGrid& g = e.grid();
  double sum = 0.0;
  for (double s : e.solidsFraction2D()) sum += s * (g.is2D() ? g.cellArea() : g.cellVolume());
  return sum;
}

TEST(Smoothing, ConservesSolidsVolumeAndMomentumExchangeForRandomParticles) {
  const UniformGrid flat = testing::paperGrid();
  const UniformGrid column = thinColumn();
  for (const UniformGrid* g : {&flat, &column})
    for (const auto& averaging : averagingSchemes().names())
      for (double length : {1.0 * dP, 2.5 * dP, 6.0 * dP}) {
        const Particles p = randomParticles(*g, 3000, dP, 11);
        const ExchangeConfig config = smoothed(g->is2D() ? "A" : "3D", averaging, length);
        Exchange e(*g, config);
        const auto u = swirlVelocity(*g);
        e.exchange(p.view(), {u, zeros(*g), {}});
        const std::string label = averaging + " L = " + std::to_string(length / dP) + " d_p";
        // solids: disc areas (2D) or sphere volumes (3D) of the particles, by hand
        const double expected = double(p.size()) * (g->is2D() ? discArea(dP) : sphereVolume(dP));
        EXPECT_NEAR(solidsVolume(e), expected, 1e-13 * expected) << label;
        // momentum exchange: sum_c V_c K_c = sum_i K_i and sum_c V_c E_c = sum_i K_i v_i
        double totalK = 0.0, sumK = 0.0;
        Eigen::Vector3d totalE = Eigen::Vector3d::Zero(), sumKv = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < p.size(); ++i) {
          sumK += e.particleDragCoefficient()[i];
          sumKv += e.particleDragCoefficient()[i] * p.v(i);
        }
        for (std::size_t c = 0; c < g->cellCount(); ++c) {
          totalK += g->cellVolume() * e.implicitCoefficient()[c];
          for (int d = 0; d < 3; ++d) totalE[d] += g->cellVolume() * e.explicitSource()[3 * c + d];
        }
        EXPECT_NEAR(totalK, sumK, 1e-13 * sumK) << label;
        double scale = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i)
          scale += e.particleDragCoefficient()[i] * p.v(i).norm();
        for (int d = 0; d < 3; ++d) EXPECT_NEAR(totalE[d], sumKv[d], 1e-13 * scale) << label;
        // and the gas at U receives exactly minus the drag (no pressure gradient: F_i is drag)
        Eigen::Vector3d drag = Eigen::Vector3d::Zero();
        double forces = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
          const Eigen::Map<const Eigen::Vector3d> f(e.particleForce().data() + 3 * i);
          drag += f;
          forces += f.norm();
        }
        const Eigen::Vector3d gas = e.totalMomentumSource(u);
        for (int d = 0; d < 3; ++d) EXPECT_NEAR(gas[d], -drag[d], 1e-13 * forces) << label;
        for (double eps : e.gasFraction()) {
          EXPECT_GE(eps, config.minGasFraction);
          EXPECT_LE(eps, config.maxGasFraction);
        }
      }
}

TEST(Smoothing, IsSymmetricWhatKeepsTheExchangeMomentumConserving) {
  // <S f, g> = <f, S g> for arbitrary f, g: the gas velocity interpolated from S U meets the
  // sources smoothed by S. 3D grid with spacings of different sizes and one direction of 1 cell.
  for (const UniformGrid& g :
       {UniformGrid({0, 0, 0}, {0.004, 0.003, 0.005}, {7, 9, 4}),
        UniformGrid({0, 0, 0}, {0.004, 0.004, 0.008}, {10, 8, 1}, 3), testing::paperGrid()}) {
    const DiffusionSmoothing s(0.006);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<double> f(g.cellCount()), h(g.cellCount());
    for (auto& v : f) v = unit(rng);
    for (auto& v : h) v = unit(rng);
    std::vector<double> sf = f, sh = h;
    s.smooth(g, sf.data(), 1);
    s.smooth(g, sh.data(), 1);
    const double left = std::inner_product(sf.begin(), sf.end(), h.begin(), 0.0);
    const double right = std::inner_product(f.begin(), f.end(), sh.begin(), 0.0);
    EXPECT_NEAR(left, right, 1e-13 * double(g.cellCount()));
    EXPECT_NE(sf, f);  // it did smooth
  }
}

TEST(Smoothing, ParticleNextToAWallPutsNoSolidsOutsideTheDomain) {
  // A particle in the wall cell (x = 0 face, centre counting: all its volume in that cell). The
  // zero-flux wall reflects: the smoothed field equals the field of the same particle on a grid
  // extended far beyond the wall, folded back at the wall face (cell -1 onto 0, -2 onto 1, ...),
  // and the total in the grid is the particle's volume.
  const double h = 4.0 * dP, L = 2.5 * h;  // 13 steps per direction, reaching 13 cells
  const std::size_t n = 40, extra = 20;
  const UniformGrid grid({0, 0, 0}, {h, h, h}, {n, n, 1}, 3);
  const UniformGrid wide({-double(extra) * h, 0, 0}, {h, h, h}, {n + extra, n, 1}, 3);
  Particles p;
  p.add({0.3 * h, 20.5 * h, 0.5 * h}, Eigen::Vector3d::Zero(), dP);
  Exchange e(grid, smoothed("3D", "centreCounting", L));
  Exchange free(wide, smoothed("3D", "centreCounting", L));
  e.computeGasFraction(p.view());
  free.computeGasFraction(p.view());
  EXPECT_NEAR(solidsVolume(e), sphereVolume(dP), 1e-14 * sphereVolume(dP));
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n / 2; ++i) {
      const double folded = free.solidsFraction2D()[wide.cellIndex(extra + i, j, 0)] +
                            free.solidsFraction2D()[wide.cellIndex(extra - 1 - i, j, 0)];
      EXPECT_NEAR(e.solidsFraction2D()[grid.cellIndex(i, j, 0)], folded, 1e-15)
          << "cell " << i << ", " << j;
    }
}

TEST(Smoothing, UniformParticleFieldGivesAUniformGasFractionAwayFromWalls) {
  // One particle per cell at the same offset (0.3, 0.2, 0.35) of a cell from its centre: the
  // cloud-in-cell weights give every cell away from the walls one particle volume (the walls fold
  // the parts outside back, so the wall cells differ); the smoothing keeps it uniform beyond its
  // reach of one cell per step.
  // With centre counting every cell holds one particle: uniform everywhere, walls included.
  const double h = 4.0 * dP;
  const UniformGrid g({0, 0, 0}, {h, h, h}, {16, 20, 12});
  Particles p;
  for (std::size_t c = 0; c < g.cellCount(); ++c)
    p.add(g.cellCentre(c) + Eigen::Vector3d(0.3, 0.2, 0.35) * h, Eigen::Vector3d::Zero(), dP);
  const double expected = 1.0 - sphereVolume(dP) / g.cellVolume();
  const double L = 1.2 * h;  // 3 steps per direction
  const DiffusionSmoothing diffusion(L);
  for (const auto& averaging : averagingSchemes().names()) {
    Exchange e(g, smoothed("3D", averaging, L));
    e.computeGasFraction(p.view());
    const bool everywhere = averaging == "centreCounting";
    std::size_t checked = 0;
    for (std::size_t c = 0; c < g.cellCount(); ++c) {
      const UniformGrid::Index ijk = g.cellIjk(c);
      bool inside = true;
      for (int d = 0; d < 3; ++d) {
        const std::size_t reach = std::size_t(diffusion.passes(g, d).count) + 1;
        inside = inside && ijk[d] >= reach && ijk[d] + reach < g.cells()[d];
      }
      if (!(everywhere || inside)) continue;
      EXPECT_NEAR(e.gasFraction()[c], expected, 1e-14) << averaging << " cell " << c;
      ++checked;
    }
    EXPECT_GT(checked, 0u) << averaging;
  }
}

// Mean and second moment about x0, per direction, of a per-cell field on g.
struct Moments {
  Eigen::Vector3d mean, variance;
};
Moments momentsOf(const UniformGrid& g, const std::vector<double>& field, std::size_t stride,
                  const Eigen::Vector3d& x0) {
  double total = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero(), second = Eigen::Vector3d::Zero();
  for (std::size_t c = 0; c < g.cellCount(); ++c) {
    const double f = field[stride * c];
    const Eigen::Vector3d r = g.cellCentre(c) - x0;
    total += f;
    first += f * r;
    second += f * r.cwiseProduct(r);
  }
  return {x0 + first / total, second / total};
}

TEST(Smoothing, OneParticleSpreadsToTheSecondMomentTheLengthPromises) {
  // One particle in the middle of a big grid, cloud-in-cell weights: its deposit has the second
  // moment f (1 - f) h^2 per direction about the particle (weights 1 - f and f at the centres on
  // either side, f its fractional offset); the smoothing adds L^2 exactly (the steps' kernels
  // [r, 1 - 2r, r] add 2 r h^2 each), keeps the mean at the particle, and reaches no wall here.
  // The same for the solids (gas fraction) and for the momentum exchange.
  const double h = 4.0 * dP;
  const UniformGrid g({0, 0, 0}, {h, 1.5 * h, h}, {41, 31, 41});
  const Eigen::Vector3d x = g.cellCentre(g.cellIndex(20, 15, 20)) +
                            Eigen::Vector3d(0.13, -0.31, 0.42).cwiseProduct(g.spacing());
  Particles p;
  p.add(x, {0.2, -0.1, 0.3}, dP);
  const auto u =
      cellField(g, [](const Eigen::Vector3d&) { return Eigen::Vector3d(0.5, 1.0, 0.0); });
  for (double L : {0.4 * h, 1.0 * h, 2.3 * h}) {
    ExchangeConfig config = smoothed("3D", "areaWeighted", L);
    config.pressureGradientForce = false;
    Exchange e(g, config);
    e.exchange(p.view(), {u, {}, {}});
    for (const auto* field : {&e.solidsFraction2D(), &e.implicitCoefficient()}) {
      const Moments m = momentsOf(g, *field, 1, x);
      for (int d = 0; d < 3; ++d) {
        const double f =
            g.cellCoordinate(x.data(), d) - 0.5 - std::floor(g.cellCoordinate(x.data(), d) - 0.5);
        const double h2 = g.spacing()[d] * g.spacing()[d];
        EXPECT_NEAR(m.mean[d], x[d], 1e-12 * g.spacing()[d]) << "L/h " << L / h << " d " << d;
        EXPECT_NEAR(m.variance[d], f * (1.0 - f) * h2 + L * L, 1e-12 * h2)
            << "L/h " << L / h << " d " << d;
      }
    }
  }
}

TEST(Smoothing, TwoDimensionalGridAndOneCellDirectionsAreLeftAlone) {
  // In 2D only x-y are smoothed; a 3D grid one cell deep (the thin column with one gas cell across
  // its depth) smooths exactly as the 2D grid of the same cells does, and its one-cell direction
  // keeps every particle's volume in its column of cells.
  const double h = 4.0 * dP;
  const UniformGrid flat({0, 0, 0}, {h, h, 0.008}, {12, 30, 1}, 2);
  const UniformGrid deep({0, 0, 0}, {h, h, 0.008}, {12, 30, 1}, 3);
  Particles p = randomParticles(deep, 1500, dP, 5);
  for (const auto& averaging : averagingSchemes().names()) {
    Exchange e2(flat, smoothed("3D", averaging, 2.0 * dP));
    Exchange e3(deep, smoothed("3D", averaging, 2.0 * dP));
    e2.exchange(p.view(), {swirlVelocity(flat), zeros(flat), {}});
    e3.exchange(p.view(), {swirlVelocity(deep), zeros(deep), {}});
    for (std::size_t c = 0; c < flat.cellCount(); ++c) {
      EXPECT_NEAR(e2.gasFraction()[c], e3.gasFraction()[c], 1e-14) << averaging;
      EXPECT_NEAR(e2.implicitCoefficient()[c], e3.implicitCoefficient()[c],
                  1e-13 * e2.implicitCoefficient()[c])
          << averaging;
    }
  }
  const DiffusionSmoothing s(2.0 * dP);
  EXPECT_EQ(s.passes(flat, 2).count, 0);
  EXPECT_EQ(s.passes(deep, 2).count, 0);
  EXPECT_GT(s.passes(deep, 0).count, 0);
}

TEST(Smoothing, NoneAndZeroLengthChangeNothing) {
  const UniformGrid g = thinColumn();
  const Particles p = randomParticles(g, 800, dP, 2);
  const auto u = swirlVelocity(g), gradP = zeros(g);
  const GasFieldsView gas{u, gradP, {}};
  ExchangeConfig plain;
  plain.porosity = "3D";
  plain.solidsAveraging = "areaWeighted";
  Exchange reference(g, plain);
  reference.exchange(p.view(), gas);
  for (const auto& [name, length] :
       {std::pair<std::string, double>{"none", 0.004}, {"diffusion", 0.0}}) {
    ExchangeConfig c = plain;
    c.smoothing = name;
    c.smoothingLength = length;
    Exchange e(g, c);
    e.exchange(p.view(), gas);
    EXPECT_EQ(e.gasFraction(), reference.gasFraction()) << name;
    EXPECT_EQ(e.particleForce(), reference.particleForce()) << name;
    EXPECT_EQ(e.explicitSource(), reference.explicitSource()) << name;
  }
}

}  // namespace
}  // namespace lecosim::coupler
