#include "lecosim/coupler/drag.hpp"

#include <cassert>
#include <cmath>

#include "simd.hpp"

namespace lecosim::coupler {

double roweDragCoefficient(double reynolds, double gasFraction) {
  return roweDragCoefficientTimesReynolds(reynolds, gasFraction) / reynolds;
}

void DragLaw::batchBetaOverSolidsFraction(const DragBatch& batch, double* out) const {
  for (std::size_t i = 0; i < batch.count; ++i)
    out[i] = betaOverSolidsFraction({batch.gasFraction[i], batch.slipSpeed[i], batch.diameter[i],
                                     batch.gasDensity, batch.gasViscosity});
}

double WenYu::betaOverSolidsFraction(const DragInput& in) const {
  assert(in.gasFraction > 0.0 && in.gasFraction <= 1.0 && in.diameter > 0.0);
  // eq. (4) divided by eps_s, with C_D rho_g |v| / d_p = (C_D Re_p) mu_g / d_p^2
  return formula(in.gasFraction, in.slipSpeed, in.diameter, in.gasDensity, in.gasViscosity);
}

namespace {

// The batch loop, vectorised (this file is compiled with -fno-trapping-math, which lets the
// compiler evaluate both sides of the formula's selects, and -ffp-contract=off, which keeps every
// lane's arithmetic that of the scalar formula, bit for bit); with AVX2 where the processor has
// it, SSE2 otherwise (GCC's target_clones picks at load time).
LECOSIM_VECTOR_CLONES
void wenYuBatch(const double* __restrict eps, const double* __restrict slip,
                const double* __restrict d, double rho, double mu, std::size_t count,
                double* __restrict out) {
#pragma omp simd
  for (std::size_t i = 0; i < count; ++i) out[i] = WenYu::formula(eps[i], slip[i], d[i], rho, mu);
}

}  // namespace

void WenYu::batchBetaOverSolidsFraction(const DragBatch& batch, double* out) const {
  wenYuBatch(batch.gasFraction, batch.slipSpeed, batch.diameter, batch.gasDensity,
             batch.gasViscosity, batch.count, out);
}

double Gidaspow::betaOverSolidsFraction(const DragInput& in) const {
  if (in.gasFraction >= ergunLimit) return WenYu().betaOverSolidsFraction(in);
  const double solidsFraction = 1.0 - in.gasFraction;
  return 150.0 * solidsFraction * in.gasViscosity / (in.gasFraction * in.diameter * in.diameter) +
         1.75 * in.gasDensity * in.slipSpeed / in.diameter;
}

Registry<DragLaw> dragLaws() {
  Registry<DragLaw> table("drag law", "dragLaw");
  table.add("Gidaspow", factoryOf<Gidaspow, DragLaw>());
  table.add("WenYu", factoryOf<WenYu, DragLaw>());
  return table;
}

}  // namespace lecosim::coupler
