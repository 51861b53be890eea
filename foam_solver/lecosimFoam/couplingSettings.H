/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::couplingSettings

Description
    The settings of the gas-particle coupling, constant/couplingProperties,
    read and validated on every rank before anything starts, and echoed:

        particles        on;             // off: the gas alone
        liggghtsScript   "in.liggghts";  // relative to the case
        dragLaw          WenYu;          // WenYu | Gidaspow
        porosity         A;              // A | B | C | XuYu | 3D
        solidsAveraging  areaWeighted;   // centreCounting | areaWeighted
        interpolation    areaWeighted;
        nu               0.89;           // strategy B (eq. 19-20)
        depth            0;              // strategy XuYu (eq. 18); 0: d_p
        minGasFraction   0.2595;         // clamp of eps_g
        maxGasFraction   1;
        shearForce       off;            // V div(tau) on the particles (eq. 1)
        pressureGradientForce on;        // - V grad p on the particles (eq. 1)
        smoothing        none;           // none | diffusion (docs/coupler.md section 5)
        smoothingLength  0;              // [m], the diffusion's kernel width L
        coupling         conservative;   // conservative | paper (docs/coupler.md section 9)

    Every keyword but particles (and liggghtsScript with particles on) is
    optional, with the coupler's default (lecosim::coupler::ExchangeConfig,
    printed at start-up). An unknown keyword is a FatalIOError naming it and
    listing the valid ones; a model name the coupler does not know is one
    listing the valid names (the coupler's registries); a value out of range
    one naming the keyword and the range (ExchangeConfig::validate). Without
    the file the gas runs alone.

    The measurements moved out of this file: they are the function object
    bedMonitor of system/controlDict (bedMonitor.H); a `monitor` entry here is
    refused with that hint.

SourceFiles
    couplingSettings.C

\*---------------------------------------------------------------------------*/

#ifndef couplingSettings_H
#define couplingSettings_H

#include "fvCFD.H"

#include "lecosim/coupler/exchange.hpp"

namespace Foam
{

class couplingSettings
{
    //- constant/couplingProperties (empty when the file does not exist)
    IOdictionary dict_;

    //- Couple at all (off, or no file: the gas alone)
    bool particles_;

    //- The LIGGGHTS input script, an absolute path (empty with particles off)
    fileName liggghtsScript_;

    //- Everything the coupler's exchange takes, gas properties included
    lecosim::coupler::ExchangeConfig exchange_;

public:

    //- The keywords of couplingProperties
    static const wordList keywords;

    //- Reads and validates (collective only in that every rank reads the same file)
    couplingSettings
    (
        const fvMesh& mesh,
        const dimensionedScalar& rhoGas,
        const dimensionedScalar& muGas
    );

    //- Whether the particles are coupled at all
    bool particles() const { return particles_; }

    const fileName& liggghtsScript() const { return liggghtsScript_; }

    const lecosim::coupler::ExchangeConfig& exchange() const { return exchange_; }

    //- The dictionary (for FatalIOError context)
    const dictionary& dict() const { return dict_; }

    //- One line per setting, for the log
    std::string describe() const;
};

} // End namespace Foam

#endif
