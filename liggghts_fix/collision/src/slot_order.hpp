#pragma once
// Internal: the engine's own order of the particles (slots) against the caller's (indices), and
// the caller's ids (docs/collision.md, sections 1 and 4.7). slot_of(i) maps the caller's index i
// to its slot, caller_of(s) back. With ids the engine follows a caller that reorders its particles
// (LIGGGHTS' atom sort, read_restart); each particle's tie-break key is the rank of its id, or the
// caller's index without ids.
#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "lecosim/collision/error.hpp"

namespace lecosim::collision::detail {

class SlotOrder {
 public:
  void resize(int n) {
    n_ = n;
    slot_of_.assign(n, 0);
    caller_of_.assign(n, 0);
    id_.assign(n, 0);
    caller_id_.assign(n, 0);
  }

  int slot_of(int i) const { return slot_of_[i]; }
  int caller_of(int s) const { return caller_of_[s]; }
  const int* slots() const { return slot_of_.data(); }
  bool have_ids() const { return have_ids_; }
  void set_have_ids(bool ids) { have_ids_ = ids; }

  /// The caller's ids are where they were in the last step (the usual case: one comparison of
  /// two arrays, no sort).
  bool same_order(const std::int64_t* id) const { return std::equal(id, id + n_, caller_id_.begin()); }

  /// The caller reordered its particles: find every id's slot, so that everything the engine
  /// keeps of a particle stays with it. false if the set of ids changed (then reset()).
  bool follow(const std::int64_t* id) {
    by_id_.resize(n_);
    caller_by_id_.resize(n_);
    for (int s = 0; s < n_; ++s) by_id_[s] = {id_[s], s};
    for (int i = 0; i < n_; ++i) caller_by_id_[i] = {id[i], i};
    std::sort(by_id_.begin(), by_id_.end());
    std::sort(caller_by_id_.begin(), caller_by_id_.end());
    for (int k = 0; k < n_; ++k) {
      if (by_id_[k].first != caller_by_id_[k].first) return false;
    }
    for (int k = 0; k < n_; ++k) {
      const int s = by_id_[k].second, i = caller_by_id_[k].second;
      slot_of_[i] = s;
      caller_of_[s] = i;
    }
    std::copy(id, id + n_, caller_id_.begin());
    return true;
  }

  /// Slot i = caller index i; set_key(slot, key) receives each slot's key: the rank of its id
  /// (unique ids required: coupler::InputError naming both indices otherwise) or, without ids, the index.
  template <class SetKey>
  void reset(const std::int64_t* id, SetKey&& set_key) {
    for (int i = 0; i < n_; ++i) slot_of_[i] = caller_of_[i] = i;
    if (!id) {
      for (int i = 0; i < n_; ++i) set_key(i, i);
      return;
    }
    caller_by_id_.resize(n_);
    for (int i = 0; i < n_; ++i) caller_by_id_[i] = {id[i], i};
    std::sort(caller_by_id_.begin(), caller_by_id_.end());
    for (int k = 0; k < n_; ++k) {
      const auto [value, i] = caller_by_id_[k];
      if (k > 0 && value == caller_by_id_[k - 1].first) {
        const int first = std::min(i, caller_by_id_[k - 1].second), second = std::max(i, caller_by_id_[k - 1].second);
        coupler::failInput("id[" + std::to_string(second) + "]", std::to_string(value),
                           "must be unique (id[" + std::to_string(first) + "] has the same value)");
      }
      set_key(i, k);
      id_[i] = value;
    }
    std::copy(id, id + n_, caller_id_.begin());
  }

  /// The slot of the particle with this id, right after reset() (-1: no such id); without ids the
  /// value is the caller's index.
  int slot_of_id(std::int64_t value) const {
    if (!have_ids_) return value >= 0 && value < n_ ? static_cast<int>(value) : -1;
    const auto it = std::lower_bound(caller_by_id_.begin(), caller_by_id_.end(), std::make_pair(value, 0));
    return it != caller_by_id_.end() && it->first == value ? it->second : -1;
  }
  /// What names slot s to the caller: its id, or its index without ids.
  std::int64_t name_of(int s) const { return have_ids_ ? id_[s] : caller_of_[s]; }

  /// The slots were renumbered (spatial sort): permute(v) reorders a per-slot vector.
  template <class Permute>
  void relabel(Permute&& permute) {
    permute(caller_of_);
    permute(id_);
    for (int a = 0; a < n_; ++a) slot_of_[caller_of_[a]] = a;
  }

  std::size_t bytes() const { return slot_of_.capacity() * sizeof(int); }

 private:
  int n_ = 0;
  bool have_ids_ = false;
  std::vector<int> slot_of_;             ///< caller index -> slot
  std::vector<int> caller_of_;           ///< slot -> caller index
  std::vector<std::int64_t> id_;         ///< the caller's id of each slot (when ids are given)
  std::vector<std::int64_t> caller_id_;  ///< the caller's ids in its order at the last step
  std::vector<std::pair<std::int64_t, int>> by_id_, caller_by_id_;  ///< scratch of follow() and reset()
};

}  // namespace lecosim::collision::detail
