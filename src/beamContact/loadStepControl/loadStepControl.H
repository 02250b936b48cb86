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
Class
    Foam::loadStepControl

Description
    The pseudo-time (load) loop of beamContactFoam, in the spirit of
    simpleControl::loop(): each loop() solves the next load step by Newton
    (newtonSolver, whose first iteration is the predictor and whose last
    ones hold the augmented Lagrangian updates and the active-set checks)
    and stores the converged state.

    With adjustTimeStep no (the default) deltaT is fixed and must divide
    endTime - startTime into whole steps; a step that fails ends the run,
    as does one that turns a prescribed end rotation by pi or more (an end
    rotation is known only modulo 2 pi: the turn would be lost).

    With adjustTimeStep yes, deltaT is the first step. A step that fails
    (no convergence within maxIterations, a singular or non-finite system,
    divergence, a contact pass-through, an end rotation that does not
    converge) is retried from the last converged state with the step times
    cutBackFactor; after a step without a cut-back whose Newton solve
    first converged within easyIterations iterations the next step is
    growthFactor times larger, up to maxDeltaT. (Counted to the first
    converged state: the iterations after it, for changes of the contact
    set and multiplier updates, do not grow with the step as the
    nonlinearity of the step does; an augmented Lagrangian step takes
    tens of them whatever its size.) Steps end exactly on endTime and, with
    writeControl adjustableRunTime, on the write times (a step is shortened
    for that, the next one is not), and a step that would turn a
    prescribed end rotation by maxRotationStep or more is shortened before
    it is tried. Below minDeltaT the run stops.

    The sign of the determinant of the tangent at each converged state
    is read from the factors of the next step's first Newton iteration,
    the predictor, which is assembled at that state (no extra
    factorisation; a step converged by the predictor has no other). A
    change between two consecutive converged states says that the load
    path passed a critical point between them, where the tangent is
    singular: a bifurcation (the buckling of a compressed beam) or a limit
    point (a snap). An even number of eigenvalues crossing zero together
    (a round or square section buckling in two planes at once, a double
    eigenvalue) leaves the sign as it was: where a beam carries a
    compressive axial force of at least criticalCompression (0.5) times
    pi^2 EI/(4 L^2), the buckling load of a cantilever of its length (EI
    the smaller bending stiffness; a beam held in any other way buckles
    later), the predictor also estimates the eigenvalues of smallest
    magnitude of the tangent (tangentEigenvalues: block inverse iteration
    with its factors, back substitutions only), and a change of the
    number of them with a negative real part by an even number, with the
    sign unchanged, is such a crossing (counted among the estimates below
    the largest estimate of both states: an eigenvalue that enters or
    leaves the estimated ones is not one that crosses). The estimates are
    compared with the last ones, made 1 to maxSkip (8) converged states
    before: the next comes after a quarter of the states the estimates
    need to reach zero at their rate since the last, and at every change
    of the active contacts (the interval named is then up to 8 steps
    long where they do not approach zero). A warning names
    it (the run goes on along the path); with stopAtCriticalPoints yes
    the run stops at the later of the two states (no cut-back: a smaller
    step cannot undo it), naming the time interval, the beam with the
    largest compressive axial force and that force, and what helps (a
    small imperfection to follow the buckled branch, or dynamics). Not
    seen: a critical point passed in the last step of a run, a double
    eigenvalue crossing where no beam is in compression (a twisted round
    rod), and a change between two states with different numbers of
    active contacts (the tangent jumps with a contact that comes or goes,
    and its sign may change with the jump: such a pair is not compared).
    Only the converged states of the run are compared: the start time's
    state need not be in equilibrium (arcOnBeam's beams touch there with a
    contact force, and the sign changes in its first step with no load
    changed). The stop is opt-in: arcOnBeam passes a real critical point,
    the arch's buckling out of its plane at t = 0.53, and goes on along
    its plane (tutorials/lineContact/arcOnBeam/README.md).
    A run that stops writes the last converged state (unless that is the
    start time) and exits with a FatalError naming the cause.

    Per step postProcessing/<startTime>/newton.dat gets a row (time,
    Newton iterations, last |R| and |phi|, the step deltaT and the number
    of cut-backs before it converged) and a comment line per cut-back
    (time tried, step, cause). Each written time gets uniform/loadStep
    with the step that would come next, from which a restart continues.
    A time is written complete or marked incomplete (incompleteTimes.H).

