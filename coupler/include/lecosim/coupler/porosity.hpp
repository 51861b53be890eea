// lecosim::coupler - porosity strategies: from the solids counted in a cell to the gas fraction
// the gas sees (section 2.3), and the number of particles each strategy puts in a bed (5.3).
#pragma once

#include <memory>
#include <string>

#include "lecosim/coupler/registry.hpp"

namespace lecosim::coupler {

// ---- the formulas (solidsFraction2D = 1 - eps_2D is the disc-area fraction) ----

/// Hoomans, eq. (17): eps_3D = 1 - 2 / sqrt(pi sqrt 3) (1 - eps_2D)^(3/2).
double hoomansGasFraction(double solidsFraction2D);

/// Eq. (19): eps_3D = 1 - nu 2 / sqrt(pi sqrt 3) (1 - eps_2D)^(3/2); eq. (17) is nu = 1.
double hoomansFitGasFraction(double solidsFraction2D, double nu);

/// Eq. (20): nu = (1 - eps_3D,experimental minimum) / (1 - eps_3D,theoretical minimum).
double nuFromPackings(double minGasFractionExperimental, double minGasFractionTheoretical);

/// Inverse of eq. (17): the 2D solids (disc-area) fraction that eq. (17) translates to
/// `solidsFraction3D`.
double hoomansSolidsFraction2D(double solidsFraction3D);

/// Xu & Yu, eq. (18): eps_3D = 1 - sum V_i / (dx dy depth).
double xuYuGasFraction(double solidsVolume, double cellArea, double depth);

// ---- particle counts (section 5.3) ----

/// A bed to be filled: the paper's Table 1 by default.
struct BedSpec {
  double width = 0.0898;               ///< D_T [m], > 0
  double height = 0.09;                ///< H_mf [m], > 0
  double depth = 0.008;                ///< column depth [m], > 0 (only the "3D" strategy uses it)
  double particleDiameter = 1.545e-3;  ///< d_p [m], > 0
  double solidsFraction3D = 0.525;     ///< eps_s,mf [-], in (0, fccPackingFraction]
  void validate() const;
};

/// Number of 2D particles whose disc-area fraction, translated by eq. (17), is the bed's 3D solids
/// fraction: N = (1 - eps_2D) W H / (pi d_p^2 / 4) with 1 - eps_2D = hoomansSolidsFraction2D(eps_s)
/// (3108.6 for Table 1; the paper's 3110).
double hoomansParticleCount2D(const BedSpec& bed);

/// Number of 2D particles that fill W x H at the ideal (hexagonal) disc packing:
/// N = pi / (2 sqrt 3) W H / (pi d_p^2 / 4) (3909.6 for Table 1; the paper has 4080, see
/// docs/coupler.md).
double idealPackingParticleCount2D(const BedSpec& bed);

// ---- strategies ----

/// The solids one cell holds, as averaged from the particles.
struct CellSolids {
  double solidsFraction2D;  ///< sum of weighted disc areas / (dx dy) [-] (2D grids; 0 in 3D)
  double solidsVolume;      ///< sum of weighted sphere volumes [m^3]
  double cellArea;          ///< dx dy [m^2]
  double cellVolume;        ///< dx dy dz [m^3]
};

/// Parameters of the porosity strategies (each reads only its own).
struct PorosityParameters {
  double nu = 0.89;    ///< eq. (19)-(20) factor [-], in (0, 1/fccPackingFraction]; strategy B
  double depth = 0.0;  ///< eq. (18) depth [m], >= 0; 0: each particle's own d_p (the paper's
                       ///< dx dy d_p), i.e. eps_3D = 1 - 2/3 (1 - eps_2D); strategy XuYu
};

class PorosityStrategy {
 public:
  virtual ~PorosityStrategy() = default;
  /// Gas fraction the gas sees (before the clamp; may leave [0, 1] in crowded cells).
  virtual double gasFraction(const CellSolids& cell) const = 0;
  /// Number of particles this strategy puts in `bed` (real; round it to place particles).
  virtual double particleCount(const BedSpec& bed) const = 0;
  /// Whether the strategy translates a 2D area fraction and so needs a 2D grid (nz = 1).
  virtual bool needs2DGrid() const { return true; }
};

/// "A" (nu = 1, eq. 17, hoomansParticleCount2D), "B" (nu given, eq. 19, the same count: the paper
/// runs A and B with 3110 particles) and "C" (nu = 1, eq. 17, idealPackingParticleCount2D).
class Hoomans final : public PorosityStrategy {
 public:
  enum class Count { fromEq17, idealPacking };
  Hoomans(double nu, Count count);
  double gasFraction(const CellSolids& cell) const override;
  double particleCount(const BedSpec& bed) const override;

 private:
  double nu_;
  Count count_;
};

/// "XuYu", eq. (18): count from the inverse of eq. (18), N = eps_s W H depth / V_p.
class XuYu final : public PorosityStrategy {
 public:
  explicit XuYu(double depth);
  double gasFraction(const CellSolids& cell) const override;
  double particleCount(const BedSpec& bed) const override;

 private:
  double depth_;
};

/// "3D": the true volume fraction of the spheres, eps_g = 1 - sum V_i / (dx dy dz); works on 2D
/// and 3D grids; count N = eps_s W H depth / V_p (the real column).
class TrueVolumeFraction final : public PorosityStrategy {
 public:
  double gasFraction(const CellSolids& cell) const override;
  double particleCount(const BedSpec& bed) const override;
  bool needs2DGrid() const override { return false; }
};

/// Built-in strategies: "3D", "A", "B", "C", "XuYu". Parameters are validated on creation.
Registry<PorosityStrategy, const PorosityParameters&> porosityStrategies();

}  // namespace lecosim::coupler
