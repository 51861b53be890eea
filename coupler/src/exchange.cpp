#include "lecosim/coupler/exchange.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "exchange_kernels.hpp"

namespace lecosim::coupler {
namespace {

double diameterOf(const ParticlesView& p, std::size_t i) {
  return p.radius.empty() ? p.diameter[i] : 2.0 * p.radius[i];
}

void requireFinite(Span<const double> field, const char* keyword) {
  for (std::size_t n = 0; n < field.size(); ++n)
    if (!std::isfinite(field[n]))
      failInput(std::string(keyword) + " of cell " + std::to_string(n / 3) + ", component " +
                    std::to_string(n % 3),
                formatValue(field[n]), "must be finite");
}

}  // namespace

Exchange::Exchange(UniformGrid grid, ExchangeConfig config)
    : Exchange(grid, config, ExchangeModels::fromConfig(config)) {}

Exchange::Exchange(UniformGrid grid, ExchangeConfig config, ExchangeModels models)
    : grid_(std::move(grid)), config_(std::move(config)), models_(std::move(models)) {
  config_.validate();
  requireInput(models_.drag && models_.porosity && models_.solidsAveraging &&
                   models_.interpolation && models_.smoothing && models_.coupling,
               "models", "(missing)", "every model of ExchangeModels must be given");
  models_.smoothing->check(grid_);
  requireInput(
      grid_.is2D() || !models_.porosity->needs2DGrid(), "porosity", "'" + config_.porosity + "'",
      "translates a 2D area fraction and needs particles in dimension 2; the grid's are in "
      "dimension " +
          std::to_string(grid_.dimension()) + ": use '3D'");
  const Eigen::Vector3d& h = grid_.spacing();
  maxDiameter_ = grid_.is2D() ? std::min(h.x(), h.y()) : h.minCoeff();
  const std::size_t cells = grid_.cellCount();
  solidsFraction2D_.assign(cells, 0.0);
  cellVolume_.assign(cells, 0.0);
  if (grid_.is2D()) cellArea_.assign(cells, 0.0);
  gasFraction_.assign(cells, std::clamp(1.0, config_.minGasFraction, config_.maxGasFraction));
  implicitCoefficient_.assign(cells, 0.0);
  explicitSource_.assign(3 * cells, 0.0);
  cellState_.resize(cells);
  cellSource_.resize(cells);
  clamped_.assign(cells, 0);
  batch_ = std::make_unique<Batch>();
  if (!models_.coupling->conservative()) gasShare_.assign(cells, 0.0);
  // the grid box per coordinate of a batch's positions (z open on a 2D grid: not checked)
  for (std::size_t j = 0; j < batchLower_.size(); ++j) {
    const int d = int(j % 3);
    const bool checked = d < grid_.dimension();
    batchLower_[j] = checked ? grid_.origin()[d] : -infinity;
    batchUpper_[j] = checked ? grid_.upper()[d] : infinity;
  }
}

std::size_t Exchange::checkParticles(const ParticlesView& p) const {
  const std::size_t n = p.count();
  const auto size = [&](const char* keyword, Span<const double> array, std::size_t expected) {
    if (array.size() != expected)
      failInput(std::string("number of particle ") + keyword + " values",
                std::to_string(array.size()),
                "must be " + std::to_string(expected) + " for " + std::to_string(n) + " particles");
  };
  if (p.position.size() % 3 != 0)
    failInput("number of particle position values", std::to_string(p.position.size()),
              "must be 3 per particle");
  size("velocity", p.velocity, 3 * n);
  if (p.radius.empty()) {
    size("diameter", p.diameter, n);
  } else {
    if (!p.diameter.empty())
      failInput("particle diameter and radius", "(both given)",
                "give exactly one of the two arrays");
    size("radius", p.radius, n);
  }
  if (!p.density.empty()) size("density", p.density, n);
  return n;
}

void Exchange::failParticle(const ParticlesView& p, std::size_t i) const {
  const double* x = p.position.data() + 3 * i;
  if (!grid_.contains(x)) {
    const Eigen::Vector3d top = grid_.upper();
    throw InputError("particle " + std::to_string(i) + " at " + formatVector(x) +
                     " m lies outside the gas grid " + formatVector(grid_.origin().data()) + " - " +
                     formatVector(top.data()) + " m" +
                     (grid_.is2D() ? " (z is not checked on a 2D grid)" : ""));
  }
  // message names the smallest cell spacing as the upper limit
  requireRange("diameter of particle " + std::to_string(i), diameterOf(p, i), 0.0, maxDiameter_,
               "m", Bound::open);
  throw InputError("particle " + std::to_string(i) + ": rejected");  // not reached
}

// For every particle every step: the checks of a batch without a branch per particle, the
// messages out of line (failParticle finds the first particle that failed and says why).
void Exchange::checkedDiameters(const ParticlesView& p, std::size_t first, std::size_t count,
                                double* diameter) const {
  const bool fromRadius = !p.radius.empty();
  const double* size = (fromRadius ? p.radius.data() : p.diameter.data()) + first;
  const double* x = p.position.data() + 3 * first;
  if (!kernels::inside(x, batchLower_.data(), batchUpper_.data(), size, fromRadius ? 2.0 : 1.0,
                       maxDiameter_, count, diameter))
    for (std::size_t b = 0; b < count; ++b)
      if (!(grid_.contains(x + 3 * b) && diameter[b] > 0.0 && diameter[b] <= maxDiameter_))
        failParticle(p, first + b);
}

void Exchange::failForce(const ParticlesView& p, std::size_t first, std::size_t count) const {
  for (std::size_t i = first; i < first + count; ++i) {
    const double* f = particleForce_.data() + 3 * i;
    if (!(std::isfinite(dragCoefficient_[i]) && std::isfinite(f[0]) && std::isfinite(f[1]) &&
          std::isfinite(f[2])))
      throw InputError("particle " + std::to_string(i) + " at " +
                       formatVector(p.position.data() + 3 * i) + " m with velocity " +
                       formatVector(p.velocity.data() + 3 * i) + " m/s: gas force " +
                       formatVector(f) + " N is not finite (velocity out of range?)");
  }
  throw InputError("particles " + std::to_string(first) + " to " + std::to_string(first + count) +
                   ": a gas force is not finite");  // not reached
}

void Exchange::computeGasFraction(const ParticlesView& particles) {
  depositSolids(particles);
  finishGasFraction();
}

void Exchange::computeForces(const ParticlesView& particles, const GasFieldsView& gas) {
  depositForces(particles, gas);
  finishSources();
}

Exchange::CellSums Exchange::cellSums() {
  return {{cellArea_.data(), cellArea_.size()},
          {cellVolume_.data(), cellVolume_.size()},
          {&cellSource_.data()->dragCoefficient, 4 * cellSource_.size()}};
}

void Exchange::depositSolids(const ParticlesView& particles) {
  const std::size_t n = checkParticles(particles);
  const bool planar = grid_.is2D();
  std::fill(cellVolume_.begin(), cellVolume_.end(), 0.0);
  std::fill(cellArea_.begin(), cellArea_.end(), 0.0);
  // The particles in batches: first their weights (one call of the scheme), then their solids.
  Batch& batch = *batch_;
  double* cellVolume = cellVolume_.data();
  double* cellArea = cellArea_.data();
  for (std::size_t first = 0; first < n; first += Batch::size) {
    const std::size_t count = std::min(Batch::size, n - first);
    checkedDiameters(particles, first, count, batch.diameter.data());
    models_.solidsAveraging->batchWeights(grid_, particles.position.data() + 3 * first, count,
                                          batch.stencils);
    kernels::deposit(batch.stencils, batch.diameter.data(), count, cellVolume,
                     planar ? cellArea : nullptr);
  }
  countedParticles_ = n;
}

void Exchange::finishGasFraction() {
  const bool planar = grid_.is2D();
  const Smoothing& smoothing = *models_.smoothing;
  if (!smoothing.isIdentity()) {
    if (planar) smoothing.smooth(grid_, cellArea_.data(), 1);
    smoothing.smooth(grid_, cellVolume_.data(), 1);
  }
  const double area = grid_.cellArea(), volume = grid_.cellVolume();
  const double perArea = 1.0 / area, perVolume = 1.0 / volume;
  clampedCellCount_ = 0;
  for (std::size_t c = 0; c < grid_.cellCount(); ++c) {
    const double areaFraction = planar ? cellArea_[c] * perArea : 0.0;
    solidsFraction2D_[c] = planar ? areaFraction : cellVolume_[c] * perVolume;
    const double eps = models_.porosity->gasFraction({areaFraction, cellVolume_[c], area, volume});
    assert(!std::isnan(eps));
    const double clamped = std::clamp(eps, config_.minGasFraction, config_.maxGasFraction);
    clamped_[c] = clamped != eps;
    clampedCellCount_ += clamped_[c];
    gasFraction_[c] = clamped;
  }
  // the coupling's share of each cell, from what the gas sees and what was counted there
  const Coupling& coupling = *models_.coupling;
  if (!coupling.conservative())
    for (std::size_t c = 0; c < grid_.cellCount(); ++c)
      gasShare_[c] = solidsFraction2D_[c] > 0.0
                         ? coupling.gasShare(gasFraction_[c], solidsFraction2D_[c])
                         : 0.0;  // no particle has its centre there
}

void Exchange::depositForces(const ParticlesView& particles, const GasFieldsView& gas) {
  const std::size_t n = checkParticles(particles);
  if (countedParticles_ != n)
    failInput("number of particles", std::to_string(n),
              countedParticles_ == notCounted
                  ? std::string("computeGasFraction must be called before computeForces")
                  : "must equal that of the last computeGasFraction, " +
                        std::to_string(countedParticles_));
  const std::size_t cells = grid_.cellCount();
  const auto field = [&](const char* keyword, Span<const double> values) {
    if (values.size() != 3 * cells)
      failInput(std::string("number of ") + keyword + " values", std::to_string(values.size()),
                "must be 3 * " + std::to_string(cells) + " cells");
    requireFinite(values, keyword);
  };
  field("gas velocity", gas.velocity);
  const bool pressure = config_.pressureGradientForce;
  if (pressure) field("pressure gradient", gas.pressureGradient);
  const bool shear = config_.shearForce;
  if (shear) field("stress divergence (shearForce on)", gas.stressDivergence);

  particleForce_.resize(3 * n);
  dragCoefficient_.resize(n);
  // smoothing: the particles see S U, the gas receives S applied to the sums below; S symmetric
  // keeps sum_c V_c S_c = - sum_i drag_i exact
  const Smoothing& smoothing = *models_.smoothing;
  const double* gasVelocity = gas.velocity.data();
  if (!smoothing.isIdentity()) {
    smoothedGasVelocity_.assign(gas.velocity.begin(), gas.velocity.end());
    smoothing.smooth(grid_, smoothedGasVelocity_.data(), 3);
    gasVelocity = smoothedGasVelocity_.data();
  }
  // without the pressure-gradient force the packed gradient stays zero (as constructed)
  for (std::size_t c = 0; c < cells; ++c) {
    CellState& state = cellState_[c];
    std::copy_n(gasVelocity + 3 * c, 3, state.gasVelocity);
    if (pressure) std::copy_n(gas.pressureGradient.data() + 3 * c, 3, state.pressureGradient);
    state.gasFraction = gasFraction_[c];
  }
  std::fill(cellSource_.begin(), cellSource_.end(), CellSource{});
  dragRelaxationTime_ = infinity;
  // The particles go in batches: their weights (one call of the scheme), the gas at each particle,
  // the drag of the batch (one call of the law, a loop the compiler vectorises), then forces and
  // sources.
  Batch& batch = *batch_;
  const bool conservative = models_.coupling->conservative();
  const double* position = particles.position.data();
  const double* velocity = particles.velocity.data();
  for (std::size_t first = 0; first < n; first += Batch::size) {
    const std::size_t count = std::min(Batch::size, n - first);
    checkedDiameters(particles, first, count, batch.diameter.data());
    models_.interpolation->batchWeights(grid_, position + 3 * first, count, batch.stencils);
    // gas properties at the particles: area-weighted averaging (Fig. 1); the terms of eq. (1)
    static_assert(sizeof(CellState) == 8 * sizeof(double), "CellState: the kernels' 8 values");
    const kernels::ParticleTerms terms{batch.terms.data(), batch.volume.data(),
                                       batch.slipSpeed.data(), batch.gasFraction.data()};
    kernels::particleTerms(cellState_.data()->gasVelocity, batch.stencils, velocity + 3 * first,
                           batch.diameter.data(), count, terms);
    if (shear)  // + V_p div tau of eq. (1), interpolated with the same weights
      for (std::size_t b = 0; b < count; ++b) {
        const StencilBatch& stencils = batch.stencils;
        for (int k = 0; k < stencils.size; ++k)
          for (int d = 0; d < 3; ++d)
            batch.terms[8 * b + 4 + d] += batch.volume[b] * stencils.weight[k][b] *
                                          gas.stressDivergence[3 * stencils.cell[k][b] + d];
      }
    models_.drag->batchBetaOverSolidsFraction(
        {batch.gasFraction.data(), batch.slipSpeed.data(), batch.diameter.data(),
         config_.gasDensity, config_.gasViscosity, count},
        batch.betaOverSolidsFraction.data());
    double* K = dragCoefficient_.data() + first;
    const double* density = particles.density.empty() ? nullptr : particles.density.data() + first;
    if (!kernels::forces(terms, batch.betaOverSolidsFraction.data(), density, count, K,
                         particleForce_.data() + 3 * first, dragRelaxationTime_))
      failForce(particles, first, count);
    // the drag reaction to the gas, with the interpolation's weights (eq. 22's last term)
    static_assert(sizeof(CellSource) == 4 * sizeof(double), "CellSource: the kernels' 4 values");
    const double* reaction = K;
    if (!conservative) {  // each particle's share, from the cell holding its centre
      ownCell_.batchWeights(grid_, position + 3 * first, count, batch.own);
      for (std::size_t b = 0; b < count; ++b)
        batch.gasReaction[b] = K[b] * gasShare_[batch.own.cell[0][b]];
      reaction = batch.gasReaction.data();
    }
    kernels::distribute(batch.stencils, reaction, velocity + 3 * first, count,
                        &cellSource_.data()->dragCoefficient);
  }
}

void Exchange::finishSources() {
  const std::size_t cells = grid_.cellCount();
  const Smoothing& smoothing = *models_.smoothing;
  if (!smoothing.isIdentity()) {
    smoothing.smooth(grid_, &cellSource_.data()->dragCoefficient, 4);
  }
  const double perVolume = 1.0 / grid_.cellVolume();
  for (std::size_t c = 0; c < cells; ++c) {
    implicitCoefficient_[c] = perVolume * cellSource_[c].dragCoefficient;
    for (int d = 0; d < 3; ++d) explicitSource_[3 * c + d] = perVolume * cellSource_[c].momentum[d];
  }
}

Eigen::Vector3d Exchange::totalMomentumSource(Span<const double> gasVelocity) const {
  const std::size_t cells = grid_.cellCount();
  requireInput(gasVelocity.size() == 3 * cells, "number of gas velocity values",
               std::to_string(gasVelocity.size()), "must be 3 * " + std::to_string(cells));
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::size_t c = 0; c < cells; ++c)
    total +=
        Eigen::Map<const Eigen::Vector3d>(explicitSource_.data() + 3 * c) -
        implicitCoefficient_[c] * Eigen::Map<const Eigen::Vector3d>(gasVelocity.data() + 3 * c);
  return total * grid_.cellVolume();
}

}  // namespace lecosim::coupler
