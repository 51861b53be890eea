/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::distributedExchange

Description
    The coupler's exchange where the particles are, and its fields to and from
    this rank's cells (couplingProperties particleDecomposition):
      whole grid  serial, or master in a parallel run: one
                  lecosim::coupler::Exchange on the whole uniform grid on the
                  master; the ranks' gas fields gathered to it in grid order and
                  the results scattered back (uniformGridMap)
      slabs       a parallel run with LIGGGHTS on every rank: a
                  lecosim::coupler::BlockExchange on this rank's slab of rows,
                  its halo messages to the neighbouring slabs only
                  (mpiHaloTransport); the fields reordered to and from the slab's
                  own cells without a message
    Every call is collective; ranks without particles pass none.

SourceFiles
    distributedExchange.C

\*---------------------------------------------------------------------------*/

#ifndef distributedExchange_H
#define distributedExchange_H

#include "fvCFD.H"
#include "uniformGridMap.H"

#include <memory>
#include <vector>

#include "lecosim/coupler/block_exchange.hpp"
#include "lecosim/coupler/exchange.hpp"

namespace Foam
{

class mpiHaloTransport;

class distributedExchange
{
    //- This rank's cells in the whole grid
    uniformGridMap gridMap_;

    //- On the whole grid (serial or master, on the master; null elsewhere)
    std::unique_ptr<lecosim::coupler::Exchange> exchange_;

    //- On this rank's slab (slabs), and its messages
    std::unique_ptr<lecosim::coupler::BlockExchange> blockExchange_;
    std::unique_ptr<mpiHaloTransport> transport_;

    //- The gas fields of the whole grid or of the slab, 3 per cell
    std::vector<double> velocity_, pressureGradient_, stressDivergence_;

    //- A field of this rank's cells in the exchange's order (gathered to the master, or
    //  the slab's own order)
    template<class Type>
    void collect(const UList<Type>& local, std::vector<double>& values) const;

    //- One field of the exchange's results into this rank's cells
    template<class Type>
    void distribute(const std::vector<double>& result, UList<Type>& local) const;

    //- A field of the exchange that runs here: `wholeGrid` of the Exchange, `slab` of the
    //  BlockExchange; empty where none runs (the master's field, as the other ranks see it)
    const std::vector<double>& activeField
    (
        const std::vector<double>& (lecosim::coupler::Exchange::*wholeGrid)() const,
        const std::vector<double>& (lecosim::coupler::BlockExchange::*slab)() const
    ) const;

public:

    //- Collective. slabs: a BlockExchange on every rank; else an Exchange on the rank
    //  that runs the particles (`here`). FatalIOError (naming `dict`) when the coupler
    //  refuses the configuration
    distributedExchange
    (
        const fvMesh& mesh,
        int dimension,
        const lecosim::coupler::ExchangeConfig& config,
        bool slabs,
        bool here,
        const dictionary& dict
    );

    ~distributedExchange();

    const uniformGridMap& gridMap() const { return gridMap_; }

    //- Collective. The gas fraction of `particles` (null where none run) into this
    //  rank's cells
    void computeGasFraction
    (
        const lecosim::coupler::ParticlesView* particles,
        scalarField& gasFraction
    );

    //- Collective. The forces on `particles` from the gas fields of this rank's cells
    //  (pressureGradient, stressDivergence: null when the force is off) and the momentum
    //  source of eq. 22 into them; returns the forces (3 per particle, their order), null
    //  where no particles run
    const double* computeForces
    (
        const lecosim::coupler::ParticlesView* particles,
        const vectorField& velocity,
        const vectorField* pressureGradient,
        const vectorField* stressDivergence,
        scalarField& implicitCoefficient,
        vectorField& explicitSource
    );

    //- Cells of this rank's exchange whose gas fraction was clamped (not reduced)
    label clampedCells() const;

    //- slabs: this rank's rows, and the halo messages and doubles of the last gas step
    void printHalo(Ostream& os) const;
};

} // End namespace Foam

#endif
