#include "lecosim/coupler/averaging.hpp"

#include <algorithm>
#include <cmath>

namespace lecosim::coupler {
void CentreCounting::weights(const UniformGrid& grid, const double* x, Stencil& out) const {
  assert(grid.contains(x));
  std::size_t ijk[3] = {0, 0, 0};
  for (int d = 0; d < grid.dimension(); ++d)
    ijk[d] = static_cast<std::size_t>(
        std::clamp(std::floor(grid.cellCoordinate(x, d)), 0.0, double(grid.cells()[d] - 1)));
  out.size = 1;
  out.cell[0] = grid.cellIndex(ijk[0], ijk[1], ijk[2]);
  out.weight[0] = 1.0;
}

void AreaWeighting::weights(const UniformGrid& grid, const double* x, Stencil& out) const {
  assert(grid.contains(x));
  const int dims = grid.dimension();
  std::size_t lower[3] = {0, 0, 0}, upper[3] = {0, 0, 0};
  double fraction[3] = {0.0, 0.0, 0.0};  // weight of the upper neighbour per direction
  for (int d = 0; d < dims; ++d) {
    const double s = grid.cellCoordinate(x, d) - 0.5;  // coordinate relative to cell centres
    const double below = std::floor(s);
    fraction[d] = s - below;
    const double last = double(grid.cells()[d] - 1);
    lower[d] = static_cast<std::size_t>(std::clamp(below, 0.0, last));
    upper[d] = static_cast<std::size_t>(std::clamp(below + 1.0, 0.0, last));
  }
  out.size = 1 << dims;
  for (int corner = 0; corner < out.size; ++corner) {
    std::size_t ijk[3] = {0, 0, 0};
    double w = 1.0;
    for (int d = 0; d < dims; ++d) {
      const bool up = (corner >> d) & 1;
      ijk[d] = up ? upper[d] : lower[d];
      w *= up ? fraction[d] : 1.0 - fraction[d];
    }
    out.cell[corner] = grid.cellIndex(ijk[0], ijk[1], ijk[2]);
    out.weight[corner] = w;
  }
}

Registry<AveragingScheme> averagingSchemes(const std::string& keyword) {
  Registry<AveragingScheme> table("averaging scheme", keyword);
  table.add("areaWeighted", factoryOf<AreaWeighting, AveragingScheme>());
  table.add("centreCounting", factoryOf<CentreCounting, AveragingScheme>());
  return table;
}

}  // namespace lecosim::coupler
