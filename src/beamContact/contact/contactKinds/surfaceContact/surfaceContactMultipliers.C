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

#include "surfaceContact.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::surfaceContact::updateMultipliersInside(const label iteration)
{
    if (iteration < 3)
    {
        return;
    }
    for (pair& p : pairs_)
    {
        const beamContactLaw& L = surfaces_[p.surface].law();
        if (p.active && p.valid && L.multipliers() && L.insideNewton())
        {
            p.lambda = L.updated(p.gap, p.lambda);
            setForce(p);
        }
    }
}


Foam::contactKind::nestedUpdate
Foam::surfaceContact::updateMultipliersNested
(
    beamLinearSolver&,
    const beamSystem&,
    List<vector>&,
    List<vector>&
)
{
    bool due = false;
    bool inside = false;
    label maxUpdates = 0;
    for (const pair& p : pairs_)
    {
        const beamContactLaw& L = surfaces_[p.surface].law();
        if (p.active && p.valid && L.multipliers())
        {
            const bool open = mag(p.gap) > L.gapTolerance();
            (L.insideNewton() ? inside : due) |= open;
            maxUpdates = max(maxUpdates, L.maxUpdates());
        }
    }
    if (!due && !inside)
    {
        return nestedUpdate::none;
    }
    if (updates_ >= maxUpdates)
    {
        // No updates left: the gap still open is the step's failure
        return nestedUpdate::none;
    }
    ++updates_;
    if (inside)
    {
        // Inside Newton: the updates go on in the next iterations
        return nestedUpdate::updated;
    }
    for (pair& p : pairs_)
    {
        const beamContactLaw& L = surfaces_[p.surface].law();
        if (p.active && p.valid && L.multipliers() && !L.insideNewton())
        {
            p.lambda = L.updated(p.gap, p.lambda);
            setForce(p);
        }
    }
    return nestedUpdate::updated;
}


// ************************************************************************* //
