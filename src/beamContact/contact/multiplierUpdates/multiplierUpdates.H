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
    Foam::multiplierUpdates

Description
    The enforcement of the contacts of a kind (a constraintSet) by their
    laws: the rules of the active set at a check, and the multipliers of
    the augmented Lagrangian law, updated inside Newton (Eq. 35 at every
    iteration) or nested, a Newton step on the multipliers. A contact kind
    owns one and asks it; the kind does not know which law a pair has.

    Active set at a check (penalty laws): a contact is switched on where
    its law holds it and, at a converged state, off where it would pull;
    one switched at a convergence check of a step is not released again
    (the set cannot cycle). With multipliers the state is kept within the
    gap tolerance and, in the first updates of a step, decided by the
    nested update.

    Nested update: with the structure linearised at the converged state,
    the gaps respond to multiplier changes dlambda as dg = S dlambda,
    S = G dx/dlambda, dx/dlambda = -J^-1 B (B the forces of unit
    multipliers, G = dg/dx the gap gradients, J the Newton tangent with the
    penalty stiffness). The update solves S dlambda = -g for the contacts
    it keeps. Eq. 35 (dlambda = -p_n g, i.e. S = 1/p_n, a rigid structure)
    contracts the gaps only by K/(K + p_n) per update, K the stiffness of
    the structure at the contact, which for a line of contacts between
    stiff beams is >> p_n in its short-wave modes: hundreds of updates per
    step. The fixed point is the same, g = 0. The first updates of a step
    also switch contacts (a primal-dual active set method). The linear
    solve of the step: multiplierStep.H.

SourceFiles
    multiplierUpdates.C
    multiplierUpdatesNested.C

\*---------------------------------------------------------------------------*/

#ifndef multiplierUpdates_H
#define multiplierUpdates_H

#include "constraintSet.H"
#include "multiplierStep.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class multiplierUpdates Declaration
\*---------------------------------------------------------------------------*/

class multiplierUpdates
{
public:

    //- What a nested update did: nothing due, updated, or refused (a
    //- switching step not trusted: the set then follows the law)
    enum class nestedUpdate { none, updated, refused };


private:

    //- Nested updates of a step that switch contacts
    static const label switchingUpdates = 4;


    // Private Data

        //- Multiplier updates in the current step and the last converged
        label updates_;
        label stepUpdates_;

        //- May the nested updates of this step still switch contacts?
        bool switchingTrusted_;

        //- Has the run inertia? (Multipliers then close the gaps to the
        //- constraints' gapTarget)
        bool dynamic_;

        //- The linear solve of a nested update
        multiplierStep step_;


    // Private Member Functions

        //- Does the nested update switch the contacts of law L (else
        //- the checks of the active set do)?
        bool nestedSwitching(const beamContactLaw& L) const
        {
            return
                L.multipliers() && !L.insideNewton()
             && switchingTrusted_
             && updates_ < min(L.maxUpdates(), switchingUpdates);
        }

        //- Would rows of these kinds switch off more than a tenth of the
        //- active constraints due?
        static bool tooManyOff
        (
            const constraintSet& set,
            const labelUList& due,
            const labelUList& kind
        );

        //- The gap that the multiplier of constraint i closes to in a
        //- dynamic run (setDynamic): the gap at the end of the step is
        //- held at that of the last step where that penetrated (at most
        //- half the gap tolerance deep), else closed (the reaction then
        //- does no work); the gap of the evaluation state at the fraction
        //- s of the step lies between the two (the midpoint rule: their
        //- mean; a target of the end gaps alone would leave their
        //- alternation from step to step free, which pumps energy)
        static scalar gapTarget(const constraintSet& set, const label i);

        //- Is active constraint i due for a nested update of a dynamic
        //- run? (its multiplier not yet updated in the step; its gap
        //- below the target)
        bool dynamicDue(const constraintSet& set, const label i) const;

        //- The multiplier changes of the constraints due, their gap
        //- changes and the kinds of their rows (switching or not), from
        //- their multipliers and gaps; false if a solve failed
        bool solveStep
        (
            const constraintSet& set,
            const bool switching,
            const beamSystem& system,
            beamLinearSolver& solver,
            const labelUList& due,
            const multiplierStencil& stencil,
            const scalarField& lambda0,
            const scalarField& g,
            const scalarField& target,
            labelList& kind,
            scalarField& dLambda,
            scalarField& dg
        );


public:

    // Constructors

        //- Construct for a system of nCells cells
        explicit multiplierUpdates(const label nCells);


    // Member Functions

        //- The run has inertia: a nested update closes a gap that
        //- penetrated at the last converged step to that gap (at most half
        //- the gap tolerance deep), not to zero. Pushed out to zero within
        //- a step, the contact's reaction lambda would do the work
        //- lambda (g_{n+1} - g_n)/2 > 0 of the scheme's rule
        //- (tests/regression/beamImpact.py: +0.03 J at each of the
        //- thrown beam's impacts, which began within the tolerance)
        void setDynamic()
        {
            dynamic_ = true;
        }

        //- Has the run inertia?
        bool dynamic() const
        {
            return dynamic_;
        }

        //- The active state of a contact (active, multiplier lambda) at
        //- gap g by its law L, kept within the gap tolerance
        static bool activeByLaw
        (
            const beamContactLaw& L,
            const bool active,
            const scalar lambda,
            const scalar g
        );

        //- Check constraint i of the active set (release: at a converged
        //- state; switched: its flag of this step); true if it changed
        bool check
        (
            constraintSet& set,
            const label i,
            const bool release,
            bool& switched
        ) const;

        //- Inside Newton: update the multipliers of the active contacts
        //- from the last evaluation (iteration >= 3)
        void inside(constraintSet& set, const label iteration);

        //- At a converged state: the nested update if a gap is above its
        //- tolerance (inside Newton: updated while a gap is not closed);
        //- dw, dpsi: the predictor of the next Newton solve (or empty)
        nestedUpdate nested
        (
            constraintSet& set,
            beamLinearSolver& solver,
            const beamSystem& system,
            List<vector>& dw,
            List<vector>& dpsi
        );

        //- Add the forces and moments of the multipliers of the active
        //- contacts per cell (global numbering) to (Fn, Fm): the
        //- reactions of the constraints, which a dynamic run applies as
        //- impulses of their step (timeIntegrator::removeReactions)
        static void addReactions
        (
            const constraintSet& set,
            List<vector>& Fn,
            List<vector>& Fm
        );

        //- The active contact with multipliers whose gap is the largest
        //- above its tolerance (the updates of the step used up), or -1
        static label open(const constraintSet& set);

        //- The updates of the last converged step
        label stepUpdates() const
        {
            return stepUpdates_;
        }

        //- A step converged: its updates are counted, the next starts
        void store();

        //- The step is taken again
        void restore();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
