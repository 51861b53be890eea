#pragma once
// Internal: the engine in D dimensions. This header declares it, with its state grouped by part;
// each part's functions are defined in a header of their own, all compiled in engine.cpp (one
// translation unit, so the hot loops inline across the parts):
//
//   list_maintenance.hpp  cell grid, neighbour lists from the bounding-sphere centres, spatial sort
//   loading.hpp           the caller's arrays in, ids followed, rebuilds from scratch, overlap checks
//   predictor.hpp         each particle's next event (predictions.hpp: pair, wall and exit times)
//   collisions.hpp        pair and wall collisions with the contact rules (contact_rules.hpp)
//   event_driver.hpp      the events in time order (event_calendar.hpp), the total cap
//   write_back.hpp        the caller's arrays out, energies, escapes
//   engine.cpp            Engine::step(): the parts in order; the public Engine; the config check
//
// Components with their own data: BoxGeometry (box_geometry.hpp), CellGrid (cell_grid.hpp),
// NeighbourLists (neighbour_lists.hpp), EventCalendar, SlotOrder (slot_order.hpp), ContactRules;
// per-particle records in particle_records.hpp.
#include <cstdint>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "box_geometry.hpp"
#include "cell_grid.hpp"
#include "contact_rules.hpp"
#include "event_calendar.hpp"
#include "lecosim/collision/engine.hpp"
#include "neighbour_lists.hpp"
#include "particle_records.hpp"
#include "slot_order.hpp"

namespace lecosim::collision {

/// What every dimension's engine has: the configuration, the last step's figures and the totals.
struct Engine::Impl {
  explicit Impl(EngineConfig c) : cfg(std::move(c)) {}
  virtual ~Impl() = default;
  virtual const StepStats& step(double dt, const ParticleArrays& p, double start_time) = 0;
  virtual void invalidate() = 0;
  virtual GlobalHistory global_history() const noexcept = 0;
  virtual void resume(const GlobalHistory& h) = 0;
  virtual std::size_t working_set_bytes() const noexcept = 0;

  void warn(const std::string& msg) const {
    if (cfg.warn) cfg.warn(msg);
    else std::cerr << "WARNING: " << msg << std::endl;
  }

  EngineConfig cfg;
  StepStats stats;
  std::vector<GhostCollision> ghost_collisions;  ///< of the last step (ParticleArrays::ghost)
  long total_collisions = 0;
  long total_escapes = 0;
  long total_tc = 0;
  long total_caps = 0;
  long total_capped = 0;
  long total_resting = 0;
  double time = 0.0;
};

namespace detail {

template <int D>
class EngineD final : public Engine::Impl {
 public:
  using Vec = Eigen::Matrix<double, D, 1>;
  explicit EngineD(EngineConfig c);
  const StepStats& step(double dt, const ParticleArrays& p, double start_time) override;  // engine.cpp
  void invalidate() override {
    lists_valid_ = false;
    n_ = 0;
  }
  GlobalHistory global_history() const noexcept override { return GlobalHistory{lists_.stride()}; }
  void resume(const GlobalHistory& h) override;
  std::size_t working_set_bytes() const noexcept override;

