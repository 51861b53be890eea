// Event-driven hard-sphere engine: see engine.hpp and docs/collision.md.
#include "lecosim/collision/engine.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstring>
#include <iostream>
#include <sstream>
#include <new>
#include <utility>

#include "lecosim/collision/error.hpp"

namespace lecosim::collision {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kNoPartner = -1;
/// Hot::last encoding: >= 0 particle index, -1 none, -2 - w wall w.
constexpr int wall_code(int w) { return -2 - w; }

enum Kind : std::uint8_t { kNone = 0, kPair, kWall, kExit };

const char* const kFaceNames[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
/// CPU time of the calling thread, s (immune to other processes sharing the core).
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

double pair_collision_time(const Vec3& r, const Vec3& v, double s) {
  const double b = r.dot(v);
  if (b >= 0.0) return kInf;
  const double dd = r.squaredNorm() - s * s;
  if (dd <= 0.0) return 0.0;
  const double disc = b * b - v.squaredNorm() * dd;
  if (disc <= 0.0) return kInf;
  return dd / (-b + std::sqrt(disc));  // = (-b - sqrt(disc)) / v^2 without cancellation
}

// ------------------------------------------------------------------------------------------------
struct Engine::Impl {
  explicit Impl(EngineConfig c) : cfg(std::move(c)) {}
  virtual ~Impl() = default;
  virtual const StepStats& step(double dt, const ParticleArrays& p) = 0;
  virtual void invalidate() = 0;
  virtual std::size_t working_set_bytes() const noexcept = 0;

  void warn(const std::string& msg) const {
    if (cfg.warn) cfg.warn(msg);
    else std::cerr << "WARNING: " << msg << std::endl;
  }

  EngineConfig cfg;
  StepStats stats;
  long total_collisions = 0;
  long total_escapes = 0;
  long total_tc = 0;
  long total_caps = 0;
  long total_frozen = 0;
  long total_resting = 0;
  double time = 0.0;
};

namespace {

/// Allocator of memory aligned to A bytes (a row of a neighbour list starts a cache line).
template <class T, std::size_t A>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U, A>&) {}
  template <class U>
  struct rebind {
    using other = AlignedAllocator<U, A>;
  };
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(A))); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(A)); }
  friend bool operator==(const AlignedAllocator&, const AlignedAllocator&) { return true; }
  friend bool operator!=(const AlignedAllocator&, const AlignedAllocator&) { return false; }
};

template <int D>
class EngineD final : public Engine::Impl {
  using Vec = Eigen::Matrix<double, D, 1>;
  struct WallD {
    Vec p;
    Vec n;
    Material m;
    std::string name;
  };
  // Per-particle data in records of one cache line each (Hot: two in 3D), grouped by who reads
  // them: an event of particle i reads i's Hot, Ev and list row and its neighbours' Hot; a
  // collision also reads both partners' Dyn. Beyond the caches an event's accesses go to memory
  // one line each, so a record never straddles two lines (docs/collision.md, section 4.6).
  /// What a pair prediction reads of a neighbour (x0, v, r in the first line), and the list centre.
  struct alignas(64) Hot {
    Vec x0 = Vec::Zero();
    Vec v = Vec::Zero();
    double r = 0.0;
    std::uint32_t cnt = 0;   // event counter: bumped whenever the velocity changes
    int last = kNoPartner;   // last collision partner in this step (wall_code(w) for walls)
    Vec c = Vec::Zero();     // list centre (bounding sphere of radius skin/2)
  };
  /// The particle's own event: its prediction, list, calendar place and per-step counts.
  struct alignas(64) Ev {
    double ev_t = kInf;
    std::uint64_t wmask = 0;  // walls within reach of the bounding sphere
    int partner = 0;
    std::uint32_t pc = 0;  // partner's counter when the event was predicted
    int key = 0;           // tie-break key: rank of the caller's id, or the caller's index
    int ncoll = 0;         // collisions in this step
    int hpos = -1;         // position in the current heap, -1 if not there
    int bucket = -1;       // calendar bucket, -1: in the current heap or not queued
    int qnext = -1, qprev = -1;  // bucket list links
    std::uint8_t kind = kNone;
    bool frozen = false;    // a static body (infinite mass, v = w = 0) for the rest of the step
    bool wakeable = false;  // frozen by the resting-contact rule: a fast impact sets it moving again
  };
  /// What only a collision of the particle needs.
  struct alignas(64) Dyn {
    double tlast = -kInf;  // absolute time of the last collision (TC model)
    double mass = 0.0, inv_m = 0.0, inv_i = 0.0;
    Vec3 w = Vec3::Zero();
  };
  static_assert(sizeof(Ev) == 64 && sizeof(Dyn) == 64 && sizeof(Hot) == (D == 2 ? 64 : 128), "one line per record");
  struct Link {
    Vec shift = Vec::Zero();  // periodic wraps applied inside this step (undone if !wrap_positions)
    int next = -1, prev = -1, cell = 0;
  };
  /// A heap entry orders by (t, key) as one unsigned 128-bit number: hi = the bits of the event
  /// time t, lo = the particle's key and slot (32 bits each). Event times in the heap are finite
  /// and >= +0, and the bits of such doubles order like their values. So events at the same time
  /// run in the order of the particles' keys, never in storage order (a restart or the caller's
  /// atom sort must not change the result). Comparisons and selections are done with integer
  /// bit operations, which keep the sibling minimum of sift_down() free of branches (with
  /// separate floating-point comparisons of t and key, or with unsigned __int128 and ?:, the
  /// compiler branched there: 2e3 to 2e4 more branch mispredictions per step at 3110 particles).
  struct HeapEntry {
    std::uint64_t lo, hi;
  };
  static HeapEntry heap_entry(double t, int key, int slot) {
    std::uint64_t bits;
    std::memcpy(&bits, &t, sizeof bits);
    return {(static_cast<std::uint64_t>(static_cast<std::uint32_t>(key)) << 32) | static_cast<std::uint32_t>(slot), bits};
  }
  static int slot_of_entry(const HeapEntry& e) { return static_cast<int>(static_cast<std::uint32_t>(e.lo)); }
  static int less(const HeapEntry& a, const HeapEntry& b) {
    return (a.hi < b.hi) | ((a.hi == b.hi) & (a.lo < b.lo));
  }
  /// take ? a : b without a branch (take is 0 or 1)
  static HeapEntry select(int take, const HeapEntry& a, const HeapEntry& b) {
    const std::uint64_t mask = -static_cast<std::uint64_t>(take);
    return {(a.lo & mask) | (b.lo & ~mask), (a.hi & mask) | (b.hi & ~mask)};
  }

 public:
  explicit EngineD(EngineConfig c) : Engine::Impl(std::move(c)) {
    const Domain& d = cfg.domain;
    for (int k = 0; k < D; ++k) {
      lo_[k] = d.lo[k];
      hi_[k] = d.hi[k];
      len_[k] = d.hi[k] - d.lo[k];
      periodic_[k] = d.periodic[k];
    }
    for (int f = 0; f < 2 * D; ++f) {
      if (!d.face_wall[f]) continue;
      const int k = f / 2;
      WallD w;
      w.p = Vec::Zero();
      w.n = Vec::Zero();
      w.p[k] = (f % 2 == 0) ? lo_[k] : hi_[k];
      w.n[k] = (f % 2 == 0) ? 1.0 : -1.0;
      w.m = cfg.wall;
      w.name = std::string("box face ") + kFaceNames[f];
      walls_.push_back(w);
      (f % 2 == 0 ? face_lo_ : face_hi_)[k] = true;
    }
    n_faces_ = static_cast<int>(walls_.size());
    for (const Plane& pl : cfg.planes) {
      WallD w;
      w.p = pl.point.template head<D>();
      w.n = pl.normal.template head<D>().normalized();
      w.m = pl.material;
      w.name = pl.name;
      walls_.push_back(w);
    }
    tc_ = cfg.tc;
    // No friction anywhere: no tangential impulse, so no collision changes a spin (issue 7).
    frictionless_ = cfg.particle.mu == 0.0 && cfg.wall.mu == 0.0;
    for (const Plane& pl : cfg.planes) frictionless_ = frictionless_ && pl.material.mu == 0.0;
    rest_v2_ = cfg.rest_velocity * cfg.rest_velocity;
    for (int k = 0; k < D; ++k) any_periodic_ = any_periodic_ || periodic_[k];
  }

  void invalidate() override {
    lists_valid_ = false;
    n_ = 0;
  }

  std::size_t working_set_bytes() const noexcept override {
    auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    return bytes(p_) + bytes(ev_) + bytes(dyn_) + bytes(link_) + bytes(nbr_) + bytes(head_) + bytes(heap_) +
           bytes(bhead_) + bytes(moved_) + bytes(cand_) + bytes(mark_) + bytes(slot_of_);
  }

