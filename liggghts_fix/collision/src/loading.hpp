#pragma once
// Internal, part of EngineD (engine_d.hpp): the caller's arrays copied into the slots at the start
// of a step, the caller's reordering followed by id, lists renewed for the particles that moved or
// will leave their bounding spheres, rebuilds from scratch and the overlap check.
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine_d.hpp"
#include "list_maintenance.hpp"

namespace lecosim::collision::detail {

// The engine keeps its particle data in its own order (slots), sorted by cell (spatial_sort);
// order_ maps the caller's indices to slots and back.
template <int D>
inline void EngineD<D>::load(const ParticleArrays& p, double dt) {
  const int n = static_cast<int>(p.n);
  const bool ids = p.id != nullptr;
  bool full = !lists_valid_ || n != n_ || ids != order_.have_ids();
  if (n != n_) resize(n);
  if (!full && ids && !order_.same_order(p.id)) {
    if (order_.follow(p.id)) stats.caller_reordered = true;
    else full = true;  // another particle set
  }
  const bool scratch = full;  // the slots are reset: what the engine kept of each particle is gone
  if (full) reset_order(p.id);  // identity mapping and fresh keys; the full rebuild sorts
  order_.set_have_ids(ids);
  // One pass in the caller's order: check, copy, and find the particles that left their bounding
  // spheres (lists stay valid while every particle is within skin/2 of its list centre). A bad
  // radius or mass throws before the caller's arrays are touched; the engine's copy may then be
  // half loaded, so the next step starts from scratch (lists_valid_ = false).
  int moved = 0;
  asleep_at_start_ = 0;
  kept_woken_ = 0;
  // Non-finite input is looked for where it costs little in the usual step: a NaN or infinite
  // position or velocity puts its particle outside its bounding sphere (checked among the moved
  // particles below and in renew_lists_ahead()); spins, which no such test reads, are summed (NaN
  // or inf once one is not finite, or once a sum of finite ones overflows: then the search finds
  // nothing). A full rebuild checks every particle.
  double spin_sum = 0.0;
  const bool sleep_path = sleeping_ && !scratch;
  // The particles asleep at the end of the last step first, in a loop of their own: those kept
  // asleep change nothing of their records (at rest, no collision, no event), the others are
  // loaded below as any particle.
  if (sleep_path) moved = check_sleepers(p, dt, full);
  else if (any_asleep_ || scratch) std::fill(kept_asleep_.begin(), kept_asleep_.end(), Flag::no);  // nobody asleep this step
  const LoadResult loaded = sleep_path ? load_particles<true>(p, full, moved) : load_particles<false>(p, full, moved);
  full = loaded.full;
  moved = loaded.moved;
  spin_sum = loaded.spin_sum;
  bool nonfinite = !std::isfinite(spin_sum);
  if (full) {  // rare: every particle's state once
    for (int s = 0; s < n; ++s) nonfinite |= !(motion_[s].x0.allFinite() && motion_[s].v.allFinite());
  } else {  // a NaN or infinite position puts its particle outside its sphere: among the moved ones
    for (int k = 0; k < moved; ++k) nonfinite |= !motion_[moved_[k]].x0.allFinite();
  }
  if (nonfinite) require_finite(p);
  if (scratch && p.history) {
    // From the caller's history: the lists the engine had from those centres, then the particles
    // that left their spheres, as in any step (so the result is the one of an engine that was never
    // rebuilt).
    restore_history(p, dt);
    for (int s = 0; s < n; ++s) {
      const int i = order_.caller_of(s);
      const Sleeper sleeper = sleeping_ && on(asleep_[s]) ? keep_asleep(s, i, p, dt) : kAwake;
      if (sleeper == kKept) {
        predictions_[s].state = Stillness::resting;  // a fresh record: at rest
      } else if (sleeper == kWokenWithKick) {
        for (int k = 0; k < D; ++k) motion_[s].v[k] += p.kick[3 * i + k];  // the kick the caller left out
      }
      if (left_sphere(s)) moved_[moved++] = s;
    }
    full = false;
  } else if (scratch) {
    for (int s = 0; s < n; ++s) {  // no TC history, nobody asleep
      dynamics_[s].last_collision = -kInf;
      asleep_[s] = kept_asleep_[s] = Flag::no;
    }
    any_asleep_ = false;
  }
  if (full || moved > n / 16 + 1) {
    full_rebuild();
    return;
  }
  // In key order: intermediate list sizes (and with them a widening of all lists) then do not
  // depend on the caller's or the engine's order.
  std::sort(moved_.begin(), moved_.begin() + moved,
            [this](int a, int b) { return predictions_[a].key < predictions_[b].key; });
  for (int k = 0; k < moved; ++k) rebuild_list(moved_[k], 0.0);
  updates_since_sort_ += moved;
  if (moved > 0) check_overlaps();
  if (cfg.sort_interval > 0.0 && updates_since_sort_ >= cfg.sort_interval * n) spatial_sort(/*lists_built=*/true);
}

/// A radius or mass that is not positive and finite: InputError naming it. The engine's copy may
/// be half loaded, so the next step starts from scratch.
template <int D>
[[noreturn]] __attribute__((noinline, cold)) void EngineD<D>::fail_radius_or_mass(int i, double r, double m) {
  lists_valid_ = false;
  using coupler::Bound;
  coupler::requireRange("radius[" + std::to_string(i) + "]", r, 0.0, kInf, "m", Bound::open, Bound::open);
  coupler::requireRange("mass[" + std::to_string(i) + "]", m, 0.0, kInf, "kg", Bound::open, Bound::open);
  throw std::logic_error("fail_radius_or_mass() called with a valid radius and mass");
}

/// The first particle whose position, velocity or spin (the components the engine reads; no spin
/// with mu = 0 everywhere) is not finite: StateError naming it, before the caller's arrays are
/// changed.
template <int D>
__attribute__((noinline, cold)) void EngineD<D>::require_finite(const ParticleArrays& p) {
  const int wz = D == 2 ? 2 : 0;  // 2D: only the spin about z is read
  for (int i = 0; i < static_cast<int>(p.n); ++i) {
    const char* what = nullptr;
    const double* v = nullptr;
    for (int k = 0; k < D && !what; ++k) {
      if (!std::isfinite(p.x[3 * i + k])) what = "position", v = p.x + 3 * i;
      else if (!std::isfinite(p.v[3 * i + k])) what = "velocity", v = p.v + 3 * i;
    }
    for (int k = wz; k < 3 && !what && !frictionless_; ++k)
      if (!std::isfinite(p.omega[3 * i + k])) what = "angular velocity", v = p.omega + 3 * i;
    if (!what) continue;
    lists_valid_ = false;  // the engine's copy is half loaded: the next step starts from scratch
    throw StateError("particle " + std::to_string(i) + " has a non-finite " + what + " " + coupler::formatVector(v) +
                         ": positions, velocities and spins must be finite",
                     {i});
  }
}

/// The caller's particles into the slots, in the caller's order (Sleeping: but those check_sleepers()
/// kept asleep); the ones that left their bounding spheres into moved_ (after `moved` already there;
/// none when full). full becomes true if a radius changed.
template <int D>
template <bool Sleeping>
inline typename EngineD<D>::LoadResult EngineD<D>::load_particles(const ParticleArrays& p, bool full, int moved) {
  const int n = n_;
  const Flag* kept = kept_asleep_.data();
  double spin_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const int s = order_.slot_of(i);
    if constexpr (Sleeping) {
      if (on(kept[s])) continue;
    }
    Motion<D>& h = motion_[s];
    Dynamics& y = dynamics_[s];
    const double r = p.radius[i];
    const double m = p.mass[i];
    if (r != h.radius || m != y.mass) {  // first step, or the caller changed the particle
      if (!(r > 0.0) || !std::isfinite(r) || !(m > 0.0) || !std::isfinite(m)) fail_radius_or_mass(i, r, m);
      full = full || r != h.radius;
      y.mass = m;
      h.radius = r;
      y.inv_mass = 1.0 / m;
      y.inv_inertia = 1.0 / (0.4 * m * r * r);
    }
    for (int k = 0; k < D; ++k) {
      h.x0[k] = p.x[3 * i + k];
      h.v[k] = p.v[3 * i + k];
    }
    if (frictionless_) {
      // spins are neither loaded nor checked: they stay zero inside the engine and the caller's
      // omega is kept
    } else if constexpr (D == 2) {
      const double wz = p.omega[3 * i + 2];
      y.spin = Vec3(0.0, 0.0, wz);
      spin_sum += wz;
    } else {
      const double wx = p.omega[3 * i], wy = p.omega[3 * i + 1], wz = p.omega[3 * i + 2];
      y.spin = Vec3(wx, wy, wz);
      spin_sum += wx + wy + wz;
    }
    if constexpr (Sleeping) {
      if (on(asleep_[s]) && woken_by_[s] == kWokenWithKick) {
        for (int k = 0; k < D; ++k) h.v[k] += p.kick[3 * i + k];  // the kick the caller left out
      }
      kept_asleep_[s] = Flag::no;
    }
    h.last_partner = kNoPartner;
    Prediction& e = predictions_[s];
    e.collisions = 0;
    e.state = Stillness::moving;
    if (box_.any_periodic()) shift_[s] = Vec::Zero();
    if (full) continue;
    if (left_sphere(s)) moved_[moved++] = s;
  }
  return LoadResult{full, moved, spin_sum};
}

