#pragma once
// Event-driven hard-sphere collision engine: free flight over one time step with binary collisions
// executed in time order (van Wachem et al. 2001, section 4, eq. 23), Louge's operator (louge.hpp).
//
// Use:
//   EngineConfig cfg;  cfg.domain = ...;  cfg.particle = {0.9, 0.3, 0.33};
//   Engine engine(cfg);                      // validates every parameter (coupler::InputError)
//   for each step: apply the force kick to v yourself, then
//   const StepStats& s = engine.step(dt, ParticleArrays{n, x, v, omega, radius, mass});
//
// Scheduling (docs/collision.md): one predicted event per particle in a calendar of the step
// (buckets over [0, dt], the current one ordered by an indexed 4-ary heap),
// per-particle event counters for invalidation, Verlet neighbour lists whose validity is kept by
// per-particle "bounding sphere" exit events (Donev, Torquato & Stillinger 2005), positions kept as
// delayed states x(t) = x0 + v t, so a collision costs O(log N) and touches only its two partners.
// The paper's recompute-everything scheme is Scheduler::RecomputeAll (reference, O(N) per event).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "lecosim/collision/louge.hpp"

namespace lecosim::collision {

/// A planar wall: the half space (x - point).normal >= 0 is inside the domain.
struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();  ///< inward normal, normalised by the engine (must be non-zero)
  Material material;
  std::string name = "plane";   ///< used in messages
};

/// The simulation box. Faces are numbered xlo, xhi, ylo, yhi, zlo, zhi.
struct Domain {
  int dimension = 3;                       ///< 2: centres move in the x-y plane, spin about z only
  Vec3 lo = Vec3::Zero();                  ///< box lower corner, m
  Vec3 hi = Vec3::Ones();                  ///< box upper corner, m
  std::array<bool, 3> periodic{};          ///< periodic directions (minimum image)
  std::array<bool, 6> face_wall{};         ///< planar wall on a face (boundary f); not on periodic faces
};

enum class Scheduler {
  EventQueue,   ///< default: heap + neighbour lists + local invalidation, O(log N) per collision
  RecomputeAll  ///< reference: every particle's next event recomputed after every event, O(N)
};

enum class OverlapPolicy {
  Error,  ///< default: StateError naming the first overlapping pair (or particle and wall)
  Allow   ///< overlapping pairs that approach collide at once; separating overlaps are left alone
};

