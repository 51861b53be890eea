/* ----------------------------------------------------------------------
   lecosim - fix hardsphere/louge on several MPI processes (keyword parallel ghosts): the first,
   non-iterated stage of the scheme of docs/parallel_collisions.md.

   Each process runs the engine's step on its own atoms and LIGGGHTS' ghost atoms (the atoms of the
   neighbouring subdomains within the ghost cutoff, and the periodic images), in a non-periodic box
   around its subdomain: the ghosts move and collide in this step like the owned atoms, but only
   the owned atoms' results are written back (the ghosts' state belongs to their owners). A
   collision of an owned atom with a ghost is so computed on both processes; both agree when both
   see the same states, which the ghosts near the edge of the ghost region (whose own partners are
   missing) can break. The fix measures it: each process sends the owner of each ghost its records
   of these collisions, the owner compares them with its own (lecosim/collision/boundary_consistency.hpp)
   and the counts are outputs 23-33 (docs/fix_hardsphere_louge.md).
------------------------------------------------------------------------- */

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_hardsphere_louge.h"
#include "lecosim/collision/boundary_consistency.hpp"
#include "lecosim/collision/error.hpp"
#include "lecosim/coupler/clock.hpp"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace col = lecosim::collision;

namespace {

// per local and ghost atom in peratom_extra: the kick (3), the sphere mass, the periodic image the
// ghost is (3 integer shifts in box lengths), the owner's rank
constexpr int kExtra = 8;
constexpr int kExtraMass = 3, kExtraImage = 4, kExtraOwner = 7;
// a ghost's engine id: tag * kImageCodes + its image's code; the owned atoms' image is (0, 0, 0)
constexpr int kImageRange = 2;                       // shifts -2..2 box lengths
constexpr int kImageBase = 2 * kImageRange + 1;
constexpr std::int64_t kImageCodes = kImageBase * kImageBase * kImageBase;
// two records of a cross-boundary collision agree within these (round-off: the two processes see
// a periodic image shifted by a box length, and compute the pair from either side)
constexpr double kTimeTolerance = 1e-9;     // x dt
constexpr double kImpulseTolerance = 1e-9;  // x the larger impulse
constexpr int kTagCount = 7211, kTagRecords = 7212;
// an engine id no particle has: a support that is not here (the engine: support lost)
constexpr double kLostSupport = 4611686018427387904.0;  // 2^62

std::int64_t image_code(const double *image)
{
  std::int64_t code = 0;
  for (int k = 2; k >= 0; k--) code = code * kImageBase + (static_cast<int>(image[k]) + kImageRange);
  return code;
}

// walls are numbered box faces first (those with a wall, in face order), then planes: the
// serial engine's (global box) numbering, and this process's (its local box's faces)
int faces_with_wall(const col::Domain &d, int upto)
{
  int n = 0;
  for (int f = 0; f < upto; f++) n += d.face_wall[f];
  return n;
}
// the wall code -2 - w of one numbering in the other; 1 (not a code): no such wall there
double convert_wall_code(double code, const col::Domain &from, const col::Domain &to)
{
  const int w = -2 - static_cast<int>(code);
  const int faces = faces_with_wall(from, 6);
  if (w >= faces) return -2.0 - (w - faces + faces_with_wall(to, 6));  // a plane
  for (int f = 0, k = 0; f < 6; f++) {
    if (!from.face_wall[f]) continue;
    if (k++ == w) return to.face_wall[f] ? -2.0 - faces_with_wall(to, f) : 1.0;
  }
  return 1.0;
}

}  // namespace

/* ----------------------------------------------------------------------
   forward communication after the kick: what a ghost needs to move and collide as its owner
   would (its position LIGGGHTS has sent already)
------------------------------------------------------------------------- */

