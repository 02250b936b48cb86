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
    Quasi-static or dynamic solver for geometrically exact (Simo-Reissner)
    beams in contact, discretised by cell-centred finite volumes. By
    default pseudo-time is the load parameter; with d2dt2Schemes Newmark
    or generalisedAlpha in system/fvSchemes (timeIntegrator.H) the beams
    have inertia and time is physical. Each time step is solved by
    Newton-Raphson on the fully coupled system of all beams and their
    contacts.

    Reads constant/beamProperties (with its optional contact dictionary:
    contactSettings.H, beamToBeamContact.H), 0/W, 0/Theta and the newton
    dictionary of system/fvSolution. A step that does not converge, or
    after which two beams have passed through each other, is cut back
    (adjustTimeStep yes) or writes the last converged state and stops
    with a non-zero exit status (loadStepControl).

Usage
    \b beamContactFoam [OPTION]

    Options: the standard ones (-case \<dir\>, -help, ...). Run beamMesh
    first. system/controlDict: startFrom/startTime (restart from any
    written time), endTime, deltaT (> 0, whole load steps from the start
    time to endTime, or the first step with adjustTimeStep yes: see
    loadStepControl.H), writeControl/writeInterval (the last step is always
    written), writeFormat, writePrecision (12 for exact restarts), and the
    libs entry for foamToVTK. The newton dictionary: newtonSolver.H and
    loadStepControl.H.
    Output per written time: W, Theta, beamForce, beamMoment and
    polyMesh/points, in a dynamic run also U and Omega, with contact also
    contactForce, contactGap and uniform/contactState; per step:
    postProcessing/<startTime>/beamEnds.dat, reactions.dat and newton.dat,
    in a dynamic run energy.dat, with contact also contacts.dat and
    contactSummary.dat. In parallel (mpirun -np N beamContactFoam
    -parallel after beamMesh, beamDecompose, decomposePar; README.md,
    "Parallel runs") the fields are in processorN/<time>, the
    postProcessing/ files written once by the master, as in serial.
    A time is complete or marked incomplete (<time>/incomplete, left by a
    run killed while writing it); startFrom latestTime moves incomplete
    times to <time>.incomplete with a warning (incompleteTimes.H). A
    restart continues from the exact time of <time>/uniform/time, not
    from the rounded name of the directory (uniformState.H).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sigFpe.H"
#include "beamModel.H"
#include "loadStepControl.H"
#include "parallelLog.H"
#include "incompleteTimes.H"
#include "uniformState.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Quasi-static or dynamic finite volume solver for geometrically"
        " exact (Simo-Reissner) beams in contact. By default pseudo-time is"
        " the load parameter; with d2dt2Schemes { default Newmark; } (or"
        " generalisedAlpha rhoInf) in system/fvSchemes the beams have"
        " inertia and time is physical. Each step is solved by"
        " Newton-Raphson on the coupled system of all beams and their"
        " contacts. In parallel (-parallel, after beamMesh, beamDecompose"
        " and decomposePar) each rank assembles the rows of its part of the"
        " cells; the coupled system is solved on the master (blockLU) or"
        " distributed (schurComplement, petsc)."
    );
    argList::addNote("");
    argList::addNote
    (
        "Reads constant/beamProperties (beams, optional contact), 0/W and"
        " 0/Theta (end conditions on <beam>_start, <beam>_end), optional"
        " 0/U and 0/Omega (initial velocities of a dynamic run), the newton"
        " dictionary of system/fvSolution and system/controlDict (endTime"
        " is the full load, deltaT the step; adjustTimeStep, maxDeltaT)."
        " Run beamMesh first."
    );
    argList::addNote("");
    argList::addNote
    (
        "Writes per written time W, Theta, beamForce, beamMoment,"
        " polyMesh/points, uniform/beamState (dynamic runs also U, Omega;"
        " with contact also"
        " contactForce, contactGap, uniform/contactState); per step"
        " postProcessing/<startTime>/beamEnds.dat (end values), reactions.dat"
        " (support reactions), newton.dat (iterations), energy.dat (dynamic"
        " runs: energies and momenta), with contact"
        " contacts.dat and contactSummary.dat. The log lists every Newton"
        " iteration, also as 'Newton:  Solving for R, ...' lines for"
        " foamLog. README.md has the details."
    );
    #include "setRootCase.H"

    // A parallel run reads processorN/ of every rank (OpenFOAM's own
    // message for a missing one is about start times)
    if (Pstream::parRun() && !isDir(args.path()))
    {
        FatalErrorInFunction
            << "The directory " << args.path() << " of rank "
            << Pstream::myProcNo() << " is missing: run beamMesh,"
            << " beamDecompose and decomposePar with numberOfSubdomains "
            << Pstream::nProcs() << " in system/decomposeParDict first"
            << nl << exit(FatalError);
    }

    // A time that a killed run left incomplete: moved aside with startFrom
    // latestTime, an error as the start time, before Time reads it
    incompleteTimes::skip(args);

    #include "createTime.H"

    // A restart continues from the exact time of the run it restarts, not
    // from the time of the directory's name
    uniformState::exactStartTime(runTime);

    #include "createMesh.H"

    // Non-finite numbers are detected and reported (bad input, a failed
    // load step), not trapped as a signal that ends the run
    sigFpe::unset();

    beamModel beams(mesh);
    loadStepControl loadSteps(runTime, beams);

    Info<< "\nStarting time loop\n" << endl;

    // Under mpirun: the master's log written once per step, not per line
    parallelLog log(Pstream::parRun());

    while (loadSteps.loop())
    {
        loadSteps.write();

        runTime.printExecutionTime(Info);
    }

    loadSteps.printTimes();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
