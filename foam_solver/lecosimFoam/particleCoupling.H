/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Class
    Foam::particleCoupling

Description
    The gas-particle coupling of one gas step, in the order lecosimFoam.C calls
    it: the gas fraction of the particles' positions (updateGasFraction), the
    forces on the particles and the gas momentum source (updateExchange), the
    particles over the step (evolveParticles), and the restart file at write
    times (write). It translates between OpenFOAM fields and the flat arrays of
    lecosim's coupler (lecosim::coupler::Exchange); the physics is the
    coupler's.

    Its parts, one job each:
      couplingSettings   constant/couplingProperties, validated
      liggghtsHost       MPI, LIGGGHTS' communicator and session, restart files
      distributedExchange  the coupler's exchange where the particles are, its
                         fields to and from this rank's cells (uniformGridMap,
                         mpiHaloTransport)
      solverClocks       where the exchange and particle time goes

    Start-up checks: the particles' dimension (LIGGGHTS' `dimension`) against
    the mesh (2: one cell deep, front and back empty; 3: no empty patch, any
    number of cells in z), the mesh against the uniform grid, LIGGGHTS' box
    against the mesh, the gas step against LIGGGHTS' step.

    Parallel runs (mpirun -np N lecosimFoam -parallel, the mesh decomposed by
    decomposePar), couplingProperties particleDecomposition:
      slabs (default)  LIGGGHTS on every rank, its subdomains the gas's slabs of
                       whole rows (uniformGridMap::rowBlock; other decompositions
                       are refused); each rank couples its own particles with its
                       own cells (lecosim::coupler::BlockExchange), the halo rows'
                       sums and gas fields going to the neighbouring slabs only
                       (mpiHaloTransport, MPI point-to-point); nothing per
                       particle leaves a rank but what LIGGGHTS migrates.
      master           LIGGGHTS and the coupler on the master alone (fix
                       hardsphere/louge is serial): each step the ranks send their
                       cells' gas fields to the master in the order of the whole
                       uniform grid, the master runs the exchange, and sends each
                       rank the gas fraction and the momentum source of its cells.

    Published on the mesh registry as the particleSummary (particle count,
    energies, clamped cells, over all ranks: collective) that bedMonitor reads. Under -postProcess the
    particles are not started (the summary is 0).

SourceFiles
    particleCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef particleCoupling_H
#define particleCoupling_H

#include "fvCFD.H"
#include "particleSummary.H"

#include <memory>
#include <vector>

#include "lecosim/coupler/exchange.hpp"

namespace Foam
{

class couplingSettings;
class distributedExchange;
class liggghtsHost;
class solverClocks;

class particleCoupling
:
    public particleSummary
{
    const fvMesh& mesh_;

    const couplingSettings& settings_;

    solverClocks& clocks_;

    //- LIGGGHTS (null: particles off)
    std::unique_ptr<liggghtsHost> host_;

    //- The exchange and its fields to and from this rank's cells (null: particles off)
    std::unique_ptr<distributedExchange> exchange_;

    //- LIGGGHTS steps per gas step
    label particleStepsPerGasStep_;

    //- The slabs' cuts [m] from the gas decomposition (collective; particleDecomposition
    //  slabs in a parallel run), and their Info line
    std::vector<double> slabCuts() const;

    //- The local particles, null where LIGGGHTS does not run
    const lecosim::coupler::ParticlesView* particles();
    lecosim::coupler::ParticlesView particlesView_;

    //- FatalError unless the mesh suits particles of LIGGGHTS' dimension
    void checkMeshDimension() const;

    //- FatalError unless LIGGGHTS' box is the mesh's
    void checkBox() const;

public:

    //- Starts LIGGGHTS (unless particles off or -postProcess); collective
    particleCoupling
    (
        const fvMesh& mesh,
        const couplingSettings& settings,
        solverClocks& clocks
    );

    ~particleCoupling();

    //- Coupled at all
    bool active() const { return bool(host_); }

    //- Particles -> grid: the gas fraction of the current particle positions (collective)
    void updateGasFraction(volScalarField& gasFraction);

    //- Forces on the particles from the gas (U, the pressure gradient the particles feel:
    //  particlePressureGradient.H) and the gas momentum source, split into implicit
    //  coefficient and explicit part (collective)
    void updateExchange
    (
        const volVectorField& U,
        const volVectorField& pressureGradient,
        volScalarField& exchangeImplicit,
        volVectorField& exchangeExplicit
    );

    //- Advance the particles over one gas step with the forces last set; FatalError
    //  when a particle left the box (collective: counted over all ranks)
    void evolveParticles();

    //- At OpenFOAM's write times: the LIGGGHTS restart file <time>/liggghts.restart,
    //  from which a run started at that time continues
    void write();

    // particleSummary (collective: over all ranks)

        virtual label particleCount() const;
        virtual FixedList<scalar, 2> kineticEnergies() const;
        virtual label clampedCells() const;
};

} // End namespace Foam

#endif
