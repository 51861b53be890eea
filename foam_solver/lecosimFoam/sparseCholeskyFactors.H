/*---------------------------------------------------------------------------*\
  lecosim: lecosimFoam

Class
    Foam::sparseCholeskyFactors

Description
    The factorisations sparseCholesky keeps between solves, one per field
    name, stored on the mesh they belong to (a MeshObject on the mesh's object
    registry): OpenFOAM constructs a new solver for every solve, and the PISO
    correctors of a time step solve one matrix with different sources. Two
    meshes (regions) never share a factorisation, and a mesh's factorisations
    go with it (a topology change clears them).

    Each factorisation counts its symbolic analyses and numeric factorisations
    (for the test that two meshes keep one each).

SourceFiles
    sparseCholesky.C

\*---------------------------------------------------------------------------*/

#ifndef sparseCholeskyFactors_H
#define sparseCholeskyFactors_H

#include <Eigen/SparseCholesky>

#include "MeshObject.H"
#include "fvMesh.H"

#include <map>
#include <memory>
#include <vector>

namespace Foam
{

class sparseCholeskyFactors
:
    public MeshObject<fvMesh, TopologicalMeshObject, sparseCholeskyFactors>
{
public:

    using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
    using LDLT =
        Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>;

    //- The factorisation of one field's matrix
    struct factorisation
    {
        SparseMatrix lowerTriangle;                // the diagonal and one entry per face
        std::vector<int> diagonalSlot, faceSlot;   // their places in its values
        std::vector<double> diagonal, upper;       // the coefficients factorised last
        LDLT ldlt;
        bool analysed = false;
        bool factorised = false;
        label analyses = 0;
        label factorisations = 0;
    };

    //- Runtime type information
    TypeName("sparseCholeskyFactors");

    explicit sparseCholeskyFactors(const fvMesh& mesh)
    :
        MeshObject<fvMesh, TopologicalMeshObject, sparseCholeskyFactors>(mesh)
    {}

    //- The factors of mesh, created on first use
    static sparseCholeskyFactors& of(const fvMesh& mesh);

    //- The factorisation of a field's matrix (created empty on first use)
    factorisation& operator[](const word& fieldName);

    //- The factorisation of a field, or null
    const factorisation* find(const word& fieldName) const;

private:

    std::map<word, std::unique_ptr<factorisation>> fields_;
};

} // End namespace Foam

#endif
