// lecosim::coupler - what the gas receives of the drag the particles receive (eq. 22's last term):
// "conservative" (exactly minus the particles' drag) or "paper", van Wachem et al.'s 2D gas, which
// experiences fewer particles than the bed holds (section 2.3; docs/coupler.md section 9).
#pragma once

#include "lecosim/coupler/registry.hpp"

namespace lecosim::coupler {

class Coupling {
 public:
  virtual ~Coupling() = default;
  /// Whether the gas receives exactly minus the particles' drag everywhere (share 1).
  virtual bool conservative() const = 0;
  /// The share of a particle's drag reaction that the gas receives, from the cell holding the
  /// particle's centre: the gas fraction there (eps_g as the gas sees it, after the clamp) and the
  /// solids fraction as counted (solidsFraction2D: the disc-area fraction on 2D grids, the sphere
  /// volume fraction on 3D grids; > 0 in a particle's own cell).
  virtual double gasShare(double gasFraction, double countedSolidsFraction) const = 0;
};

/// "conservative": the gas receives exactly minus the drag on the particles (share 1).
class ConservativeCoupling final : public Coupling {
 public:
  bool conservative() const override { return true; }
  double gasShare(double, double) const override { return 1.0; }
};

/// "paper": the share (1 - eps_g) / solidsFraction2D = (1 - eps_3D) / (1 - eps_2D), the solids the
/// gas experiences (eqs. 17-19) per solids the 2D particles are: eq. (17) gives k sqrt(s), eq. (19)
/// nu k sqrt(s), s the disc-area fraction; strategies that count sphere volumes in the cell depth
/// dz on a 2D grid (XuYu, "3D") give (2/3) d_p / dz; on a 3D grid the counted fraction is the
/// volume fraction and "3D" gives 1 (the paper's loss does not arise).
class PaperCoupling final : public Coupling {
 public:
  bool conservative() const override { return false; }
  double gasShare(double gasFraction, double countedSolidsFraction) const override {
    return (1.0 - gasFraction) / countedSolidsFraction;
  }
};

/// Built-in couplings: "conservative", "paper".
Registry<Coupling> couplings();

}  // namespace lecosim::coupler
