/*---------------------------------------------------------------------------*\
  lecosim - see particleSummary.H
\*---------------------------------------------------------------------------*/

#include "particleSummary.H"

namespace Foam
{
    defineTypeNameAndDebug(particleSummary, 0);
}