  const StepStats& step(double dt, const ParticleArrays& p) override {
    const auto t_start = Clock::now();
    const double cpu_start = thread_cpu_seconds();
    if (!(dt > 0.0) || !std::isfinite(dt)) throw ParameterError("dt", dt, "> 0 and finite");
    if (p.n > 0 && (!p.x || !p.v || !p.omega || !p.radius || !p.mass)) {
      throw ParameterError("particles", "a null array", "x, v, omega, radius and mass all non-null");
    }
    const long caps_before = stats.cap_hits;
    stats = StepStats{};
    stats.cap_hits = caps_before;
    load(p);  // may throw; the caller's arrays are untouched until write_back()
    renew_lists_ahead(dt);
    predict_all(dt);
    stats.rebuild_seconds = seconds_since(t_start);
    stats.rebuild_cpu_seconds = thread_cpu_seconds() - cpu_start;

    double t_end = dt;
    if (cfg.scheduler == Scheduler::EventQueue) {
      t_end = run_queue(dt);
    } else {
      t_end = run_reference(dt);
    }
    const double cpu_write_back = thread_cpu_seconds();
    write_back(p, t_end);
    stats.write_back_cpu_seconds = thread_cpu_seconds() - cpu_write_back;
    stats.time_reached = t_end;
    total_collisions += stats.collisions;
    if (stats.frozen_particles > 0) {
      ++freeze_steps_;
      if (freeze_steps_ == next_freeze_warning_) {
        next_freeze_warning_ *= 10;
        std::ostringstream s;
        s << "lecosim collision: " << stats.frozen_particles << " particle(s) reached max_collisions_per_particle = "
          << cfg.max_collisions_per_particle << " in this step and were brought to rest for its remainder "
          << "(resting contacts; step " << freeze_steps_ << " with this remedy, next warning at step "
          << next_freeze_warning_ << " of it). Count: StepStats::frozen_particles";
        warn(s.str());
      }
    }
    total_frozen += stats.frozen_particles;
    total_resting += stats.resting_particles;
    total_tc += stats.tc_activations;
    total_escapes += stats.escapes;
    time += dt;
    stats.step_seconds = seconds_since(t_start);
    stats.step_cpu_seconds = thread_cpu_seconds() - cpu_start;
    return stats;
  }

 private:
  // ---------------------------------------------------------------- geometry helpers
  void min_image(Vec& dx) const {
    if (!any_periodic_) return;  // one predictable test instead of one per axis (pair predictions)
    for (int k = 0; k < D; ++k) {
      if (!periodic_[k]) continue;
      if (dx[k] > 0.5 * len_[k]) dx[k] -= len_[k];
      else if (dx[k] < -0.5 * len_[k]) dx[k] += len_[k];
    }
  }
  Vec pos(int i, double t) const { return p_[i].x0 + p_[i].v * t; }

  int cell_coord(double c, int k) const {
    int idx = static_cast<int>(std::floor((c - lo_[k]) * inv_cw_[k]));
    if (periodic_[k]) {
      idx %= nc_[k];
      if (idx < 0) idx += nc_[k];
    } else {
      idx = std::clamp(idx, 0, nc_[k] - 1);
    }
    return idx;
  }
  int cell_of(const Vec& c) const {
    int id = 0;
    for (int k = D - 1; k >= 0; --k) id = id * nc_[k] + cell_coord(c[k], k);
    return id;
  }
  template <class F>
  void for_each_near_cell(const Vec& c, F&& f) const {
    int from[D], to[D];
    for (int k = 0; k < D; ++k) {
      const int ck = cell_coord(c[k], k);
      if (periodic_[k] && nc_[k] < 3) {
        from[k] = 0;
        to[k] = nc_[k] - 1;
      } else if (periodic_[k]) {
        from[k] = ck - 1;
        to[k] = ck + 1;
      } else {
        from[k] = std::max(ck - 1, 0);
        to[k] = std::min(ck + 1, nc_[k] - 1);
      }
    }
    if (!any_periodic_) {  // the 3^D block clipped to the grid: no index wraps
      if constexpr (D == 2) {
        for (int b = from[1]; b <= to[1]; ++b)
          for (int a = from[0]; a <= to[0]; ++a) f(b * nc_[0] + a);
      } else {
        for (int cz = from[2]; cz <= to[2]; ++cz)
          for (int b = from[1]; b <= to[1]; ++b)
            for (int a = from[0]; a <= to[0]; ++a) f((cz * nc_[1] + b) * nc_[0] + a);
      }
      return;
    }
    auto wrap = [this](int a, int k) { return a < 0 ? a + nc_[k] : (a >= nc_[k] ? a - nc_[k] : a); };
    if constexpr (D == 2) {
      for (int b = from[1]; b <= to[1]; ++b) {
        const int row = wrap(b, 1) * nc_[0];
        for (int a = from[0]; a <= to[0]; ++a) f(row + wrap(a, 0));
      }
    } else {
      for (int cz = from[2]; cz <= to[2]; ++cz)
        for (int b = from[1]; b <= to[1]; ++b) {
          const int row = (wrap(cz, 2) * nc_[1] + wrap(b, 1)) * nc_[0];
          for (int a = from[0]; a <= to[0]; ++a) f(row + wrap(a, 0));
        }
    }
  }

  // ---------------------------------------------------------------- loading and lists
  // The engine keeps its particle data in its own order (slots), sorted by cell (spatial_sort);
  // slot_of_[i] maps the caller's index i to its slot, caller_of_ back.
  void load(const ParticleArrays& p) {
    const int n = static_cast<int>(p.n);
    const bool ids = p.id != nullptr;
    bool full = !lists_valid_ || n != n_ || ids != have_ids_;
    if (n != n_) resize(n);
    if (!full && ids && !same_order(p.id) && !follow_ids(p.id)) full = true;  // another particle set
    if (full) reset_order(p.id);  // identity mapping and fresh keys; the full rebuild sorts
    have_ids_ = ids;
    // One pass in the caller's order: check, copy, and find the particles that left their bounding
    // spheres (lists stay valid while every particle is within skin/2 of its list centre). A bad
    // radius or mass throws before the caller's arrays are touched; the engine's copy may then be
    // half loaded, so the next step starts from scratch (lists_valid_ = false).
    int moved = 0;
    for (int i = 0; i < n; ++i) {
      const int s = slot_of_[i];
      Hot& h = p_[s];
      Dyn& y = dyn_[s];
      const double r = p.radius[i];
      const double m = p.mass[i];
      if (r != h.r || m != y.mass) {  // first step, or the caller changed the particle
        if (!(r > 0.0) || !std::isfinite(r)) {
          lists_valid_ = false;
          throw ParameterError("radius[" + std::to_string(i) + "]", r, "> 0 and finite");
        }
        if (!(m > 0.0) || !std::isfinite(m)) {
          lists_valid_ = false;
          throw ParameterError("mass[" + std::to_string(i) + "]", m, "> 0 and finite");
        }
        full = full || r != h.r;
        y.mass = m;
        h.r = r;
        y.inv_m = 1.0 / m;
        y.inv_i = 1.0 / (0.4 * m * r * r);
      }
      for (int k = 0; k < D; ++k) {
        h.x0[k] = p.x[3 * i + k];
        h.v[k] = p.v[3 * i + k];
      }
      if (frictionless_) {
        // spins are not loaded: w stays zero inside the engine and the caller's omega is kept
      } else if constexpr (D == 2) {
        y.w = Vec3(0.0, 0.0, p.omega[3 * i + 2]);
      } else {
        y.w = Vec3(p.omega[3 * i], p.omega[3 * i + 1], p.omega[3 * i + 2]);
      }
      h.last = kNoPartner;
      Ev& e = ev_[s];
      e.ncoll = 0;
      e.frozen = false;
      e.wakeable = false;
      if (any_periodic_) link_[s].shift = Vec::Zero();
      if (full) continue;
      Vec d = h.x0 - h.c;
      if (d.squaredNorm() <= h2_) continue;
      min_image(d);
      if (d.squaredNorm() <= h2_) {
        h.c = h.x0 - d;  // the caller wrapped the particle: follow it with its centre
        continue;
      }
      moved_[moved++] = s;
    }
    if (full || moved > n / 16 + 1) {
      full_rebuild();
      return;
    }
    // In key order: intermediate list sizes (and with them a widening of all lists) then do not
    // depend on the caller's or the engine's order.
    std::sort(moved_.begin(), moved_.begin() + moved, [this](int a, int b) { return ev_[a].key < ev_[b].key; });
    for (int k = 0; k < moved; ++k) rebuild_list(moved_[k], 0.0);
    updates_since_sort_ += moved;
    if (moved > 0) check_overlaps();
    if (cfg.sort_interval > 0.0 && updates_since_sort_ >= cfg.sort_interval * n) spatial_sort(/*lists_built=*/true);
  }

