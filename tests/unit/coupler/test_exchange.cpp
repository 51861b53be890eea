// The exchange: volume and momentum conservation, eq. (1) on single particles, the
// implicit/explicit split, the clamp, and adversarial inputs that must never yield NaN or Inf.
#include "test_support.hpp"

namespace lecosim::coupler {
namespace {

using testing::allFinite;
using testing::cellField;
using testing::exchangeConfig;
using testing::swirlVelocity;
using testing::Particles;
using testing::randomParticles;

constexpr double dP = 1.545e-3;

std::vector<double> uniform(const UniformGrid& g, const Eigen::Vector3d& value) {
  return cellField(g, [&](const Eigen::Vector3d&) { return value; });
}

void expectAllOutputsFinite(const Exchange& e) {
  EXPECT_TRUE(allFinite(e.solidsFraction2D()));
  EXPECT_TRUE(allFinite(e.gasFraction()));
  EXPECT_TRUE(allFinite(e.particleForce()));
  EXPECT_TRUE(allFinite(e.particleDragCoefficient()));
  EXPECT_TRUE(allFinite(e.implicitCoefficient()));
  EXPECT_TRUE(allFinite(e.explicitSource()));
  for (double eps : e.gasFraction()) {
    EXPECT_GE(eps, e.config().minGasFraction);
    EXPECT_LE(eps, e.config().maxGasFraction);
  }
}

TEST(Exchange, DistributedSolidsVolumeEqualsParticleVolume) {
  const UniformGrid flat = testing::paperGrid();
  const UniformGrid cube({0, 0, 0}, {0.01, 0.01, 0.01}, {5, 4, 3});
  for (const auto& averaging : averagingSchemes().names()) {
    Particles p = randomParticles(flat, 3000, dP);
    p.add(flat.origin(), {0, 0, 0}, dP);  // domain corners and a cell face
    p.add(flat.upper(), {0, 0, 0}, dP);
    p.add({flat.spacing().x(), 0.3, 0.0}, {0, 0, 0}, dP);
    Exchange e(flat, exchangeConfig("A", averaging));
    e.computeGasFraction(p.view());
    double counted = 0.0;
    for (double s : e.solidsFraction2D()) counted += s * flat.cellArea();
    EXPECT_NEAR(counted, double(p.size()) * discArea(dP), 1e-12 * counted) << averaging;

    const Particles q = randomParticles(cube, 2000, 1e-3);
    Exchange e3(cube, exchangeConfig("3D", averaging));
    e3.computeGasFraction(q.view());
    double volume = 0.0;
    for (double s : e3.solidsFraction2D()) volume += s * cube.cellVolume();
    EXPECT_NEAR(volume, 2000.0 * sphereVolume(1e-3), 1e-12 * volume) << averaging;
  }
}

TEST(Exchange, GasFractionIsTheStrategyOfTheCountedSolidsClamped) {
  const UniformGrid g = testing::paperGrid();
  const Particles p = randomParticles(g, 4000, dP, 3);
  for (const auto& name : porosityStrategies().names()) {
    ExchangeConfig config = exchangeConfig(name, "centreCounting");
    Exchange e(g, config);
    e.computeGasFraction(p.view());
    std::vector<double> count(g.cellCount(), 0.0);  // particles per cell, counted here
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto x = p.x(i);
      const auto cx = std::min<std::size_t>(std::size_t(x.x() / g.spacing().x()), 8);
      const auto cy = std::min<std::size_t>(std::size_t(x.y() / g.spacing().y()), 49);
      count[g.cellIndex(cx, cy, 0)] += 1.0;
    }
    std::size_t clamped = 0;
    for (std::size_t c = 0; c < g.cellCount(); ++c) {
      const double s = count[c] * discArea(dP) / g.cellArea();
      const double v = count[c] * sphereVolume(dP);
      EXPECT_NEAR(e.solidsFraction2D()[c], s, 1e-12);
      double eps = 0.0;
      if (name == "A" || name == "C") eps = 1.0 - hoomansPrefactor * std::pow(s, 1.5);
      if (name == "B") eps = 1.0 - 0.89 * hoomansPrefactor * std::pow(s, 1.5);
      if (name == "XuYu") eps = 1.0 - v / (g.cellArea() * dP);
      if (name == "3D") eps = 1.0 - v / g.cellVolume();
      const double expected = std::clamp(eps, config.minGasFraction, config.maxGasFraction);
      clamped += expected != eps;
      EXPECT_NEAR(e.gasFraction()[c], expected, 1e-12) << name << " cell " << c;
    }
    EXPECT_EQ(e.clampedCellCount(), clamped) << name;
  }
}

TEST(Exchange, ThreeDimensionalGasFractionIsTheSphereVolumeFraction) {
  const UniformGrid g({0.0, 0.0, 0.0}, {0.004, 0.005, 0.006}, {5, 4, 3});
  const Particles p = randomParticles(g, 900, 1e-3, 9);
  ExchangeConfig config = exchangeConfig("3D", "centreCounting");
  Exchange e(g, config);
  e.computeGasFraction(p.view());
  std::vector<double> count(g.cellCount(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::size_t ijk[3];
    for (int d = 0; d < 3; ++d)
      ijk[d] = std::min<std::size_t>(std::size_t(p.x(i)[d] / g.spacing()[d]), g.cells()[d] - 1);
    count[g.cellIndex(ijk[0], ijk[1], ijk[2])] += 1.0;
  }
  for (std::size_t c = 0; c < g.cellCount(); ++c) {
    const double solids = count[c] * sphereVolume(1e-3) / g.cellVolume();
    EXPECT_NEAR(e.solidsFraction2D()[c], solids, 1e-12);
    EXPECT_NEAR(e.gasFraction()[c], std::max(1.0 - solids, config.minGasFraction), 1e-12);
  }
}

TEST(Exchange, MomentumGivenToTheGasIsMinusTheDragOnTheParticles) {
  const UniformGrid flat = testing::paperGrid();
  const UniformGrid cube({0, 0, 0}, {0.01, 0.01, 0.01}, {6, 5, 4});
  for (const auto& drag : dragLaws().names())
    for (const auto& interpolation : averagingSchemes().names())
      for (const UniformGrid* g : {&flat, &cube}) {
        Particles p = randomParticles(*g, 2500, 1.2e-3, 5);
        ExchangeConfig config = exchangeConfig(g->is2D() ? "A" : "3D", "areaWeighted", interpolation);
        config.dragLaw = drag;
        Exchange e(*g, config);
        const auto u = swirlVelocity(*g);
        const auto zero = uniform(*g, Eigen::Vector3d::Zero());
        e.exchange(p.view(), {u, zero, {}});
        Eigen::Vector3d particles = Eigen::Vector3d::Zero(), gas = Eigen::Vector3d::Zero();
        double scale = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i)
          for (int d = 0; d < 3; ++d) {
            particles[d] += e.particleForce()[3 * i + d];
            scale += std::abs(e.particleForce()[3 * i + d]);
          }
        for (std::size_t c = 0; c < g->cellCount(); ++c)  // sum_c V_c (E_c - K_c U_c), by hand
          for (int d = 0; d < 3; ++d)
            gas[d] += g->cellVolume() *
                      (e.explicitSource()[3 * c + d] - e.implicitCoefficient()[c] * u[3 * c + d]);
        for (int d = 0; d < 3; ++d) {
          EXPECT_NEAR(gas[d], -particles[d], 1e-13 * scale) << drag << " " << interpolation;
          EXPECT_NEAR(e.totalMomentumSource(u)[d], gas[d], 1e-13 * scale);
        }
        expectAllOutputsFinite(e);
      }
}

TEST(Exchange, SingleParticleForceIsEq1) {
  // one particle at a cell centre: the area weights are 1 on that cell, so every interpolated value
  // is the cell's, and the force can be written down from eqs. (1), (4)-(6), (17).
  const UniformGrid g({0.0, 0.0, 0.0}, {0.0078125, 0.0078125, 0.001953125}, {8, 40, 1});  // dyadic:
  const std::size_t cell = g.cellIndex(4, 10, 0);  // the centre's cell coordinates are exact
  const Eigen::Vector3d x = g.cellCentre(cell), v(0.1, -0.3, 0.0), ug(0.4, 1.2, 0.0),
                        gradP(0.0, -6000.0, 0.0);
  Particles p;
  p.add({x.x(), x.y(), 0.0}, v, dP, 1150.0);
  ExchangeConfig config;  // defaults: WenYu, A, centre counting, area-weighted interpolation
  Exchange e(g, config);
  e.exchange(p.view(), {uniform(g, ug), uniform(g, gradP), {}});

  const double s2D = discArea(dP) / g.cellArea();
  const double epsG = 1.0 - 2.0 / std::sqrt(M_PI * std::sqrt(3.0)) * std::pow(s2D, 1.5);  // eq. 17
  EXPECT_NEAR(e.gasFraction()[cell], epsG, 1e-14);
  const double slip = (ug - v).norm(), re = dP * 1.28 * slip / 1.7e-5;               // eq. 6
  const double cd = 24.0 / (re * epsG) * (1.0 + 0.15 * std::pow(epsG * re, 0.687));  // eq. 5
  const double beta =
      0.75 * cd * epsG * (1.0 - epsG) * 1.28 * slip / dP * std::pow(epsG, -2.65);  // eq. 4
  const double vP = M_PI / 6.0 * dP * dP * dP;
  const Eigen::Vector3d expected = beta * vP / (1.0 - epsG) * (ug - v) - vP * gradP;  // eq. 1
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(e.particleForce()[d], expected[d], 1e-10 * expected.norm());
  const double K = beta * vP / (1.0 - epsG);
  EXPECT_NEAR(e.particleDragCoefficient()[0], K, 1e-12 * K);
  // the gas: K / V_c implicit, K v / V_c explicit, in that cell only
  const double vC = g.cellVolume();
  for (std::size_t c = 0; c < g.cellCount(); ++c) {
    EXPECT_NEAR(e.implicitCoefficient()[c], c == cell ? K / vC : 0.0, 1e-12 * K / vC);
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(e.explicitSource()[3 * c + d], c == cell ? K * v[d] / vC : 0.0, 1e-12 * K / vC);
  }
  EXPECT_NEAR(e.dragRelaxationTime(), 1150.0 * vP / K, 1e-12 * 1150.0 * vP / K);
}

TEST(Exchange, ZeroSlipLeavesOnlyThePressureGradientForce) {
  const UniformGrid g = testing::paperGrid();
  Particles p = randomParticles(g, 200, dP);
  const Eigen::Vector3d u(0.5, 0.9, 0.0), gradP(10.0, -8000.0, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d) p.velocity[3 * i + d] = u[d];
  Exchange e(g, ExchangeConfig{});
  e.exchange(p.view(), {uniform(g, u), uniform(g, gradP), {}});
  const double vP = sphereVolume(dP);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(e.particleForce()[3 * i + d], -vP * gradP[d], 1e-12 * vP * 8000.0);
  EXPECT_NEAR(e.totalMomentumSource(uniform(g, u)).norm(), 0.0, 1e-15);
}

TEST(Exchange, ForcesSeeTheParticlesWhereComputeForcesIsGivenThem) {
  // computeForces reuses computeGasFraction's weights only for a particle that has not moved. Each
  // particle is moved by 0.37 cell in x between the two calls and given the gas velocity of a
  // field linear in x at its new place: bilinear interpolation is exact there, so the slip and
  // the drag vanish at the new place, and would be K b 0.37 dx at the old one.
  const UniformGrid g = testing::paperGrid();
  const double dx = g.spacing().x(), b = 40.0;  // du_y/dx [1/s]
  const auto gas = cellField(g, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(0.0, 0.2 + b * x.x(), 0.0); });
  Particles before, after;
  for (int i = 0; i < 60; ++i) {
    const double x = (1.0 + 0.1 * (i % 50)) * dx, y = (2.0 + 0.7 * i) * g.spacing().y();
    const double moved = x + 0.37 * dx;
    before.add({x, y, 0.0}, Eigen::Vector3d::Zero(), dP);
    after.add({moved, y, 0.0}, {0.0, 0.2 + b * moved, 0.0}, dP);
  }
  Exchange e(g, exchangeConfig("A", "areaWeighted"));  // one scheme both ways: the weights are shared
  e.computeGasFraction(before.view());
  e.computeForces(after.view(), {gas, uniform(g, Eigen::Vector3d::Zero()), {}});
  for (std::size_t i = 0; i < after.size(); ++i) {
    const double stale = e.particleDragCoefficient()[i] * b * 0.37 * dx;
    EXPECT_LT(Eigen::Map<const Eigen::Vector3d>(e.particleForce().data() + 3 * i).norm(), 1e-9 * stale) << i;
  }
  // and a particle moved out of the grid in between is still refused
  after.position[1] = g.upper().y() + dx;
  EXPECT_THROW(e.computeForces(after.view(), {gas, uniform(g, Eigen::Vector3d::Zero()), {}}), InputError);
}

