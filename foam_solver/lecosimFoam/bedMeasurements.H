/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::bedMeasurements

Description
    The experiment's measurements (van Wachem et al. 2001, section 5) from
    fields of the whole uniform grid, cell i + nx (j + ny k), rows along y,
    in 2D (nz = 1) and 3D alike:

      sideWall(f, h)       f at the side wall x-low (the first column of
                           cells, i = 0), at mid-depth (the middle cell of an
                           odd nz, the mean of the two cells next to mid-depth
                           of an even nz: the transducers sit at mid-depth),
                           at height h, linear in y between row centres
      planeAverage(f, h)   f averaged over the horizontal plane at height h
                           (width x depth), linear in y between row centres
      bedHeight(eps_g, s)  scanning the rows from the top down, the height
                           where the plane-averaged solids fraction 1 - eps_g
                           first reaches s, linear between row centres (the
                           top of the column when the top row already does,
                           the bottom when no row does)

    Heights below the first row centre or above the last take that row.

\*---------------------------------------------------------------------------*/

#ifndef bedMeasurements_H
#define bedMeasurements_H

#include "scalar.H"
#include "label.H"

#include <vector>

#include "lecosim/coupler/grid.hpp"

namespace Foam
{

class bedMeasurements
{
    label nx_, ny_, nz_;
    scalar y0_, dy_;

    //- The rows below and above height y and the weight of the upper one
    void rowsAt(scalar y, label& j0, label& j1, scalar& w) const;

    //- Solids fraction 1 - eps_g averaged over the cells of row j
    scalar rowSolids(const std::vector<double>& gasFraction, label j) const;

    //- f at the x-low wall, mid-depth, row j
    scalar sideWallRow(const std::vector<double>& f, label j) const;

public:

    explicit bedMeasurements(const lecosim::coupler::UniformGrid& grid);

    scalar sideWall(const std::vector<double>& f, scalar y) const;

    scalar planeAverage(const std::vector<double>& f, scalar y) const;

    scalar bedHeight(const std::vector<double>& gasFraction, scalar solidsFraction) const;
};

} // End namespace Foam

#endif
