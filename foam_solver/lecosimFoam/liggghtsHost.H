/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::liggghtsHost

Description
    LIGGGHTS in the solver's process: who owns MPI, the communicator LIGGGHTS
    runs on, VTK's MPI set-up, the session (lecosim::LiggghtsSession) and the
    names of its restart files. Nothing of the gas or the exchange.

    Ranks: today LIGGGHTS runs on the master alone (the hard-sphere fix is
    serial), on a communicator split off MPI_COMM_WORLD that holds the master
    only; the other ranks hold no session (runsHere() false). The one decision
    is liggghtsHost::runsOnRank(); issue 18 (particles on every rank) makes it
    true on every rank, so that the split gives LIGGGHTS the solver's whole
    communicator, and drops the VTK set-up on the other ranks (they then run
    LIGGGHTS' own collectives). What else that needs is the exchange's, not
    this class's: particleCoupling then couples each rank's particles with its
    own cells instead of gathering the grid to the master.

    Serial runs: OpenFOAM does not start MPI, lecosim::MpiOwner does (and
    finalises it after LIGGGHTS is gone). Parallel runs: Pstream owns
    MPI_COMM_WORLD.

    Restart: at a write time the particles go to <case>/<time>/liggghts.restart
    (the case's <time>, not processor<N>/<time>). A run that starts from a time
    with that file defines the LIGGGHTS variables restart = 1 and
    restartFile = <that file> (otherwise restart = 0 and restartFile = none),
    so that a script can say
        if "${restart} == 1" then "read_restart ${restartFile}" else "read_data bed.data"

SourceFiles
    liggghtsHost.C

\*---------------------------------------------------------------------------*/

#ifndef liggghtsHost_H
#define liggghtsHost_H

#include "fvCFD.H"

#include <mpi.h>

#include <memory>

namespace lecosim
{
    class MpiOwner;
    class LiggghtsSession;
}

namespace Foam
{

class liggghtsHost
{
    const Time& runTime_;

    //- The LIGGGHTS input script (for messages)
    const fileName script_;

    std::unique_ptr<lecosim::MpiOwner> mpi_;

    //- LIGGGHTS' communicator on the ranks that run it, MPI_COMM_NULL elsewhere
    MPI_Comm comm_;

    //- The session on the ranks that run LIGGGHTS, null elsewhere
    std::unique_ptr<lecosim::LiggghtsSession> session_;

    //- The particles' dimension (2 or 3), on every rank
    int dimension_;

    //- <case>/<time>/liggghts.restart of the current time
    fileName restartFile() const;

public:

    //- Whether LIGGGHTS runs on this rank (today: the master alone)
    static bool runsOnRank(label rank);

    //- Collective over MPI_COMM_WORLD: starts MPI if nobody has, splits LIGGGHTS'
    //  communicator off, sets VTK's MPI up on every rank, and on the ranks that
    //  run LIGGGHTS starts it on `script` (with the restart variables of the
    //  current time)
    liggghtsHost(const Time& runTime, const fileName& script);

    //- LIGGGHTS before its communicator, both before MPI
    ~liggghtsHost();

    //- Whether this rank holds a session
    bool runsHere() const { return bool(session_); }

    //- The session (only where runsHere())
    lecosim::LiggghtsSession& session() { return *session_; }
    const lecosim::LiggghtsSession& session() const { return *session_; }

    //- The particles' dimension, 2 or 3, on every rank
    int dimension() const { return dimension_; }

    //- LIGGGHTS steps per gas step, where runsHere(): FatalError unless the gas
    //  step (deltaT) is a whole multiple of LIGGGHTS' timestep
    label particleStepsPerGasStep() const;

    //- At a write time: the particles to <case>/<time>/liggghts.restart
    void writeRestart();
};

} // End namespace Foam

#endif