/// Slot s (caller index i) was asleep at the end of the last step: it stays asleep (a static body
/// at rest: kKept) unless (d) the caller gave it a velocity or spin (kWokenAsGiven: it keeps the
/// caller's), (b) its kick differs from the one of the acceleration it fell asleep with by more than
/// wake_acceleration dt, or pulls it off its support (a component along the normal from the
/// support to it), or (c) its support, a particle awake at the end of the last step, has moved
/// away farther than rest_velocity dt, or the caller changed its radius or mass (kWokenWithKick: it
/// gets this step's kick, which the caller left out). Reads the caller's arrays only: the records of
/// a particle kept asleep stay as they are.
/// The particles asleep at the end of the last step, in the caller's order: kept asleep
/// (kept_asleep_) or woken (woken_by_, then loaded by load() as any particle). A kept one the
/// caller has moved gets its new position (and if it left its bounding sphere, into moved_, whose
/// count is returned; not when full: all lists are rebuilt anyway).
template <int D>
__attribute__((noinline)) int EngineD<D>::check_sleepers(const ParticleArrays& p, double dt, bool full) {
  int moved = 0;
  const int n = n_;
  const int* slot = order_.slots();
  const Flag* asleep = asleep_.data();
  Flag* kept = kept_asleep_.data();
  Sleeper* verdict = woken_by_.data();
  const SleepRecord* sleep = sleep_.data();
  Motion<D>* motion = motion_.data();
  const double *x = p.x, *v = p.v, *w = p.omega, *k = p.kick, *r = p.radius;
  const bool spins = !frictionless_;
  long kept_count = 0;
  for (int i = 0; i < n; ++i, x += 3, v += 3, w += 3, k += 3, ++r) {
    const int s = slot[i];
    if (!on(asleep[s])) continue;
    // The usual case in a few integer operations on the bits: the caller gave it the same radius,
    // no velocity or spin (0 or -0), the kick it fell asleep with (the same force), and did not
    // move it; its support is asleep too (or a wall). Anything else: keep_asleep() decides.
    const Motion<D>& h = motion[s];
    const SleepRecord& z = sleep[s];
    std::uint64_t velocity = 0, changed = bits_of(*r) ^ bits_of(h.radius);
    for (int a = 0; a < D; ++a) {
      velocity |= bits_of(v[a]);
      changed |= (bits_of(x[a]) ^ bits_of(h.x0[a])) | (bits_of(k[a]) ^ bits_of(z.kick[a]));
    }
    if (spins) {
      if constexpr (D == 2) velocity |= bits_of(w[2]);
      else velocity |= bits_of(w[0]) | bits_of(w[1]) | bits_of(w[2]);
    }
    const int support = z.support;
    const bool support_asleep = support < 0 ? support != kSupportLost : on(asleep[support]);
    if (!(changed | (velocity << 1)) && support_asleep) {
      kept[s] = Flag::yes;
      verdict[s] = kKept;
      ++kept_count;
      continue;
    }
    const Sleeper sleeper = keep_asleep(s, i, p, dt);
    verdict[s] = sleeper;
    if (sleeper != kKept) {
      kept[s] = Flag::no;  // woken: loaded below as any particle
      continue;
    }
    Motion<D>& m = motion_[s];
    std::uint64_t moved_bits = 0;  // the caller's position differs from the one the engine has
    for (int a = 0; a < D; ++a) moved_bits |= bits_of(x[a]) ^ bits_of(m.x0[a]);
    if (!moved_bits) continue;
    for (int a = 0; a < D; ++a) m.x0[a] = x[a];
    if (box_.any_periodic()) shift_[s] = Vec::Zero();
    if (!full && left_sphere(s)) moved_[moved++] = s;
  }
  asleep_at_start_ += kept_count;  // (keep_asleep() counted the ones it kept)
  return moved;
}

