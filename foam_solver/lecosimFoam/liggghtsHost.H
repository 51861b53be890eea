/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::liggghtsHost

Description
    LIGGGHTS in the solver's process: who owns MPI, the communicator LIGGGHTS
    runs on, VTK's MPI set-up, the session (lecosim::LiggghtsSession) and the
    names of its restart files. Nothing of the gas or the exchange.

    Ranks (couplingProperties particleDecomposition): with slabs, LIGGGHTS
    runs on every rank of the solver's communicator, its subdomains the gas's
    slabs of rows (LiggghtsSessionOptions::slabCutsY: the heights where the
    gas's slabs meet); with master, on the master alone, on a communicator
    split off MPI_COMM_WORLD that holds the master only (the other ranks hold
    no session, runsHere() false; VTK's MPI is set up on every rank so that
    LIGGGHTS' dumps do not wait for them). fix hardsphere/louge is serial and
    refuses more than one process: it needs master in a parallel run.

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
#include <vector>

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

    //- Whether LIGGGHTS runs on this rank: every rank with everyRank, else the master
    static bool runsOnRank(label rank, bool everyRank);

    //- Collective over MPI_COMM_WORLD: starts MPI if nobody has, splits LIGGGHTS'
    //  communicator off (every rank with everyRank, else the master), sets VTK's MPI up
    //  on every rank when LIGGGHTS runs on fewer, and on the ranks that run LIGGGHTS
    //  starts it on `script` (with the restart variables of the current time), its
    //  subdomains slabs cut at slabCutsY (one per rank but the first; empty: LIGGGHTS' own)
    liggghtsHost
    (
        const Time& runTime,
        const fileName& script,
        bool everyRank,
        const std::vector<double>& slabCutsY
    );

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
