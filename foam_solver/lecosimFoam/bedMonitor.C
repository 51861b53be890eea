/*---------------------------------------------------------------------------*\
  lecosim - see bedMonitor.H
\*---------------------------------------------------------------------------*/

#include "bedMonitor.H"
#include "bedMeasurements.H"
#include "dictionaryKeys.H"
#include "particleSummary.H"
#include "solverClocks.H"
#include "uniformGridMap.H"

#include "IFstream.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>
#include <set>
#include <sstream>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(bedMonitor, 0);
    addToRunTimeSelectionTable(functionObject, bedMonitor, dictionary);
}
}


const Foam::wordList Foam::functionObjects::bedMonitor::keywords
({
    "type", "libs", "enabled", "log", "region",
    "sampleInterval",
    "wallPressureHeights",
    "voidageHeight",
    "bedSurfaceSolidsFraction",
    "outletPatch"
});


namespace
{

template<class Type>
const Type& registered(const Foam::fvMesh& mesh, const Foam::word& name, const Foam::word& by)
{
    using namespace Foam;
    const Type* object = mesh.findObject<Type>(name);
    if (!object)
    {
        FatalErrorInFunction
            << "function object " << by << " (bedMonitor) needs the " << Type::typeName
            << " " << name << " on the mesh's registry; it runs in lecosimFoam, which"
            << " publishes p, gasFraction, the particleSummary and the solverClocks"
            << exit(FatalError);
    }
    return *object;
}

Foam::FixedList<Foam::scalar, 3> wallTimes(const Foam::solverClocks& clocks)
{
    return {clocks.gas.wall(), clocks.particles.wall(), clocks.exchange.wall()};
}

} // namespace


Foam::functionObjects::bedMonitor::bedMonitor
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    sampleInterval_(1e-3),
    wallPressureHeights_({0.005, 0.045, 0.085, 0.225}),
    voidageHeight_(0.045),
    bedSurfaceSolidsFraction_(0.2625),
    outletPatch_("outlet"),
    stepsPerSample_(1),
    wallAtLastSample_(Zero)
{
    read(dict);

    // Collective: every rank's cells in the whole grid (the mesh's own dimension: the
    // measurements do not depend on the particles'). OpenFOAM's functionObjectList turns a
    // FatalError while it constructs a function object into a warning and runs on without it;
    // a mesh the monitor cannot measure on is the case's error, so it stops the run.
    try
    {
        gridMap_.reset(new uniformGridMap(mesh_, 0));
    }
    catch (const Foam::error& e)
    {
        FatalIOErrorInFunction(dict)
            << "function object " << name << " (bedMonitor): " << e.message().c_str()
            << exit(FatalIOError);
    }
    if (Pstream::master())
    {
        measurements_.reset(new bedMeasurements(gridMap_->grid()));
        openFile();
    }
    // In a run the solver's clocks exist already (the first interval starts now); under
    // -postProcess the fields and clocks come with each time
    const solverClocks* clocks = mesh_.findObject<solverClocks>(solverClocks::typeName);
    if (clocks)
    {
        wallAtLastSample_ = wallTimes(*clocks);
    }
}


Foam::functionObjects::bedMonitor::~bedMonitor()
{}


bool Foam::functionObjects::bedMonitor::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    const string what = "function object " + name() + " (bedMonitor) in system/controlDict";
    checkKeywords
    (
        dict, keywords, what,
        "(it samples every sampleInterval itself: OpenFOAM's executeControl, writeControl,"
        " timeStart and timeEnd are not keywords of it)"
    );

    sampleInterval_ = dict.getOrDefault<scalar>("sampleInterval", sampleInterval_);
    wallPressureHeights_ =
        dict.getOrDefault<scalarList>("wallPressureHeights", wallPressureHeights_);
    voidageHeight_ = dict.getOrDefault<scalar>("voidageHeight", voidageHeight_);
    bedSurfaceSolidsFraction_ =
        dict.getOrDefault<scalar>("bedSurfaceSolidsFraction", bedSurfaceSolidsFraction_);
    outletPatch_ = dict.getOrDefault<word>("outletPatch", outletPatch_);

    // A whole number of gas steps, not rounded silently
    const scalar dt = time_.deltaTValue();
    const scalar ratio = sampleInterval_/dt;
    stepsPerSample_ = label(std::lround(ratio));
    if (!(sampleInterval_ > 0) || stepsPerSample_ < 1 || mag(ratio - stepsPerSample_) > 1e-6*ratio)
    {
        FatalIOErrorInFunction(dict)
            << what.c_str() << ": sampleInterval " << sampleInterval_ << " s is not a whole"
            << " number of gas steps (deltaT " << dt << " s in system/controlDict: "
            << ratio << " steps); valid: a multiple of deltaT, e.g. "
            << max(label(1), stepsPerSample_)*dt << " s" << exit(FatalIOError);
    }
    if (!(bedSurfaceSolidsFraction_ > 0 && bedSurfaceSolidsFraction_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << what.c_str() << ": bedSurfaceSolidsFraction " << bedSurfaceSolidsFraction_
            << " must lie in (0, 1)" << exit(FatalIOError);
    }

    // Heights inside the column, one column name each
    const scalar bottom = mesh_.bounds().min().y();
    const scalar top = mesh_.bounds().max().y();
    auto checkHeight = [&](const char* key, const scalar h)
    {
        if (!(h >= bottom && h <= top))
        {
            FatalIOErrorInFunction(dict)
                << what.c_str() << ": " << key << " entry " << h << " m lies outside the"
                << " column [" << bottom << ", " << top << "] m" << exit(FatalIOError);
        }
    };
    if (wallPressureHeights_.empty())
    {
        FatalIOErrorInFunction(dict)
            << what.c_str() << ": wallPressureHeights is empty; give at least one height [m]"
            << exit(FatalIOError);
    }
    std::set<long> millimetres;
    for (const scalar h : wallPressureHeights_)
    {
        checkHeight("wallPressureHeights", h);
        if (!millimetres.insert(std::lround(1000*h)).second)
        {
            FatalIOErrorInFunction(dict)
                << what.c_str() << ": wallPressureHeights " << wallPressureHeights_
                << " has two heights of the same millimetre (the columns are p_<h>mm)"
                << exit(FatalIOError);
        }
    }
    checkHeight("voidageHeight", voidageHeight_);

    if (mesh_.boundaryMesh().findPatchID(outletPatch_) < 0)
    {
        FatalIOErrorInFunction(dict)
            << what.c_str() << ": outletPatch " << outletPatch_ << " is not a patch of the"
            << " mesh; the patches are " << mesh_.boundaryMesh().names() << exit(FatalIOError);
    }
    return true;
}


