// The coupling's defining property, cell by cell: what the gas receives against what the particles
// receive. "conservative": equal and opposite; "paper": each particle's reaction times
// (1 - eps_3D) / (1 - eps_2D) of its cell (docs/coupler.md section 9), both computed here.
#include "test_support.hpp"

namespace lecosim::coupler {
namespace {

using testing::cellField;
using testing::exchangeConfig;
using testing::swirlVelocity;
using testing::Particles;
using testing::randomParticles;

constexpr double dP = 1.545e-3;

ExchangeConfig with(const std::string& coupling, const std::string& porosity,
                    const std::string& solidsAveraging, const std::string& interpolation) {
  ExchangeConfig c = exchangeConfig(porosity, solidsAveraging, interpolation);
  c.coupling = coupling;
  return c;
}

// the cell holding a point, by hand
std::size_t cellOf(const UniformGrid& g, const Eigen::Vector3d& x) {
  std::size_t ijk[3] = {0, 0, 0};
  for (int d = 0; d < g.dimension(); ++d)
    ijk[d] = std::min<std::size_t>(std::size_t((x[d] - g.origin()[d]) / g.spacing()[d]),
                                   g.cells()[d] - 1);
  return g.cellIndex(ijk[0], ijk[1], ijk[2]);
}

// The momentum the gas at U receives in cell c, V_c (E_c - K_c U_c) [N], from the exchange.
Eigen::Vector3d gasReceives(const Exchange& e, const std::vector<double>& u, std::size_t c) {
  const double vC = e.grid().cellVolume();
  Eigen::Vector3d out;
  for (int d = 0; d < 3; ++d)
    out[d] = vC * (e.explicitSource()[3 * c + d] - e.implicitCoefficient()[c] * u[3 * c + d]);
  return out;
}

TEST(Coupling, PaperGasReceivesItsShareOfTheParticlesDragCellByCell) {
  // 2D paper grid, centre counting both ways: the drag reaction of particle i, K_i (v_i - U_c),
  // goes to its own cell c whole. The share there, (1 - eps_3D) / s_c with s_c the disc-area
  // fraction counted here: eq. (17) (A, C) or (19) (B) give nu k sqrt(s_c); "3D" counts sphere
  // volumes in the cell's depth dz, sum V / (dx dy dz) = (2/3) s_c d_p / dz.
  const UniformGrid g = testing::paperGrid();
  const Particles p = randomParticles(g, 3000, dP, 21);
  const auto u = swirlVelocity(g);
  const auto zero = std::vector<double>(3 * g.cellCount(), 0.0);
  std::vector<double> count(g.cellCount(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) count[cellOf(g, p.x(i))] += 1.0;
  const double k = 2.0 / std::sqrt(M_PI * std::sqrt(3.0));
  for (const auto& [porosity, nu] :
       {std::pair<std::string, double>{"A", 1.0}, {"B", 0.89}, {"C", 1.0}, {"3D", 1.0}}) {
    Exchange conservative(g, with("conservative", porosity, "centreCounting", "centreCounting"));
    Exchange paper(g, with("paper", porosity, "centreCounting", "centreCounting"));
    for (Exchange* e : {&conservative, &paper}) e->exchange(p.view(), {u, zero, {}});
    std::vector<Eigen::Vector3d> particles(g.cellCount(), Eigen::Vector3d::Zero());
    double scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::size_t c = cellOf(g, p.x(i));
      const Eigen::Vector3d uc(u[3 * c], u[3 * c + 1], u[3 * c + 2]);
      const Eigen::Vector3d drag = paper.particleDragCoefficient()[i] * (uc - p.v(i));
      particles[c] += drag;
      scale += drag.norm();
      EXPECT_EQ(paper.particleForce()[3 * i], conservative.particleForce()[3 * i]);  // unchanged
    }
    for (std::size_t c = 0; c < g.cellCount(); ++c) {
      const double s = count[c] * discArea(dP) / g.cellArea();
      const double share = s == 0.0           ? 0.0
                           : porosity == "3D" ? 2.0 / 3.0 * dP / g.spacing().z()
                                              : nu * k * std::sqrt(s);  // eqs. 17, 19
      for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(gasReceives(conservative, u, c)[d], -particles[c][d], 1e-13 * scale);
        EXPECT_NEAR(gasReceives(paper, u, c)[d], -share * particles[c][d], 1e-13 * scale)
            << porosity << " cell " << c << " s " << s;
      }
    }
  }
}

TEST(Coupling, PaperShareComesFromEachParticlesOwnCellWithAreaWeighting) {
  // Area weighting both ways (and for the solids): particle i's reaction w_ic K_i (v_i - U_c)
  // spreads over its four cells, scaled by the share of the cell holding its centre, with that
  // cell's solids fraction and gas fraction as the exchange reports them; summed here cell by cell.
  const UniformGrid g = testing::paperGrid();
  const Particles p = randomParticles(g, 3000, dP, 22);
  const auto u = swirlVelocity(g);
  const auto zero = std::vector<double>(3 * g.cellCount(), 0.0);
  for (const char* porosity : {"A", "B", "XuYu"}) {
    Exchange e(g, with("paper", porosity, "areaWeighted", "areaWeighted"));
    e.exchange(p.view(), {u, zero, {}});
    std::vector<Eigen::Vector3d> expected(g.cellCount(), Eigen::Vector3d::Zero());
    double scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::size_t own = cellOf(g, p.x(i));
      const double share = (1.0 - e.gasFraction()[own]) / e.solidsFraction2D()[own];
      Stencil w;
      AreaWeighting().weights(g, p.position.data() + 3 * i, w);
      for (int k = 0; k < w.size; ++k) {
        const std::size_t c = w.cell[k];
        const Eigen::Vector3d uc(u[3 * c], u[3 * c + 1], u[3 * c + 2]);
        const Eigen::Vector3d reaction =
            w.weight[k] * share * e.particleDragCoefficient()[i] * (p.v(i) - uc);
        expected[c] += reaction;
        scale += reaction.norm();
      }
    }
    for (std::size_t c = 0; c < g.cellCount(); ++c)
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(gasReceives(e, u, c)[d], expected[c][d], 1e-13 * scale) << porosity << " " << c;
  }
}

