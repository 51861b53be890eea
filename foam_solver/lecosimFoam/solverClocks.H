/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::solverClocks

Description
    Where the time of the run goes: wall and thread-CPU time of the phases of
    a gas step, summed over the run (lecosim::coupler::PhaseClock, the
    project's one clock):

        gas        the PIMPLE loop (eqs. 21-22)          lecosimFoam.C
        exchange   coupler + translation + transfers     particleCoupling
        particles  LIGGGHTS                              particleCoupling
        loop       the whole time loop                   lecosimFoam.C

    Registered on the mesh under the name "solverClocks", so that the function
    object bedMonitor reads the per-interval timings from it and
    performanceSummary.H the totals. Under -postProcess nothing runs and the
    clocks stay at 0.

\*---------------------------------------------------------------------------*/

#ifndef solverClocks_H
#define solverClocks_H

#include "Time.H"

#include "lecosim/coupler/clock.hpp"

namespace Foam
{

class solverClocks
:
    public regIOobject
{
public:

    //- Runtime type information
    TypeName("solverClocks");

    lecosim::coupler::PhaseClock gas;
    lecosim::coupler::PhaseClock exchange;
    lecosim::coupler::PhaseClock particles;
    lecosim::coupler::PhaseClock loop;

    //- Registers under typeName in obr (the mesh)
    explicit solverClocks(const objectRegistry& obr)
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

    //- Nothing to write
    virtual bool writeData(Ostream&) const { return true; }
};

} // End namespace Foam

#endif
