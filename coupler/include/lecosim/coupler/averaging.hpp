// lecosim::coupler - weights that tie a particle to the gas cells: particle -> cell averaging of
// the solids, cell -> particle interpolation of the gas fields, and (with the interpolation's
// weights) particle -> cell distribution of the momentum source.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "lecosim/coupler/grid.hpp"
#include "lecosim/coupler/registry.hpp"

namespace lecosim::coupler {

/// The cells a particle is tied to and their weights: sum of weights = 1, each weight >= 0.
/// A cell may appear more than once (next to a wall); sums over the entries are what count.
struct Stencil {
  static constexpr int capacity = 8;  // 2 x 2 x 2 cells
  std::array<std::size_t, capacity> cell{};
  std::array<double, capacity> weight{};
  int size = 0;
};

/// The stencils of a batch of up to `capacity` particles, entry by entry: particle b is tied to
/// cell[k][b] with weight[k][b] for k < size (the same number for every particle of the batch; a
/// particle with fewer entries has the rest with weight 0 on one of its cells). What the
/// exchange's loops read, a particle's k-th entries side by side for vector loads and stores.
struct StencilBatch {
  static constexpr std::size_t capacity = 64;
  int size = 0;
  alignas(32) std::uint32_t cell[Stencil::capacity][capacity];  // grids have < 2^31 cells
  alignas(32) double weight[Stencil::capacity][capacity];
  /// Particle b's stencil (for tests and messages).
  Stencil stencil(std::size_t b) const;
};

/// How a particle at x is spread over the cells. x must lie in the grid (UniformGrid::contains).
class AveragingScheme {
 public:
  virtual ~AveragingScheme() = default;
  virtual void weights(const UniformGrid& grid, const double* x, Stencil& out) const = 0;
  /// The stencils of `count` <= StencilBatch::capacity particles at `positions` (3 per
  /// particle): weights() of each. A scheme may override it with a loop that gives the same
  /// stencils in one call.
  virtual void batchWeights(const UniformGrid& grid, const double* positions, std::size_t count,
                            StencilBatch& out) const;
};

/// "centreCounting": the whole particle belongs to the cell containing its centre (the paper's
/// count of particles per cell, section 4). Interpolating with it gives the cell value (piecewise
/// constant). A centre on a face between two cells belongs to the upper cell, on the grid's upper
/// boundary to the last cell.
class CentreCounting final : public AveragingScheme {
 public:
  void weights(const UniformGrid& grid, const double* x, Stencil& out) const override;
  void batchWeights(const UniformGrid& grid, const double* positions, std::size_t count,
                    StencilBatch& out) const override;
};

/// "areaWeighted": cloud-in-cell. The particle's weight is spread over the cells its cell-sized
/// square (cube in 3D) overlaps, in proportion to the overlapping areas (volumes). As interpolation
/// this is the area-weighted averaging of the paper's Fig. 1 applied to the cell centres, where
/// the gas solver holds its fields (Fig. 1 weights staggered-grid corner values), i.e. bilinear
/// (trilinear) interpolation between the four (eight) surrounding cell centres: exact for linear
/// fields between the first and last cell centres. Within half a cell of a wall the part of the
/// square outside the grid is folded back onto the wall cell (index clamped): the interpolated
/// value is then the wall cell's value in the normal direction (zero-gradient), weights stay >= 0
/// and the distributed solids volume and momentum are conserved.
class AreaWeighting final : public AveragingScheme {
 public:
  void weights(const UniformGrid& grid, const double* x, Stencil& out) const override;
  void batchWeights(const UniformGrid& grid, const double* positions, std::size_t count,
                    StencilBatch& out) const override;
};

/// Built-in averaging schemes: "areaWeighted", "centreCounting". `keyword` is the configuration key
/// named in the message of an unknown name ("solidsAveraging" or "interpolation").
Registry<AveragingScheme> averagingSchemes(const std::string& keyword = "solidsAveraging");

}  // namespace lecosim::coupler
