/* ----------------------------------------------------------------------
   lecosim - fix hardsphere/louge: see fix_hardsphere_louge.h and
   docs/fix_hardsphere_louge.md. The fix parses and validates its keywords,
   checks the simulation in init(), and each step converts LIGGGHTS atoms to
   flat arrays for lecosim::collision::Engine and back.
------------------------------------------------------------------------- */

#include "fix_hardsphere_louge.h"

#include <mpi.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "lecosim/collision/error.hpp"
#include "lecosim/coupler/clock.hpp"

using namespace LAMMPS_NS;
using namespace FixConst;
namespace col = lecosim::collision;

namespace {

const char *const kKeywords =
    "e, mu, xi, wall_e, wall_mu, wall_xi, tc, tc_velocity, rest_velocity, sleep (yes|no), wake_acceleration, "
    "skin, max_collisions, max_events, "
    "overlap (error|allow), overlap_tolerance, sort_interval, scheduler (queue|reference), parallel (serial|ghosts), "
    "plane (px py pz nx ny nz)";

enum Output {
  kCollisions = 0, kPairCollisions, kWallCollisions, kMaxOneParticle, kKeTrans, kKeRot,
  kTcActivations, kCapHits, kEscapes, kListUpdates, kStepMs, kCapped, kResting, kWoken, kFixCpuMs,
  kTotalCollisions, kTotalCapped, kTotalResting, kSleeping, kWokenByForce, kWokenBySupport, kCaged,
  // parallel ghosts (0 in serial): the last step's cross-boundary collisions, and the run's
  kBoundaryCollisions, kOneSided, kDisagreeing, kMaxTimeDifference, kMaxImpulseDifference,
  kTotalBoundary, kTotalMismatched, kImbalancePx, kImbalancePy, kImbalancePz, kImbalanceEnergy, kOutputs
};

/* The engine names its parameters by their place in EngineConfig; the fix's keywords name the
   same parameters (the engine validates them, the fix only renames them in the message). */
std::string keyword_of(const std::string &parameter)
{
  static const char *const names[][2] = {
    {"particle.e", "e"}, {"particle.mu", "mu"}, {"particle.xi", "xi"},
    {"wall.e", "wall_e"}, {"wall.mu", "wall_mu"}, {"wall.xi", "wall_xi"},
    {"max_collisions_per_particle", "max_collisions"}, {"max_events_per_particle", "max_events"}};
  for (const auto &n : names)
    if (parameter == n[0]) return n[1];
  if (parameter.compare(0, 7, "planes[") == 0) {  // "planes[k].normal" -> "plane k+1 normal"
    const size_t close = parameter.find(']');
    const int k = atoi(parameter.c_str() + 7);
    std::string rest = close == std::string::npos ? "" : parameter.substr(close + 1);
    if (!rest.empty() && rest[0] == '.') rest[0] = ' ';
    return "plane " + std::to_string(k + 1) + rest;
  }
  return parameter;  // tc, tc_velocity, rest_velocity, skin, overlap_tolerance, sort_interval
}

}  // namespace

/* ---------------------------------------------------------------------- */

