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

#include "circularArc.H"
#include "dictionaryChecks.H"
#include "unitConversion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace beamCentrelines
{
    defineTypeNameAndDebug(circularArc, 0);
    addToRunTimeSelectionTable(beamCentreline, circularArc, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::beamCentrelines::circularArc::circularArc(const dictionary& dict)
:
    beamCentreline(),
    centre_
    (
        dictionaryChecks::checkKeywords
        (
            dict,
            {
                "type", "centre", "radius", "normal", "referenceDirection",
                "startAngle", "endAngle", "sectionAngle"
            }
        ).get<vector>("centre")
    ),
    radius_(dictionaryChecks::getPositive(dict, "radius")),
    n_(dictionaryChecks::getDirection(dict, "normal")),
    e1_(dictionaryChecks::getDirection(dict, "referenceDirection")),
    e2_(Zero),
    phi0_(degToRad(dict.get<scalar>("startAngle"))),
    sweep_(degToRad(dict.get<scalar>("endAngle")) - phi0_),
    sectionAngle_(degToRad(dict.getOrDefault<scalar>("sectionAngle", 0)))
{
    // Both are unit vectors here: the reference direction must lie in the
    // plane of the arc (it was projected silently before)
    if (mag(e1_ & n_) > 1e-6)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'referenceDirection' " << e1_ << " must be"
            << " perpendicular to 'normal' " << n_ << " (it gives angle 0"
            << " in the plane of the arc) in dictionary " << dict.name()
            << nl << exit(FatalIOError);
    }
    e1_ /= mag(e1_);
    e2_ = n_ ^ e1_;

    if (mag(sweep_) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'startAngle' and 'endAngle' must differ"
            << " in dictionary " << dict.name() << nl << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::beamCentrelines::circularArc::position(const scalar s) const
{
    const scalar phi = angle(s);
    return centre_ + radius_*(::cos(phi)*e1_ + ::sin(phi)*e2_);
}


Foam::tensor Foam::beamCentrelines::circularArc::triad(const scalar s) const
{
    const scalar phi = angle(s);
    const scalar sense = sign(sweep_);
    const vector t = sense*(-::sin(phi)*e1_ + ::cos(phi)*e2_);
    const vector n3 = sense*n_;
    const vector n2 = n3 ^ t;
    const scalar c = ::cos(sectionAngle_);
    const scalar sn = ::sin(sectionAngle_);
    const vector d2 = c*n2 + sn*n3;
    const vector d3 = c*n3 - sn*n2;
    return tensor(t, d2, d3).T();
}


// ************************************************************************* //
