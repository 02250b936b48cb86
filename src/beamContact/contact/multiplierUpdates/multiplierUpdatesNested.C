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

Description
    The nested update of the multipliers: the Newton step on them, its rows
    (kept, released, switched) and the predictor of the next Newton solve.

\*---------------------------------------------------------------------------*/

#include "multiplierUpdates.H"
#include "bitSet.H"

// * * * * * * * * * * * * * * * Local Constants * * * * * * * * * * * * * * //

namespace
{
    // The row kinds of the step (multiplierStep.H)
    const Foam::label kept = Foam::multiplierStep::kept;
    const Foam::label releasedSpring = Foam::multiplierStep::releasedSpring;
    const Foam::label releasedFixed = Foam::multiplierStep::releasedFixed;
    const Foam::label releasedFree = Foam::multiplierStep::releasedFree;
}

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::multiplierUpdates::tooManyOff
(
    const constraintSet& set,
    const labelUList& due,
    const labelUList& kind
)
{
    label nActive = 0, nOff = 0;
    forAll(due, j)
    {
        nActive += set.active(due[j]);
        nOff += kind[j] == releasedSpring;
    }
    return 10*nOff > nActive;
}


Foam::scalar Foam::multiplierUpdates::gapTarget
(
    const constraintSet& set,
    const label i
)
{
    const scalar g0 = set.gap0(i);
    const scalar gEnd =
        max(min(scalar(0), g0), -0.5*set.law(i).gapTolerance());
    const scalar s = set.evaluationFraction();
    return (s == 1 || g0 == GREAT) ? gEnd : g0 + s*(gEnd - g0);
}


bool Foam::multiplierUpdates::dynamicDue
(
    const constraintSet& set,
    const label i
) const
{
    // The multiplier of the last step is that step's impulse: the first
    // update of a step sets it for this one (or releases the contact
    // where the gap opens); and a gap is held at its target within a
    // tenth of the tolerance
    return
        dynamic_
     && (
            (updates_ == 0 && set.lambda(i) > 0)
         || set.gap(i) < gapTarget(set, i) - 0.1*set.law(i).gapTolerance()
        );
}


