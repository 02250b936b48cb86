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

Class
    Foam::parallelLog

Description
    The log of a parallel run written as a serial run's log to a file is:
    in pieces at each flush (OpenFOAM's endl, once per time step), and at
    the end of a line once a second has passed since the last piece, so
    that slow iterations still show as they come.

    Under mpirun the standard output of every rank is a pseudo-terminal,
    which the C library buffers by lines: every line of the log was a
    system call and a wake-up of mpirun's output forwarding, which on a
    machine with as many ranks as cores takes the time from a rank. The
    20 x 20 net on 2 ranks wrote 8782 pieces; now one per step.

    While the object lives, std::cout (OpenFOAM's Info, Sout and Pout)
    writes to its buffer; it writes what is left and restores the stream
    when it goes. A serial run keeps the stream as it is. A FatalError
    inside a parallel run ends it with MPI_Abort, which writes nothing
    more: what the log held since the last flush is lost (the run's own
    stop flushes its last lines first).

SourceFiles
    parallelLog.C

\*---------------------------------------------------------------------------*/

#ifndef parallelLog_H
#define parallelLog_H

#include <chrono>
#include <streambuf>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class parallelLog Declaration
\*---------------------------------------------------------------------------*/

class parallelLog
:
    public std::streambuf
{
    // Private Data

        //- The stream buffer of std::cout replaced (null: a serial run)
        std::streambuf* sink_;

        //- The text not yet written
        std::string text_;

        //- When the last piece was written
        std::chrono::steady_clock::time_point written_;


    // Private Member Functions

        //- Write the text held to the stream's own buffer
        int writeText();

        //- Collect the characters; write at a line end a second after the
        //  last piece
        std::streamsize xsputn(const char* s, std::streamsize n) override;

        //- Collect one character
        int_type overflow(int_type c) override;

        //- A flush of the stream: write the text held
        int sync() override;


public:

    // Constructors

        //- Construct from whether the run is parallel: then std::cout
        //  writes through this object
        explicit parallelLog(const bool parallel);

        //- No copy construct
        parallelLog(const parallelLog&) = delete;

        //- No copy assignment
        void operator=(const parallelLog&) = delete;


    //- Destructor: write what is left, restore std::cout
    ~parallelLog();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