Usage
    system/controlDict:
    \table
        Property       | Description                          | Required | Default
        adjustTimeStep | automatic load-step control (switch) | no       | no
        maxDeltaT      | largest step (> 0)                   | no       | 10 deltaT, at most endTime - startTime
    \endtable

    The default maxDeltaT is ten times the first step (the deltaT of
    controlDict, also on a restart): growthFactor 1.5 reaches it after six
    easy steps. A first step chosen small says the load path is hard at
    its start; without a bound the step grows on until a step fails and
    is cut back, which costs the failed Newton iterations. Set maxDeltaT
    for larger steps.

    Sub-dictionary \c newton of system/fvSolution (with the entries of
    newtonSolver), used with adjustTimeStep yes:
    \table
        Property       | Description                          | Required | Default
        minDeltaT      | smallest step before the run stops (> 0) | no   | 1e-6 endTime
        cutBackFactor  | step factor after a failure, in (0, 1) | no     | 0.5
        growthFactor   | step factor after an easy step (>= 1) | no      | 1.5
        easyIterations | Newton iterations to the first converged state of an easy step (> 0) | no | 6
        maxRotationStep | largest turn of a prescribed end rotation in a step (rad, < pi) | no | pi/4
    \endtable
    and, whatever adjustTimeStep:
    \table
        Property       | Description                          | Required | Default
        stopAtCriticalPoints | stop where the sign of det of the tangent changes or eigenvalues cross zero in pairs (switch; else a warning) | no | no
    \endtable

    Example:
    \verbatim
    // system/controlDict
    deltaT          1;
    adjustTimeStep  yes;
    maxDeltaT       0.1;
    writeControl    adjustableRunTime;
    writeInterval   0.25;

    // system/fvSolution
    newton
    {
        relativeTolerance   1e-8;
        minDeltaT           1e-4;
    }
    \endverbatim

SourceFiles
    loadStepControl.C
    loadStepControlCriticalPoints.C
    loadStepControlIO.C

\*---------------------------------------------------------------------------*/

#ifndef loadStepControl_H
#define loadStepControl_H

#include "newtonSolver.H"
#include "Time.H"
#include "OFstream.H"
#include "autoPtr.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class loadStepControl Declaration
\*---------------------------------------------------------------------------*/

class loadStepControl
{
    //- Newton solves of a step (one, and one more per change of the
    //- contact sets or multipliers)
    static const label maxSolves = 200;

    //- Default maxDeltaT: this times the first step (deltaT)
    static constexpr scalar maxDeltaTFactor = 10;

    //- compressionRatio_ from which the eigenvalues of smallest magnitude
    //- of the tangent are estimated (a double eigenvalue crossing zero)
    static constexpr scalar criticalCompression = 0.5;

    //- Most converged states from one estimate to the next
    static const label maxSkip = 8;


    // Private Data

        Time& runTime_;

        beamModel& model_;

        newtonSolver newton_;

        //- Stop at a critical point passed (newton stopAtCriticalPoints)?
        bool stopAtCriticalPoints_;

        //- Has a critical point been warned of (once a run)?
        bool criticalWarned_;

        //- adjustTimeStep and its entries
        bool adjust_;
        scalar maxDeltaT_;
        scalar minDeltaT_;
        scalar cutBackFactor_;
        scalar growthFactor_;
        label easyIterations_;
        scalar maxRotationStep_;

        //- writeInterval with writeControl adjustableRunTime (its write
        //- times are hit), else -1
        scalar writeInterval_;

        //- The step to try next
        scalar nextDeltaT_;

        //- Cut-backs before the last step converged
        label cutBacks_;

        //- Sign of the determinant of the tangent at the last converged
        //- state whose sign is known (0: none yet)
        label determinantSign_;

        //- Time of the last converged state, the beam with the largest
        //- compressive axial force there and that force (N, > 0 in
        //- compression; 0 unknown), and the same for the state before
        scalar convergedTime_;
        word compressedBeam_;
        scalar compression_;
        scalar timeBefore_;
        word beamBefore_;
        scalar compressionBefore_;

