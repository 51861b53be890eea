#pragma once
// The consistency measure of the parallel fix's first stage (docs/parallel_collisions.md): a
// collision between an atom of one process and a ghost of an atom of another is computed on both
// processes, each giving its own atom its half. Each process sends the owner of the ghost its
// records of such collisions; the owner compares them with its own: the same pair at the same time
// with opposite impulses (to round-off) is consistent, anything else is the scheme's error.
// Plain C++ (no MPI): the fix moves the records, this code compares them.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lecosim::collision {

/// One process's record of a collision of its own atom with a ghost.
struct BoundaryCollision {
  std::int64_t own = 0;    ///< id (LIGGGHTS tag) of the process's own atom
  std::int64_t other = 0;  ///< id of the ghost's atom
  double time = 0.0;       ///< absolute time, s
  double impulse[3] = {0.0, 0.0, 0.0};  ///< momentum change of the own atom, kg m/s
  double energy_change = 0.0;           ///< kinetic energy change of the own atom, J
};
/// A record as doubles (ids below 2^53 are exact), for MPI messages of doubles.
constexpr int kBoundaryCollisionDoubles = 7;
void pack(const BoundaryCollision& c, double* buf);
BoundaryCollision unpack(const double* buf);

/// When two records of the same pair agree: times within time_tolerance (s) and impulses opposite
/// within impulse_tolerance times the larger impulse.
struct ConsistencyTolerance {
  double time = 0.0;
  double impulse = 0.0;
};

/// Counts, summed over the comparisons of a step. A process compares the records it receives
/// with its own: a received record with no record of the same pair (own and other swapped) near
/// its time was executed on one side only; one with a match counts once for the pair (on the
/// process whose own atom has the smaller id), as agreeing or not.
struct BoundaryConsistency {
  long collisions = 0;    ///< distinct cross-boundary collisions (a matched pair once, a one-sided one once)
  long one_sided = 0;     ///< executed on one process only
  long disagreeing = 0;   ///< executed on both, times or impulses beyond the tolerance
  double max_time_difference = 0.0;     ///< over the matched pairs, s
  double max_impulse_difference = 0.0;  ///< |J_a + J_b| / max(|J_a|, |J_b|) over the matched pairs
};

/// Compares the records `theirs` received from one process with this process's `mine` (all of
/// them; only those of the same pairs are used) and adds to `sums`. Each of `mine` is matched at
/// most once per call.
void compare_boundary_collisions(const std::vector<BoundaryCollision>& mine, const std::vector<BoundaryCollision>& theirs,
                                 const ConsistencyTolerance& tolerance, BoundaryConsistency& sums);

}  // namespace lecosim::collision
