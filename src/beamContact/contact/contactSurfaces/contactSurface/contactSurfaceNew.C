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

#include "contactSurface.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::contactSurface> Foam::contactSurface::New
(
    const word& name,
    const dictionary& dict,
    const Time& runTime
)
{
    if (!dict.found("type"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'type' is missing in dictionary " << dict.name() << nl
            << "Valid surface types are "
            << dictionaryConstructorTablePtr_->sortedToc() << nl
            << exit(FatalIOError);
    }
    const word surfaceType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(surfaceType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown surface type '" << surfaceType << "' for entry"
            << " 'type' in dictionary " << dict.name() << nl << nl
            << "Valid surface types are "
            << dictionaryConstructorTablePtr_->sortedToc() << nl
            << exit(FatalIOError);
    }

    return cstrIter()(name, dict, runTime);
}


// ************************************************************************* //
