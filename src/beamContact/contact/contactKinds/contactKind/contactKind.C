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
#include "mathematicalConstants.H"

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


void Foam::contactKind::checkCells
(
    const dictionary& dict,
    const beam& b,
    const string& role
)
{
    if (b.nCells() >= minCells)
    {
        return;
    }
    // The beam's entry when dict lies in constant/beamProperties
    const dictionary* beamsPtr = dict.topDict().subDictPtr("beams");
    const dictionary* beamPtr =
        beamsPtr ? beamsPtr->subDictPtr(b.name()) : nullptr;
    const dictionary& beamDict = beamPtr ? *beamPtr : dict;
    FatalIOErrorInFunction(beamDict)
        << "Beam '" << b.name() << "' has nCells " << b.nCells()
        << ", fewer than the " << label(minCells) << " that a beam in contact"
        << " needs (it " << role.c_str() << ")." << nl
        << "With fewer cells the contact force is off by more than 5 %"
        << " of the converged one: perpendicular beams (point contact) "
        << "+76 % at 5 cells, +11 % at 9, +6.7 % at 11, +4.8 % at 13; a"
        << " beam of 1 cell cannot bend, one of 2 or 4 meets the contact"
        << " by turning its cells; twisted beams (line contact) fail below"
        << " 6 cells (README, Contact)." << nl
        << "Set its nCells to " << label(minCells) << " or more." << nl
        << exit(FatalIOError);
}


Foam::scalar Foam::contactKind::shortWaveStiffness(const beam& b)
{
    const scalar k = constant::mathematical::pi/b.cellLength();
    const beamSection& S = b.section();
    const scalar EI = min(S.CM().y(), S.CM().z());
    const scalar GA = min(S.CN().y(), S.CN().z());
    return 1/(1/(EI*pow4(k)) + 1/(GA*sqr(k)));
}


void Foam::contactKind::checkPenalty
(
    const scalar penalty,
    const scalar k,
    const bool line,
    const string& what
)
{
    if (penalty > 100*k)
    {
        WarningInFunction
            << "The penalty " << penalty << (line ? " N/m^2" : " N/m")
            << " of " << what.c_str() << " is " << penalty/k << " times the"
            << " beams' stiffness against a gap that varies from cell to"
            << " cell (" << k << (line ? " N/m^2" : " N/m") << ", their"
            << " short-wave stiffness at the cell length): Newton may not"
            << " converge. Is it in the right units (point contact N/m,"
            << " line and surface contact N/m^2)? A penalty up to about "
            << k << " keeps the contact within what the beams resolve"
            << endl;
    }
}


// ************************************************************************* //
