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

#include "straightLine.H"
#include "dictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace beamCentrelines
{
    defineTypeNameAndDebug(straightLine, 0);
    addToRunTimeSelectionTable(beamCentreline, straightLine, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamCentrelines::straightLine::straightLine(const dictionary& dict)
:
    beamCentreline(),
    start_
    (
        dictionaryChecks::checkKeywords
        (
            dict,
            {"type", "start", "direction", "length", "orientation"}
        ).get<vector>("start")
    ),
    direction_(dictionaryChecks::getDirection(dict, "direction")),
    length_(dictionaryChecks::getPositive(dict, "length")),
    triad_
    (
        beamCentreline::triad
        (
            direction_,
            dict.getOrDefault<vector>("orientation", Zero)
        )
    )
{
    if (dict.found("orientation"))
    {
        const vector d2 = dict.get<vector>("orientation");
        if (mag(d2 - (d2 & direction_)*direction_) <= 1e-8*mag(d2))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'orientation' " << d2 << " in dictionary "
                << dict.name() << " is zero or (nearly) parallel to"
                << " 'direction' " << direction_ << ": it must give the"
                << " cross-section axis d2, across the beam" << nl
                << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
