#include "readGravitationalAcceleration.H"

Info<< "Reading gas properties from constant/transportProperties\n" << endl;
IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

// Our dictionary: every keyword one of these (a misspelt optional one would fall back silently)
checkKeywords
(
    transportProperties,
    {"rhoGas", "muGas", "superficialInlets", "superficialVelocity"},
    "constant/transportProperties"
);

// Gas density and dynamic viscosity (Table 1 of the paper: 1.28 kg/m3, 1.7e-5 Pa s)
const dimensionedScalar rhoGas("rhoGas", dimDensity, transportProperties);
const dimensionedScalar muGas("muGas", dimDynamicViscosity, transportProperties);

if (rhoGas.value() <= 0 || muGas.value() <= 0)
{
    FatalIOErrorInFunction(transportProperties)
        << "rhoGas and muGas must be > 0; got rhoGas " << rhoGas.value()
        << " kg/m3, muGas " << muGas.value() << " Pa s"
        << exit(FatalIOError);
}
Info<< "    rhoGas " << rhoGas.value() << " kg/m3, muGas "
    << muGas.value() << " Pa s" << nl << endl;

Info<< "Reading field p [Pa]\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
if (p.dimensions() != dimPressure)
{
    FatalErrorInFunction
        << "field p must be the pressure in Pa (dimensions [1 -1 -2 0 0 0 0]);"
        << " got " << p.dimensions() << " in " << p.objectPath() << nl
        << "    (lecosimFoam solves for the pressure, not the kinematic p/rho"
        << " of incompressible OpenFOAM solvers)"
        << exit(FatalError);
}

Info<< "Reading field U (interstitial gas velocity)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

// Gas fraction eps_g the gas sees (from the coupler; 1 where there are no particles). It and the
// exchange fields below are zeroGradient on every patch that is not a constraint: walls (side,
// front and back of a 3D bed), inlet and outlet carry the value of the cell next to them, no
// flux through a wall; on empty (2D front and back) and cyclic patches OpenFOAM puts the
// constraint type itself.
volScalarField gasFraction
(
    IOobject
    (
        "gasFraction",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);

surfaceScalarField gasFractionf("gasFractionf", fvc::interpolate(gasFraction));
surfaceScalarField alphaPhi("alphaPhi", gasFractionf*phi);

// Momentum exchange with the particles, per unit volume: the gas receives
// exchangeExplicit - exchangeImplicit*U  (eq. 22, -S, split for semi-implicit drag)
volScalarField exchangeImplicit
(
    IOobject("exchangeImplicit", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar(dimDensity/dimTime, Zero),
    zeroGradientFvPatchScalarField::typeName
);
volVectorField exchangeExplicit
(
    IOobject("exchangeExplicit", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedVector(dimForce/dimVolume, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// Inlets where eps_g u = superficialVelocity (transportProperties: superficialInlets (inlet);
// superficialVelocity (0 0.9 0);), empty by default
const wordRes superficialInletNames
(
    transportProperties.getOrDefault<wordRes>("superficialInlets", wordRes())
);
const labelList superficialInlets
(
    mesh.boundaryMesh().patchSet(superficialInletNames).sortedToc()
);
if (superficialInletNames.size() && superficialInlets.empty())
{
    FatalIOErrorInFunction(transportProperties)
        << "superficialInlets " << superficialInletNames
        << " matches no patch; the patches are " << mesh.boundaryMesh().names()
        << exit(FatalIOError);
}
if (superficialInlets.empty() && transportProperties.found("superficialVelocity"))
{
    FatalIOErrorInFunction(transportProperties)
        << "superficialVelocity is given but superficialInlets is not: name the inlet"
        << " patches it applies to, e.g. superficialInlets (inlet);" << exit(FatalIOError);
}
const vector superficialVelocity
(
    superficialInlets.empty()
  ? vector::zero
  : transportProperties.get<vector>("superficialVelocity")
);
forAll(superficialInlets, i)
{
    const label patchi = superficialInlets[i];
    if (!isA<fixedValueFvPatchVectorField>(U.boundaryField()[patchi]))
    {
        FatalIOErrorInFunction(transportProperties)
            << "superficialInlets: patch " << mesh.boundaryMesh()[patchi].name()
            << " of U must be fixedValue, not "
            << U.boundaryField()[patchi].type() << exit(FatalIOError);
    }
}
Info<< "Superficial inlet velocity " << superficialVelocity << " m/s on patches "
    << superficialInletNames << nl << endl;

// Where the time goes (gas, exchange, particles; published on the mesh for bedMonitor)
solverClocks clocks(mesh);

// LIGGGHTS in this process, and lecosim's coupler between it and the gas
const couplingSettings couplingProperties(mesh, rhoGas, muGas);
particleCoupling particles(mesh, couplingProperties, clocks);
// A continued run reads the gas fraction of its start time (the one its ddt needs as the old
// value); a new run takes it from the initial particles.
if (gasFraction.headerOk())
{
    Info<< "Gas fraction read from " << gasFraction.objectPath() << nl << endl;
}
else
{
    particles.updateGasFraction(gasFraction);
}
// Register the old-time fields now: OpenFOAM keeps an old value only once it has been asked
// for, and the first step must see the start time's fields as old (not this step's gas
// fraction and inlet velocity), or a continued run would differ from an uninterrupted one.
gasFraction.oldTime();
U.oldTime();
phi.oldTime();

gasFractionf = fvc::interpolate(gasFraction);
alphaPhi = gasFractionf*phi;

// d(eps_g)/dt of the current step (gasFractionUpdate.H)
volScalarField gasFractionRate
(
    IOobject("gasFractionRate", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar(dimless/dimTime, Zero)
);

// fvc::reconstruct with the mesh's tensor built once (the mesh does not move)
const cellReconstruction reconstruct(mesh);

// The pressure gradient the particles feel (particlePressureGradient.H, after each gas step);
// written with the fields, so that a continued run's first exchange sees the stopped run's last
// one. A new run starts from the gradient of p (no drag yet).
volVectorField particlePressureGradient
(
    IOobject
    (
        "particlePressureGradient",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    reconstruct(fvc::snGrad(p)*mesh.magSf())
);
