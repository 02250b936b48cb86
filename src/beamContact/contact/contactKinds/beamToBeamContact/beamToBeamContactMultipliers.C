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
    Multipliers of the augmented Lagrangian law: the update inside Newton
    (Eq. 35 at every iteration) and the nested update, a Newton step on the
    multipliers: with the structure linearised at the converged state, the
    gaps respond to multiplier changes dlambda as dg = S dlambda,
    S = G dx/dlambda, dx/dlambda = -J^-1 B (B the forces of unit
    multipliers, G = dg/dx the gap gradients, J the Newton tangent with the
    penalty stiffness). The update solves S dlambda = -g for the contacts
    it keeps. Eq. 35 (dlambda = -p_n g, i.e. S = 1/p_n, a rigid structure)
    contracts the gaps only by K/(K + p_n) per update, K the stiffness of
    the structure at the contact, which for a line of contacts between
    stiff beams is >> p_n in its short-wave modes: hundreds of updates per
    step. The fixed point is the same, g = 0.

    The first updates of a step also switch contacts (a primal-dual active
    set method): an inactive contact penetrating beyond the tolerance is
    switched on, an active one that the step would pull is switched off,
    both within the same linearised step instead of one Newton solve each.
    The linear solve of the step: multiplierStep.H.

\*---------------------------------------------------------------------------*/

#include "beamToBeamContact.H"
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

bool Foam::beamToBeamContact::activeByLaw
(
    const contactPair& p,
    const scalar g
) const
{
    // An active contact is switched off where it would pull, an inactive
    // one on where it penetrates beyond the gap tolerance (within it, it
    // stays open: a contact at the threshold would otherwise cycle)
    const beamContactLaw& L = law(p);
    return
        p.active
      ? L.active(g, p.lambda)
      : L.active(g + L.gapTolerance(), p.lambda);
}


bool Foam::beamToBeamContact::tooManyOff
(
    const labelUList& due,
    const labelUList& kind
) const
{
    label nActive = 0, nOff = 0;
    forAll(due, j)
    {
        nActive += pairs_[due[j]].active;
        nOff += kind[j] == releasedSpring;
    }
    return 10*nOff > nActive;
}