struct EngineConfig {
  Domain domain;
  Material particle;     ///< particle-particle contacts
  Material wall;         ///< particle-wall contacts of the box faces (planes carry their own)
  std::vector<Plane> planes;
  /// Neighbour-list skin as a fraction of the largest diameter, (0, 2]. Lists hold pairs with
  /// |c_i - c_j| <= R_i + R_j + skin; a particle's list is rebuilt when it has moved skin/2.
  double skin = 0.3;
  /// TC model (Luding & McNamara 1998): a collision of a particle whose previous collision was
  /// less than tc ago is elastic and frictionless (e = 1, no tangential impulse). Seconds, >= 0;
  /// 0 disables. Default 1e-5 s ~ Hertzian contact duration of the paper's 1.5 mm polystyrene spheres.
  double tc = 1.0e-5;
  /// Optional bound of the TC model: only impacts with normal speed below tc_velocity (m/s, > 0)
  /// are made elastic. Default infinity: the plain TC model of Luding & McNamara.
  double tc_velocity = std::numeric_limits<double>::infinity();
  /// Resting-contact rule (m/s, >= 0; 0 disables): a particle whose centre is slower than
  /// rest_velocity and that collides with a static body (a wall or a particle at rest) comes to
  /// rest (v = w = 0) for the rest of the step and is itself a static body, until a faster impact
  /// wakes it. With the caller's kicks only if its net external acceleration (kick / dt) presses
  /// it onto that body by more than wake_acceleration (else an ordinary collision), and only if
  /// its impact does not push a particle it hits off that particle's support (else both collide
  /// as free bodies). The "sleeping particles" of event-driven granular codes (DynamO's
  /// Sleep system, Bannerman et al.); see docs/collision.md, section 5. Default 0.01 m/s = 10 g dt
  /// at the paper's dt = 1e-4 s: it must exceed the velocity change of one step's forces.
  double rest_velocity = 0.01;
  /// Sleeping across steps (with ParticleArrays::kick; docs/collision.md, section 5): a particle
  /// brought to rest by the resting-contact rule stays at rest in the following steps (no kick, a
  /// static body, no predictions of its own) until woken by (a) an impact of a particle that is not
  /// slow (as within a step), (b) its net external acceleration (kick / dt) differing by more than
  /// wake_acceleration from the one it came to rest with, (c) the body it came to rest on (its
  /// support) moving away (farther than rest_velocity dt), or (d) the caller giving it a velocity
  /// or spin. false: particles at rest move again at the next step (the resting-contact rule per
  /// step only).
  bool sleep = true;
  /// Threshold of wake-up (b), m/s^2, > 0 (inf: never by the force). Default 1 m/s^2 ~ g/10: a gas
  /// force that takes a tenth of a particle's weight away, or adds it, wakes it; the noise of
  /// the forces on a packed bed stays below it. Also the pressing the resting-contact rule
  /// requires (inf: any pressing component).
  double wake_acceleration = 1.0;
  /// Per-particle cap, >= 1: a particle with this many collisions in one step is brought to rest
  /// and acts as a static obstacle (infinite mass) for the rest of the step (resting contacts).
  long max_collisions_per_particle = 100;
  /// Total cap, >= 1: at most this x max(N, 10) events per step; reaching it ends the step early
  /// at the time reached (positions held there), with a warning. Never a silent hang.
  long max_events_per_particle = 1000;
  Scheduler scheduler = Scheduler::EventQueue;
  OverlapPolicy overlap = OverlapPolicy::Error;
  /// Relative tolerance of the overlap check: a pair overlaps if |r12| < (R1 + R2)(1 - tol).
  double overlap_tolerance = 1.0e-9;
  /// Spatial sort of the engine's internal particle data, for cache locality (docs/collision.md,
  /// section 4.6): the data are kept sorted by cell of the neighbour grid (row order, x fastest):
  /// at every full rebuild and again after sort_interval x N neighbour-list updates (each
  /// update means one particle moved skin/2) since the last sort. Results do not depend on it:
  /// ties are broken by the particles' ids, never by storage order. >= 0; 0 disables the sort
  /// (internal order = the caller's order at the last full rebuild).
  double sort_interval = 4.0;
  /// Receives warnings (cap reached, escapes). Default: std::cerr.
  std::function<void(const std::string&)> warn;
};

/// The per-particle state the engine keeps from one step to the next that changes trajectories,
/// as kHistoryValues doubles per particle in a caller-owned array (ParticleArrays::history), in this
/// order: the centre of the particle's bounding sphere (x, y, z; z = 0 in 2D; NaN: none yet), whose
/// exits are events that set the round-off of later predictions; the absolute time of the
/// particle's last collision (the TC model; -inf: none); whether it is asleep (1) or awake (0); the
/// kick it fell asleep with (the velocity change of that step's forces, x, y, z, m/s: the same kick
/// again is the same force); and its support, the body it
/// came to rest on (the id of a particle, or its index without ids; -2 - w wall w; -1 none). The
/// engine writes it at the end of every step and reads it whenever it rebuilds from scratch (a new
/// Engine, a changed set of particles): a host that keeps it with its particles (moves it when it
/// reorders or migrates them, stores it in restart files) can rebuild the engine at any step and
/// continue bit for bit. A host that kicks its particles itself reads kHistoryAsleep: asleep
/// particles get no kick (see ParticleArrays::kick).
enum HistoryField : int {
  kHistoryCentre = 0,
  kHistoryLastCollision = 3,
  kHistoryAsleep = 4,
  kHistorySleepKick = 5,
  kHistorySupport = 8,
  kHistoryValues = 9
};

