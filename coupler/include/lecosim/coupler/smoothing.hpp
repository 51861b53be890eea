// lecosim::coupler - smoothing of per-cell fields over a length (issue 16 item 5): the solids
// averaged onto the grid before the porosity strategy, the momentum exchange distributed onto it,
// and (to keep the exchange momentum-conserving) the gas velocity the particles see.
//
// A smoothing is a linear operator S on the cells of a uniform grid with
//   * sum_c (S f)_c = sum_c f_c (conservation; the grid boundary is a wall: no flux through it),
//   * S 1 = 1 (a uniform field stays uniform), (S f)_c within [min f, max f] (bounded),
//   * S symmetric (S^T = S): the gas velocity interpolated from S U meets the sources smoothed by
//     S, so the gas receives exactly minus the drag the particles receive (docs/coupler.md 5,
//     Smoothing),
//   * no change in a direction the particles do not move in (z of a 2D grid) or that has one cell.
#pragma once

#include <cstddef>

#include "lecosim/coupler/grid.hpp"
#include "lecosim/coupler/registry.hpp"

namespace lecosim::coupler {

class Smoothing {
 public:
  virtual ~Smoothing() = default;
  /// Throws InputError (keyword smoothingLength) if the smoothing cannot be done on `grid`.
  virtual void check(const UniformGrid& grid) const = 0;
  /// Smooths in place `components` (1 to 8) per-cell fields stored interleaved: component m of
  /// cell c is data[c * components + m]. Allocates nothing.
  virtual void smooth(const UniformGrid& grid, double* data, int components) const = 0;
  /// Whether smooth() leaves every field as it is ("none", or a length of 0).
  virtual bool isIdentity() const = 0;
  /// How many cells away, along `direction` of `grid`, a smoothed cell's value depends on values
  /// (0 for none): the rows of the neighbours a block of a decomposed grid needs (BlockExchange).
  virtual int reach(const UniformGrid& grid, int direction) const = 0;
};

/// "none": no smoothing, the cloud-in-cell (or centre-counting) values as they are.
class NoSmoothing final : public Smoothing {
 public:
  void check(const UniformGrid&) const override {}
  void smooth(const UniformGrid&, double*, int) const override {}
  bool isIdentity() const override { return true; }
  int reach(const UniformGrid&, int) const override { return 0; }
};

/// "diffusion": the diffusion equation df/dt = laplacian f with zero flux through the walls,
/// integrated to t = L^2 / 2, so that a field concentrated in one cell away from the walls spreads
/// to a second moment of L^2 in each smoothed direction: L (smoothingLength) is the standard
/// deviation of the equivalent Gaussian kernel. Discretely, direction by direction, n explicit
/// steps f_i += r (f_{i-1} - 2 f_i + f_{i+1}) with r = L^2 / (2 n h^2) <= 1/4 (each step adds
/// 2 r h^2 to the variance, exactly; r <= 1/4 keeps every Fourier mode decaying monotonically)
/// and n = ceil(2 L^2 / h^2); at a wall the missing neighbour's flux is zero.
class DiffusionSmoothing final : public Smoothing {
 public:
  /// length: L [m], >= 0.
  explicit DiffusionSmoothing(double length);
  /// Refuses a length that needs more than maxPassesPerDirection steps in a smoothed direction.
  void check(const UniformGrid& grid) const override;
  void smooth(const UniformGrid& grid, double* data, int components) const override;
  bool isIdentity() const override { return length_ == 0.0; }
  /// One cell per explicit step.
  int reach(const UniformGrid& grid, int direction) const override {
    return passes(grid, direction).count;
  }

  double length() const { return length_; }
  /// The explicit steps in one direction: their number and r.
  struct Passes {
    int count = 0;
    double coefficient = 0.0;  // r = D dt / h^2
  };
  /// Steps in `direction` on `grid` (none in a direction with one cell or, in 2D, in z).
  Passes passes(const UniformGrid& grid, int direction) const;
  /// Largest number of steps per direction (L at most 4 cell spacings): beyond it, the kernel is
  /// wider than the 2-3 d_p it is meant for by far, and the cost grows as (L/h)^2.
  static constexpr int maxPassesPerDirection = 32;

 private:
  double length_;
};

/// Built-in smoothings: "diffusion", "none"; the argument is smoothingLength [m].
Registry<Smoothing, double> smoothings();

}  // namespace lecosim::coupler
