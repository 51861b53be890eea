/*---------------------------------------------------------------------------*\
  lecosim - see solverClocks.H
\*---------------------------------------------------------------------------*/

#include "solverClocks.H"

namespace Foam
{
    defineTypeNameAndDebug(solverClocks, 0);
}
