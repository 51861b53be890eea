/*---------------------------------------------------------------------------*\
  lecosim: lecosimFoam

Class
    Foam::gasPimpleControl

Description
    pimpleControl that keeps the previous iteration of the pressure only,
    and only when fvSolution's relaxationFactors relax it.

    Why: before every outer iteration pimpleControl scans every volume field
    of the registry for the ones that are under-relaxed and stores their
    previous iteration. That scan (five field types, a dynamic_cast per
    registered object) was 1.5 % of the fluidized bed's gas step, for a
    result that is empty with the case's settings. The solver relaxes one
    field, p (p.relax() in pEqn.H; the momentum equation is relaxed as an
    equation, which needs no previous iteration), so only p can need it.

\*---------------------------------------------------------------------------*/

#ifndef gasPimpleControl_H
#define gasPimpleControl_H

#include "pimpleControl.H"
#include "volFields.H"

namespace Foam
{

class gasPimpleControl
:
    public pimpleControl
{
    //- The one field the solver relaxes (set once it exists)
    const volScalarField* p_ = nullptr;

public:

    explicit gasPimpleControl(fvMesh& mesh)
    :
        pimpleControl(mesh)
    {}

    //- The pressure field, whose previous iteration p.relax() needs
    void setRelaxedField(const volScalarField& p)
    {
        p_ = &p;
    }

    virtual void storePrevIterFields() const
    {
        if (p_ && mesh_.relaxField(p_->name()))
        {
            p_->storePrevIter();
        }
    }
};

} // End namespace Foam

#endif
