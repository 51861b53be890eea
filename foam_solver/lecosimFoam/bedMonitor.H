/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::functionObjects::bedMonitor

Description
    The measurements of the experiment of van Wachem et al. (2001), section 5,
    as one plain CSV time series with a header line, sampled at 1000 Hz like
    the experiment: postProcessing/<name>/bed.csv (<name> is the entry's name
    in system/controlDict functions; under -postProcess
    postProcessing/<name>/<first time>/bed.csv, leaving the run's file alone).
    A function object of lecosimFoam (compiled into it, no library to load):

        functions
        {
            lecosim
            {
                type                     bedMonitor;
                sampleInterval           1e-3;      // [s], a whole number of gas steps
                wallPressureHeights      (0.005 0.045 0.085 0.225);  // [m]
                voidageHeight            0.045;     // [m]
                bedSurfaceSolidsFraction 0.2625;    // [-] half the packed bed's 0.525
                outletPatch              outlet;
            }
        }

    Columns:

      time                [s]
      p_<h>mm             pressure at the side wall x-low (the first column of
                          cells) at mid-depth, at each height h of
                          wallPressureHeights [Pa]
      pressureDrop        p at the lowest height minus the outlet pressure (the
                          face average over outletPatch) [Pa]
      gasFraction_<h>mm   gas fraction averaged over the horizontal plane
                          (width x depth) at voidageHeight [-]
      bedHeight           bed surface height [m]: scanning the rows of cells
                          from the top down, the height where the plane-averaged
                          solids fraction 1 - eps_g first reaches
                          bedSurfaceSolidsFraction, linearly interpolated
                          between row centres; like the video's surface of the
                          dense bed, it ignores isolated particles above it
      kineticEnergy, rotationalEnergy   of the particles [J] (Fig. 4)
      particles, clampedCells
      wallGas, wallParticles, wallExchange   wall time per gas step over the
                          last sample interval [s]

    bedMeasurements.H defines the formulas (mid-depth, plane averages). In 2D
    (one cell deep) they are the monitor's values from before it was a
    function object, bit for bit.

    It finds what it reads on the mesh's object registry: p and gasFraction,
    the particleSummary and the solverClocks the solver publishes. Under
    -postProcess it writes a row for every selected time (the particle and
    timing columns are 0: nothing runs).

    Every keyword is optional (defaults above); an unknown one is an error
    listing the valid ones, as are heights outside the column, a
    sampleInterval that is not a whole number of gas steps and an outletPatch
    the mesh does not have. OpenFOAM's executeControl/writeControl are not
    keywords of it: it samples every sampleInterval itself.

    Works on the uniform Cartesian meshes the coupler accepts, 2D or 3D. In a
    parallel run the ranks send p and eps_g to the master (uniformGridMap),
    which evaluates the same formulas on the whole grid and alone writes the
    file to the case's postProcessing/ (not processor<N>/): the values are
    those of a serial run of the same fields. A continued run keeps the rows of
    the file up to its start time and replaces the rest.

SourceFiles
    bedMonitor.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bedMonitor_H
#define functionObjects_bedMonitor_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"

#include <memory>
#include <string>
#include <vector>

namespace Foam
{

class bedMeasurements;
class uniformGridMap;

namespace functionObjects
{

class bedMonitor
:
    public fvMeshFunctionObject
{
    // Settings

        scalar sampleInterval_;
        scalarList wallPressureHeights_;
        scalar voidageHeight_;
        scalar bedSurfaceSolidsFraction_;
        word outletPatch_;

    //- Gas steps per sample
    label stepsPerSample_;

    //- The whole grid (collective gathers) and the formulas on it (master)
    std::unique_ptr<uniformGridMap> gridMap_;
    std::unique_ptr<bedMeasurements> measurements_;

    //- The master's file (null on the other ranks)
    std::unique_ptr<OFstream> csv_;

    //- The row sampled by execute(), written by write() (master)
    std::string row_;

    //- Wall time of gas, particles, exchange at the last sample [s]
    FixedList<scalar, 3> wallAtLastSample_;

    //- Master: p and eps_g of the whole grid
    std::vector<double> gridPressure_, gridGasFraction_;

    //- The CSV header line
    std::string header() const;

    //- Opens the master's file (keeping the rows before the start time of a continued run)
    void openFile();

public:

    //- Runtime type information
    TypeName("bedMonitor");

    //- The keywords of the entry (OpenFOAM's own: type, libs, enabled, log, region)
    static const wordList keywords;

    bedMonitor(const word& name, const Time& runTime, const dictionary& dict);

    virtual ~bedMonitor();

    //- Reads and validates the settings
    virtual bool read(const dictionary& dict);

    //- Every sampleInterval (every call under -postProcess): gathers the fields
    //  (collective) and evaluates the row
    virtual bool execute();

    //- Writes the row execute() evaluated
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
