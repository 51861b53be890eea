// lecosim::coupler - one gas-particle exchange on a uniform grid (sections 2.1, 2.3, 3, 4).
//
// Per coupling step the hosts call, with the particles' arrays (no copies):
//   1. computeGasFraction(particles)      particles -> grid: solidsFraction2D, gasFraction
//   2. (the gas solver solves eqs. 21-22 with gasFraction and the sources of the last step 2)
//   3. computeForces(particles, gas)      grid -> particles: particleForce; particles -> grid:
//                                          implicitCoefficient, explicitSource
// exchange() does 1 and 3 in one call.
//
// SIGN CONVENTIONS AND UNITS
//   particleForce (3 per particle) [N]: the force of the gas ON particle i, eq. (1) without
//   gravity:
//       F_i = K_i (u_g(x_i) - v_i) [- V_i gradP(x_i) if pressureGradientForce]
//             [+ V_i div(tau)(x_i) if shearForce]
//     with K_i = V_i beta_i / eps_s,i [kg/s] (particleDragCoefficient) and V_i = pi d_i^3 / 6 (the
//     SPHERE volume, in 2D too); u_g, gradP, div(tau), eps_g interpolated to x_i with the
//     interpolation weights w_ic (sum_c w_ic = 1).
//   momentum source of the gas, per unit cell volume [N/m^3], to be ADDED to the right-hand side
//   of the gas momentum equation (22):
//       S_c = explicitSource_c - implicitCoefficient_c * U_c
//       implicitCoefficient_c = sum_i w_ic K_i / V_c                       [kg m^-3 s^-1], >= 0
//       explicitSource_c      = sum_i w_ic K_i v_i / V_c                   [N/m^3]
//     i.e. the last term of eq. (22), -sum_i V_i beta_i (v_g - v_i) / eps_s,i, distributed with
//     the same weights w_ic that interpolated u_g. OpenFOAM: UEqn(...) == explicitSource
//     - fvm::Sp(implicitCoefficient, U). Summed over the cells at the U the forces were computed
//     with, sum_c V_c S_c = -sum_i K_i (u_g(x_i) - v_i): exactly minus the drag the particles
//     receive (to round-off). The pressure-gradient and shear forces are not in S_c: eq. (22)
//     already carries -eps_g gradP and eps_g div(tau), which with the particles' -V_i gradP splits
//     the mixture's -gradP between the phases.
//   V_c = dx dy dz (in 2D dz is the gas grid's depth).
//   gasFraction (1 per cell) [-]: eps_g the gas sees, translated by the porosity strategy and
//     clamped to [minGasFraction, maxGasFraction]. solidsFraction2D (1 per cell) [-]: the solids
//     as counted, disc-area fraction sum_i w_ic pi d_i^2/4 / (dx dy) on 2D grids (= 1 - eps_2D of
//     eqs. 17-19), sphere-volume fraction sum_i w_ic V_i / V_c on 3D grids; both after the
//     smoothing, if any (what the porosity strategy receives).
//   coupling (ExchangeConfig::coupling): "conservative" as above; "paper": each particle's share
//     of explicitSource and implicitCoefficient is scaled by (1 - eps_g) / solidsFraction2D of the
//     cell holding its centre (the particles' forces are unchanged): the gas receives less than the
//     particles' drag, as in van Wachem et al.'s 2D gas (section 2.3).
//   smoothing (ExchangeConfig::smoothing): a symmetric, conservative linear operator S on the
//     cells. With it, the sources are S applied to the sums above and u_g, eps_g are interpolated
//     from S U and from the gas fraction of the smoothed solids: sum_c V_c S_c is still exactly
//     minus the particles' drag (S^T = S).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "lecosim/coupler/averaging.hpp"
#include "lecosim/coupler/coupling.hpp"
#include "lecosim/coupler/drag.hpp"
#include "lecosim/coupler/geometry.hpp"
#include "lecosim/coupler/grid.hpp"
#include "lecosim/coupler/porosity.hpp"
#include "lecosim/coupler/smoothing.hpp"
#include "lecosim/coupler/span.hpp"

