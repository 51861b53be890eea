/*---------------------------------------------------------------------------*\
  lecosim - see distributedExchange.H
\*---------------------------------------------------------------------------*/

#include "distributedExchange.H"
#include "mpiHaloTransport.H"

#include <exception>


Foam::distributedExchange::distributedExchange
(
    const fvMesh& mesh,
    const int dimension,
    const lecosim::coupler::ExchangeConfig& config,
    const bool slabs,
    const bool here,
    const dictionary& dict
)
:
    gridMap_(mesh, dimension),
    exchange_(),
    blockExchange_(),
    transport_()
{
    try
    {
        if (slabs)
        {
            blockExchange_.reset
            (
                new lecosim::coupler::BlockExchange
                (
                    gridMap_.grid(), gridMap_.rowBlock(), config
                )
            );
        }
        else if (here)
        {
            exchange_.reset(new lecosim::coupler::Exchange(gridMap_.grid(), config));
        }
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict)
            << "the coupler refused this case: " << e.what() << exit(FatalIOError);
    }
    if (blockExchange_)
    {
        transport_.reset
        (
            new mpiHaloTransport
            (
                MPI_COMM_WORLD, blockExchange_->hasNeighbour(0), blockExchange_->hasNeighbour(1)
            )
        );
    }
}


Foam::distributedExchange::~distributedExchange()
{}


template<class Type>
void Foam::distributedExchange::collect
(
    const UList<Type>& local,
    std::vector<double>& values
) const
{
    if (blockExchange_)
    {
        gridMap_.toBlock(local, values);  // this rank's own cells: no message
    }
    else
    {
        gridMap_.gather(local, values);  // to the master (serial: a reordering)
    }
}


template<class Type>
void Foam::distributedExchange::distribute
(
    const std::vector<double>& result,
    UList<Type>& local
) const
{
    if (blockExchange_)
    {
        gridMap_.fromBlock(result, local);
    }
    else
    {
        gridMap_.scatter(result, local);  // from the master
    }
}


void Foam::distributedExchange::computeGasFraction
(
    const lecosim::coupler::ParticlesView* particles,
    scalarField& gasFraction
)
{
    try
    {
        if (exchange_)
        {
            exchange_->computeGasFraction(*particles);
        }
        if (blockExchange_)
        {
            blockExchange_->computeGasFraction(*particles, *transport_);
        }
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    distribute
    (
        activeField
        (
            &lecosim::coupler::Exchange::gasFraction,
            &lecosim::coupler::BlockExchange::gasFraction
        ),
        gasFraction
    );
}


const double* Foam::distributedExchange::computeForces
(
    const lecosim::coupler::ParticlesView* particles,
    const vectorField& velocity,
    const vectorField* pressureGradient,
    const vectorField* stressDivergence,
    scalarField& implicitCoefficient,
    vectorField& explicitSource
)
{
    collect(velocity, velocity_);
    if (pressureGradient) collect(*pressureGradient, pressureGradient_);
    if (stressDivergence) collect(*stressDivergence, stressDivergence_);

    const double* force = nullptr;
    if (exchange_ || blockExchange_)
    {
        lecosim::coupler::GasFieldsView gas;
        gas.velocity = {velocity_.data(), velocity_.size()};
        if (pressureGradient)
        {
            gas.pressureGradient = {pressureGradient_.data(), pressureGradient_.size()};
        }
        if (stressDivergence)
        {
            gas.stressDivergence = {stressDivergence_.data(), stressDivergence_.size()};
        }
        try
        {
            if (exchange_)
            {
                exchange_->computeForces(*particles, gas);
                force = exchange_->particleForce().data();
            }
            else
            {
                blockExchange_->computeForces(*particles, gas, *transport_);
                force = blockExchange_->particleForce().data();
            }
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
    }

    distribute
    (
        activeField
        (
            &lecosim::coupler::Exchange::implicitCoefficient,
            &lecosim::coupler::BlockExchange::implicitCoefficient
        ),
        implicitCoefficient
    );
    distribute
    (
        activeField
        (
            &lecosim::coupler::Exchange::explicitSource,
            &lecosim::coupler::BlockExchange::explicitSource
        ),
        explicitSource
    );
    return force;
}


const std::vector<double>& Foam::distributedExchange::activeField
(
    const std::vector<double>& (lecosim::coupler::Exchange::*wholeGrid)() const,
    const std::vector<double>& (lecosim::coupler::BlockExchange::*slab)() const
) const
{
    static const std::vector<double> none;  // what the other ranks pass as the master's field
    if (exchange_) return ((*exchange_).*wholeGrid)();
    if (blockExchange_) return ((*blockExchange_).*slab)();
    return none;
}


Foam::label Foam::distributedExchange::clampedCells() const
{
    return
        exchange_ ? label(exchange_->clampedCellCount())
      : blockExchange_ ? label(blockExchange_->clampedCellCount()) : 0;
}


void Foam::distributedExchange::printHalo(Ostream& os) const
{
    if (blockExchange_)
    {
        const auto& b = blockExchange_->block();
        os  << "Halo of the coupling of rows [" << b.firstRow << ", "
            << b.firstRow + b.rows << "), last gas step: " << blockExchange_->messagesSent()
            << " messages, " << blockExchange_->doublesSent() << " doubles sent" << endl;
    }
}
