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
#include "dictionaryChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(beamContactLaw, 0);
    defineRunTimeSelectionTable(beamContactLaw, dictionary);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- The keywords of the kind, law and penalty and those of the law
    Foam::wordList validKeywords
    (
        const Foam::wordList& kindKeywords,
        const Foam::wordList& lawKeywords
    )
    {
        Foam::wordList valid(kindKeywords);
        valid.append(Foam::wordList({"law", "penalty"}));
        valid.append(lawKeywords);
        return valid;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamContactLaw::beamContactLaw
(
    const dictionary& dict,
    const wordList& kindKeywords,
    const wordList& lawKeywords
)
:
    penalty_
    (
        dictionaryChecks::getPositive
        (
            dictionaryChecks::checkKeywords
            (
                dict,
                validKeywords(kindKeywords, lawKeywords)
            ),
            "penalty"
        )
    )
{}


// ************************************************************************* //
