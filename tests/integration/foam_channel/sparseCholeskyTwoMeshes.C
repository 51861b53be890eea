/*---------------------------------------------------------------------------*\
  lecosim - test: sparseCholesky keeps one factorisation per mesh

Description
    Two meshes (regions A and B, of different sizes) in one process, each
    with a pressure-like field p of the same name and a Poisson equation of
    its own (laplacian(k, p) == source, fixed p on the boundary, k different
    per mesh), solved alternately A, B, A, B, A, B with the same matrices and
    new sources. Each solve must be exact for its own matrix (final residual,
    computed from the matrix and the solution, at round-off), each mesh must
    hold its own sparseCholeskyFactors, and each must have analysed and
    factorised its matrix once: a factorisation shared between the meshes (a
    process-global cache keyed by field name) would be redone at every switch
    or, worse, used for the other matrix.

Usage
    sparseCholeskyTwoMeshes -case <case with constant/A and constant/B meshes>

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fixedValueFvPatchFields.H"
#include "sparseCholeskyFactors.H"

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"

    const wordList regions({"A", "B"});
    PtrList<fvMesh> meshes(regions.size());
    PtrList<volScalarField> fields(regions.size());
    forAll(regions, r)
    {
        meshes.set(r, new fvMesh(IOobject(regions[r], runTime.timeName(), runTime, IOobject::MUST_READ)));
        fields.set
        (
            r,
            new volScalarField
            (
                IOobject("p", runTime.timeName(), meshes[r], IOobject::NO_READ, IOobject::NO_WRITE),
                meshes[r],
                dimensionedScalar(dimless, Zero),
                fixedValueFvPatchScalarField::typeName
            )
        );
        Info<< "mesh " << regions[r] << ": " << meshes[r].nCells() << " cells" << endl;
    }

    dictionary controls;
    controls.add("solver", "sparseCholesky");
    controls.add("tolerance", 0.0);
    controls.add("relTol", 0.0);

    bool ok = true;
    for (label round = 0; round < 3; ++round)
    {
        forAll(regions, r)
        {
            const fvMesh& mesh = meshes[r];
            volScalarField& p = fields[r];
            const dimensionedScalar k("k", dimless, 1.0 + 2.0*r);
            // a source that changes every round; the matrix does not
            const scalarField source
            (
                (1.0 + round)*Foam::sin(10*mesh.C().component(vector::X)().primitiveField())
              + r*mesh.C().component(vector::Y)().primitiveField()
            );
            p = dimensionedScalar(dimless, Zero);
            fvScalarMatrix pEqn(fvm::laplacian(k, p));
            pEqn.source() += source*mesh.V();
            const solverPerformance perf = pEqn.solve(controls);
            const bool exact = perf.finalResidual() < 1e-12;
            Info<< "round " << round << " mesh " << regions[r] << ": initial residual "
                << perf.initialResidual() << ", final " << perf.finalResidual()
                << (exact ? " ok" : " NOT EXACT") << endl;
            ok = ok && exact;
        }
    }

    forAll(regions, r)
    {
        const sparseCholeskyFactors& factors = sparseCholeskyFactors::of(meshes[r]);
        const sparseCholeskyFactors::factorisation* f = factors.find("p");
        const label analyses = f ? f->analyses : 0;
        const label factorisations = f ? f->factorisations : 0;
        Info<< "mesh " << regions[r] << ": sparseCholeskyFactors on "
            << factors.mesh().name() << ", " << analyses << " analysis, "
            << factorisations << " factorisation(s) of p over 3 solves" << endl;
        ok = ok && &factors.mesh() == &meshes[r] && analyses == 1 && factorisations == 1;
    }
    ok = ok && &sparseCholeskyFactors::of(meshes[0]) != &sparseCholeskyFactors::of(meshes[1]);

    Info<< (ok ? "each mesh keeps its own factorisation" : "FAILED") << endl;
    return ok ? 0 : 1;
}
