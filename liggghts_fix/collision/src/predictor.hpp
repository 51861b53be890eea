#pragma once
// Internal, part of EngineD (engine_d.hpp): each particle's next event within the step, over its
// neighbour list, its walls and its bounding sphere: all of them at the start of the step
// (predict_all, each listed pair once) and one particle's after its velocity changed (recompute).
#include <algorithm>

#include "engine_d.hpp"
#include "predictions.hpp"

namespace lecosim::collision::detail {

template <int D>
inline void EngineD<D>::set_event(int i, double t, EventKind k, int partner, std::uint32_t partner_version) {
  Prediction& e = predictions_[i];
  e.time = t;
  e.kind = k;
  e.partner = partner;
  e.partner_version = partner_version;
}

/// Earliest event of particle i after time t (within the horizon), over its list, walls, exit.
template <int D>
inline void EngineD<D>::recompute(int i, double t) {
  // A particle at rest (v = 0) still predicts its pairs: its neighbours may now run into it.
  double best = horizon_;
  EventKind kind = kNone;
  int partner = 0;
  const int* li = lists_.row(i) + NeighbourLists::kFirst;
  const Motion<D> a = motion_[i];
  const double T = horizon_ - t;
  const int nnb = lists_.count(i);
  for (int k = 0; k < nnb; ++k) {
    const int j = li[k];
    const double tt = pair_time<false>(a, motion_[j], t, T, box_);
    // equal times: the partner with the smaller key (the list's order is storage order)
    if ((tt < best || (tt == best && kind == kPair && predictions_[j].key < predictions_[partner].key)) &&
        !mutual_last(i, j)) {
      best = tt;
      kind = kPair;
      partner = j;
    }
  }
  for (std::uint64_t m = predictions_[i].wall_mask; m; m &= m - 1) {
    const int w = __builtin_ctzll(m);
    if (motion_[i].last_partner == wall_code(w)) continue;
    const double tt = wall_time(motion_[i], box_.wall(w), t);
    if (tt < best) {
      best = tt;
      kind = kWall;
      partner = w;
    }
  }
  // No exit before `best` if the particle is still in its sphere then (convexity, as in
  // predict_all()): the exact exit time with its square root and division only when needed.
  if (!inside_sphere_at(motion_[i], best, sphere_sq_)) {
    const double te = exit_time(motion_[i], t, sphere_sq_);
    if (te < best) {
      best = te;
      kind = kExit;
    }
  }
  if (kind == kNone) best = kInf;
  set_event(i, best, kind, partner, kind == kPair ? motion_[partner].version : 0);
}

/// The active slots of this step, ascending (active_): the awake particles and the asleep ones
/// with an awake neighbour (stamped in near_awake_, from whichever side is fewer: the awake
/// particles' lists or the asleep particles'). The others have no event of their own this step.
template <int D>
inline void EngineD<D>::stamp_sleepers_near_awake() {
  if (++stamp_ == 0) {  // the stamps wrapped: none is valid
    std::fill(near_awake_.begin(), near_awake_.end(), 0u);
    std::fill(marked_.begin(), marked_.end(), 0u);
    stamp_ = 1;
  }
  const Flag* kept = kept_asleep_.data();
  active_.clear();
  if (n_ - asleep_at_start_ <= asleep_at_start_) {  // from the awake particles' lists
    bool in_order = true;
    for (int i = 0; i < n_; ++i) {
      if (on(kept[i])) continue;
      in_order = in_order && (active_.empty() || active_.back() < i);
      active_.push_back(i);
      const int* li = lists_.row(i) + NeighbourLists::kFirst;
      const int nnb = lists_.count(i);
      for (int q = 0; q < nnb; ++q) {
        const int j = li[q];
        if (!on(kept[j]) || near_awake_[j] == stamp_) continue;
        near_awake_[j] = stamp_;
        in_order = in_order && active_.back() < j;
        active_.push_back(j);
      }
    }
    if (!in_order) std::sort(active_.begin(), active_.end());
  } else {  // from the asleep particles' lists
    for (int i = 0; i < n_; ++i) {
      bool active = !on(kept[i]);
      if (!active) {
        const int* li = lists_.row(i) + NeighbourLists::kFirst;
        const int nnb = lists_.count(i);
        for (int q = 0; q < nnb && !active; ++q) active = !on(kept[li[q]]);
        if (active) near_awake_[i] = stamp_;
      }
      if (active) active_.push_back(i);
    }
  }
}

/// The predictions of the step, one pass in slot order (OnlyActive: over active_): when particle i
/// is reached, every pair (k, i) with k < i has been predicted already, so after its own pairs
/// (j > i), walls and exit its event is final; the events within the step go into the calendar.
template <int D>
template <bool OnlyActive>
inline void EngineD<D>::predict_pass(double dt, bool queue) {
  const int passes = OnlyActive ? static_cast<int>(active_.size()) : n_;
  for (int pass = 0; pass < passes; ++pass) {
    const int i = OnlyActive ? active_[pass] : pass;
    const int* li = lists_.row(i) + NeighbourLists::kFirst;
    Prediction& ei = predictions_[i];
#ifndef NDEBUG
    for (int k = 0; k < lists_.count(i); ++k)
      assert((k < lists_.row(i)[NeighbourLists::kUp]) == (li[k] > i) && "list partition");
#endif
    const Motion<D> a = motion_[i];
    const int nup = lists_.row(i)[NeighbourLists::kUp];
    for (int k = 0; k < nup; ++k) {  // j > i: each pair once
      const int j = li[k];
      const double tt = pair_time<true>(a, motion_[j], 0.0, dt, box_);
      if (tt > dt) continue;
      Prediction& ej = predictions_[j];
      // equal times: the partner with the smaller key, as in recompute() (visiting order is storage order)
      if (tt < ei.time || (tt == ei.time && ej.key < predictions_[ei.partner].key)) set_event(i, tt, kPair, j, motion_[j].version);
      if (tt < ej.time || (tt == ej.time && ei.key < predictions_[ej.partner].key)) set_event(j, tt, kPair, i, motion_[i].version);
    }
    for (std::uint64_t m = ei.wall_mask; m; m &= m - 1) {
      const int w = __builtin_ctzll(m);
      const double tt = wall_time(motion_[i], box_.wall(w), 0.0);
      if (tt <= dt && tt < ei.time) set_event(i, tt, kWall, w, 0);
    }
    // |x + v t - c|^2 is convex in t, so the particle stays in its sphere (|x - c| < skin/2)
    // until dt if it is inside at dt: no exit within the step, no square root or division
    if (!inside_sphere_at(motion_[i], dt, sphere_sq_)) {
      const double te = exit_time(motion_[i], 0.0, sphere_sq_);
      if (te <= dt && te < ei.time) set_event(i, te, kExit, 0, 0);
    }
    if (queue) calendar_.schedule(i, ei);
  }
}

/// All predictions at the start of the step: each listed pair once, then walls and exits; the
/// events within the step go into the calendar (event queue).
template <int D>
inline void EngineD<D>::predict_all(double dt) {
  horizon_ = dt;
  max_events_ = cfg.max_events_per_particle * std::max<long>(n_, 10);
  const bool queue = cfg.scheduler == Scheduler::EventQueue;
  // With particles asleep (and the event queue) only the active ones are predicted; an asleep
  // particle with only asleep neighbours has no event (and its record stays clean).
  const bool only_active = queue && sleeping_ && asleep_at_start_ > 0;
  if (only_active) {
    stamp_sleepers_near_awake();
    auto clean = [this](int s) {
      Prediction& e = predictions_[s];
      e.time = kInf;
      e.kind = kNone;
      e.place = CalendarPlace{};
    };
    if (all_dirty_) {
      for (int s = 0; s < n_; ++s) clean(s);
    } else {
      for (const int s : dirty_) clean(s);
    }
    for (const int s : active_) clean(s);
    dirty_.clear();
    for (const int s : active_) touch(s);
    all_dirty_ = false;
  } else {
    for (Prediction& e : predictions_) {
      e.time = kInf;
      e.kind = kNone;
    }
    all_dirty_ = true;
  }
  if (queue) calendar_.reset(predictions_.data(), n_, dt);
  if (only_active) predict_pass<true>(dt, queue);
  else predict_pass<false>(dt, queue);
}

}  // namespace lecosim::collision::detail
