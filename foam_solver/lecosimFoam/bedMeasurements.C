/*---------------------------------------------------------------------------*\
  lecosim - see bedMeasurements.H
\*---------------------------------------------------------------------------*/

#include "bedMeasurements.H"

#include <algorithm>
#include <cmath>


Foam::bedMeasurements::bedMeasurements(const lecosim::coupler::UniformGrid& grid)
:
    nx_(label(grid.cells()[0])),
    ny_(label(grid.cells()[1])),
    nz_(label(grid.cells()[2])),
    y0_(grid.origin().y()),
    dy_(grid.spacing().y())
{}


void Foam::bedMeasurements::rowsAt(const scalar y, label& j0, label& j1, scalar& w) const
{
    const scalar s = std::min(std::max((y - y0_)/dy_ - 0.5, scalar(0)), scalar(ny_ - 1));
    j0 = std::min(label(s), std::max(ny_ - 2, label(0)));
    j1 = std::min(j0 + 1, ny_ - 1);
    w = j1 > j0 ? s - j0 : 0;
}


Foam::scalar Foam::bedMeasurements::rowSolids
(
    const std::vector<double>& gasFraction,
    const label j
) const
{
    scalar sum = 0;
    for (label k = 0; k < nz_; ++k)
    {
        for (label i = 0; i < nx_; ++i)
        {
            sum += 1 - gasFraction[i + nx_*(j + ny_*k)];
        }
    }
    return sum/(nx_*nz_);
}


Foam::scalar Foam::bedMeasurements::sideWallRow(const std::vector<double>& f, const label j) const
{
    // mid-depth: the middle cell (odd nz) or the two cells next to it (even nz)
    const label k0 = (nz_ - 1)/2;
    const label k1 = nz_/2;
    return 0.5*(f[nx_*(j + ny_*k0)] + f[nx_*(j + ny_*k1)]);
}


Foam::scalar Foam::bedMeasurements::sideWall(const std::vector<double>& f, const scalar y) const
{
    label j0, j1;
    scalar w;
    rowsAt(y, j0, j1, w);
    return (1 - w)*sideWallRow(f, j0) + w*sideWallRow(f, j1);
}


Foam::scalar Foam::bedMeasurements::planeAverage
(
    const std::vector<double>& f,
    const scalar y
) const
{
    // each column interpolated in y, then averaged (on a 2D grid bit for bit the values of the
    // monitor before it became a function object)
    label j0, j1;
    scalar w;
    rowsAt(y, j0, j1, w);
    scalar sum = 0;
    for (label k = 0; k < nz_; ++k)
    {
        for (label i = 0; i < nx_; ++i)
        {
            sum += (1 - w)*f[i + nx_*(j0 + ny_*k)] + w*f[i + nx_*(j1 + ny_*k)];
        }
    }
    return sum/(nx_*nz_);
}


Foam::scalar Foam::bedMeasurements::bedHeight
(
    const std::vector<double>& gasFraction,
    const scalar solidsFraction
) const
{
    scalar above = rowSolids(gasFraction, ny_ - 1);
    if (above >= solidsFraction)
    {
        return y0_ + ny_*dy_;
    }
    for (label j = ny_ - 2; j >= 0; --j)
    {
        const scalar here = rowSolids(gasFraction, j);
        if (here >= solidsFraction)
        {
            // crossing between the centres of rows j and j+1
            const scalar w = (here - solidsFraction)/(here - above);
            return y0_ + (j + 0.5 + w)*dy_;
        }
        above = here;
    }
    return y0_;
}
