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
    Foam::newtonSolver

Description
    Newton-Raphson solution of one pseudo-time (load) step of a beamModel
    (paper Sect. 5): assemble, solve the coupled system, update w
    additively and Lambda multiplicatively, until the residual (before)
    and the correction (of an iteration) are small. Logs each iteration as
    "Newton iteration i: |R| = .., |dw| = .., |dpsi| = .." (Euclidean
    norms), and again as three lines in the form of OpenFOAM's solver
    lines, "Newton:  Solving for R, Initial residual = |R|, Final residual
    = |R|, No Iterations i" (and dw, dpsi), from which OpenFOAM's foamLog
    writes logs/R_k, logs/dw_k, logs/dpsi_k (time and norm of iteration
    k + 1 of each step: the count starts again at every "Time = " line,
    also at the retry of a step after a cut-back).
    The norms have 6 digits; with the debug switch on (system/controlDict:
    DebugSwitches { newtonSolver 1; }) 17, to compare runs to the last
    bit (tests/regression/parallel.py: 1 and 2 ranks).

    The residual is small when |R| < residualTolerance, or when the norms
    of the force equations |R_F| (N) and of the moment equations |R_M|
    (N m) are below relativeTolerance times a force scale S and S L (L the
    longest beam): |R_F| <= relativeTolerance S, |R_M| <= relativeTolerance
    S L. S is the largest of: the face forces |n| of the iterate (loads and
    reactions pass through the faces), the face moments |m|/L, and the
    force 1e-4 EA of a strain of 1e-4 of the stiffest section (below it
    the residual shows the round-off of the strains, about 1e-16 EA per
    face, not the equilibrium). The relative criterion fits any units: the
    same defaults converge a rubber rod in mm and a steel beam in SI. The
    correction is small when max(|dw|, |dpsi|) < correctionTolerance or,
    without it, when |dw| <= relativeTolerance L and |dpsi| <=
    relativeTolerance (rad).

    A residual already small after a full iteration is confirmed by the
    correction with that iteration's factors (a modified Newton step,
    without a new factorisation); if that correction is not small, the
    next iteration is a full one.

    A correction beyond 100 beam lengths or 1e3 rad, or a non-finite |R|,
    ends the step as diverged (before the numbers overflow).

