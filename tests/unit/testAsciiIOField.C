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
Description
    Unit test of asciiIOField::writeList (src/beamContact/asciiIOField):
    lists of vectors and tensors written by it must have exactly the
    characters of OpenFOAM's own ASCII writer (os << list, UList::writeList)
    at 6, 12 and 17 digits, for random values over many magnitudes, signed
    zeros and integers among them; lists it leaves to OpenFOAM (10 values
    or fewer, uniform ones, binary streams) must be left untouched (false,
    nothing written). Exact comparison: no tolerance.

\*---------------------------------------------------------------------------*/

#include "asciiIOField.H"
#include "StringStream.H"
#include "tensorField.H"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

scalar randomValue(std::mt19937_64& rnd)
{
    std::uniform_real_distribution<double> mantissa(-10, 10);
    std::uniform_int_distribution<int> exponent(-20, 20), kind(0, 9);
    switch (kind(rnd))
    {
        case 0: return 0.0;
        case 1: return -0.0;
        case 2: return std::round(mantissa(rnd)*100);
        default: return mantissa(rnd)*std::pow(10.0, exponent(rnd));
    }
}


template<class Type>
void checkList(const label n, const int precision, std::mt19937_64& rnd)
{
    Field<Type> list(n);
    for (Type& v : list)
    {
        for (direction c = 0; c < pTraits<Type>::nComponents; ++c)
        {
            setComponent(v, c) = randomValue(rnd);
        }
    }
    OStringStream ours, theirs;
    ours.precision(precision);
    theirs.precision(precision);
    REQUIRE(asciiIOField<Type>::writeList(ours, list));
    theirs << list;
    CHECK(ours.str() == theirs.str());
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE
(
    "asciiIOField writes lists with the characters of OpenFOAM",
    "[asciiIOField]"
)
{
    std::mt19937_64 rnd(20261221);
    for (const int precision : {6, 12, 17})
    {
        for (const label n : {11, 12, 50, 1000})
        {
            checkList<vector>(n, precision, rnd);
            checkList<tensor>(n, precision, rnd);
        }
    }

    // Left to OpenFOAM: short and uniform lists, binary streams
    OStringStream os;
    const vector v(1, 2, 3);
    CHECK(!asciiIOField<vector>::writeList(os, vectorField(10, v)));
    CHECK(!asciiIOField<vector>::writeList(os, vectorField(20, v)));
    OStringStream binary(IOstream::BINARY);
    vectorField varied(20);
    forAll(varied, i)
    {
        varied[i] = vector(i, 0, 0);
    }
    CHECK(!asciiIOField<vector>::writeList(binary, varied));
    CHECK(os.str().empty());
    CHECK(binary.str().empty());
}


// ************************************************************************* //
