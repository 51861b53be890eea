// Inputs that must be refused, each with the message it must be refused with (CTest label
// bad-input): the message names the keyword, the value given and what is allowed.
#include "test_support.hpp"

namespace lecosim::coupler {
namespace {

using testing::expectInputError;
using testing::Particles;

constexpr double dP = 1.545e-3;

std::vector<double> zeros(const UniformGrid& g) {
  return std::vector<double>(3 * g.cellCount(), 0.0);
}

TEST(BadInput, UnknownModelNamesListTheValidOnes) {
  const UniformGrid g = testing::paperGrid();
  ExchangeConfig c;
  c.dragLaw = "Stokes";
  expectInputError([&] { Exchange(g, c); }, {"dragLaw", "'Stokes'", "drag law", "Gidaspow, WenYu"});
  c = ExchangeConfig{};
  c.porosity = "D";
  expectInputError([&] { Exchange(g, c); },
                   {"porosity", "'D'", "porosity strategy", "3D, A, B, C, XuYu"});
  c = ExchangeConfig{};
  c.solidsAveraging = "nearest";
  expectInputError([&] { Exchange(g, c); },
                   {"solidsAveraging", "'nearest'", "areaWeighted, centreCounting"});
  c = ExchangeConfig{};
  c.interpolation = "bilinear";
  expectInputError([&] { Exchange(g, c); },
                   {"interpolation", "'bilinear'", "areaWeighted, centreCounting"});
  c = ExchangeConfig{};
  c.smoothing = "gauss";
  expectInputError([&] { Exchange(g, c); }, {"smoothing", "'gauss'", "diffusion, none"});
  c = ExchangeConfig{};
  c.coupling = "Paper";
  expectInputError([&] { Exchange(g, c); }, {"coupling", "'Paper'", "conservative, paper"});
}

TEST(BadInput, SmoothingLengthNegativeOrBeyondFourCells) {
  const UniformGrid g = testing::paperGrid();  // 9.97 mm cells
  ExchangeConfig c;
  c.smoothing = "diffusion";
  c.smoothingLength = -1e-3;
  expectInputError([&] { Exchange(g, c); }, {"smoothingLength", "-0.001", "[0, inf)"});
  c.smoothingLength = std::nan("");
  expectInputError([&] { Exchange(g, c); }, {"smoothingLength", "nan"});
  c.smoothingLength = 0.05;  // 5 cells: 51 steps per direction
  expectInputError([&] { Exchange(g, c); },
                   {"smoothingLength = 0.05", "at most 4 cell spacings", "0.03988", "dx = 0.00997",
                    "51 diffusion steps", "at most 32"});
  c.smoothingLength = 0.0398;  // just within: accepted
  EXPECT_NO_THROW(Exchange(g, c));
}

TEST(BadInput, ParametersOutOfRangeNameKeywordValueAndRange) {
  const UniformGrid g = testing::paperGrid();
  const auto refused = [&](auto set, std::initializer_list<std::string> parts) {
    ExchangeConfig c;
    set(c);
    expectInputError([&] { Exchange(g, c); }, parts);
  };
  refused([](ExchangeConfig& c) { c.gasDensity = -1.0; },
          {"gasDensity", "-1", "kg/m^3", "(0, inf)"});
  refused([](ExchangeConfig& c) { c.gasViscosity = 0.0; }, {"gasViscosity", "= 0", "Pa s"});
  refused([](ExchangeConfig& c) { c.gasViscosity = std::nan(""); }, {"gasViscosity", "nan"});
  refused([](ExchangeConfig& c) { c.minGasFraction = 0.0; }, {"minGasFraction", "(0, 1)"});
  refused([](ExchangeConfig& c) { c.maxGasFraction = 1.5; }, {"maxGasFraction", "1.5", "(0, 1]"});
  refused([](ExchangeConfig& c) { c.minGasFraction = 0.6, c.maxGasFraction = 0.5; },
          {"minGasFraction", "0.6", "maxGasFraction = 0.5"});
  refused([](ExchangeConfig& c) { c.porosityParameters.nu = 0.0; }, {"nu", "= 0"});
  refused([](ExchangeConfig& c) { c.porosityParameters.depth = -1e-3; },
          {"depth", "-0.001", "[0, inf)"});
  expectInputError([] { Hoomans(2.0, Hoomans::Count::fromEq17); }, {"nu", "2"});
  expectInputError([] { XuYu(-1.0); }, {"depth", "-1"});
}

TEST(BadInput, TranslatingStrategyOnA3DGrid) {
  // a 3D grid, also one cell deep (particles in dimension 3: the thin column)
  const UniformGrid cube({0, 0, 0}, {0.01, 0.01, 0.01}, {3, 3, 3});
  const UniformGrid slab({0, 0, 0}, {0.01, 0.01, 0.008}, {3, 3, 1}, 3);
  for (const UniformGrid* g : {&cube, &slab})
    for (const char* name : {"A", "B", "C", "XuYu"}) {
      ExchangeConfig c;
      c.porosity = name;
      expectInputError(
          [&] { Exchange(*g, c); },
          {"porosity", name, "needs particles in dimension 2", "in dimension 3", "'3D'"});
    }
}

TEST(BadInput, BadGrids) {
  expectInputError(
      [] {
        UniformGrid({0, 0, 0}, {0.01, 0.01, 0.01}, {0, 3, 1});
      },
      {"grid nx", "0", ">= 1"});
  expectInputError(
      [] {
        UniformGrid({0, 0, 0}, {0.01, -0.01, 0.01}, {3, 3, 1});
      },
      {"grid dy", "-0.01", "m"});
  expectInputError(
      [] {
        UniformGrid({0, infinity, 0}, {0.01, 0.01, 0.01}, {3, 3, 1});
      },
      {"grid origin y", "inf"});
  expectInputError(
      [] {
        UniformGrid::fromBox({0, 0, 0}, {1, 0, 1}, {3, 3, 1});
      },
      {"grid upper y", "0"});
}

TEST(BadInput, AnyOtherMeshIsRefusedNamingTheFirstMismatchingCell) {
  const UniformGrid g({0, 0, 0}, {1.0, 1.0, 1.0}, {3, 2, 2});
  std::vector<double> yFastest;  // the same cells numbered with y fastest
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 2; ++j) yFastest.insert(yFastest.end(), {i + 0.5, j + 0.5, k + 0.5});
  expectInputError([&] { g.checkCellCentres(yFastest); },
                   {"mesh cell 1", "(0.5, 1.5, 0.5)", "(1.5, 0.5, 0.5)", "blockMesh"});
  std::vector<double> graded;  // a graded mesh: the last cell is stretched
  for (std::size_t c = 0; c < g.cellCount(); ++c) {
    const Eigen::Vector3d x = g.cellCentre(c);
    graded.insert(graded.end(), {x.x() == 2.5 ? 2.7 : x.x(), x.y(), x.z()});
  }
  expectInputError([&] { g.checkCellCentres(graded); }, {"mesh cell 2", "2.7"});
  expectInputError([&] { g.checkCellCentres(std::vector<double>(30, 0.0)); },
                   {"number of cell-centre coordinates", "30", "3 * 12"});
}

TEST(BadInput, ParticleDomainMismatch) {
  const UniformGrid g = testing::paperGrid();
  expectInputError(
      [&] {
        g.checkDomain({0, 0, 0}, {0.09, 0.4985, 0});
      },
      {"upper x", "0.09", "0.0897"});
  expectInputError([&] { g.checkDomain({-0.001, 0, 0}, g.upper()); }, {"lower x", "-0.001"});
}

TEST(BadInput, ParticleOutsideTheGridIsNamed) {
  const UniformGrid g = testing::paperGrid();
  Exchange e(g, ExchangeConfig{});
  Particles p;
  p.add({0.01, 0.01, 0}, {0, 0, 0}, dP);
  p.add({0.02, 0.6, 0}, {0, 0, 0}, dP);
  expectInputError([&] { e.computeGasFraction(p.view()); },
                   {"particle 1", "(0.02, 0.6, 0)", "outside"});
  p.position[4] = std::nan("");
  expectInputError([&] { e.computeGasFraction(p.view()); }, {"particle 1", "nan", "outside"});
}

TEST(BadInput, BadDiametersAndArraySizes) {
  const UniformGrid g = testing::paperGrid();
  Exchange e(g, ExchangeConfig{});
  Particles p;
  p.add({0.01, 0.01, 0}, {0, 0, 0}, 0.0);
  expectInputError([&] { e.computeGasFraction(p.view()); },
                   {"diameter of particle 0", "= 0", "(0, 0.00997]"});
  p.diameter[0] = 0.02;  // larger than a cell
  expectInputError([&] { e.computeGasFraction(p.view()); }, {"diameter of particle 0", "0.02"});
  p.diameter[0] = dP;
  const std::vector<double> radii{dP / 2};
  expectInputError(
      [&] {
        e.computeGasFraction({p.position, p.velocity, p.diameter, radii, {}});
      },
      {"diameter and radius", "both"});
  expectInputError(
      [&] {
        e.computeGasFraction({p.position, p.velocity, {}, {}, {}});
      },
      {"diameter values", "= 0", "must be 1"});
  const std::vector<double> twoVelocities(6, 0.0);
  expectInputError(
      [&] {
        e.computeGasFraction({p.position, twoVelocities, p.diameter, {}, {}});
      },
      {"velocity values", "6", "must be 3"});
  const std::vector<double> badPositions(4, 0.0);
  expectInputError(
      [&] {
        e.computeGasFraction({badPositions, p.velocity, p.diameter, {}, {}});
      },
      {"position values", "4"});
}

TEST(BadInput, BadGasFieldsAndCallOrder) {
  const UniformGrid g = testing::paperGrid();
  Exchange e(g, ExchangeConfig{});
  Particles p;
  p.add({0.01, 0.01, 0}, {0, 0, 0}, dP);
  const auto u = zeros(g);
  expectInputError(
      [&] {
        e.computeForces(p.view(), {u, u, {}});
      },
      {"computeGasFraction must be called before"});
  e.computeGasFraction(p.view());
  const std::vector<double> short_(3, 0.0);
  expectInputError(
      [&] {
        e.computeForces(p.view(), {short_, u, {}});
      },
      {"gas velocity values", "= 3", "3 * 450"});
  auto nan = zeros(g);
  nan[3 * 17 + 1] = std::nan("");
  expectInputError(
      [&] {
        e.computeForces(p.view(), {u, nan, {}});
      },
      {"pressure gradient of cell 17, component 1", "nan", "finite"});
  p.add({0.02, 0.02, 0}, {0, 0, 0}, dP);
  expectInputError(
      [&] {
        e.computeForces(p.view(), {u, u, {}});
      },
      {"number of particles", "2", "computeGasFraction, 1"});
  ExchangeConfig shear;
  shear.shearForce = true;
  Exchange s(g, shear);
  s.computeGasFraction(p.view());
  expectInputError(
      [&] {
        s.computeForces(p.view(), {u, u, {}});
      },
      {"stress divergence (shearForce on)", "= 0"});
}

TEST(BadInput, OverflowingVelocityIsNamedNotPropagated) {
  const UniformGrid g = testing::paperGrid();
  Exchange e(g, ExchangeConfig{});
  Particles p;
  p.add({0.01, 0.01, 0}, {0, 0, 0}, dP);
  p.add({0.02, 0.02, 0}, {1e200, 0, 0}, dP);
  e.computeGasFraction(p.view());
  const auto u = zeros(g);
  expectInputError(
      [&] {
        e.computeForces(p.view(), {u, u, {}});
      },
      {"particle 1", "1e+200", "not finite"});
  p.velocity[3] = std::nan("");
  expectInputError([&] { e.computeForces(p.view(), {u, u, {}}); }, {"particle 1", "nan"});
}

TEST(BadInput, BadBeds) {
  BedSpec bed;
  bed.solidsFraction3D = 0.8;  // denser than FCC
  expectInputError([&] { hoomansParticleCount2D(bed); }, {"bed solidsFraction3D", "0.8", "0.74"});
  bed = BedSpec{};
  bed.width = 0.0;
  expectInputError([&] { idealPackingParticleCount2D(bed); }, {"bed width", "= 0"});
}

}  // namespace
}  // namespace lecosim::coupler
