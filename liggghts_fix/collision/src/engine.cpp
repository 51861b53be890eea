// Event-driven hard-sphere engine: see engine.hpp and docs/collision.md. This file puts the parts
// of EngineD (engine_d.hpp) together into one step and holds the public Engine (the check of its
// configuration is config.cpp).
#include "lecosim/collision/engine.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "engine_d.hpp"
#include "event_driver.hpp"
#include "lecosim/collision/error.hpp"
#include "lecosim/coupler/clock.hpp"
#include "loading.hpp"
#include "predictor.hpp"
#include "write_back.hpp"

namespace lecosim::collision {


double pair_collision_time(const Vec3& r, const Vec3& v, double s) {
  const double b = r.dot(v);
  if (b >= 0.0) return detail::kInf;
  const double dd = r.squaredNorm() - s * s;
  if (dd <= 0.0) return 0.0;
  const double disc = b * b - v.squaredNorm() * dd;
  if (disc <= 0.0) return detail::kInf;
  return dd / (-b + std::sqrt(disc));  // = (-b - sqrt(disc)) / v^2 without cancellation
}

namespace detail {

/// One step: the caller's arrays in, every prediction, the events in time order, the arrays out.
template <int D>
const StepStats& EngineD<D>::step(double dt, const ParticleArrays& p, double start_time) {
  const double wall_start = coupler::wallSeconds();
  const double cpu_start = coupler::threadCpuSeconds();
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    coupler::requireRange("dt", dt, 0.0, kInf, "s", coupler::Bound::open, coupler::Bound::open);
  }
  if (p.n > 0 && (!p.x || !p.v || !p.omega || !p.radius || !p.mass)) {
    coupler::failInput("particles", "a null array", "x, v, omega, radius and mass must all be non-null");
  }
  if (!std::isfinite(start_time)) coupler::failInput("start_time", coupler::formatValue(start_time), "must be finite");
  time = start_time;  // the TC model compares absolute times: the step's collisions at time + t
  const long caps_before = stats.cap_hits;
  stats = StepStats{};
  stats.cap_hits = caps_before;
  sleeping_ = cfg.sleep && p.kick != nullptr && cfg.rest_velocity > 0.0;
  kick_ = p.kick;
  ghost_ = p.ghost;
  ghost_collisions.clear();
  load(p, dt);  // may throw; the caller's arrays are untouched until write_back()
  renew_lists_ahead(dt, p);
  predict_all(dt);
  stats.rebuild_seconds = coupler::wallSeconds() - wall_start;
  stats.rebuild_cpu_seconds = coupler::threadCpuSeconds() - cpu_start;

  double t_end = dt;
  if (cfg.scheduler == Scheduler::EventQueue) {
    t_end = run_queue(dt);
  } else {
    t_end = run_reference(dt);
  }
  const double cpu_write_back = coupler::threadCpuSeconds();
  write_back(p, t_end);
  stats.write_back_cpu_seconds = coupler::threadCpuSeconds() - cpu_write_back;
  stats.time_reached = t_end;
  total_collisions += stats.collisions;
  if (stats.capped_particles > 0) {
    ++capped_steps_;
    if (capped_steps_ == next_cap_warning_) {
      next_cap_warning_ *= 10;
      std::ostringstream s;
      s << "lecosim collision: " << stats.capped_particles << " particle(s) reached max_collisions_per_particle = "
        << cfg.max_collisions_per_particle << " in this step and were brought to rest for its remainder "
        << "(resting contacts; step " << capped_steps_ << " with this remedy, next warning at step "
        << next_cap_warning_ << " of it). Count: StepStats::capped_particles";
      warn(s.str());
    }
  }
  total_capped += stats.capped_particles;
  total_resting += stats.resting_particles;
  total_tc += stats.tc_activations;
  total_escapes += stats.escapes;
  time = start_time + dt;
  stats.step_seconds = coupler::wallSeconds() - wall_start;
  stats.step_cpu_seconds = coupler::threadCpuSeconds() - cpu_start;
  return stats;
}

}  // namespace detail

// ------------------------------------------------------------------------------------------------
Engine::Engine(EngineConfig config) {
  validate_config(config);
  if (config.domain.dimension == 2) impl_ = std::make_unique<detail::EngineD<2>>(std::move(config));
  else impl_ = std::make_unique<detail::EngineD<3>>(std::move(config));
}
Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;

const StepStats& Engine::step(double dt, const ParticleArrays& particles) {
  return impl_->step(dt, particles, impl_->time);
}
const StepStats& Engine::step(double dt, const ParticleArrays& particles, double start_time) {
  return impl_->step(dt, particles, start_time);
}
GlobalHistory Engine::global_history() const noexcept { return impl_->global_history(); }
void Engine::resume(const GlobalHistory& h) { impl_->resume(h); }
const StepStats& Engine::last() const noexcept { return impl_->stats; }
const std::vector<GhostCollision>& Engine::ghost_collisions() const noexcept { return impl_->ghost_collisions; }
long Engine::total_collisions() const noexcept { return impl_->total_collisions; }
long Engine::total_escapes() const noexcept { return impl_->total_escapes; }
long Engine::total_tc_activations() const noexcept { return impl_->total_tc; }
long Engine::total_cap_hits() const noexcept { return impl_->total_caps; }
long Engine::total_capped() const noexcept { return impl_->total_capped; }
long Engine::total_resting() const noexcept { return impl_->total_resting; }
double Engine::time() const noexcept { return impl_->time; }
std::size_t Engine::working_set_bytes() const noexcept { return impl_->working_set_bytes(); }
const EngineConfig& Engine::config() const noexcept { return impl_->cfg; }
void Engine::invalidate() { impl_->invalidate(); }

}  // namespace lecosim::collision