  /// Particles that would leave their bounding sphere during this step on their straight path get
  /// their new list now, centred on the middle of that path: no exit event (with its re-prediction
  /// and heap updates) in the step unless a collision turns them, and the next list update only
  /// after skin/2 + |v| dt/2 of travel. In key order, like the caller's moves in load().
  void renew_lists_ahead(double dt) {
    int m = 0;
    for (int i = 0; i < n_; ++i) {
      const Hot& h = p_[i];
      const Vec end = h.x0 + h.v * dt;
      if ((end - p_[i].c).squaredNorm() < h2_) continue;  // inside at dt, hence all the step (convexity)
      if (!(h.v.squaredNorm() * dt * dt < h2_)) continue;   // too fast to stay in any sphere: exit events
      moved_[m++] = i;
    }
    if (m == 0) return;
    std::sort(moved_.begin(), moved_.begin() + m, [this](int a, int b) { return ev_[a].key < ev_[b].key; });
    for (int k = 0; k < m; ++k) rebuild_list(moved_[k], 0.0, 0.5 * dt);
    stats.list_updates += m;
    updates_since_sort_ += m;
  }

  /// The caller's ids are where they were in the last step (the usual case: one comparison of
  /// two arrays, no sort).
  bool same_order(const std::int64_t* id) const {
    return std::equal(id, id + n_, caller_id_.begin());
  }
  /// The caller reordered its particles (LIGGGHTS' atom sort, a restart): find every id's slot, so
  /// lists, TC history and keys stay. false if the set of ids changed (then everything is reset).
  bool follow_ids(const std::int64_t* id) {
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
    stats.caller_reordered = true;
    return true;
  }
  /// Slot i = caller index i; keys = ranks of the ids (unique ids required) or the indices.
  void reset_order(const std::int64_t* id) {
    lists_valid_ = false;  // until the full rebuild that follows (also if the ids are refused)
    for (int i = 0; i < n_; ++i) slot_of_[i] = caller_of_[i] = i;
    if (!id) {
      for (int i = 0; i < n_; ++i) ev_[i].key = i;
      return;
    }
    caller_by_id_.resize(n_);
    for (int i = 0; i < n_; ++i) caller_by_id_[i] = {id[i], i};
    std::sort(caller_by_id_.begin(), caller_by_id_.end());
    for (int k = 0; k < n_; ++k) {
      const auto [value, i] = caller_by_id_[k];
      if (k > 0 && value == caller_by_id_[k - 1].first) {
        const int first = std::min(i, caller_by_id_[k - 1].second), second = std::max(i, caller_by_id_[k - 1].second);
        throw ParameterError("id[" + std::to_string(second) + "]", std::to_string(value),
                             "unique (id[" + std::to_string(first) + "] has the same value)");
      }
      ev_[i].key = k;
      id_[i] = value;
    }
    std::copy(id, id + n_, caller_id_.begin());
  }

  void resize(int n) {
    n_ = n;
    p_.assign(n, Hot{});
    ev_.assign(n, Ev{});
    dyn_.assign(n, Dyn{});
    link_.assign(n, Link{});
    heap_.clear();
    heap_.reserve(n);
    moved_.assign(n, 0);
    cand_.assign(std::max(n, 1), 0);
    mark_.assign(n, 0u);
    mark_tag_ = 0;
    slot_of_.assign(n, 0);
    caller_of_.assign(n, 0);
    id_.assign(n, 0);
    caller_id_.assign(n, 0);
    lists_valid_ = false;
  }

  void setup_grid() {
    double rmax = 0.0;
    for (int i = 0; i < n_; ++i) rmax = std::max(rmax, p_[i].r);
    if (n_ == 0) rmax = 1.0;
    skin_ = cfg.skin * 2.0 * rmax;
    h2_ = 0.25 * skin_ * skin_;
    const double cut = 2.0 * rmax + skin_;
    long total = 1;
    for (int k = 0; k < D; ++k) {
      if (periodic_[k] && len_[k] < 2.0 * cut) {
        std::ostringstream s;
        s << "periodic length " << len_[k] << " m along " << "xyz"[k] << " is too short for the "
          << "minimum image: must be >= 2 (d_max + skin) = " << 2.0 * cut << " m";
        throw StateError(s.str());
      }
      nc_[k] = std::max(1, static_cast<int>(std::floor(len_[k] / cut)));
      total *= nc_[k];
    }
    const long max_cells = std::max<long>(64, 8L * n_);
    if (total > max_cells) {  // sparse system in a big box: coarser cells, bounded memory
      const double f = std::pow(static_cast<double>(total) / max_cells, 1.0 / D);
      total = 1;
      for (int k = 0; k < D; ++k) {
        nc_[k] = std::max(1, static_cast<int>(nc_[k] / f));
        total *= nc_[k];
      }
    }
    for (int k = 0; k < D; ++k) inv_cw_[k] = nc_[k] / len_[k];
    head_.assign(total, -1);
    if (stride_ == 0) set_stride(D == 2 ? 16 : 32);
  }

  void cell_insert(int i) {
    const int c = cell_of(p_[i].c);
    link_[i].cell = c;
    link_[i].prev = -1;
    link_[i].next = head_[c];
    if (head_[c] >= 0) link_[head_[c]].prev = i;
    head_[c] = i;
  }
  void cell_remove(int i) {
    if (link_[i].prev >= 0) link_[link_[i].prev].next = link_[i].next;
    else head_[link_[i].cell] = link_[i].next;
    if (link_[i].next >= 0) link_[link_[i].next].prev = link_[i].prev;
  }

  bool within_cutoff(int i, int j) const {
    Vec d = p_[j].c - p_[i].c;
    min_image(d);
    const double s = p_[i].r + p_[j].r + skin_;
    return d.squaredNorm() <= s * s;
  }