TEST(Exchange, ShearForceOnlyWhenSwitchedOn) {
  const UniformGrid g = testing::paperGrid();
  const Particles p = randomParticles(g, 50, dP);
  const auto u = swirlVelocity(g), gp = uniform(g, {0, -5000, 0}), tau = uniform(g, {3.0, 4.0, 0.0});
  ExchangeConfig config;
  Exchange off(g, config);
  off.exchange(p.view(), {u, gp, tau});
  config.shearForce = true;
  Exchange on(g, config);
  on.exchange(p.view(), {u, gp, tau});
  const double vP = sphereVolume(dP);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(on.particleForce()[3 * i] - off.particleForce()[3 * i], 3.0 * vP, 1e-15);
    EXPECT_NEAR(on.particleForce()[3 * i + 1] - off.particleForce()[3 * i + 1], 4.0 * vP, 1e-15);
  }
}

TEST(Exchange, WithoutPressureGradientForceOnlyDragIsLeft) {
  // pressureGradientForce off: eq. (1) without - V_p grad P. One particle at a cell centre (weights
  // 1 on that cell), the drag written down from eqs. (4)-(6) and (17); no pressure gradient given.
  const UniformGrid g({0.0, 0.0, 0.0}, {0.0078125, 0.0078125, 0.001953125}, {8, 40, 1});
  const std::size_t cell = g.cellIndex(3, 21, 0);
  const Eigen::Vector3d x = g.cellCentre(cell), v(-0.2, 0.5, 0.0), ug(0.3, 1.4, 0.0);
  Particles p;
  p.add({x.x(), x.y(), 0.0}, v, dP, 1150.0);
  ExchangeConfig config;
  config.pressureGradientForce = false;
  Exchange e(g, config);
  e.exchange(p.view(), {uniform(g, ug), {}, {}});

  const double s2D = discArea(dP) / g.cellArea();
  const double epsG = 1.0 - 2.0 / std::sqrt(M_PI * std::sqrt(3.0)) * std::pow(s2D, 1.5);  // eq. 17
  const double slip = (ug - v).norm(), re = dP * 1.28 * slip / 1.7e-5;               // eq. 6
  const double cd = 24.0 / (re * epsG) * (1.0 + 0.15 * std::pow(epsG * re, 0.687));  // eq. 5
  const double beta =
      0.75 * cd * epsG * (1.0 - epsG) * 1.28 * slip / dP * std::pow(epsG, -2.65);  // eq. 4
  const double vP = M_PI / 6.0 * dP * dP * dP;
  const Eigen::Vector3d drag = beta * vP / (1.0 - epsG) * (ug - v);  // eq. 1, drag only
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(e.particleForce()[d], drag[d], 1e-10 * drag.norm());
}

