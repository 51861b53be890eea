#include "lecosim/coupler/block_exchange.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "lecosim/coupler/error.hpp"

namespace lecosim::coupler {
namespace {

// The block's rows with `below` and `above` halo rows, as a grid of its own
UniformGrid blockGridOf(const UniformGrid& grid, const GridBlock& block, std::size_t below,
                        std::size_t above) {
  Eigen::Vector3d origin = grid.origin();
  origin.y() += static_cast<double>(block.firstRow - below) * grid.spacing().y();
  const UniformGrid::Index& n = grid.cells();
  return UniformGrid(origin, grid.spacing(), {n[0], block.rows + below + above, n[2]},
                     grid.dimension());
}

const GridBlock& checkedBlock(const UniformGrid& grid, const GridBlock& block) {
  const std::size_t ny = grid.cells()[1];
  if (block.rows < 1 || block.firstRow >= ny || block.rows > ny - block.firstRow)
    failInput("block rows", "[" + std::to_string(block.firstRow) + ", " +
                                std::to_string(block.firstRow + block.rows) + ")",
              "must be at least one row of the grid's " + std::to_string(ny));
  return block;
}

// Below and above: halo rows where the block has a neighbour
std::array<std::size_t, 2> haloOf(const UniformGrid& grid, const GridBlock& block,
                                  std::size_t depth) {
  return {block.firstRow > 0 ? depth : 0,
          block.firstRow + block.rows < grid.cells()[1] ? depth : 0};
}

}  // namespace

std::size_t BlockExchange::haloRows(const UniformGrid& grid, const ExchangeConfig& config) {
  const auto smoothing = smoothings().create(config.smoothing, config.smoothingLength);
  return 1 + static_cast<std::size_t>(smoothing->reach(grid, 1));
}

BlockExchange::BlockExchange(const UniformGrid& grid, GridBlock block, ExchangeConfig config)
    : grid_(grid),
      block_(checkedBlock(grid, block)),
      depth_(haloRows(grid, config)),
      halo_(haloOf(grid, block_, depth_)),
      exchange_(blockGridOf(grid, block_, halo_[0], halo_[1]), std::move(config)) {
  for (int side = 0; side < 2; ++side)
    if (halo_[side] > 0 && block_.rows < depth_)
      failInput("rows of the block [" + std::to_string(block_.firstRow) + ", " +
                    std::to_string(block_.firstRow + block_.rows) + ")",
                std::to_string(block_.rows),
                "must be at least the halo of " + std::to_string(depth_) +
                    " rows (1 + the smoothing's reach across rows) where the block has a "
                    "neighbour: use fewer blocks, or a shorter smoothingLength");
  const double h = grid_.spacing().y();
  const double y0 = grid_.origin().y() + static_cast<double>(block_.firstRow) * h;
  const double y1 = grid_.origin().y() + static_cast<double>(block_.firstRow + block_.rows) * h;
  lowerY_ = halo_[0] > 0 ? y0 - 0.5 * h : -infinity;  // at a wall the Exchange checks the grid
  upperY_ = halo_[1] > 0 ? y1 + 0.5 * h : infinity;
  rowCells(halo_[0], block_.rows, ownCells_);
  rowCells(0, halo_[0], haloCells_[0]);
  rowCells(halo_[0] + block_.rows, halo_[1], haloCells_[1]);
  rowCells(halo_[0], halo_[0] > 0 ? depth_ : 0, edgeCells_[0]);
  rowCells(halo_[0] + block_.rows - (halo_[1] > 0 ? depth_ : 0), halo_[1] > 0 ? depth_ : 0,
           edgeCells_[1]);
  const std::size_t own = ownCells_.size(), cells = blockGrid().cellCount();
  gasFraction_.assign(own, 0.0);
  solidsFraction2D_.assign(own, 0.0);
  implicitCoefficient_.assign(own, 0.0);
  explicitSource_.assign(3 * own, 0.0);
  for (auto& field : blockGas_) field.assign(3 * cells, 0.0);
}

void BlockExchange::rowCells(std::size_t row, std::size_t count,
                             std::vector<std::size_t>& cells) const {
  const UniformGrid& g = exchange_.grid();
  const std::size_t nx = g.cells()[0], nz = g.cells()[2];
  cells.clear();
  cells.reserve(nx * count * nz);
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = row; j < row + count; ++j)
      for (std::size_t i = 0; i < nx; ++i) cells.push_back(g.cellIndex(i, j, k));
}

