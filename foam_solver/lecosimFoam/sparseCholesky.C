/*---------------------------------------------------------------------------*\
  lecosim: lecosimFoam, see sparseCholesky.H
\*---------------------------------------------------------------------------*/

#include "sparseCholeskyFactors.H"  // Eigen first, as OpenFOAM's headers may define macros
#include "sparseCholesky.H"
#include "fvPatchFields.H"

#include <algorithm>
#include <vector>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sparseCholesky, 0);
    defineTypeNameAndDebug(sparseCholeskyFactors, 0);

    lduMatrix::solver::addsymMatrixConstructorToTable<sparseCholesky>
        addsparseCholeskySymMatrixConstructorToTable_;
}


namespace
{

using SparseMatrix = Foam::sparseCholeskyFactors::SparseMatrix;
using Factorisation = Foam::sparseCholeskyFactors::factorisation;


int slotOf(const SparseMatrix& A, int row, int column)
{
    const int* first = A.innerIndexPtr() + A.outerIndexPtr()[column];
    const int* last = A.innerIndexPtr() + A.outerIndexPtr()[column + 1];
    return int(std::lower_bound(first, last, row) - A.innerIndexPtr());
}


// The sparsity pattern and the fill-reducing ordering: once per mesh
void analyse(Factorisation& f, const Foam::lduAddressing& addressing)
{
    const Foam::labelUList& lower = addressing.lowerAddr();
    const Foam::labelUList& upper = addressing.upperAddr();
    const int nCells = addressing.size();
    const int nFaces = lower.size();

    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(nCells + nFaces);
    for (int i = 0; i < nCells; ++i)
    {
        entries.emplace_back(i, i, 1.0);
    }
    for (int face = 0; face < nFaces; ++face)
    {
        // upper[face] > lower[face]: the row of the lower triangle
        entries.emplace_back(upper[face], lower[face], 1.0);
    }
    f.lowerTriangle.resize(nCells, nCells);
    f.lowerTriangle.setFromTriplets(entries.begin(), entries.end());
    f.lowerTriangle.makeCompressed();

    f.diagonalSlot.resize(nCells);
    for (int i = 0; i < nCells; ++i)
    {
        f.diagonalSlot[i] = slotOf(f.lowerTriangle, i, i);
    }
    f.faceSlot.resize(nFaces);
    for (int face = 0; face < nFaces; ++face)
    {
        f.faceSlot[face] = slotOf(f.lowerTriangle, upper[face], lower[face]);
    }
    f.ldlt.analyzePattern(f.lowerTriangle);
    f.analysed = true;
    f.factorised = false;
    ++f.analyses;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * sparseCholeskyFactors * * * * * * * * * * * * //

Foam::sparseCholeskyFactors& Foam::sparseCholeskyFactors::of(const fvMesh& mesh)
{
    sparseCholeskyFactors* factors =
        mesh.thisDb().getObjectPtr<sparseCholeskyFactors>(typeName);
    if (!factors)
    {
        factors = new sparseCholeskyFactors(mesh);
        regIOobject::store(static_cast<TopologicalMeshObject<fvMesh>*>(factors));
    }
    return *factors;
}


Foam::sparseCholeskyFactors::factorisation&
Foam::sparseCholeskyFactors::operator[](const word& fieldName)
{
    std::unique_ptr<factorisation>& f = fields_[fieldName];
    if (!f)
    {
        f = std::make_unique<factorisation>();
    }
    return *f;
}


const Foam::sparseCholeskyFactors::factorisation*
Foam::sparseCholeskyFactors::find(const word& fieldName) const
{
    const auto it = fields_.find(fieldName);
    return it == fields_.end() ? nullptr : it->second.get();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sparseCholesky::sparseCholesky
(
    const word& fieldName,
    const lduMatrix& matrix,
    const FieldField<Field, scalar>& interfaceBouCoeffs,
    const FieldField<Field, scalar>& interfaceIntCoeffs,
    const lduInterfaceFieldPtrsList& interfaces,
    const dictionary& solverControls
)
:
    lduMatrix::solver
    (
        fieldName,
        matrix,
        interfaceBouCoeffs,
        interfaceIntCoeffs,
        interfaces,
        solverControls
    )
{
    forAll(interfaces_, patchi)
    {
        if (interfaces_.set(patchi))
        {
            const auto* field =
                dynamic_cast<const fvPatchScalarField*>(&interfaces_[patchi]);
            FatalErrorInFunction
                << "solver " << typeName << " for " << fieldName
                << " cannot take the coupled boundary "
                << (field ? field->patch().name() : word("(unnamed)"))
                << " (processor or cyclic patch): it factorises the matrix of"
                << " one serial mesh. Use solver PCG (preconditioner DIC) or"
                << " GAMG for " << fieldName << " in system/fvSolution."
                << exit(FatalError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::solverPerformance Foam::sparseCholesky::solve
(
    scalarField& psi,
    const scalarField& source,
    const direction cmpt
) const
{
    solverPerformance solverPerf(typeName, fieldName_);

    const label nCells = psi.size();
    scalarField Apsi(nCells);
    scalarField work(nCells);

    // Residuals normalised as every OpenFOAM solver normalises them
    matrix_.Amul(Apsi, psi, interfaceBouCoeffs_, interfaces_, cmpt);
    const scalar normFactor = this->normFactor(psi, source, Apsi, work);
    solverPerf.initialResidual() =
        gSumMag((source - Apsi)(), matrix().mesh().comm())/normFactor;
    solverPerf.finalResidual() = solverPerf.initialResidual();

    if (minIter_ <= 0 && solverPerf.checkConvergence(tolerance_, relTol_))
    {
        return solverPerf;
    }

    const fvMesh* mesh = dynamic_cast<const fvMesh*>(&matrix_.mesh());
    if (!mesh)
    {
        FatalErrorInFunction
            << "solver " << typeName << " for " << fieldName_ << " solves the matrix of"
            << " a finite-volume mesh (it keeps its factorisation on the mesh); it cannot"
            << " serve as a coarse-level solver (GAMG): use PCG there"
            << exit(FatalError);
    }
    Factorisation& f = sparseCholeskyFactors::of(*mesh)[fieldName_];
    const lduAddressing& addressing = matrix_.lduAddr();
    if
    (
        !f.analysed
     || f.diagonalSlot.size() != std::size_t(addressing.size())
     || f.faceSlot.size() != std::size_t(addressing.lowerAddr().size())
    )
    {
        analyse(f, addressing);
    }

    const scalarField& diagonal = matrix_.diag();
    const scalarField& upper = matrix_.upper();
    const bool unchanged =
        f.factorised
     && std::equal(diagonal.begin(), diagonal.end(), f.diagonal.begin())
     && std::equal(upper.begin(), upper.end(), f.upper.begin());
    if (!unchanged)
    {
        double* values = f.lowerTriangle.valuePtr();
        std::fill_n(values, f.lowerTriangle.nonZeros(), 0.0);
        forAll(diagonal, i)
        {
            values[f.diagonalSlot[i]] += diagonal[i];
        }
        forAll(upper, face)
        {
            values[f.faceSlot[face]] += upper[face];
        }
        f.ldlt.factorize(f.lowerTriangle);
        if (f.ldlt.info() != Eigen::Success)
        {
            f.factorised = false;
            FatalErrorInFunction
                << "solver " << typeName << ": the matrix of " << fieldName_
                << " (" << nCells << " cells) is singular; a pressure"
                << " equation needs a fixed value on some boundary (or"
                << " pRefCell/pRefValue)."
                << exit(FatalError);
        }
        f.diagonal.assign(diagonal.begin(), diagonal.end());
        f.upper.assign(upper.begin(), upper.end());
        f.factorised = true;
        ++f.factorisations;
    }

    // For the correction, not psi itself: p is ~1e5 Pa absolute against variations of
    // ~1e3 Pa, so solving for psi would round its variation at ~1e-16 of 1e5
    work = source - Apsi;
    Eigen::Map<Eigen::VectorXd>(psi.data(), nCells) +=
        f.ldlt.solve(Eigen::Map<const Eigen::VectorXd>(work.cdata(), nCells));
    ++solverPerf.nIterations();

    matrix_.Amul(Apsi, psi, interfaceBouCoeffs_, interfaces_, cmpt);
    solverPerf.finalResidual() =
        gSumMag((source - Apsi)(), matrix().mesh().comm())/normFactor;
    solverPerf.checkConvergence(tolerance_, relTol_);

    return solverPerf;
}


// ************************************************************************* //