int FixHardsphereLouge::pack_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  double **v = atom->v;
  double **omega = atom->omega;
  int m = 0;
  for (int a = 0; a < n; a++) {
    const int j = list[a];
    for (int k = 0; k < 3; k++) buf[m++] = v[j][k];
    for (int k = 0; k < 3; k++) buf[m++] = omega[j][k];
    // the bounding sphere's centre moves with the image, as x does (NaN: none yet)
    for (int k = 0; k < 3; k++)
      buf[m++] = history[j][col::kHistoryCentre + k] + (pbc_flag ? pbc[k] * domain->prd[k] : 0.0);
    for (int k = 3; k < col::kHistoryValues; k++) buf[m++] = history[j][k];
    const double *e = &peratom_extra[kExtra * j];
    for (int k = 0; k < 4; k++) buf[m++] = e[k];  // kick, mass
    for (int k = 0; k < 3; k++) buf[m++] = e[kExtraImage + k] + (pbc_flag ? pbc[k] : 0);
    buf[m++] = e[kExtraOwner];
  }
  return kCommValues;  // LIGGGHTS 3.8 (LAMMPS of 2013): the count per atom, not the total
}

void FixHardsphereLouge::unpack_comm(int n, int first, double *buf)
{
  double **v = atom->v;
  double **omega = atom->omega;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    for (int k = 0; k < 3; k++) v[i][k] = buf[m++];
    for (int k = 0; k < 3; k++) omega[i][k] = buf[m++];
    for (int k = 0; k < col::kHistoryValues; k++) history[i][k] = buf[m++];
    double *e = &peratom_extra[kExtra * i];
    for (int k = 0; k < kExtra; k++) e[k] = buf[m++];
  }
}

/* ----------------------------------------------------------------------
   The engine's box on this process: the subdomain widened by the ghost cutoff, non-periodic (the
   ghosts are the periodic images), with a wall where the global box has one within reach.
------------------------------------------------------------------------- */

col::Domain FixHardsphereLouge::local_domain() const
{
  col::Domain d;
  d.dimension = domain->dimension;
  for (int k = 0; k < 3; k++) {
    const double reach = comm->cutghost[k];
    d.lo[k] = domain->sublo[k] - reach;
    d.hi[k] = domain->subhi[k] + reach;
    d.periodic[k] = false;
    const bool active = !(domain->dimension == 2 && k == 2);
    if (!active) {
      d.lo[k] = domain->boxlo[k];
      d.hi[k] = domain->boxhi[k];
    }
    // (twice the reach: a ghost at the edge of the ghost region may rest on the wall)
    const bool wall_lo = active && domain->boundary[k][0] == 1 && domain->boxlo[k] >= d.lo[k] - reach;
    const bool wall_hi = active && domain->boundary[k][1] == 1 && domain->boxhi[k] <= d.hi[k] + reach;
    if (wall_lo) d.lo[k] = domain->boxlo[k];
    if (wall_hi) d.hi[k] = domain->boxhi[k];
    d.face_wall[2 * k] = wall_lo;
    d.face_wall[2 * k + 1] = wall_hi;
  }
  return d;
}

/* ----------------------------------------------------------------------
   The ghosts must hold every atom that an owned atom can touch in this step: the two atoms were
   at most skin/2 each from their places at the last ghost update (neigh_modify check yes every 1)
   and travel at most v_max dt each in the step, so the ghost cutoff must be at least
   2 r_max + skin + 2 v_max dt (v_max the largest speed after the kick).
------------------------------------------------------------------------- */

void FixHardsphereLouge::check_ghost_cutoff(double dt)
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  double local[2] = {0.0, 0.0};  // v_max^2, r_max
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double *vi = atom->v[i];
    local[0] = std::max(local[0], vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]);
  }
  for (int i = 0; i < nall; i++)
    if (atom->mask[i] & groupbit) local[1] = std::max(local[1], atom->radius[i]);
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, world);
  const double v_max = std::sqrt(global[0]);
  const double needed = 2.0 * global[1] + neighbor->skin + 2.0 * v_max * dt;
  double have = comm->cutghost[0];
  for (int k = 1; k < domain->dimension; k++) have = std::min(have, comm->cutghost[k]);
  if (have < needed) {
    char msg[512];
    snprintf(msg, sizeof(msg),
             "Fix hardsphere/louge parallel ghosts: the ghost cutoff %g m is shorter than "
             "2 r_max + skin + 2 v_max dt = 2 x %g + %g + 2 x %g m/s x %g s = %g m: set communicate single "
             "cutoff %.6g (or larger: the atoms may be faster later)",
             have, global[1], neighbor->skin, v_max, dt, needed, needed * 1.000001);
    error->all(FLERR, msg);
  }
}

