// Pressure equation from gas continuity, eq. 21: d(eps)/dt + div(eps u) = 0, with the face
// flux of the face momentum equation (UEqn.H)
//   phi = rAUf (rho <eps0/eps>/dt phi0 + <H/eps> + <S_explicit/eps> + rho g - snGrad(p)) . Sf
{
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        rAUf*(timeCoefficientf*phi.oldTime() + transportFlux(UEqn, U, gasFraction) + phiForces)
    );

    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    // Boundary pressure gradient consistent with the prescribed boundary flux
    constrainPressure(p, U, phiHbyA, rAUf);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(gasFractionf*rAUf, p)
         ==
            gasFractionRate + fvc::div(gasFractionf*phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/gasFractionf;
            alphaPhi = gasFractionf*phi;

            p.relax();

            // The cell velocity from the fluxes: the superficial velocity eps u of a cell is the
            // mean of its faces' (per direction, on a uniform grid), so that every cell carries
            // the flux its faces carry, at a jump of the gas fraction too
            U = reconstruct(alphaPhi)/gasFraction;
            U.correctBoundaryConditions();
        }
    }
}
