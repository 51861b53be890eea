#include "lecosim/coupler/smoothing.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "lecosim/coupler/error.hpp"
#include "simd.hpp"

namespace lecosim::coupler {
namespace {

const char* const axisName[3] = {"x", "y", "z"};

// One explicit diffusion step, in place, f_i += r ((f_{i-1} - f_i) + (f_{i+1} - f_i)) from the old
// values, with no flux through the walls (the missing neighbour is the cell itself). The flux
// between two cells enters both with opposite signs, so the sum changes by round-off only.

// Along x, the contiguous direction: `count` cells of C values; the old values of the cell before
// are kept per component.
template <int C>
[[gnu::always_inline]] inline void diffuseAlongX(double* f, std::size_t count, double r) {
  double left[C];
  for (int m = 0; m < C; ++m) left[m] = f[m];  // at the wall: the cell itself
  for (std::size_t i = 0; i + 1 < count; ++i) {
    double* cell = f + i * C;
    for (int m = 0; m < C; ++m) {
      const double centre = cell[m], right = cell[m + C];
      cell[m] = centre + r * ((left[m] - centre) + (right - centre));
      left[m] = centre;
    }
  }
  double* last = f + (count - 1) * C;
  for (int m = 0; m < C; ++m) last[m] += r * (left[m] - last[m]);  // at the wall: no right flux
}

LECOSIM_VECTOR_CLONES
void diffuseAlongX(double* f, std::size_t count, int components, double r) {
  switch (components) {
    case 1:
      return diffuseAlongX<1>(f, count, r);
    case 2:
      return diffuseAlongX<2>(f, count, r);
    case 3:
      return diffuseAlongX<3>(f, count, r);
    case 4:
      return diffuseAlongX<4>(f, count, r);
    default:
      for (int m = 0; m < components; ++m) {  // one component at a time, `components` apart
        double left = f[m];
        for (std::size_t i = 0; i < count; ++i) {
          double& cell = f[i * components + m];
          const double centre = cell;
          const double right = i + 1 < count ? f[(i + 1) * components + m] : centre;
          cell = centre + r * ((left - centre) + (right - centre));
          left = centre;
        }
      }
  }
}

// One row of `width` values between the old values of the row before (`previous`, which then
// receives this row's old values) and the row after; independent per value: vectorised.
[[gnu::always_inline]] inline void diffuseRow(double* __restrict row, double* __restrict previous,
                                              const double* __restrict next, std::size_t width,
                                              double r) {
  for (std::size_t q = 0; q < width; ++q) {
    const double centre = row[q];
    row[q] = centre + r * ((previous[q] - centre) + (next[q] - centre));
    previous[q] = centre;
  }
}

// Across rows: `count` rows of `width` values, `step` values apart, in chunks of the row.
LECOSIM_VECTOR_CLONES
void diffuseAcrossRows(double* f, std::size_t count, std::size_t width, std::size_t step,
                       double r) {
  constexpr std::size_t chunk = 512;  // values of the row before, on the stack (4 kB)
  double previous[chunk];
  for (std::size_t first = 0; first < width; first += chunk) {
    const std::size_t w = std::min(chunk, width - first);
    double* row = f + first;
    std::copy_n(row, w, previous);  // the row before the first: at the wall, the row itself
    for (std::size_t j = 0; j + 1 < count; ++j, row += step)
      diffuseRow(row, previous, row + step, w, r);
    for (std::size_t q = 0; q < w; ++q) row[q] += r * (previous[q] - row[q]);  // at the wall
  }
}

int passesNeeded(double length, double spacing) {
  // each step adds at most 2 * (1/4) h^2 to the variance L^2
  return static_cast<int>(std::ceil(2.0 * length * length / (spacing * spacing)));
}

}  // namespace

DiffusionSmoothing::DiffusionSmoothing(double length) : length_(length) {
  requireRange("smoothingLength", length, 0.0, infinity, "m", Bound::closed, Bound::open);
}

DiffusionSmoothing::Passes DiffusionSmoothing::passes(const UniformGrid& grid,
                                                      int direction) const {
  if (direction >= grid.dimension() || grid.cells()[direction] < 2 || length_ == 0.0) return {};
  const double h = grid.spacing()[direction];
  Passes p;
  p.count = passesNeeded(length_, h);
  p.coefficient = length_ * length_ / (2.0 * p.count * h * h);
  return p;
}

void DiffusionSmoothing::check(const UniformGrid& grid) const {
  for (int d = 0; d < grid.dimension(); ++d) {
    if (grid.cells()[d] < 2) continue;
    const double h = grid.spacing()[d];
    const int needed = passesNeeded(length_, h);
    if (needed > maxPassesPerDirection)
      failInput("smoothingLength", formatValue(length_) + " [m]",
                "must be at most 4 cell spacings in each smoothed direction, here " +
                    formatValue(4.0 * h) + " m (d" + axisName[d] + " = " + formatValue(h) +
                    " m); it would take " + std::to_string(needed) + " diffusion steps, at most " +
                    std::to_string(maxPassesPerDirection));
  }
}

void DiffusionSmoothing::smooth(const UniformGrid& grid, double* data, int components) const {
  assert(components >= 1 && components <= 8);
  const UniformGrid::Index& n = grid.cells();
  const std::size_t row = n[0] * components, plane = n[1] * row;
  const Passes x = passes(grid, 0), y = passes(grid, 1), z = passes(grid, 2);
  for (int pass = 0; pass < x.count; ++pass)
    for (std::size_t line = 0; line < n[1] * n[2]; ++line)
      diffuseAlongX(data + line * row, n[0], components, x.coefficient);
  for (int pass = 0; pass < y.count; ++pass)
    for (std::size_t k = 0; k < n[2]; ++k)
      diffuseAcrossRows(data + k * plane, n[1], row, row, y.coefficient);
  for (int pass = 0; pass < z.count; ++pass)
    diffuseAcrossRows(data, n[2], plane, plane, z.coefficient);
}

Registry<Smoothing, double> smoothings() {
  Registry<Smoothing, double> table("smoothing", "smoothing");
  table.add("diffusion",
            [](double length) { return std::make_unique<DiffusionSmoothing>(length); });
  table.add("none", [](double) { return std::make_unique<NoSmoothing>(); });
  return table;
}

}  // namespace lecosim::coupler
