/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Application
    lecosimFoam

Description
    Transient solver for the volume-averaged gas of a gas-solid fluidized bed
    (van Wachem et al. 2001, eqs. 21-22): incompressible gas of constant
    density rhoGas, gas fraction eps_g, PIMPLE pressure-velocity coupling in
    the manner of DPMFoam's continuous phase.

    The gas-particle momentum exchange enters semi-implicitly: an implicit
    coefficient K [kg/m3/s] (-K U on the cell) and an explicit part, so that
    the dense-bed time scale rhoGas eps_g / beta << dt stays stable.

    U is the interstitial gas velocity, p the pressure in Pa.

    One gas step: the particles give the gas fraction (gasFractionUpdate.H),
    the coupler the forces on the particles and the gas momentum source, the
    gas is solved (UEqn.H, pEqn.H), the particles move over the step with the
    forces of its start (explicit, as the paper), and the results are written.
    The measurements are function objects of system/controlDict (bedMonitor).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "gasPimpleControl.H"
#include "fixedValueFvPatchFields.H"
#include "dictionaryKeys.H"
#include "couplingSettings.H"
#include "particleCoupling.H"
#include "solverClocks.H"
#include "cellReconstruction.H"
#include "transportFlux.H"
#include "gasLog.H"

#include <cstdio>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for the volume-averaged gas of a gas-solid"
        " fluidized bed (van Wachem et al. 2001, eqs. 21-22)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    gasPimpleControl pimple(mesh);
    #include "createFields.H"
    pimple.setRelaxedField(p);

    Info<< "\nStarting time loop\n" << endl;

    // Wall and CPU time of the time loop and of its gas solution in clocks (particleCoupling
    // times the exchange and the particles; performanceSummary.H reports all at the end)
    label gasSteps = 0;
    const scalar startTime = runTime.value();
    gasLog stepLog(runTime);
    clocks.loop.start();

    while (runTime.run())
    {
        ++runTime;
        ++gasSteps;
        stepLog.beginStep(gasSteps);

        if (stepLog.logged())
        {
            Info<< "Time = " << runTime.timeName() << nl << endl;
        }

        #include "gasFractionUpdate.H"
        particles.updateExchange(U, particlePressureGradient, exchangeImplicit, exchangeExplicit);

        clocks.gas.start();

        // --- Pressure-velocity PIMPLE corrector loop
        while (stepLog.loop(pimple))
        {
            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }

        if (stepLog.logged())
        {
            #include "gasContinuityErrs.H"
        }
        #include "particlePressureGradient.H"
        clocks.gas.stop();

        // Particles over the same step, with the forces of this step (explicit, as the paper)
        particles.evolveParticles();

        runTime.write();
        particles.write();

        if (stepLog.logged())
        {
            runTime.printExecutionTime(Info);
        }
    }
    clocks.loop.stop();

    #include "performanceSummary.H"

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
