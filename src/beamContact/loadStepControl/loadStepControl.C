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
\*---------------------------------------------------------------------------*/

#include "loadStepControl.H"
#include "StringStream.H"
#include "mathematicalConstants.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The newton entries that are the load-step control's
const Foam::wordList controlKeywords
{
    "minDeltaT", "cutBackFactor", "growthFactor", "easyIterations",
    "maxRotationStep", "stopAtCriticalPoints"
};

//- A message on one line (for a comment line of newton.dat)
Foam::string oneLine(Foam::string s)
{
    for (char& c : s)
    {
        if (c == '\n')
        {
            c = ' ';
        }
    }
    return s;
}

//- t0 + n interval, exact to the last digit when t0 and interval are short
//- decimals (3 x 0.3 is 0.9, not 0.8999999999999999)
Foam::scalar multiple
(
    const Foam::scalar t0,
    const Foam::scalar interval,
    const Foam::scalar n
)
{
    Foam::scalar scale = 1;
    for (int digits = 0; digits <= 12; ++digits, scale *= 10)
    {
        const Foam::scalar a = std::round(t0*scale);
        const Foam::scalar b = std::round(interval*scale);
        if
        (
            std::abs(t0*scale - a) < 1e-6
         && std::abs(interval*scale - b) < 1e-6
        )
        {
            return (a + n*b)/scale;
        }
    }
    return t0 + n*interval;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::loadStepControl::stepSize(scalar& target) const
{
    const scalar t = runTime_.value();
    target = runTime_.endTime().value();

    if (writeInterval_ > 0)
    {
        // The write times of Time: startTime + k writeInterval
        const scalar t0 = runTime_.startTime().value();
        const scalar k = std::floor((t - t0)/writeInterval_ + 1e-6);
        target = min(target, multiple(t0, writeInterval_, k + 1));
    }

    // Shorter where a prescribed end rotation would turn by more than
    // maxRotationStep (exact for a linear table; a few passes otherwise,
    // then solveStep reports what is left as a failed step)
    const scalar span = target - t;
    scalar dt = min(nextDeltaT_, span);
    word patch;
    for (label pass = 0; pass < 10; ++pass)
    {
        const scalar turn =
            model_.prescribedRotationChange(t, t + dt, patch);
        if (turn <= maxRotationStep_)
        {
            break;
        }
        dt *= maxRotationStep_/turn;
    }

    // Evenly onto the target
    const scalar steps = max(1, std::ceil(span/dt - 1e-6));
    if (steps > 1)
    {
        target = -GREAT;
    }
    return span/steps;
}


Foam::string Foam::loadStepControl::solveStep(const scalar tPrevious)
{
    // An end rotation is known only modulo 2 pi from its rotation tensor:
    // a step must not turn a prescribed rotation by pi or more, or the
    // turn is lost (or taken the other way)
    word patch;
    const scalar turn =
        model_.prescribedRotationChange(tPrevious, runTime_.value(), patch);
    const scalar limit =
        adjust_ ? maxRotationStep_ : constant::mathematical::pi;
    if (adjust_ ? turn > (1 + 1e-6)*limit : turn >= limit)
    {
        OStringStream os;
        os  << "The rotation prescribed on patch " << patch << " turns by "
            << turn << " rad in the step from time " << tPrevious << " to "
            << runTime_.timeName() << ": ";
        if (adjust_)
        {
            os  << "more than maxRotationStep " << maxRotationStep_
                << " rad.";
        }
        else
        {
            os  << "a step must turn it by less than pi (an end rotation"
                << " is known only modulo 2 pi). Use smaller steps (deltaT)"
                << " or adjustTimeStep yes.";
        }
        return os.str();
    }

    // The step: Newton solves until the contact sets and multipliers hold
    // (a change of them starts a new solve)
    const scalar t = runTime_.value();
    newton_.start(model_, estimateEigenvalues());
    for (label solves = 1; ; ++solves)
    {
        if (!newton_.solve(model_, t, tPrevious))
        {
            // The cause, where a contact names it, before Newton's symptom
            const string cause(model_.contactDiagnosis());
            return
                cause.empty()
              ? newton_.failure(runTime_.timeName())
              : cause + ". (" + newton_.failure(runTime_.timeName()) + ")";
        }
        if (!newton_.contactChanged(model_))
        {
            break;
        }
        if (solves == maxSolves)
        {
            OStringStream os;
            os  << "The contact active sets and multipliers did not settle"
                << " at time " << runTime_.timeName() << " within "
                << maxSolves << " Newton solves (" << newton_.iterations()
                << " iterations). Take smaller steps, or check the contact"
                << " laws (a penalty far too small or too large?)";
            return os.str();
        }
    }
    return model_.contactFailure(t);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::loadStepControl::loadStepControl(Time& runTime, beamModel& model)
:
    runTime_(runTime),
    model_(model),
    newton_(newtonDict(model), model.beams().nCells(), controlKeywords),
    stopAtCriticalPoints_(false),
    criticalWarned_(false),
    adjust_(false),
    maxDeltaT_(GREAT),
    minDeltaT_(0),
    cutBackFactor_(0.5),
    growthFactor_(1),
    easyIterations_(0),
    maxRotationStep_(0),
    writeInterval_(-1),
    nextDeltaT_(runTime.deltaTValue()),
    cutBacks_(0),
    determinantSign_(0),
    convergedTime_(runTime.value()),
    compressedBeam_(),
    compression_(0),
    timeBefore_(runTime.value()),
    beamBefore_(),
    compressionBefore_(0),
    converged_(false),
    contacts_(model.nActiveContacts()),
    contactsBefore_(contacts_),
    compressionRatio_(0),
    eigenvalues_(),
    estimateTime_(runTime.value()),
    estimateBeam_(),
    estimateCompression_(0),
    statesSinceEstimate_(0),
    skip_(0),
    completing_(false),
    log_(),
    outputTimer_(),
    outputTime_(0),
    wallClock_()
{
    readControls();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::loadStepControl::loop()
{
    // Executes the function objects, which write their state into the time
    // written last: that time is complete then
    const bool running = runTime_.run();
    completeTime();
    if (!running)
    {
        return false;
    }

    // The time of the last converged state, restored after a failed try
    const TimeState converged(runTime_);
    cutBacks_ = 0;

    while (true)
    {
        scalar target = -GREAT;
        if (adjust_)
        {
            runTime_.setDeltaT(stepSize(target), false);
        }
        ++runTime_;

        // Exactly on the write time or endTime, and on the decimal sum of
        // the steps (0.5 + 0.05 is 0.55, not 0.54999999999999993 as
        // after ten steps of 0.05): the times of a restart are then those
        // of the straight run to the last bit
        const scalar t =
            target > -GREAT
          ? target
          : multiple(converged.value(), runTime_.deltaTValue(), 1);
        if (t != runTime_.value())
        {
            runTime_.setTime(t, runTime_.timeIndex());
        }
        Info<< "Time = " << runTime_.timeName() << nl;

        const string why(solveStep(converged.value()));

        // The step's predictor factorised the tangent at the last
        // converged state: a critical point passed before it stops the
        // run there (whether the step converged or not: a smaller step
        // cannot undo it)
        const string critical(criticalPoint());
        if (!critical.empty() && stopAtCriticalPoints_)
        {
            static_cast<TimeState&>(runTime_) = converged;
            model_.restoreState();
            stop(critical);
        }
        else if (!critical.empty() && !criticalWarned_)
        {
            // Once a run: a tangent near singular along the path (a
            // neutral mode) changes its sign from step to step
            criticalWarned_ = true;
            WarningInFunction
                << critical.c_str() << nl << "    (The run goes on along"
                << " the path; with stopAtCriticalPoints yes in the newton"
                << " dictionary of system/fvSolution it stops there. Later"
                << " critical points of this run are not warned of.)"
                << endl;
        }
        if (why.empty())
        {
            break;
        }

        const word failedTime(runTime_.timeName());
        const scalar failedStep = runTime_.deltaTValue();
        static_cast<TimeState&>(runTime_) = converged;
        model_.restoreState();

        if (!adjust_)
        {
            stop(why);
        }
        if (cutBackFactor_*failedStep < minDeltaT_)
        {
            OStringStream os;
            os  << why.c_str() << nl << "The step " << failedStep
                << " cannot be cut back by cutBackFactor " << cutBackFactor_
                << " without going below minDeltaT " << minDeltaT_ << ".";
            stop(os.str());
        }

        nextDeltaT_ = cutBackFactor_*failedStep;
        ++cutBacks_;
        log()
            << "# cut-back at time " << failedTime << ": deltaT "
            << failedStep << " -> " << nextDeltaT_ << ": "
            << oneLine(why).c_str() << endl;
        Info<< "    Cut back: deltaT " << failedStep << " -> " << nextDeltaT_
            << " (" << oneLine(why).c_str() << ")" << nl;
    }

    Info<< "    converged in " << newton_.iterations() << " iterations"
        << nl;

    model_.orthonormaliseRotations();
    model_.storeState();
    keepConvergedState();
    log()
        << runTime_.value() << ' ' << newton_.iterations() << ' '
        << newton_.residual() << ' ' << newton_.correction() << ' '
        << runTime_.deltaTValue() << ' ' << cutBacks_ << endl;

    if
    (
        adjust_
     && cutBacks_ == 0
     && newton_.firstIterations() <= easyIterations_
    )
    {
        nextDeltaT_ = min(growthFactor_*nextDeltaT_, maxDeltaT_);
    }
    return true;
}


// ************************************************************************* //