TEST(Exchange, PressureGradientForceIsExactlyMinusVGradP) {
  // many particles: switching the term on adds - V_p grad P to each force and leaves the drag, its
  // coefficient and the gas momentum source (which never holds the pressure gradient) unchanged
  const UniformGrid g = testing::paperGrid();
  const Particles p = randomParticles(g, 300, dP);
  const Eigen::Vector3d gradP(40.0, -7000.0, 0.0);
  const auto u = swirlVelocity(g), gp = uniform(g, gradP);
  ExchangeConfig config;
  config.pressureGradientForce = false;
  Exchange off(g, config);
  off.exchange(p.view(), {u, {}, {}});
  Exchange on(g, ExchangeConfig{});  // the default: on, as the paper
  on.exchange(p.view(), {u, gp, {}});
  const double vP = sphereVolume(dP);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(on.particleDragCoefficient()[i], off.particleDragCoefficient()[i]);
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(on.particleForce()[3 * i + d] - off.particleForce()[3 * i + d], -vP * gradP[d],
                  1e-12 * vP * gradP.norm());
  }
  EXPECT_EQ(on.implicitCoefficient(), off.implicitCoefficient());
  EXPECT_EQ(on.explicitSource(), off.explicitSource());
}

TEST(Exchange, RadiiGiveTheSameAsDiameters) {
  const UniformGrid g = testing::paperGrid();
  const Particles p = randomParticles(g, 300, dP);
  const std::vector<double> radii(p.size(), dP / 2.0);
  const auto u = swirlVelocity(g), gp = uniform(g, {0, -5000, 0});
  Exchange a(g, ExchangeConfig{}), b(g, ExchangeConfig{});
  a.exchange(p.view(), {u, gp, {}});
  b.exchange({p.position, p.velocity, {}, radii, {}}, {u, gp, {}});
  EXPECT_EQ(a.particleForce(), b.particleForce());
  EXPECT_EQ(a.gasFraction(), b.gasFraction());
  EXPECT_EQ(b.dragRelaxationTime(), infinity);  // no densities given
}