template <int D>
__attribute__((noinline)) typename EngineD<D>::Sleeper EngineD<D>::keep_asleep(int s, int i, const ParticleArrays& p, double dt) {
  Motion<D>& h = motion_[s];
  if ((bits_of(p.radius[i]) ^ bits_of(h.radius)) | (bits_of(p.mass[i]) ^ bits_of(dynamics_[s].mass))) {
    // a new radius or mass: the usual path loads it
    ++stats.woken_by_force;
    return kWokenWithKick;
  }
  // (d): any bit of a velocity or spin component but the sign set (0 and -0 are no velocity)
  std::uint64_t bits = 0;
  for (int k = 0; k < D; ++k) bits |= bits_of(p.v[3 * i + k]);
  if (!frictionless_) {
    if constexpr (D == 2) bits |= bits_of(p.omega[3 * i + 2]);
    else bits |= bits_of(p.omega[3 * i]) | bits_of(p.omega[3 * i + 1]) | bits_of(p.omega[3 * i + 2]);
  }
  if (bits << 1) {
    ++stats.woken_by_force;
    return kWokenAsGiven;
  }
  Vec kick;
  for (int k = 0; k < D; ++k) kick[k] = p.kick[3 * i + k];
  const SleepRecord& z = sleep_[s];
  const double tol = cfg.wake_acceleration * dt;
  if ((kick - z.acceleration.template head<D>() * dt).squaredNorm() > tol * tol) {  // (b)
    ++stats.woken_by_force;
    return kWokenWithKick;
  }
  if (z.support == kSupportLost) {  // (c): the support is gone
    ++stats.woken_by_support;
    return kWokenWithKick;
  }
  // (b): a contact can only push: a net force that pulls it off its support (a component along
  // the normal from the support to it) lifts it, however small the change
  Vec normal = Vec::Zero();  // from the support to the particle
  if (z.support >= 0) {
    for (int k = 0; k < D; ++k) normal[k] = p.x[3 * i + k] - p.x[3 * order_.caller_of(z.support) + k];
    normal = box_.min_image(normal);
  } else if (z.support <= wall_code(0)) {
    normal = box_.wall(-2 - z.support).normal;
  }
  if (kick.dot(normal) > 0.0) {
    ++stats.woken_by_force;
    return kWokenWithKick;
  }
  if (z.support >= 0 && !on(asleep_[z.support])) {  // (c): an awake support may have moved
    const int sp = z.support;
    if (normal.norm() - h.radius - motion_[sp].radius > cfg.rest_velocity * dt) {
      ++stats.woken_by_support;
      return kWokenWithKick;
    }
  }
  kept_asleep_[s] = Flag::yes;
  ++asleep_at_start_;
  return kKept;
}