        //- Has a step of this run converged (the states compared)?
        bool converged_;

        //- Active contacts at the last converged state and the one before
        label contacts_;
        label contactsBefore_;

        //- The largest ratio of a beam's compressive axial force to the
        //- buckling load of a cantilever of its length, pi^2 EI/(4 L^2)
        //- (EI the smaller bending stiffness), at the last converged state:
        //- from criticalCompression on, the next step estimates the
        //- eigenvalues of smallest magnitude of the tangent there
        scalar compressionRatio_;

        //- The last estimates (empty: none, or the gate closed since),
        //- the time, the most compressed beam and its force of their
        //- state, and the converged states since
        scalarField eigenvalues_;
        scalar estimateTime_;
        word estimateBeam_;
        scalar estimateCompression_;
        label statesSinceEstimate_;

        //- Converged states to pass before the next estimate (<= 0: at
        //- the next)
        label skip_;

        //- The time written last is still marked incomplete: the function
        //- objects write their state into it at the next run()
        bool completing_;

        //- postProcessing/<startTime>/newton.dat (opened when first used)
        autoPtr<OFstream> log_;

        //- Wall-clock seconds of writing
        clockTime outputTimer_;
        scalar outputTime_;

        //- Wall clock since construction (the start of the run)
        const clockTime wallClock_;


    // Private Member Functions

        //- The newton dictionary of system/fvSolution
        static const dictionary& newtonDict(const beamModel& model);

        //- The beam with the largest compressive axial force -n.d1 (over
        //- its cells, d1 the cell's director Lambda E1), that force and
        //- the largest ratio of a beam's compression to pi^2 EI/(4 L^2)
        void largestCompression
        (
            word& beamName,
            scalar& N,
            scalar& ratio
        ) const;

        //- After a step converged: keep its time and largest compression
        //- (and those of the state before)
        void keepConvergedState();

        //- Estimate the eigenvalues at the last converged state? (A
        //- beam compressed to criticalCompression, and the states to
        //- skip passed or the active contacts changed)
        bool estimateEigenvalues() const;

        //- After a step was tried: a message if the sign of the
        //- determinant of the tangent at the last converged state (from
        //- the step's predictor) differs from that of the state before,
        //- or if the number of negative eigenvalues among those of
        //- smallest magnitude changed by an even number (a critical point
        //- passed between them), else empty; keeps the sign and the number
        string criticalPoint();

        //- Read the adjustTimeStep entries; check a fixed deltaT
        void readControls();

        //- The step from the current time: nextDeltaT_ shortened to end on
        //- endTime and, with writeControl adjustableRunTime, on the next
        //- write time (evenly: no sliver of a step before it), and so
        //- that no prescribed end rotation turns by maxRotationStep;
        //- target is the time the step ends on exactly, or -GREAT
        scalar stepSize(scalar& target) const;

        //- Solve the step from tPrevious to the current time: empty if
        //- it converged, else why not
        string solveStep(const scalar tPrevious);

        //- Write the fields, the points, the contact state and (with
        //- adjustTimeStep) uniform/loadStep, the next step, after the
        //- marker of an incomplete time (incompleteTimes); FatalError if
        //- they cannot be written
        void writeTime();

        //- Remove the marker of the time written last, once everything of
        //- it is written (the function objects' state too)
        void completeTime();

        //- newton.dat, opened at the first use
        OFstream& log();

        //- Write the last converged state (unless it is the start time)
        //- and stop with why
        void stop(const string& why);


public:

    // Constructors

        //- Construct for the model, reading system/controlDict and the
        //- newton dictionary of system/fvSolution
        loadStepControl(Time& runTime, beamModel& model);

        //- No copy construct
        loadStepControl(const loadStepControl&) = delete;


    // Member Functions

        //- Solve the next load step (with cut-backs) and store it as the
        //- converged state; false once endTime is reached
        bool loop();

        //- Write the fields at a write time and at the last step (and
        //- update them for function objects at every step)
        void write();

        //- Print the wall-clock times of assembly, contact search, linear
        //- solver, output and in total (also when the run stops); in a
        //- parallel run with eachRank also each rank's (gathered on the
        //- master: a collective, so not where the run stops)
        void printTimes(const bool eachRank = true) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