void BlockExchange::checkRegion(const ParticlesView& particles) const {
  const std::size_t n = particles.position.size() / 3;
  const double* x = particles.position.data();
  bool inside = true;
  for (std::size_t i = 0; i < n; ++i) inside &= x[3 * i + 1] >= lowerY_ && x[3 * i + 1] <= upperY_;
  if (inside) return;
  for (std::size_t i = 0; i < n; ++i) {
    const double y = x[3 * i + 1];
    if (y >= lowerY_ && y <= upperY_) continue;
    const double h = grid_.spacing().y();
    throw InputError(
        "particle " + std::to_string(i) + " of the block of rows [" +
        std::to_string(block_.firstRow) + ", " + std::to_string(block_.firstRow + block_.rows) +
        ") at " + formatVector(x + 3 * i) + " m lies more than half a cell beyond the block's " +
        "rows, y in [" + formatValue(lowerY_ + (halo_[0] > 0 ? 0.5 * h : 0.0)) + ", " +
        formatValue(upperY_ - (halo_[1] > 0 ? 0.5 * h : 0.0)) +
        "] m: it belongs to a neighbouring block (the host must migrate particles that leave its "
        "subdomain by more than half a cell; LIGGGHTS does when it rebuilds its neighbour lists, "
        "so its skin must stay below the cell size and neigh_modify delay 0)");
  }
}

void BlockExchange::swap(HaloTransport& transport) {
  bool any = false;
  for (int side = 0; side < 2; ++side) {
    receive_.side[side].resize(send_.side[side].size());
    if (halo_[side] > 0) {
      any = true;
      ++messagesSent_;
      doublesSent_ += send_.side[side].size();
    }
  }
  if (any) transport.exchange(send_, receive_);
}

void BlockExchange::addHaloSums(double* values, int components, HaloTransport& transport) {
  if (halo_[0] + halo_[1] == 0) return;
  const auto c = static_cast<std::size_t>(components);
  for (int side = 0; side < 2; ++side) {
    std::vector<double>& out = send_.side[side];
    out.clear();
    for (const std::size_t cell : haloCells_[side])
      out.insert(out.end(), values + c * cell, values + c * cell + c);
  }
  swap(transport);
  for (int side = 0; side < 2; ++side) {
    const double* in = receive_.side[side].data();
    for (const std::size_t cell : edgeCells_[side])
      for (std::size_t m = 0; m < c; ++m) values[c * cell + m] += *in++;
  }
}

void BlockExchange::copyToHalo(double* values, int components, HaloTransport& transport) {
  if (halo_[0] + halo_[1] == 0) return;
  const auto c = static_cast<std::size_t>(components);
  for (int side = 0; side < 2; ++side) {
    std::vector<double>& out = send_.side[side];
    out.clear();
    for (const std::size_t cell : edgeCells_[side])
      out.insert(out.end(), values + c * cell, values + c * cell + c);
  }
  swap(transport);
  for (int side = 0; side < 2; ++side) {
    const double* in = receive_.side[side].data();
    for (const std::size_t cell : haloCells_[side]) {
      std::copy_n(in, c, values + c * cell);
      in += c;
    }
  }
}

