#include "exchange_kernels.hpp"

#include <cfloat>
#include <cmath>
#include <type_traits>

#include "lecosim/coupler/geometry.hpp"
#include "simd.hpp"

namespace lecosim::coupler::kernels {
namespace {

using simd::Four;

// the particle's velocity as four values (the fourth 0), never reading beyond its three
inline Four velocityOf(const double* v) { return Four{v[0], v[1], v[2], 0.0}; }

// The loops over a batch with its stencils' size as a constant (1, 4, 8: unrolled), or any
// (Size 0): one dispatch per batch.
template <class Loop>
[[gnu::always_inline]] inline void withSize(int size, Loop loop) {
  switch (size) {
    case 1:
      return loop(std::integral_constant<int, 1>());
    case 4:
      return loop(std::integral_constant<int, 4>());
    case 8:
      return loop(std::integral_constant<int, 8>());
    default:
      return loop(std::integral_constant<int, 0>());
  }
}

}  // namespace

template <bool Area>
[[gnu::always_inline]] inline void depositAll(const StencilBatch& stencils, const double* diameter,
                                              std::size_t count, double* volume, double* area) {
  withSize(
      stencils.size, [&](auto constant) __attribute__((always_inline)) {
        const int size = decltype(constant)::value > 0 ? decltype(constant)::value : stencils.size;
        for (std::size_t b = 0; b < count; ++b) {
          const double d = diameter[b], V = sphereVolume(d);
          for (int k = 0; k < size; ++k) volume[stencils.cell[k][b]] += stencils.weight[k][b] * V;
          if (Area) {
            const double A = discArea(d);
            for (int k = 0; k < size; ++k) area[stencils.cell[k][b]] += stencils.weight[k][b] * A;
          }
        }
      });
}

LECOSIM_VECTOR_CLONES
void deposit(const StencilBatch& stencils, const double* diameter, std::size_t count,
             double* volume, double* area) {
  if (area)
    depositAll<true>(stencils, diameter, count, volume, area);
  else
    depositAll<false>(stencils, diameter, count, volume, nullptr);
}

LECOSIM_VECTOR_CLONES
bool inside(const double* values, const double* lower, const double* upper, const double* size,
            double factor, double largest, std::size_t count, double* diameter) {
  int bad = 0;
  for (std::size_t j = 0; j < 3 * count; ++j)
    bad |= int(!(values[j] >= lower[j])) | int(!(values[j] <= upper[j]));
  for (std::size_t b = 0; b < count; ++b) {
    const double d = factor * size[b];
    diameter[b] = d;
    bad |= int(!(d > 0.0)) | int(!(d <= largest));
  }
  return bad == 0;
}

LECOSIM_VECTOR_CLONES
void particleTerms(const double* gas, const StencilBatch& stencils, const double* velocity,
                   const double* diameter, std::size_t count, const ParticleTerms& out) {
  withSize(
      stencils.size, [&](auto constant) __attribute__((always_inline)) {
        const int size = decltype(constant)::value > 0 ? decltype(constant)::value : stencils.size;
        for (std::size_t b = 0; b < count; ++b) {
          Four low = {0.0, 0.0, 0.0, 0.0}, high = low;  // u_g and eps_g; grad P and 0
          for (int k = 0; k < size; ++k) {
            const double w = stencils.weight[k][b];
            const double* cell = gas + 8 * std::size_t(stencils.cell[k][b]);
            low += w * simd::load(cell);
            high += w * simd::load(cell + 4);
          }
          const double volume = sphereVolume(diameter[b]);
          Four slip = low - velocityOf(velocity + 3 * b);  // lane 3: eps_g
          const double eps = slip[3];
          slip[3] = 0.0;
          const Four squares = slip * slip;
          out.volume[b] = volume;
          out.slipSpeed[b] = std::sqrt((squares[0] + squares[1]) + squares[2]);
          out.gasFraction[b] = eps;
          simd::store(out.block + 8 * b, slip);
          simd::store(out.block + 8 * b + 4, -volume * high);  // eq. (1): - V_p grad P; off, 0
        }
      });
}

LECOSIM_VECTOR_CLONES
bool forces(const ParticleTerms& terms, const double* betaOverSolidsFraction, const double* density,
            std::size_t count, double* K, double* force, double& relaxation) {
  // x - x is +0 (all bits 0) where x is finite, NaN (exponent bits set) for inf and NaN; OR-ed
  simd::FourIndices notFinite = {0, 0, 0, 0};
  for (std::size_t b = 0; b < count; ++b) {
    const double k = terms.volume[b] * betaOverSolidsFraction[b];
    K[b] = k;
    const Four f = k * simd::load(terms.block + 8 * b) + simd::load(terms.block + 8 * b + 4);
    notFinite |= simd::bitsOf((f - f) + (k - k));
    double* out = force + 3 * b;
    out[0] = f[0];
    out[1] = f[1];
    out[2] = f[2];
  }
  if (density)
    for (std::size_t b = 0; b < count; ++b) {
      const double k = K[b];
      const double t = k > 0.0 ? density[b] * terms.volume[b] / (k > 0.0 ? k : 1.0) : relaxation;
      relaxation = t < relaxation ? t : relaxation;
    }
  return (notFinite[0] | notFinite[1] | notFinite[2]) == 0;
}

LECOSIM_VECTOR_CLONES
void distribute(const StencilBatch& stencils, const double* K, const double* velocity,
                std::size_t count, double* sources) {
  withSize(
      stencils.size, [&](auto constant) __attribute__((always_inline)) {
        const int size = decltype(constant)::value > 0 ? decltype(constant)::value : stencils.size;
        for (std::size_t b = 0; b < count; ++b) {
          const double* v = velocity + 3 * b;
          const Four reaction = {1.0, v[0], v[1], v[2]};
          for (int k = 0; k < size; ++k) {
            double* cell = sources + 4 * std::size_t(stencils.cell[k][b]);
            simd::store(cell, simd::load(cell) + (stencils.weight[k][b] * K[b]) * reaction);
          }
        }
      });
}

}  // namespace lecosim::coupler::kernels
