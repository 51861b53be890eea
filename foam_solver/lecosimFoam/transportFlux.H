/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Function
    Foam::transportFlux

Description
    The face flux of the transport part of the gas momentum equation (convection and viscous
    stress, UEqn.H) per unit gas fraction, fvc::flux(UEqn.H()/eps), except on the boundaries
    where U is prescribed (not assignable: inlet, walls). There it is (A/eps) U_b . Sf, the
    transport of the boundary velocity itself, as OpenFOAM's constrainHbyA sets HbyA = U_b
    there: the face equation of such a boundary is then the half cell's balance of time
    derivative, drag, body forces and pressure gradient (the fixedFluxPressure gradient at the
    distributor carries the drag of the first row of cells).

\*---------------------------------------------------------------------------*/

#ifndef transportFlux_H
#define transportFlux_H

#include "fvCFD.H"

namespace Foam
{

inline tmp<surfaceScalarField> transportFlux
(
    const fvVectorMatrix& UEqn,
    const volVectorField& U,
    const volScalarField& gasFraction
)
{
    tmp<surfaceScalarField> tphiH(fvc::flux(UEqn.H()/gasFraction));
    tphiH.ref().rename("phiH");
    const volScalarField AbyEps(UEqn.A()/gasFraction);
    const fvMesh& mesh = U.mesh();
    surfaceScalarField::Boundary& phiHb = tphiH.ref().boundaryFieldRef();
    forAll(U.boundaryField(), patchi)
    {
        if (!U.boundaryField()[patchi].assignable())
        {
            phiHb[patchi] =
                AbyEps.boundaryField()[patchi]
               *(mesh.Sf().boundaryField()[patchi] & U.boundaryField()[patchi]);
        }
    }
    return tphiH;
}

} // End namespace Foam

#endif
