// Gas momentum, eq. 22 of the paper, per unit volume:
//   d(eps rho u)/dt + div(eps rho u u) = -eps grad p - S + div(eps tau) + eps rho g
// with tau = mu (grad u + grad u^T - 2/3 div u I) and S = K u - S_explicit.
//
// Face momentum (as the faceMomentum option of OpenFOAM's reactingTwoPhaseEulerFoam): eq. 22 is
// solved for the face fluxes and the cell velocity is rebuilt from them (pEqn.H). The cells
// carry the transport (convection, viscous stress); every cell's terms are divided by its own
// gas fraction, so that each reads "... = -grad p", and interpolated to the faces, where the
// time derivative, the drag and the body forces act on the face velocity:
//
//   rho <eps0/eps> (u_f - u0_f)/dt + <T/eps> + <K/eps^2> (eps u)_f - <S_explicit/eps> - rho g
//       = -snGrad(p),       <.> the linear interpolation of the two cells' values,
//
// T = A u - H the transport. A face between two cells of different drag (a packed bed's ends,
// the bed on the distributor) then carries the pressure drop of half of each cell, so that the
// pressure drop across a bed is the sum of its cells' (drag/eps_g) dy at its ends too, and the
// drag on the faces (half of each cell's on each of its two faces along a direction) adds up to
// the drag of the cells at the cell velocity rebuilt from the fluxes, which the particles see.
fvVectorMatrix UEqn
(
    rhoGas*(fvm::div(alphaPhi, U) - fvm::Sp(fvc::div(alphaPhi), U))
  - fvm::laplacian(gasFraction*muGas, U)
  - fvc::div(gasFraction*muGas*dev2(T(fvc::grad(U))))
);

UEqn.relax();

// Time: rho (eps u - eps0 u0)/dt - rho u d(eps)/dt = rho eps0 (u - u0)/dt, the non-conservative
// form of the cells' fvm::ddt(eps, U) - fvm::Sp(d(eps)/dt, U), eps0 of the step's start
const surfaceScalarField timeCoefficientf
(
    "timeCoefficientf",
    rhoGas*fvc::interpolate(gasFraction.oldTime()/gasFraction)/runTime.deltaT()
);
// Drag per unit of the superficial velocity eps u, per unit gas fraction
const volScalarField dragPerSuperficialVelocity
(
    "dragPerSuperficialVelocity", exchangeImplicit/sqr(gasFraction)
);
const surfaceScalarField dragCoefficientf
(
    "dragCoefficientf", gasFractionf*fvc::interpolate(dragPerSuperficialVelocity)
);
const surfaceScalarField rAUf
(
    "rAUf",
    1.0/(timeCoefficientf + fvc::interpolate(UEqn.A()/gasFraction) + dragCoefficientf)
);

// Body forces as face fluxes: the explicit part of the exchange and gravity
const surfaceScalarField phiForces
(
    "phiForces", fvc::flux(exchangeExplicit/gasFraction) + rhoGas*(g & mesh.Sf())
);

// momentumPredictor yes: before the correctors, the fluxes of the face equation with the pressure
// of the last iteration, and U rebuilt from them, so that the correctors' transport (H) sees
// them. At a steady state it changes nothing (the predicted fluxes are the fluxes), so the steady
// state does not depend on how exactly the first corrector solved for p.
if (pimple.momentumPredictor())
{
    const surfaceScalarField phiPredicted
    (
        rAUf
       *(
            timeCoefficientf*phi.oldTime() + transportFlux(UEqn, U, gasFraction) + phiForces
          - fvc::snGrad(p)*mesh.magSf()
        )
    );
    U = reconstruct(gasFractionf*phiPredicted)/gasFraction;
    U.correctBoundaryConditions();
}