FixHardsphereLouge::FixHardsphereLouge(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), history(NULL)
{
  time_integrate = 1;
  create_attribute = 1;  // atoms inserted later start without history
  restart_peratom = 1;   // each atom's history is saved in restart files
  restart_global = 1;    // and the engine's global history with the cumulative outputs
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = kOutputs;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;

  // Every value not given keeps the engine's default (EngineConfig); the engine checks them all.
  int iarg = 3;
  while (iarg < narg) {
    const char *key = arg[iarg];
    const int nvalues = strcmp(key, "plane") == 0 ? 6 : 1;
    if (iarg + nvalues >= narg) {
      std::string msg = std::string("Fix hardsphere/louge keyword ") + key + " needs " +
                        std::to_string(nvalues) + " value(s)";
      error->all(FLERR, msg.c_str());
    }
    const char *val = arg[iarg + 1];
    if (strcmp(key, "e") == 0) config.particle.e = parse_number(key, val);
    else if (strcmp(key, "mu") == 0) config.particle.mu = parse_number(key, val);
    else if (strcmp(key, "xi") == 0) config.particle.xi = parse_number(key, val);
    else if (strcmp(key, "wall_e") == 0) config.wall.e = parse_number(key, val);
    else if (strcmp(key, "wall_mu") == 0) config.wall.mu = parse_number(key, val);
    else if (strcmp(key, "wall_xi") == 0) config.wall.xi = parse_number(key, val);
    else if (strcmp(key, "tc") == 0) config.tc = parse_number(key, val);
    else if (strcmp(key, "tc_velocity") == 0) config.tc_velocity = parse_number(key, val);
    else if (strcmp(key, "rest_velocity") == 0) config.rest_velocity = parse_number(key, val);
    else if (strcmp(key, "wake_acceleration") == 0) config.wake_acceleration = parse_number(key, val);
    else if (strcmp(key, "skin") == 0) config.skin = parse_number(key, val);
    else if (strcmp(key, "max_collisions") == 0) config.max_collisions_per_particle = parse_integer(key, val);
    else if (strcmp(key, "max_events") == 0) config.max_events_per_particle = parse_integer(key, val);
    else if (strcmp(key, "overlap_tolerance") == 0) config.overlap_tolerance = parse_number(key, val);
    else if (strcmp(key, "sort_interval") == 0) config.sort_interval = parse_number(key, val);
    else if (strcmp(key, "overlap") == 0) {
      if (strcmp(val, "error") == 0) config.overlap = col::OverlapPolicy::Error;
      else if (strcmp(val, "allow") == 0) config.overlap = col::OverlapPolicy::Allow;
      else error->all(FLERR, (std::string("Fix hardsphere/louge overlap = ") + val +
                              " is invalid: must be error or allow").c_str());
    } else if (strcmp(key, "sleep") == 0) {
      if (strcmp(val, "yes") == 0) config.sleep = true;
      else if (strcmp(val, "no") == 0) config.sleep = false;
      else error->all(FLERR, (std::string("Fix hardsphere/louge sleep = ") + val +
                              " is invalid: must be yes or no").c_str());
    } else if (strcmp(key, "parallel") == 0) {
      if (strcmp(val, "serial") == 0) parallel_ghosts = false;
      else if (strcmp(val, "ghosts") == 0) parallel_ghosts = true;
      else error->all(FLERR, (std::string("Fix hardsphere/louge parallel = ") + val +
                              " is invalid: must be serial or ghosts").c_str());
    } else if (strcmp(key, "scheduler") == 0) {
      if (strcmp(val, "queue") == 0) config.scheduler = col::Scheduler::EventQueue;
      else if (strcmp(val, "reference") == 0) config.scheduler = col::Scheduler::RecomputeAll;
      else error->all(FLERR, (std::string("Fix hardsphere/louge scheduler = ") + val +
                              " is invalid: must be queue or reference").c_str());
    } else if (strcmp(key, "plane") == 0) {
      col::Plane p;
      for (int k = 0; k < 3; k++) {
        p.point[k] = parse_number("plane point", arg[iarg + 1 + k]);
        p.normal[k] = parse_number("plane normal", arg[iarg + 4 + k]);
      }
      p.name = "plane " + std::to_string(config.planes.size() + 1) + " of fix " + id;
      config.planes.push_back(p);
    } else {
      error->all(FLERR, (std::string("Fix hardsphere/louge: unknown keyword ") + key +
                         "; valid keywords are " + kKeywords).c_str());
    }
    iarg += 1 + nvalues;
  }
  if (parallel_ghosts) comm_forward = kCommValues;
  // Walls given here carry the wall_* parameters.
  for (col::Plane &p : config.planes) p.material = config.wall;
  config.warn = [this](const std::string &msg) { warnings.push_back(msg); };

  // Checked now, with this box, so that bad input fails at the fix command; init() checks again
  // (the box may change before a run).
  engine_config();

  // the simulation time now, LIGGGHTS' way; a restart file replaces it with the saved anchor
  clock.time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  clock.step = update->ntimestep;
  clock.dt = update->dt;

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  // no history yet; after a read_restart LIGGGHTS then sets each atom's saved one (unpack_restart)
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixHardsphereLouge::~FixHardsphereLouge()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(history);
}

/* ---------------------------------------------------------------------- */

double FixHardsphereLouge::parse_number(const char *keyword, const char *value)
{
  char *end = NULL;
  const double v = strtod(value, &end);
  if (end == value || *end != '\0' || std::isnan(v)) {
    error->all(FLERR, (std::string("Fix hardsphere/louge ") + keyword + " = " + value +
                       " is invalid: must be a number").c_str());
  }
  return v;
}

