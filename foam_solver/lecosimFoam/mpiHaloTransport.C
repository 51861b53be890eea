/*---------------------------------------------------------------------------*\
  lecosim - see mpiHaloTransport.H
\*---------------------------------------------------------------------------*/

#include "mpiHaloTransport.H"

#include "error.H"

#include <string>


Foam::mpiHaloTransport::mpiHaloTransport(MPI_Comm comm, const bool below, const bool above)
:
    comm_(MPI_COMM_NULL),
    neighbour_{{MPI_PROC_NULL, MPI_PROC_NULL}}
{
    MPI_Comm_dup(comm, &comm_);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(comm_, &rank);
    MPI_Comm_size(comm_, &ranks);
    if (below) neighbour_[0] = rank - 1;
    if (above) neighbour_[1] = rank + 1;
    if ((below && rank == 0) || (above && rank + 1 >= ranks))
    {
        FatalErrorInFunction
            << "rank " << rank << " of " << ranks << " has no neighbour "
            << (below && rank == 0 ? "below" : "above") << " for its halo"
            << exit(FatalError);
    }
}


Foam::mpiHaloTransport::~mpiHaloTransport()
{
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (comm_ != MPI_COMM_NULL && !finalised)
    {
        MPI_Comm_free(&comm_);
    }
}


void Foam::mpiHaloTransport::exchange
(
    const lecosim::coupler::HaloMessages& send,
    lecosim::coupler::HaloMessages& receive
)
{
    // Upwards first (to the rank above, from the rank below), then downwards: every rank
    // takes part in both, so no rank waits on one that is in the other
    const int tag[2] = {1801, 1802};
    for (int side : {1, 0})
    {
        const int to = neighbour_[side], from = neighbour_[1 - side];
        const auto& out = send.side[side];
        auto& in = receive.side[1 - side];
        const int rc = MPI_Sendrecv
        (
            out.data(), to == MPI_PROC_NULL ? 0 : int(out.size()), MPI_DOUBLE, to, tag[side],
            in.data(), from == MPI_PROC_NULL ? 0 : int(in.size()), MPI_DOUBLE, from, tag[side],
            comm_, MPI_STATUS_IGNORE
        );
        if (rc != MPI_SUCCESS)
        {
            FatalErrorInFunction
                << "MPI_Sendrecv of the coupling's halo failed (code " << rc << ")"
                << exit(FatalError);
        }
    }
}