/* ----------------------------------------------------------------------
   The ranks whose subdomains lie within the ghost cutoff of this one (LIGGGHTS' processor grid,
   maxneed processors away per axis, periodic axes wrapped): symmetric, so that each process
   receives from every process it sends to. This process too if a periodic axis wraps onto it.
------------------------------------------------------------------------- */

std::vector<int> FixHardsphereLouge::neighbour_ranks() const
{
  std::vector<int> ranks;
  // processors away per axis: the ghost cutoff over the narrowest subdomain (uniform or not: the
  // same on every process)
  int reach[3];
  const double *split[3] = {comm->xsplit, comm->ysplit, comm->zsplit};
  for (int k = 0; k < 3; k++) {
    double narrowest = 1.0 / comm->procgrid[k];
    if (split[k])
      for (int i = 0; i < comm->procgrid[k]; i++) narrowest = std::min(narrowest, split[k][i + 1] - split[k][i]);
    reach[k] = std::min(comm->procgrid[k], static_cast<int>(std::ceil(comm->cutghost[k] / (narrowest * domain->prd[k]))));
  }
  for (int dz = -reach[2]; dz <= reach[2]; dz++)
    for (int dy = -reach[1]; dy <= reach[1]; dy++)
      for (int dx = -reach[0]; dx <= reach[0]; dx++) {
        const int d[3] = {dx, dy, dz};
        int loc[3];
        bool inside = true;
        for (int k = 0; k < 3; k++) {
          loc[k] = comm->myloc[k] + d[k];
          if (domain->periodicity[k]) loc[k] = ((loc[k] % comm->procgrid[k]) + comm->procgrid[k]) % comm->procgrid[k];
          else if (loc[k] < 0 || loc[k] >= comm->procgrid[k]) inside = false;
        }
        if (!inside) continue;
        const int r = comm->grid2proc[loc[0]][loc[1]][loc[2]];
        if (std::find(ranks.begin(), ranks.end(), r) == ranks.end()) ranks.push_back(r);
      }
  std::sort(ranks.begin(), ranks.end());
  return ranks;
}

/* ----------------------------------------------------------------------
   one step on the owned atoms of the group and the ghosts of the group
------------------------------------------------------------------------- */