Usage
    Sub-dictionary \c newton of system/fvSolution (with the entries of
    loadStepControl):
    \table
        Property            | Description                   | Required | Default
        maxIterations       | iterations of one Newton solve (> 0); a change of the contact set or multipliers starts a new solve, at most 200 in a step | no | 25
        residualTolerance   | absolute tolerance on |R| (N, N m) | no  | none
        relativeTolerance   | tolerance on |R_F|, |R_M| relative to S, S L | no | 1e-8 without residualTolerance, else none
        correctionTolerance | tolerance on |phi| (m, rad) | with residualTolerance alone | relativeTolerance (L, 1 rad)
        linearSolver        | beamLinearSolver type: blockLU, sparseLU or petsc | no | blockLU
        <linearSolver>Coeffs | the linear solver's options (petscCoeffs: petsc.H) | no | none
    \endtable

    Example (any units):
    \verbatim
    newton
    {
        maxIterations        25;
        relativeTolerance    1e-8;
        linearSolver         blockLU;
    }
    \endverbatim

    Example (absolute tolerances, in the case's units):
    \verbatim
    newton
    {
        residualTolerance    1e-6;
        correctionTolerance  1e-8;
    }
    \endverbatim

SourceFiles
    newtonSolver.C
    newtonSolverIO.C

\*---------------------------------------------------------------------------*/

#ifndef newtonSolver_H
#define newtonSolver_H

#include "beamModel.H"
#include "beamLinearSolver.H"
#include "tangentEigenvalues.H"
#include "rowPartition.H"
#include "clockTime.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class newtonSolver Declaration
\*---------------------------------------------------------------------------*/

class newtonSolver
{
    // Private Data

        label maxIterations_;

        //- Tolerances (negative: not used)
        scalar residualTolerance_;
        scalar relativeTolerance_;
        scalar correctionTolerance_;

        //- Linear solver of the coupled system
        autoPtr<beamLinearSolver> linearSolver_;

        //- The coupled system (residuals, tangent blocks)
        beamSystem system_;

        //- A parallel run: the ranks that assemble the rows (set in the
        //- system at the start of a step where a new one is made)
        rowPartition partition_;

        //- Corrections
        List<vector> dw_;
        List<vector> dpsi_;

        //- Statistics of the last solve
        label iterations_;

        //- Iterations to the first converged state of the last solve,
        //- before contact changes (0 if none)
        label firstIterations_;
        scalar residual_;
        scalar correction_;

        //- Sign of the determinant of the tangent of the step's first
        //- iteration (0: unknown)
        label startSign_;

        //- Estimate the eigenvalues of smallest magnitude of that tangent
        //- in this step? The estimator, and its estimates there (empty:
        //- not estimated)
        bool estimate_;
        tangentEigenvalues eigenvalues_;
        scalarField startEigenvalues_;

        //- Did the last solve stop at a singular linear system?
        bool singular_;

        //- Did the last solve diverge (non-finite |R|, corrections beyond
        //- 100 beam lengths or 1e3 rad)?
        bool diverged_;

        //- Was the last iteration's correction a confirming one (with
        //- the factors of the iteration before)?
        bool confirm_;

        //- The longest beam (the scale of a diverging correction)
        scalar Lmax_;

        //- Did the last iteration pass the residual test? Did the end
        //- rotations of the last converged iterate converge? The smallest
        //- |R| of the solve after its first iteration (the round-off floor
        //- where the corrections are at round-off)
        bool residualSmall_;
        bool endsConverged_;
        scalar floor_;

        //- Wall-clock seconds spent in assembly and in the linear solver
        //- (with the partition of the rows, a parallel run's), and in the
        //- partition
        clockTime timer_;
        scalar assemblyTime_;
        scalar solveTime_;
        scalar partitionTime_;


    // Private Member Functions

        //- Is the residual of the last assembly small?
        bool residualSmall
        (
            const beamModel& model,
            const beamSystem& system,
            const scalar Lmax
        ) const;

        //- Log the iteration: "Newton iteration i: |R| = .., |dw| = ..,
        //- |dpsi| = .." and the same as foamLog's solver lines
        void logIteration(const scalar dwNorm, const scalar dpsiNorm) const;

        //- The residual and the correction test with their numbers
        string residualTest() const;
        string correctionTest() const;

        //- Converged, with the residual small (residualSmall) and the
        //- corrections (norms) small?
        bool converged
        (
            const bool residual,
            const scalar dwNorm,
            const scalar dpsiNorm,
            const scalar Lmax
        ) const;


public:

    //- The debug switch (17 digits in the log)
    ClassName("newtonSolver");


    // Constructors

        //- Construct from the newton dictionary; otherKeywords are the
        //- entries of the dictionary that others read
        newtonSolver
        (
            const dictionary& dict,
            const label nCells,
            const wordList& otherKeywords = wordList()
        );


    // Member Functions

        //- Start a step: reset the iterations and statistics; with
        //- eigenvalues, the step's predictor estimates the eigenvalues of
        //- smallest magnitude of its tangent (startEigenvalues)
        void start(const beamModel& model, const bool eigenvalues = false);

        //- One Newton solve of the step from the state converged at
        //- tPrevious to time t, from the current state, with at most
        //- maxIterations iterations; true if converged (the residual and
        //- the correction small, the end rotations converged). The first
        //- iteration of the step is a predictor: it applies the change of
        //- prescribed end values linearised
        bool solve(beamModel& model, const scalar t, const scalar tPrevious);

        //- After a converged solve: the contacts' active set and
        //- multiplier updates (beamModel::contactChanged) with the
        //- factorised tangent of the last iteration; true if they changed
        //- (the step needs another solve)
        bool contactChanged(beamModel& model);

        label maxIterations() const
        {
            return maxIterations_;
        }

        //- Iterations of the step so far, last |R| and last |phi|
        label iterations() const
        {
            return iterations_;
        }

        //- Iterations to the first converged state of the last solve,
        //- before changes of the contact set or multipliers: the
        //- nonlinearity of the step itself
        label firstIterations() const
        {
            return firstIterations_;
        }

        scalar residual() const
        {
            return residual_;
        }

        scalar correction() const
        {
            return correction_;
        }

        //- Did the last solve stop at a singular linear system (at
        //- iteration iterations())?
        bool singular() const
        {
            return singular_;
        }

        //- Sign of the determinant of the tangent at the state the step
        //- started from (the last converged state), read from the
        //- factors of the step's first iteration, the predictor, which is
        //- assembled there; 0 if unknown (beamLinearSolver::
        //- determinantSign). The iterations after it need not factorise
        //- at the converged state of the step (a step converged by the
        //- predictor and its confirmation has no other factorisation)
        label startSign() const
        {
            return startSign_;
        }

        //- Estimates of the tangentEigenvalues::nVectors eigenvalues of
        //- smallest magnitude of that tangent (real parts, smallest
        //- magnitude first), from the predictor's factors (block inverse
        //- iteration, back substitutions only); empty if not estimated
        //- (start without eigenvalues)
        const scalarField& startEigenvalues() const
        {
            return startEigenvalues_;
        }

        //- Why the last solve of the step at time failed, for the user
        string failure(const word& time) const;

        //- Wall-clock seconds spent so far in assembly (residual, tangent
        //- and update of the state) and in the linear solver
        scalar assemblyTime() const
        {
            return assemblyTime_;
        }

        scalar solveTime() const
        {
            return solveTime_;
        }

        //- Wall-clock seconds of the linear solver's communication between
        //- ranks and of the partition of the rows (its gather, bisection
        //- and scatter; a parallel run; part of solveTime)
        scalar communicationTime() const
        {
            return linearSolver_->communicationTime() + partitionTime_;
        }

        //- The bisections of the rows made (parallel run: at the steps
        //- where the last partition no longer held)
        label nPartitions() const
        {
            return partition_.nBisections();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
