#pragma once
// Internal, part of EngineD (engine_d.hpp): the neighbour lists built from the bounding-sphere
// centres through the cell grid, one particle's list renewed when it leaves its sphere, and the
// spatial sort of the slots (docs/collision.md, sections 4.2 and 4.6).
#include <algorithm>
#include <cmath>

#include "engine_d.hpp"

namespace lecosim::collision::detail {

/// List parameters from the largest radius, the cell grid over the box, the rows' first width.
template <int D>
inline void EngineD<D>::setup_lists() {
  double rmax = 0.0;
  for (int i = 0; i < n_; ++i) rmax = std::max(rmax, motion_[i].radius);
  if (n_ == 0) rmax = 1.0;
  skin_ = cfg.skin * 2.0 * rmax;
  sphere_sq_ = 0.25 * skin_ * skin_;
  grid_.setup(box_, 2.0 * rmax + skin_, n_);
  lists_.start_stride(D == 2 ? 16 : 32);
}

template <int D>
template <bool Periodic>
inline bool EngineD<D>::within_cutoff(int i, int j) const {
  Vec d = motion_[j].centre - motion_[i].centre;
  if constexpr (Periodic) d = box_.min_image(d);
  const double s = motion_[i].radius + motion_[j].radius + skin_;
  return d.squaredNorm() <= s * s;
}

/// The slots within the cut-off of particle i's centre (i itself excluded) into the lists'
/// candidates, without a branch on the distance test; their number. Periodic: the box has
/// periodic directions (two copies of the loop, each without the other's test).
template <int D>
template <bool Periodic>
inline int EngineD<D>::collect_candidates(int i) {
  int nc = 0;
  int* cand = lists_.candidates();
  grid_.for_each_near_cell(motion_[i].centre, [&](int cell) {
    for (int j = grid_.first_in(cell); j >= 0; j = grid_.next_in_cell(j)) {
      cand[nc] = j;
      nc += (j != i) & within_cutoff<Periodic>(i, j);
    }
  });
  return nc;
}

/// The walls that particle i can reach while it stays inside its bounding sphere.
template <int D>
inline std::uint64_t EngineD<D>::wall_mask(int i) const {
  std::uint64_t m = 0;
  const double reach = std::sqrt(sphere_sq_) * (1.0 + 1e-9) + 1e-12 * motion_[i].radius;
  const auto& walls = box_.walls();
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const double dist = (motion_[i].centre - walls[w].point).dot(walls[w].normal) - motion_[i].radius;
    if (dist <= reach) m |= (std::uint64_t{1} << w);
  }
  return m;
}

/// Particle i's position at t wrapped into the box along periodic directions (the wrap is kept
/// in shift_, to be undone at the write-back when the caller keeps its images).
template <int D>
inline void EngineD<D>::wrap_into_box(int i, double t) {
  for (int k = 0; k < D; ++k) {
    if (!box_.periodic(k)) continue;
    const double xk = motion_[i].x0[k] + motion_[i].v[k] * t;
    const double s = xk < box_.lo(k) ? box_.length(k) : (xk >= box_.hi(k) ? -box_.length(k) : 0.0);
    motion_[i].x0[k] += s;
    shift_[i][k] += s;
  }
}

/// Every list from the current centres; rows widened until the densest neighbourhood fits.
template <int D>
inline void EngineD<D>::build_lists_from_centres() {
  for (;;) {
    grid_.clear();
    for (int i = 0; i < n_; ++i) grid_.insert(i, motion_[i].centre);
    lists_.clear(n_);  // every count zero
    bool overflow = false;
    for (int i = 0; i < n_ && !overflow; ++i) {
      grid_.for_each_near_cell(motion_[i].centre, [&](int cell) {
        for (int j = grid_.first_in(cell); j >= 0 && !overflow; j = grid_.next_in_cell(j)) {
          if (j <= i || !within_cutoff<true>(i, j)) continue;
          if (lists_.full(i) || lists_.full(j)) {
            overflow = true;
            break;
          }
          lists_.add(i, j);
          lists_.add(j, i);
        }
      });
    }
    if (!overflow) break;
    lists_.widen();
  }
  for (int i = 0; i < n_; ++i) predictions_[i].wall_mask = wall_mask(i);
}

