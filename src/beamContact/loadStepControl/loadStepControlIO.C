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
#include "uniformState.H"
#include "incompleteTimes.H"
#include "Switch.H"
#include "mathematicalConstants.H"

#include <cmath>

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
    stopAtCriticalPoints_ =
        newtonDict(model_).getOrDefault<Switch>("stopAtCriticalPoints", false);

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

    // Default largest step: maxDeltaTFactor times the first one (deltaT of
    // controlDict, also on a restart, whose Time has the last step), at
    // most the rest of the run: a step is not let grow from a deltaT
    // chosen small to a large part of the run (from which it would
    // likely be cut back again)
    const scalar firstDeltaT =
        dictionaryChecks::getPositive(controlDict, "deltaT");
    maxDeltaT_ = dictionaryChecks::getPositiveOrDefault
    (
        controlDict,
        "maxDeltaT",
        min(maxDeltaTFactor*firstDeltaT, max(span, dt))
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

    const word writeControl
    (
        controlDict.getOrDefault<word>("writeControl", "timeStep")
    );
    if (writeControl == "adjustableRunTime" || writeControl == "adjustable")
    {
        writeInterval_ =
            dictionaryChecks::getPositive(controlDict, "writeInterval");
    }

    // The first step: deltaT, or the next step of the run restarted from
    nextDeltaT_ = dt;
    dictionary loadStep;
    if (uniformState::read(runTime_, "loadStep", loadStep))
    {
        loadStep.readIfPresent("deltaT", nextDeltaT_);
    }
    nextDeltaT_ = min(nextDeltaT_, maxDeltaT_);
}


void Foam::loadStepControl::writeTime()
{
    // Complete or marked incomplete: the marker goes in first and out last,
    // when every file of the time is closed (completeTime, incompleteTimes.H)
    bool ok = incompleteTimes::beginWrite(runTime_);
    completing_ = true;
    ok = runTime_.writeNow() && ok;
    model_.write();
    if (adjust_)
    {
        ok =
            uniformState::write
            (
                uniformState::io(runTime_, "loadStep", false),
                [this](Ostream& os) { os.writeEntry("deltaT", nextDeltaT_); }
            )
         && ok;
    }
    if (!ok)
    {
        FatalErrorInFunction
            << "Cannot write time " << runTime_.timeName() << " to "
            << runTime_.timePath() << " (is the directory writable?)" << nl
            << exit(FatalError);
    }
}


void Foam::loadStepControl::completeTime()
{
    if (completing_ && !incompleteTimes::endWrite(runTime_))
    {
        FatalErrorInFunction
            << "Cannot remove " << incompleteTimes::marker << " from time "
            << runTime_.timeName() << " in " << runTime_.timePath()
            << " (is the directory writable?)" << nl
            << exit(FatalError);
    }
    completing_ = false;
}


Foam::OFstream& Foam::loadStepControl::log()
{
    // Written once, by the master, in a parallel run
    if (!Pstream::master())
    {
        return Snull;
    }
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
        completeTime();
    }

    printTimes(false);
    FatalErrorInFunction
        << why.c_str() << nl
        << (converged ? "Wrote" : "Nothing written: the start time holds")
        << " the last converged state, time " << runTime_.timeName() << nl
        << exit(FatalError);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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


void Foam::loadStepControl::printTimes(const bool eachRank) const
{
    model_.reportContact();
    const label precision = Info().precision(3);
    Info<< "Wall-clock time: assembly " << newton_.assemblyTime() << " s";
    if (model_.contact().size() || Pstream::parRun())
    {
        Info<< " (";
        if (model_.contact().size())
        {
            Info<< "contact search " << model_.contactSearchTime() << " s"
                << (Pstream::parRun() ? ", " : "");
        }
        if (Pstream::parRun())
        {
            Info<< "communication " << model_.communicationTime() << " s";
        }
        Info<< ")";
    }
    Info<< ", linear solver " << newton_.solveTime() << " s";
    if (Pstream::parRun())
    {
        Info<< " (communication " << newton_.communicationTime() << " s, "
            << newton_.nPartitions() << " bisections of the rows)";
    }
    Info<< ", output " << outputTime_ << " s, total "
        << wallClock_.elapsedTime() << " s" << nl;

    // A parallel run: every rank's split (its waits show in its
    // communication, and in the contact search's exchange of the pairs
    // found: the balance of the ranks)
    if (Pstream::parRun() && eachRank)
    {
        List<scalarList> times(Pstream::nProcs());
        times[Pstream::myProcNo()] = scalarList
        ({
            newton_.assemblyTime(), model_.contactSearchTime(),
            model_.communicationTime(), newton_.solveTime(),
            newton_.communicationTime(), outputTime_
        });
        Pstream::gatherList(times);
        Info<< "Wall-clock time of each rank:" << nl;
        for (label p = 0; Pstream::master() && p < times.size(); ++p)
        {
            const scalarList& t = times[p];
            Info<< "    rank " << p << ": assembly " << t[0]
                << " s (contact search " << t[1] << " s, communication "
                << t[2] << " s), linear solver " << t[3]
                << " s (communication " << t[4] << " s), output " << t[5]
                << " s" << nl;
        }
    }
    Info().precision(precision);
}


// ************************************************************************* //