 private:
  // ------------------------------------------------------------ list_maintenance.hpp
  void setup_lists();
  template <bool Periodic>
  bool within_cutoff(int i, int j) const;
  template <bool Periodic>
  int collect_candidates(int i);
  std::uint64_t wall_mask(int i) const;
  void wrap_into_box(int i, double t);
  void build_lists_from_centres();
  void rebuild_list(int i, double t, double lead = 0.0);
  void spatial_sort(bool lists_built);
  // ------------------------------------------------------------ loading.hpp
  void load(const ParticleArrays& p, double dt);
  enum Sleeper : std::uint8_t { kAwake, kKept, kWokenWithKick, kWokenAsGiven };
  Sleeper keep_asleep(int s, int i, const ParticleArrays& p, double dt);
  int check_sleepers(const ParticleArrays& p, double dt, bool full);
  struct LoadResult {
    bool full;
    int moved;
    double spin_sum;
  };
  template <bool Sleeping>
  LoadResult load_particles(const ParticleArrays& p, bool full, int moved);
  void stamp_sleepers_near_awake();
  void require_finite(const ParticleArrays& p);
  [[noreturn]] void fail_radius_or_mass(int i, double r, double m);
  void resize(int n);
  void reset_order(const std::int64_t* id);
  void full_rebuild();
  void restore_history(const ParticleArrays& p, double dt);
  bool left_sphere(int s);
  void renew_lists_ahead(double dt, const ParticleArrays& p);
  void check_overlaps() const;
  // ------------------------------------------------------------ predictor.hpp
  void recompute(int i, double t);
  void predict_all(double dt);
  template <bool OnlyActive>
  void predict_pass(double dt, bool queue);
  void set_event(int i, double t, EventKind k, int partner, std::uint32_t partner_version);
  bool mutual_last(int i, int j) const {
    return motion_[i].last_partner == j && motion_[j].last_partner == i;
  }
  // ------------------------------------------------------------ collisions.hpp
  Material contact_material(const Material& base, int i, int j, double t_abs, double vn);
  Body body(int i) const;
  void count_collision(int i);
  void do_pair(int i, int j, double t, bool partner_at_rest = false);
  void do_wall(int i, int w, double t);
  bool slow(int i) const;
  bool pressed_onto(int i, const Vec& normal) const;
  bool support_normal(int j, double t, Vec& normal) const;
  bool pushed_off_support(int j, int by, double t) const;
  void slow_onto_static(int i, int j, double t);
  bool caged(int i) const;
  void stop_in_cage(int i, double t);
  void come_to_rest(int i, int partner, double t);
  void wake_if_resting(int i);
  bool stop_if_capped(int i, double t);
  // ------------------------------------------------------------ event_driver.hpp
  void execute_pair(int i, int j, double t);
  void execute_pair_recorded(int i, int j, double t);
  bool execute(int i, long events, bool& capped);
  bool total_cap_reached(double t, long events);
  bool report_cap(double t, long events);
  void prefetch_particle(int i) const;
  double run_queue(double dt);
  double run_reference(double dt);
  // ------------------------------------------------------------ write_back.hpp
  void write_back(const ParticleArrays& p, double t_end);
  struct WriteSums {
    double ke_translational = 0.0, ke_rotational = 0.0;
    long escapes = 0;
  };
  template <bool Listed, bool Sleeping>
  long write_particles(const ParticleArrays& p, double t_end, WriteSums& sums);

  Vec pos(int i, double t) const { return motion_[i].x0 + motion_[i].v * t; }
  static Vec3 embed(const Vec& a) {
    Vec3 r = Vec3::Zero();
    r.template head<D>() = a;
    return r;
  }

