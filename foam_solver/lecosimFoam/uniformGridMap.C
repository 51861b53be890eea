/*---------------------------------------------------------------------------*\
  lecosim - see uniformGridMap.H
\*---------------------------------------------------------------------------*/

#include "uniformGridMap.H"

#include <cmath>
#include <exception>


lecosim::coupler::UniformGrid Foam::uniformGridOfMesh(const fvMesh& mesh, const int dimension)
{
    if (mesh.nCells() == 0)
    {
        FatalErrorInFunction
            << "processor " << Pstream::myProcNo() << " holds no gas cells: decompose the"
            << " mesh into fewer subdomains (numberOfSubdomains in system/decomposeParDict)"
            << exit(FatalError);
    }
    const boundBox& bb = mesh.bounds();
    const boundBox cell0(mesh.points(), mesh.cellPoints()[0], false);
    const vector spacing = cell0.span();
    const vector span = bb.span();

    lecosim::coupler::UniformGrid::Index cells{};
    for (direction d = 0; d < 3; ++d)
    {
        cells[d] = std::size_t(std::lround(span[d]/spacing[d]));
    }
    try
    {
        return lecosim::coupler::UniformGrid
        (
            {bb.min().x(), bb.min().y(), bb.min().z()},
            {spacing.x(), spacing.y(), spacing.z()},
            cells,
            dimension
        );
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "the mesh is not a uniform Cartesian grid the coupler supports: "
            << e.what() << nl
            << "    (lecosimFoam couples on a uniform Cartesian blockMesh mesh: one hex block,"
            << " simpleGrading (1 1 1))" << exit(FatalError);
    }
    return lecosim::coupler::UniformGrid({0, 0, 0}, {1, 1, 1}, {1, 1, 1});  // not reached
}


Foam::uniformGridMap::uniformGridMap(const fvMesh& mesh, const int dimension)
:
    grid_(uniformGridOfMesh(mesh, dimension)),
    cells_(mesh.nCells()),
    gridCell_()
{
    // The grid cell holding each centre of this rank (-1: outside the grid)
    const vectorField& centres = mesh.C().primitiveField();
    const auto& n = grid_.cells();
    labelList local(centres.size(), -1);
    forAll(centres, celli)
    {
        label ijk[3];
        bool inside = true;
        for (direction d = 0; d < 3; ++d)
        {
            const scalar s = std::floor(grid_.cellCoordinate(&centres[celli].x(), d));
            inside = inside && s >= 0 && s < scalar(n[d]);
            ijk[d] = inside ? label(s) : 0;
        }
        if (inside)
        {
            local[celli] = label(grid_.cellIndex(ijk[0], ijk[1], ijk[2]));
        }
    }
    cells_.gather(local, gridCell_);
    List<vector> allCentres;
    cells_.gather(centres, allCentres);
    if (!Pstream::master())
    {
        gridCell_.clear();
        return;
    }

    // Every grid cell exactly one mesh cell?
    const label nGrid = label(grid_.cellCount());
    bool oneToOne = (gridCell_.size() == nGrid);
    labelList meshCell(nGrid, -1);
    for (label i = 0; oneToOne && i < gridCell_.size(); ++i)
    {
        oneToOne = gridCell_[i] >= 0 && meshCell[gridCell_[i]] < 0;
        if (oneToOne) meshCell[gridCell_[i]] = i;
    }

    // The coupler checks the centres against the grid: in grid order when the cells fit one to
    // one, else in processor order (in a serial run the mesh's order), which names a first cell
    // that does not fit
    std::vector<double> ordered(3*std::size_t(allCentres.size()));
    forAll(allCentres, i)
    {
        const std::size_t at = 3*std::size_t(oneToOne ? gridCell_[i] : i);
        for (direction d = 0; d < 3; ++d) ordered[at + d] = allCentres[i][d];
    }
    const auto hint =
        "\n    (lecosimFoam couples on a uniform Cartesian blockMesh mesh: one hex block,"
        " simpleGrading (1 1 1); bedMonitor measures on it too)";
    try
    {
        grid_.checkCellCentres(ordered);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "the mesh is not a uniform Cartesian grid the coupler supports: "
            << e.what() << hint << exit(FatalError);
    }
    if (!oneToOne)
    {
        FatalErrorInFunction
            << "the mesh is not a uniform Cartesian grid the coupler supports: its "
            << gridCell_.size() << " cells do not fill the " << n[0] << " x " << n[1]
            << " x " << n[2] << " cells of its bounding box one to one" << hint
            << exit(FatalError);
    }
}