template <int D>
inline void EngineD<D>::resize(int n) {
  n_ = n;
  motion_.assign(n, Motion<D>{});
  predictions_.assign(n, Prediction{});
  dynamics_.assign(n, Dynamics{});
  shift_.assign(n, Vec::Zero());
  grid_.resize(n);
  calendar_.reserve(n);
  moved_.assign(n, 0);
  bounced_.clear();
  bounced_.reserve(n);
  sleep_.assign(n, SleepRecord{});
  asleep_.assign(n, Flag::no);
  kept_asleep_.assign(n, Flag::no);
  woken_by_.assign(n, kAwake);
  near_awake_.assign(n, 0);
  marked_.assign(n, 0);
  dirty_.clear();
  active_.clear();
  all_dirty_ = true;
  any_asleep_ = false;
  stamp_ = 0;
  lists_.resize(n);
  order_.resize(n);
  lists_valid_ = false;
}

/// Slot i = caller index i; keys = ranks of the ids (unique ids required) or the indices.
template <int D>
inline void EngineD<D>::reset_order(const std::int64_t* id) {
  lists_valid_ = false;  // until the full rebuild that follows (also if the ids are refused)
  all_dirty_ = true;
  order_.reset(id, [this](int slot, int key) { predictions_[slot].key = key; });
}