TEST(Exchange, EmptyGridAndNoParticles) {
  const UniformGrid g = testing::paperGrid();
  Exchange e(g, ExchangeConfig{});
  const Particles none;
  e.exchange(none.view(), {swirlVelocity(g), uniform(g, {0, -1e4, 0}), {}});
  for (double eps : e.gasFraction()) EXPECT_EQ(eps, 1.0);
  for (double s : e.solidsFraction2D()) EXPECT_EQ(s, 0.0);
  EXPECT_TRUE(e.particleForce().empty());
  EXPECT_EQ(e.clampedCellCount(), 0u);
  expectAllOutputsFinite(e);
}

TEST(Exchange, CrowdedCellIsClampedAndCounted) {
  const UniformGrid g = testing::paperGrid();
  Particles p;
  const Eigen::Vector3d centre = g.cellCentre(g.cellIndex(2, 3, 0));
  for (int n = 0; n < 200; ++n)
    p.add({centre.x(), centre.y(), 0.0}, {0, 0, 0}, dP);  // 6 x the cell area
  for (const auto& porosity : porosityStrategies().names()) {
    Exchange e(g, exchangeConfig(porosity, "centreCounting"));
    e.exchange(p.view(), {swirlVelocity(g), uniform(g, {0, -5000, 0}), {}});
    EXPECT_EQ(e.gasFraction()[g.cellIndex(2, 3, 0)], e.config().minGasFraction) << porosity;
    EXPECT_EQ(e.clampedCellCount(), 1u) << porosity;
    expectAllOutputsFinite(e);
  }
}

