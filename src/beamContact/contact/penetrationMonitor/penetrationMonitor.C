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

#include "penetrationMonitor.H"
#include "dictionaryChecks.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::penetrationMonitor::penetrationMonitor(const dictionary& contactDict)
:
    fraction_
    (
        dictionaryChecks::getPositiveOrDefault
        (
            contactDict,
            "penetrationWarning",
            0.1
        )
    ),
    warned_(),
    largest_(0),
    largestFraction_(0),
    largestWhere_(),
    largestTime_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::penetrationMonitor::warning
(
    const scalar t,
    const string& pair,
    const string& where,
    const scalar depth,
    const scalar R
) const
{
    WarningInFunction
        << "Contact penetration at time " << t << ": " << pair.c_str()
        << " (" << where.c_str() << ") penetrate by " << depth
        << " m, " << 100*depth/R << " % of the smaller radius " << R
        << " m (warned from " << 100*fraction_ << " %, entry"
        << " penetrationWarning of the contact dictionary)." << nl
        << "    Is the penalty in the right units (point contact N/m,"
        << " line and surface contact N/m^2)? It would have to be about "
        << depth/(fraction_*R) << " times larger to keep this contact"
        << " below " << 100*fraction_ << " %. (Warned once per pair.)"
        << endl;
}


void Foam::penetrationMonitor::report() const
{
    if (largest_ > 0)
    {
        Info<< "Largest contact penetration of the run: " << largest_
            << " m, " << 100*largestFraction_ << " % of the smaller radius ("
            << largestWhere_.c_str() << ", time " << largestTime_ << ")"
            << endl;
    }
    else
    {
        Info<< "Largest contact penetration of the run: none" << endl;
    }
}


// ************************************************************************* //
