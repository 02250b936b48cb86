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
#include "dictionaryChecks.H"
#include "postProcessingFile.H"
#include "IOdictionary.H"
#include "Switch.H"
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
    "maxRotationStep"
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

//- The IOobject of <time>/uniform/loadStep
Foam::IOobject loadStepIO(const Foam::Time& runTime, const bool read)
{
    return Foam::IOobject
    (
        "loadStep",
        runTime.timeName(),
        "uniform",
        runTime,
        read ? Foam::IOobject::READ_IF_PRESENT : Foam::IOobject::NO_READ,
        Foam::IOobject::NO_WRITE,
        false
    );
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

const Foam::dictionary& Foam::loadStepControl::newtonDict
(
    const beamModel& model
)
{
    // fvSolution: the newton dictionary and OpenFOAM's usual entries
    const dictionary& fvSolution = model.mesh().solutionDict();
    dictionaryChecks::checkKeywords
    (
        fvSolution,
        {"newton", "solvers", "relaxationFactors"}
    );
    return dictionaryChecks::subDict(fvSolution, "newton");
}


void Foam::loadStepControl::readControls()
{
    const dictionary& controlDict = runTime_.controlDict();
    const scalar t0 = runTime_.value();
    const scalar span = runTime_.endTime().value() - t0;
    const scalar dt = runTime_.deltaTValue();

    adjust_ = controlDict.getOrDefault<Switch>("adjustTimeStep", false);

    if (!adjust_)
    {
        // Pseudo-time is the load parameter: a fixed deltaT must step from
        // the start time exactly onto endTime, or the full load is missed
        const scalar steps = span/dt;
        if
        (
            !(dt > 0)
         || std::abs(steps - std::round(steps)) > 1e-6*(1 + steps)
        )
        {
            FatalIOErrorInFunction(controlDict)
                << "Entry 'deltaT' " << dt << " in dictionary "
                << controlDict.name() << " must be positive and divide"
                << " endTime - startTime = " << span << " (from time "
                << runTime_.timeName() << ") into whole load steps, or"
                << " set 'adjustTimeStep yes'" << nl
                << exit(FatalIOError);
        }
        return;
    }

    if (!(dt > 0))
    {
        FatalIOErrorInFunction(controlDict)
            << "Entry 'deltaT' in dictionary " << controlDict.name()
            << " must be positive, found " << dt << nl
            << exit(FatalIOError);
    }
    maxDeltaT_ = dictionaryChecks::getPositiveOrDefault
    (
        controlDict,
        "maxDeltaT",
        max(span, dt)
    );

    const dictionary& dict = newtonDict(model_);
    minDeltaT_ = dictionaryChecks::getPositiveOrDefault
    (
        dict,
        "minDeltaT",
        1e-6*runTime_.endTime().value()
    );
    cutBackFactor_ = dict.getOrDefault<scalar>("cutBackFactor", 0.5);
    growthFactor_ = dict.getOrDefault<scalar>("growthFactor", 1.5);
    easyIterations_ = dict.getOrDefault<label>("easyIterations", 6);
    maxRotationStep_ = dictionaryChecks::getPositiveOrDefault
    (
        dict,
        "maxRotationStep",
        0.25*constant::mathematical::pi
    );
    if
    (
        !(cutBackFactor_ > 0 && cutBackFactor_ < 1)
     || !(growthFactor_ >= 1 && growthFactor_ < GREAT)
     || easyIterations_ <= 0
     || !(maxRotationStep_ < constant::mathematical::pi)
    )
    {
        FatalIOErrorInFunction(dict)
            << "In dictionary " << dict.name() << ": 'cutBackFactor' "
            << cutBackFactor_ << " must lie in (0, 1), 'growthFactor' "
            << growthFactor_ << " must be >= 1 and 'easyIterations' "
            << easyIterations_ << " positive, 'maxRotationStep' "
            << maxRotationStep_ << " below pi" << nl
            << exit(FatalIOError);
    }

    // The first step: deltaT, or the next step of the run restarted from
    nextDeltaT_ = dt;
    IOdictionary loadStep(loadStepIO(runTime_, true));
    loadStep.readIfPresent("deltaT", nextDeltaT_);
    nextDeltaT_ = min(nextDeltaT_, maxDeltaT_);
}


Foam::scalar Foam::loadStepControl::stepSize(scalar& target) const
{
    const dictionary& controlDict = runTime_.controlDict();
    const scalar t = runTime_.value();
    target = runTime_.endTime().value();

    const word writeControl
    (
        controlDict.getOrDefault<word>("writeControl", "timeStep")
    );
    if (writeControl == "adjustableRunTime" || writeControl == "adjustable")
    {
        // The write times of Time: startTime + k writeInterval
        const scalar t0 = runTime_.startTime().value();
        const scalar interval = controlDict.get<scalar>("writeInterval");
        const scalar k = std::floor((t - t0)/interval + 1e-6);
        target = min(target, multiple(t0, interval, k + 1));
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


void Foam::loadStepControl::writeTime() const
{
    bool ok = runTime_.writeNow();
    model_.write();
    if (adjust_)
    {
        IOdictionary loadStep(loadStepIO(runTime_, false));
        loadStep.add("deltaT", nextDeltaT_);
        ok = loadStep.regIOobject::write() && ok;
    }
    if (!ok)
    {
        FatalErrorInFunction
            << "Cannot write time " << runTime_.timeName() << " to "
            << runTime_.timePath() << " (is the directory writable?)" << nl
            << exit(FatalError);
    }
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

    if (newton_.solve(model_, runTime_.value(), tPrevious))
    {
        return string();
    }
    return newton_.failure(runTime_.timeName());
}


Foam::OFstream& Foam::loadStepControl::log()
{
    if (!log_.valid())
    {
        log_ = postProcessingFile
        (
            runTime_,
            "newton.dat",
            "# time iterations residual correction deltaT cutBacks"
        );
    }
    return log_();
}


void Foam::loadStepControl::stop(const string& why)
{
    const bool converged = runTime_.timeIndex() > runTime_.startTimeIndex();
    if (converged)
    {
        model_.updateFields();
        writeTime();
    }

    printTimes();
    FatalErrorInFunction
        << why.c_str() << nl
        << (converged ? "Wrote" : "Nothing written: the start time holds")
        << " the last converged state, time " << runTime_.timeName() << nl
        << exit(FatalError);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::loadStepControl::loadStepControl(Time& runTime, beamModel& model)
:
    runTime_(runTime),
    model_(model),
    newton_(newtonDict(model), controlKeywords),
    adjust_(false),
    maxDeltaT_(GREAT),
    minDeltaT_(0),
    cutBackFactor_(0.5),
    growthFactor_(1),
    easyIterations_(0),
    maxRotationStep_(0),
    nextDeltaT_(runTime.deltaTValue()),
    cutBacks_(0),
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
    if (!runTime_.run())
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
        if (target > -GREAT)
        {
            // Exactly on the write time or endTime, whatever the round-off
            // of the sum of the steps
            runTime_.setTime(target, runTime_.timeIndex());
        }
        Info<< "Time = " << runTime_.timeName() << nl;

        const string why(solveStep(converged.value()));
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

    model_.storeState();
    log()
        << runTime_.value() << ' ' << newton_.iterations() << ' '
        << newton_.residual() << ' ' << newton_.correction() << ' '
        << runTime_.deltaTValue() << ' ' << cutBacks_ << endl;

    if
    (
        adjust_
     && cutBacks_ == 0
     && newton_.iterations() <= easyIterations_
    )
    {
        nextDeltaT_ = min(growthFactor_*nextDeltaT_, maxDeltaT_);
    }
    return true;
}


void Foam::loadStepControl::write()
{
    outputTimer_.timeIncrement();
    model_.writeStep();

    // Fields for writing, and for function objects at every step; the
    // last step is always written
    const bool last =
        runTime_.value()
      > runTime_.endTime().value() - 0.5*runTime_.deltaTValue();
    const bool write = runTime_.writeTime() || last;
    if (write || runTime_.functionObjects().size())
    {
        model_.updateFields();
    }
    if (write)
    {
        writeTime();
    }
    outputTime_ += outputTimer_.timeIncrement();
}


void Foam::loadStepControl::printTimes() const
{
    const label precision = Info().precision(3);
    Info<< "Wall-clock time: assembly " << newton_.assemblyTime() << " s";
    if (model_.contact().valid())
    {
        Info<< " (contact search " << model_.contactSearchTime() << " s)";
    }
    Info<< ", linear solver " << newton_.solveTime()
        << " s, output " << outputTime_ << " s, total "
        << wallClock_.elapsedTime() << " s" << nl;
    Info().precision(precision);
}


// ************************************************************************* //