/// Particle i left its bounding sphere at time t (or the caller moved it): new centre, new list.
/// lead: the new centre is the position at t + lead on the straight path (see renew_lists_ahead()).
template <int D>
inline void EngineD<D>::rebuild_list(int i, double t, double lead) {
  wrap_into_box(i, t);
  const Vec xi = pos(i, t + lead);
  grid_.remove(i);
  motion_[i].centre = xi;
  grid_.insert(i, motion_[i].centre);
  const int nc = box_.any_periodic() ? collect_candidates<true>(i) : collect_candidates<false>(i);
  if (lists_.renew(i, nc)) {
    predictions_[i].wall_mask = wall_mask(i);
  } else {  // a denser neighbourhood than ever before: wider lists for everybody
    lists_.widen();
    build_lists_from_centres();
    ++stats.full_rebuilds;
  }
}

// Each event touches its particle and its neighbours; in a random caller order these are
// scattered over the arrays, and beyond the caches every event waits for memory. Sorted by cell,
// the neighbours of a particle lie in three runs of slots (its cell row and the two next to it).
// Row order and not a Hilbert curve: the caller's order is often row-like already (LIGGGHTS
// sorts its atoms by bins, x fastest), and then the copies in and out of the engine stay nearly
// sequential; with a Hilbert order they scattered, and at 1e5 particles a step cost ~35 % more
// (docs/collision.md, section 4.6). The sort relabels the slots and carries everything with them
// (list centres, neighbour lists, wall masks, TC history, keys), so no prediction changes and,
// with ties broken by key, neither does any result.

/// Reorders the slots by (cell of the list centre, key), cells in the grid's row order (x
/// fastest). lists_built: neighbour lists and cell lists exist and are relabelled (else they are
/// built afterwards).
template <int D>
inline void EngineD<D>::spatial_sort(bool lists_built) {
  updates_since_sort_ = 0;
  all_dirty_ = true;  // the slots of the dirty predictions change
  auto& order = sort_.order;
  order.resize(n_);
  for (int s = 0; s < n_; ++s) {
    order[s] = {(static_cast<std::uint64_t>(grid_.cell_of(motion_[s].centre)) << 32) |
                    static_cast<std::uint32_t>(predictions_[s].key),
                s};
  }
  std::sort(order.begin(), order.end());
  bool identity = true;
  for (int a = 0; a < n_; ++a) identity &= order[a].second == a;
  ++stats.spatial_sorts;
  if (identity) return;
  sort_.new_slot.resize(n_);
  for (int a = 0; a < n_; ++a) sort_.new_slot[order[a].second] = a;
  auto permute = [this, &order](auto& v, auto& tmp) {
    tmp.resize(v.size());
    for (int a = 0; a < n_; ++a) tmp[a] = v[order[a].second];
    v.swap(tmp);
  };
  permute(motion_, sort_.motion);
  permute(predictions_, sort_.predictions);
  permute(dynamics_, sort_.dynamics);
  permute(shift_, sort_.shift);
  if (any_asleep_ || asleep_at_start_ > 0) {  // else every flag is no and no record is in use
    permute(sleep_, sort_.sleep);
    permute(asleep_, sort_.asleep);
    permute(kept_asleep_, sort_.kept_asleep);
    for (SleepRecord& z : sleep_)
      if (z.support >= 0) z.support = sort_.new_slot[z.support];
  }
  order_.relabel([&](auto& v) {
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::vector<int>>) permute(v, sort_.ints);
    else permute(v, sort_.ids);
  });
  if (!lists_built) return;
  lists_.relabel(n_, [&order](int a) { return order[a].second; }, sort_.new_slot);
  grid_.clear();
  for (int a = n_ - 1; a >= 0; --a) grid_.insert(a, motion_[a].centre);  // each cell list in slot order
}

}  // namespace lecosim::collision::detail