void FixHardsphereLouge::parallel_step(double dt, double start_time)
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int *mask = atom->mask;
  const int *tag = atom->tag;
  const double *radius = atom->radius;

  // the owned atoms' kick, then their state to the ghosts
  peratom_extra.assign(static_cast<size_t>(kExtra) * nall, 0.0);
  for (int i = 0; i < nlocal; i++) {
    double *e = &peratom_extra[kExtra * i];
    e[kExtraOwner] = comm->me;
    if (!(mask[i] & groupbit)) continue;
    kick_atom(i, dt, e);
    e[kExtraMass] = col::sphere_mass(atom->density[i], radius[i]);
  }
  comm->forward_comm_fix(this);
  check_ghost_cutoff(dt);

  // participants: the group's owned atoms, then its ghosts
  index.clear();
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) index.push_back(i);
  const size_t n_owned = index.size();
  for (int i = nlocal; i < nall; i++)
    if (mask[i] & groupbit) index.push_back(i);
  const size_t n = index.size();
  resize_copies(n);
  mbuf.resize(n);
  idbuf.resize(n);
  kbuf.resize(3 * n);
  ghostbuf.resize(n);
  ownerbuf.resize(n);
  for (size_t a = 0; a < n; a++) {
    const int i = index[a];
    const double *e = &peratom_extra[kExtra * i];
    copy_in(a, i);
    for (int k = 0; k < 3; k++) kbuf[3 * a + k] = e[k];
    mbuf[a] = e[kExtraMass];
    const double *image = e + kExtraImage;
    for (int k = 0; k < 3; k++)
      if (std::fabs(image[k]) > kImageRange)
        error->one(FLERR, "Fix hardsphere/louge parallel ghosts: a ghost is an image more than 2 box lengths "
                          "away: the periodic box is shorter than the ghost cutoff");
    // unique ids: a periodic image of an atom is another particle for the engine
    idbuf[a] = static_cast<std::int64_t>(tag[i]) * kImageCodes + image_code(image);
    ghostbuf[a] = a >= n_owned;
    ownerbuf[a] = static_cast<int>(e[kExtraOwner]);
  }

  // the engine for this subdomain (a new one when the subdomain or the ghost cutoff changed)
  const col::Domain local = local_domain();
  const col::Domain &serial = serial_domain;
  supports_to_engine_ids(n, serial, local);
  const col::Domain &now = engine->config().domain;
  if (now.lo != local.lo || now.hi != local.hi || now.face_wall != local.face_wall || now.periodic != local.periodic) {
    global = engine->global_history();
    col::EngineConfig cfg = engine_config();
    cfg.domain = local;
    engine.reset(new col::Engine(cfg));
    engine->resume(global);
  }

  col::ParticleArrays p;
  p.n = n;
  p.x = xbuf.data();
  p.v = vbuf.data();
  p.omega = wbuf.data();
  p.radius = rbuf.data();
  p.mass = mbuf.data();
  p.id = idbuf.data();
  p.history = hbuf.data();
  p.kick = kbuf.data();
  p.ghost = ghostbuf.data();
  try {
    engine->step(dt, p, start_time);
  } catch (const col::StateError &e) {
    error->one(FLERR, state_error_message(e, n_owned).c_str());
  } catch (const lecosim::coupler::InputError &e) {
    error->one(FLERR, (std::string("Fix hardsphere/louge: ") + e.what()).c_str());
  }
  // each process's engine warns about its own atoms and ghosts
  for (const std::string &w : warnings)
    error->warning(FLERR, ("Fix hardsphere/louge (process " + std::to_string(comm->me) + "): " + w).c_str());
  warnings.clear();

  // the owned atoms' results only, each support as an atom ID again (the history's meaning
  // outside this step, as in serial)
  write_back(n_owned);
  for (size_t a = 0; a < n_owned; a++) {
    double &support = history[index[a]][col::kHistorySupport];
    if (support >= 0.0) support = std::floor(support / kImageCodes);
    else if (support <= -2.0) support = convert_wall_code(support, local, serial);  // always there
  }
  exchange_boundary_records();
  sum_stats_over_ranks(n_owned);
}

/* ----------------------------------------------------------------------
   A particle's support (history) is an atom ID between steps; the engine names particles by their
   ids here, tag x kImageCodes + image: the support is the image of that atom nearest the particle.
   Not among the participants: -1 (none; an asleep particle then wakes, its support lost).
------------------------------------------------------------------------- */


void FixHardsphereLouge::supports_to_engine_ids(size_t n, const col::Domain &serial, const col::Domain &local)
{
  const int nh = col::kHistoryValues;
  bool any = false;
  for (size_t a = 0; a < n; a++) {
    double &support = hbuf[nh * a + col::kHistorySupport];
    if (support <= -2.0) {
      support = convert_wall_code(support, serial, local);
      if (support == 1.0) support = kLostSupport;
    }
    any = any || support >= 0.0;
  }
  if (!any) return;
  std::unordered_map<std::int64_t, size_t> of_id;
  for (size_t a = 0; a < n; a++) of_id[idbuf[a]] = a;
  for (size_t a = 0; a < n; a++) {
    double &support = hbuf[nh * a + col::kHistorySupport];
    if (support < 0.0 || support == kLostSupport) continue;
    const std::int64_t base = static_cast<std::int64_t>(support) * kImageCodes;
    double best = INFINITY;
    std::int64_t best_id = static_cast<std::int64_t>(kLostSupport);
    for (std::int64_t code = 0; code < kImageCodes; code++) {
      const auto it = of_id.find(base + code);
      if (it == of_id.end()) continue;
      double d2 = 0.0;
      for (int k = 0; k < 3; k++) {
        const double d = xbuf[3 * it->second + k] - xbuf[3 * a + k];
        d2 += d * d;
      }
      if (d2 < best) {
        best = d2;
        best_id = base + code;
      }
    }
    support = static_cast<double>(best_id);
  }
}