TEST(Coupling, PaperIsConservativeForTheTrueVolumeFractionIn3D) {
  // "3D" on a 3D grid: the gas sees the solids there are (the counted fraction is their volume
  // fraction); the share is 1 (to round-off): the gas receives minus the particles' drag
  const UniformGrid g({0, 0, 0}, {0.006, 0.006, 0.004}, {8, 12, 2});
  const Particles p = randomParticles(g, 2000, dP, 23);
  const auto u = swirlVelocity(g);
  const auto zero = std::vector<double>(3 * g.cellCount(), 0.0);
  Exchange a(g, with("conservative", "3D", "areaWeighted", "areaWeighted"));
  Exchange b(g, with("paper", "3D", "areaWeighted", "areaWeighted"));
  a.exchange(p.view(), {u, zero, {}});
  b.exchange(p.view(), {u, zero, {}});
  for (std::size_t c = 0; c < g.cellCount(); ++c) {
    EXPECT_NEAR(b.implicitCoefficient()[c], a.implicitCoefficient()[c],
                1e-13 * a.implicitCoefficient()[c]);
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(b.explicitSource()[3 * c + d], a.explicitSource()[3 * c + d],
                  1e-13 * a.implicitCoefficient()[c]);
  }
}

TEST(Coupling, SelectedByNameAndEchoed) {
  EXPECT_EQ(couplings().names(), (std::vector<std::string>{"conservative", "paper"}));
  EXPECT_TRUE(couplings().create("conservative")->conservative());
  EXPECT_FALSE(couplings().create("paper")->conservative());
  EXPECT_DOUBLE_EQ(couplings().create("paper")->gasShare(0.475, 0.72), 0.525 / 0.72);
  ExchangeConfig c;
  EXPECT_EQ(c.coupling, "conservative");  // the default
  c.coupling = "paper";
  EXPECT_NE(c.describe().find("coupling = paper"), std::string::npos) << c.describe();
}

}  // namespace
}  // namespace lecosim::coupler
