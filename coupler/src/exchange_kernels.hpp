// lecosim::coupler (internal) - the loops of an exchange over a batch of particles: the checks,
// the gas at the particles and the terms of eq. (1), the forces, and the drag reaction to the
// cells. Each cell's values are one aligned block, so a cell is one or two vector loads,
// multiplies and adds (AVX2 where the processor has it, SSE2 otherwise; no contraction into FMA:
// the same results on every x86-64).
#pragma once

#include <cstddef>

#include "lecosim/coupler/averaging.hpp"

namespace lecosim::coupler::kernels {

/// Whether the particles' `values` (3 per particle, flat: 3 count values) all lie in [lower[j],
/// upper[j]] (j indexes the flat values: the bounds repeat every 3; +-inf for a coordinate not
/// checked) and the sizes (count values) times `factor` in (0, largest]; those diameters into
/// `diameter`. NaN fails.
bool inside(const double* values, const double* lower, const double* upper, const double* size,
            double factor, double largest, std::size_t count, double* diameter);

/// The solids: volume[c_k] += w_k V_b and, if `area` is given (2D), area[c_k] += w_k A_b over the
/// stencil of particle b with diameter d_b (V_b = pi d_b^3/6, A_b = pi d_b^2/4), for b < count.
void deposit(const StencilBatch& stencils, const double* diameter, std::size_t count,
             double* volume, double* area);

/// The terms of eq. (1) of a batch, per particle b: block[8 b, 8 b + 8) = u_g - v (3), 0, and
/// - V_b grad P (3), 0; volume, |u_g - v|, eps_g.
struct ParticleTerms {
  double* block;
  double* volume;
  double* slipSpeed;
  double* gasFraction;
};

/// The gas of cell c as the particles see it is gas[8 c, 8 c + 8), 64-byte aligned (Exchange's
/// CellState): u_g (3), eps_g, grad P (3), 0. Interpolates it to each particle b < count with its
/// stencil (area-weighted averaging, Fig. 1) and writes the terms of eq. (1); velocity holds 3
/// values per particle.
void particleTerms(const double* gas, const StencilBatch& stencils, const double* velocity,
                   const double* diameter, std::size_t count, const ParticleTerms& out);

/// K[b] = volume[b] betaOverSolidsFraction[b] and force[3 b + d] = K[b] slip_d + otherForce_d
/// (eq. 1 without gravity), for b < count; `relaxation` becomes the smaller of itself and
/// min density[b] volume[b] / K[b] over K[b] > 0 (density may be null: skipped). Returns whether
/// every K and force is finite.
bool forces(const ParticleTerms& terms, const double* betaOverSolidsFraction, const double* density,
            std::size_t count, double* K, double* force, double& relaxation);

/// The drag reaction collected in cell c is sources[4 c, 4 c + 4), 32-byte aligned (Exchange's
/// CellSource): sum w K, sum w K v (3). sources[4 c_k ...] += w_k K_b (1, v_b) over the stencil of
/// particle b, for b < count; velocity holds 3 values per particle.
void distribute(const StencilBatch& stencils, const double* K, const double* velocity,
                std::size_t count, double* sources);

}  // namespace lecosim::coupler::kernels