/* ----------------------------------------------------------------------
   The consistency measure: each process sends each neighbour its records of the collisions of its
   own atoms with that neighbour's atoms (point to point), compares what it receives with its own,
   and the counts are summed over the processes (a few scalars).
------------------------------------------------------------------------- */

void FixHardsphereLouge::exchange_boundary_records()
{
  const int *tag = atom->tag;
  const std::vector<col::GhostCollision> &events = engine->ghost_collisions();
  std::vector<col::BoundaryCollision> mine;
  std::vector<int> dest;
  mine.reserve(events.size());
  double local_sums[4] = {0.0, 0.0, 0.0, 0.0};  // momentum and energy the owned atoms received
  for (const col::GhostCollision &c : events) {
    col::BoundaryCollision r;
    r.own = tag[index[c.owned]];
    r.other = tag[index[c.ghost]];
    r.time = c.time;
    for (int k = 0; k < 3; k++) r.impulse[k] = c.impulse[k];
    r.energy_change = c.energy_change;
    mine.push_back(r);
    dest.push_back(ownerbuf[c.ghost]);
    for (int k = 0; k < 3; k++) local_sums[k] += c.impulse[k];
    local_sums[3] += c.energy_change;
  }

  const std::vector<int> ranks = neighbour_ranks();
  const int nr = static_cast<int>(ranks.size());
  std::vector<std::vector<double>> out(nr), in(nr);
  for (size_t k = 0; k < mine.size(); k++) {
    const auto it = std::lower_bound(ranks.begin(), ranks.end(), dest[k]);
    if (it == ranks.end() || *it != dest[k])
      error->one(FLERR, "Fix hardsphere/louge parallel ghosts: a ghost's owner is not a neighbour in the processor grid");
    std::vector<double> &o = out[it - ranks.begin()];
    o.resize(o.size() + col::kBoundaryCollisionDoubles);
    col::pack(mine[k], &o[o.size() - col::kBoundaryCollisionDoubles]);
  }
  std::vector<int> count_out(nr), count_in(nr, 0);
  std::vector<MPI_Request> req;
  for (int r = 0; r < nr; r++) {
    count_out[r] = static_cast<int>(out[r].size());
    if (ranks[r] == comm->me) {
      count_in[r] = count_out[r];
      continue;
    }
    req.emplace_back();
    MPI_Irecv(&count_in[r], 1, MPI_INT, ranks[r], kTagCount, world, &req.back());
    req.emplace_back();
    MPI_Isend(&count_out[r], 1, MPI_INT, ranks[r], kTagCount, world, &req.back());
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
  req.clear();
  for (int r = 0; r < nr; r++) {
    if (ranks[r] == comm->me) {
      in[r] = out[r];
      continue;
    }
    in[r].resize(count_in[r]);
    req.emplace_back();
    MPI_Irecv(in[r].data(), count_in[r], MPI_DOUBLE, ranks[r], kTagRecords, world, &req.back());
    req.emplace_back();
    MPI_Isend(out[r].data(), count_out[r], MPI_DOUBLE, ranks[r], kTagRecords, world, &req.back());
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);

  col::BoundaryConsistency sums;
  const col::ConsistencyTolerance tolerance{kTimeTolerance * update->dt, kImpulseTolerance};
  for (int r = 0; r < nr; r++) {
    std::vector<col::BoundaryCollision> theirs(in[r].size() / col::kBoundaryCollisionDoubles);
    for (size_t k = 0; k < theirs.size(); k++) theirs[k] = col::unpack(&in[r][k * col::kBoundaryCollisionDoubles]);
    col::compare_boundary_collisions(mine, theirs, tolerance, sums);
  }
  double local[7] = {static_cast<double>(sums.collisions), static_cast<double>(sums.one_sided),
                     static_cast<double>(sums.disagreeing), local_sums[0], local_sums[1], local_sums[2], local_sums[3]};
  double global[7];
  MPI_Allreduce(local, global, 7, MPI_DOUBLE, MPI_SUM, world);
  double local_max[2] = {sums.max_time_difference, sums.max_impulse_difference}, global_max[2];
  MPI_Allreduce(local_max, global_max, 2, MPI_DOUBLE, MPI_MAX, world);
  boundary.collisions = global[0];
  boundary.one_sided = global[1];
  boundary.disagreeing = global[2];
  boundary.max_time_difference = global_max[0];
  boundary.max_impulse_difference = global_max[1];
  boundary.total_collisions += global[0];
  boundary.total_mismatched += global[1] + global[2];
  for (int k = 0; k < 3; k++) boundary.momentum[k] += global[3 + k];
  boundary.energy += global[6];
}

/* ----------------------------------------------------------------------
   The outputs in parallel: the engine's counts summed over the processes (each process's engine
   counts its ghosts' events too: a cross-boundary collision is counted on both sides), the kinetic
   energies of the owned atoms.
------------------------------------------------------------------------- */

void FixHardsphereLouge::sum_stats_over_ranks(size_t n_owned)
{
  const col::StepStats &s = engine->last();
  last = s;
  double ke_t = 0.0, ke_r = 0.0;
  const bool d2 = domain->dimension == 2;
  for (size_t a = 0; a < n_owned; a++) {
    const double *vi = &vbuf[3 * a], *wi = &wbuf[3 * a];
    const double m = mbuf[a];
    const double inertia = 0.4 * m * rbuf[a] * rbuf[a];
    ke_t += 0.5 * m * (vi[0] * vi[0] + vi[1] * vi[1] + (d2 ? 0.0 : vi[2] * vi[2]));
    ke_r += 0.5 * inertia * (d2 ? wi[2] * wi[2] : wi[0] * wi[0] + wi[1] * wi[1] + wi[2] * wi[2]);
  }
  double local[16] = {static_cast<double>(s.collisions), static_cast<double>(s.pair_collisions),
                      static_cast<double>(s.wall_collisions), ke_t, ke_r,
                      static_cast<double>(s.tc_activations), static_cast<double>(s.escapes),
                      static_cast<double>(s.list_updates), static_cast<double>(s.capped_particles),
                      static_cast<double>(s.resting_particles), static_cast<double>(s.woken_particles),
                      static_cast<double>(s.sleeping_particles), static_cast<double>(s.woken_by_force),
                      static_cast<double>(s.woken_by_support), static_cast<double>(s.caged_particles),
                      s.cap_reached ? 1.0 : 0.0};
  double global[16];
  MPI_Allreduce(local, global, 16, MPI_DOUBLE, MPI_SUM, world);
  double local_max[2] = {static_cast<double>(s.max_collisions_one_particle), s.step_seconds}, global_max[2];
  MPI_Allreduce(local_max, global_max, 2, MPI_DOUBLE, MPI_MAX, world);
  last.collisions = static_cast<long>(global[0]);
  last.pair_collisions = static_cast<long>(global[1]);
  last.wall_collisions = static_cast<long>(global[2]);
  last.ke_translational = global[3];
  last.ke_rotational = global[4];
  last.tc_activations = static_cast<long>(global[5]);
  last.escapes = static_cast<long>(global[6]);
  last.list_updates = static_cast<long>(global[7]);
  last.capped_particles = static_cast<long>(global[8]);
  last.resting_particles = static_cast<long>(global[9]);
  last.woken_particles = static_cast<long>(global[10]);
  last.sleeping_particles = static_cast<long>(global[11]);
  last.woken_by_force = static_cast<long>(global[12]);
  last.woken_by_support = static_cast<long>(global[13]);
  last.caged_particles = static_cast<long>(global[14]);
  last.cap_reached = global[15] > 0.0;
  last.max_collisions_one_particle = static_cast<long>(global_max[0]);
  last.step_seconds = global_max[1];
  totals.collisions += last.collisions;
  totals.cap_hits += last.cap_reached ? 1 : 0;
  totals.escapes += last.escapes;
  totals.capped += last.capped_particles;
  totals.resting += last.resting_particles;
}
