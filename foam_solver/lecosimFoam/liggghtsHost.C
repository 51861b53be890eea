/*---------------------------------------------------------------------------*\
  lecosim - see liggghtsHost.H
\*---------------------------------------------------------------------------*/

#include "liggghtsHost.H"

#include <cmath>
#include <exception>

#include "liggghts_session.h"


bool Foam::liggghtsHost::runsOnRank(const label rank, const bool everyRank)
{
    return everyRank || rank == UPstream::masterNo();
}


Foam::liggghtsHost::liggghtsHost
(
    const Time& runTime,
    const fileName& script,
    const bool everyRank,
    const std::vector<double>& slabCutsY
)
:
    runTime_(runTime),
    script_(script),
    mpi_(new lecosim::MpiOwner()),
    comm_(MPI_COMM_NULL),
    session_(),
    dimension_(0)
{
    const bool here = runsOnRank(Pstream::myProcNo(), everyRank);

    // Collectively, before any rank can stop on an error
    MPI_Comm_split(MPI_COMM_WORLD, here ? 0 : MPI_UNDEFINED, Pstream::myProcNo(), &comm_);

    label hostRanks = here ? 1 : 0;
    reduce(hostRanks, sumOp<label>());
    if (Pstream::parRun() && hostRanks < Pstream::nProcs())
    {
        // LIGGGHTS' VTK dumps would set VTK's MPI controller up over MPI_COMM_WORLD from the
        // LIGGGHTS ranks alone; do it on every rank now
        lecosim::LiggghtsSession::initialiseVtkOnAllRanks();
    }

    if (here)
    {
        lecosim::LiggghtsSessionOptions options;
        options.inputScript = script;
        options.logFile = runTime.globalPath()/"log.liggghts";
        options.slabCutsY = slabCutsY;
        // on several ranks LIGGGHTS' screen into the log: its log file is the first process's
        // alone, and the other processes' warnings and errors (Error::one) go to their screen only
        options.echoScreen = !slabCutsY.empty();
        const fileName restartPath = restartFile();
        const bool restart = runTime.value() > 0 && isFile(restartPath);
        options.variables = {{"restart", restart ? "1" : "0"},
                             {"restartFile", restart ? restartPath : fileName("none")}};
        if (restart)
        {
            Info<< "Particles continue from " << restartPath << nl;
        }
        else if (runTime.value() > 0)
        {
            WarningInFunction
                << "the run starts at t = " << runTime.value() << " s but "
                << restartPath << " does not exist: LIGGGHTS starts from its script's"
                << " initial particles" << nl << endl;
        }
        try
        {
            session_.reset(new lecosim::LiggghtsSession(options, comm_));
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
        dimension_ = session_->dimension();
    }

    // Every rank learns the dimension (the mesh checks and the grid need it)
    label dimension = dimension_;
    Pstream::scatter(dimension);
    dimension_ = int(dimension);
}


Foam::liggghtsHost::~liggghtsHost()
{
    session_.reset();
    if (comm_ != MPI_COMM_NULL)
    {
        MPI_Comm_free(&comm_);
    }
    mpi_.reset();
}


Foam::fileName Foam::liggghtsHost::restartFile() const
{
    return runTime_.globalPath()/runTime_.timeName()/"liggghts.restart";
}


Foam::label Foam::liggghtsHost::particleStepsPerGasStep() const
{
    if (!runsHere())
    {
        return 0;
    }
    const scalar ratio = runTime_.deltaTValue()/session_->timestep();
    const label steps = label(std::lround(ratio));
    if (steps < 1 || mag(ratio - steps) > 1e-6*ratio)
    {
        FatalErrorInFunction
            << "the gas time step (deltaT " << runTime_.deltaTValue()
            << " s in system/controlDict) must be a whole multiple of the"
            << " LIGGGHTS timestep (" << session_->timestep() << " s in "
            << script_ << "); the ratio is " << ratio
            << exit(FatalError);
    }
    return steps;
}


void Foam::liggghtsHost::writeRestart()
{
    // The case's <time> (a parallel run writes the gas fields to processor<N>/<time>;
    // reconstructPar adds them beside it)
    // (LIGGGHTS' write_restart is collective over its ranks; its rank 0, the master, writes)
    if (runsHere())
    {
        if (Pstream::master())
        {
            mkDir(restartFile().path());
        }
        session_->writeRestart(restartFile());
    }
}