namespace lecosim::coupler {

/// Every parameter of an exchange; SI units; validate() checks them all (names as keywords).
struct ExchangeConfig {
  std::string dragLaw = "WenYu";  ///< dragLaws(): "WenYu" (eqs. 4-6), "Gidaspow"
  std::string porosity = "A";     ///< porosityStrategies(): "A","B","C","XuYu","3D"
  std::string solidsAveraging = "centreCounting";  ///< averagingSchemes(), for solidsFraction2D
  std::string interpolation = "areaWeighted";      ///< averagingSchemes(), gas -> particle and back
  /// smoothings(): "none" (the averaged values as they are) or "diffusion": the solids before the
  /// porosity strategy, the momentum sources after the distribution and the gas velocity the
  /// particles see, smoothed over smoothingLength (docs/coupler.md section 5, Smoothing)
  std::string smoothing = "none";
  /// L [m], [0, inf): standard deviation of the equivalent Gaussian kernel of "diffusion" (the
  /// second moment of a smoothed point source is L^2 per smoothed direction); other smoothings
  /// ignore it
  double smoothingLength = 0.0;
  /// couplings(): what the gas receives of the particles' drag: "conservative" (exactly minus it,
  /// the default) or "paper" (van Wachem et al.'s: the share (1 - eps_g) / solidsFraction2D of the
  /// particle's cell; docs/coupler.md section 9)
  std::string coupling = "conservative";
  PorosityParameters porosityParameters;  ///< nu (B), depth (XuYu)
  double gasDensity = 1.28;               ///< rho_g [kg/m^3], (0, inf); Table 1
  double gasViscosity = 1.7e-5;           ///< mu_g [Pa s], (0, inf); Table 1
  /// Lower clamp of eps_g [-], (0, maxGasFraction). Default 1 - pi/(3 sqrt 2) = 0.2595, the FCC
  /// packing, the densest of spheres: eq. (17) maps the ideal 2D packing exactly onto it, so only
  /// counting artefacts (a crowded cell, centre counting at a cell face) fall below it.
  double minGasFraction = 1.0 - fccPackingFraction;
  double maxGasFraction = 1.0;  ///< upper clamp of eps_g [-], (minGasFraction, 1]
  bool shearForce = false;      ///< add V_p div(tau) of eq. (1) (negligible, section 2.1)
  /// add - V_p grad P of eq. (1) (default on, as the paper). Off only where |grad P| is far below
  /// the particles' weight per volume (a dilute flow, no bed): in a fluidized bed grad P carries
  /// about eps_s of the particles' weight, and the gas equation (22) keeps its - eps_g grad P.
  /// Off, computeForces neither reads nor needs GasFieldsView::pressureGradient.
  bool pressureGradientForce = true;

  void validate() const;
  /// One line per parameter: keyword, value, unit, valid range, default, meaning (to echo at
  /// start-up).
  std::string describe() const;
};

/// The models an exchange uses; fromConfig() selects them by name from the built-in registries.
/// Build one by hand to use models of your own (config's names then only label messages).
struct ExchangeModels {
  std::unique_ptr<const DragLaw> drag;
  std::unique_ptr<const PorosityStrategy> porosity;
  std::unique_ptr<const AveragingScheme> solidsAveraging;
  std::unique_ptr<const AveragingScheme> interpolation;
  std::unique_ptr<const Smoothing> smoothing;
  std::unique_ptr<const Coupling> coupling;

  static ExchangeModels fromConfig(const ExchangeConfig& config);
};

/// The particles, as flat arrays owned by the caller (LIGGGHTS' x[0], v[0], radius, density).
struct ParticlesView {
  Span<const double> position;  ///< [m], 3 per particle: x0 y0 z0 x1 ...; must lie in the grid
  Span<const double> velocity;  ///< [m/s], 3 per particle
  Span<const double> diameter;  ///< [m], 1 per particle, in (0, smallest cell spacing] ...
  Span<const double> radius;    ///< ... or radii instead [m] (exactly one of the two is given)
  Span<const double> density;   ///< [kg/m^3], optional; only for dragRelaxationTime()

