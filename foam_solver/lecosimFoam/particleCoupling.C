/*---------------------------------------------------------------------------*\
  lecosim - see particleCoupling.H
\*---------------------------------------------------------------------------*/

#include "particleCoupling.H"
#include "couplingSettings.H"
#include "liggghtsHost.H"
#include "mpiHaloTransport.H"
#include "solverClocks.H"
#include "uniformGridMap.H"

#include <exception>

#include "liggghts_session.h"
#include "lecosim/coupler/block_exchange.hpp"
#include "lecosim/coupler/exchange.hpp"


Foam::particleCoupling::particleCoupling
(
    const fvMesh& mesh,
    const couplingSettings& settings,
    solverClocks& clocks
)
:
    particleSummary(mesh),
    mesh_(mesh),
    settings_(settings),
    clocks_(clocks),
    host_(),
    gridMap_(),
    exchange_(),
    blockExchange_(),
    transport_(),
    particleStepsPerGasStep_(0)
{
    Info<< settings.describe().c_str() << endl;
    if (!settings.particles())
    {
        Info<< "Particles: off (no constant/couplingProperties or particles off):"
            << " the gas alone" << nl << endl;
        return;
    }
    if (functionObject::postProcess)
    {
        Info<< "Particles: not started under -postProcess (function objects see"
            << " particle counts and energies 0)" << nl << endl;
        return;
    }

    const bool slabs = Pstream::parRun() && settings.particlesOnEveryRank();
    host_.reset
    (
        new liggghtsHost
        (
            mesh.time(), settings.liggghtsScript(), slabs,
            slabs ? slabCuts() : std::vector<double>()
        )
    );
    checkMeshDimension();
    gridMap_.reset(new uniformGridMap(mesh, host_->dimension()));

    try
    {
        if (slabs)
        {
            blockExchange_.reset
            (
                new lecosim::coupler::BlockExchange
                (
                    gridMap_->grid(), gridMap_->rowBlock(), settings.exchange()
                )
            );
        }
        else if (host_->runsHere())
        {
            exchange_.reset
            (
                new lecosim::coupler::Exchange(gridMap_->grid(), settings.exchange())
            );
        }
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(settings.dict())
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
    if (host_->runsHere())
    {
        checkBox();
        particleStepsPerGasStep_ = host_->particleStepsPerGasStep();
    }

    const auto& n = gridMap_->grid().cells();
    const label count = particleCount();
    Info<< "Particles: " << count << " from " << settings.liggghtsScript()
        << " in dimension " << host_->dimension() << ", "
        << particleStepsPerGasStep_ << " LIGGGHTS steps per gas step; gas grid "
        << n[0] << " x " << n[1] << " x " << n[2];
    if (slabs)
    {
        Info<< "; LIGGGHTS and the coupler on every rank, in the gas's "
            << Pstream::nProcs() << " slabs of rows";
    }
    else if (Pstream::parRun())
    {
        Info<< "; LIGGGHTS and the coupler on the master, the gas on "
            << Pstream::nProcs() << " ranks";
    }
    Info<< nl << endl;
    if (blockExchange_)
    {
        const auto& b = blockExchange_->block();
        Pout<< "Particles of rows [" << b.firstRow << ", " << b.firstRow + b.rows << "): "
            << host_->session().particleCount() << ", subdomain y in ["
            << host_->session().subdomainLower()[1] << ", "
            << host_->session().subdomainUpper()[1] << ") m" << endl;
    }
}


std::vector<double> Foam::particleCoupling::slabCuts() const
{
    // The rows of the gas decomposition, from the mesh alone (LIGGGHTS, which gives the
    // particles' dimension, starts on these cuts; the rows do not depend on the dimension)
    uniformGridMap rows(mesh_, 0);
    rows.rowBlock();
    Info<< "Particles: LIGGGHTS on all " << Pstream::nProcs() << " ranks, its subdomains"
        << " the gas's slabs of rows (couplingProperties particleDecomposition slabs);"
        << " fix hardsphere/louge runs on one process only: with it use"
        << " particleDecomposition master" << nl << endl;
    return rows.rowCutsY();
}


Foam::particleCoupling::~particleCoupling()
{
    if (blockExchange_)
    {
        Pout<< "Halo of the coupling, last gas step: " << blockExchange_->messagesSent()
            << " messages, " << blockExchange_->doublesSent() << " doubles sent; particles "
            << host_->session().particleCount() << endl;
    }
    // The exchange holds no LIGGGHTS data; LIGGGHTS (and MPI) go last
    exchange_.reset();
    host_.reset();
}


void Foam::particleCoupling::checkMeshDimension() const
{
    // OpenFOAM's solution directions: -1 where both faces normal to it are empty patches
    const Vector<label>& solved = mesh_.solutionD();
    const int dimension = host_->dimension();
    wordList emptyPatches;
    for (const polyPatch& patch : mesh_.boundaryMesh())
    {
        if (isA<emptyPolyPatch>(patch)) emptyPatches.append(patch.name());
    }
    if (dimension == 2 && (solved.x() < 0 || solved.y() < 0 || solved.z() > 0))
    {
        FatalErrorInFunction
            << "LIGGGHTS runs in dimension 2 (" << settings_.liggghtsScript() << ") but the"
            << " gas mesh is not a 2D mesh: particles in 2D need a mesh one cell deep in z"
            << " whose front and back are one patch of type empty (solution directions "
            << solved << ", patches of type empty: " << emptyPatches << ")"
            << exit(FatalError);
    }
    if (dimension == 3 && mesh_.nSolutionD() != 3)
    {
        FatalErrorInFunction
            << "LIGGGHTS runs in dimension 3 (" << settings_.liggghtsScript() << ") but the"
            << " gas mesh has patches of type empty " << emptyPatches << ": particles in 3D"
            << " need a 3D gas mesh, any number of cells in z, with the front and back"
            << " as patches of type wall (slip or noSlip in 0/U)"
            << exit(FatalError);
    }
}


void Foam::particleCoupling::checkBox() const
{
    // The cell centres against the grid: uniformGridMap has checked them (on the whole mesh in
    // a parallel run). The box of LIGGGHTS against the whole mesh:
    const auto lo = host_->session().boxLower();
    const auto hi = host_->session().boxUpper();
    try
    {
        gridMap_->grid().checkDomain({lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]});
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "mesh and LIGGGHTS box do not match: " << e.what() << nl
            << "    LIGGGHTS box (" << lo[0] << " " << lo[1] << " " << lo[2] << ") ("
            << hi[0] << " " << hi[1] << " " << hi[2] << "), mesh bounds "
            << mesh_.bounds() << exit(FatalError);
    }
}


