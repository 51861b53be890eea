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
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  total[0] = total[1] = total[2] = 0.0;

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  for (int i = 0; i < atom->nmax; i++) gasforce[i][0] = gasforce[i][1] = gasforce[i][2] = 0.0;
}

FixCoupleGas::~FixCoupleGas()
{
  atom->delete_callback(id, 0);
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

void FixCoupleGas::set_gas_force(const double *force)
{
  double **f = atom->f;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const bool in_group = (mask[i] & groupbit) != 0;
    const double scale = in_group ? mass_scale(i) : 0.0;
    for (int k = 0; k < 3; k++) {
      f[i][k] += scale * (force[3 * i + k] - gasforce[i][k]);
      gasforce[i][k] = in_group ? force[3 * i + k] : 0.0;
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
    const double scale = mass_scale(i);
    for (int k = 0; k < 3; k++) {
      f[i][k] += scale * gasforce[i][k];
      sum[k] += gasforce[i][k];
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
  return atom->nmax * 3 * sizeof(double);
}

void FixCoupleGas::grow_arrays(int nmax)
{
  memory->grow(gasforce, nmax, 3, "couple/gas:gasforce");
}

void FixCoupleGas::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < 3; k++) gasforce[j][k] = gasforce[i][k];
}

void FixCoupleGas::set_arrays(int i)
{
  gasforce[i][0] = gasforce[i][1] = gasforce[i][2] = 0.0;
}

int FixCoupleGas::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < 3; k++) buf[k] = gasforce[i][k];
  return 3;
}

int FixCoupleGas::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < 3; k++) gasforce[nlocal][k] = buf[k];
  return 3;
}
