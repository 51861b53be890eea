#pragma once
// Internal, part of EngineD (engine_d.hpp): the end of the step: positions at t_end (continuous
// across periodic faces: the wraps of the step undone), velocities and spins written into the
// caller's arrays (in its order), the per-particle history (if the caller keeps one), the
// particles at rest falling asleep into the next step, the kinetic energies summed, and every
// particle checked against every wall (escapes, a bug if ever non-zero).
#include <algorithm>
#include <string>

#include "engine_d.hpp"

namespace lecosim::collision::detail {

/// The particles' values out, in the caller's order: every index (Listed = false; Sleeping: the
/// particles kept asleep through the step are skipped, their values are those the caller has), or
/// the sorted caller indices in callers_ (Listed). Returns the number of particles asleep at the end
/// among those visited (and the skipped ones).
template <int D>
template <bool Listed, bool Sleeping>
inline long EngineD<D>::write_particles(const ParticleArrays& p, double t_end, WriteSums& sums) {
  // Loop invariants in locals: the stores into the caller's double arrays could alias the
  // engine's own doubles, so the compiler would reload them for every particle.
  // A box face that is a wall is an escape bound; the others are at infinity (x < -inf and
  // x > +inf are false). The loop only keeps the bounding box of the positions (two packed
  // min/max); the particles are counted one by one only if it crosses a bound (an escape: a bug).
  double esc_lo[D], esc_hi[D];
  for (int k = 0; k < D; ++k) {
    esc_lo[k] = box_.face_lo(k) ? box_.lo(k) : -kInf;
    esc_hi[k] = box_.face_hi(k) ? box_.hi(k) : kInf;
  }
  const bool unwrap = box_.any_periodic();
  const bool planes = box_.has_planes();
  const auto& walls = box_.walls();
  const std::size_t n_faces = static_cast<std::size_t>(box_.faces());
  const bool frictionless = frictionless_;
  const int n = Listed ? static_cast<int>(callers_.size()) : n_;
  const int* listed = callers_.data();
  const int* slot = order_.slots();
  const Motion<D>* motion = motion_.data();
  const Dynamics* dyn = dynamics_.data();
  const Flag* kept = kept_asleep_.data();
  double* const history = p.history;
  double ket = 0.0, ker = 0.0;
  long escapes = 0, asleep = 0;
  Vec xmin = Vec::Constant(kInf), xmax = Vec::Constant(-kInf);
  for (int a = 0; a < n; ++a) {  // in the caller's order (so are the energy sums)
    const int i = Listed ? listed[a] : a;
    const int s = slot[i];
    if constexpr (Sleeping && !Listed) {
      if (on(kept[s])) {  // asleep through the step: nothing changed
        ++asleep;
        continue;
      }
    }
    const Motion<D>& h = motion[s];
    const Dynamics& y = dyn[s];
    Vec x = h.x0 + h.v * t_end;
    xmin = xmin.cwiseMin(x);
    xmax = xmax.cwiseMax(x);
    if (planes) {
      for (std::size_t w = n_faces; w < walls.size(); ++w) {
        if ((x - walls[w].point).dot(walls[w].normal) < 0.0) ++escapes;
      }
    }
    if (unwrap) x -= shift_[s];  // the caller keeps its images: the wraps of this step undone
    for (int k = 0; k < D; ++k) {
      p.x[3 * i + k] = x[k];
      p.v[3 * i + k] = h.v[k];
    }
    const double inertia = 0.4 * y.mass * h.radius * h.radius;
    if (frictionless) {  // spins unchanged by the step: the caller's values, not written
      const double* w = p.omega + 3 * i;
      const double w2 = D == 2 ? w[2] * w[2] : w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
      ker += 0.5 * inertia * w2;
    } else if constexpr (D == 2) {
      p.omega[3 * i + 2] = y.spin.z();
      ker += 0.5 * inertia * y.spin.z() * y.spin.z();
    } else {
      for (int k = 0; k < 3; ++k) p.omega[3 * i + k] = y.spin[k];
      ker += 0.5 * inertia * y.spin.squaredNorm();
    }
    ket += 0.5 * y.mass * h.v.squaredNorm();
    bool falls_asleep = false;
    if constexpr (Sleeping) {
      // Asleep into the next step: at rest (resting-contact rule) at the step's end. It starts the
      // next steps as a particle loaded afresh would: no last partner, no collision counted, no
      // periodic wrap (its records are not touched while it sleeps).
      Prediction& e = predictions_[s];
      falls_asleep = e.state == Stillness::resting;
      if (falls_asleep) {
        motion_[s].last_partner = kNoPartner;
        e.collisions = 0;
        if (unwrap) shift_[s] = Vec::Zero();
      }
      asleep += falls_asleep;
    }
    if constexpr (Sleeping) asleep_[s] = flag(falls_asleep);
    if (history) {  // what the next step (or a rebuilt engine) starts from
      double* out = history + static_cast<std::size_t>(kHistoryValues) * i;
      for (int k = 0; k < 3; ++k) out[kHistoryCentre + k] = k < D ? h.centre[k] : 0.0;
      out[kHistoryLastCollision] = y.last_collision;
      out[kHistoryAsleep] = falls_asleep ? 1.0 : 0.0;
      const SleepRecord& z = sleep_[s];  // (meaningful only for an asleep particle: else none)
      for (int k = 0; k < 3; ++k) out[kHistorySleepKick + k] = falls_asleep ? z.kick[k] : 0.0;
      out[kHistorySupport] = !falls_asleep ? -1.0
                             : z.support >= 0 ? static_cast<double>(order_.name_of(z.support))
                                              : (z.support == kSupportLost ? -1.0 : static_cast<double>(z.support));
    }
  }
  bool outside = false;
  for (int k = 0; k < D; ++k) outside = outside || xmin[k] < esc_lo[k] || xmax[k] > esc_hi[k];
  if (outside) {  // box faces: (x - p).n < 0 is a comparison of one coordinate
    for (int s = 0; s < n_; ++s) {
      const Vec x = motion[s].x0 + motion[s].v * t_end;
      for (int k = 0; k < D; ++k) escapes += (x[k] < esc_lo[k]) + (x[k] > esc_hi[k]);
    }
  }
  sums.ke_translational = ket;
  sums.ke_rotational = ker;
  sums.escapes = escapes;
  return asleep;
}

template <int D>
__attribute__((noinline)) void EngineD<D>::write_back(const ParticleArrays& p, double t_end) {
  // A particle asleep through the step starts the next one as it fell asleep, without a last
  // partner (a bounce off it set one: do_pair)
  for (const int s : bounced_) motion_[s].last_partner = kNoPartner;
  bounced_.clear();
  WriteSums sums;
  long sleeping = 0;
  if (!sleeping_) {
    write_particles<false, false>(p, t_end, sums);
    if (any_asleep_) std::fill(asleep_.begin(), asleep_.end(), Flag::no);
  } else if (asleep_at_start_ > 0 && !all_dirty_ && 8 * dirty_.size() < static_cast<std::size_t>(n_)) {
    // Few particles were not asleep through the step (those whose predictions this step made:
    // dirty_): only they are visited, in the caller's order.
    callers_.clear();
    for (const int s : dirty_)
      if (!on(kept_asleep_[s])) callers_.push_back(order_.caller_of(s));
    std::sort(callers_.begin(), callers_.end());
    sleeping = asleep_at_start_ - kept_woken_ + write_particles<true, true>(p, t_end, sums);
  } else {
    sleeping = write_particles<false, true>(p, t_end, sums);
  }
  stats.sleeping_particles = sleeping;
  any_asleep_ = sleeping > 0;
  stats.collisions = stats.pair_collisions + stats.wall_collisions;
  stats.ke_translational = sums.ke_translational;
  stats.ke_rotational = sums.ke_rotational;
  stats.escapes = sums.escapes;
  if (sums.escapes > 0) {
    warn("lecosim collision: " + std::to_string(sums.escapes) +
         " particle(s) found behind a wall after the step (escapes); this is a bug, please report it");
  }
}

}  // namespace lecosim::collision::detail