bool Foam::beamToBeamContact::solveMultiplierStep
(
    const bool switching,
    const beamSystem& system,
    beamLinearSolver& solver,
    const labelUList& due,
    const multiplierStencil& stencil,
    const scalarField& lambda0,
    const scalarField& g,
    labelList& kind,
    scalarField& dLambda,
    scalarField& dg
)
{
    // Kept and released contacts until the set holds (the rules: see
    // updateMultipliersNested), each set solved with the penalties of the
    // Newton tangent J (D: p_n of the active contacts) and of the second
    // tangent J' (D': p' of the kept, 0 of those switched off)
    const label n = due.size();
    scalarField D(n, scalar(0)), Dp(n), pStiff(n);
    scalar target = GREAT;
    forAll(due, j)
    {
        const contactPair& q = pairs_[due[j]];
        if (q.active)
        {
            D[j] = law(q).penalty();
        }
        pStiff[j] = max(D[j], shortWaveStiffness(due[j]));
        target = min(target, 0.1*law(q).gapTolerance());
        kind[j] =
            !switching ? (q.active ? kept : releasedFree)
          : activeByLaw(q, g[j]) ? kept
          : q.active ? releasedSpring
          : releasedFree;
    }
    bitSet flipped(n);
    for (label pass = 0; pass < 10; ++pass)
    {
        forAll(due, j)
        {
            Dp[j] =
                kind[j] == kept ? pStiff[j]
              : kind[j] == releasedFixed ? D[j]
              : 0;
        }
        beamLinearSolver* stiff =
            step_.secondTangent(system, stencil, D, Dp, solver);
        if
        (
            !stiff
         || !step_.solve
            (
                stencil, kind, lambda0, g, D, Dp, target, *stiff, dLambda,
                dg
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
             && g[j] + dg[j] < -law(pairs_[due[j]]).gapTolerance();
            if (release || keep)
            {
                kind[j] =
                    keep ? kept
                  : !switching ? releasedFixed
                  : pairs_[due[j]].active ? releasedSpring
                  : releasedFree;
                flipped.set(j);
                changed = true;
            }
        }
        if (!changed || (switching && tooManyOff(due, kind)))
        {
            // (a switching step with too many contacts off is not taken:
            // updateMultipliersNested)
            break;
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamToBeamContact::updateMultipliersInside(const label iteration)
{
    if (iteration < 3)
    {
        return;
    }
    bool any = false;
    forAll(pairs_, i)
    {
        contactPair& p = pairs_[i];
        const beamContactLaw& L = law(p);
        if
        (
            p.active && p.valid && L.multipliers() && L.insideNewton()
         && updates_ < L.maxUpdates()
        )
        {
            p.lambda = L.updated(kernels_[i].gap, p.lambda);
            any = true;
        }
    }
    updates_ += any;
}


Foam::string Foam::beamToBeamContact::updatesUsedUp
(
    const scalar t
) const
{
    // A converged step whose multipliers ran out of updates with a gap
    // still beyond the tolerance (an active contact within it would have
    // been due for an update otherwise)
    label worst = -1;
    forAll(pairs_, i)
    {
        const contactPair& p = pairs_[i];
        const beamContactLaw& L = law(p);
        const scalar g = mag(kernels_[i].gap);
        if
        (
            p.active && p.valid && L.multipliers() && g >= L.gapTolerance()
         && (worst < 0 || g > mag(kernels_[worst].gap))
        )
        {
            worst = i;
        }
    }
    if (worst < 0)
    {
        return string();
    }
    const contactPair& p = pairs_[worst];
    OStringStream os;
    os  << "The augmented Lagrangian multipliers of the step to time " << t
        << " used all their updates (maxUpdates " << law(p).maxUpdates()
        << ") with a gap |g| = " << mag(kernels_[worst].gap) << " m of "
        << pairName(p).c_str() << " (" << cells(p).c_str() << ") still"
        << " above gapTolerance " << law(p).gapTolerance() << " m. Raise"
        << " maxUpdates, take smaller steps (deltaT, or adjustTimeStep) or"
        << " raise the penalty";
    return os.str();
}


Foam::beamToBeamContact::nestedUpdate
Foam::beamToBeamContact::updateMultipliersNested
(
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
    // laws (updateActiveSet leaves their state to it). Due if a gap is
    // beyond its tolerance or the law would switch a contact.
    bool insideDue = false;
    bool nestedDue = false;
    bool switching = false;
    DynamicList<label> due;
    forAll(pairs_, i)
    {
        const contactPair& p = pairs_[i];
        const beamContactLaw& L = law(p);
        const scalar g = kernels_[i].gap;
        if (!p.valid || !L.multipliers() || updates_ >= L.maxUpdates())
        {
            continue;
        }
        if (L.insideNewton())
        {
            insideDue = insideDue || (p.active && mag(g) >= L.gapTolerance());
            continue;
        }
        const bool switches = nestedSwitching(L);
        switching = switching || switches;
        if (p.active || switches)
        {
            due.append(i);
            nestedDue = nestedDue
             || (switches && activeByLaw(p, g) != p.active)
             || (p.active && mag(g) >= L.gapTolerance());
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
    multiplierStencils(due, stencil);
    const label n = due.size();
    scalarField lambda0(n), g(n), p(n), dLambda;
    labelList kind(n);
    forAll(due, j)
    {
        const contactPair& q = pairs_[due[j]];
        lambda0[j] = q.lambda;
        g[j] = kernels_[due[j]].gap;
        p[j] = law(q).penalty();
    }
    scalarField dg;
    const bool solved = solveMultiplierStep
    (
        switching, system, solver, due, stencil, lambda0, g, kind, dLambda,
        dg
    );

    // Switching contacts off trusts the linearised structure. Where the
    // step would switch off more than a tenth of the active contacts or
    // move a gap by more than a tenth of a radius (a few contacts holding a
    // soft structure), it is not taken: for the rest of the step the set
    // follows the law at the converged states (beamModel::contactChanged
    // asks for it, then for the update again), and the updates do not
    // switch
    if (solved && switching)
    {
        bool trusted = !tooManyOff(due, kind);
        forAll(due, j)
        {
            const contactPair& q = pairs_[due[j]];
            trusted = trusted
             && mag(dg[j]) <= 0.1*min
                (
                    beams_[q.beamA].section().radius(),
                    beams_[q.beamB].section().radius()
                );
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
        contactPair& q = pairs_[due[j]];
        if (!solved)
        {
            if (switching)
            {
                q.active = law(q).active(g[j], q.lambda);
            }
            q.lambda = q.active ? max(scalar(0), q.lambda - p[j]*g[j]) : 0;
            continue;
        }
        // (a contact switched off moves the structure with its dlambda,
        // which makes its force zero in the linearised model)
        q.lambda =
            kind[j] == kept ? max(scalar(0), lambda0[j] + dLambda[j]) : 0;
        change[j] =
            kind[j] == releasedSpring ? dLambda[j] : q.lambda - lambda0[j];
        if (kind[j] != releasedFixed)
        {
            q.active = kind[j] == kept;
        }
    }
    if (solved)
    {
        step_.response(stencil, change, solver, dwPredicted, dpsiPredicted);
    }

    ++updates_;
    return nestedUpdate::updated;
}


// ************************************************************************* //