TEST(Exchange, AdversarialParticlesNeverGiveNaNOrInf) {
  const UniformGrid g = testing::paperGrid();
  Particles p;
  const Eigen::Vector3d lo = g.origin(), hi = g.upper(), h = g.spacing();
  for (const Eigen::Vector3d& x :
       {Eigen::Vector3d(lo.x(), lo.y(), 0), Eigen::Vector3d(hi.x(), hi.y(), 0),
        Eigen::Vector3d(hi.x(), lo.y(), 0), Eigen::Vector3d(lo.x(), hi.y(), 0),
        Eigen::Vector3d(3 * h.x(), 7 * h.y(), 0), Eigen::Vector3d(3 * h.x(), 0.02, 0),
        Eigen::Vector3d(0.5 * h.x(), 0.5 * h.y(), 0)}) {
    p.add(x, {0, 0, 0}, dP);         // at rest
    p.add(x, {1e6, -1e6, 0}, dP);    // absurdly fast
    p.add(x, {1e-300, 0, 0}, 1e-9);  // tiny and nearly at rest
    p.add(x, {0, 0, 0}, h.x());      // as large as a cell
  }
  for (const auto& drag : dragLaws().names())
    for (const auto& porosity : porosityStrategies().names())
      for (const auto& averaging : averagingSchemes().names()) {
        ExchangeConfig config = exchangeConfig(porosity, averaging, averaging);
        config.dragLaw = drag;
        Exchange e(g, config);
        for (const auto& u : {uniform(g, Eigen::Vector3d::Zero()), swirlVelocity(g)}) {
          e.exchange(p.view(), {u, uniform(g, Eigen::Vector3d::Zero()), {}});
          expectAllOutputsFinite(e);
        }
      }
}

