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
    insideNewton_
    (
        dictionaryChecks::getChoiceOrDefault
        (
            dict, "update", "nested", {"insideNewton", "nested"}
        ) == "insideNewton"
    ),
    maxUpdates_
    (
        dict.found("maxUpdates")
      ? dictionaryChecks::getPositiveLabel(dict, "maxUpdates")
      : 50
    )
{}


// ************************************************************************* //
