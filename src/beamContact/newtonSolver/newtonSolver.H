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
    additively and Lambda multiplicatively, until |R| < residualTolerance
    and |phi| = max(|dw|, |dpsi|) < correctionTolerance (Euclidean norms of
    the residual before and of the correction of an iteration). Logs each
    iteration as "Newton iteration i: |R| = .., |dw| = .., |dpsi| = ..".

    A correction beyond 100 beam lengths or 1e3 rad, or a non-finite |R|,
    ends the step as diverged (before the numbers overflow).

Usage
    Sub-dictionary \c newton of system/fvSolution:
    \table
        Property            | Description                   | Required | Default
        maxIterations       | iterations per step (> 0)     | no       | 25
        residualTolerance   | tolerance on |R| (N, N m)     | yes      |
        correctionTolerance | tolerance on |phi| (m, rad)    | yes      |
        linearSolver        | beamLinearSolver type         | no       | blockLU
    \endtable

    Example:
    \verbatim
    newton
    {
        maxIterations        25;
        residualTolerance    1e-6;
        correctionTolerance  1e-8;
        linearSolver         blockLU;
    }
    \endverbatim

SourceFiles
    newtonSolver.C

\*---------------------------------------------------------------------------*/

#ifndef newtonSolver_H
#define newtonSolver_H

#include "beamModel.H"
#include "beamLinearSolver.H"
#include "OFstream.H"
#include "Time.H"
#include "clockTime.H"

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
        scalar residualTolerance_;
        scalar correctionTolerance_;

        //- Linear solver of the coupled system
        autoPtr<beamLinearSolver> linearSolver_;

        //- Corrections
        List<vector> dw_;
        List<vector> dpsi_;

        //- Per-step log file (opened at the first writeLog)
        autoPtr<OFstream> log_;

        //- Statistics of the last solve
        label iterations_;
        scalar residual_;
        scalar correction_;

        //- Did the last solve stop at a singular linear system?
        bool singular_;

        //- Did the last solve diverge (non-finite |R|, corrections beyond
        //- 100 beam lengths or 1e3 rad)?
        bool diverged_;

        //- Contact pass-through of the last solve (empty if none)
        string passThrough_;

        //- Wall-clock seconds spent in assembly and in the linear solver
        clockTime timer_;
        scalar assemblyTime_;
        scalar solveTime_;


public:

    // Constructors

        //- Construct from the newton dictionary
        explicit newtonSolver(const dictionary& dict);


    // Member Functions

        //- Solve the step from the state converged at tPrevious to time
        //- t; true if converged. The first iteration is a predictor: it
        //- applies the change of prescribed end values linearised
        bool solve(beamModel& model, const scalar t, const scalar tPrevious);

        //- Append iterations, |R| and |phi| of the last solve to
        //- postProcessing/<startTime>/newton.dat
        void writeLog(const Time& runTime);

        label maxIterations() const
        {
            return maxIterations_;
        }

        //- Iterations, last |R| and last |phi| of the last solve
        label iterations() const
        {
            return iterations_;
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
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