long FixHardsphereLouge::parse_integer(const char *keyword, const char *value)
{
  char *end = NULL;
  const long v = strtol(value, &end, 10);
  if (end == value || *end != '\0') {
    error->all(FLERR, (std::string("Fix hardsphere/louge ") + keyword + " = " + value +
                       " is invalid: must be an integer").c_str());
  }
  return v;
}

/* ---------------------------------------------------------------------- */

int FixHardsphereLouge::setmask()
{
  int mask = 0;
  mask |= INITIAL_INTEGRATE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixHardsphereLouge::init()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->density_flag)
    error->all(FLERR, "Fix hardsphere/louge requires per-atom radius, density, rmass and omega "
                      "(atom_style granular or sphere)");
  if (comm->nprocs > 1 && !parallel_ghosts) {
    std::string msg = "Fix hardsphere/louge runs on one MPI process only (this run has " +
                      std::to_string(comm->nprocs) +
                      ") unless parallel ghosts is given: the first stage of the parallel scheme, not exact "
                      "(docs/parallel_collisions.md); or run serially";
    error->all(FLERR, msg.c_str());
  }
  if (parallel_ghosts) {
    // each atom moves at most skin/2 between two ghost updates only if LIGGGHTS checks every step
    if (neighbor->every != 1 || neighbor->delay != 0 || !neighbor->dist_check) {
      std::string msg = "Fix hardsphere/louge parallel ghosts needs neigh_modify delay 0 every 1 check yes "
                        "(this run has delay " + std::to_string(neighbor->delay) + " every " +
                        std::to_string(neighbor->every) + " check " + (neighbor->dist_check ? "yes" : "no") +
                        "): the ghosts must hold every atom an owned atom can reach in a step";
      error->all(FLERR, msg.c_str());
    }
  }
  if (domain->triclinic) error->all(FLERR, "Fix hardsphere/louge requires an orthogonal box (not triclinic)");
  check_integrators();
  warn_atoms_outside_group();
  build_engine();
}

/* ----------------------------------------------------------------------
   Atoms outside the group are not seen by the engine: the group's atoms fly
   through them. Said once, with their count.
------------------------------------------------------------------------- */

void FixHardsphereLouge::warn_atoms_outside_group()
{
  if (warned_outside_group) return;
  const int *mask = atom->mask;
  bigint local = 0, outside = 0;
  for (int i = 0; i < atom->nlocal; i++) local += (mask[i] & groupbit) == 0;
  MPI_Allreduce(&local, &outside, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (outside == 0) return;
  warned_outside_group = true;
  if (comm->me == 0) {
    const std::string msg = "Fix hardsphere/louge: " + std::to_string(outside) + " atom(s) are outside group " +
                            group->names[igroup] + ": the fix does not see them, so its atoms pass through "
                            "them without colliding (use a group that holds every atom they can meet)";
    error->warning(FLERR, msg.c_str());
  }
}

/* ---------------------------------------------------------------------- */

void FixHardsphereLouge::check_integrators()
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int f = 0; f < modify->nfix; f++) {
    Fix *other = modify->fix[f];
    if (other == this || !other->time_integrate) continue;
    int shared = 0;
    for (int i = 0; i < nlocal; i++) {
      if ((mask[i] & groupbit) && (mask[i] & other->groupbit)) {
        shared = 1;
        break;
      }
    }
    int any = 0;
    MPI_Allreduce(&shared, &any, 1, MPI_INT, MPI_MAX, world);
    if (any || other->igroup == igroup || other->igroup == 0 || igroup == 0) {
      std::string msg = std::string("Fix hardsphere/louge: atoms of group ") + group->names[igroup] +
                        " are also integrated by fix " + other->id + " (" + other->style +
                        "); remove that fix: hardsphere/louge integrates its atoms itself";
      error->all(FLERR, msg.c_str());
    }
  }
}

/* ---------------------------------------------------------------------- */

col::EngineConfig FixHardsphereLouge::engine_config()
{
  col::EngineConfig cfg = config;
  cfg.domain.dimension = domain->dimension;
  for (int k = 0; k < 3; k++) {
    cfg.domain.lo[k] = domain->boxlo[k];
    cfg.domain.hi[k] = domain->boxhi[k];
    cfg.domain.periodic[k] = domain->periodicity[k] != 0;
    for (int s = 0; s < 2; s++)
      cfg.domain.face_wall[2 * k + s] = domain->boundary[k][s] == 1 && !(domain->dimension == 2 && k == 2);
  }
  try {
    col::validate_config(cfg);
  } catch (const lecosim::coupler::InputError &e) {
    // "parameter = value [unit]: rule": the engine's parameter name -> the fix's keyword
    const std::string what = e.what();
    const size_t eq = what.find(" = ");
    const std::string msg = eq == std::string::npos ? what : keyword_of(what.substr(0, eq)) + what.substr(eq);
    error->all(FLERR, ("Fix hardsphere/louge " + msg).c_str());
  }
  return cfg;
}