TEST(Exchange, BuffersAreReusedAcrossCalls) {
  const UniformGrid g = testing::paperGrid();
  const Particles p = randomParticles(g, 1000, dP);
  Exchange e(g, ExchangeConfig{});
  const auto u = swirlVelocity(g), gp = uniform(g, {0, -5000, 0});
  e.exchange(p.view(), {u, gp, {}});
  const std::vector<double> first = e.particleForce();
  const double* buffer = e.particleForce().data();
  e.exchange(p.view(), {u, gp, {}});
  EXPECT_EQ(e.particleForce().data(), buffer);
  EXPECT_EQ(e.particleForce(), first);  // deterministic, nothing accumulates across calls
}

TEST(Exchange, CustomModelsCanBeInjected) {
  const UniformGrid g = testing::paperGrid();
  struct NoDrag final : DragLaw {
    double betaOverSolidsFraction(const DragInput&) const override { return 0.0; }
  };
  ExchangeModels models = ExchangeModels::fromConfig(ExchangeConfig{});
  models.drag = std::make_unique<NoDrag>();
  Exchange e(g, ExchangeConfig{}, std::move(models));
  const Particles p = randomParticles(g, 10, dP);
  e.exchange(p.view(), {swirlVelocity(g), uniform(g, {0, 0, 0}), {}});
  for (double f : e.particleForce()) EXPECT_EQ(f, 0.0);
}

TEST(Exchange, InjectedSchemesUnderOneNameAreNotTakenForOne) {
  // Injected models: the config's names only label messages. Centre counting for the solids and
  // area weighting for the interpolation, both labelled "areaWeighted", must give what the same
  // two schemes give when selected by their own names (no weights shared between them).
  const UniformGrid g = testing::paperGrid();
  const Particles p = randomParticles(g, 200, dP);
  const auto u = swirlVelocity(g), gradP = uniform(g, {0, -5000, 0});
  const GasFieldsView gas{u, gradP, {}};
  Exchange named(g, exchangeConfig("A", "centreCounting", "areaWeighted"));
  named.exchange(p.view(), gas);
  ExchangeConfig labels = exchangeConfig("A", "areaWeighted", "areaWeighted");
  ExchangeModels models = ExchangeModels::fromConfig(labels);
  models.solidsAveraging = std::make_unique<CentreCounting>();
  Exchange injected(g, labels, std::move(models));
  injected.exchange(p.view(), gas);
  EXPECT_EQ(injected.gasFraction(), named.gasFraction());
  EXPECT_EQ(injected.particleForce(), named.particleForce());
}

TEST(Exchange, DescribeEchoesEveryParameter) {
  ExchangeConfig config;
  config.gasDensity = 1.2;
  const std::string text = config.describe();
  for (const char* part :
       {"dragLaw = WenYu", "porosity = A", "solidsAveraging = centreCounting",
        "interpolation = areaWeighted", "gasDensity = 1.2 [kg/m^3]", "default 1.28", "gasViscosity",
        "minGasFraction", "maxGasFraction", "nu = 0.89", "depth", "shearForce = off",
        "pressureGradientForce = on"})
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
}

}  // namespace
}  // namespace lecosim::coupler
