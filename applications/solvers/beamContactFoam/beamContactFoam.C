/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | beamContact: finite volume beams in contact
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 beamContact developers
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of beamContact, built on OpenFOAM, and is distributed
    under the GNU General Public License version 3 or later.
Application
    beamContactFoam

Group
    grpSolidMechanicsSolvers

Description
    Quasi-static solver for geometrically exact (Simo-Reissner) beams in
    contact, discretised by cell-centred finite volumes. Pseudo-time is
    the load parameter: each time step is solved by Newton-Raphson on the
    fully coupled system of all beams and their contacts.

    Reads constant/beamProperties (with its optional contact dictionary:
    beamContactModel.H), 0/W, 0/Theta and the newton dictionary of
    system/fvSolution. A step that does not converge, or after which two
    beams have passed through each other, writes the last converged state
    and stops with a non-zero exit status.

Usage
    \b beamContactFoam [OPTION]

    Options: the standard ones (-case \<dir\>, -help, ...). Run beamMesh
    first. system/controlDict: startFrom/startTime (restart from any
    written time), endTime, deltaT (> 0, whole load steps from the start
    time to endTime), writeControl/writeInterval (the last step is always
    written), writeFormat, writePrecision (12 for exact restarts), and the
    libs entry for foamToVTK. The newton dictionary: newtonSolver.H.
    Output per written time: W, Theta, beamForce, beamMoment and
    polyMesh/points, with contact also contactForce, contactGap and
    uniform/contactState; per step: postProcessing/<startTime>/beamEnds.dat
    and newton.dat, with contact also contacts.dat and contactSummary.dat.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "beamModel.H"
#include "newtonSolver.H"
#include "clockTime.H"
#include "dictionaryChecks.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Pseudo-time is the load parameter: deltaT must be positive and step
//- from the start time exactly onto endTime, or the full load is missed
void checkLoadSteps(const Foam::Time& runTime)
{
    using namespace Foam;

    const scalar dt = runTime.deltaTValue();
    const scalar span = runTime.endTime().value() - runTime.value();
    const scalar steps = span/dt;

    if (!(dt > 0) || std::abs(steps - std::round(steps)) > 1e-6*(1 + steps))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "Entry 'deltaT' " << dt << " in dictionary "
            << runTime.controlDict().name() << " must be positive and"
            << " divide endTime - startTime = " << span << " (from time "
            << runTime.timeName() << ") into whole load steps" << nl
            << exit(FatalIOError);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Quasi-static finite volume solver for Simo-Reissner beams"
    );
    argList::noParallel();

    const clockTime wallClock;

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    checkLoadSteps(runTime);

    beamModel beams(mesh);
    // fvSolution: the newton dictionary (and OpenFOAM's usual entries)
    dictionaryChecks::checkKeywords
    (
        mesh.solutionDict(),
        {"newton", "solvers", "relaxationFactors"}
    );
    newtonSolver newton
    (
        dictionaryChecks::subDict(mesh.solutionDict(), "newton")
    );

    clockTime outputTimer;
    scalar outputTime = 0;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        const scalar lastTime = runTime.value();
        const label lastIndex = runTime.timeIndex();

        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl;

        if (!newton.solve(beams, runTime.value(), lastTime))
        {
            const word failedTime(runTime.timeName());
            runTime.setTime(lastTime, lastIndex);
            beams.restoreState();

            const bool converged = lastIndex > runTime.startTimeIndex();
            if (converged)
            {
                beams.updateFields();
                runTime.writeNow();
                beams.write();
            }

            FatalErrorInFunction
                << newton.failure(failedTime).c_str() << nl
                << (converged ? "Wrote" : "Nothing written: the start time"
                    " holds") << " the last converged state, time "
                << runTime.timeName() << nl
                << exit(FatalError);
        }

        Info<< "    converged in " << newton.iterations() << " iterations"
            << nl;

        outputTimer.timeIncrement();
        beams.storeState();
        beams.writeStep();
        newton.writeLog(runTime);

        // Fields for writing, and for function objects at every step; the
        // last step is always written
        const bool last =
            runTime.value()
         > runTime.endTime().value() - 0.5*runTime.deltaTValue();
        const bool write = runTime.writeTime() || last;
        if (write || runTime.functionObjects().size())
        {
            beams.updateFields();
        }
        if (write)
        {
            runTime.writeNow();
            beams.write();
        }
        outputTime += outputTimer.timeIncrement();

        runTime.printExecutionTime(Info);
    }

    Info().precision(3);
    Info<< "Wall-clock time: assembly " << newton.assemblyTime() << " s";
    if (beams.contact().valid())
    {
        Info<< " (contact search " << beams.contactSearchTime() << " s)";
    }
    Info<< ", linear solver " << newton.solveTime()
        << " s, output " << outputTime << " s, total "
        << wallClock.elapsedTime() << " s" << nl;

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
