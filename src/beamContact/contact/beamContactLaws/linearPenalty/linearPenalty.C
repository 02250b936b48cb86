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

#include "linearPenalty.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace beamContactLaws
{
    defineTypeNameAndDebug(linearPenalty, 0);
    addToRunTimeSelectionTable(beamContactLaw, linearPenalty, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamContactLaws::linearPenalty::linearPenalty
(
    const dictionary& dict,
    const wordList& kindKeywords
)
:
    beamContactLaw(dict, kindKeywords, wordList())
{}


// ************************************************************************* //