void BlockExchange::computeGasFraction(const ParticlesView& particles, HaloTransport& transport) {
  doublesSent_ = messagesSent_ = 0;
  checkRegion(particles);
  exchange_.depositSolids(particles);
  // the solids of a cell: its disc area (2D grids) and sphere volume, as one message
  Exchange::CellSums sums = exchange_.cellSums();
  const bool planar = !sums.solidsArea.empty();
  const std::size_t cells = blockGrid().cellCount();
  gasPacked_.resize(2 * cells);
  for (std::size_t c = 0; c < cells; ++c) {
    gasPacked_[2 * c] = planar ? sums.solidsArea[c] : 0.0;
    gasPacked_[2 * c + 1] = sums.solidsVolume[c];
  }
  addHaloSums(gasPacked_.data(), 2, transport);
  if (depth_ > 1) copyToHalo(gasPacked_.data(), 2, transport);  // the smoothing's reach
  for (std::size_t c = 0; c < cells; ++c) {
    if (planar) sums.solidsArea[c] = gasPacked_[2 * c];
    sums.solidsVolume[c] = gasPacked_[2 * c + 1];
  }
  exchange_.finishGasFraction();
  clampedCellCount_ = 0;
  for (std::size_t o = 0; o < ownCells_.size(); ++o) {
    const std::size_t c = ownCells_[o];
    gasFraction_[o] = exchange_.gasFraction()[c];
    solidsFraction2D_[o] = exchange_.solidsFraction2D()[c];
    clampedCellCount_ += exchange_.clampedCells()[c];
  }
}

void BlockExchange::computeForces(const ParticlesView& particles, const GasFieldsView& ownGas,
                                  HaloTransport& transport) {
  const ExchangeConfig& config = exchange_.config();
  const std::size_t own = ownCells_.size(), cells = blockGrid().cellCount();
  const auto field = [&](const char* keyword, Span<const double> values) {
    if (values.size() != 3 * own)
      failInput(std::string("number of ") + keyword + " values of the block's cells",
                std::to_string(values.size()), "must be 3 * " + std::to_string(own) + " cells");
  };
  const bool pressure = config.pressureGradientForce, shear = config.shearForce;
  const Span<const double> in[3] = {ownGas.velocity, ownGas.pressureGradient,
                                    ownGas.stressDivergence};
  const bool used[3] = {true, pressure, shear};
  field("gas velocity", in[0]);
  if (pressure) field("pressure gradient", in[1]);
  if (shear) field("stress divergence (shearForce on)", in[2]);
  // per cell: the used fields (3 each), the gas fraction and the coupling's share
  Span<double> eps = exchange_.gasFractionOfCells(), share = exchange_.gasShareOfCells();
  const bool shared = !share.empty();
  const std::size_t per = 3 * (1 + pressure + shear) + 1 + shared;
  gasPacked_.assign(per * cells, 0.0);
  for (std::size_t o = 0; o < own; ++o) {
    const std::size_t c = ownCells_[o];
    double* out = gasPacked_.data() + per * c;
    for (int f = 0; f < 3; ++f)
      if (used[f]) out = std::copy_n(in[f].data() + 3 * o, 3, out);
    *out++ = eps[c];
    if (shared) *out = share[c];
  }
  copyToHalo(gasPacked_.data(), static_cast<int>(per), transport);
  for (std::size_t c = 0; c < cells; ++c) {  // own cells and halo, onto the block grid
    const double* value = gasPacked_.data() + per * c;
    for (int f = 0; f < 3; ++f)
      if (used[f]) {
        std::copy_n(value, 3, blockGas_[f].data() + 3 * c);
        value += 3;
      }
    eps[c] = *value++;
    if (shared) share[c] = *value;
  }
  GasFieldsView gas;
  gas.velocity = {blockGas_[0].data(), blockGas_[0].size()};
  if (pressure) gas.pressureGradient = {blockGas_[1].data(), blockGas_[1].size()};
  if (shear) gas.stressDivergence = {blockGas_[2].data(), blockGas_[2].size()};
  exchange_.depositForces(particles, gas);  // the particles of step 1 (checked there)
  Span<double> reaction = exchange_.cellSums().reaction;
  addHaloSums(reaction.data(), 4, transport);
  if (depth_ > 1) copyToHalo(reaction.data(), 4, transport);
  exchange_.finishSources();
  for (std::size_t o = 0; o < own; ++o) {
    const std::size_t c = ownCells_[o];
    implicitCoefficient_[o] = exchange_.implicitCoefficient()[c];
    std::copy_n(exchange_.explicitSource().data() + 3 * c, 3, explicitSource_.data() + 3 * o);
  }
}

}  // namespace lecosim::coupler
