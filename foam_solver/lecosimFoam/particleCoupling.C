/*---------------------------------------------------------------------------*\
  lecosim - see particleCoupling.H
\*---------------------------------------------------------------------------*/

#include "particleCoupling.H"
#include "couplingSettings.H"
#include "liggghtsHost.H"
#include "solverClocks.H"
#include "uniformGridMap.H"

#include <exception>

#include "liggghts_session.h"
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

    host_.reset(new liggghtsHost(mesh.time(), settings.liggghtsScript()));
    checkMeshDimension();
    gridMap_.reset(new uniformGridMap(mesh, host_->dimension()));

    if (host_->runsHere())
    {
        try
        {
            exchange_.reset
            (
                new lecosim::coupler::Exchange(gridMap_->grid(), settings.exchange())
            );
        }
        catch (const std::exception& e)
        {
            FatalIOErrorInFunction(settings.dict())
                << "the coupler refused this case: " << e.what() << exit(FatalIOError);
        }
        checkBox();
        particleStepsPerGasStep_ = host_->particleStepsPerGasStep();
    }

    const auto& n = gridMap_->grid().cells();
    Info<< "Particles: " << particleCount() << " from " << settings.liggghtsScript()
        << " in dimension " << host_->dimension() << ", "
        << particleStepsPerGasStep_ << " LIGGGHTS steps per gas step; gas grid "
        << n[0] << " x " << n[1] << " x " << n[2];
    if (Pstream::parRun())
    {
        Info<< "; LIGGGHTS and the coupler on the master, the gas on "
            << Pstream::nProcs() << " ranks";
    }
    Info<< nl << endl;
}


Foam::particleCoupling::~particleCoupling()
{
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
    if (exchange_)
    {
        try
        {
            exchange_->computeGasFraction(host_->session().particles());
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
    }
    const std::vector<double> none;  // what the other ranks pass as the master's field
    gridMap_->scatter
    (
        exchange_ ? exchange_->gasFraction() : none,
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

    // The gas fields of every rank to the master, in grid order (3 doubles per cell)
    gridMap_->gather(U.primitiveField(), gridVelocity_);
    if (config.pressureGradientForce)
    {
        gridMap_->gather(pressureGradient.primitiveField(), gridPressureGradient_);
    }
    // div(tau), tau = mu (grad u + grad u^T - 2/3 div u I), the gas stress of eq. 22
    if (config.shearForce)
    {
        const dimensionedScalar muGas("muGas", dimDynamicViscosity, config.gasViscosity);
        const volVectorField stressDivergence
        (
            fvc::laplacian(muGas, U) + fvc::div(muGas*dev2(T(fvc::grad(U))))
        );
        gridMap_->gather(stressDivergence.primitiveField(), gridStressDivergence_);
    }

    if (exchange_)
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
            exchange_->computeForces(host_->session().particles(), gas);
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
        host_->session().setGasForce(exchange_->particleForce().data());
    }

    // The momentum source of eq. 22 back to every rank's cells
    const std::vector<double> none;  // what the other ranks pass as the master's field
    gridMap_->scatter
    (
        exchange_ ? exchange_->implicitCoefficient() : none,
        exchangeImplicit.primitiveFieldRef()
    );
    gridMap_->scatter
    (
        exchange_ ? exchange_->explicitSource() : none,
        exchangeExplicit.primitiveFieldRef()
    );
    exchangeImplicit.correctBoundaryConditions();
    exchangeExplicit.correctBoundaryConditions();
    clocks_.exchange.stop();
}


void Foam::particleCoupling::evolveParticles()
{
    if (!active() || !host_->runsHere()) return;
    clocks_.particles.start();
    const label before = particleCount();
    host_->session().run(particleStepsPerGasStep_);
    clocks_.particles.stop();

    // No particle leaves silently: LIGGGHTS drops atoms that leave a non-periodic box face
    // unless a wall stops them (or the script says thermo_modify lost error).
    if (particleCount() < before)
    {
        FatalErrorInFunction
            << before - particleCount() << " particle(s) left the LIGGGHTS box during the"
            << " particle steps ending at t = " << mesh_.time().value() << " s ("
            << before << " -> " << particleCount() << "). Close the box with walls"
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
    return exchange_ ? label(exchange_->clampedCellCount()) : 0;
}


Foam::label Foam::particleCoupling::particleCount() const
{
    return host_ && host_->runsHere() ? label(host_->session().particleCount()) : 0;
}


Foam::FixedList<Foam::scalar, 2> Foam::particleCoupling::kineticEnergies() const
{
    FixedList<scalar, 2> e(Zero);
    if (host_ && host_->runsHere())
    {
        const auto k = host_->session().kineticEnergies();
        e[0] = k[0];
        e[1] = k[1];
    }
    return e;
}
