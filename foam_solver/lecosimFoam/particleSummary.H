/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::particleSummary

Description
    What the rest of the solver may read of the particles, published on the
    mesh's object registry under the name "particleSummary" by the coupling
    (particleCoupling registers itself as one): the function object
    bedMonitor finds it there, and a case without particles still has one
    (counts and energies 0). In a parallel run the values are those of the
    ranks that run LIGGGHTS (today the master), 0 on the others.

\*---------------------------------------------------------------------------*/

#ifndef particleSummary_H
#define particleSummary_H

#include "Time.H"
#include "FixedList.H"
#include "scalar.H"
#include "label.H"

namespace Foam
{

class particleSummary
:
    public regIOobject
{
public:

    //- Runtime type information
    TypeName("particleSummary");

    //- Registers under typeName in obr (the mesh)
    explicit particleSummary(const objectRegistry& obr)
    :
        regIOobject
        (
            IOobject
            (
                typeName,
                obr.time().constant(),
                obr,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            )
        )
    {}

    virtual ~particleSummary() = default;

    //- Particles in LIGGGHTS
    virtual label particleCount() const = 0;

    //- Translational and rotational kinetic energy of the particles [J] (Fig. 4 of the paper)
    virtual FixedList<scalar, 2> kineticEnergies() const = 0;

    //- Cells whose gas fraction was clamped in the last update
    virtual label clampedCells() const = 0;

    //- Nothing to write
    virtual bool writeData(Ostream&) const { return true; }
};

} // End namespace Foam

#endif