std::string Foam::functionObjects::bedMonitor::header() const
{
    std::ostringstream header;
    header << "time";
    for (const scalar h : wallPressureHeights_)
    {
        header << ",p_" << std::lround(1000*h) << "mm";
    }
    header << ",pressureDrop,gasFraction_" << std::lround(1000*voidageHeight_) << "mm"
           << ",bedHeight,kineticEnergy,rotationalEnergy,particles,clampedCells"
           << ",wallGas,wallParticles,wallExchange";
    return header.str();
}


void Foam::functionObjects::bedMonitor::openFile()
{
    fileName dir = time_.globalPath()/"postProcessing"/name();
    if (postProcess)
    {
        dir = dir/time_.timeName();
    }
    mkDir(dir);
    const fileName file = dir/"bed.csv";

    // A continued run keeps the rows up to its start time and replaces the rest
    std::string kept = header() + "\n";
    if (!postProcess && isFile(file) && time_.timeIndex() > 0)
    {
        IFstream previous(file);
        string line;
        previous.getLine(line);
        const scalar start = time_.value() + 0.5*time_.deltaTValue();
        while (previous.good() && previous.getLine(line) && !line.empty())
        {
            if (readScalar(line.substr(0, line.find(','))) < start)
            {
                kept += line + "\n";
            }
        }
    }
    csv_.reset(new OFstream(file));
    (*csv_) << kept.c_str();
    csv_->flush();
    Info<< type() << " " << name() << ": " << file << " every " << stepsPerSample_
        << " gas steps (" << stepsPerSample_*time_.deltaTValue() << " s); side-wall"
        << " pressures at " << wallPressureHeights_ << " m, gas fraction at "
        << voidageHeight_ << " m, bed surface at solids fraction "
        << bedSurfaceSolidsFraction_ << ", outlet " << outletPatch_ << nl << endl;
}


bool Foam::functionObjects::bedMonitor::execute()
{
    if (!postProcess)
    {
        const label steps = time_.timeIndex() - time_.startTimeIndex();
        if (steps <= 0 || steps % stepsPerSample_ != 0)
        {
            return true;
        }
    }
    const scalar n = postProcess ? 1 : stepsPerSample_;

    // Collective: the whole grid's fields to the master, the outlet pressure over all ranks
    const volScalarField& p = registered<volScalarField>(mesh_, "p", name());
    const volScalarField& gasFraction =
        registered<volScalarField>(mesh_, "gasFraction", name());
    gridMap_->gather(p.primitiveField(), gridPressure_);
    gridMap_->gather(gasFraction.primitiveField(), gridGasFraction_);
    const label outlet = mesh_.boundaryMesh().findPatchID(outletPatch_);
    const scalar pOutlet = gAverage(p.boundaryField()[outlet]);

    const particleSummary& particles =
        registered<particleSummary>(mesh_, particleSummary::typeName, name());
    const FixedList<scalar, 3> wall =
        wallTimes(registered<solverClocks>(mesh_, solverClocks::typeName, name()));
    if (!Pstream::master())
    {
        return true;
    }

    const bedMeasurements& m = *measurements_;
    const auto energies = particles.kineticEnergies();
    std::ostringstream os;
    os.precision(10);
    os << time_.value();
    for (const scalar h : wallPressureHeights_)
    {
        os << ',' << m.sideWall(gridPressure_, h);
    }
    os  << ',' << m.sideWall(gridPressure_, min(wallPressureHeights_)) - pOutlet
        << ',' << m.planeAverage(gridGasFraction_, voidageHeight_)
        << ',' << m.bedHeight(gridGasFraction_, bedSurfaceSolidsFraction_)
        << ',' << energies[0] << ',' << energies[1]
        << ',' << particles.particleCount() << ',' << particles.clampedCells();
    for (direction i = 0; i < 3; ++i)
    {
        os << ',' << (wall[i] - wallAtLastSample_[i])/n;
    }
    os << '\n';
    row_ = os.str();
    wallAtLastSample_ = wall;
    return true;
}


bool Foam::functionObjects::bedMonitor::write()
{
    if (csv_ && !row_.empty())
    {
        (*csv_) << row_.c_str();
        csv_->flush();
        row_.clear();
    }
    return true;
}
