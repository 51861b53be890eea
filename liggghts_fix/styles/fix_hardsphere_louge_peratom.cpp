/* ----------------------------------------------------------------------
   fix hardsphere/louge: its per-atom history and its restart data, in LIGGGHTS' idiom
   (grow/copy/set arrays, exchange with migrating atoms, per-atom and global restart). The step
   itself is fix_hardsphere_louge.cpp (serial) and fix_hardsphere_louge_parallel.cpp.
------------------------------------------------------------------------- */

#include "fix_hardsphere_louge.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"

using namespace LAMMPS_NS;
namespace col = lecosim::collision;

/* ----------------------------------------------------------------------
   per-atom history (lecosim::collision::HistoryField), as fix couple/gas keeps its forces
------------------------------------------------------------------------- */

void FixHardsphereLouge::grow_arrays(int nmax)
{
  memory->grow(history, nmax, col::kHistoryValues, "hardsphere/louge:history");
}

void FixHardsphereLouge::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < col::kHistoryValues; k++) history[j][k] = history[i][k];
}

/* a new atom: no bounding sphere yet (NaN centre), no collision yet (-inf), awake */
void FixHardsphereLouge::set_arrays(int i)
{
  for (int k = 0; k < 3; k++) history[i][col::kHistoryCentre + k] = NAN;
  history[i][col::kHistoryLastCollision] = -INFINITY;
  history[i][col::kHistoryAsleep] = 0.0;
  for (int k = 0; k < 3; k++) history[i][col::kHistorySleepKick + k] = 0.0;
  history[i][col::kHistorySupport] = -1.0;
}

int FixHardsphereLouge::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < col::kHistoryValues; k++) buf[k] = history[i][k];
  return col::kHistoryValues;
}

int FixHardsphereLouge::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < col::kHistoryValues; k++) history[nlocal][k] = buf[k];
  return col::kHistoryValues;
}

/* restart file: per atom, the count of values (LAMMPS' convention) and the history */
int FixHardsphereLouge::pack_restart(int i, double *buf)
{
  buf[0] = col::kHistoryValues + 1;
  for (int k = 0; k < col::kHistoryValues; k++) buf[1 + k] = history[i][k];
  return col::kHistoryValues + 1;
}

void FixHardsphereLouge::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  // skip the values of the fixes stored before this one
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int count = static_cast<int>(extra[nlocal][m]) - 1;
  m++;
  if (count != col::kHistoryValues) {
    // a restart file of another version of the fix: start this atom afresh
    set_arrays(nlocal);
    return;
  }
  for (int k = 0; k < col::kHistoryValues; k++) history[nlocal][k] = extra[nlocal][m++];
}

int FixHardsphereLouge::size_restart(int)
{
  return col::kHistoryValues + 1;
}

int FixHardsphereLouge::maxsize_restart()
{
  return col::kHistoryValues + 1;
}

/* ----------------------------------------------------------------------
   global restart data: a version, the neighbour-list row width (GlobalHistory), the cumulative
   outputs and the clock's anchor (time, step, dt)
------------------------------------------------------------------------- */

namespace {
constexpr double kRestartVersion = 1.0;
constexpr int kRestartValues = 10;
}

void FixHardsphereLouge::write_restart(FILE *fp)
{
  if (engine) global = engine->global_history();
  const double list[kRestartValues] = {kRestartVersion, static_cast<double>(global.neighbour_row_width),
                                       totals.collisions, totals.cap_hits, totals.escapes, totals.capped,
                                       totals.resting, clock.time, static_cast<double>(clock.step), clock.dt};
  if (comm->me == 0) {
    int size = kRestartValues * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), kRestartValues, fp);
  }
}

void FixHardsphereLouge::restart(char *buf)
{
  const double *list = reinterpret_cast<const double *>(buf);
  if (list[0] != kRestartVersion) {
    error->warning(FLERR, "Fix hardsphere/louge: the restart file's global data are of another version: "
                          "the run continues without them (cumulative outputs from 0)");
    return;
  }
  global.neighbour_row_width = static_cast<int>(list[1]);
  totals.collisions = list[2];
  totals.cap_hits = list[3];
  totals.escapes = list[4];
  totals.capped = list[5];
  totals.resting = list[6];
  clock.time = list[7];
  clock.step = static_cast<bigint>(list[8]);
  clock.dt = list[9];
}
