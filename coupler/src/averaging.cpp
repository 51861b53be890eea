#include "lecosim/coupler/averaging.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "simd.hpp"

namespace lecosim::coupler {
namespace {

// The grid's numbers a stencil needs, copied out of the grid once per batch: stores into the
// stencils cannot alias them (with the grid itself they might, and each would be reloaded).
struct GridNumbers {
  double origin[3], inverseSpacing[3];
  std::size_t n[3];
  int dimension;
  explicit GridNumbers(const UniformGrid& grid) : dimension(grid.dimension()) {
    for (int d = 0; d < 3; ++d) {
      origin[d] = grid.origin()[d];
      inverseSpacing[d] = 1.0 / grid.spacing()[d];
      n[d] = grid.cells()[d];
    }
  }
  double coordinate(const double* x, int d) const { return (x[d] - origin[d]) * inverseSpacing[d]; }
};

// The cell holding coordinate s (in cell units, 0 <= s <= n for a point in the grid): floor(s)
// as a truncation (s >= 0; std::floor is a library call without SSE4.1), the upper boundary in the
// last cell.
inline std::size_t cellOf(double s, std::size_t n) {
  return std::min(static_cast<std::size_t>(s), n - 1);
}

inline void centreCountingWeights(const GridNumbers& g, const double* x, Stencil& out) {
  std::size_t ijk[3] = {0, 0, 0};
  for (int d = 0; d < g.dimension; ++d) ijk[d] = cellOf(g.coordinate(x, d), g.n[d]);
  out.size = 1;
  out.cell[0] = ijk[0] + g.n[0] * (ijk[1] + g.n[1] * ijk[2]);
  out.weight[0] = 1.0;
}

// Per direction: the cell centres below and above coordinate s (clamped at the walls) and the
// weight of the upper one. floor(s - 1/2) as truncation of s + 1/2 (> 0) minus 1; where rounding
// of s + 1/2 moves it by one, the weight lands just outside [0, 1] and is clamped (a shift of the
// particle by less than 1e-16 cell).
struct Neighbours {
  std::size_t lower, upper;
  double fraction;
};
inline Neighbours neighboursOf(double s, std::size_t n) {
  const long below = static_cast<long>(s + 0.5) - 1, last = static_cast<long>(n) - 1;
  const double fraction = std::max(0.0, std::min(s - 0.5 - double(below), 1.0));  // minsd, maxsd
  return {static_cast<std::size_t>(std::max(below, 0L)),
          static_cast<std::size_t>(std::min(below + 1, last)), fraction};
}

inline void areaWeights(const GridNumbers& g, const double* x, Stencil& out) {
  const Neighbours a = neighboursOf(g.coordinate(x, 0), g.n[0]);
  const Neighbours b = neighboursOf(g.coordinate(x, 1), g.n[1]);
  const std::size_t nx = g.n[0];
  // The paper's 2D bed asks for this twice per particle and step: the four corners written out.
  if (g.dimension == 2) {
    const double fx = a.fraction, fy = b.fraction;
    out.size = 4;
    out.cell[0] = a.lower + nx * b.lower;
    out.cell[1] = a.upper + nx * b.lower;
    out.cell[2] = a.lower + nx * b.upper;
    out.cell[3] = a.upper + nx * b.upper;
    out.weight[0] = (1.0 - fx) * (1.0 - fy);
    out.weight[1] = fx * (1.0 - fy);
    out.weight[2] = (1.0 - fx) * fy;
    out.weight[3] = fx * fy;
    return;
  }
  const Neighbours c = neighboursOf(g.coordinate(x, 2), g.n[2]);
  const std::size_t nxy = nx * g.n[1];
  const std::size_t row[2] = {nx * b.lower, nx * b.upper},
                    plane[2] = {nxy * c.lower, nxy * c.upper};
  const double wx[2] = {1.0 - a.fraction, a.fraction}, wy[2] = {1.0 - b.fraction, b.fraction},
               wz[2] = {1.0 - c.fraction, c.fraction};
  out.size = 8;
  for (int corner = 0; corner < 8; ++corner) {
    const int i = corner & 1, j = (corner >> 1) & 1, k = corner >> 2;
    out.cell[corner] = (i ? a.upper : a.lower) + row[j] + plane[k];
    out.weight[corner] = wx[i] * wy[j] * wz[k];
  }
}

// The batch versions: particle by particle in loops the compiler vectorises (cell indices in
// 32-bit integers: the grid has fewer than 2^31 cells), entry by entry into the StencilBatch.
constexpr std::size_t chunk = StencilBatch::capacity;

LECOSIM_VECTOR_CLONES
void centreStencils(const GridNumbers& g, const double* x, std::size_t count, StencilBatch& out) {
  assert(count <= chunk);
  std::uint32_t index[3][chunk];
  const std::uint32_t nx = std::uint32_t(g.n[0]), nxy = std::uint32_t(g.n[0] * g.n[1]);
  for (int d = 0; d < 3; ++d) {
    const double origin = g.origin[d], inverse = g.inverseSpacing[d];
    const int last = static_cast<int>(g.n[d]) - 1;
    for (std::size_t b = 0; b < count; ++b)
      index[d][b] =
          d < g.dimension
              ? std::uint32_t(std::min(static_cast<int>((x[3 * b + d] - origin) * inverse), last))
              : 0u;
  }
  out.size = 1;
  for (std::size_t b = 0; b < count; ++b) {
    out.cell[0][b] = index[0][b] + nx * index[1][b] + nxy * index[2][b];
    out.weight[0][b] = 1.0;
  }
}

LECOSIM_VECTOR_CLONES
void areaStencils(const GridNumbers& g, const double* x, std::size_t count, StencilBatch& out) {
  assert(count <= chunk);
  std::uint32_t lower[3][chunk], upper[3][chunk];
  double fraction[3][chunk];
  const std::uint32_t step[3] = {1u, std::uint32_t(g.n[0]), std::uint32_t(g.n[0] * g.n[1])};
  for (int d = 0; d < g.dimension; ++d) {
    const double origin = g.origin[d], inverse = g.inverseSpacing[d];
    const int last = static_cast<int>(g.n[d]) - 1;
    for (std::size_t b = 0; b < count; ++b) {
      const double s = (x[3 * b + d] - origin) * inverse;
      const int below = static_cast<int>(s + 0.5) - 1;
      const double f = s - 0.5 - double(below);
      fraction[d][b] = f > 1.0 ? 1.0 : (f < 0.0 ? 0.0 : f);
      lower[d][b] = std::uint32_t(below < 0 ? 0 : below) * step[d];
      upper[d][b] = std::uint32_t(below + 1 > last ? last : below + 1) * step[d];
    }
  }
  // entries i + 2 j (+ 4 k): lower (0) or upper (1) neighbour in x, y (z); weights wx wy (wz)
  for (std::size_t b = 0; b < count; ++b) {
    const double fx = fraction[0][b], fy = fraction[1][b];
    out.weight[0][b] = (1.0 - fx) * (1.0 - fy);
    out.weight[1][b] = fx * (1.0 - fy);
    out.weight[2][b] = (1.0 - fx) * fy;
    out.weight[3][b] = fx * fy;
    out.cell[0][b] = lower[0][b] + lower[1][b];
    out.cell[1][b] = upper[0][b] + lower[1][b];
    out.cell[2][b] = lower[0][b] + upper[1][b];
    out.cell[3][b] = upper[0][b] + upper[1][b];
  }
  if (g.dimension == 2) {
    out.size = 4;
    return;
  }
  out.size = 8;
  for (std::size_t b = 0; b < count; ++b) {
    const double fz = fraction[2][b];
    for (int k = 0; k < 4; ++k) {
      out.weight[k + 4][b] = out.weight[k][b] * fz;
      out.weight[k][b] = out.weight[k][b] * (1.0 - fz);
      out.cell[k + 4][b] = out.cell[k][b] + upper[2][b];
      out.cell[k][b] = out.cell[k][b] + lower[2][b];
    }
  }
}

}  // namespace

Stencil StencilBatch::stencil(std::size_t b) const {
  Stencil s;
  s.size = size;
  for (int k = 0; k < size; ++k) {
    s.cell[k] = cell[k][b];
    s.weight[k] = weight[k][b];
  }
  return s;
}

void AveragingScheme::batchWeights(const UniformGrid& grid, const double* positions,
                                   std::size_t count, StencilBatch& out) const {
  assert(count <= StencilBatch::capacity);
  Stencil one[StencilBatch::capacity];
  int size = 0;
  for (std::size_t b = 0; b < count; ++b) {
    weights(grid, positions + 3 * b, one[b]);
    size = std::max(size, one[b].size);
  }
  out.size = size;
  for (std::size_t b = 0; b < count; ++b)
    for (int k = 0; k < size; ++k) {  // entries beyond a particle's own: weight 0 on its first
      const bool own = k < one[b].size;
      out.cell[k][b] = std::uint32_t(one[b].cell[own ? k : 0]);
      out.weight[k][b] = own ? one[b].weight[k] : 0.0;
    }
}

void CentreCounting::weights(const UniformGrid& grid, const double* x, Stencil& out) const {
  assert(grid.contains(x));
  centreCountingWeights(GridNumbers(grid), x, out);
}

void CentreCounting::batchWeights(const UniformGrid& grid, const double* positions,
                                  std::size_t count, StencilBatch& out) const {
  centreStencils(GridNumbers(grid), positions, count, out);
}

void AreaWeighting::weights(const UniformGrid& grid, const double* x, Stencil& out) const {
  assert(grid.contains(x));
  areaWeights(GridNumbers(grid), x, out);
}

void AreaWeighting::batchWeights(const UniformGrid& grid, const double* positions,
                                 std::size_t count, StencilBatch& out) const {
  areaStencils(GridNumbers(grid), positions, count, out);
}

Registry<AveragingScheme> averagingSchemes(const std::string& keyword) {
  Registry<AveragingScheme> table("averaging scheme", keyword);
  table.add("areaWeighted", factoryOf<AreaWeighting, AveragingScheme>());
  table.add("centreCounting", factoryOf<CentreCounting, AveragingScheme>());
  return table;
}

}  // namespace lecosim::coupler
