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
      uniformGridMap     this rank's cells in the whole grid, gather/scatter
      solverClocks       where the exchange and particle time goes

    Start-up checks: the particles' dimension (LIGGGHTS' `dimension`) against
    the mesh (2: one cell deep, front and back empty; 3: no empty patch, any
    number of cells in z), the mesh against the uniform grid, LIGGGHTS' box
    against the mesh, the gas step against LIGGGHTS' step.

    Parallel runs (mpirun -np N lecosimFoam -parallel, the mesh decomposed by
    decomposePar): the gas is solved on every rank; LIGGGHTS and the coupler
    run where liggghtsHost runs LIGGGHTS (the master). Each step the ranks send
    their cells' gas fields to the master in the order of the whole uniform
    grid, the master runs the exchange, and sends each rank the gas fraction
    and the momentum source of its cells back.

    Published on the mesh registry as the particleSummary (particle count,
    energies, clamped cells) that bedMonitor reads. Under -postProcess the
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

namespace lecosim
{
    namespace coupler { class Exchange; }
}

namespace Foam
{

class couplingSettings;
class liggghtsHost;
class solverClocks;
class uniformGridMap;

class particleCoupling
:
    public particleSummary
{
    const fvMesh& mesh_;

    const couplingSettings& settings_;

    solverClocks& clocks_;

    //- LIGGGHTS (null: particles off)
    std::unique_ptr<liggghtsHost> host_;

    //- This rank's cells in the whole grid (null: particles off)
    std::unique_ptr<uniformGridMap> gridMap_;

    //- The coupler's exchange, where LIGGGHTS runs
    std::unique_ptr<lecosim::coupler::Exchange> exchange_;

    //- LIGGGHTS steps per gas step
    label particleStepsPerGasStep_;

    //- The gas fields of the whole grid (where LIGGGHTS runs), 3 per cell
    std::vector<double> gridVelocity_, gridPressureGradient_, gridStressDivergence_;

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
    //  when a particle left the box
    void evolveParticles();

    //- At OpenFOAM's write times: the LIGGGHTS restart file <time>/liggghts.restart,
    //  from which a run started at that time continues
    void write();

    // particleSummary

        virtual label particleCount() const;
        virtual FixedList<scalar, 2> kineticEnergies() const;
        virtual label clampedCells() const;
};

} // End namespace Foam

#endif
