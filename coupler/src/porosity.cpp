#include "lecosim/coupler/porosity.hpp"

#include <algorithm>
#include <cmath>

#include "lecosim/coupler/geometry.hpp"

namespace lecosim::coupler {

double hoomansGasFraction(double solidsFraction2D) {
  return hoomansFitGasFraction(solidsFraction2D, 1.0);
}

double hoomansFitGasFraction(double solidsFraction2D, double nu) {
  // eq. (19); a negative count cannot occur, but guard the power against round-off below 0
  const double s = std::max(solidsFraction2D, 0.0);
  return 1.0 - nu * hoomansPrefactor * s * std::sqrt(s);
}

double nuFromPackings(double minGasFractionExperimental, double minGasFractionTheoretical) {
  return (1.0 - minGasFractionExperimental) / (1.0 - minGasFractionTheoretical);  // eq. (20)
}

double hoomansSolidsFraction2D(double solidsFraction3D) {
  return std::pow(solidsFraction3D / hoomansPrefactor, 2.0 / 3.0);  // eq. (17) solved
}

double xuYuGasFraction(double solidsVolume, double cellArea, double depth) {
  return 1.0 - solidsVolume / (cellArea * depth);  // eq. (18)
}

void BedSpec::validate() const {
  requireRange("bed width", width, 0.0, infinity, "m", Bound::open, Bound::open);
  requireRange("bed height", height, 0.0, infinity, "m", Bound::open, Bound::open);
  requireRange("bed depth", depth, 0.0, infinity, "m", Bound::open, Bound::open);
  requireRange("bed particleDiameter", particleDiameter, 0.0, infinity, "m", Bound::open,
               Bound::open);
  requireRange("bed solidsFraction3D", solidsFraction3D, 0.0, fccPackingFraction, "-", Bound::open);
}

double hoomansParticleCount2D(const BedSpec& bed) {
  bed.validate();
  return hoomansSolidsFraction2D(bed.solidsFraction3D) * bed.width * bed.height /
         discArea(bed.particleDiameter);
}

double idealPackingParticleCount2D(const BedSpec& bed) {
  bed.validate();
  return hexagonalPackingFraction * bed.width * bed.height / discArea(bed.particleDiameter);
}

Hoomans::Hoomans(double nu, Count count) : nu_(nu), count_(count) {
  // nu * fccPackingFraction is the densest solids fraction eq. (19) can return: at most 1
  requireRange("nu", nu, 0.0, 1.0 / fccPackingFraction, "-", Bound::open);
}

double Hoomans::gasFraction(const CellSolids& cell) const {
  return hoomansFitGasFraction(cell.solidsFraction2D, nu_);
}

double Hoomans::particleCount(const BedSpec& bed) const {
  return count_ == Count::fromEq17 ? hoomansParticleCount2D(bed) : idealPackingParticleCount2D(bed);
}

XuYu::XuYu(double depth) : depth_(depth) {
  requireRange("depth", depth, 0.0, infinity, "m", Bound::closed, Bound::open);
}

double XuYu::gasFraction(const CellSolids& cell) const {
  // depth 0: each sphere in a slab of its own diameter, V_i / (dx dy d_i) = 2/3 A_i / (dx dy)
  return depth_ > 0.0 ? xuYuGasFraction(cell.solidsVolume, cell.cellArea, depth_)
                      : 1.0 - 2.0 / 3.0 * cell.solidsFraction2D;
}

double XuYu::particleCount(const BedSpec& bed) const {
  bed.validate();
  const double depth = depth_ > 0.0 ? depth_ : bed.particleDiameter;
  return bed.solidsFraction3D * bed.width * bed.height * depth / sphereVolume(bed.particleDiameter);
}

double TrueVolumeFraction::gasFraction(const CellSolids& cell) const {
  return 1.0 - cell.solidsVolume / cell.cellVolume;
}

double TrueVolumeFraction::particleCount(const BedSpec& bed) const {
  bed.validate();
  return bed.solidsFraction3D * bed.width * bed.height * bed.depth /
         sphereVolume(bed.particleDiameter);
}

Registry<PorosityStrategy, const PorosityParameters&> porosityStrategies() {
  using Parameters = const PorosityParameters&;
  Registry<PorosityStrategy, Parameters> table("porosity strategy", "porosity");
  table.add("3D", [](Parameters) { return std::make_unique<TrueVolumeFraction>(); });
  table.add("A",
            [](Parameters) { return std::make_unique<Hoomans>(1.0, Hoomans::Count::fromEq17); });
  table.add("B",
            [](Parameters p) { return std::make_unique<Hoomans>(p.nu, Hoomans::Count::fromEq17); });
  table.add(
      "C", [](Parameters) { return std::make_unique<Hoomans>(1.0, Hoomans::Count::idealPacking); });
  table.add("XuYu", [](Parameters p) { return std::make_unique<XuYu>(p.depth); });
  return table;
}

}  // namespace lecosim::coupler