/// Caller-owned particle arrays, LAMMPS layout (x[3*i + k]). In 2D only x, y of x and v and the
/// z component of omega are read and written; the rest is left untouched. Positions written back
/// are continuous across periodic faces (x_in + displacement, never wrapped into the box): the
/// caller keeps its images (LIGGGHTS remaps its atoms and image flags itself); the engine takes
/// any image of a particle.
///
/// `id` (optional) gives each particle a stable, unique identifier (LIGGGHTS' atom tag). Events at
/// exactly the same time are then ordered by id, so the result does not depend on the order in
/// which the caller stores the particles, and a caller that reorders its arrays (LIGGGHTS' atom
/// sort, read_restart) keeps the engine's neighbour lists and TC history. Without ids the caller's
/// index is the tie-break key, and a reordering is detected from the positions (lists rebuilt).
struct ParticleArrays {
  std::size_t n = 0;
  double* x = nullptr;             ///< positions, m (in/out)
  double* v = nullptr;             ///< velocities after the force kick, m/s (in/out)
  double* omega = nullptr;         ///< angular velocities, rad/s (in/out)
  const double* radius = nullptr;  ///< radii, m
  const double* mass = nullptr;    ///< sphere masses (pi d^3 rho / 6 also in 2D), kg
  const std::int64_t* id = nullptr;  ///< optional stable unique ids (tie-break key); nullptr: the index
  /// optional per-particle history, kHistoryValues per particle (HistoryField; in/out). nullptr:
  /// a rebuild from scratch starts every particle afresh (no TC history, centres at the positions).
  double* history = nullptr;
  /// optional velocity change of this step's forces, dt f / m (3 per particle, LAMMPS layout), which
  /// the caller has added to v of every particle the history says is awake (kHistoryAsleep = 0)
  /// and not to the asleep ones. With it (and the history) particles at rest sleep across steps
  /// (EngineConfig::sleep); without it every particle is awake at every step.
  const double* kick = nullptr;
  /// optional, per particle: nonzero for a ghost, a copy of a particle that another process owns
  /// (or a periodic image), given so that the caller's own particles meet it (the parallel fix,
  /// docs/parallel_collisions.md). The engine moves and collides a ghost like any particle; the
  /// caller writes back only its own. Every collision of a non-ghost with a ghost is recorded
  /// (Engine::ghost_collisions()). nullptr: no ghosts (nothing recorded, the serial step).
  const std::uint8_t* ghost = nullptr;
};

/// A pair collision of a caller's own particle with a ghost (ParticleArrays::ghost) in the last
/// step: what the own particle received, for the caller to compare with the ghost's owner.
struct GhostCollision {
  std::size_t owned = 0;           ///< caller's index of the own particle
  std::size_t ghost = 0;           ///< caller's index of the ghost
  double time = 0.0;               ///< absolute time of the collision, s
  Vec3 impulse = Vec3::Zero();     ///< momentum change of the own particle, kg m/s (m dv)
  double energy_change = 0.0;      ///< kinetic energy change of the own particle (translation + spin), J
};

/// What a host must hand from one Engine to the next, besides the per-particle history, to
/// continue bit for bit: the width of the neighbour-list rows (a row that would overflow widens
/// every row and remakes every prediction). 0: not known (the engine's first width).
struct GlobalHistory {
  int neighbour_row_width = 0;
};