void Foam::particleCoupling::updateGasFraction(volScalarField& gasFraction)
{
    if (!active()) return;
    clocks_.exchange.start();
    try
    {
        if (exchange_)
        {
            exchange_->computeGasFraction(host_->session().particles());
        }
        if (blockExchange_)
        {
            blockExchange_->computeGasFraction(host_->session().particles(), *transport_);
        }
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    const std::vector<double> none;  // what the other ranks pass as the master's field
    distribute
    (
        exchange_ ? exchange_->gasFraction()
      : blockExchange_ ? blockExchange_->gasFraction() : none,
        gasFraction.primitiveFieldRef()
    );
    gasFraction.correctBoundaryConditions();
    clocks_.exchange.stop();
}


void Foam::particleCoupling::updateExchange
(
    const volVectorField& U,
    const volVectorField& pressureGradient,
    volScalarField& exchangeImplicit,
    volVectorField& exchangeExplicit
)
{
    if (!active()) return;
    clocks_.exchange.start();
    const lecosim::coupler::ExchangeConfig& config = settings_.exchange();

    // The gas fields: of every rank to the master in grid order (master), or of this rank's
    // slab in its own cell order (slabs); 3 doubles per cell
    const auto collect = [this](const volVectorField& field, std::vector<double>& values)
    {
        if (blockExchange_)
        {
            gridMap_->toBlock(field.primitiveField(), values);
        }
        else
        {
            gridMap_->gather(field.primitiveField(), values);
        }
    };
    collect(U, gridVelocity_);
    if (config.pressureGradientForce)
    {
        collect(pressureGradient, gridPressureGradient_);
    }
    // div(tau), tau = mu (grad u + grad u^T - 2/3 div u I), the gas stress of eq. 22
    if (config.shearForce)
    {
        const dimensionedScalar muGas("muGas", dimDynamicViscosity, config.gasViscosity);
        const volVectorField stressDivergence
        (
            fvc::laplacian(muGas, U) + fvc::div(muGas*dev2(T(fvc::grad(U))))
        );
        collect(stressDivergence, gridStressDivergence_);
    }

    if (exchange_ || blockExchange_)
    {
        lecosim::coupler::GasFieldsView gas;
        gas.velocity = {gridVelocity_.data(), gridVelocity_.size()};
        if (config.pressureGradientForce)
        {
            gas.pressureGradient =
                {gridPressureGradient_.data(), gridPressureGradient_.size()};
        }
        if (config.shearForce)
        {
            gas.stressDivergence =
                {gridStressDivergence_.data(), gridStressDivergence_.size()};
        }
        try
        {
            if (exchange_)
            {
                exchange_->computeForces(host_->session().particles(), gas);
            }
            else
            {
                blockExchange_->computeForces(host_->session().particles(), gas, *transport_);
            }
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
        host_->session().setGasForce
        (
            exchange_
          ? exchange_->particleForce().data() : blockExchange_->particleForce().data()
        );
    }

    // The momentum source of eq. 22 into every rank's cells
    const std::vector<double> none;  // what the other ranks pass as the master's field
    distribute
    (
        exchange_ ? exchange_->implicitCoefficient()
      : blockExchange_ ? blockExchange_->implicitCoefficient() : none,
        exchangeImplicit.primitiveFieldRef()
    );
    distribute
    (
        exchange_ ? exchange_->explicitSource()
      : blockExchange_ ? blockExchange_->explicitSource() : none,
        exchangeExplicit.primitiveFieldRef()
    );
    exchangeImplicit.correctBoundaryConditions();
    exchangeExplicit.correctBoundaryConditions();
    clocks_.exchange.stop();
}


template<class Type>
void Foam::particleCoupling::distribute
(
    const std::vector<double>& result,
    UList<Type>& local
) const
{
    if (blockExchange_)
    {
        gridMap_->fromBlock(result, local);  // this rank's own cells: no message
    }
    else
    {
        gridMap_->scatter(result, local);  // from the master (serial: a reordering)
    }
}


void Foam::particleCoupling::evolveParticles()
{
    if (!active()) return;
    const label before = particleCount();  // over all ranks: particles migrate between them
    if (host_->runsHere())
    {
        clocks_.particles.start();
        host_->session().run(particleStepsPerGasStep_);
        clocks_.particles.stop();
    }
    const label after = particleCount();

    // No particle leaves silently: LIGGGHTS drops atoms that leave a non-periodic box face
    // unless a wall stops them (or the script says thermo_modify lost error).
    if (after < before)
    {
        FatalErrorInFunction
            << before - after << " particle(s) left the LIGGGHTS box during the"
            << " particle steps ending at t = " << mesh_.time().value() << " s ("
            << before << " -> " << after << "). Close the box with walls"
            << " (fix wall/gran, or the walls of fix hardsphere/louge) where the gas"
            << " domain is closed, or make the direction periodic"
            << exit(FatalError);
    }
}


void Foam::particleCoupling::write()
{
    if (active() && mesh_.time().writeTime())
    {
        host_->writeRestart();
    }
}


Foam::label Foam::particleCoupling::clampedCells() const
{
    label n =
        exchange_ ? label(exchange_->clampedCellCount())
      : blockExchange_ ? label(blockExchange_->clampedCellCount()) : 0;
    if (host_)
    {
        reduce(n, sumOp<label>());
    }
    return n;
}


Foam::label Foam::particleCoupling::particleCount() const
{
    label n = host_ && host_->runsHere() ? label(host_->session().particleCount()) : 0;
    if (host_)
    {
        reduce(n, sumOp<label>());
    }
    return n;
}


Foam::FixedList<Foam::scalar, 2> Foam::particleCoupling::kineticEnergies() const
{
    // LiggghtsSession sums over its ranks (all, or the master alone)
    FixedList<scalar, 2> e(Zero);
    if (host_ && host_->runsHere())
    {
        const auto k = host_->session().kineticEnergies();
        e[0] = k[0];
        e[1] = k[1];
    }
    return e;
}