  // ------------------------------------------------------------ state
  BoxGeometry<D> box_;
  ContactRules rules_;
  bool frictionless_ = false;  ///< mu = 0 for every contact: angular velocities are not touched
  int n_ = 0;
  // per-particle records, indexed by slot (the engine's own order, SlotOrder)
  std::vector<Motion<D>> motion_;        ///< read for every neighbour in a prediction
  std::vector<Prediction> predictions_;
  std::vector<Dynamics> dynamics_;
  std::vector<Vec> shift_;               ///< periodic wraps applied inside this step (undone at the write-back)
  SlotOrder order_;
  // neighbour lists and what they are built from
  bool lists_valid_ = false;
  double skin_ = 0.0;       ///< list skin, m: lists hold pairs within R_i + R_j + skin
  double sphere_sq_ = 0.0;  ///< bounding-sphere radius^2 = (skin/2)^2
  CellGrid<D> grid_;
  NeighbourLists lists_;
  long updates_since_sort_ = 0;  ///< neighbour-list updates since the last spatial sort
  std::vector<int> moved_;       ///< scratch: particles whose lists are renewed at the step start
  std::vector<int> bounced_;     ///< particles at rest whose last partner a bounce set in this step
  // sleeping across steps (EngineConfig::sleep, with the caller's kicks)
  bool sleeping_ = false;              ///< this step: particles at rest stay asleep
  const double* kick_ = nullptr;       ///< this step's kicks, in the caller's order
  const std::uint8_t* ghost_ = nullptr;  ///< this step's ghost flags, in the caller's order (ParticleArrays::ghost)
  std::vector<SleepRecord> sleep_;     ///< per slot: what an asleep particle fell asleep with
  std::vector<Flag> asleep_;   ///< per slot: asleep at the end of the last step
  std::vector<Flag> kept_asleep_;  ///< per slot: asleep at the start of this step (not woken in load)
  std::vector<Sleeper> woken_by_;      ///< per slot: check_sleepers()' verdict, read by load()
  std::vector<std::uint32_t> near_awake_;  ///< per slot: == stamp_: an asleep particle with an awake neighbour
  std::uint32_t stamp_ = 0;
  long asleep_at_start_ = 0;           ///< particles asleep at the start of this step
  bool any_asleep_ = false;            ///< some asleep_ is yes (else every flag is no: nothing to keep in order)
  // With particles asleep, a step touches only the active ones (awake, or asleep next to an awake
  // one): the others' predictions stay clean (no event, out of the calendar) from step to step.
  std::vector<int> active_;            ///< this step's active slots, ascending
  std::vector<std::uint32_t> marked_;  ///< per slot: == stamp_: in active_ or dirty_ this step
  std::vector<int> dirty_;             ///< slots whose prediction this step made (to be cleaned next step)
  bool all_dirty_ = true;              ///< every prediction to be cleaned (a step without the active list)
  long kept_woken_ = 0;                ///< particles kept asleep at the start, woken by an impact in this step
  std::vector<int> callers_;           ///< write_back(): the caller's indices of the particles to write
  void touch(int j) {
    if (marked_[j] != stamp_) {
      marked_[j] = stamp_;
      dirty_.push_back(j);
    }
  }
  // the step
  EventCalendar<Prediction> calendar_;
  double horizon_ = 0.0;    ///< dt of the step
  long max_events_ = 0;     ///< events per step before the total cap (max_events_per_particle x max(N, 10))
  long capped_steps_ = 0, next_cap_warning_ = 1;  ///< steps with particles at the per-particle cap
  /// scratch of the spatial sort's permutation
  struct SortScratch {
    std::vector<std::pair<std::uint64_t, int>> order;  ///< (cell, key) -> old slot, sorted
    std::vector<int> new_slot;                          ///< old slot -> new slot
    std::vector<Motion<D>> motion;
    std::vector<Prediction> predictions;
    std::vector<Dynamics> dynamics;
    std::vector<Vec> shift;
    std::vector<SleepRecord> sleep;
    std::vector<Flag> asleep, kept_asleep;
    std::vector<int> ints;
    std::vector<std::int64_t> ids;
  } sort_;
};

template <int D>
EngineD<D>::EngineD(EngineConfig c)
    : Engine::Impl(std::move(c)), box_(cfg.domain, cfg.wall, cfg.planes), rules_(cfg) {
  // No friction anywhere: no tangential impulse, so no collision changes a spin (issue 7).
  frictionless_ = cfg.particle.mu == 0.0 && cfg.wall.mu == 0.0;
  for (const Plane& pl : cfg.planes) frictionless_ = frictionless_ && pl.material.mu == 0.0;
}

template <int D>
std::size_t EngineD<D>::working_set_bytes() const noexcept {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(motion_) + bytes(predictions_) + bytes(dynamics_) + bytes(shift_) + lists_.bytes() + grid_.bytes() +
         calendar_.bytes() + bytes(moved_) + order_.bytes() + bytes(sleep_) + bytes(asleep_) + bytes(kept_asleep_) +
         bytes(near_awake_);
}

}  // namespace detail
}  // namespace lecosim::collision