/* ---------------------------------------------------------------------- */

void FixHardsphereLouge::build_engine()
{
  bool open_face = false;
  for (int k = 0; k < 3; k++)
    for (int s = 0; s < 2; s++)
      if (domain->boundary[k][s] >= 2 && !(domain->dimension == 2 && k == 2)) open_face = true;
  if (open_face && comm->me == 0)
    error->warning(FLERR, "Fix hardsphere/louge: shrink-wrapped box faces (boundary s or m) are open, "
                          "not walls; only boundary f faces and plane keywords are walls");
  // A new engine at every init() (every run, write_restart, ...): it continues from the atoms'
  // history and the last engine's (or the restart file's) global history, so no trajectory changes.
  if (engine) global = engine->global_history();
  const col::EngineConfig cfg = engine_config();
  serial_domain = cfg.domain;
  engine.reset(new col::Engine(cfg));
  engine->resume(global);
}

/* ---------------------------------------------------------------------- */

void FixHardsphereLouge::initial_integrate(int /*vflag*/)
{
  const double cpu_start = lecosim::coupler::threadCpuSeconds();
  double **x = atom->x;
  double **v = atom->v;
  double **omega = atom->omega;
  const double *radius = atom->radius;
  const double *density = atom->density;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  if (parallel_ghosts) {
    parallel_step(dt, step_start_time());
    step_cpu_ms = 1e3 * (lecosim::coupler::threadCpuSeconds() - cpu_start);
    return;
  }

  // the group's atoms, collected without a branch per atom
  index.resize(nlocal);
  size_t n = 0;
  for (int i = 0; i < nlocal; i++) {
    index[n] = i;
    n += (mask[i] & groupbit) != 0;
  }
  index.resize(n);
  // When the group holds every local atom the engine works on LIGGGHTS' own arrays (contiguous
  // rows, x[i][k] = x[0][3 i + k]); otherwise on packed copies of the group's atoms.
  const bool direct = n == static_cast<size_t>(nlocal) &&
                      (nlocal == 0 || (x[nlocal - 1] == x[0] + 3 * (nlocal - 1) &&
                                       v[nlocal - 1] == v[0] + 3 * (nlocal - 1) &&
                                       omega[nlocal - 1] == omega[0] + 3 * (nlocal - 1)));
  const int nh = col::kHistoryValues;
  if (!direct) resize_copies(n);
  mbuf.resize(n);
  idbuf.resize(n);
  kbuf.resize(3 * n);
  const int *tag = atom->tag;

  for (size_t a = 0; a < n; a++) {
    const int i = index[a];
    // The force kick, in LIGGGHTS' convention a = f / rmass: fix gravity and fix couple/gas
    // produce forces consistent with rmass (also in 2D, where rmass is a disk mass). The engine
    // gets every atom's kick; only the awake ones get it here (an asleep atom stays at rest unless
    // the engine wakes it: docs/fix_hardsphere_louge.md, sleeping).
    kick_atom(i, dt, &kbuf[3 * a]);
    if (!direct) copy_in(a, i);
    // The collisions need the mass of the SPHERE, pi d^3 rho / 6, in 2D too.
    mbuf[a] = col::sphere_mass(density[i], radius[i]);
    // The atom ID orders events at the same time, so that the result does not depend on the
    // order in which LIGGGHTS stores the atoms (it changes with atom sorting and read_restart).
    idbuf[a] = tag[i];
  }

  col::ParticleArrays p;
  p.n = n;
  p.x = direct ? (nlocal ? x[0] : NULL) : xbuf.data();
  p.v = direct ? (nlocal ? v[0] : NULL) : vbuf.data();
  p.omega = direct ? (nlocal ? omega[0] : NULL) : wbuf.data();
  p.radius = direct ? radius : rbuf.data();
  p.mass = mbuf.data();
  p.id = idbuf.data();
  p.history = direct ? (nlocal ? history[0] : NULL) : hbuf.data();
  p.kick = kbuf.data();
  const double start_time = step_start_time();
  try {
    engine->step(dt, p, start_time);
  } catch (const col::StateError &e) {
    // Thrown before the step changed anything.
    error->all(FLERR, state_error_message(e, n).c_str());
  } catch (const lecosim::coupler::InputError &e) {
    error->all(FLERR, (std::string("Fix hardsphere/louge: ") + e.what()).c_str());
  }
  for (const std::string &w : warnings) error->warning(FLERR, ("Fix hardsphere/louge: " + w).c_str());
  warnings.clear();
  last = engine->last();
  totals.collisions += last.collisions;
  totals.cap_hits += last.cap_reached ? 1 : 0;
  totals.escapes += last.escapes;
  totals.capped += last.capped_particles;
  totals.resting += last.resting_particles;

  if (!direct) write_back(n);  // else the engine wrote into LIGGGHTS' arrays
  step_cpu_ms = 1e3 * (lecosim::coupler::threadCpuSeconds() - cpu_start);
}

