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

#include "augmentedLagrangian.H"
#include "dictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace beamContactLaws
{
    defineTypeNameAndDebug(augmentedLagrangian, 0);
    addToRunTimeSelectionTable(beamContactLaw, augmentedLagrangian, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamContactLaws::augmentedLagrangian::augmentedLagrangian
(
    const dictionary& dict,
    const wordList& kindKeywords
)
:
    beamContactLaw
    (
        dict,
        kindKeywords,
        wordList({"gapTolerance", "update", "maxUpdates"})
    ),
    gapTolerance_(dictionaryChecks::getPositive(dict, "gapTolerance")),
    insideNewton_(false),
    maxUpdates_
    (
        dict.found("maxUpdates")
      ? dictionaryChecks::getPositiveLabel(dict, "maxUpdates")
      : 50
    )
{
    const word update(dict.getOrDefault<word>("update", "nested"));
    if (update != "nested" && update != "insideNewton")
    {
        FatalIOErrorInFunction(dict)
            << "Unknown multiplier update '" << update << "' for entry"
            << " 'update' in dictionary " << dict.name() << nl
            << "Valid updates are (insideNewton nested)" << nl
            << exit(FatalIOError);
    }
    insideNewton_ = (update == "insideNewton");
}


// ************************************************************************* //
