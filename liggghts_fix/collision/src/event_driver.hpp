#pragma once
// Internal, part of EngineD (engine_d.hpp): the events of the step in time order, from the event
// calendar (run_queue) or by the paper's recompute-everything scan (run_reference); one event
// executed (a collision, a stale prediction re-made, or a list renewal at an exit), and the total
// cap that ends a step early.
#include <sstream>

#include "collisions.hpp"
#include "engine_d.hpp"
#include "list_maintenance.hpp"
#include "predictor.hpp"

namespace lecosim::collision::detail {

/// Total cap: ends the step at time t with a warning.
template <int D>
inline bool EngineD<D>::total_cap_reached(double t, long events) {
  if (events < max_events_) return false;  // inlined at every event; the rest is the rare case
  return report_cap(t, events);
}

template <int D>
__attribute__((noinline)) bool EngineD<D>::report_cap(double t, long events) {
  stats.cap_reached = true;
  ++stats.cap_hits;
  ++total_caps;
  std::ostringstream s;
  s << "lecosim collision: per-step cap reached at t = " << t << " s of dt = " << horizon_
    << " s after " << stats.pair_collisions + stats.wall_collisions << " collisions and " << events
    << " events (max_events_per_particle = " << cfg.max_events_per_particle << " x " << std::max<long>(n_, 10)
    << " particles); " << stats.capped_particles << " particles were brought to rest by "
    << "max_collisions_per_particle = " << cfg.max_collisions_per_particle
    << ". The rest of the step is skipped: positions held at t. Likely inelastic collapse: "
       "raise tc or lower max_collisions_per_particle.";
  warn(s.str());
  return true;
}

/// Executes the event stored at particle i; returns false if it was stale (only recomputed).
/// Sets `capped` if a cap stops the step.
template <int D>
inline bool EngineD<D>::execute(int i, long events, bool& capped) {
  const double t = predictions_[i].time;
  switch (predictions_[i].kind) {
    case kPair: {
      const int j = predictions_[i].partner;
      if (motion_[j].version != predictions_[i].partner_version) {
        ++stats.stale_events;
        recompute(i, t);
        return false;
      }
      if (total_cap_reached(t, events)) {
        capped = true;
        return true;
      }
      const bool stopped_i = stop_if_capped(i, t);
      const bool stopped_j = stop_if_capped(j, t);
      if (!stopped_i && !stopped_j) {  // else re-predict: one partner is static now
        // with ghosts (the parallel fix) the collisions of own particles with ghosts are recorded
        if (__builtin_expect(ghost_ != nullptr, 0)) execute_pair_recorded(i, j, t);
        else execute_pair(i, j, t);
      }
      recompute(i, t);
      recompute(j, t);
      if (!all_dirty_) touch(j);  // j may have been clean (asleep, not active)
      if (cfg.scheduler == Scheduler::EventQueue) calendar_.update(j);
      return true;
    }
    case kWall: {
      if (total_cap_reached(t, events)) {
        capped = true;
        return true;
      }
      if (!stop_if_capped(i, t)) {
        if (slow(i) && pressed_onto(i, box_.wall(predictions_[i].partner).normal)) {
          come_to_rest(i, wall_code(predictions_[i].partner), t);
          ++stats.wall_collisions;
        } else if (slow(i) && caged(i)) {
          stop_in_cage(i, t);
          ++stats.wall_collisions;
        } else {
          do_wall(i, predictions_[i].partner, t);
        }
      }
      recompute(i, t);
      return true;
    }
    case kExit: {
      if (total_cap_reached(t, events)) {
        capped = true;
        return true;
      }
      ++stats.list_updates;
      ++updates_since_sort_;
      const long rebuilds = stats.full_rebuilds;
      rebuild_list(i, t);
      if (stats.full_rebuilds != rebuilds) {
        all_dirty_ = true;
        for (int k = 0; k < n_; ++k) recompute(k, t);  // lists were widened: refresh everybody
        if (cfg.scheduler == Scheduler::EventQueue) {
          for (int k = 0; k < n_; ++k) calendar_.update(k);
        }
      } else {
        recompute(i, t);
      }
      return true;
    }
    default:
      predictions_[i].time = kInf;
      return false;
  }
}

/// The pair collision of slots i and j at time t, with the contact rules.
template <int D>
inline void EngineD<D>::execute_pair(int i, int j, double t) {
  if (predictions_[j].state != Stillness::moving && slow(i)) {
    slow_onto_static(i, j, t);
  } else if (predictions_[i].state != Stillness::moving && slow(j)) {
    slow_onto_static(j, i, t);
  } else {
    wake_if_resting(i);
    wake_if_resting(j);
    do_pair(i, j, t);
  }
}

/// The same, and if one of the two is a ghost (ParticleArrays::ghost) what the own one received
/// is recorded (Engine::ghost_collisions()).
template <int D>
__attribute__((noinline)) void EngineD<D>::execute_pair_recorded(int i, int j, double t) {
  if (ghost_[order_.caller_of(i)] == ghost_[order_.caller_of(j)]) {
    execute_pair(i, j, t);
    return;
  }
  const Vec vi = motion_[i].v, vj = motion_[j].v;
  const Vec3 wi = dynamics_[i].spin, wj = dynamics_[j].spin;
  execute_pair(i, j, t);
  const bool i_own = !ghost_[order_.caller_of(i)];
  const int own = i_own ? i : j;
  const Vec& v0 = i_own ? vi : vj;
  const Vec3& w0 = i_own ? wi : wj;
  const Dynamics& d = dynamics_[own];
  const Vec dv = motion_[own].v - v0;
  GhostCollision c;
  c.owned = static_cast<std::size_t>(order_.caller_of(own));
  c.ghost = static_cast<std::size_t>(order_.caller_of(i_own ? j : i));
  c.time = time + t;
  c.impulse = embed(d.mass * dv);
  const double inertia = d.inv_inertia > 0.0 ? 1.0 / d.inv_inertia : 0.0;
  c.energy_change = 0.5 * d.mass * (motion_[own].v.squaredNorm() - v0.squaredNorm()) +
                    0.5 * inertia * (d.spin.squaredNorm() - w0.squaredNorm());
  ghost_collisions.push_back(c);
}

template <int D>
inline void EngineD<D>::prefetch_particle(int i) const {
  __builtin_prefetch(&predictions_[i]);
  __builtin_prefetch(&motion_[i]);
  __builtin_prefetch(lists_.row(i));
}

template <int D>
inline double EngineD<D>::run_queue(double dt) {
  long events = 0;
  for (int i; (i = calendar_.first()) >= 0;) {
    const double t = predictions_[i].time;
    if (!(t <= dt)) break;
    // The next event is most likely one of the root's children in the current heap or, when
    // the heap holds only this one, the first of the next bucket: start loading their data now,
    // it arrives while this event executes (events are scattered in memory by nature).
    calendar_.for_each_likely_next([this](int s) { prefetch_particle(s); });
    bool capped = false;
    const bool done = execute(i, events, capped);
    if (capped) return t;
    if (done) ++events;
    calendar_.update(i);
  }
  return dt;
}

template <int D>
inline double EngineD<D>::run_reference(double dt) {
  long events = 0;
  double t = 0.0;
  for (;;) {
    // As in the paper: after every event, the next event of every particle is recomputed.
    for (int k = 0; k < n_; ++k) recompute(k, t);
    int first = -1;
    for (int k = 0; k < n_; ++k) {
      const Prediction& e = predictions_[k];
      if (e.time <= dt && (first < 0 || e.time < predictions_[first].time ||
                           (e.time == predictions_[first].time && e.key < predictions_[first].key))) {
        first = k;
      }
    }
    if (first < 0) return dt;
    t = predictions_[first].time;
    bool capped = false;
    if (execute(first, events, capped) && !capped) ++events;
    if (capped) return t;
  }
}

}  // namespace lecosim::collision::detail
