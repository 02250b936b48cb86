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
    Unit test of the number output (src/charconvNumPut, put into the
    global locale when libbeamContact is loaded, checked first): every
    double written by a std::ostringstream (as OpenFOAM's OStringStream and
    OFstream are) in the default format must have exactly the characters
    of printf "%.*g" with the stream's precision, for 1..20 digits, for
    random numbers over the whole range of exponents (subnormals
    included), signed zeros, integers, powers of ten and their neighbours,
    round-half decimals of 2 to 18 digits, infinities and NaN; and the
    formats the facet leaves to the standard one (scientific, fixed,
    showpoint, a field width) must keep theirs; writeGeneral (every
    precision 1..17 on the same numbers) and writeInteger (the rows of
    contacts.dat) must give the characters of printf and std::to_string.
    Exact comparison: no tolerance.

\*---------------------------------------------------------------------------*/

#include "charconvNumPut.H"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

std::string printfG(const int precision, const double x)
{
    char buf[512];
    std::snprintf(buf, sizeof(buf), "%.*g", precision, x);
    return buf;
}


std::string streamed(const int precision, const double x)
{
    std::ostringstream os;
    os.precision(precision);
    os << x;
    return os.str();
}


std::vector<double> samples()
{
    std::vector<double> x =
    {
        0.0, -0.0, 1.0, -1.0, 0.5, 0.25, 0.1, 1e-300, 5e-324, 2.5e-310,
        1e300, 1.7976931348623157e308, 123456789012.0, 1234567890123.0,
        0.125, 2.5, 1.5e-5, 9.999999999995, 99999999999.95,
        std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()
    };
    std::mt19937_64 rnd(20261220);
    std::uniform_real_distribution<double> mantissa(-10, 10);
    std::uniform_int_distribution<int> exponent(-320, 308);
    std::uniform_int_distribution<long long> integer(-1000000000, 1000000000);
    for (int i = 0; i < 20000; ++i)
    {
        x.push_back(mantissa(rnd)*std::pow(10.0, exponent(rnd)));
        x.push_back(mantissa(rnd));
        x.push_back(double(integer(rnd)));
    }
    // Powers of ten and their neighbours (the decimal exponent of the fast
    // path), and decimals of 2 ... 18 digits ending in 5 (round-half cases
    // at every precision: the nearest double lies just above or below)
    for (int k = -20; k <= 30; ++k)
    {
        const double t = std::pow(10.0, k);
        const double below = std::nextafter(t, 0.0);
        const double above = std::nextafter(t, 1e300);
        for (const double y : {t, below, above})
        {
            x.push_back(y);
            x.push_back(-y);
        }
    }
    std::uniform_int_distribution<int> digits(1, 17), shift(-18, 12);
    std::uniform_int_distribution<int> digit(0, 9), leading(1, 9);
    for (int i = 0; i < 20000; ++i)
    {
        const int d = digits(rnd);
        long long n = leading(rnd);
        for (int j = 1; j < d; ++j)
        {
            n = 10*n + digit(rnd);
        }
        const double half = double(10*n + 5);
        x.push_back(half*std::pow(10.0, shift(rnd)));
        x.push_back(half/std::pow(10.0, d + 1));
    }
    return x;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE
(
    "streams write doubles with the characters of printf %.*g",
    "[numberOutput]"
)
{
    // Installed by loading libbeamContact
    REQUIRE(Foam::charconvNumPutInUse());

    const std::vector<double> x(samples());
    long checked = 0, different = 0;
    std::string first;
    for (const int p : {1, 2, 6, 8, 12, 15, 16, 17, 20})
    {
        for (const double v : x)
        {
            const std::string a(streamed(p, v)), b(printfG(p, v));
            ++checked;
            if (a != b)
            {
                if (!different++)
                {
                    first = a + " against printf " + b;
                }
            }
        }
    }
    INFO
    (
        checked << " numbers, " << different << " different; first: "
     << first
    );
    CHECK(checked > 500000);
    CHECK(different == 0);

    // NaN: printf writes "nan" or "-nan" by its sign
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(streamed(12, nan) == printfG(12, nan));
    CHECK(streamed(12, -nan) == printfG(12, -nan));
}


TEST_CASE
(
    "writeGeneral and writeInteger give the characters of printf",
    "[numberOutput]"
)
{
    char buf[64];
    long checked = 0, different = 0;
    std::string first;
    const std::vector<double> x(samples());
    for (int p = 1; p <= 17; ++p)
    {
        for (const double v : x)
        {
            char* end = Foam::writeGeneral(buf, buf + sizeof(buf), v, p);
            const std::string a(buf, end), b(printfG(p, v));
            ++checked;
            if (a != b && !different++)
            {
                first = a + " against printf " + b;
            }
        }
    }
    INFO
    (
        checked << " numbers, " << different << " different; first: "
     << first
    );
    CHECK(checked > 1500000);
    CHECK(different == 0);
    for (const long v : {0L, 7L, -42L, 1234567890123L, -9223372036854775807L})
    {
        char* end = Foam::writeInteger(buf, buf + sizeof(buf), v);
        CHECK(std::string(buf, end) == std::to_string(v));
    }
    // Too small a buffer: nothing written
    CHECK(Foam::writeGeneral(buf, buf + 3, 1.0/3.0, 12) == buf);
}


TEST_CASE
(
    "other number formats are left to the standard facet",
    "[numberOutput]"
)
{
    std::ostringstream os;
    os << std::scientific << std::setprecision(3) << 1234.5 << ' '
       << std::fixed << 0.1 << ' ' << std::defaultfloat
       << std::showpoint << std::setprecision(4) << 2.0 << ' '
       << std::noshowpoint << std::setw(8) << 1.5 << '|';
    CHECK(os.str() == "1.234e+03 0.100 2.000      1.5|");
}


// ************************************************************************* //
