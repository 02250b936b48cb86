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

#include "beamModel.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::beamModel::contactChanged
(
    beamLinearSolver& solver,
    const beamSystem& system
)
{
    for (contactKind& k : contact_)
    {
        if (contactChanged(k, solver, system))
        {
            return true;
        }
    }
    return false;
}


bool Foam::beamModel::contactChanged
(
    contactKind& k,
    beamLinearSolver& solver,
    const beamSystem& system
)
{
    // The active set, then the nested multiplier update; once more if the
    // update did not trust itself to switch contacts (the law then
    // switches them first)
    typedef contactKind::nestedUpdate nestedUpdate;
    for (label pass = 0; pass < 2; ++pass)
    {
        if (k.updateActiveSet(true))
        {
            return true;
        }
        List<vector> dw, dpsi;
        const nestedUpdate update =
            k.updateMultipliersNested(solver, system, dw, dpsi);
        if (update == nestedUpdate::updated)
        {
            if (dw.size())
            {
                correct(dw, dpsi);
            }
            return true;
        }
        if (update == nestedUpdate::none)
        {
            return false;
        }
    }
    return false;
}


Foam::string Foam::beamModel::contactPassThrough(const scalar t) const
{
    string message;
    for (const contactKind& k : contact_)
    {
        if (message.empty())
        {
            message = k.passThrough(t);
        }
    }
    return message;
}


Foam::scalar Foam::beamModel::contactSearchTime() const
{
    scalar seconds = 0;
    for (const contactKind& k : contact_)
    {
        seconds += k.searchTime();
    }
    return seconds;
}


Foam::label Foam::beamModel::nActiveContacts() const
{
    label n = 0;
    for (const contactKind& k : contact_)
    {
        n += k.nActive();
    }
    return n;
}


// ************************************************************************* //
