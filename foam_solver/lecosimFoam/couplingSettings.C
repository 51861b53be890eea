/*---------------------------------------------------------------------------*\
  lecosim - see couplingSettings.H
\*---------------------------------------------------------------------------*/

#include "couplingSettings.H"
#include "dictionaryKeys.H"

#include <exception>
#include <sstream>

namespace
{

// An on|off keyword, read as a word and checked here, so that a wrong value is reported with the
// keyword and the words that would do
bool readSwitch(const Foam::dictionary& dict, const Foam::word& key, const bool fallback)
{
    using namespace Foam;
    if (!dict.found(key, keyType::LITERAL))
    {
        return fallback;
    }
    ITstream& is = dict.lookup(key, keyType::LITERAL);
    const token value(is);
    const Switch s = value.isWord() ? Switch(value.wordToken(), true) : Switch(Switch::INVALID);
    if (!s.valid() || !is.eof())
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: " << key << " " << is.toString().c_str()
            << " is not a switch; valid values: on off (or yes no, true false)"
            << exit(FatalIOError);
    }
    return bool(s);
}

} // namespace


const Foam::wordList Foam::couplingSettings::keywords
({
    "particles",
    "liggghtsScript",
    "dragLaw",
    "porosity",
    "solidsAveraging",
    "interpolation",
    "nu",
    "depth",
    "minGasFraction",
    "maxGasFraction",
    "shearForce",
    "pressureGradientForce",
    "smoothing",
    "smoothingLength",
    "coupling"
});


Foam::couplingSettings::couplingSettings
(
    const fvMesh& mesh,
    const dimensionedScalar& rhoGas,
    const dimensionedScalar& muGas
)
:
    dict_
    (
        IOobject
        (
            "couplingProperties",
            mesh.time().constant(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE
        )
    ),
    particles_(false),
    liggghtsScript_(),
    exchange_()
{
    exchange_.gasDensity = rhoGas.value();
    exchange_.gasViscosity = muGas.value();

    // Without the file the gas runs alone (in a parallel run too: the case's constant/)
    if (!dict_.headerOk())
    {
        return;
    }
    checkKeywords
    (
        dict_, keywords, "constant/couplingProperties",
        dict_.found("monitor")
      ? "(the monitor's settings are the function object bedMonitor now: system/controlDict"
        " functions { lecosim { type bedMonitor; sampleInterval ...; } }, foam_solver/README.md)"
      : ""
    );

    // With the file, `particles` must say which it is
    if (!dict_.found("particles", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict_)
            << "constant/couplingProperties: keyword particles is missing; valid values:"
            << " on (couple LIGGGHTS) or off (the gas alone)" << exit(FatalIOError);
    }
    particles_ = readSwitch(dict_, "particles", false);

    // Model names: a word (A) or a quoted string ("3D", which is no word)
    auto modelName = [this](const word& key, const std::string& fallback)
    {
        return std::string(dict_.getOrDefault<keyType>(key, keyType(word(fallback, false))));
    };
    auto& c = exchange_;
    c.dragLaw = modelName("dragLaw", c.dragLaw);
    c.porosity = modelName("porosity", c.porosity);
    c.solidsAveraging = modelName("solidsAveraging", c.solidsAveraging);
    c.interpolation = modelName("interpolation", c.interpolation);
    c.porosityParameters.nu = dict_.getOrDefault<scalar>("nu", c.porosityParameters.nu);
    c.porosityParameters.depth = dict_.getOrDefault<scalar>("depth", c.porosityParameters.depth);
    c.smoothing = modelName("smoothing", c.smoothing);
    c.smoothingLength = dict_.getOrDefault<scalar>("smoothingLength", c.smoothingLength);
    c.coupling = modelName("coupling", c.coupling);
    c.minGasFraction = dict_.getOrDefault<scalar>("minGasFraction", c.minGasFraction);
    c.maxGasFraction = dict_.getOrDefault<scalar>("maxGasFraction", c.maxGasFraction);
    // Eq. 1's terms beyond drag: each costs only when on
    c.shearForce = readSwitch(dict_, "shearForce", c.shearForce);
    c.pressureGradientForce = readSwitch(dict_, "pressureGradientForce", c.pressureGradientForce);

    // smoothingLength is the kernel width of smoothing diffusion; the other smoothings would
    // ignore it without a word
    if (dict_.found("smoothingLength", keyType::LITERAL) && c.smoothing != "diffusion")
    {
        FatalIOErrorInFunction(dict_)
            << "constant/couplingProperties: smoothingLength " << c.smoothingLength
            << " is given but smoothing is " << c.smoothing.c_str() << ": the length is that of"
            << " smoothing diffusion (the kernel's width L [m]); set smoothing diffusion, or"
            << " remove smoothingLength" << exit(FatalIOError);
    }

    // Values and model names as the coupler checks them (unknown names list the valid ones),
    // here on every rank, before LIGGGHTS starts
    try
    {
        c.validate();
        lecosim::coupler::ExchangeModels::fromConfig(c);
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict_)
            << "constant/couplingProperties: " << e.what() << exit(FatalIOError);
    }

    if (!particles_)
    {
        return;
    }
    if (!dict_.found("liggghtsScript", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict_)
            << "constant/couplingProperties: keyword liggghtsScript is missing (the LIGGGHTS"
            << " input script, relative to the case, e.g. \"in.liggghts\"), needed with"
            << " particles on" << exit(FatalIOError);
    }
    liggghtsScript_ = mesh.time().globalPath()/dict_.get<fileName>("liggghtsScript");
    if (!isFile(liggghtsScript_))
    {
        FatalIOErrorInFunction(dict_)
            << "liggghtsScript " << liggghtsScript_ << " does not exist" << exit(FatalIOError);
    }
}


std::string Foam::couplingSettings::describe() const
{
    std::ostringstream out;
    out << "Coupling settings (constant/couplingProperties):\n"
        << "  particles = " << (particles_ ? "on" : "off") << "\n";
    if (particles_)
    {
        out << "  liggghtsScript = " << liggghtsScript_.c_str() << "\n";
    }
    out << exchange_.describe();
    return out.str();
}
