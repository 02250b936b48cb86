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
#include "StringStream.H"

#include <cmath>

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


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(newtonSolver, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::newtonSolver::newtonSolver
(
    const dictionary& dict,
    const label nCells,
    const wordList& otherKeywords
)
:
    maxIterations_(25),
    residualTolerance_(-1),
    relativeTolerance_(-1),
    correctionTolerance_(-1),
    linearSolver_(),
    system_(nCells),
    partition_(),
    dw_(),
    dpsi_(),
    iterations_(0),
    firstIterations_(0),
    residual_(0),
    correction_(0),
    startSign_(0),
    estimate_(false),
    eigenvalues_(),
    startEigenvalues_(),
    singular_(false),
    diverged_(false),
    confirm_(false),
    Lmax_(0),
    residualSmall_(false),
    endsConverged_(true),
    floor_(GREAT),
    timer_(),
    assemblyTime_(0),
    solveTime_(0),
    partitionTime_(0)
{
    // The options of the linear solver chosen: <linearSolver>Coeffs
    wordList keywords
    {
        "maxIterations", "residualTolerance", "relativeTolerance",
        "correctionTolerance", "linearSolver",
        dict.getOrDefault<word>("linearSolver", "blockLU") + "Coeffs"
    };
    keywords.append(otherKeywords);
    dictionaryChecks::checkKeywords(dict, keywords);

    maxIterations_ = dict.getOrDefault<label>("maxIterations", 25);
    if (maxIterations_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxIterations' in dictionary " << dict.name()
            << " must be positive, found " << maxIterations_ << nl
            << exit(FatalIOError);
    }
    if (dict.found("residualTolerance"))
    {
        residualTolerance_ =
            dictionaryChecks::getPositive(dict, "residualTolerance");
    }
    if (dict.found("relativeTolerance") || residualTolerance_ < 0)
    {
        relativeTolerance_ = dictionaryChecks::getPositiveOrDefault
        (
            dict,
            "relativeTolerance",
            1e-8
        );
    }
    if (dict.found("correctionTolerance"))
    {
        correctionTolerance_ =
            dictionaryChecks::getPositive(dict, "correctionTolerance");
    }
    else if (relativeTolerance_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'correctionTolerance' missing in dictionary "
            << dict.name() << ": it is required with 'residualTolerance'"
            << " unless 'relativeTolerance' is given" << nl
            << exit(FatalIOError);
    }
    linearSolver_ = beamLinearSolver::New(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::newtonSolver::residualSmall
(
    const beamModel& model,
    const beamSystem& system,
    const scalar Lmax
) const
{
    bool residual = residual_ < residualTolerance_;
    if (!residual && relativeTolerance_ > 0)
    {
        // The scale: the largest face force of the iterate, the largest
        // face moment over the longest beam length (a pure moment has no
        // force), and the force of a strain of 1e-4 of the stiffest section
        // (below it the round-off of the strains, eps EA per face, is what
        // the residual shows)
        // (the faces' of all ranks: beamModel::assemble)
        scalar S = model.largestResultant();
        for (const beam& b : model.beams())
        {
            S = max(S, 1e-4*cmptMax(b.section().CN()));
        }
        residual =
            system.forceResidualNorm() <= relativeTolerance_*S
         && system.momentResidualNorm() <= relativeTolerance_*S*Lmax;
    }
    return residual;
}


bool Foam::newtonSolver::converged
(
    const bool residual,
    const scalar dwNorm,
    const scalar dpsiNorm,
    const scalar Lmax
) const
{
    if (correctionTolerance_ > 0)
    {
        return residual && max(dwNorm, dpsiNorm) < correctionTolerance_;
    }
    return
        residual
     && dwNorm <= relativeTolerance_*Lmax
     && dpsiNorm <= relativeTolerance_;
}


void Foam::newtonSolver::start
(
    const beamModel& model,
    const bool eigenvalues
)
{
    // A distributed linear solver owns the rows of this rank's cells; the
    // rows are assembled by the ranks of a bisection of the cell centres
    // (the replicated state) and of the pattern of the step before it,
    // made again at a step where the last one no longer holds
    if (Pstream::parRun())
    {
        linearSolver_->setOwnedCells
        (
            model.beams().offset(),
            model.beams().nLocalCells()
        );
        List<point> centres(system_.nCells());
        label c = 0;
        for (const beam& b : model.beams())
        {
            forAll(b.w(), i)
            {
                centres[c++] = b.r0()[i] + b.w()[i];
            }
        }
        timer_.timeIncrement();
        if (partition_.update(system_, centres))
        {
            system_.setPartition(partition_.rank(), partition_.separator());
        }
        const scalar dt = timer_.timeIncrement();
        partitionTime_ += dt;
        solveTime_ += dt;
    }
    iterations_ = 0;
    startSign_ = 0;
    estimate_ = eigenvalues;
    startEigenvalues_.clear();
    singular_ = false;
    diverged_ = false;
    firstIterations_ = 0;
    residual_ = 0;
    correction_ = 0;
    confirm_ = false;
    residualSmall_ = false;
    endsConverged_ = true;
    floor_ = GREAT;

    // A correction beyond 100 times the longest beam (or 1e3 rad) is
    // divergence, not a Newton step
    Lmax_ = 0;
    for (const beam& b : model.beams())
    {
        Lmax_ = max(Lmax_, b.length());
    }
}


bool Foam::newtonSolver::solve
(
    beamModel& model,
    const scalar t,
    const scalar tPrevious
)
{
    // The iterations of the step go on from those of its last solve (the
    // first of the step is the predictor)
    const label solveStart = iterations_;
    for
    (
        ++iterations_;
        iterations_ - solveStart <= maxIterations_;
        ++iterations_
    )
    {
        timer_.timeIncrement();
        system_.rowsStay(linearSolver_->ownRowsOnly());
        model.assemble
        (
            system_,
            t,
            true,
            iterations_ == 1 ? tPrevious : t,
            iterations_
        );
        residual_ = system_.residualNorm();
        if (iterations_ == 1)
        {
            // Drop the blocks of contacts gone since the last step
            system_.compact();
        }
        assemblyTime_ += timer_.timeIncrement();

        if (!std::isfinite(residual_))
        {
            diverged_ = true;
            return false;
        }

        // A residual already small after a full iteration is confirmed by
        // the correction with the factors of that iteration (a modified
        // Newton step, accurate to the square of the last correction),
        // without factorising again
        const bool small = residualSmall(model, system_, Lmax_);
        residualSmall_ = small;
        floor_ = (iterations_ - solveStart > 1) ? min(floor_, residual_) : GREAT;
        confirm_ = !confirm_ && iterations_ > 1 && small;
        bool solved = true;
        if (confirm_)
        {
            linearSolver_->solveAgain(system_.Rn(), system_.Rm(), dw_, dpsi_);
            solved = beamLinearSolver::finite(dw_, dpsi_);
        }
        else
        {
            solved = linearSolver_->solve(system_, dw_, dpsi_);
            if (solved && iterations_ == 1)
            {
                startSign_ = linearSolver_->determinantSign();
                if (estimate_)
                {
                    eigenvalues_.update(*linearSolver_, system_.nCells());
                    startEigenvalues_ = eigenvalues_.values();
                }
            }
        }
        solveTime_ += timer_.timeIncrement();
        if (!solved)
        {
            singular_ = true;
            WarningInFunction
                << "Singular or non-finite linear system at time " << t
                << ", Newton iteration " << iterations_
                << " (linear solver " << linearSolver_->type() << ")" << endl;
            return false;
        }
        model.correct(dw_, dpsi_);
        assemblyTime_ += timer_.timeIncrement();

        const scalar dwNorm = norm(dw_);
        const scalar dpsiNorm = norm(dpsi_);
        correction_ = max(dwNorm, dpsiNorm);
        if (!(dwNorm < 100*Lmax_ && dpsiNorm < 1e3))
        {
            diverged_ = true;
            return false;
        }

        logIteration(dwNorm, dpsiNorm);

        endsConverged_ = true;
        if (converged(small, dwNorm, dpsiNorm, Lmax_))
        {
            // End nodes and face resultants of the corrected state; not
            // converged while an end rotation under its moment is not
            model.assemble(system_, t, false);
            assemblyTime_ += timer_.timeIncrement();
            endsConverged_ = model.endsConverged();
            if (endsConverged_)
            {
                if (!firstIterations_)
                {
                    firstIterations_ = iterations_;
                }
                return true;
            }
        }
    }
    --iterations_;
    return false;
}


bool Foam::newtonSolver::contactChanged(beamModel& model)
{
    timer_.timeIncrement();
    const bool changed = model.contactChanged(*linearSolver_, system_);
    assemblyTime_ += timer_.timeIncrement();
    return changed;
}


// ************************************************************************* //