/* ----------------------------------------------------------------------
   The engine's state error with the atoms named by their IDs: the engine's indices are positions
   in the list of participants (index); those from n_owned on are ghosts (parallel ghosts).
------------------------------------------------------------------------- */

std::string FixHardsphereLouge::state_error_message(const col::StateError &e, size_t n_owned) const
{
  std::string msg = "Fix hardsphere/louge: ";
  if (!e.particles().empty()) {
    msg += e.particles().size() > 1 ? "atom IDs" : "atom ID";
    for (size_t k = 0; k < e.particles().size(); k++) {
      const size_t a = e.particles()[k];
      msg += (k ? " and " : " ") + std::to_string(atom->tag[index[a]]) + (a >= n_owned ? " (a ghost)" : "");
    }
    msg += ": ";
  }
  return msg + e.what();
}

/* ----------------------------------------------------------------------
   The copies the engine works on when it cannot use LIGGGHTS' arrays (a group, or ghosts):
   sized for n atoms; atom i's state into slot a.
------------------------------------------------------------------------- */

void FixHardsphereLouge::resize_copies(size_t n)
{
  xbuf.resize(3 * n);
  vbuf.resize(3 * n);
  wbuf.resize(3 * n);
  rbuf.resize(n);
  hbuf.resize(static_cast<size_t>(col::kHistoryValues) * n);
}

void FixHardsphereLouge::copy_in(size_t a, int i)
{
  const int nh = col::kHistoryValues;
  for (int k = 0; k < 3; k++) {
    xbuf[3 * a + k] = atom->x[i][k];
    vbuf[3 * a + k] = atom->v[i][k];
    wbuf[3 * a + k] = atom->omega[i][k];
  }
  rbuf[a] = atom->radius[i];
  for (int k = 0; k < nh; k++) hbuf[nh * a + k] = history[i][k];
}

/* ----------------------------------------------------------------------
   The engine's results for the atoms index[0..n) from its copies: positions, velocities, spins
   (with mu = wall_mu = 0 no collision changes a spin: omega is left as the kick made it) and
   per-atom history.
------------------------------------------------------------------------- */

void FixHardsphereLouge::write_back(size_t n)
{
  double **x = atom->x;
  double **v = atom->v;
  double **omega = atom->omega;
  const int nh = col::kHistoryValues;
  const bool spins_changed = !(config.particle.mu == 0.0 && config.wall.mu == 0.0);
  for (size_t a = 0; a < n; a++) {
    const int i = index[a];
    for (int k = 0; k < 3; k++) {
      x[i][k] = xbuf[3 * a + k];
      v[i][k] = vbuf[3 * a + k];
    }
    if (spins_changed)
      for (int k = 0; k < 3; k++) omega[i][k] = wbuf[3 * a + k];
    for (int k = 0; k < nh; k++) history[i][k] = hbuf[nh * a + k];
  }
}

/* ----------------------------------------------------------------------
   The force kick of atom i, in LIGGGHTS' convention a = f / rmass: fix gravity and fix couple/gas
   produce forces consistent with rmass (also in 2D, where rmass is a disk mass). The engine gets
   every atom's kick ki; only the awake ones get it here (an asleep atom stays at rest unless the
   engine wakes it: docs/fix_hardsphere_louge.md, sleeping).
------------------------------------------------------------------------- */

