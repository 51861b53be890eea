/* ----------------------------------------------------------------------
   lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

   fix couple/gas: the LIGGGHTS end of the gas coupling. Holds, per atom, the
   force of the gas computed by lecosim's coupler (drag and pressure gradient,
   eq. 1 of van Wachem et al. 2001) and adds it to the atom every step until
   the coupler sets the next one. Written by lecosim::LiggghtsSession; the
   script only declares it:

     fix ID group-ID couple/gas

   See docs/fix_couple_gas.md.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(couple/gas,FixCoupleGas)

#else

#ifndef LMP_FIX_COUPLE_GAS_H
#define LMP_FIX_COUPLE_GAS_H

#include "fix.h"

namespace LAMMPS_NS {

class FixCoupleGas : public Fix {
 public:
  FixCoupleGas(class LAMMPS *, int, char **);
  ~FixCoupleGas();
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
  double compute_vector(int);
  double memory_usage();

  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  // The gas force goes into the restart file: LIGGGHTS' forces at a restart then hold it as in
  // the uninterrupted run, and set_gas_force corrects them by the same amount (bit-exact restart)
  int pack_restart(int, double *);
  void unpack_restart(int, int);
  int size_restart(int);
  int maxsize_restart();

  // The coupler's side: sets the force of the gas on each local atom [N] (3 per atom, local atom
  // order), the force on a SPHERE of the atom's radius, in dimension 2 too. Also corrects the
  // forces LIGGGHTS holds from the last step, so that the next step's first half-kick already
  // sees the new gas force.
  void set_gas_force(const double *force);
  const double *gas_force(int i) const { return gasforce[i]; }  // atom i: 3 values [N]

 private:
  // per atom: [0..2] the gas force on the sphere [N] (thermo, restart files), [3..5] the force
  // added to LIGGGHTS' f, scaled to the atom's rmass (mass_scale), kept so that a step adds it
  // without recomputing the scale
  double **gasforce;
  double total[3];   // total gas force added in the last step [N], for thermo output
  double mass_scale(int i) const;
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix couple/gas command: ...
The fix takes no arguments beyond the group: fix ID group-ID couple/gas.

E: Fix couple/gas requires atom_style granular (per-atom radius, density and rmass)
Use atom_style granular (or sphere).

E: Only one fix couple/gas is allowed
There is one gas, so one coupling fix.
*/