  std::size_t count() const { return position.size() / 3; }
};

/// The gas fields at the cell centres, 3 per cell in cell order, as the gas solver holds them.
struct GasFieldsView {
  Span<const double> velocity;          ///< u_g [m/s]
  Span<const double> pressureGradient;  ///< grad P [Pa/m]; needed only with pressureGradientForce
  Span<const double> stressDivergence;  ///< div(tau) [N/m^3]; needed only with shearForce
};

class Exchange {
 public:
  /// Throws InputError for a bad parameter, an unknown model name or a strategy that needs a 2D
  /// grid on a 3D one.
  Exchange(UniformGrid grid, ExchangeConfig config);
  Exchange(UniformGrid grid, ExchangeConfig config, ExchangeModels models);

  /// Step 1: averages the particles onto the grid; sets solidsFraction2D, gasFraction,
  /// clampedCellCount. Throws InputError for a particle outside the grid or a bad diameter.
  void computeGasFraction(const ParticlesView& particles);

  /// Step 3: forces on the particles and the gas momentum source, with the gasFraction of step 1
  /// (for the same particles). Throws InputError for wrong array sizes, non-finite gas fields, or a
  /// particle whose force is not finite (naming it).
  void computeForces(const ParticlesView& particles, const GasFieldsView& gas);

  /// Steps 1 and 3.
  void exchange(const ParticlesView& particles, const GasFieldsView& gas) {
    computeGasFraction(particles);
    computeForces(particles, gas);
  }

  /// Steps 1 and 3 in two parts each, for an exchange on a block of a decomposed grid
  /// (BlockExchange, block_exchange.hpp), which completes the sums of the cells its neighbours
  /// share between the parts (cellSums()): first the particles' sums into every cell their weights
  /// reach, then what follows from the cells' sums alone (smoothing, porosity strategy and clamp;
  /// smoothing and sources per unit volume). computeGasFraction = depositSolids + finishGasFraction,
  /// computeForces = depositForces + finishSources.
  void depositSolids(const ParticlesView& particles);
  void finishGasFraction();
  void depositForces(const ParticlesView& particles, const GasFieldsView& gas);
  void finishSources();

  /// The per-cell sums between the parts: the solids' disc area per cell [m^2] (2D grids; empty
  /// on 3D ones) and sphere volume [m^3]; the drag reaction, 4 per cell: sum_i w_ic K_i [kg/s] and
  /// sum_i w_ic K_i v_i [N] (times each particle's gas share if the coupling is not conservative).
  struct CellSums {
    Span<double> solidsArea, solidsVolume, reaction;
  };
  CellSums cellSums();
  /// Between finishGasFraction and depositForces: the gas fraction and the coupling's gas share
  /// (empty for a conservative coupling) per cell, to give cells the block does not own their
  /// owner's values.
  Span<double> gasFractionOfCells() { return {gasFraction_.data(), gasFraction_.size()}; }
  Span<double> gasShareOfCells() { return {gasShare_.data(), gasShare_.size()}; }
  /// Whether each cell's gas fraction was clamped in the last step 1 (1) or not (0).
  const std::vector<unsigned char>& clampedCells() const { return clamped_; }

  const UniformGrid& grid() const { return grid_; }
  const ExchangeConfig& config() const { return config_; }
  const ExchangeModels& models() const { return models_; }

  const std::vector<double>& solidsFraction2D() const { return solidsFraction2D_; }  ///< per cell
  const std::vector<double>& gasFraction() const { return gasFraction_; }            ///< per cell
  /// Cells whose translated gas fraction left [minGasFraction, maxGasFraction] in step 1.
  std::size_t clampedCellCount() const { return clampedCellCount_; }

