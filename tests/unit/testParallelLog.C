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
    Unit test of parallelLog (src/beamContact/parallelLog): a parallel log
    writing to a pipe, the stand-in for the terminal (std::cerr pointed at
    a string buffer). It holds lines (OpenFOAM's nl) until a flush (endl)
    writes them, writes a line end at once when a second has passed since
    its last piece, writes what is left and restores std::cout when it
    goes, and writes its text before anything written to std::cerr (a
    FatalError's message); a serial one leaves both streams alone. Exact
    comparison of the characters read from the pipe after each step.

\*---------------------------------------------------------------------------*/

#include "parallelLog.H"
#include "IOstreams.H"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <iostream>
#include <sstream>
#include <string>
#include <thread>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A terminal's stand-in: a pipe whose reading end does not block
struct terminal
{
    int fd[2];

    terminal()
    {
        REQUIRE(::pipe(fd) == 0);
        ::fcntl(fd[0], F_SETFL, O_NONBLOCK);
    }

    ~terminal()
    {
        ::close(fd[0]);
        ::close(fd[1]);
    }

    //- What has been written since the last call
    std::string read() const
    {
        std::string text;
        char buf[4096];
        ssize_t n;
        while ((n = ::read(fd[0], buf, sizeof(buf))) > 0)
        {
            text.append(buf, std::size_t(n));
        }
        return text;
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * //

TEST_CASE("parallelLog holds lines until a flush", "[parallelLog]")
{
    terminal out;
    std::streambuf* const original = std::cout.rdbuf();
    {
        parallelLog log(true, out.fd[1]);
        CHECK(std::cout.rdbuf() == &log);

        Sout<< "Time = 0.1" << nl << "    Newton iteration 1" << nl;
        Sout<< "    Newton iteration 2" << nl;
        CHECK(out.read().empty());

        Sout<< "ExecutionTime = 1 s" << endl;
        CHECK
        (
            out.read()
         == "Time = 0.1\n    Newton iteration 1\n    Newton iteration 2\n"
            "ExecutionTime = 1 s\n"
        );

        Sout<< "End" << nl;
        CHECK(out.read().empty());
    }
    CHECK(std::cout.rdbuf() == original);
    CHECK(out.read() == "End\n");
}


TEST_CASE("parallelLog writes a line a second after its last piece", "[parallelLog]")
{
    terminal out;
    parallelLog log(true, out.fd[1]);

    Sout<< "    Newton iteration 1" << nl;
    CHECK(out.read().empty());
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));

    // Characters without a line end wait for one
    Sout<< "    Newton iteration 2";
    CHECK(out.read().empty());
    Sout<< nl;
    CHECK(out.read() == "    Newton iteration 1\n    Newton iteration 2\n");

    // The next line is within the second again: held
    Sout<< "    Newton iteration 3" << nl;
    CHECK(out.read().empty());
    Sout<< flush;
    CHECK(out.read() == "    Newton iteration 3\n");
}


TEST_CASE("parallelLog writes its text before an error", "[parallelLog]")
{
    terminal out;
    std::stringbuf errors;
    std::streambuf* const original = std::cerr.rdbuf(&errors);
    {
        parallelLog log(true, out.fd[1]);
        Sout<< "    Newton iteration 1" << nl;
        CHECK(out.read().empty());

        // (a FatalError writes to Perr, then MPI_Abort writes no more)
        Perr<< "--> FOAM FATAL ERROR:" << endl;
        CHECK(out.read() == "    Newton iteration 1\n");
        CHECK(errors.str() == "--> FOAM FATAL ERROR:\n");
    }
    CHECK(std::cerr.rdbuf() == &errors);
    std::cerr.rdbuf(original);
}


TEST_CASE("parallelLog of a serial run leaves the streams alone", "[parallelLog]")
{
    terminal out;
    std::streambuf* const original = std::cout.rdbuf();
    std::streambuf* const originalError = std::cerr.rdbuf();
    parallelLog log(false, out.fd[1]);
    CHECK(std::cout.rdbuf() == original);
    CHECK(std::cerr.rdbuf() == originalError);
}


// ************************************************************************* //
