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

#include "newtonSolver.H"
#include "dictionaryChecks.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    Foam::scalar norm(const Foam::UList<Foam::vector>& v)
    {
        Foam::scalar sum = 0;
        for (const Foam::vector& x : v)
        {
            sum += Foam::magSqr(x);
        }
        return ::sqrt(sum);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::newtonSolver::newtonSolver(const dictionary& dict)
:
    maxIterations_
    (
        dictionaryChecks::checkKeywords
        (
            dict,
            {
                "maxIterations", "residualTolerance", "correctionTolerance",
                "linearSolver"
            }
        ).getOrDefault<label>("maxIterations", 25)
    ),
    residualTolerance_
    (
        dictionaryChecks::getPositive(dict, "residualTolerance")
    ),
    correctionTolerance_
    (
        dictionaryChecks::getPositive(dict, "correctionTolerance")
    ),
    linearSolver_(beamLinearSolver::New(dict)),
    dw_(),
    dpsi_(),
    log_(),
    iterations_(0),
    residual_(0),
    correction_(0)
{
    if (maxIterations_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxIterations' in dictionary " << dict.name()
            << " must be positive, found " << maxIterations_ << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::newtonSolver::solve(beamModel& model, const scalar t)
{
    for (iterations_ = 1; iterations_ <= maxIterations_; ++iterations_)
    {
        beamSystem& system = model.assemble(t);
        residual_ = system.residualNorm();

        if (!linearSolver_->solve(system, dw_, dpsi_))
        {
            WarningInFunction
                << "Singular or non-finite linear system at time " << t
                << ", Newton iteration " << iterations_ << endl;
            return false;
        }
        model.correct(dw_, dpsi_);

        const scalar dwNorm = norm(dw_);
        const scalar dpsiNorm = norm(dpsi_);
        correction_ = max(dwNorm, dpsiNorm);

        Info<< "    Newton iteration " << iterations_
            << ": |R| = " << residual_
            << ", |dw| = " << dwNorm
            << ", |dpsi| = " << dpsiNorm << nl;

        if (residual_ < residualTolerance_ && correction_ < correctionTolerance_)
        {
            return true;
        }
    }
    iterations_ = maxIterations_;
    return false;
}


void Foam::newtonSolver::writeLog(const Time& runTime)
{
    if (!log_.valid())
    {
        const fileName dir
        (
            runTime.globalPath()/"postProcessing"
           /runTime.timeName(runTime.startTime().value())
        );
        mkDir(dir);
        log_.reset(new OFstream(dir/"newton.dat"));
        log_() << "# time iterations residual correction" << nl;
    }
    log_()
        << runTime.value() << ' ' << iterations_ << ' '
        << residual_ << ' ' << correction_ << endl;
}


// ************************************************************************* //
