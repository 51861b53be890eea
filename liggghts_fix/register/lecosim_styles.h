/* ----------------------------------------------------------------------
   lecosim - Lagrangian-Eulerian co-simulation of fluidized beds
   Registration of lecosim's LIGGGHTS styles into a running LIGGGHTS instance.
------------------------------------------------------------------------- */
#ifndef LECOSIM_LIGGGHTS_STYLES_H
#define LECOSIM_LIGGGHTS_STYLES_H

#include <string>
#include <vector>

namespace LAMMPS_NS { class LAMMPS; }

namespace lecosim {

// Adds every fix style of liggghts_fix/styles to lmp's style table, so that input scripts read
// afterwards can use them exactly like built-in styles. Call it after constructing the LAMMPS
// instance and before reading any input. Returns the names registered.
std::vector<std::string> registerStyles(LAMMPS_NS::LAMMPS *lmp);

// True if lmp's style table knows the fix style `name` (built-in or registered).
bool hasFixStyle(LAMMPS_NS::LAMMPS *lmp, const std::string &name);

}  // namespace lecosim

#endif
