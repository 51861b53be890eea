/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::uniformGridMap

Description
    The cells of this rank as cells of the whole uniform Cartesian grid of the
    mesh (lecosim::coupler::UniformGrid, numbered i + nx (j + ny k) as
    blockMesh numbers one hex block), found from the cell centres, and the two
    transfers between them: gather (every rank's cells -> the master, grid
    order) and scatter (the master -> every rank). Serial, it only reorders.

    Refuses a mesh that is not the uniform grid of its bounding box (FatalError
    naming the first cell that does not fit): lecosimFoam couples, and
    bedMonitor measures, on a uniform Cartesian blockMesh mesh (one hex block,
    simpleGrading (1 1 1)), 2D (one cell deep) or 3D.

SourceFiles
    uniformGridMap.C

\*---------------------------------------------------------------------------*/

#ifndef uniformGridMap_H
#define uniformGridMap_H

#include "fvCFD.H"
#include "globalIndex.H"

#include <vector>

#include "lecosim/coupler/grid.hpp"

namespace Foam
{

//- The uniform Cartesian grid a mesh would be: its bounding box (over all ranks) cut into cells
//  of the size of cell 0, for particles of the given dimension (2 or 3; 0: 2 if the mesh is one
//  cell deep, else 3). uniformGridMap then checks every cell centre against it.
lecosim::coupler::UniformGrid uniformGridOfMesh(const fvMesh& mesh, int dimension);


class uniformGridMap
{
    lecosim::coupler::UniformGrid grid_;

    //- The cells of all ranks in processor order (rank 0's, then rank 1's, ...)
    globalIndex cells_;

    //- Master: the grid cell of each cell of cells_; empty on the other ranks
    labelList gridCell_;

public:

    //- Collective; `dimension` as uniformGridOfMesh
    uniformGridMap(const fvMesh& mesh, int dimension);

    const lecosim::coupler::UniformGrid& grid() const { return grid_; }

    //- Collective. On the master: the field of every rank's cells in grid order, the
    //  nComponents of a cell contiguous (the coupler's layout); emptied on the other ranks
    template<class Type>
    void gather(const UList<Type>& local, std::vector<double>& grid) const
    {
        constexpr direction nCmpt = pTraits<Type>::nComponents;
        List<Type> all;
        cells_.gather(local, all);
        grid.clear();
        if (Pstream::master())
        {
            grid.resize(nCmpt*std::size_t(all.size()));
            forAll(all, i)
            {
                double* g = grid.data() + nCmpt*std::size_t(gridCell_[i]);
                for (direction d = 0; d < nCmpt; ++d)
                {
                    g[d] = component(all[i], d);
                }
            }
        }
    }

    //- Collective. Each rank's cells from the master's field in grid order (the layout of
    //  gather; read on the master only)
    template<class Type>
    void scatter(const std::vector<double>& grid, UList<Type>& local) const
    {
        constexpr direction nCmpt = pTraits<Type>::nComponents;
        List<Type> all;
        if (Pstream::master())
        {
            all.setSize(gridCell_.size());
            forAll(all, i)
            {
                const double* g = grid.data() + nCmpt*std::size_t(gridCell_[i]);
                for (direction d = 0; d < nCmpt; ++d)
                {
                    setComponent(all[i], d) = g[d];
                }
            }
        }
        cells_.scatter(all, local);
    }
};

} // End namespace Foam

#endif
