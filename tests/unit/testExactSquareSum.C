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
    Unit test of exactSquareSum and of the residual norms of beamSystem
    built on it. The sum of 3000 vectors of magnitudes from 1e-9 to 1e3 has
    the same bits summed forwards, backwards, shuffled and as three partial
    sums added (the split of a parallel run); its norm 2^e sqrt(sum) is
    within 1e-15 of the long double norm. exponent(s) gives s < 2^e <= 2s.
    beamSystem's residual, force and moment norms are within 1e-15 of the
    long double ones, also for components of 1e300 (no overflow: 1e-15 of
    the norm of the values scaled by 1e-300), zero for no residual, and
    infinite for a non-finite component.

\*---------------------------------------------------------------------------*/

#include "exactSquareSum.H"
#include "beamSystem.H"
#include "Random.H"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- n vectors with components of random sign and magnitudes 10^[-9, 3]
List<vector> randomVectors(const label n, Random& rnd)
{
    List<vector> v(n);
    for (vector& x : v)
    {
        for (direction d = 0; d < 3; ++d)
        {
            const scalar m = std::pow(10.0, -9 + 12*rnd.sample01<scalar>());
            x[d] = (rnd.sample01<scalar>() < 0.5 ? -m : m);
        }
    }
    return v;
}


scalar largest(const UList<vector>& v)
{
    scalar s = 0;
    for (const vector& x : v)
    {
        s = max(s, cmptMax(cmptMag(x)));
    }
    return s;
}


exactSquareSum sumOf(const UList<vector>& v, const scalar s)
{
    const scalar f = std::ldexp(1.0, -exactSquareSum::exponent(s));
    exactSquareSum sum;
    for (const vector& x : v)
    {
        sum.add(x, f);
    }
    return sum;
}


long double referenceNorm(const UList<vector>& a, const UList<vector>& b)
{
    long double s = 0;
    for (const UList<vector>* v : {&a, &b})
    {
        for (const vector& x : *v)
        {
            for (direction d = 0; d < 3; ++d)
            {
                s += static_cast<long double>(x[d])*x[d];
            }
        }
    }
    return std::sqrt(s);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("exactSquareSum: the same bits in any order", "[exactSquareSum]")
{
    Random rnd(5);
    List<vector> v(randomVectors(3000, rnd));
    const scalar s = largest(v);
    const exactSquareSum forwards = sumOf(v, s);

    List<vector> w(v);
    std::reverse(w.begin(), w.end());
    const exactSquareSum backwards = sumOf(w, s);
    std::mt19937 g(7);
    std::shuffle(w.begin(), w.end(), g);
    const exactSquareSum shuffled = sumOf(w, s);

    exactSquareSum sum;
    sum += sumOf(SubList<vector>(v, 1000, 0), s);
    sum += sumOf(SubList<vector>(v, 1500, 1000), s);
    sum += sumOf(SubList<vector>(v, 500, 2500), s);
    const exactSquareSum split(sum);

    for (const exactSquareSum* x : {&backwards, &shuffled, &split})
    {
        CHECK(x->low() == forwards.low());
        CHECK(x->high() == forwards.high());
        CHECK(x->value() == forwards.value());
    }

    // The words survive a message
    const exactSquareSum copy(forwards.low(), forwards.high());
    CHECK(copy.value() == forwards.value());

    // The norm against long double
    const long double ref = referenceNorm(v, List<vector>());
    const scalar norm =
        std::ldexp(std::sqrt(forwards.value()), exactSquareSum::exponent(s));
    CHECK(std::abs(norm - ref)/ref < 1e-15);
}


TEST_CASE("exactSquareSum: the scale's exponent", "[exactSquareSum]")
{
    for (const scalar s : {1.0, 0.75, 3.0, 1e-300, 1e300, 4.9e-324, 1024.0})
    {
        const int e = exactSquareSum::exponent(s);
        CHECK(s < std::ldexp(1.0, e));
        CHECK(std::ldexp(1.0, e) <= 2*s);
    }
}


TEST_CASE("beamSystem: residual norms", "[exactSquareSum]")
{
    Random rnd(9);
    const label n = 400;
    for (const scalar scale : {1.0, 1e300, 1e-300})
    {
        beamSystem sys(n);
        const List<vector> a(randomVectors(n, rnd));
        const List<vector> b(randomVectors(n, rnd));
        List<vector> as(a), bs(b);
        forAll(a, c)
        {
            as[c] *= scale;
            bs[c] *= 1e-3*scale;
            sys.addResidual(c, as[c], bs[c]);
        }
        // (the reference of the scaled values is that of the unscaled
        // times the scale, a power of ten: relative 1e-16 apart)
        List<vector> bu(b);
        for (vector& x : bu)
        {
            x *= 1e-3;
        }
        const long double ref = referenceNorm(a, bu);
        const long double refN = referenceNorm(a, List<vector>());
        const long double refM = referenceNorm(List<vector>(), bu);
        INFO("scale " << scale);
        CHECK(std::abs(sys.residualNorm()/scale - ref)/ref < 1e-15);
        CHECK(std::abs(sys.forceResidualNorm()/scale - refN)/refN < 1e-15);
        CHECK(std::abs(sys.momentResidualNorm()/scale - refM)/refM < 1e-15);
    }

    beamSystem zero(10);
    CHECK(zero.residualNorm() == 0);
    CHECK(zero.forceResidualNorm() == 0);

    beamSystem bad(10);
    bad.addResidual(3, vector(1, 2, 3), vector::zero);
    bad.addResidual(4, vector(0, std::numeric_limits<scalar>::quiet_NaN(), 0),
                    vector::zero);
    CHECK_FALSE(std::isfinite(bad.residualNorm()));
    CHECK_FALSE(std::isfinite(bad.forceResidualNorm()));
    CHECK(bad.momentResidualNorm() == 0);

    // A change of the residuals after a norm is seen by the next
    beamSystem changed(4);
    changed.addResidual(0, vector(3, 0, 0), vector::zero);
    CHECK(changed.residualNorm() == 3);
    changed.addResidual(1, vector(0, 4, 0), vector::zero);
    CHECK(changed.residualNorm() == 5);
    changed.resetResiduals();
    CHECK(changed.residualNorm() == 0);
}


// ************************************************************************* //
