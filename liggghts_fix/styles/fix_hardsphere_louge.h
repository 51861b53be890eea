/* ----------------------------------------------------------------------
   lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

   fix hardsphere/louge: event-driven hard-sphere collisions with Louge's
   three-parameter operator (van Wachem et al. 2001, eqs. 7-16, 23), as the
   time integrator of granular atoms. Replaces fix nve/sphere and the pair
   style's contact:

     fix ID group-ID hardsphere/louge keyword value ...

   Each step: v += dt f/m (the forces of the previous force computation:
   gravity, gas coupling, ...), then free flight over dt with the binary
   collisions in time order. The physics lives in liggghts_fix/collision
   (lecosim::collision::Engine, no LIGGGHTS header); this fix only converts.
   On several MPI processes (keyword parallel ghosts) each process steps its
   atoms with LIGGGHTS' ghosts: fix_hardsphere_louge_parallel.cpp.
   See docs/fix_hardsphere_louge.md, docs/collision.md and
   docs/parallel_collisions.md.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(hardsphere/louge,FixHardsphereLouge)

#else

#ifndef LMP_FIX_HARDSPHERE_LOUGE_H
#define LMP_FIX_HARDSPHERE_LOUGE_H

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "fix.h"
#include "lecosim/collision/engine.hpp"
#include "lecosim/collision/error.hpp"

namespace LAMMPS_NS {

class FixHardsphereLouge : public Fix {
 public:
  FixHardsphereLouge(class LAMMPS *, int, char **);
  ~FixHardsphereLouge();
  int setmask();
  void init();
  void initial_integrate(int);
  double compute_scalar();
  double compute_vector(int);
  double memory_usage();

  // The engine's per-particle history (lecosim::collision::HistoryField) is per-atom state of
  // the fix: it moves with the atoms (sorting, migration) and goes into restart files, so that
  // init(), which rebuilds the engine, and read_restart change no trajectory.
  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  int pack_restart(int, double *);
  void unpack_restart(int, int);
  int size_restart(int);
  int maxsize_restart();
  // global restart data: the engine's GlobalHistory, the cumulative outputs and the clock
  void write_restart(FILE *);
  void restart(char *);
  // parallel (keyword parallel ghosts): the ghosts' velocities, spins, history, kicks, masses,
  // periodic images and owners, sent after the kick (fix_hardsphere_louge_parallel.cpp)
  int pack_comm(int, int *, double *, int, int *);
  void unpack_comm(int, int, double *);

 private:
  lecosim::collision::EngineConfig config;   // the engine's defaults and the keywords; the box from LIGGGHTS
  std::unique_ptr<lecosim::collision::Engine> engine;
  double **history;                          // per atom: lecosim::collision::kHistoryValues values
  lecosim::collision::GlobalHistory global;  // handed from engine to engine (restart files too)
  // counts over the whole run, restarts included (outputs 8, 9, 16-18)
  struct RunTotals {
    double collisions = 0, cap_hits = 0, escapes = 0, capped = 0, resting = 0;
  } totals;
  lecosim::collision::StepStats last;        // of the last step (outputs), kept across init()
  struct Clock {                             // simulation time = time + (step now - step) dt
    double time = 0.0;
    bigint step = 0;
    double dt = 0.0;
  } clock;                                   // (restart files too: LIGGGHTS 3.8 keeps no time there)
  double step_start_time();
  std::vector<int> index;                    // local indices of the group's atoms
  std::vector<double> xbuf, vbuf, wbuf, rbuf, hbuf;  // copies of the group's atoms (group != all)
  std::vector<double> mbuf;                  // sphere masses
  std::vector<double> kbuf;                  // this step's kick dt f / rmass of every atom of the group
  std::vector<std::int64_t> idbuf;           // atom IDs: the engine's tie-break key
  std::vector<std::string> warnings;         // collected from the engine during a step
  double step_cpu_ms = 0.0;                   // CPU time of the last initial_integrate (output 15)

  // ---- parallel: the first, non-iterated stage of docs/parallel_collisions.md
  // (fix_hardsphere_louge_parallel.cpp): the engine runs on the owned atoms and LIGGGHTS' ghosts
  // in a non-periodic box around the subdomain; only the owned atoms are written back.
  bool parallel_ghosts = false;              // keyword parallel: serial (default) or ghosts
  static const int kCommValues = 14 + lecosim::collision::kHistoryValues;  // per ghost: v 3, omega 3, history, kick 3, mass, image 3, owner
  std::vector<double> peratom_extra;         // per local+ghost atom: kick 3, mass, image 3, owner (kExtra)
  std::vector<std::uint8_t> ghostbuf;        // per engine particle: 1 for a ghost
  std::vector<int> ownerbuf;                 // per engine particle: the owner's rank
  lecosim::collision::Domain serial_domain;  // the global box (engine_config()): wall numbers in the history
  struct BoundaryTotals {                    // outputs 23-31 (docs/fix_hardsphere_louge.md)
    double collisions = 0, one_sided = 0, disagreeing = 0;   // last step
    double max_time_difference = 0, max_impulse_difference = 0;
    double total_collisions = 0, total_mismatched = 0;       // whole run
    double momentum[3] = {0, 0, 0}, energy = 0;              // whole run: sum of the own atoms' changes
  } boundary;
  void parallel_step(double dt, double start_time);
  lecosim::collision::Domain local_domain() const;
  void check_ghost_cutoff(double dt);
  void exchange_boundary_records();
  void supports_to_engine_ids(size_t n, const lecosim::collision::Domain &serial,
                              const lecosim::collision::Domain &local);
  std::vector<int> neighbour_ranks() const;
  void sum_stats_over_ranks(size_t n_owned);
  void resize_copies(size_t n);         // xbuf, vbuf, wbuf, rbuf, hbuf for n atoms
  void copy_in(size_t a, int i);        // atom i's x, v, omega, radius, history into copy slot a
  // the engine's state error naming the atoms by ID (those at index positions >= n_owned: ghosts)
  std::string state_error_message(const lecosim::collision::StateError &e, size_t n_owned) const;
  void write_back(size_t n);  // x, v, omega, history of index[0..n) from the engine's copies
  void kick_atom(int i, double dt, double *ki);  // v, omega += the force's (awake atoms); ki = dt f / m

  double parse_number(const char *keyword, const char *value);
  long parse_integer(const char *keyword, const char *value);
  lecosim::collision::EngineConfig engine_config();  // config with LIGGGHTS' box, validated
  void build_engine();
  void check_integrators();
  void warn_atoms_outside_group();
  bool warned_outside_group = false;
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Fix hardsphere/louge <keyword> = <value> [unit]: must lie in <range>
A keyword value outside its valid range; the message names the keyword and the range.

E: Fix hardsphere/louge <keyword> = <value> is invalid: must be a number (an integer)
A keyword value that is not a number.

E: Fix hardsphere/louge: unknown keyword <word>; valid keywords are ...
The message lists the keywords.

E: Fix hardsphere/louge requires per-atom radius, density, rmass and omega (atom_style granular or sphere)
Use atom_style granular.

E: Fix hardsphere/louge runs on one MPI process only (this run has N) unless parallel ghosts is given ...
Run serially, or add parallel ghosts: the first stage of the parallel scheme, not exact
(docs/parallel_collisions.md; its error is outputs 23-33).

E: Fix hardsphere/louge parallel ghosts needs neigh_modify delay 0 every 1 check yes ...
Else an atom could move more than skin/2 between two ghost updates, past the ghosts.

E: Fix hardsphere/louge parallel ghosts: the ghost cutoff X m is shorter than 2 r_max + skin + 2 v_max dt = Y m: set communicate single cutoff Y ...
Checked every step with the largest speed after the kick: raise the cutoff (with a margin).

E: Fix hardsphere/louge parallel ghosts: a ghost is an image more than 2 box lengths away ...
The periodic box is shorter than the ghost cutoff: a smaller cutoff or a larger box.

E: Fix hardsphere/louge parallel ghosts: a ghost's owner is not a neighbour in the processor grid
A bug (the ranks within the ghost cutoff are computed from the processor grid): please report.

E: Fix hardsphere/louge: atoms of group G are also integrated by fix ID (style)
Remove the other integrator (fix nve/sphere, fix nve, ...) for these atoms.

E: Fix hardsphere/louge: <engine message>
Overlapping particles at start, a particle behind a wall, or a periodic box shorter than
two particle diameters plus skin.

W: Fix hardsphere/louge: N atom(s) are outside group G: the fix does not see them, ...
Atoms not in the fix's group are no collision partners of its atoms. Said once.

E: Fix hardsphere/louge: atom ID N: particle i has a non-finite position (velocity, angular velocity) ...
A NaN or infinite value (from a force fix, a set command, a data file): the run stops.

W: Fix hardsphere/louge: lecosim collision: N particle(s) reached max_collisions_per_particle ...
Resting contacts: those particles were brought to rest for the rest of the step (output 12).

W: Fix hardsphere/louge: lecosim collision: per-step cap reached ...
The total event cap ended the step early; likely inelastic collapse: raise tc.
*/