bool Foam::multiplierUpdates::solveStep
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
)
{
    // Kept and released contacts until the set holds (the rules: see
    // nested), each set solved with the penalties of the Newton tangent J
    // (D: p_n of the active contacts) and of the second tangent J' (D':
    // p' of the kept, 0 of those switched off)
    const label n = due.size();
    scalarField D(n, scalar(0)), Dp(n), pStiff(n);
    scalar tolerance = GREAT;
    forAll(due, j)
    {
        const label i = due[j];
        const beamContactLaw& L = set.law(i);
        if (set.active(i))
        {
            D[j] = L.penalty();
        }
        pStiff[j] = max(D[j], set.stiffness(i));
        tolerance = min(tolerance, 0.1*L.gapTolerance());
        kind[j] =
            !switching ? (set.active(i) ? kept : releasedFree)
          : activeByLaw(L, set.active(i), set.lambda(i), g[j]) ? kept
          : set.active(i) ? releasedSpring
          : releasedFree;
    }
    // (the kept rows close to their targets)
    scalarField gSolve(g);
    bitSet flipped(n);
    for (label pass = 0; pass < 10; ++pass)
    {
        forAll(due, j)
        {
            Dp[j] =
                kind[j] == kept ? pStiff[j]
              : kind[j] == releasedFixed ? D[j]
              : 0;
            gSolve[j] = kind[j] == releasedSpring ? g[j] : g[j] - target[j];
        }
        beamLinearSolver* stiff =
            step_.secondTangent(system, stencil, D, Dp, solver);
        if
        (
            !stiff
         || !step_.solve
            (
                stencil, kind, lambda0, gSolve, D, Dp, tolerance, *stiff,
                dLambda, dg
            )
        )
        {
            return false;
        }
        bool changed = false;
        forAll(due, j)
        {
            const bool release =
                kind[j] == kept && lambda0[j] + dLambda[j] <= 0;
            const bool keep =
                switching && kind[j] == releasedSpring && !flipped.test(j)
             && g[j] + dg[j] < -set.law(due[j]).gapTolerance();
            if (release || keep)
            {
                kind[j] =
                    keep ? kept
                  : !switching ? releasedFixed
                  : set.active(due[j]) ? releasedSpring
                  : releasedFree;
                flipped.set(j);
                changed = true;
            }
        }
        if (!changed || (switching && tooManyOff(set, due, kind)))
        {
            // (a switching step with too many contacts off is not taken:
            // nested)
            break;
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::multiplierUpdates::nestedUpdate Foam::multiplierUpdates::nested
(
    constraintSet& set,
    beamLinearSolver& solver,
    const beamSystem& system,
    List<vector>& dwPredicted,
    List<vector>& dpsiPredicted
)
{
    dwPredicted.clear();
    dpsiPredicted.clear();

    // The contacts of the nested update: the active ones with multipliers
    // and, while the update switches contacts, the inactive ones of their
    // laws (the checks of the active set leave their state to it). Due if
    // a gap is beyond its tolerance or the law would switch a contact.
    bool insideDue = false;
    bool nestedDue = false;
    bool switching = false;
    DynamicList<label> due;
    for (label i = 0; i < set.nConstraints(); ++i)
    {
        const beamContactLaw& L = set.law(i);
        const scalar g = set.gap(i);
        const bool active = set.active(i);
        if (!set.valid(i) || !L.multipliers() || updates_ >= L.maxUpdates())
        {
            continue;
        }
        if (L.insideNewton())
        {
            insideDue = insideDue || (active && mag(g) >= L.gapTolerance());
            continue;
        }
        const bool switches = nestedSwitching(L);
        switching = switching || switches;
        if (active || switches)
        {
            due.append(i);
            const bool switched =
                switches && activeByLaw(L, active, set.lambda(i), g) != active;
            nestedDue = nestedDue || switched
             || (active && mag(g) >= L.gapTolerance())
             || (active && dynamicDue(set, i));
        }
    }
    if (!nestedDue)
    {
        // Inside Newton: not converged until the gaps are (a gap still
        // open with no updates left is the step's failure)
        return insideDue ? nestedUpdate::updated : nestedUpdate::none;
    }

    // The Newton step on the multipliers, on the structure linearised at
    // the converged state (its tangent with the penalty stiffness of the
    // active contacts). A kept contact closes its gap, g + S dlambda = 0,
    // and its force is mu = lambda + dlambda; one with mu <= 0 (its
    // neighbours lift it) is released, and the step solved again, until
    // the set holds. While the update switches contacts (a primal-dual
    // active-set method):
    // - an inactive contact beyond the tolerance is kept and switched on
    //   (with g = 0 its penalty term adds nothing);
    // - a released active one carries no force,
    //   lambda + dlambda - p_n (g + S dlambda) = 0, and is switched off:
    //   its force is zero in the linearised model as in the next Newton
    //   solve (without its penalty stiffness); should the step close its
    //   gap beyond the tolerance, it is kept again, once;
    // - an inactive one not kept stays so, dlambda = 0.
    // After switchingUpdates updates of a step, or once switching was not
    // trusted (below), a released contact keeps its penalty and active
    // state, dlambda = -lambda, and the set follows the law at the
    // converged states, as for penalty laws, within the gap tolerance.
    multiplierStencil stencil;
    set.stencils(due, stencil);
    const label n = due.size();
    scalarField lambda0(n), g(n), p(n), target(n, scalar(0)), dLambda;
    labelList kind(n);
    forAll(due, j)
    {
        lambda0[j] = set.lambda(due[j]);
        g[j] = set.gap(due[j]);
        p[j] = set.law(due[j]).penalty();
        if (dynamic_)
        {
            target[j] = gapTarget(set, due[j]);
        }
    }
    scalarField dg;
    const bool solved = solveStep
    (
        set, switching, system, solver, due, stencil, lambda0, g, target,
        kind, dLambda, dg
    );

    // Switching contacts off trusts the linearised structure. Where the
    // step would switch off more than a tenth of the active contacts or
    // move a gap by more than a tenth of a radius (a few contacts holding a
    // soft structure), it is not taken: for the rest of the step the set
    // follows the law at the converged states (the step asks for it, then
    // for the update again), and the updates do not switch
    if (solved && switching)
    {
        bool trusted = !tooManyOff(set, due, kind);
        forAll(due, j)
        {
            trusted = trusted && mag(dg[j]) <= 0.1*set.radius(due[j]);
        }
        if (!trusted)
        {
            switchingTrusted_ = false;
            return nestedUpdate::refused;
        }
    }

    // The new multipliers and set, and the predictor of the next Newton
    // solve: the structure's linear response to the multiplier change,
    // dx = dx/dlambda dlambda (one more substitution), so that Newton
    // starts where the step on the multipliers assumed the structure to be
    // (Eq. 35 on the set of the law, without a predictor, if GMRES broke
    // down)
    scalarField change(n, scalar(0));
    forAll(due, j)
    {
        const label i = due[j];
        bool active = set.active(i);
        scalar lambda = set.lambda(i);
        if (!solved)
        {
            if (switching)
            {
                active = set.law(i).active(g[j], lambda);
            }
            lambda = active ? max(scalar(0), lambda - p[j]*g[j]) : 0;
        }
        else
        {
            // (a contact switched off moves the structure with its
            // dlambda, which makes its force zero in the linearised model)
            lambda =
                kind[j] == kept ? max(scalar(0), lambda0[j] + dLambda[j]) : 0;
            change[j] =
                kind[j] == releasedSpring ? dLambda[j] : lambda - lambda0[j];
            if (kind[j] != releasedFixed)
            {
                active = kind[j] == kept;
            }
        }
        set.set(i, active, lambda);
    }
    if (solved)
    {
        step_.response(stencil, change, solver, dwPredicted, dpsiPredicted);
    }

    ++updates_;
    return nestedUpdate::updated;
}


// ************************************************************************* //
