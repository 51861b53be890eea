#pragma once
// Internal: the rules that change a collision's outcome besides Louge's operator (docs/collision.md,
// section 5): the TC model, the resting-contact rule and the per-particle cap, with their
// parameters taken from the configuration once.
#include <cmath>

#include "lecosim/collision/engine.hpp"

namespace lecosim::collision::detail {

class ContactRules {
 public:
  explicit ContactRules(const EngineConfig& c)
      : tc_(c.tc), tc_velocity_(c.tc_velocity), rest_velocity_sq_(c.rest_velocity * c.rest_velocity),
        press_acceleration_(std::isfinite(c.wake_acceleration) ? c.wake_acceleration : 0.0),
        max_collisions_(c.max_collisions_per_particle) {}

  /// TC model with an impact-velocity bound (Luding & McNamara 1998): the collision at absolute
  /// time t is elastic and frictionless if a partner collided less than tc ago (last_1, last_2:
  /// their last collision times; a wall has none) AND the normal impact speed vn is below
  /// tc_velocity. activated: the model changed the material.
  Material material(const Material& base, double last_1, double last_2, bool two_particles, double t, double vn,
                    bool& activated) const {
    if (tc_ > 0.0 && vn < tc_velocity_ && (t - last_1 < tc_ || (two_particles && t - last_2 < tc_))) {
      const Material elastic{1.0, 0.0, base.xi};
      activated = base.e != elastic.e || base.mu != elastic.mu;
      return elastic;
    }
    activated = false;
    return base;
  }

  /// The resting-contact rule is on (rest_velocity > 0).
  bool resting_rule_on() const { return rest_velocity_sq_ > 0.0; }
  /// Slow enough for the resting-contact rule: centre speed^2 below rest_velocity^2. The spin is
  /// not part of the test: inside a TC sequence collisions are frictionless, so a spin picked up
  /// earlier is never damped, and a spinning particle would otherwise rattle in its cage forever.
  bool below_rest_speed(double speed_sq) const { return speed_sq < rest_velocity_sq_; }
  /// The resting-contact rule's second condition: the particle's net external acceleration (its
  /// kick / dt: gravity and the gas forces) presses it onto the body it hits, a.n < -a_press along
  /// the unit normal n from the body to it, with a_press = wake_acceleration (a particle asleep
  /// with a.n < -a_press whose acceleration changes by less than wake_acceleration, else woken,
  /// is still pressed onto its support: asleep, never pulled off it). wake_acceleration = inf
  /// (never woken by the force): any pressing component, a_press = 0. Arguments: kick.n and
  /// |n| dt for a normal n of any length.
  bool presses(double kick_dot_normal, double normal_length_dt) const {
    return kick_dot_normal < -press_acceleration_ * normal_length_dt;
  }

  /// The per-particle cap: a particle with this many collisions in a step is brought to rest.
  bool at_cap(int collisions) const { return collisions >= max_collisions_; }

 private:
  double tc_ = 0.0, tc_velocity_ = 0.0;
  double rest_velocity_sq_ = 0.0;
  double press_acceleration_ = 0.0;
  long max_collisions_ = 0;
};

}  // namespace lecosim::collision::detail
