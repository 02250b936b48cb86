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

#include "contactKind.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::PtrList<Foam::contactKind> Foam::contactKind::New
(
    const dictionary& contactDict,
    const beamCollection& beams,
    const Time& runTime
)
{
    // Beam-to-beam contact is always asked for: its pairs entry is
    // required (pairs none where there are only surfaces)
    if (!contactDict.found("pairs"))
    {
        FatalIOErrorInFunction(contactDict)
            << "Entry 'pairs' is missing in dictionary " << contactDict.name()
            << nl << "Valid forms: 'pairs all;', a list of beam pairs,"
            << " 'pairs ((beam1 beam2) (beam1 beam3));', or 'pairs none;'"
            << " (only surfaces or self-contact)" << nl
            << exit(FatalIOError);
    }

    PtrList<contactKind> kinds;
    for (const word& key : dictionaryConstructorTablePtr_->sortedToc())
    {
        if (contactDict.found(key))
        {
            kinds.append
            (
                dictionaryConstructorTablePtr_->cfind(key)()
                (
                    contactDict,
                    beams,
                    runTime
                )
            );
        }
    }
    return kinds;
}


// ************************************************************************* //
