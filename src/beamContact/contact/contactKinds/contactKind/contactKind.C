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
#include "dictionaryChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(contactKind, 0);
    defineRunTimeSelectionTable(contactKind, dictionary);
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::scalar Foam::contactKind::searchDistance
(
    const dictionary& contactDict,
    const beamCollection& beams
)
{
    scalar Rmax = 0;
    for (const beam& b : beams)
    {
        Rmax = max(Rmax, b.section().radius());
    }
    return
        dictionaryChecks::getPositiveOrDefault
        (
            contactDict,
            "searchDistance",
            Rmax
        );
}


// ************************************************************************* //