/// Whether particle s (its position x0 just loaded) has left its bounding sphere. A particle the
/// caller wrapped across a periodic face is followed: its centre moves to the same image.
template <int D>
inline bool EngineD<D>::left_sphere(int s) {
  Motion<D>& h = motion_[s];
  Vec d = h.x0 - h.centre;
  if (d.squaredNorm() <= sphere_sq_) return false;
  d = box_.min_image(d);
  if (d.squaredNorm() <= sphere_sq_) {
    h.centre = h.x0 - d;  // the caller wrapped the particle: follow it with its centre
    return false;
  }
  return true;
}

/// Centres at the current positions (time 0), the data sorted by space, then lists from the
/// centres. The TC history is kept (with the particles: the slots are not reset here).
template <int D>
inline void EngineD<D>::full_rebuild() {
  setup_lists();
  for (int i = 0; i < n_; ++i) {
    wrap_into_box(i, 0.0);
    motion_[i].centre = motion_[i].x0;
  }
  if (cfg.sort_interval > 0.0) spatial_sort(/*lists_built=*/false);
  build_lists_from_centres();
  ++stats.full_rebuilds;
  lists_valid_ = true;
  check_overlaps();
}

/// A rebuild from scratch with the caller's history (slots = caller indices, just reset): each
/// particle's bounding-sphere centre and last collision time from it (a particle without one, a
/// NaN centre, starts at its position), then the lists from those centres. The overlap check
/// follows in load() with the particles that left their spheres, as in any step.
template <int D>
inline void EngineD<D>::restore_history(const ParticleArrays& p, double dt) {
  for (int s = 0; s < n_; ++s) {
    const double* h = p.history + static_cast<std::size_t>(kHistoryValues) * order_.caller_of(s);
    Vec c;
    for (int k = 0; k < D; ++k) c[k] = h[kHistoryCentre + k];
    if (c.allFinite()) {
      motion_[s].centre = c;
    } else {
      wrap_into_box(s, 0.0);
      motion_[s].centre = motion_[s].x0;
    }
    const double last = h[kHistoryLastCollision];
    dynamics_[s].last_collision = std::isnan(last) ? -kInf : last;
    asleep_[s] = flag(h[kHistoryAsleep] == 1.0);
    any_asleep_ = any_asleep_ || on(asleep_[s]);
    kept_asleep_[s] = Flag::no;
    SleepRecord& z = sleep_[s];
    z = SleepRecord{};
    if (on(asleep_[s])) {
      for (int k = 0; k < 3; ++k) {
        z.kick[k] = h[kHistorySleepKick + k];
        z.acceleration[k] = z.kick[k] / dt;
      }
      const double support = h[kHistorySupport];
      if (support >= 0.0) {
        const int sp = order_.slot_of_id(static_cast<std::int64_t>(support));
        z.support = sp >= 0 ? sp : kSupportLost;
      } else if (support <= -2.0) {
        z.support = static_cast<int>(support);  // wall_code(w)
      }
      if (!z.kick.allFinite()) asleep_[s] = Flag::no;  // no usable record: awake
    }
  }
  setup_lists();
  if (cfg.sort_interval > 0.0) spatial_sort(/*lists_built=*/false);
  build_lists_from_centres();
  ++stats.full_rebuilds;
  lists_valid_ = true;
  check_overlaps();
}

