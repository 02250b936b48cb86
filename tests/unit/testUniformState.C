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
    Unit test of uniformState::write and uniformState::read
    (src/beamContact/uniformState), serially: a state written and read
    back gives every number to the last bit (exact comparison, no
    tolerance), the dictionary named by the file's path; a missing file
    reads as false and leaves the dictionary as it was; a file that is not
    a dictionary is a FatalIOError naming its path.

\*---------------------------------------------------------------------------*/

#include "uniformState.H"
#include "contactKernelTestTools.H"
#include "OFstream.H"
#include "vectorField.H"

#include <catch2/catch.hpp>

#include <random>

using namespace Foam;

// * * * * * * * * * * * * * * * * Test Cases  * * * * * * * * * * * * * * * //

TEST_CASE("uniformState: a written state reads back to the last bit")
{
    const Time& runTime = unitTest::tmpCaseTime("uniformState");
    std::mt19937_64 rnd(3);
    std::uniform_real_distribution<double> value(-1, 1);
    vectorField w(40);
    for (vector& v : w)
    {
        v = vector(value(rnd), 1e-7*value(rnd), 1e5*value(rnd));
    }
    const scalar deltaT = 0.1 + 1e-17*value(rnd);

    REQUIRE
    (
        uniformState::write
        (
            uniformState::io(runTime, "testState", false),
            [&](Ostream& os)
            {
                os.beginBlock("beam0");
                os.writeEntry("w", w);
                os.endBlock();
                os.writeEntry("deltaT", deltaT);
            }
        )
    );

    dictionary dict;
    REQUIRE(uniformState::read(runTime, "testState", dict));
    const vectorField r(dict.subDict("beam0").get<vectorField>("w"));
    REQUIRE(r.size() == w.size());
    bool same = true;
    forAll(w, i)
    {
        same = same && r[i] == w[i];
    }
    CHECK(same);
    CHECK(dict.get<scalar>("deltaT") == deltaT);
    CHECK(!dict.found("FoamFile"));
    CHECK
    (
        dict.name()
     == uniformState::io(runTime, "testState", true).objectPath()
    );
}


TEST_CASE("uniformState: a missing file reads as false, the dict untouched")
{
    const Time& runTime = unitTest::tmpCaseTime("uniformState");
    dictionary dict;
    dict.add("kept", 1);
    CHECK(!uniformState::read(runTime, "noSuchState", dict));
    CHECK(dict.size() == 1);
    CHECK(dict.get<label>("kept") == 1);
}


TEST_CASE("uniformState: a file that is not a dictionary names its path")
{
    const Time& runTime = unitTest::tmpCaseTime("uniformState");
    const IOobject io(uniformState::io(runTime, "brokenState", false));
    mkDir(io.path());
    {
        OFstream os(io.objectPath());
        os  << "w ( 1 2 3 ;\n";
    }
    const bool throwing = FatalIOError.throwExceptions();
    std::string message;
    try
    {
        dictionary dict;
        uniformState::read(runTime, "brokenState", dict);
    }
    catch (const Foam::IOerror& err)
    {
        message = err.message() + " " + err.ioFileName();
    }
    FatalIOError.throwExceptions(throwing);
    INFO(message);
    CHECK(!message.empty());
    CHECK(message.find("brokenState") != std::string::npos);
}


// ************************************************************************* //
