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

#include "multiplierUpdates.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::multiplierUpdates::multiplierUpdates(const label nCells)
:
    updates_(0),
    stepUpdates_(0),
    switchingTrusted_(true),
    dynamic_(false),
    step_(nCells)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::multiplierUpdates::activeByLaw
(
    const beamContactLaw& L,
    const bool active,
    const scalar lambda,
    const scalar g
)
{
    // An active contact is switched off where it would pull, an inactive
    // one on where it penetrates beyond the gap tolerance (within it, it
    // stays open: a contact at the threshold would otherwise cycle)
    return
        active
      ? L.active(g, lambda)
      : L.active(g + L.gapTolerance(), lambda);
}


bool Foam::multiplierUpdates::check
(
    constraintSet& set,
    const label i,
    const bool release,
    bool& switched
) const
{
    const beamContactLaw& L = set.law(i);
    const bool was = set.active(i);
    const scalar g = set.gap(i);
    scalar lambda = set.lambda(i);
    bool active = L.active(g, lambda) || (was && !release);

    // At a converged state the nested update decides the active state
    // of its contacts (its first updates of a step), else a contact
    // with multipliers keeps its state within the gap tolerance (it
    // would otherwise cycle between the two states at the threshold)
    if (release && nestedSwitching(L))
    {
        active = was;
    }
    else if (release && L.multipliers())
    {
        active = activeByLaw(L, was, lambda, g);
    }

    // At a converged state a penalty contact that has switched once in
    // this step is not released again: a contact at the threshold (on:
    // it opens by a hair; off: it penetrates by a hair) would otherwise
    // cycle between the two states, and so would sets of such
    // contacts. A penetrating contact is always switched on. (With
    // multipliers the nested updates move the threshold: the set
    // follows them, up to maxUpdates.)
    if (release && active != was && !L.multipliers())
    {
        if (switched && !active)
        {
            active = true;
        }
        switched = true;
    }
    if (!active && L.multipliers())
    {
        lambda = 0;
    }
    set.set(i, active, lambda);
    return active != was;
}


void Foam::multiplierUpdates::inside
(
    constraintSet& set,
    const label iteration
)
{
    if (iteration < 3)
    {
        return;
    }
    bool any = false;
    for (label i = 0; i < set.nConstraints(); ++i)
    {
        const beamContactLaw& L = set.law(i);
        if
        (
            set.active(i) && set.valid(i) && L.multipliers()
         && L.insideNewton() && updates_ < L.maxUpdates()
        )
        {
            set.set(i, true, L.updated(set.gap(i), set.lambda(i)));
            any = true;
        }
    }
    updates_ += any;
}


Foam::label Foam::multiplierUpdates::open(const constraintSet& set)
{
    // A converged step whose multipliers ran out of updates with a gap
    // still beyond the tolerance (an active contact within it would have
    // been due for an update otherwise)
    label worst = -1;
    for (label i = 0; i < set.nConstraints(); ++i)
    {
        const beamContactLaw& L = set.law(i);
        const scalar g = mag(set.gap(i));
        if
        (
            set.active(i) && set.valid(i) && L.multipliers()
         && g >= L.gapTolerance()
         && (worst < 0 || g > mag(set.gap(worst)))
        )
        {
            worst = i;
        }
    }
    return worst;
}


void Foam::multiplierUpdates::addReactions
(
    const constraintSet& set,
    List<vector>& Fn,
    List<vector>& Fm
)
{
    DynamicList<label> held;
    DynamicList<scalar> lambda;
    for (label i = 0; i < set.nConstraints(); ++i)
    {
        if (set.active(i) && set.valid(i) && set.lambda(i) != 0)
        {
            held.append(i);
            lambda.append(set.lambda(i));
        }
    }
    if (held.size())
    {
        multiplierStencil stencil;
        set.stencils(held, stencil);
        stencil.forces(lambda, Fn, Fm);
    }
}


void Foam::multiplierUpdates::store()
{
    stepUpdates_ = updates_;
    updates_ = 0;
    switchingTrusted_ = true;
}


void Foam::multiplierUpdates::restore()
{
    updates_ = 0;
    switchingTrusted_ = true;
}


// ************************************************************************* //