/// Diagnostics of the last step.
struct StepStats {
  long collisions = 0;           ///< pair + wall collisions
  long pair_collisions = 0;
  long wall_collisions = 0;
  long sliding_collisions = 0;   ///< collisions on the sliding branch (0 when mu = 0 everywhere: no tangential impulse)
  long max_collisions_one_particle = 0;
  long tc_activations = 0;       ///< collisions made elastic by the TC model
  long capped_particles = 0;     ///< particles brought to rest by max_collisions_per_particle
  long caged_particles = 0;      ///< slow particles stopped for the step between static bodies (section 5)
  long resting_particles = 0;    ///< slow impacts on a static body that brought the particle to rest (rest_velocity)
  long woken_particles = 0;      ///< particles at rest set moving again by a faster impact
  long woken_by_force = 0;       ///< asleep particles woken at the step start: net force changed (or a velocity given)
  long woken_by_support = 0;     ///< asleep particles woken at the step start: their support moved away
  long sleeping_particles = 0;   ///< particles asleep at the end of the step (a static body into the next step)
  long list_updates = 0;         ///< one particle's list renewed (exit event, or renewal at the step start)
  long stale_events = 0;         ///< invalidated predictions popped and recomputed
  long full_rebuilds = 0;        ///< neighbour lists rebuilt from scratch this step
  long spatial_sorts = 0;        ///< spatial sorts of the internal particle data this step
  bool caller_reordered = false; ///< the caller's order changed and was followed by id (lists kept)
  bool cap_reached = false;      ///< the total cap ended the step early
  long cap_hits = 0;             ///< cumulative number of steps ended by a cap
  long escapes = 0;              ///< particles found behind a wall after the step (should be 0)
  double time_reached = 0.0;     ///< = dt unless a cap was reached
  double ke_translational = 0.0; ///< sum 1/2 m v^2 after the step, J
  double ke_rotational = 0.0;    ///< sum 1/2 I w^2 after the step, J
  double rebuild_seconds = 0.0;  ///< wall-clock time of the per-step prediction rebuild
  double step_seconds = 0.0;     ///< wall-clock time of the whole step
  double rebuild_cpu_seconds = 0.0;  ///< the same two as CPU time of the calling thread
  double step_cpu_seconds = 0.0;
  double write_back_cpu_seconds = 0.0;  ///< CPU time of the copy out (positions, energies, escape check)
};

/// Checks every parameter of a configuration: coupler::InputError naming the first invalid one,
/// "keyword = value [unit]: rule" with the keyword a path into EngineConfig (e.g. "particle.e",
/// "planes[0].normal"). The Engine's constructor calls it; a host can call it earlier to report bad input at once.
void validate_config(const EngineConfig& config);

class Engine {
 public:
  explicit Engine(EngineConfig config);
  ~Engine();
  Engine(Engine&&) noexcept;
  Engine& operator=(Engine&&) noexcept;

  /// Free flight over dt with collisions in time order. Throws coupler::InputError (dt, radius,
  /// mass, ids) and StateError (overlap, particle behind a wall, a non-finite position, velocity
  /// or spin, naming the particle) before changing the caller's arrays.
  const StepStats& step(double dt, const ParticleArrays& particles);
  /// The same, with the absolute time at the start of the step (the host's clock; the TC model
  /// compares absolute times, which a restarted host must see as the uninterrupted one did).
  const StepStats& step(double dt, const ParticleArrays& particles, double start_time);

  const StepStats& last() const noexcept;
  /// The last step's collisions of own particles with ghosts, in execution order (empty without
  /// ParticleArrays::ghost).
  const std::vector<GhostCollision>& ghost_collisions() const noexcept;
  long total_collisions() const noexcept;
  long total_escapes() const noexcept;
  long total_tc_activations() const noexcept;
  long total_cap_hits() const noexcept;
  /// Particle-steps ended at rest by max_collisions_per_particle.
  long total_capped() const noexcept;
  /// Particles brought to rest by the resting-contact rule (rest_velocity), summed over steps.
  long total_resting() const noexcept;
  /// Absolute time at the end of the last step, s: the start time given (or 0) plus dt.
  double time() const noexcept;
  /// See GlobalHistory: read it from an engine, give it to the next one before its first step.
  GlobalHistory global_history() const noexcept;
  void resume(const GlobalHistory& h);
  /// Bytes of the arrays that a step reads and writes: particle records, neighbour lists, cell
  /// grid and calendar (allocated sizes; the spatial sort's scratch and the id maps are not
  /// counted). Beyond the last-level cache the cost per collision grows with it (docs/collision.md,
  /// section 7). 0 before the first step.
  std::size_t working_set_bytes() const noexcept;
  const EngineConfig& config() const noexcept;
  /// Forget the neighbour lists: the next step rebuilds from scratch (with the caller's history,
  /// if it gives one; else also without TC history).
  void invalidate();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Collision time of two spheres (eq. 23): the smallest t >= 0 with |r + v t| = s, for relative
/// position r = r2 - r1 and velocity v = v2 - v1; +infinity if they do not approach or miss.
/// Touching or overlapping approaching spheres give 0.
double pair_collision_time(const Vec3& r, const Vec3& v, double s);

}  // namespace lecosim::collision