  std::uint64_t wall_mask(int i) const {
    std::uint64_t m = 0;
    const double reach = std::sqrt(h2_) * (1.0 + 1e-9) + 1e-12 * p_[i].r;
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const double dist = (p_[i].c - walls_[w].p).dot(walls_[w].n) - p_[i].r;
      if (dist <= reach) m |= (std::uint64_t{1} << w);
    }
    return m;
  }

  void wrap_into_box(int i, double t) {
    for (int k = 0; k < D; ++k) {
      if (!periodic_[k]) continue;
      const double xk = p_[i].x0[k] + p_[i].v[k] * t;
      const double s = xk < lo_[k] ? len_[k] : (xk >= hi_[k] ? -len_[k] : 0.0);
      p_[i].x0[k] += s;
      link_[i].shift[k] += s;
    }
  }

  /// Centres at the current positions (time 0), the data sorted by space, then lists from the
  /// centres. The TC history starts afresh (the particles or their arrangement are new).
  void full_rebuild() {
    setup_grid();
    for (int i = 0; i < n_; ++i) {
      wrap_into_box(i, 0.0);
      p_[i].c = p_[i].x0;
    }
    if (cfg.sort_interval > 0.0) spatial_sort(/*lists_built=*/false);
    build_lists_from_centres();
    ++stats.full_rebuilds;
    lists_valid_ = true;
    check_overlaps();
    for (int i = 0; i < n_; ++i) dyn_[i].tlast = -kInf;
  }

  // ---------------------------------------------------------------- spatial sort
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
  void spatial_sort(bool lists_built) {
    updates_since_sort_ = 0;
    order_.resize(n_);
    for (int s = 0; s < n_; ++s) {
      order_[s] = {(static_cast<std::uint64_t>(cell_of(p_[s].c)) << 32) | static_cast<std::uint32_t>(ev_[s].key), s};
    }
    std::sort(order_.begin(), order_.end());
    bool identity = true;
    for (int a = 0; a < n_; ++a) identity &= order_[a].second == a;
    ++stats.spatial_sorts;
    if (identity) return;
    newslot_.resize(n_);
    for (int a = 0; a < n_; ++a) newslot_[order_[a].second] = a;
    permute(p_, tmp_hot_);
    permute(ev_, tmp_ev_);
    permute(dyn_, tmp_dyn_);
    permute(link_, tmp_link_);
    permute(caller_of_, tmp_int_);
    permute(id_, tmp_id_);
    for (int a = 0; a < n_; ++a) slot_of_[caller_of_[a]] = a;
    if (!lists_built) return;
    // neighbour lists: rows moved to their new slots, entries renamed, partitions redone
    tmp_nbr_.resize(nbr_.size());
    const std::size_t stride = static_cast<std::size_t>(stride_);
    for (int a = 0; a < n_; ++a) {
      const int* from = &nbr_[static_cast<std::size_t>(order_[a].second) * stride];
      int* to = &tmp_nbr_[static_cast<std::size_t>(a) * stride];
      const int nnb = from[kNnb];
      int up = kFirst, down = kFirst + nnb;
      for (int k = kFirst; k < kFirst + nnb; ++k) {  // larger slots first (half list), smaller ones from the end
        const int b = newslot_[from[k]];
        if (b > a) to[up++] = b;
        else to[--down] = b;
      }
      to[kNnb] = nnb;
      to[kNup] = up - kFirst;
    }
    nbr_.swap(tmp_nbr_);
    std::fill(head_.begin(), head_.end(), -1);
    for (int a = n_ - 1; a >= 0; --a) cell_insert(a);  // each cell list in slot order
  }
  template <class T>
  void permute(std::vector<T>& v, std::vector<T>& tmp) const {
    tmp.resize(v.size());
    for (int a = 0; a < n_; ++a) tmp[a] = v[order_[a].second];
    v.swap(tmp);
  }

  void build_lists_from_centres() {
    for (;;) {
      std::fill(head_.begin(), head_.end(), -1);
      for (int i = 0; i < n_; ++i) cell_insert(i);
      nbr_.assign(static_cast<std::size_t>(n_) * stride_, 0);  // every count zero
      bool overflow = false;
      for (int i = 0; i < n_ && !overflow; ++i) {
        for_each_near_cell(p_[i].c, [&](int cell) {
          for (int j = head_[cell]; j >= 0 && !overflow; j = link_[j].next) {
            if (j <= i || !within_cutoff(i, j)) continue;
            if (row(i)[kNnb] == cap_ || row(j)[kNnb] == cap_) {
              overflow = true;
              break;
            }
            add_neighbour(i, j);
            add_neighbour(j, i);
          }
        });
      }
      if (!overflow) break;
      set_stride(2 * stride_);
    }
    for (int i = 0; i < n_; ++i) ev_[i].wmask = wall_mask(i);
  }

  // Each list is partitioned: entries [0, nup) have larger indices than the owner, [nup, nnb)
  // smaller ones, so the per-step rebuild walks each pair once without a test (half list).
  // Without branches (b > a is a coin toss): an "up" b takes the place of the first "down" entry,
  // which moves to the end; a "down" b goes to the end.
  void add_neighbour(int a, int b) {  // capacity checked by the caller
    int* r = row(a);
    int* l = r + kFirst;
    const int nnb = r[kNnb], nup = r[kNup];
    const int up = b > a;
    const int first_down = nup < nnb ? l[nup] : b;
    l[nnb] = up ? first_down : b;
    l[nup] = up ? b : first_down;
    r[kNup] = nup + up;
    r[kNnb] = nnb + 1;
  }
  void remove_neighbour(int a, int b) {
    int* r = row(a);
    int* l = r + kFirst;
    const int nnb = r[kNnb], nup = r[kNup];
    for (int k = 0; k < nnb; ++k) {
      if (l[k] != b) continue;
      if (k < nup) {  // fill the hole with the last "up" entry, that one's slot with the last entry
        l[k] = l[nup - 1];
        l[nup - 1] = l[nnb - 1];
        r[kNup] = nup - 1;
      } else {
        l[k] = l[nnb - 1];
      }
      r[kNnb] = nnb - 1;
      return;
    }
    assert(false && "neighbour lists must be symmetric");
  }

  /// Particle i left its bounding sphere at time t (or the caller moved it): new centre, new list.
  /// lead: the new centre is the position at t + lead on the straight path (see renew_lists_ahead()).
  void rebuild_list(int i, double t, double lead = 0.0) {
    wrap_into_box(i, t);
    const Vec xi = pos(i, t + lead);
    cell_remove(i);
    p_[i].c = xi;
    cell_insert(i);
    // candidates collected without a branch on the distance test, then added
    int nc = 0;
    int* cand = cand_.data();
    for_each_near_cell(p_[i].c, [&](int cell) {
      for (int j = head_[cell]; j >= 0; j = link_[j].next) {
        cand[nc] = j;
        nc += (j != i) & within_cutoff(i, j);
      }
    });
    // The new list mostly repeats the old one, so only the neighbours that left it or came into it
    // have their rows changed (a removal searches the row). The old neighbours are marked first;
    // those found again are unmarked (0, never a tag).
    if (mark_tag_ == std::numeric_limits<std::uint32_t>::max()) {  // before the tags wrap
      std::fill(mark_.begin(), mark_.end(), 0u);
      mark_tag_ = 0;
    }
    const std::uint32_t was = ++mark_tag_;
    int* ri = row(i);
    for (int k = kFirst; k < kFirst + ri[kNnb]; ++k) mark_[ri[k]] = was;
    bool overflow = nc > cap_;
    for (int k = 0; k < nc; ++k) overflow |= (mark_[cand[k]] != was) & (row(cand[k])[kNnb] == cap_);
    if (!overflow) {
      for (int k = 0; k < nc; ++k) {
        const int c = cand[k];
        if (mark_[c] == was) mark_[c] = 0;
        else add_neighbour(c, i);
      }
      for (int k = kFirst; k < kFirst + ri[kNnb]; ++k) {
        if (mark_[ri[k]] == was) remove_neighbour(ri[k], i);
      }
      ri[kNnb] = ri[kNup] = 0;
      for (int k = 0; k < nc; ++k) add_neighbour(i, cand[k]);
    }
    if (overflow) {  // a denser neighbourhood than ever before: wider lists for everybody
      set_stride(2 * stride_);
      build_lists_from_centres();
      ++stats.full_rebuilds;
    } else {
      ev_[i].wmask = wall_mask(i);
    }
  }

  void check_overlaps() const {
    const double tol = 1.0 - cfg.overlap_tolerance;
    for (int i = 0; i < n_; ++i) {
      for (std::size_t w = 0; w < walls_.size(); ++w) {
        const double dist = (p_[i].x0 - walls_[w].p).dot(walls_[w].n);
        const bool behind = dist < 0.0;
        if (behind || (cfg.overlap == OverlapPolicy::Error && dist < p_[i].r * tol)) {
          std::ostringstream s;
          s.precision(10);
          s << "particle " << caller_of_[i] << " (radius " << p_[i].r << " m) "
            << (behind ? "is behind " : "overlaps ") << walls_[w].name << ": centre distance " << dist
            << " m" << (behind ? "" : " < radius; move it inside or use overlap policy Allow");
          throw StateError(s.str(), {caller_of_[i]});
        }
      }
      if (cfg.overlap != OverlapPolicy::Error) continue;
      const int* ri = row(i);
      for (int k = kFirst; k < kFirst + ri[kNnb]; ++k) {
        const int j = ri[k];
        if (j <= i) continue;
        Vec d = p_[j].x0 - p_[i].x0;
        min_image(d);
        const double s = p_[i].r + p_[j].r;
        if (d.squaredNorm() < s * s * tol * tol) {  // named by the caller's indices
          const int a = std::min(caller_of_[i], caller_of_[j]), b = std::max(caller_of_[i], caller_of_[j]);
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

  // ---------------------------------------------------------------- predictions
  /// Collision time of particle a (the one whose events are predicted) with c, after t; T = the
  /// horizon minus t. a is passed by value so that its data stay in registers over a list.
  /// AtZero: t = 0 (the per-step predictions), which drops the dv t term.
  template <bool AtZero>
  double pair_time(const Hot a, const Hot& c, double t, double T) const {
    const Vec dv = c.v - a.v;
    Vec dx = c.x0 - a.x0;
    if constexpr (!AtZero) dx += dv * t;
    min_image(dx);
    // pair_collision_time() restricted to the horizon. Most listed pairs cannot touch before the
    // end of the step: f(tau) = |dx + dv tau|^2 - s^2 is still decreasing at T = horizon - t
    // (-b >= vv T) and still positive there. One well-predicted test skips sqrt and division.
    const double b = dx.dot(dv);
    const double vv = dv.squaredNorm();
    const double s = a.r + c.r;
    const double dd = dx.squaredNorm() - s * s;
    const double fT = dd + T * (2.0 * b + vv * T);
    if ((b >= 0.0) | ((-b >= vv * T) & (fT > 0.0))) return kInf;
    const double disc = b * b - vv * dd;  // > 0 whenever dd <= 0 and b < 0
    if (disc <= 0.0) return kInf;
    return t + std::max(dd, 0.0) / (std::sqrt(disc) - b);
  }
  double predict_wall(int i, int w, double t) const {
    const WallD& wl = walls_[w];
    const double vn = p_[i].v.dot(wl.n);
    if (vn >= 0.0) return kInf;
    const double h = (pos(i, t) - wl.p).dot(wl.n) - p_[i].r;
    if (h <= 0.0) return t;
    return t + h / (-vn);
  }
  double predict_exit(int i, double t) const {
    const double vv = p_[i].v.squaredNorm();
    if (vv == 0.0) return kInf;
    const Vec d = pos(i, t) - p_[i].c;
    const double b = d.dot(p_[i].v);
    const double cc = d.squaredNorm() - h2_;
    if (cc >= 0.0) return t;
    const double disc = std::sqrt(b * b - vv * cc);
    return t + (b > 0.0 ? -cc / (b + disc) : (disc - b) / vv);
  }
  bool mutual_last(int i, int j) const { return p_[i].last == j && p_[j].last == i; }

  void set_event(int i, double t, Kind k, int partner, std::uint32_t pc) {
    ev_[i].ev_t = t;
    ev_[i].kind = k;
    ev_[i].partner = partner;
    ev_[i].pc = pc;
  }

  /// Earliest event of particle i after time t (within the horizon), over its list, walls, exit.
  void recompute(int i, double t) {
    // A frozen particle (v = 0) still predicts its pairs: its neighbours may now run into it.
    double best = horizon_;
    Kind kind = kNone;
    int partner = 0;
    const int* li = row(i) + kFirst;
    const Hot a = p_[i];
    const double T = horizon_ - t;
    const int nnb = row(i)[kNnb];
    for (int k = 0; k < nnb; ++k) {
      const int j = li[k];
      const double tt = pair_time<false>(a, p_[j], t, T);
      // equal times: the partner with the smaller key (the list's order is storage order)
      if ((tt < best || (tt == best && kind == kPair && ev_[j].key < ev_[partner].key)) && !mutual_last(i, j)) {
        best = tt;
        kind = kPair;
        partner = j;
      }
    }
    for (std::uint64_t m = ev_[i].wmask; m; m &= m - 1) {
      const int w = __builtin_ctzll(m);
      if (p_[i].last == wall_code(w)) continue;
      const double tt = predict_wall(i, w, t);
      if (tt < best) {
        best = tt;
        kind = kWall;
        partner = w;
      }
    }
    // No exit before `best` if the particle is still in its sphere then (convexity, as in
    // predict_all()): the exact exit time with its square root and division only when needed.
    if (!((p_[i].x0 + p_[i].v * best - p_[i].c).squaredNorm() < h2_)) {
      const double te = predict_exit(i, t);
      if (te < best) {
        best = te;
        kind = kExit;
      }
    }
    if (kind == kNone) best = kInf;
    set_event(i, best, kind, partner, kind == kPair ? p_[partner].cnt : 0);
  }

  /// All predictions at the start of the step: each listed pair once, then walls and exits.
  void predict_all(double dt) {
    horizon_ = dt;
    cap_total_ = cfg.max_events_per_particle * std::max<long>(n_, 10);
    for (Ev& e : ev_) {
      e.ev_t = kInf;
      e.kind = kNone;
    }
    const bool queue = cfg.scheduler == Scheduler::EventQueue;
    if (queue) calendar_reset(dt);
    // One pass in slot order: when particle i is reached, every pair (k, i) with k < i has been
    // predicted already, so after its own pairs (j > i), walls and exit its event is final.
    for (int i = 0; i < n_; ++i) {
      const int* li = row(i) + kFirst;
      Ev& ei = ev_[i];
#ifndef NDEBUG
      for (int k = 0; k < row(i)[kNnb]; ++k) assert((k < row(i)[kNup]) == (li[k] > i) && "list partition");
#endif
      const Hot a = p_[i];
      const int nup = row(i)[kNup];
      for (int k = 0; k < nup; ++k) {  // j > i: each pair once
        const int j = li[k];
        const double tt = pair_time<true>(a, p_[j], 0.0, dt);
        if (tt > dt) continue;
        Ev& ej = ev_[j];
        // equal times: the partner with the smaller key, as in recompute() (visiting order is storage order)
        if (tt < ei.ev_t || (tt == ei.ev_t && ej.key < ev_[ei.partner].key)) set_event(i, tt, kPair, j, p_[j].cnt);
        if (tt < ej.ev_t || (tt == ej.ev_t && ei.key < ev_[ej.partner].key)) set_event(j, tt, kPair, i, p_[i].cnt);
      }
      for (std::uint64_t m = ei.wmask; m; m &= m - 1) {
        const int w = __builtin_ctzll(m);
        const double tt = predict_wall(i, w, 0.0);
        if (tt <= dt && tt < ei.ev_t) set_event(i, tt, kWall, w, 0);
      }
      // |x + v t - c|^2 is convex in t, so the particle stays in its sphere (|x - c| < skin/2)
      // until dt if it is inside at dt: no exit within the step, no square root or division
      if (!((p_[i].x0 + p_[i].v * dt - p_[i].c).squaredNorm() < h2_)) {
        const double te = predict_exit(i, 0.0);
        if (te <= dt && te < ei.ev_t) set_event(i, te, kExit, 0, 0);
      }
      if (!queue) continue;
      ev_[i].hpos = -1;
      if (ei.ev_t <= dt) bucket_link(i, bucket_index(ei.ev_t));
      else ev_[i].bucket = -1;
    }
  }

  // ---------------------------------------------------------------- calendar of the step
  // Events are queued in B buckets of equal width over [0, horizon] (a calendar queue, Brown 1988;
  // as used for event-driven MD by Paul, J. Comput. Phys. 221 (2007) 615): a bucket is an unsorted
  // doubly linked list, O(1) to insert into and remove from. Only the current bucket, the one of the
  // event being executed, is kept ordered, in the indexed heap below; when it runs empty the next
  // non-empty bucket is moved into the heap. Bucket indices are floor(t B / horizon), monotone in t,
  // so every event of a later bucket is strictly later: the events run in exactly the (t, key) order
  // of one heap over all of them, bit for bit, while the heap holds a few entries instead of N
  // (in the coupled bed ~1400 sift-downs of a 3110-entry heap per step cost more than the
  // predictions). Events clustered in time (a TC sequence) only make the current heap larger.
  int bucket_index(double t) const {
    return std::min(static_cast<int>(t * inv_bucket_width_), n_buckets_ - 1);  // t in [0, horizon]
  }
  void calendar_reset(double dt) {
    n_buckets_ = std::max(16, n_ / kParticlesPerBucket);
    inv_bucket_width_ = n_buckets_ / dt;
    bhead_.assign(n_buckets_, -1);
    cur_bucket_ = -1;
    heap_.clear();
  }
  void bucket_link(int i, int b) {
    Ev& qi = ev_[i];
    qi.bucket = b;
    qi.qprev = -1;
    qi.qnext = bhead_[b];
    if (qi.qnext >= 0) ev_[qi.qnext].qprev = i;
    bhead_[b] = i;
  }
  void bucket_unlink(int i) {
    Ev& qi = ev_[i];
    if (qi.qprev >= 0) ev_[qi.qprev].qnext = qi.qnext;
    else bhead_[qi.bucket] = qi.qnext;
    if (qi.qnext >= 0) ev_[qi.qnext].qprev = qi.qprev;
    qi.bucket = -1;
  }
  /// The current heap is empty: move the next non-empty bucket into it. false: no event left.
  bool next_bucket() {
    while (++cur_bucket_ < n_buckets_) {
      int i = bhead_[cur_bucket_];
      if (i < 0) continue;
      bhead_[cur_bucket_] = -1;
      for (; i >= 0; i = ev_[i].qnext) {
        ev_[i].bucket = -1;
        ev_[i].hpos = static_cast<int>(heap_.size());
        heap_.push_back(heap_entry(ev_[i].ev_t, ev_[i].key, i));
      }
      for (int k = (static_cast<int>(heap_.size()) - 2) / kArity; k >= 0; --k) sift_down(k);
      return true;
    }
    return false;
  }
  /// Puts particle i's (new) event time into the calendar, or removes it when it has none.
  void queue_update(int i) {
    const double t = ev_[i].ev_t;
    const bool keep = t <= horizon_;
    const int b = keep ? bucket_index(t) : -1;
    if (ev_[i].bucket >= 0) {
      if (b == ev_[i].bucket) return;  // unsorted bucket: nothing to reorder
      bucket_unlink(i);
    } else if (ev_[i].hpos >= 0 && !(keep && b <= cur_bucket_)) {
      heap_update(i, false);  // leaves the current heap
    }
    if (!keep) return;
    if (b > cur_bucket_) bucket_link(i, b);
    else heap_update(i, true);  // b < cur_bucket_ cannot happen (events are never earlier than now)
  }

  // ---------------------------------------------------------------- indexed 4-ary heap
  // (children of k: 4k+1 .. 4k+4, one cache line of entries; half the depth of a binary heap)
  static constexpr int kArity = 4;
  void sift_up(int k) {
    const HeapEntry e = heap_[k];
    while (k > 0) {
      const int parent = (k - 1) / kArity;
      if (!less(e, heap_[parent])) break;
      heap_[k] = heap_[parent];
      ev_[slot_of_entry(heap_[k])].hpos = k;
      k = parent;
    }
    heap_[k] = e;
    ev_[slot_of_entry(e)].hpos = k;
  }
  void sift_down(int k) {
    const int size = static_cast<int>(heap_.size());
    const HeapEntry e = heap_[k];
    for (;;) {
      const int first = kArity * k + 1;
      int c = first;
      HeapEntry emin;
      if (first + kArity <= size) {  // four siblings (all but the last group): a branch-free tournament
        // (selections by masks: with ?: the compiler branched here, 2.3e3 mispredictions per step)
        const HeapEntry e0 = heap_[first], e1 = heap_[first + 1], e2 = heap_[first + 2], e3 = heap_[first + 3];
        const int b01 = less(e1, e0), b23 = less(e3, e2);
        const HeapEntry m01 = select(b01, e1, e0), m23 = select(b23, e3, e2);
        const int b = less(m23, m01);
        emin = select(b, m23, m01);
        c = first + b01 + b * (2 + b23 - b01);
      } else {
        if (first >= size) break;
        emin = heap_[first];
        for (int cc = first + 1; cc < size; ++cc) {  // branch-free minimum of the siblings
          const HeapEntry ecc = heap_[cc];
          const int lt = less(ecc, emin);
          c = lt ? cc : c;
          emin = select(lt, ecc, emin);
        }
      }
      if (!less(emin, e)) break;
      heap_[k] = emin;
      ev_[slot_of_entry(emin)].hpos = k;
      k = c;
    }
    heap_[k] = e;
    ev_[slot_of_entry(e)].hpos = k;
  }
  /// Puts particle i's (new) event time into the heap (keep), or removes it from the heap.
  void heap_update(int i, bool keep) {
    const double t = ev_[i].ev_t;
    int k = ev_[i].hpos;
    if (k < 0) {
      if (!keep) return;
      k = static_cast<int>(heap_.size());
      heap_.push_back(heap_entry(t, ev_[i].key, i));
      sift_up(k);
      return;
    }
    if (!keep) {  // remove
      const HeapEntry last = heap_.back();
      heap_.pop_back();
      ev_[i].hpos = -1;
      if (slot_of_entry(last) == i) return;
      heap_[k] = last;
      ev_[slot_of_entry(last)].hpos = k;
      if (k > 0 && less(last, heap_[(k - 1) / kArity])) sift_up(k);
      else sift_down(k);
      return;
    }
    const HeapEntry old = heap_[k];
    heap_[k] = heap_entry(t, ev_[i].key, i);
    if (less(heap_[k], old)) sift_up(k);
    else sift_down(k);
  }

  // ---------------------------------------------------------------- collisions
  /// TC model with an impact-velocity bound: elastic and frictionless if a partner collided less
  /// than tc ago AND the normal impact speed vn is below tc_velocity (docs/collision.md, section 5).
  Material contact_material(const Material& base, int i, int j, double tabs, double vn) {
    if (tc_ > 0.0 && vn < cfg.tc_velocity &&
        (tabs - dyn_[i].tlast < tc_ || (j >= 0 && tabs - dyn_[j].tlast < tc_))) {
      const Material elastic{1.0, 0.0, base.xi};
      if (base.e != elastic.e || base.mu != elastic.mu) ++stats.tc_activations;
      return elastic;
    }
    return base;
  }
  static Vec3 embed(const Vec& a) {
    Vec3 r = Vec3::Zero();
    r.template head<D>() = a;
    return r;
  }
  /// A frozen particle is an obstacle of infinite mass (velocity zero) for the rest of the step.
  Body body(int i) const {
    return ev_[i].frozen ? Body{0.0, p_[i].r, 0.0} : Body{dyn_[i].inv_m, p_[i].r, dyn_[i].inv_i};
  }
  void count_collision(int i) {
    ++ev_[i].ncoll;
    if (ev_[i].frozen) return;  // its velocity did not change: the partners' predictions stay valid
    ++p_[i].cnt;
    stats.max_collisions_one_particle = std::max<long>(stats.max_collisions_one_particle, ev_[i].ncoll);
  }

  void do_pair(int i, int j, double t) {
    const Vec xi = pos(i, t);
    Vec dx = pos(j, t) - xi;
    min_image(dx);
    const Vec3 n = embed(dx.normalized());
    const double tabs = time + t;
    const Material m = contact_material(cfg.particle, i, j, tabs, dx.normalized().dot(p_[i].v - p_[j].v));
    const Vec xj = pos(j, t);
    if (frictionless_) {
      // mu = 0 everywhere: J = -jn n only (eq. 11); the spin terms of q are normal to n and the
      // torque n x J vanishes, so angular velocities are neither read nor changed (issue 7).
      const Vec nd = n.template head<D>();
      const Body bi = body(i), bj = body(j);
      const double qn = nd.dot(p_[i].v - p_[j].v);
      if (qn > 0.0) {
        const double jn = (1.0 + m.e) * qn / (bi.inv_mass + bj.inv_mass);
        p_[i].v -= (jn * bi.inv_mass) * nd;
        p_[j].v += (jn * bj.inv_mass) * nd;
      }
    } else {
      Vec3 vi = embed(p_[i].v), vj = embed(p_[j].v);
      const Impulse imp = collide(n, body(i), vi, dyn_[i].w, body(j), vj, dyn_[j].w, m);
      p_[i].v = vi.template head<D>();
      p_[j].v = vj.template head<D>();
      if (imp.sliding) ++stats.sliding_collisions;
    }
    p_[i].x0 = xi - p_[i].v * t;
    p_[j].x0 = xj - p_[j].v * t;
    count_collision(i);
    count_collision(j);
    p_[i].last = j;
    p_[j].last = i;
    dyn_[i].tlast = dyn_[j].tlast = tabs;
    ++stats.pair_collisions;
  }

  void do_wall(int i, int w, double t) {
    const Vec xi = pos(i, t);
    const Vec3 n = embed(-walls_[w].n);
    const double tabs = time + t;
    const Material m = contact_material(walls_[w].m, i, -1, tabs, -walls_[w].n.dot(p_[i].v));
    if (frictionless_) {  // normal impulse only (see do_pair); the wall has infinite mass
      const double qn = -walls_[w].n.dot(p_[i].v);
      if (qn > 0.0) p_[i].v += ((1.0 + m.e) * qn) * walls_[w].n;
    } else {
      Vec3 vi = embed(p_[i].v), v2 = Vec3::Zero(), w2 = Vec3::Zero();
      const Impulse imp = collide(n, body(i), vi, dyn_[i].w, Body::wall(), v2, w2, m);
      p_[i].v = vi.template head<D>();
      if (imp.sliding) ++stats.sliding_collisions;
    }
    p_[i].x0 = xi - p_[i].v * t;
    count_collision(i);
    p_[i].last = wall_code(w);
    dyn_[i].tlast = tabs;
    ++stats.wall_collisions;
  }

  // ------------------------------------------------------------- resting contacts (rest_velocity)
  /// Slow enough for the resting-contact rule: centre speed below rest_velocity. The spin is not
  /// part of the test: inside a TC sequence collisions are frictionless, so a spin picked up
  /// earlier is never damped, and a spinning particle would otherwise rattle in its cage forever.
  bool slow(int i) const {
    return rest_v2_ > 0.0 && !ev_[i].frozen && p_[i].v.squaredNorm() < rest_v2_;
  }
  /// A slow particle hit a static body (wall, or a particle at rest): the impact ends its motion
  /// for the rest of the step (normal and tangential contact velocity both zero, so e = 0 and full
  /// sticking for this one impact); it is a static body itself from now on, until woken. Counted as
  /// a collision of the particle. `partner` is the Hot::last code of the static body.
  void come_to_rest(int i, int partner, double t) {
    count_collision(i);  // before it is static: bumps its counter, so its partners re-predict
    const Vec xi = pos(i, t);
    p_[i].v = Vec::Zero();
    p_[i].x0 = xi;
    dyn_[i].w = Vec3::Zero();
    ev_[i].frozen = true;
    ev_[i].wakeable = true;
    p_[i].last = partner;
    dyn_[i].tlast = time + t;
    ++stats.resting_particles;
  }
  /// A particle at rest is hit by one that is not slow: it takes part in the collision as a free
  /// body again (v = w = 0 until the impulse), which conserves momentum.
  void wake_if_resting(int i) {
    if (!ev_[i].frozen || !ev_[i].wakeable) return;
    ev_[i].frozen = false;
    ev_[i].wakeable = false;
    ++stats.woken_particles;
  }

  /// Per-particle cap: the particle has had max_collisions_per_particle collisions in this step.
  /// It is brought to rest and acts as an obstacle of infinite mass until the end of the step
  /// (a resting contact that a hard-sphere model can only resolve by a collision sequence).
  bool freeze_if_capped(int i, double t) {
    if (ev_[i].frozen || ev_[i].ncoll < cfg.max_collisions_per_particle) return false;
    const Vec xi = pos(i, t);
    p_[i].v = Vec::Zero();
    p_[i].x0 = xi;
    dyn_[i].w = Vec3::Zero();
    ev_[i].frozen = true;
    ++p_[i].cnt;
    p_[i].last = kNoPartner;  // its velocity changed: the last partner may run into it again
    ++stats.frozen_particles;
    return true;
  }

  /// Total cap: ends the step at time t with a warning.
  bool total_cap_reached(double t, long events) {
    if (events < cap_total_) return false;  // inlined at every event; the rest is the rare case
    return report_cap(t, events);
  }
  __attribute__((noinline)) bool report_cap(double t, long events) {
    stats.cap_reached = true;
    ++stats.cap_hits;
    ++total_caps;
    std::ostringstream s;
    s << "lecosim collision: per-step cap reached at t = " << t << " s of dt = " << horizon_
      << " s after " << stats.pair_collisions + stats.wall_collisions << " collisions and " << events
      << " events (max_events_per_particle = " << cfg.max_events_per_particle << " x " << std::max<long>(n_, 10)
      << " particles); " << stats.frozen_particles << " particles were brought to rest by "
      << "max_collisions_per_particle = " << cfg.max_collisions_per_particle
      << ". The rest of the step is skipped: positions held at t. Likely inelastic collapse: "
         "raise tc or lower max_collisions_per_particle.";
    warn(s.str());
    return true;
  }

  /// Executes the event stored at particle i; returns false if it was stale (only recomputed).
  /// Sets `capped` if a cap stops the step.
  bool execute(int i, long events, bool& capped) {
    const double t = ev_[i].ev_t;
    switch (ev_[i].kind) {
      case kPair: {
        const int j = ev_[i].partner;
        if (p_[j].cnt != ev_[i].pc) {
          ++stats.stale_events;
          recompute(i, t);
          return false;
        }
        if (total_cap_reached(t, events)) {
          capped = true;
          return true;
        }
        const bool froze_i = freeze_if_capped(i, t);
        const bool froze_j = freeze_if_capped(j, t);
        if (!froze_i && !froze_j) {  // else re-predict: one partner is static now
          if (ev_[j].frozen && slow(i)) {
            come_to_rest(i, j, t);
            ++stats.pair_collisions;
          } else if (ev_[i].frozen && slow(j)) {
            come_to_rest(j, i, t);
            ++stats.pair_collisions;
          } else {
            wake_if_resting(i);
            wake_if_resting(j);
            do_pair(i, j, t);
          }
        }
        recompute(i, t);
        recompute(j, t);
        if (cfg.scheduler == Scheduler::EventQueue) queue_update(j);
        return true;
      }
      case kWall: {
        if (total_cap_reached(t, events)) {
          capped = true;
          return true;
        }
        if (!freeze_if_capped(i, t)) {
          if (slow(i)) {
            come_to_rest(i, wall_code(ev_[i].partner), t);
            ++stats.wall_collisions;
          } else {
            do_wall(i, ev_[i].partner, t);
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
          for (int k = 0; k < n_; ++k) recompute(k, t);  // lists were widened: refresh everybody
          if (cfg.scheduler == Scheduler::EventQueue) {
            for (int k = 0; k < n_; ++k) queue_update(k);
          }
        } else {
          recompute(i, t);
        }
        return true;
      }
      default:
        ev_[i].ev_t = kInf;
        return false;
    }
  }

  void prefetch_particle(int id) const {
    __builtin_prefetch(&ev_[id]);
    __builtin_prefetch(&p_[id]);
    __builtin_prefetch(row(id));
  }
  double run_queue(double dt) {
    long events = 0;
    while (!heap_.empty() || next_bucket()) {
      const int i = slot_of_entry(heap_.front());
      const double t = ev_[i].ev_t;
      if (!(t <= dt)) break;
      // The next event is most likely one of the root's children in the current heap or, when
      // the heap holds only this one, the first of the next bucket: start loading their data now,
      // it arrives while this event executes (events are scattered in memory by nature).
      const int last_child = std::min(static_cast<int>(heap_.size()) - 1, kArity);
      for (int c = 1; c <= last_child; ++c) prefetch_particle(slot_of_entry(heap_[c]));
      if (last_child == 0 && cur_bucket_ + 1 < n_buckets_ && bhead_[cur_bucket_ + 1] >= 0) {
        prefetch_particle(bhead_[cur_bucket_ + 1]);
      }
      bool capped = false;
      const bool done = execute(i, events, capped);
      if (capped) return t;
      if (done) ++events;
      queue_update(i);
    }
    return dt;
  }

  double run_reference(double dt) {
    long events = 0;
    double t = 0.0;
    for (;;) {
      // As in the paper: after every event, the next event of every particle is recomputed.
      for (int k = 0; k < n_; ++k) recompute(k, t);
      int first = -1;
      for (int k = 0; k < n_; ++k) {
        if (ev_[k].ev_t <= dt && (first < 0 || ev_[k].ev_t < ev_[first].ev_t ||
                                  (ev_[k].ev_t == ev_[first].ev_t && ev_[k].key < ev_[first].key))) {
          first = k;
        }
      }
      if (first < 0) return dt;
      t = ev_[first].ev_t;
      bool capped = false;
      if (execute(first, events, capped) && !capped) ++events;
      if (capped) return t;
    }
  }

  // ---------------------------------------------------------------- output
  void write_back(const ParticleArrays& p, double t_end) {
    double ket = 0.0, ker = 0.0;
    long escapes = 0;
    // Loop invariants in locals: the stores into the caller's double arrays could alias the
    // engine's own doubles, so the compiler would reload them for every particle.
    // A box face that is a wall is an escape bound; the others are at infinity (x < -inf and
    // x > +inf are false). The loop only keeps the bounding box of the positions (two packed
    // min/max); the particles are counted one by one only if it crosses a bound (an escape: a bug).
    double lo[D], hi[D], len[D], esc_lo[D], esc_hi[D];
    bool wrap[D];
    for (int k = 0; k < D; ++k) {
      lo[k] = lo_[k];
      hi[k] = hi_[k];
      len[k] = len_[k];
      esc_lo[k] = face_lo_[k] ? lo_[k] : -kInf;
      esc_hi[k] = face_hi_[k] ? hi_[k] : kInf;
      wrap[k] = periodic_[k] && cfg.wrap_positions;
    }
    const bool unwrap = any_periodic_ && !cfg.wrap_positions;
    const bool planes = walls_.size() > static_cast<std::size_t>(n_faces_);
    const bool frictionless = frictionless_;
    const int n = n_;
    const int* slot = slot_of_.data();
    const Hot* hot = p_.data();
    const Dyn* dyn = dyn_.data();
    Vec xmin = Vec::Constant(kInf), xmax = Vec::Constant(-kInf);
    for (int i = 0; i < n; ++i) {  // in the caller's order (so are the energy sums)
      const int s = slot[i];
      const Hot& h = hot[s];
      const Dyn& y = dyn[s];
      Vec x = h.x0 + h.v * t_end;
      xmin = xmin.cwiseMin(x);
      xmax = xmax.cwiseMax(x);
      if (planes) {
        for (std::size_t w = n_faces_; w < walls_.size(); ++w) {
          if ((x - walls_[w].p).dot(walls_[w].n) < 0.0) ++escapes;
        }
      }
      if (unwrap) x -= link_[s].shift;  // the caller keeps its images
      for (int k = 0; k < D; ++k) {
        if (wrap[k]) {
          if (x[k] < lo[k]) x[k] += len[k];
          else if (x[k] >= hi[k]) x[k] -= len[k];
        }
        p.x[3 * i + k] = x[k];
        p.v[3 * i + k] = h.v[k];
      }
      const double inertia = 0.4 * y.mass * h.r * h.r;
      if (frictionless) {  // spins unchanged by the step: the caller's values, not written
        const double* w = p.omega + 3 * i;
        const double w2 = D == 2 ? w[2] * w[2] : w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
        ker += 0.5 * inertia * w2;
      } else if constexpr (D == 2) {
        p.omega[3 * i + 2] = y.w.z();
        ker += 0.5 * inertia * y.w.z() * y.w.z();
      } else {
        for (int k = 0; k < 3; ++k) p.omega[3 * i + k] = y.w[k];
        ker += 0.5 * inertia * y.w.squaredNorm();
      }
      ket += 0.5 * y.mass * h.v.squaredNorm();
    }
    bool outside = false;
    for (int k = 0; k < D; ++k) outside = outside || xmin[k] < esc_lo[k] || xmax[k] > esc_hi[k];
    if (outside) {  // box faces: (x - p).n < 0 is a comparison of one coordinate
      for (int s = 0; s < n; ++s) {
        const Vec x = hot[s].x0 + hot[s].v * t_end;
        for (int k = 0; k < D; ++k) escapes += (x[k] < esc_lo[k]) + (x[k] > esc_hi[k]);
      }
    }
    stats.collisions = stats.pair_collisions + stats.wall_collisions;
    stats.ke_translational = ket;
    stats.ke_rotational = ker;
    stats.escapes = escapes;
    if (escapes > 0) {
      warn("lecosim collision: " + std::to_string(escapes) +
           " particle(s) found behind a wall after the step (escapes); this is a bug, please report it");
    }
  }

  // ---------------------------------------------------------------- state
  std::vector<WallD> walls_;
  double lo_[D]{}, hi_[D]{}, len_[D]{};
  bool face_lo_[D]{}, face_hi_[D]{};  // box faces that are walls (walls_[0, n_faces_)), then planes
  int n_faces_ = 0;
  bool periodic_[D]{};
  bool any_periodic_ = false;
  double tc_ = 0.0;
  double rest_v2_ = 0.0;  // rest_velocity^2
  bool frictionless_ = false;  // mu = 0 for every contact: angular velocities are not touched
  long freeze_steps_ = 0, next_freeze_warning_ = 1;

  int n_ = 0;
  bool lists_valid_ = false;
  std::vector<Hot> p_;    // read for every neighbour in a prediction
  std::vector<Ev> ev_;
  std::vector<Dyn> dyn_;
  std::vector<Link> link_;  // list centre and cell membership
  // Neighbour lists, one row of stride_ ints per slot, 64-byte aligned: [kNnb] the count, [kNup]
  // how many of the first entries have larger slots (half list), then the entries. The counts sit
  // in the row, so adding a particle to a neighbour's list touches that one line only.
  static constexpr int kNnb = 0, kNup = 1, kFirst = 2;
  std::vector<int, AlignedAllocator<int, 64>> nbr_, tmp_nbr_;
  int stride_ = 0, cap_ = 0;  // cap_ = stride_ - kFirst entries
  void set_stride(int stride) {
    stride_ = stride;
    cap_ = stride - kFirst;
  }
  int* row(int i) { return nbr_.data() + static_cast<std::size_t>(i) * stride_; }
  const int* row(int i) const { return nbr_.data() + static_cast<std::size_t>(i) * stride_; }
  double skin_ = 0.0, h2_ = 0.0, horizon_ = 0.0;
  long cap_total_ = 0;  // events per step before the total cap (max_events_per_particle x max(N, 10))
  // cell grid of the list centres (doubly linked lists per cell)
  int nc_[D]{};
  double inv_cw_[D]{};
  std::vector<int> head_;
  std::vector<HeapEntry> heap_;
  // calendar of the step (see calendar_reset())
  static constexpr int kParticlesPerBucket = 2;
  int n_buckets_ = 0, cur_bucket_ = -1;
  double inv_bucket_width_ = 0.0;
  std::vector<int> bhead_;   // first particle of each bucket, -1 if empty
  std::vector<int> moved_;
  std::vector<int> cand_;  // rebuild_list(): the new neighbours
  std::vector<std::uint32_t> mark_;  // rebuild_list(): old neighbours of the list being renewed
  std::uint32_t mark_tag_ = 0;
  // internal order (slots) against the caller's order, ids and spatial sort
  bool have_ids_ = false;
  std::vector<int> slot_of_;            // caller index -> slot
  std::vector<int> caller_of_;          // slot -> caller index
  std::vector<std::int64_t> id_;        // the caller's id of each slot (when ids are given)
  std::vector<std::int64_t> caller_id_; // the caller's ids in its order at the last step
  long updates_since_sort_ = 0;         // neighbour-list updates since the last spatial sort
  std::vector<std::pair<std::int64_t, int>> by_id_, caller_by_id_;  // scratch of follow_ids()
  std::vector<std::pair<std::uint64_t, int>> order_;  // (cell, key) -> old slot, sorted
  std::vector<int> newslot_;                          // old slot -> new slot
  std::vector<Hot> tmp_hot_;                          // scratch of the permutation
  std::vector<Ev> tmp_ev_;
  std::vector<Dyn> tmp_dyn_;
  std::vector<Link> tmp_link_;
  std::vector<int> tmp_int_;
  std::vector<std::int64_t> tmp_id_;
};

void validate_config(const EngineConfig& c) {
  const Domain& d = c.domain;
  if (d.dimension != 2 && d.dimension != 3) throw ParameterError("domain.dimension", d.dimension, "2 or 3");
  for (int k = 0; k < d.dimension; ++k) {
    const std::string axis(1, "xyz"[k]);
    if (!std::isfinite(d.lo[k]) || !std::isfinite(d.hi[k]) || !(d.hi[k] > d.lo[k])) {
      throw ParameterError("domain.hi." + axis, d.hi[k], "> domain.lo." + axis + " = " + std::to_string(d.lo[k]));
    }
    for (int s = 0; s < 2; ++s) {
      if (d.periodic[k] && d.face_wall[2 * k + s]) {
        throw ParameterError(std::string("domain.face_wall[") + kFaceNames[2 * k + s] + "]", "true",
                             "false on the periodic direction " + axis);
      }
    }
  }
  validate(c.particle, "particle.");
  validate(c.wall, "wall.");
  int nwalls = 0;
  for (int f = 0; f < 2 * d.dimension; ++f) nwalls += d.face_wall[f] ? 1 : 0;
  if (nwalls + c.planes.size() > 64) {
    throw ParameterError("planes.size()", static_cast<double>(c.planes.size()), "<= 64 - number of face walls");
  }
  for (std::size_t p = 0; p < c.planes.size(); ++p) {
    const std::string pre = "planes[" + std::to_string(p) + "].";
    validate(c.planes[p].material, pre.c_str());
    const Vec3& nn = c.planes[p].normal;
    if (!nn.allFinite() || !(nn.head(d.dimension).norm() > 0.0)) {
      throw ParameterError(pre + "normal", nn.norm(), "a finite non-zero vector (in the motion plane in 2D)");
    }
    if (d.dimension == 2 && nn.z() != 0.0) throw ParameterError(pre + "normal.z", nn.z(), "0 in dimension 2");
    for (int k = 0; k < d.dimension; ++k) {
      if (d.periodic[k] && nn[k] != 0.0) {
        throw ParameterError(pre + "normal." + std::string(1, "xyz"[k]), nn[k], "0 along a periodic direction");
      }
    }
    if (!c.planes[p].point.allFinite()) throw ParameterError(pre + "point", c.planes[p].point.norm(), "finite");
  }
  if (!(c.skin > 0.0 && c.skin <= 2.0)) throw ParameterError("skin", c.skin, "in (0, 2] (fraction of the largest diameter)");
  if (!(c.tc >= 0.0) || !std::isfinite(c.tc)) throw ParameterError("tc", c.tc, ">= 0 and finite (0 disables the TC model)");
  if (!(c.tc_velocity > 0.0)) throw ParameterError("tc_velocity", c.tc_velocity, "> 0 (m/s; infinity: the plain TC model)");
  if (!(c.rest_velocity >= 0.0) || !std::isfinite(c.rest_velocity)) {
    throw ParameterError("rest_velocity", c.rest_velocity, ">= 0 and finite (m/s; 0 disables the resting-contact rule)");
  }
  if (c.max_collisions_per_particle < 1) {
    throw ParameterError("max_collisions_per_particle", static_cast<double>(c.max_collisions_per_particle), ">= 1");
  }
  if (c.max_events_per_particle < 1) {
    throw ParameterError("max_events_per_particle", static_cast<double>(c.max_events_per_particle), ">= 1");
  }
  check_range("overlap_tolerance", c.overlap_tolerance, 0.0, 0.5);
  if (!(c.sort_interval >= 0.0) || !std::isfinite(c.sort_interval)) {
    throw ParameterError("sort_interval", c.sort_interval, ">= 0 and finite (list updates per particle; 0 disables the spatial sort)");
  }
}

}  // namespace

// ------------------------------------------------------------------------------------------------
Engine::Engine(EngineConfig config) {
  validate_config(config);
  if (config.domain.dimension == 2) impl_ = std::make_unique<EngineD<2>>(std::move(config));
  else impl_ = std::make_unique<EngineD<3>>(std::move(config));
}
Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;

const StepStats& Engine::step(double dt, const ParticleArrays& particles) { return impl_->step(dt, particles); }
const StepStats& Engine::last() const noexcept { return impl_->stats; }
long Engine::total_collisions() const noexcept { return impl_->total_collisions; }
long Engine::total_escapes() const noexcept { return impl_->total_escapes; }
long Engine::total_tc_activations() const noexcept { return impl_->total_tc; }
long Engine::total_cap_hits() const noexcept { return impl_->total_caps; }
long Engine::total_frozen() const noexcept { return impl_->total_frozen; }
long Engine::total_resting() const noexcept { return impl_->total_resting; }
double Engine::time() const noexcept { return impl_->time; }
std::size_t Engine::working_set_bytes() const noexcept { return impl_->working_set_bytes(); }
const EngineConfig& Engine::config() const noexcept { return impl_->cfg; }
void Engine::invalidate() { impl_->invalidate(); }

}  // namespace lecosim::collision
