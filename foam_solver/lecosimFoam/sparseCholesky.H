/*---------------------------------------------------------------------------*\
  lecosim: lecosimFoam

Class
    Foam::sparseCholesky

Description
    Direct solver for symmetric lduMatrices: a sparse LDL^T factorisation
    (Eigen's SimplicialLDLT, approximate-minimum-degree ordering), selected in
    fvSolution as

        p { solver sparseCholesky; }

    Why: the gas pressure equation of the fluidized bed is small (450 cells)
    and is solved twice per time step with the same matrix (the PISO
    correctors share rAU and eps_g). Factorised once per step and solved
    exactly by two triangular sweeps, it costs a fraction of a
    preconditioned CG to 1e-6 (about 19 iterations per solve, each a
    sequential DIC sweep).

    The factorisation is kept between calls, on the mesh it belongs to
    (sparseCholeskyFactors, a MeshObject: one per mesh and field name), and
    redone only when the matrix's coefficients change; the ordering is
    computed once per mesh.
    tolerance, relTol and minIter are honoured as PCG honours them (no solve
    when the initial residual already meets them); the solve is exact to
    round-off, so one "iteration" is reported.

    Limits: the matrix must be definite (a fixed pressure somewhere) and
    have no coupled boundaries (processor or cyclic patches): parallel runs
    and periodic meshes use PCG. Both stop with a message saying so.

SourceFiles
    sparseCholesky.C

\*---------------------------------------------------------------------------*/

#ifndef sparseCholesky_H
#define sparseCholesky_H

#include "lduMatrix.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sparseCholesky Declaration
\*---------------------------------------------------------------------------*/

class sparseCholesky
:
    public lduMatrix::solver
{
public:

    //- Runtime type information
    TypeName("sparseCholesky");


    // Constructors

        //- Construct from matrix components and solver controls
        sparseCholesky
        (
            const word& fieldName,
            const lduMatrix& matrix,
            const FieldField<Field, scalar>& interfaceBouCoeffs,
            const FieldField<Field, scalar>& interfaceIntCoeffs,
            const lduInterfaceFieldPtrsList& interfaces,
            const dictionary& solverControls
        );


    //- Destructor
    virtual ~sparseCholesky() = default;


    // Member Functions

        //- Solve the matrix with this solver
        virtual solverPerformance solve
        (
            scalarField& psi,
            const scalarField& source,
            const direction cmpt = 0
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
