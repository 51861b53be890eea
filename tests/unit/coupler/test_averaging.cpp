// Weights: partition of unity, positivity, centre counting, bilinear exactness for linear fields.
#include "test_support.hpp"

namespace lecosim::coupler {
namespace {

struct Case {
  const char* name;
  UniformGrid grid;
};

std::vector<Case> grids() {
  return {{"2D", UniformGrid({0.0, 0.0, 0.0}, {0.01, 0.02, 0.002}, {7, 5, 1})},
          {"3D", UniformGrid({-0.1, 0.2, 0.3}, {0.03, 0.01, 0.02}, {4, 6, 3})}};
}

std::vector<Eigen::Vector3d> samplePoints(const UniformGrid& g, std::size_t n, double margin) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d x;
    for (int d = 0; d < 3; ++d) {
      const double lo = g.origin()[d] + margin * g.spacing()[d],
                   hi = g.upper()[d] - margin * g.spacing()[d];
      x[d] = lo + unit(rng) * (hi - lo);
    }
    points.push_back(x);
  }
  // interior cell faces, edges and corners (inside the hull of the cell centres)
  for (int a = 1; a <= 2; ++a)
    for (int b = 1; b <= 2; ++b)
      points.push_back(g.origin() + g.spacing().cwiseProduct(Eigen::Vector3d(a, b, 1.0)));
  if (margin == 0.0) {  // the domain's corners
    points.push_back(g.origin());
    points.push_back(g.upper());
  }
  return points;
}

TEST(Averaging, PartitionOfUnityAndPositivity) {
  for (const auto& c : grids())
    for (const auto& name : averagingSchemes().names()) {
      const auto scheme = averagingSchemes().create(name);
      Stencil s;
      for (const auto& x : samplePoints(c.grid, 500, 0.0)) {
        if (!c.grid.contains(x.data())) continue;
        scheme->weights(c.grid, x.data(), s);
        double sum = 0.0;
        for (int k = 0; k < s.size; ++k) {
          EXPECT_GE(s.weight[k], 0.0);
          EXPECT_LT(s.cell[k], c.grid.cellCount());
          sum += s.weight[k];
        }
        EXPECT_NEAR(sum, 1.0, 1e-14) << c.name << " " << name;
      }
    }
}

TEST(Averaging, CentreCountingPicksTheContainingCell) {
  const UniformGrid g({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {3, 2, 1});
  const CentreCounting scheme;
  Stencil s;
  const auto cellOf = [&](double x, double y) {
    const double p[3] = {x, y, 0.0};
    scheme.weights(g, p, s);
    EXPECT_EQ(s.size, 1);
    return s.cell[0];
  };
  EXPECT_EQ(cellOf(0.5, 0.5), g.cellIndex(0, 0, 0));
  EXPECT_EQ(cellOf(2.5, 1.5), g.cellIndex(2, 1, 0));
  EXPECT_EQ(cellOf(1.0, 0.2), g.cellIndex(1, 0, 0));  // a face belongs to the upper cell
  EXPECT_EQ(cellOf(3.0, 2.0), g.cellIndex(2, 1, 0));  // the domain's far corner to the last cell
  EXPECT_EQ(cellOf(0.0, 0.0), g.cellIndex(0, 0, 0));
}

TEST(Averaging, AreaWeightingIsExactForLinearFieldsBetweenCellCentres) {
  for (const auto& c : grids()) {
    const Eigen::Vector3d gradient(3.0, -2.0, c.grid.is2D() ? 0.0 : 5.0);
    const auto f = [&](const Eigen::Vector3d& x) { return 1.5 + gradient.dot(x); };
    const AreaWeighting scheme;
    Stencil s;
    for (const auto& x : samplePoints(c.grid, 500, 0.5)) {  // inside the hull of the centres
      scheme.weights(c.grid, x.data(), s);
      double value = 0.0;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int k = 0; k < s.size; ++k) {
        value += s.weight[k] * f(c.grid.cellCentre(s.cell[k]));
        centroid += s.weight[k] * c.grid.cellCentre(s.cell[k]);
      }
      EXPECT_NEAR(value, f(x), 1e-12) << c.name;
      for (int d = 0; d < c.grid.dimension(); ++d) EXPECT_NEAR(centroid[d], x[d], 1e-14);
    }
  }
}

TEST(Averaging, AreaWeightingOverlapAreasByHand) {
  // square of one cell centred at x overlaps the 4 cells around with areas (1-fx)(1-fy) ...
  const UniformGrid g({0.0, 0.0, 0.0}, {1.0, 2.0, 1.0}, {4, 4, 1});
  const double x[3] = {1.8, 3.0, 0.0};  // fx = 1.8 - 1.5 = 0.3 from centre 1.5; fy = (3 - 3)/2 = 0
  Stencil s;
  AreaWeighting().weights(g, x, s);
  std::vector<double> byCell(g.cellCount(), 0.0);
  for (int k = 0; k < s.size; ++k) byCell[s.cell[k]] += s.weight[k];
  EXPECT_NEAR(byCell[g.cellIndex(1, 1, 0)], 0.7, 1e-15);
  EXPECT_NEAR(byCell[g.cellIndex(2, 1, 0)], 0.3, 1e-15);
  EXPECT_NEAR(byCell[g.cellIndex(1, 2, 0)], 0.0, 1e-15);
}

TEST(Averaging, AreaWeightingIsZeroGradientWithinHalfACellOfAWall) {
  const UniformGrid g({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {3, 3, 1});
  Stencil s;
  const double nearWall[3] = {0.2, 1.5, 0.0};  // left of the first centre in x
  AreaWeighting().weights(g, nearWall, s);
  std::vector<double> byCell(g.cellCount(), 0.0);
  for (int k = 0; k < s.size; ++k) byCell[s.cell[k]] += s.weight[k];
  EXPECT_NEAR(byCell[g.cellIndex(0, 1, 0)], 1.0, 1e-15);  // all of it folded onto the wall cell
  const double corner[3] = {3.0, 3.0, 0.0};
  AreaWeighting().weights(g, corner, s);
  for (int k = 0; k < s.size; ++k) EXPECT_EQ(s.cell[k], g.cellIndex(2, 2, 0));
}

}  // namespace
}  // namespace lecosim::coupler
