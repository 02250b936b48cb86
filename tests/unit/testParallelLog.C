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
    Unit test of parallelLog (src/beamContact/parallelLog): std::cout is
    pointed at a string buffer, the stand-in for the terminal (std::cerr
    at another). A parallel
    log holds lines (OpenFOAM's nl) until a flush (endl) writes them in
    one piece, writes a line end at once when a second has passed since
    its last piece, writes what is left and restores std::cout when it
    goes, and writes them before anything written to std::cerr (a
    FatalError's message); a serial one leaves both streams alone. Exact comparison of the
    characters and of the number of pieces.

\*---------------------------------------------------------------------------*/

#include "parallelLog.H"
#include "IOstreams.H"

#include <catch2/catch.hpp>

#include <iostream>
#include <sstream>
#include <thread>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A terminal's stand-in: the characters and the number of pieces
class pieces
:
    public std::stringbuf
{
public:

    int n = 0;

    std::streamsize xsputn(const char* s, std::streamsize count) override
    {
        ++n;
        return std::stringbuf::xsputn(s, count);
    }
};


//- std::cout writing to a pieces buffer while it lives
struct redirected
{
    pieces terminal;
    std::streambuf* original;

    redirected()
    :
        original(std::cout.rdbuf(&terminal))
    {}

    ~redirected()
    {
        std::cout.rdbuf(original);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * //

TEST_CASE("parallelLog holds lines until a flush", "[parallelLog]")
{
    redirected out;
    {
        parallelLog log(true);
        CHECK(std::cout.rdbuf() == &log);

        Sout<< "Time = 0.1" << nl << "    Newton iteration 1" << nl;
        Sout<< "    Newton iteration 2" << nl;
        CHECK(out.terminal.str().empty());

        Sout<< "ExecutionTime = 1 s" << endl;
        CHECK(out.terminal.n == 1);
        CHECK
        (
            out.terminal.str()
         == "Time = 0.1\n    Newton iteration 1\n    Newton iteration 2\n"
            "ExecutionTime = 1 s\n"
        );

        Sout<< "End" << nl;
        CHECK(out.terminal.n == 1);
    }
    CHECK(std::cout.rdbuf() == &out.terminal);
    CHECK(out.terminal.n == 2);
    CHECK(out.terminal.str().substr(out.terminal.str().size() - 4) == "End\n");
}


TEST_CASE("parallelLog writes a line a second after its last piece", "[parallelLog]")
{
    redirected out;
    parallelLog log(true);

    Sout<< "    Newton iteration 1" << nl;
    CHECK(out.terminal.n == 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));

    // Characters without a line end wait for one
    Sout<< "    Newton iteration 2";
    CHECK(out.terminal.n == 0);
    Sout<< nl;
    CHECK(out.terminal.n == 1);
    CHECK
    (
        out.terminal.str()
     == "    Newton iteration 1\n    Newton iteration 2\n"
    );

    // The next line is within the second again: held
    Sout<< "    Newton iteration 3" << nl;
    CHECK(out.terminal.n == 1);
}


TEST_CASE("parallelLog writes its text before an error", "[parallelLog]")
{
    redirected out;
    std::stringbuf errors;
    std::streambuf* const original = std::cerr.rdbuf(&errors);
    {
        parallelLog log(true);
        Sout<< "    Newton iteration 1" << nl;
        CHECK(out.terminal.str().empty());

        // (a FatalError writes to Perr, then MPI_Abort writes no more)
        Perr<< "--> FOAM FATAL ERROR:" << endl;
        CHECK(out.terminal.str() == "    Newton iteration 1\n");
        CHECK(errors.str() == "--> FOAM FATAL ERROR:\n");
    }
    CHECK(std::cerr.rdbuf() == &errors);
    std::cerr.rdbuf(original);
}


TEST_CASE("parallelLog of a serial run leaves the streams alone", "[parallelLog]")
{
    redirected out;
    std::streambuf* const originalError = std::cerr.rdbuf();
    parallelLog log(false);
    CHECK(std::cout.rdbuf() == &out.terminal);
    CHECK(std::cerr.rdbuf() == originalError);
    Sout<< "Time = 0.1" << nl;
    CHECK(out.terminal.str() == "Time = 0.1\n");
}


// ************************************************************************* //
