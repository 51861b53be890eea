#pragma once
// Internal, part of EngineD (engine_d.hpp): a pair or wall collision with Louge's operator and the
// contact rules (docs/collision.md, section 5): the TC model's material, particles brought to rest
// (resting-contact rule, woken by a faster impact) and particles stopped at the per-particle cap.
#include "engine_d.hpp"

namespace lecosim::collision::detail {

/// TC model with an impact-velocity bound: elastic and frictionless if a partner collided less
/// than tc ago AND the normal impact speed vn is below tc_velocity (j < 0: a wall).
template <int D>
inline Material EngineD<D>::contact_material(const Material& base, int i, int j, double t_abs, double vn) {
  bool activated = false;
  const Material m = rules_.material(base, dynamics_[i].last_collision, j >= 0 ? dynamics_[j].last_collision : -kInf,
                                     j >= 0, t_abs, vn, activated);
  if (activated) ++stats.tc_activations;
  return m;
}

/// A particle at rest (capped or resting) is an obstacle of infinite mass (velocity zero) for the
/// rest of the step.
template <int D>
inline Body EngineD<D>::body(int i) const {
  return predictions_[i].state != Stillness::moving
             ? Body{0.0, motion_[i].radius, 0.0}
             : Body{dynamics_[i].inv_mass, motion_[i].radius, dynamics_[i].inv_inertia};
}

template <int D>
inline void EngineD<D>::count_collision(int i) {
  Prediction& e = predictions_[i];
  ++e.collisions;
  if (e.state != Stillness::moving) return;  // its velocity did not change: the partners' predictions stay valid
  ++motion_[i].version;
  stats.max_collisions_one_particle = std::max<long>(stats.max_collisions_one_particle, e.collisions);
}

/// A pair collision at time t. j static (resting or capped) has infinite mass (body()); with
/// `partner_at_rest` (bounce_off_static) only i's records change, but j's last partner (the
/// re-collision guard), reset at the step's end for a particle asleep through it.
template <int D>
inline void EngineD<D>::do_pair(int i, int j, double t, bool partner_at_rest) {
  Motion<D>& mi = motion_[i];
  Motion<D>& mj = motion_[j];
  const Vec xi = pos(i, t);
  Vec dx = pos(j, t) - xi;
  dx = box_.min_image(dx);
  const Vec3 n = embed(dx.normalized());
  const double t_abs = time + t;
  const Material m = contact_material(cfg.particle, i, j, t_abs, dx.normalized().dot(mi.v - mj.v));
  const Vec xj = pos(j, t);
  if (frictionless_) {
    // mu = 0 everywhere: J = -jn n only (eq. 11); the spin terms of q are normal to n and the
    // torque n x J vanishes, so angular velocities are neither read nor changed (issue 7).
    const Vec nd = n.template head<D>();
    const Body bi = body(i), bj = body(j);
    const double qn = nd.dot(mi.v - mj.v);
    if (qn > 0.0) {
      const double jn = (1.0 + m.e) * qn / (bi.inv_mass + bj.inv_mass);
      mi.v -= (jn * bi.inv_mass) * nd;
      mj.v += (jn * bj.inv_mass) * nd;
    }
  } else {
    Vec3 vi = embed(mi.v), vj = embed(mj.v);
    const Impulse imp = collide(n, body(i), vi, dynamics_[i].spin, body(j), vj, dynamics_[j].spin, m);
    mi.v = vi.template head<D>();
    mj.v = vj.template head<D>();
    if (imp.sliding) ++stats.sliding_collisions;
  }
  mi.x0 = xi - mi.v * t;
  count_collision(i);
  mi.last_partner = j;
  dynamics_[i].last_collision = t_abs;
  ++stats.pair_collisions;
  if (partner_at_rest) {
    if (on(kept_asleep_[j]) && mj.last_partner == kNoPartner) bounced_.push_back(j);  // (once per slot and step)
    mj.last_partner = i;
    return;
  }
  mj.x0 = xj - mj.v * t;
  count_collision(j);
  mj.last_partner = i;
  dynamics_[j].last_collision = t_abs;
}

template <int D>
inline void EngineD<D>::do_wall(int i, int w, double t) {
  Motion<D>& mi = motion_[i];
  const Wall<D>& wall = box_.wall(w);
  const Vec xi = pos(i, t);
  const Vec3 n = embed(-wall.normal);
  const double t_abs = time + t;
  const Material m = contact_material(wall.material, i, -1, t_abs, -wall.normal.dot(mi.v));
  if (frictionless_) {  // normal impulse only (see do_pair); the wall has infinite mass
    const double qn = -wall.normal.dot(mi.v);
    if (qn > 0.0) mi.v += ((1.0 + m.e) * qn) * wall.normal;
  } else {
    Vec3 vi = embed(mi.v), v2 = Vec3::Zero(), w2 = Vec3::Zero();
    const Impulse imp = collide(n, body(i), vi, dynamics_[i].spin, Body::wall(), v2, w2, m);
    mi.v = vi.template head<D>();
    if (imp.sliding) ++stats.sliding_collisions;
  }
  mi.x0 = xi - mi.v * t;
  count_collision(i);
  mi.last_partner = wall_code(w);
  dynamics_[i].last_collision = t_abs;
  ++stats.wall_collisions;
}

/// Slow enough for the resting-contact rule, and still moving.
template <int D>
inline bool EngineD<D>::slow(int i) const {
  return rules_.resting_rule_on() && predictions_[i].state == Stillness::moving &&
         rules_.below_rest_speed(motion_[i].v.squaredNorm());
}

/// Whether particle i's net external acceleration (this step's kick / dt) presses it onto a body
/// along `normal` (from the body to i, any length): a.n < -wake_acceleration |n|
/// (ContactRules::presses). A particle against a vertical wall, or one the gas carries, is not
/// pressed and collides as any particle. Without the caller's kicks the force is unknown: every
/// slow impact on a static body counts as pressing (the rule as it was before the kicks).
template <int D>
inline bool EngineD<D>::pressed_onto(int i, const Vec& normal) const {
  if (!kick_) return true;
  const double* k = kick_ + 3 * order_.caller_of(i);
  double kn = 0.0;
  for (int a = 0; a < D; ++a) kn += k[a] * normal[a];
  return rules_.presses(kn, normal.norm() * horizon_);
}

/// The normal from the support of the particle at rest j to j at time t (a wall's inward normal,
/// or the minimum-image centre difference), false if j has none (capped, or its support is
/// unknown).
template <int D>
inline bool EngineD<D>::support_normal(int j, double t, Vec& normal) const {
  if (predictions_[j].state != Stillness::resting) return false;  // capped: a static obstacle
  const int sp = sleep_[j].support;
  if (sp >= 0) {
    normal = box_.min_image(Vec(pos(j, t) - pos(sp, t)));
    return true;
  }
  if (sp == kSupportLost || sp > wall_code(0)) return false;
  normal = box_.wall(-2 - sp).normal;
  return true;
}

/// Whether the impact of particle `by` pushes the particle at rest j off the body it rests on:
/// the impulse on j (along the centre difference from `by` to j) lies within 45 degrees of the
/// normal from j's support to j. j is then a free body for this impact (woken, momentum
/// conserved): without this a particle at rest hit from below by a slow one that the gas lifts
/// would stop it, a ceiling no slow particle could lift (and `by` itself j's support: the two
/// would rest on each other). An impact across the support normal (a sideways push, which j's
/// other contacts take in a packing: the engine knows only one support) or one that presses j
/// onto its support leaves j static. The margin keeps near-perpendicular impacts, whose sign the
/// geometry of a packing decides by round-off, static: with "any component off the support"
/// (dot > 0) such a pair rattled elastically (TC) at the per-particle cap in the resting 2D bed
/// of fix_hardsphere_louge.resting_bed.
template <int D>
inline bool EngineD<D>::pushed_off_support(int j, int by, double t) const {
  Vec normal;
  if (!support_normal(j, t, normal)) return false;
  const Vec impact = box_.min_image(Vec(pos(j, t) - pos(by, t)));
  const double along = impact.dot(normal);
  return along > 0.0 && 2.0 * along * along > impact.squaredNorm() * normal.squaredNorm();
}

/// The slow particle i hits the static particle j (resting or capped) at time t (the
/// resting-contact rule, docs/collision.md section 5): without the caller's kicks it comes to rest
/// on j (the force is unknown); with them, if its impact pushes j off j's support, j is woken and
/// both collide as free bodies; else it comes to rest on j if its net force presses it onto j and
/// j is at rest on a support (resting, not stopped by a cap: nothing holds a capped particle, and
/// a particle asleep on one would hang on it), and otherwise bounces off j as off a wall (an
/// inelastic collision with a body that stays at rest).
template <int D>
inline void EngineD<D>::slow_onto_static(int i, int j, double t) {
  if (kick_) {
    if (pushed_off_support(j, i, t)) {
      wake_if_resting(j);
      do_pair(i, j, t);
      return;
    }
    // j stopped by a cap (or in a cage) rests on nothing: i does not come to rest on it
    if (predictions_[j].state == Stillness::capped || !pressed_onto(i, box_.min_image(Vec(pos(i, t) - pos(j, t))))) {
      if (caged(i)) {
        stop_in_cage(i, t);
        ++stats.pair_collisions;
        return;
      }
      do_pair(i, j, t, /*partner_at_rest=*/true);
      return;
    }
  }
  come_to_rest(i, j, t);
  ++stats.pair_collisions;
}

/// The slow particle i, about to bounce off a static body, bounced off one in its last collision
/// (a wall, or a particle static now): it rattles in a cage of static bodies none of which its
/// force presses it onto.
template <int D>
inline bool EngineD<D>::caged(int i) const {
  const int last = motion_[i].last_partner;
  if (last >= 0) return predictions_[last].state != Stillness::moving;
  return last <= wall_code(0);
}

/// Stops the caged particle i at time t for the rest of the step, as the per-particle cap does
/// (a static obstacle, awake again at the next step: its force does not press it onto anything).
template <int D>
inline void EngineD<D>::stop_in_cage(int i, double t) {
  Motion<D>& mi = motion_[i];
  const Vec xi = pos(i, t);
  mi.v = Vec::Zero();
  mi.x0 = xi;
  dynamics_[i].spin = Vec3::Zero();
  predictions_[i].state = Stillness::capped;
  ++predictions_[i].collisions;
  ++mi.version;
  mi.last_partner = kNoPartner;
  ++stats.caged_particles;
}

/// A slow particle hit a static body (wall, or a particle at rest) that its net force presses it
/// onto (pressed_onto, slow_onto_static): the impact ends its motion for the rest of the step (normal and
/// tangential contact velocity both zero, so e = 0 and full sticking for this one impact); it is a
/// static body itself from now on, until woken. Counted as a collision of the particle.
/// `partner` is the Motion::last_partner code of the static body, its support.
template <int D>
inline void EngineD<D>::come_to_rest(int i, int partner, double t) {
  count_collision(i);  // before it is static: bumps its version, so its partners re-predict
  Motion<D>& mi = motion_[i];
  const Vec xi = pos(i, t);
  mi.v = Vec::Zero();
  mi.x0 = xi;
  dynamics_[i].spin = Vec3::Zero();
  predictions_[i].state = Stillness::resting;
  mi.last_partner = partner;
  dynamics_[i].last_collision = time + t;
  ++stats.resting_particles;
  SleepRecord& z = sleep_[i];
  z.support = partner;  // (pushed_off_support reads it, with or without sleeping)
  if (sleeping_) {  // what it falls asleep with, if it stays at rest to the end of the step
    const double* k = kick_ + 3 * order_.caller_of(i);
    for (int a = 0; a < 3; ++a) {
      z.kick[a] = a < D ? k[a] : 0.0;
      z.acceleration[a] = z.kick[a] / horizon_;
    }
  }
}

/// A particle at rest is hit by one that is not slow: it takes part in the collision as a free
/// body again (v = w = 0 until the impulse), which conserves momentum.
template <int D>
inline void EngineD<D>::wake_if_resting(int i) {
  if (predictions_[i].state != Stillness::resting) return;
  predictions_[i].state = Stillness::moving;
  if (on(kept_asleep_[i])) ++kept_woken_;
  kept_asleep_[i] = Flag::no;  // no longer asleep through the whole step
  ++stats.woken_particles;
}

/// Per-particle cap: the particle has had max_collisions_per_particle collisions in this step.
/// It is brought to rest and acts as an obstacle of infinite mass until the end of the step
/// (a resting contact that a hard-sphere model can only resolve by a collision sequence).
template <int D>
inline bool EngineD<D>::stop_if_capped(int i, double t) {
  Prediction& e = predictions_[i];
  if (e.state != Stillness::moving || !rules_.at_cap(e.collisions)) return false;
  Motion<D>& mi = motion_[i];
  const Vec xi = pos(i, t);
  mi.v = Vec::Zero();
  mi.x0 = xi;
  dynamics_[i].spin = Vec3::Zero();
  e.state = Stillness::capped;
  ++mi.version;
  mi.last_partner = kNoPartner;  // its velocity changed: the last partner may run into it again
  ++stats.capped_particles;
  return true;
}

}  // namespace lecosim::collision::detail
