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

#include "quadraticPenalty.H"
#include "dictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace beamContactLaws
{
    defineTypeNameAndDebug(quadraticPenalty, 0);
    addToRunTimeSelectionTable(beamContactLaw, quadraticPenalty, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamContactLaws::quadraticPenalty::quadraticPenalty
(
    const dictionary& dict,
    const wordList& kindKeywords
)
:
    beamContactLaw(dict, kindKeywords, wordList({"regularisation"})),
    gBar_(dictionaryChecks::getPositive(dict, "regularisation"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::beamContactLaws::quadraticPenalty::force
(
    const scalar g,
    const scalar
) const
{
    if (g <= 0)
    {
        return penalty_*(0.5*gBar_ - g);
    }
    if (g <= gBar_)
    {
        return 0.5*penalty_/gBar_*sqr(gBar_ - g);
    }
    return 0;
}


Foam::scalar Foam::beamContactLaws::quadraticPenalty::stiffness
(
    const scalar g,
    const scalar
) const
{
    if (g <= 0)
    {
        return -penalty_;
    }
    if (g <= gBar_)
    {
        return -penalty_/gBar_*(gBar_ - g);
    }
    return 0;
}


// ************************************************************************* //