void FixHardsphereLouge::kick_atom(int i, double dt, double *ki)
{
  double **v = atom->v;
  double **omega = atom->omega;
  double **torque = atom->torque_flag ? atom->torque : NULL;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int dim = domain->dimension;
  const double dtm = dt / rmass[i];
  const double *fi = atom->f[i];
  ki[0] = dtm * fi[0];
  ki[1] = dtm * fi[1];
  ki[2] = dim == 3 ? dtm * fi[2] : 0.0;
  const bool awake = history[i][col::kHistoryAsleep] != 1.0;
  if (awake) {
    double *vi = v[i];
    vi[0] += ki[0];
    vi[1] += ki[1];
    if (dim == 3) vi[2] += ki[2];
  }
  if (torque && awake) {
    const double dti = dt / (0.4 * rmass[i] * radius[i] * radius[i]);
    if (dim == 2) omega[i][2] += dti * torque[i][2];
    else
      for (int k = 0; k < 3; k++) omega[i][k] += dti * torque[i][k];
  }
}

/* ----------------------------------------------------------------------
   The simulation time at the start of this step (ntimestep counts it already): the anchor's time
   plus the steps since, times dt (a change of dt moves the anchor). The TC model compares it with
   the atoms' last-collision times, so a continued run must see the uninterrupted run's times to the
   bit: LIGGGHTS 3.8 does not keep its own (update->atime) in restart files, the fix keeps the anchor.
------------------------------------------------------------------------- */

double FixHardsphereLouge::step_start_time()
{
  const bigint start = update->ntimestep - 1;
  if (update->dt != clock.dt) {
    clock.time += (start - clock.step) * clock.dt;
    clock.step = start;
    clock.dt = update->dt;
  }
  return clock.time + (start - clock.step) * clock.dt;
}

/* ----------------------------------------------------------------------
   thermo: f_ID = collisions in the last step
------------------------------------------------------------------------- */

double FixHardsphereLouge::compute_scalar()
{
  return static_cast<double>(last.collisions);
}

/* ----------------------------------------------------------------------
   thermo: f_ID[1..33], see docs/fix_hardsphere_louge.md
------------------------------------------------------------------------- */

double FixHardsphereLouge::compute_vector(int n)
{
  const col::StepStats &s = last;
  switch (n) {
    case kCollisions: return static_cast<double>(s.collisions);
    case kPairCollisions: return static_cast<double>(s.pair_collisions);
    case kWallCollisions: return static_cast<double>(s.wall_collisions);
    case kMaxOneParticle: return static_cast<double>(s.max_collisions_one_particle);
    case kKeTrans: return s.ke_translational;
    case kKeRot: return s.ke_rotational;
    case kTcActivations: return static_cast<double>(s.tc_activations);
    case kCapHits: return totals.cap_hits;
    case kEscapes: return totals.escapes;
    case kListUpdates: return static_cast<double>(s.list_updates);
    case kStepMs: return 1e3 * s.step_seconds;
    case kCapped: return static_cast<double>(s.capped_particles);
    case kResting: return static_cast<double>(s.resting_particles);
    case kWoken: return static_cast<double>(s.woken_particles);
    case kFixCpuMs: return step_cpu_ms;
    case kTotalCollisions: return totals.collisions;
    case kTotalCapped: return totals.capped;
    case kTotalResting: return totals.resting;
    case kSleeping: return static_cast<double>(s.sleeping_particles);
    case kWokenByForce: return static_cast<double>(s.woken_by_force);
    case kWokenBySupport: return static_cast<double>(s.woken_by_support);
    case kCaged: return static_cast<double>(s.caged_particles);
    case kBoundaryCollisions: return boundary.collisions;
    case kOneSided: return boundary.one_sided;
    case kDisagreeing: return boundary.disagreeing;
    case kMaxTimeDifference: return boundary.max_time_difference;
    case kMaxImpulseDifference: return boundary.max_impulse_difference;
    case kTotalBoundary: return boundary.total_collisions;
    case kTotalMismatched: return boundary.total_mismatched;
    case kImbalancePx: return boundary.momentum[0];
    case kImbalancePy: return boundary.momentum[1];
    case kImbalancePz: return boundary.momentum[2];
    case kImbalanceEnergy: return boundary.energy;
    default: return 0.0;
  }
}

/* ---------------------------------------------------------------------- */

double FixHardsphereLouge::memory_usage()
{
  return static_cast<double>((xbuf.capacity() + vbuf.capacity() + wbuf.capacity() + rbuf.capacity() +
                              hbuf.capacity() + mbuf.capacity() + kbuf.capacity()) * sizeof(double) +
                             idbuf.capacity() * sizeof(std::int64_t) + index.capacity() * sizeof(int)) +
         static_cast<double>(atom->nmax) * col::kHistoryValues * sizeof(double);
}
