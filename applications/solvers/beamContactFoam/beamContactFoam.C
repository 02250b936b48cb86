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
    Quasi-static solver for geometrically exact (Simo-Reissner) beams,
    discretised by cell-centred finite volumes. Pseudo-time is the load
    parameter: each time step is solved by Newton-Raphson on the fully
    coupled system of all beams.

    Reads constant/beamProperties, 0/W, 0/Theta and the newton dictionary
    of system/fvSolution. A step that does not converge writes the last
    converged state and stops with a non-zero exit status.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "beamModel.H"
#include "newtonSolver.H"
#include "clockTime.H"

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

    beamModel beams(mesh);
    newtonSolver newton(mesh.solutionDict().subDict("newton"));

    clockTime outputTimer;
    scalar outputTime = 0;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        const scalar lastTime = runTime.value();
        const label lastIndex = runTime.timeIndex();

        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl;

        if (!newton.solve(beams, runTime.value()))
        {
            const word failedTime(runTime.timeName());
            runTime.setTime(lastTime, lastIndex);
            beams.restoreState();

            const bool converged = lastIndex > runTime.startTimeIndex();
            if (converged)
            {
                beams.updateFields();
                runTime.writeNow();
                beams.writePoints();
            }

            if (newton.singular())
            {
                FatalErrorInFunction
                    << "Singular linear system at time " << failedTime
                    << ", Newton iteration " << newton.iterations()
                    << " (|R| = " << newton.residual() << "). Is every"
                    << " beam held against rigid-body motion (prescribed"
                    << " displacement and rotation at an end)?" << nl;
            }
            else
            {
                FatalErrorInFunction
                    << "Newton did not converge at time " << failedTime
                    << " within " << newton.maxIterations()
                    << " iterations (last |R| = " << newton.residual()
                    << ", |phi| = " << newton.correction() << ")." << nl;
            }
            FatalError
                << (converged ? "Wrote" : "Nothing written: the start time"
                    " holds") << " the last converged state, time "
                << runTime.timeName() << nl
                << exit(FatalError);
        }

        Info<< "    converged in " << newton.iterations() << " iterations"
            << nl;

        outputTimer.timeIncrement();
        beams.storeState();
        beams.writeEnds();
        newton.writeLog(runTime);

        // Fields for writing, and for function objects at every step
        if (runTime.writeTime() || runTime.functionObjects().size())
        {
            beams.updateFields();
        }
        if (runTime.writeTime())
        {
            runTime.write();
            beams.writePoints();
        }
        outputTime += outputTimer.timeIncrement();

        runTime.printExecutionTime(Info);
    }

    Info().precision(3);
    Info<< "Wall-clock time: assembly " << newton.assemblyTime()
        << " s, linear solver " << newton.solveTime()
        << " s, output " << outputTime << " s, total "
        << wallClock.elapsedTime() << " s" << nl;

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
