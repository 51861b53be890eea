// The pressure gradient the particles feel (eq. 1: -V_p grad p), per cell, after the gas step.
//
// The face momentum equation (UEqn.H) reads  snGrad(p) = -<D> - <R>  on every face, <.> the
// interpolation of the two cells' values, D = (K u - S_explicit)/eps_g the cell's drag per unit
// gas fraction, R the rest (time derivative, transport, gravity). The particles of a cell feel
// the cell's own gradient, -(D + R) of its momentum balance: the faces' gradients, averaged per
// direction (as the Gauss gradient does on a uniform grid), with the faces' share of the drag
// replaced by the cell's own. Where the drag is uniform the two are the same; at a jump of it (a
// bed's top row under free gas, a bubble's edge) the Gauss gradient alone would give the bed's
// last cells the mean of a bed face and a half-bed face, a quarter too little in the row under
// free gas, and the bed less support than the pressure drop across it carries.
{
    const volScalarField dragPerSuperficialVelocity(exchangeImplicit/sqr(gasFraction));
    particlePressureGradient =
        reconstruct
        (
            fvc::snGrad(p)*mesh.magSf()
          + fvc::interpolate(dragPerSuperficialVelocity)*alphaPhi
          - fvc::flux(exchangeExplicit/gasFraction)
        )
      - (exchangeImplicit*U - exchangeExplicit)/gasFraction;
    particlePressureGradient.correctBoundaryConditions();
}
