#pragma once
// Internal: the engine's per-particle records (docs/collision.md, section 4.6). They are grouped by
// who reads them: an event of particle i reads i's Motion, Prediction and list row and its
// neighbours' Motion; a collision also reads both partners' Dynamics. Beyond the caches an event's
// accesses go to memory one line each, so a record never straddles two cache lines.
#include <cstdint>
#include <cstring>
#include <limits>

#include <Eigen/Core>

#include "event_calendar.hpp"
#include "lecosim/collision/louge.hpp"

namespace lecosim::collision::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Motion::last_partner: >= 0 a particle's slot, kNoPartner none, wall_code(w) wall w.
constexpr int kNoPartner = -1;
constexpr int wall_code(int w) { return -2 - w; }

enum EventKind : std::uint8_t { kNone = 0, kPair, kWall, kExit };

/// Whether a particle moves in this step or is a static body (infinite mass, v = w = 0) for the
/// rest of it, and why.
enum class Stillness : std::uint8_t {
  moving,
  capped,   ///< stopped by max_collisions_per_particle: static until the end of the step
  resting,  ///< stopped by the resting-contact rule: a faster impact sets it moving again
};

/// What a pair prediction reads of a neighbour (x0, v, radius in the first line), and the centre of
/// the particle's bounding sphere (its neighbour list's centre).
template <int D>
struct alignas(64) Motion {
  using Vec = Eigen::Matrix<double, D, 1>;
  Vec x0 = Vec::Zero();       ///< delayed state: the position is x0 + v t for t in the step
  Vec v = Vec::Zero();
  double radius = 0.0;
  std::uint32_t version = 0;  ///< bumped whenever v changes: predictions made before are stale
  int last_partner = kNoPartner;  ///< last collision partner in this step (wall_code(w) for walls)
  Vec centre = Vec::Zero();   ///< bounding sphere of radius skin/2 (section 4.2)
};

/// The particle's own event: its prediction, its place in the calendar and the step's counts.
struct alignas(64) Prediction {
  double time = kInf;              ///< of the predicted event; kInf: none within the step
  std::uint64_t wall_mask = 0;     ///< walls within reach of the bounding sphere
  int partner = 0;                 ///< slot of the partner particle, or wall index
  std::uint32_t partner_version = 0;  ///< the partner's Motion::version at the prediction
  int key = 0;                     ///< tie-break key: rank of the caller's id, or the caller's index
  int collisions = 0;              ///< collisions of the particle in this step
  CalendarPlace place;             ///< heap position or bucket and bucket links
  std::uint8_t kind = kNone;       ///< EventKind
  Stillness state = Stillness::moving;
};

/// What only a collision of the particle needs.
struct alignas(64) Dynamics {
  double last_collision = -kInf;  ///< absolute time of the particle's last collision (TC model)
  double mass = 0.0, inv_mass = 0.0, inv_inertia = 0.0;
  Vec3 spin = Vec3::Zero();
};

/// What a particle asleep across steps keeps (EngineConfig::sleep): the net external acceleration
/// it fell asleep with and its support, the body it came to rest on (a slot, wall_code(w),
/// kNoPartner, or kSupportLost when the caller's history named a particle that is gone).
struct alignas(64) SleepRecord {
  Vec3 acceleration = Vec3::Zero();  ///< net external acceleration when it fell asleep, m/s^2
  Vec3 kick = Vec3::Zero();          ///< the kick of that step: the same kick again is the same force
  int support = kNoPartner;
};
constexpr int kSupportLost = -(1 << 30);

/// A per-slot yes/no that is not a character type: a store through an unsigned char may alias any
/// object, and the compiler then reloads every pointer after it in the loops over the particles.
enum class Flag : std::uint8_t { no = 0, yes = 1 };
inline bool on(Flag f) { return f == Flag::yes; }
inline Flag flag(bool b) { return b ? Flag::yes : Flag::no; }

/// The bits of a double (a velocity component is zero iff its bits shifted left by one are).
inline std::uint64_t bits_of(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

static_assert(sizeof(Prediction) == 64 && sizeof(Dynamics) == 64, "one line per record");
static_assert(sizeof(Motion<2>) == 64 && sizeof(Motion<3>) == 128, "Motion: one line in 2D, two in 3D");

}  // namespace lecosim::collision::detail
