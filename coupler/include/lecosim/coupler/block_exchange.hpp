// lecosim::coupler - the exchange on one block of a grid decomposed into slabs of whole rows (one
// rank's cells in a parallel run, issue 18 item 2): its own particles and cells, and a halo.
//
// The whole grid (nx x ny x nz) is cut along y into blocks of whole rows; a block owns the rows
// [firstRow, firstRow + rows) and the particles whose centres the host (LIGGGHTS) gives it, which
// lie in those rows or at most half a cell beyond a cut (a particle drifts past its subdomain until
// the host migrates it). Its Exchange runs on the block's rows plus `haloRows` rows on each side
// that has a neighbour: enough for every stencil of its particles (one row) and for the smoothing's
// reach (docs/coupler.md section 5, one row per diffusion step across rows).
//
// One coupling step, with messages to the neighbours only (HaloTransport, one exchange per item):
//   step 1 (computeGasFraction)
//     a. the own particles' solids into own and halo cells;
//     b. the halo cells' sums to the neighbour owning them, which adds them to its cells;
//     c. with a smoothing: the complete sums of the own cells within haloRows of a cut to the
//        neighbour, as its halo;
//     d. smoothing, porosity strategy, clamp on the block: the own cells' gas fraction.
//   step 3 (computeForces)
//     a. the gas (velocity, pressure gradient, stress divergence as configured, gas fraction, the
//        coupling's share) of the own cells within haloRows of a cut to the neighbour, as its halo;
//     b. the forces on the own particles, their drag reaction into own and halo cells;
//     c, d. as 1 b, c, for the reaction sums;
//     e. smoothing, sources per unit volume: the own cells' sources.
// No per-particle array leaves the block; its memory is that of its particles and of its own and
// halo cells. Each own cell's sums are the serial exchange's up to the order of the terms: the
// results equal the serial exchange's to round-off (tests/unit/coupler/test_block_exchange.cpp).
//
// Cells of the block are numbered as the whole grid numbers them, restricted to the block:
// own cell = i + nx (j - firstRow + rows k); the halo is internal.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "lecosim/coupler/exchange.hpp"

namespace lecosim::coupler {

/// The messages of one halo exchange, to and from the neighbour below (side 0, lower y) and above
/// (side 1); a side without a neighbour has an empty message.
struct HaloMessages {
  std::array<std::vector<double>, 2> side;
};

/// How a block talks to its neighbours, implemented by the host (MPI point-to-point between the
/// ranks whose slabs touch). exchange() sends send.side[s] to the neighbour on side s and receives
/// that neighbour's message for this block into receive.side[s] (resized by the caller to the
/// same length), for each side with a neighbour; it returns when both are done.
class HaloTransport {
 public:
  virtual ~HaloTransport() = default;
  virtual void exchange(const HaloMessages& send, HaloMessages& receive) = 0;
};

/// Which rows of the whole grid a block owns.
struct GridBlock {
  std::size_t firstRow = 0;
  std::size_t rows = 0;
};

class BlockExchange {
 public:
  /// The exchange of `block` of `grid`; throws InputError for a bad configuration (as Exchange), a
  /// block outside the grid, or one with fewer rows than haloRows(...) where it has a neighbour.
  BlockExchange(const UniformGrid& grid, GridBlock block, ExchangeConfig config);

  /// The halo each side of a cut needs on `grid` with `config`: 1 + the smoothing's reach along y.
  static std::size_t haloRows(const UniformGrid& grid, const ExchangeConfig& config);

  /// Step 1. Throws InputError for a particle outside the grid, or more than half a cell beyond
  /// the block's rows at a cut (naming it and the block), or with a bad diameter.
  void computeGasFraction(const ParticlesView& particles, HaloTransport& transport);
  /// Step 3, with the gas fields of the own cells (3 per cell each, own cell order).
  void computeForces(const ParticlesView& particles, const GasFieldsView& ownGas,
                     HaloTransport& transport);

  const UniformGrid& grid() const { return grid_; }
  const GridBlock& block() const { return block_; }
  /// The grid the block's Exchange runs on: own rows and halo rows.
  const UniformGrid& blockGrid() const { return exchange_.grid(); }
  std::size_t ownCellCount() const { return ownCells_.size(); }
  bool hasNeighbour(int side) const { return halo_[side] > 0; }

  // The results on the own cells (own cell order) and own particles (their order)
  const std::vector<double>& gasFraction() const { return gasFraction_; }
  const std::vector<double>& solidsFraction2D() const { return solidsFraction2D_; }
  const std::vector<double>& implicitCoefficient() const { return implicitCoefficient_; }
  const std::vector<double>& explicitSource() const { return explicitSource_; }  ///< 3 per cell
  std::size_t clampedCellCount() const { return clampedCellCount_; }             ///< own cells
  const std::vector<double>& particleForce() const { return exchange_.particleForce(); }
  double dragRelaxationTime() const { return exchange_.dragRelaxationTime(); }

  /// Doubles sent to the neighbours in the last step 1 and 3 (both sides), and the messages.
  std::size_t doublesSent() const { return doublesSent_; }
  std::size_t messagesSent() const { return messagesSent_; }

 private:
  void checkRegion(const ParticlesView& particles) const;
  /// The block grid's cells of `count` rows from block row `row` (own row 0 is block row
  /// halo_[0]), k-plane by k-plane, each row x fastest: the order of every message.
  void rowCells(std::size_t row, std::size_t count, std::vector<std::size_t>& cells) const;
  /// One exchange: `components` values per cell of the halo rows (add: the halo's sums added to
  /// the neighbour's own cells) or of the own rows next to the cuts (copy: the neighbour's values
  /// written into the halo).
  void addHaloSums(double* values, int components, HaloTransport& transport);
  void copyToHalo(double* values, int components, HaloTransport& transport);
  void swap(HaloTransport& transport);

  UniformGrid grid_;
  GridBlock block_;
  std::size_t depth_;               // haloRows
  std::array<std::size_t, 2> halo_;  // halo rows below and above (0 at a wall)
  Exchange exchange_;
  double lowerY_, upperY_;  // where the block's particles may lie
  // cells of the block grid: the own cells (own cell order), and per side the halo rows and the
  // own rows within depth_ of that side's cut
  std::vector<std::size_t> ownCells_;
  std::array<std::vector<std::size_t>, 2> haloCells_, edgeCells_;
  HaloMessages send_, receive_;
  std::vector<double> blockGas_[3];  // the gas on the block grid: velocity, grad P, div tau
  std::vector<double> gasPacked_;    // per block cell: what step 3 a sends
  std::vector<double> gasFraction_, solidsFraction2D_, implicitCoefficient_, explicitSource_;
  std::size_t clampedCellCount_ = 0;
  std::size_t doublesSent_ = 0, messagesSent_ = 0;
};

}  // namespace lecosim::coupler
