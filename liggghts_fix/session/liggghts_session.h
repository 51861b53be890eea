// lecosim - a LIGGGHTS instance run by another program (the gas solver), one coupling interval
// at a time. Hides LIGGGHTS' headers from the caller: the OpenFOAM solver includes this file only.
#pragma once

#include <mpi.h>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lecosim/coupler/exchange.hpp"

namespace lecosim {

// Who owns MPI, in one place: OpenFOAM's Pstream initialises and finalises MPI in a parallel run
// (-parallel). In a serial run it does not start MPI, and LIGGGHTS needs it, so the first
// MpiOwner initialises it and finalises it when it is destroyed.
class MpiOwner {
 public:
  MpiOwner();
  ~MpiOwner();
  MpiOwner(const MpiOwner &) = delete;
  MpiOwner &operator=(const MpiOwner &) = delete;

 private:
  bool initialisedHere_ = false;
};

struct LiggghtsSessionOptions {
  std::string inputScript;               // LIGGGHTS input script, read at construction
  std::string logFile = "log.liggghts";  // LIGGGHTS' -log
  bool echoScreen = false;               // LIGGGHTS' screen output to stdout (else only to logFile)
  std::string couplingFixStyle = "couple/gas";
  // Index-style variables defined before the script is read (LIGGGHTS' -var name value).
  std::vector<std::pair<std::string, std::string>> variables;
  // LIGGGHTS' subdomains as slabs along y, cut at these heights [m] (ascending, inside the box,
  // one fewer than the ranks of comm): "processors 1 N 1" before the script, and after it the
  // cuts moved there and the atoms migrated (LIGGGHTS 3.8 has no balance command), so that each
  // rank's particles are those of its gas cells. Empty: LIGGGHTS' own decomposition.
  std::vector<double> slabCutsY;
};

class LiggghtsSession {
 public:
  // Starts LIGGGHTS on comm, registers lecosim's styles, reads the input script (which sets up
  // the particles but runs nothing that needs the gas) and finds its fix couple/gas.
  // Throws std::runtime_error naming the script when it has no fix couple/gas.
  LiggghtsSession(const LiggghtsSessionOptions &options, MPI_Comm comm);
  ~LiggghtsSession();
  LiggghtsSession(const LiggghtsSession &) = delete;
  LiggghtsSession &operator=(const LiggghtsSession &) = delete;

  // Executes one LIGGGHTS input line.
  void command(const std::string &line);
  // Advances the particles by `steps` LIGGGHTS steps with the gas forces last set.
  void run(long steps);
  // Writes a LIGGGHTS restart file (positions, velocities, spins, contact histories).
  void writeRestart(const std::string &path);

  double timestep() const;       // LIGGGHTS' dt [s]
  long stepCount() const;        // LIGGGHTS' current step
  int dimension() const;         // 2 or 3
  std::array<double, 3> boxLower() const;
  std::array<double, 3> boxUpper() const;
  std::array<bool, 3> periodic() const;
  // This rank's subdomain (LIGGGHTS' sublo, subhi): the particles it owns, once migrated.
  std::array<double, 3> subdomainLower() const;
  std::array<double, 3> subdomainUpper() const;

  std::size_t particleCount() const;  // local particles (this rank's)
  // Positions, velocities, radii and densities of the local particles in the order of their
  // atom IDs (copied: LIGGGHTS' own storage order changes with its atom sort and read_restart,
  // and the coupler's sums over particles must not, or a continued run would differ from an
  // uninterrupted one). Valid until the next particles(), run() or command().
  coupler::ParticlesView particles();
  // Sets the force of the gas on each local particle [N] (3 per particle, the force on the
  // sphere, in the order of particles(): by atom ID); fix couple/gas adds it in every step of
  // the next run(), its first half-kick included.
  void setGasForce(const double *force);

  // Translational and rotational kinetic energy of the spheres [J] (Fig. 4 of the paper).
  std::array<double, 2> kineticEnergies() const;

  // Collective over MPI_COMM_WORLD, on every rank, before a session on a part of the ranks
  // starts. LIGGGHTS 3.8's VTK dumps (dump custom/vtk) set up VTK's global MPI controller
  // when the script defines the first of them, and VTK does that with a collective over
  // MPI_COMM_WORLD (MPI_Comm_dup), whatever communicator LIGGGHTS runs on: a session on the
  // master alone would wait there for ranks that never join. This sets the controller up on
  // every rank at once, through a throwaway LIGGGHTS on MPI_COMM_SELF that defines one VTK
  // dump (writing nothing); the session's dumps then find it and do no collective.
  static void initialiseVtkOnAllRanks();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lecosim
