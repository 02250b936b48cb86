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

#include "beamCentreline.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(beamCentreline, 0);
    defineRunTimeSelectionTable(beamCentreline, dictionary);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::tensor Foam::beamCentreline::triad(const vector& t, const vector& d2Hint)
{
    vector d2 = d2Hint - (d2Hint & t)*t;
    if (mag(d2) <= 1e-8*mag(d2Hint) || mag(d2Hint) < VSMALL)
    {
        // No hint, or one parallel to the tangent: the global axis least
        // aligned with it
        const vector a = cmptMag(t);
        const vector e =
            (a.x() <= a.y() && a.x() <= a.z()) ? vector(1, 0, 0)
          : (a.y() <= a.z()) ? vector(0, 1, 0) : vector(0, 0, 1);
        d2 = e - (e & t)*t;
    }
    d2 /= mag(d2);
    const vector d3 = t ^ d2;

    // Columns t, d2, d3
    return tensor(t, d2, d3).T();
}


// ************************************************************************* //