  const std::vector<double>& particleForce() const { return particleForce_; }  ///< 3 per particle
  const std::vector<double>& particleDragCoefficient() const { return dragCoefficient_; }  ///< K_i
  const std::vector<double>& implicitCoefficient() const {
    return implicitCoefficient_;
  }                                                                              ///< /cell
  const std::vector<double>& explicitSource() const { return explicitSource_; }  ///< 3 per cell
  /// min_i rho_i V_i / K_i [s], the gas-particle time-scale that bounds an explicit coupling step
  /// (section 4); infinite without densities or particles.
  double dragRelaxationTime() const { return dragRelaxationTime_; }

  /// sum_c V_c (explicitSource_c - implicitCoefficient_c U_c) [N]: the momentum per second the
  /// gas at velocity U (3 per cell) receives.
  Eigen::Vector3d totalMomentumSource(Span<const double> gasVelocity) const;

 private:
  std::size_t checkParticles(const ParticlesView& particles) const;
  /// The diameters of particles [first, first + count) into `diameter`; throws InputError for the
  /// first one outside the grid or with a bad diameter.
  void checkedDiameters(const ParticlesView& particles, std::size_t first, std::size_t count,
                        double* diameter) const;
  [[noreturn, gnu::cold, gnu::noinline]] void failForce(const ParticlesView& particles,
                                                        std::size_t first, std::size_t count) const;
  [[noreturn, gnu::cold, gnu::noinline]] void failParticle(const ParticlesView& particles,
                                                           std::size_t i) const;

  UniformGrid grid_;
  ExchangeConfig config_;
  ExchangeModels models_;
  double maxDiameter_;  // smallest in-plane (2D) or any (3D) cell spacing

  // per cell
  std::vector<double> solidsFraction2D_;
  std::vector<double> gasFraction_;
  std::vector<double> implicitCoefficient_;
  std::vector<double> explicitSource_;
  // working copies, packed per cell so that a stencil cell is one cache line read and one written
  // (the layout src/exchange_kernels.hpp reads)
  struct alignas(64) CellState {
    double gasVelocity[3];
    double gasFraction;
    double pressureGradient[3];
    double unused = 0.0;
  };
  struct alignas(32) CellSource {
    double dragCoefficient = 0.0;          // sum_i w_ic K_i
    double momentum[3] = {0.0, 0.0, 0.0};  // sum_i w_ic K_i v_i
  };
  std::vector<double> cellArea_;    // sum_i w_ic pi d_i^2 / 4 [m^2] (2D grids only)
  std::vector<double> cellVolume_;  // sum_i w_ic V_i [m^3]
  std::vector<CellState> cellState_;
  std::vector<CellSource> cellSource_;
  std::vector<double> smoothedGasVelocity_;  // S U, 3 per cell (with a smoothing only)
  std::vector<double> gasShare_;  // per cell, the coupling's share (not conservative only)
  CentreCounting ownCell_;        // the cell of a particle's centre, for the coupling's share
  // per batch of particles in both steps (fixed size, about 20 kB, not per particle)
  struct Batch {
    static constexpr std::size_t size = StencilBatch::capacity;
    StencilBatch stencils;
    // per particle: u_g - v (3), 0, - V grad P (+ V div tau) (3), 0
    alignas(64) std::array<double, 8 * size> terms;
    std::array<double, size> diameter, volume;                                // d_i, V_i
    std::array<double, size> gasFraction, slipSpeed, betaOverSolidsFraction;  // the drag law's
    std::array<double, size> gasReaction;  // K_i times its gas share (coupling not conservative)
    StencilBatch own;                      // each particle's own cell (idem)
  };
  std::unique_ptr<Batch> batch_;
  std::array<double, 3 * Batch::size> batchLower_, batchUpper_;  // the grid box, per coordinate
  std::size_t clampedCellCount_ = 0;
  std::vector<unsigned char> clamped_;  // per cell, of the last step 1
  static constexpr std::size_t notCounted = std::size_t(-1);
  std::size_t countedParticles_ = notCounted;  // particles of the last step 1
  // per particle
  std::vector<double> particleForce_;
  std::vector<double> dragCoefficient_;
  double dragRelaxationTime_ = infinity;
};

}  // namespace lecosim::coupler
