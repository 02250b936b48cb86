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
    Foam::timeIntegrator

Description
    Abstract time integrator of the beams: a part that adds to the system
    (the inertia and damping of every cell, residual and Jacobian blocks)
    and owns the velocities and accelerations. Selected at run time by
    the default entry of d2dt2Schemes in system/fvSchemes: steadyState
    (quasi-static, time is the load parameter: the default, also when
    d2dt2Schemes is absent), Newmark or generalisedAlpha.

    Per step, beamModel calls, in every assembly, toEvaluationState before
    the beams and contacts add their forces (at evaluationTime: Newmark's
    midpoint rule moves the beams to the step's midpoint state, the
    others leave them at the iterate), fromEvaluationState after them
    (back to the iterate, the chain rule on their blocks) and addTo;
    storeState after a
    converged step (the converged state becomes that of the step start)
    and restoreState after a failed one; write (and the integrator's
    constructor, reading) carry the velocities and accelerations through
    uniform/beamState for an exact restart.

Usage
    system/fvSchemes:
    \table
        Property      | Description                           | Required | Default
        d2dt2Schemes  | its entry default: steadyState, Newmark [beta gamma] or generalisedAlpha rhoInf | no | steadyState
    \endtable

    Example:
    \verbatim
    d2dt2Schemes
    {
        default     Newmark;
    }
    \endverbatim

SourceFiles
    timeIntegrator.C
    timeIntegratorNew.C

\*---------------------------------------------------------------------------*/

#ifndef timeIntegrator_H
#define timeIntegrator_H

#include "beamCollection.H"
#include "beamSystem.H"
#include "fvMesh.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class timeIntegrator Declaration
\*---------------------------------------------------------------------------*/

class timeIntegrator
{
protected:

    // Protected Data

        //- The beams
        const beamCollection& beams_;


    // Protected Member Functions

        //- The coefficients after the scheme's name in the default entry
        //- of d2dt2Schemes, n of them at most; FatalIOError if more
        static scalarList coefficients
        (
            const dictionary& schemes,
            ITstream& is,
            const label n
        );


public:

    //- Runtime type information
    TypeName("timeIntegrator");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            timeIntegrator,
            dictionary,
            (
                const dictionary& schemes,
                ITstream& is,
                const fvMesh& mesh,
                const beamCollection& beams,
                const dictionary& properties
            ),
            (schemes, is, mesh, beams, properties)
        );


    // Constructors

        //- Construct for the beams
        explicit timeIntegrator(const beamCollection& beams);

        //- No copy construct
        timeIntegrator(const timeIntegrator&) = delete;


    // Selectors

        //- The integrator of d2dt2Schemes in system/fvSchemes (steadyState
        //- if there is none), for the beams of constant/beamProperties
        static autoPtr<timeIntegrator> New
        (
            const fvMesh& mesh,
            const beamCollection& beams,
            const dictionary& properties
        );


    //- Destructor
    virtual ~timeIntegrator() = default;


    // Member Functions

        //- Has the run inertia?
        virtual bool dynamic() const = 0;

        //- The accelerations of the start from the forces of the start
        //- state (forces: the residual of the beams and contacts without
        //- inertia), unless a restart gave them
        virtual void start(const beamSystem& forces) = 0;

        //- Add the inertia and damping of the state at time t to the
        //- system (with jac, their blocks); in a parallel run of this
        //- rank's cells, whose rows it assembles
        virtual void addTo
        (
            beamSystem& system,
            const scalar t,
            const bool jac
        ) const = 0;

        //- The time at which the forces of the step to time t are
        //- evaluated (t: at the iterate itself)
        virtual scalar evaluationTime(const scalar t) const
        {
            return t;
        }

        //- The fraction of the step to time t at which the forces are
        //- evaluated (1: at the iterate)
        virtual scalar evaluationFraction(const scalar) const
        {
            return 1;
        }

        //- Move the beams from the iterate of the step to time t to the
        //- state at which the forces are evaluated (nothing: the iterate)
        virtual void toEvaluationState(beamCollection&, const scalar)
        {}

        //- Move the beams back to the iterate; with jac, turn the blocks
        //- of the forces evaluated at the evaluation state into
        //- derivatives in the iterate's increments (chain rule)
        virtual void fromEvaluationState
        (
            beamCollection&,
            beamSystem&,
            const bool,
            const scalar
        )
        {}

        //- The stiffness-proportional damping of beam bi for the step to
        //- time t: b/dt (0: none, or not in a step)
        virtual scalar strainRateFactor(const label bi, const scalar t)
            const = 0;

        //- The converged state at time t becomes the state of the next
        //- step's start (nothing if it already is)
        virtual void storeState(const scalar t) = 0;

        //- Go back to the state of the step start
        virtual void restoreState() = 0;

        //- After storeState of a step: the reactions of the contact
        //- constraints (Fn, Fm per cell: the multipliers' forces and
        //- moments) act as impulses of that step only, not carried into
        //- the next through the stored accelerations (nothing without
        //- inertia)
        virtual void removeReactions
        (
            const UList<vector>&,
            const UList<vector>&
        )
        {}

        //- Update the written fields from the state
        virtual void updateFields() = 0;

        //- Write the restart entries of beam bi into its uniform/beamState
        //- dictionary
        virtual void write(Ostream& os, const label bi) const = 0;

        //- Append the energies and momenta of the state to energy.dat
        //- (contact: the energy stored in the contacts)
        virtual void writeStep(const Time& runTime, const scalar contact) = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
