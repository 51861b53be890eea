/* ----------------------------------------------------------------------
   lecosim-liggghts: a drop-in replacement for /usr/bin/liggghts that also knows lecosim's
   styles. Same command line (-in, -log, -var, -echo, ...), same output; the only difference
   is the extra entries in the fix style table.
------------------------------------------------------------------------- */
#include <mpi.h>

#include "input.h"
#include "lammps.h"
#include "lecosim_styles.h"

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  auto *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  lecosim::registerStyles(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
