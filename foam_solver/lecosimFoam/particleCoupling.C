/*---------------------------------------------------------------------------*\
  lecosim - see particleCoupling.H
\*---------------------------------------------------------------------------*/

#include "particleCoupling.H"
#include "couplingSettings.H"
#include "distributedExchange.H"
#include "liggghtsHost.H"
#include "solverClocks.H"
#include "uniformGridMap.H"

#include <exception>

#include "liggghts_session.h"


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
    exchange_(),
    particleStepsPerGasStep_(0),
    particlesView_()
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
    exchange_.reset
    (
        new distributedExchange
        (
            mesh, host_->dimension(), settings.exchange(), slabs, host_->runsHere(),
            settings.dict()
        )
    );
    if (host_->runsHere())
    {
        checkBox();
        particleStepsPerGasStep_ = host_->particleStepsPerGasStep();
    }

    const auto& n = exchange_->gridMap().grid().cells();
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
    if (slabs)
    {
        const auto& b = exchange_->gridMap().block();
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
        << " fix hardsphere/louge needs its keyword parallel ghosts here (not exact, its"
        << " cross-boundary mismatches counted: docs/parallel_collisions.md), without it use"
        << " particleDecomposition master" << nl << endl;
    return rows.rowCutsY();
}


Foam::particleCoupling::~particleCoupling()
{
    if (exchange_)
    {
        exchange_->printHalo(Pout);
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
        exchange_->gridMap().grid().checkDomain({lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]});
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


const lecosim::coupler::ParticlesView* Foam::particleCoupling::particles()
{
    if (!host_->runsHere())
    {
        return nullptr;
    }
    particlesView_ = host_->session().particles();
    return &particlesView_;
}


void Foam::particleCoupling::updateGasFraction(volScalarField& gasFraction)
{
    if (!active()) return;
    clocks_.exchange.start();
    exchange_->computeGasFraction(particles(), gasFraction.primitiveFieldRef());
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

    // div(tau), tau = mu (grad u + grad u^T - 2/3 div u I), the gas stress of eq. 22
    tmp<volVectorField> stressDivergence;
    if (config.shearForce)
    {
        const dimensionedScalar muGas("muGas", dimDynamicViscosity, config.gasViscosity);
        stressDivergence = fvc::laplacian(muGas, U) + fvc::div(muGas*dev2(T(fvc::grad(U))));
    }
    const double* force = exchange_->computeForces
    (
        particles(),
        U.primitiveField(),
        config.pressureGradientForce ? &pressureGradient.primitiveField() : nullptr,
        config.shearForce ? &stressDivergence().primitiveField() : nullptr,
        exchangeImplicit.primitiveFieldRef(),
        exchangeExplicit.primitiveFieldRef()
    );
    if (force)
    {
        host_->session().setGasForce(force);
    }
    exchangeImplicit.correctBoundaryConditions();
    exchangeExplicit.correctBoundaryConditions();
    clocks_.exchange.stop();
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
    label n = exchange_ ? exchange_->clampedCells() : 0;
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
