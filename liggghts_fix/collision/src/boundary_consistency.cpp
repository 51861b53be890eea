// See lecosim/collision/boundary_consistency.hpp.
#include "lecosim/collision/boundary_consistency.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace lecosim::collision {

void pack(const BoundaryCollision& c, double* buf) {
  buf[0] = static_cast<double>(c.own);
  buf[1] = static_cast<double>(c.other);
  buf[2] = c.time;
  for (int k = 0; k < 3; ++k) buf[3 + k] = c.impulse[k];
  buf[6] = c.energy_change;
}

BoundaryCollision unpack(const double* buf) {
  BoundaryCollision c;
  c.own = static_cast<std::int64_t>(buf[0]);
  c.other = static_cast<std::int64_t>(buf[1]);
  c.time = buf[2];
  for (int k = 0; k < 3; ++k) c.impulse[k] = buf[3 + k];
  c.energy_change = buf[6];
  return c;
}

namespace {
double norm(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
}  // namespace

void compare_boundary_collisions(const std::vector<BoundaryCollision>& mine, const std::vector<BoundaryCollision>& theirs,
                                 const ConsistencyTolerance& tolerance, BoundaryConsistency& sums) {
  // my records by pair (own, other), then time
  std::vector<int> order(mine.size());
  for (std::size_t k = 0; k < mine.size(); ++k) order[k] = static_cast<int>(k);
  auto key = [&](int k) { return std::make_tuple(mine[k].own, mine[k].other, mine[k].time); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<char> used(mine.size(), 0);
  for (const BoundaryCollision& r : theirs) {
    // mine of the same pair: own = r.other, other = r.own
    auto lo = std::lower_bound(order.begin(), order.end(), r, [&](int k, const BoundaryCollision& x) {
      return std::make_pair(mine[k].own, mine[k].other) < std::make_pair(x.other, x.own);
    });
    int best = -1;
    double best_dt = 0.0;
    for (auto it = lo; it != order.end() && mine[*it].own == r.other && mine[*it].other == r.own; ++it) {
      if (used[*it]) continue;
      const double d = std::fabs(mine[*it].time - r.time);
      if (best < 0 || d < best_dt) {
        best = *it;
        best_dt = d;
      }
    }
    if (best < 0 || best_dt > tolerance.time) {
      // no record of this pair at this time here: executed on the sender only
      ++sums.collisions;
      ++sums.one_sided;
      continue;
    }
    used[best] = 1;
    const BoundaryCollision& m = mine[best];
    double sum[3];
    for (int k = 0; k < 3; ++k) sum[k] = m.impulse[k] + r.impulse[k];
    const double scale = std::max(norm(m.impulse), norm(r.impulse));
    const double rel = scale > 0.0 ? norm(sum) / scale : 0.0;
    sums.max_time_difference = std::max(sums.max_time_difference, best_dt);
    sums.max_impulse_difference = std::max(sums.max_impulse_difference, rel);
    if (m.own < r.own || (m.own == r.own && m.other < r.other)) {  // the pair once, on one side
      ++sums.collisions;
      if (rel > tolerance.impulse) ++sums.disagreeing;
    }
  }
}

}  // namespace lecosim::collision
