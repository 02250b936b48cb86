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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline bool Foam::surfaceContact::everyIteration() const
{
    return everyIteration_;
}


inline Foam::scalar Foam::surfaceContact::searchTime() const
{
    return searchTime_;
}


inline void Foam::surfaceContact::addReactions
(
    List<vector>& Fn,
    List<vector>& Fm
) const
{
    multiplierUpdates::addReactions(*this, Fn, Fm);
}


inline bool Foam::surfaceContact::lineContact() const
{
    return true;
}


inline void Foam::surfaceContact::addLineValues
(
    vectorField& force,
    scalarField& gap
) const
{
    addCellValues(force, gap);
}


// ************************************************************************* //
