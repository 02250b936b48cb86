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

#include "beamContactLaw.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::beamContactLaw> Foam::beamContactLaw::New
(
    const dictionary& dict,
    const wordList& kindKeywords
)
{
    if (!dict.found("law"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'law' is missing in dictionary " << dict.name() << nl
            << "Valid contact laws are "
            << dictionaryConstructorTablePtr_->sortedToc() << nl
            << exit(FatalIOError);
    }
    const word lawType(dict.get<word>("law"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(lawType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown contact law '" << lawType << "' for entry 'law' in"
            << " dictionary " << dict.name() << nl << nl
            << "Valid contact laws are "
            << dictionaryConstructorTablePtr_->sortedToc() << nl
            << exit(FatalIOError);
    }

    return cstrIter()(dict, kindKeywords);
}


// ************************************************************************* //
