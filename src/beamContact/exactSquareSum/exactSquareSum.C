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

#include "exactSquareSum.H"
#include <cmath>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

int Foam::exactSquareSum::exponent(const scalar largest)
{
    // largest = m 2^e with 0.5 <= m < 1
    int e = 0;
    std::frexp(largest, &e);
    return e;
}


Foam::scalar Foam::exactSquareSum::value() const
{
    // Each word to a double, then the steps of 2^-100: a few roundings,
    // the same for the same sum
    static const scalar step = std::ldexp(1.0, -100);
    const scalar high = static_cast<scalar>(this->high());
    const scalar low = static_cast<scalar>(this->low());
    return (high*18446744073709551616.0 + low)*step;
}


// ************************************************************************* //