template <int D>
inline void EngineD<D>::resume(const GlobalHistory& h) {
  if (h.neighbour_row_width == 0) return;
  if (h.neighbour_row_width < NeighbourLists::kFirst + 1) {
    coupler::failInput("GlobalHistory::neighbour_row_width", std::to_string(h.neighbour_row_width),
                       "must be >= 3 (or 0: not known)");
  }
  lists_.set_width(h.neighbour_row_width);
  lists_valid_ = false;  // the next step builds its lists with this width
}

/// Particles that would leave their bounding sphere during this step on their straight path get
/// their new list now, centred on the middle of that path: no exit event (with its re-prediction
/// and heap updates) in the step unless a collision turns them, and the next list update only
/// after skin/2 + |v| dt/2 of travel. In key order, like the caller's moves in load().
template <int D>
inline void EngineD<D>::renew_lists_ahead(double dt, const ParticleArrays& p) {
  int m = 0;
  const Flag* kept = kept_asleep_.data();
  const bool some_kept = asleep_at_start_ > 0;
  for (int i = 0; i < n_; ++i) {
    if (some_kept && on(kept[i])) continue;  // asleep: at rest all the step
    const Motion<D>& h = motion_[i];
    const Vec end = h.x0 + h.v * dt;
    if ((end - h.centre).squaredNorm() < sphere_sq_) continue;  // inside at dt, hence all the step (convexity)
    // (a NaN or infinite position or velocity fails that test: looked for here, off the usual path)
    if (!(h.x0.allFinite() && h.v.allFinite())) require_finite(p);
    if (!(h.v.squaredNorm() * dt * dt < sphere_sq_)) continue;   // too fast to stay in any sphere: exit events
    moved_[m++] = i;
  }
  if (m == 0) return;
  std::sort(moved_.begin(), moved_.begin() + m, [this](int a, int b) { return predictions_[a].key < predictions_[b].key; });
  for (int k = 0; k < m; ++k) rebuild_list(moved_[k], 0.0, 0.5 * dt);
  stats.list_updates += m;
  updates_since_sort_ += m;
}

template <int D>
inline void EngineD<D>::check_overlaps() const {
  const double tol = 1.0 - cfg.overlap_tolerance;
  const auto& walls = box_.walls();
  for (int i = 0; i < n_; ++i) {
    const Motion<D>& mi = motion_[i];
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const double dist = (mi.x0 - walls[w].point).dot(walls[w].normal);
      const bool behind = dist < 0.0;
      if (behind || (cfg.overlap == OverlapPolicy::Error && dist < mi.radius * tol)) {
        std::ostringstream s;
        s.precision(10);
        s << "particle " << order_.caller_of(i) << " (radius " << mi.radius << " m) "
          << (behind ? "is behind " : "overlaps ") << walls[w].name << ": centre distance " << dist
          << " m" << (behind ? "" : " < radius; move it inside or use overlap policy Allow");
        throw StateError(s.str(), {order_.caller_of(i)});
      }
    }
    if (cfg.overlap != OverlapPolicy::Error) continue;
    const int* ri = lists_.row(i);
    for (int k = NeighbourLists::kFirst; k < NeighbourLists::kFirst + ri[NeighbourLists::kCount]; ++k) {
      const int j = ri[k];
      if (j <= i) continue;
      Vec d = motion_[j].x0 - mi.x0;
      d = box_.min_image(d);
      const double s = mi.radius + motion_[j].radius;
      if (d.squaredNorm() < s * s * tol * tol) {  // named by the caller's indices
        const int a = std::min(order_.caller_of(i), order_.caller_of(j)), b = std::max(order_.caller_of(i), order_.caller_of(j));
        std::ostringstream str;
        str.precision(10);
        str << "particles " << a << " and " << b << " overlap: centre distance " << d.norm()
            << " m < sum of radii " << s << " m (overlap policy Error; use Allow to let "
            << "approaching overlapping pairs collide at once)";
        throw StateError(str.str(), {a, b});
      }
    }
  }
}

}  // namespace lecosim::collision::detail
