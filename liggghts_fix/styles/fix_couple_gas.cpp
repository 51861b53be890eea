/* ----------------------------------------------------------------------
   lecosim - fix couple/gas, see fix_couple_gas.h and docs/fix_couple_gas.md
------------------------------------------------------------------------- */

#include "fix_couple_gas.h"

#include "lecosim/coupler/geometry.hpp"

#include <cmath>
#include <cstring>

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixCoupleGas::FixCoupleGas(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), gasforce(NULL)
{
  if (narg != 3)
    error->all(FLERR, "Illegal fix couple/gas command: it takes no arguments after the group "
                      "(usage: fix ID group-ID couple/gas)");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->density_flag)
    error->all(FLERR, "Fix couple/gas requires atom_style granular "
                      "(per-atom radius, density and rmass)");

  create_attribute = 1;  // atoms inserted later start with no gas force
  restart_peratom = 1;   // the gas force of each atom is saved in restart files
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  total[0] = total[1] = total[2] = 0.0;

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  // zero here; after a read_restart LIGGGHTS then sets each atom's saved force (unpack_restart)
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

FixCoupleGas::~FixCoupleGas()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(gasforce);
}

int FixCoupleGas::setmask()
{
  return POST_FORCE;
}

void FixCoupleGas::init()
{
  int count = 0;
  for (int i = 0; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, style) == 0) count++;
  if (count > 1) error->all(FLERR, "Only one fix couple/gas is allowed");
}

void FixCoupleGas::setup(int vflag)
{
  // the applied forces from the gas forces (after a read_restart these come from the file)
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const double scale = (atom->mask[i] & groupbit) ? mass_scale(i) : 0.0;
    for (int k = 0; k < 3; k++) gasforce[i][3 + k] = scale * gasforce[i][k];
  }
  post_force(vflag);
}

/* The coupler gives the force on a sphere. LIGGGHTS' integrators accelerate an atom by
   f/rmass, and in dimension 2 rmass may be the mass of a disk per unit depth (set density,
   particle templates). Scaling by rmass/m_sphere gives every integrator the sphere's
   acceleration F/m_sphere, whatever mass the script gave the atom. */
double FixCoupleGas::mass_scale(int i) const
{
  if (domain->dimension != 2) return 1.0;
  return atom->rmass[i] / (atom->density[i] * lecosim::coupler::sphereVolume(2.0 * atom->radius[i]));
}

/* set_gas_force adds the change of the gas force to LIGGGHTS' forces, f += new - old, which
   rounds differently from f = f_rest + new. The old force must therefore be the one these forces
   hold: after a read_restart it is the saved one (pack_restart/unpack_restart), which setup's
   post_force adds, so that a continued run holds the uninterrupted run's forces to the bit. */
void FixCoupleGas::set_gas_force(const double *force)
{
  double **f = atom->f;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const bool in_group = (mask[i] & groupbit) != 0;
    const double scale = in_group ? mass_scale(i) : 0.0;
    double *held = gasforce[i];
    for (int k = 0; k < 3; k++) {
      const double applied = scale * force[3 * i + k];
      f[i][k] += applied - held[3 + k];
      held[k] = in_group ? force[3 * i + k] : 0.0;
      held[3 + k] = applied;
    }
  }
}

void FixCoupleGas::post_force(int)
{
  double **f = atom->f;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  double sum[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *held = gasforce[i];
    for (int k = 0; k < 3; k++) {
      f[i][k] += held[3 + k];
      sum[k] += held[k];
    }
  }
  MPI_Allreduce(sum, total, 3, MPI_DOUBLE, MPI_SUM, world);
}

/* thermo: f_ID[1..3], total force of the gas on the particles [N] */
double FixCoupleGas::compute_vector(int n)
{
  return total[n];
}

double FixCoupleGas::memory_usage()
{
  return atom->nmax * 6 * sizeof(double);
}

void FixCoupleGas::grow_arrays(int nmax)
{
  memory->grow(gasforce, nmax, 6, "couple/gas:gasforce");
}

void FixCoupleGas::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < 6; k++) gasforce[j][k] = gasforce[i][k];
}

void FixCoupleGas::set_arrays(int i)
{
  for (int k = 0; k < 6; k++) gasforce[i][k] = 0.0;
}

int FixCoupleGas::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < 6; k++) buf[k] = gasforce[i][k];
  return 6;
}

int FixCoupleGas::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < 6; k++) gasforce[nlocal][k] = buf[k];
  return 6;
}

/* restart file: per atom, the count of values (LAMMPS' convention) and the gas force [N] */
int FixCoupleGas::pack_restart(int i, double *buf)
{
  buf[0] = 4;
  for (int k = 0; k < 3; k++) buf[1 + k] = gasforce[i][k];
  return 4;
}

void FixCoupleGas::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  // skip the values of the fixes stored before this one
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < 3; k++) gasforce[nlocal][k] = extra[nlocal][m++];
}

int FixCoupleGas::size_restart(int)
{
  return 4;
}

int FixCoupleGas::maxsize_restart()
{
  return 4;
}
