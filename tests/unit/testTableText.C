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
    Unit test of tableText (src/beamContact/postProcessingFile): rows of
    times, labels, characters and vectors (random values over many
    magnitudes, signed zeros and integers among them) built by it must have
    exactly the characters that OpenFOAM's streams write at 12 digits, the
    way reactions.dat and beamEnds.dat were written number by number, in
    the file that writeTo writes, after which it starts again. Exact
    comparison: no tolerance.

\*---------------------------------------------------------------------------*/

#include "tableText.H"
#include "StringStream.H"
#include "IFstream.H"
#include "OSspecific.H"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

using namespace Foam;

// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE
(
    "tableText writes rows as OpenFOAM's streams do at 12 digits",
    "[tableText]"
)
{
    std::mt19937_64 rnd(20261224);
    std::uniform_real_distribution<double> mantissa(-10, 10);
    std::uniform_int_distribution<int> exponent(-20, 20), kind(0, 9);
    const auto value = [&]() -> scalar
    {
        switch (kind(rnd))
        {
            case 0: return 0.0;
            case 1: return -0.0;
            case 2: return std::round(mantissa(rnd)*100);
            default: return mantissa(rnd)*std::pow(10.0, exponent(rnd));
        }
    };

    const fileName dir("/tmp/tableText_" + Foam::name(pid()));
    mkDir(dir);
    std::string expected;
    {
        OFstream file(dir/"table.dat");
        for (label r = 0; r < 50; ++r)
        {
            tableText row;
            OStringStream theirs;
            theirs.precision(12);
            const scalar t = 0.1*r + 1e-13*value();
            row << t << ' ' << r;
            theirs << t << ' ' << r;
            for (label i = 0; i < 40; ++i)
            {
                const vector v(value(), value(), value());
                row << v;
                theirs << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
            }
            row << std::string(" #") << '\n';
            theirs << " #" << nl;
            expected += theirs.str();
            row.writeTo(file);

            // Written and started again: nothing left to write
            const std::streampos before = file.stdStream().tellp();
            row.writeTo(file);
            CHECK(file.stdStream().tellp() == before);
        }
    }
    std::ifstream in(dir/"table.dat");
    std::stringstream written;
    written << in.rdbuf();
    CHECK(written.str().size() == expected.size());
    CHECK(written.str() == expected);
    rmDir(dir);
}


// ************************************************************************* //
