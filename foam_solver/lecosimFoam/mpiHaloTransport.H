/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::mpiHaloTransport

Description
    lecosim::coupler::HaloTransport over MPI point-to-point: each rank's slab
    of rows talks to the rank below (side 0) and the rank above (side 1) only,
    with one MPI_Sendrecv per side with a neighbour (MPI_PROC_NULL at the
    column's bottom and top). Its own communicator (a duplicate of the one
    given), so that its messages never meet OpenFOAM's or LIGGGHTS'.

    No per-particle data: BlockExchange sends the halo rows' per-cell sums and
    gas fields (docs/coupler.md section 15).

SourceFiles
    mpiHaloTransport.C

\*---------------------------------------------------------------------------*/

#ifndef mpiHaloTransport_H
#define mpiHaloTransport_H

#include <mpi.h>

#include <array>

#include "lecosim/coupler/block_exchange.hpp"

namespace Foam
{

class mpiHaloTransport
:
    public lecosim::coupler::HaloTransport
{
    MPI_Comm comm_;

    //- The ranks below and above (MPI_PROC_NULL where there is none)
    std::array<int, 2> neighbour_;

public:

    //- Collective over comm: the slabs rise with the rank of comm; `below` and `above`
    //  say whether this rank has a neighbour on that side
    mpiHaloTransport(MPI_Comm comm, bool below, bool above);

    ~mpiHaloTransport();

    mpiHaloTransport(const mpiHaloTransport&) = delete;
    mpiHaloTransport& operator=(const mpiHaloTransport&) = delete;

    //- Sends send.side[s] to the neighbour on side s and receives its message into
    //  receive.side[s] (sized by the caller), both sides, then returns
    virtual void exchange
    (
        const lecosim::coupler::HaloMessages& send,
        lecosim::coupler::HaloMessages& receive
    );
};

} // End namespace Foam

#endif
