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
    that slow iterations still show as they come; each piece is one
    system call on the file descriptor.

    Under mpirun the standard output of every rank is a pseudo-terminal,
    which the C library buffers by lines and writes in pieces of at most
    1 kB: every line of the log was a system call (some 30 us) and a
    wake-up of mpirun's output forwarding, which on a machine with as many
    ranks as cores takes the time from a rank, while the others wait for
    the master at the next step. The 20 x 20 net on 2 ranks wrote 8782
    pieces; now one per step.

    While the object lives, std::cout (OpenFOAM's Info, Sout and Pout)
    writes to its buffer; it writes what is left and restores the stream
    when it goes. Whatever is written to std::cerr (Perr: warnings and
    errors) writes the log's text first: a FatalError, which ends a
    parallel run with MPI_Abort (that writes nothing more), loses none of
    the log's last lines (mpirun forwards the two streams apart, so in a
    file of both they may come after the message). A serial run keeps
    both streams as they are.

SourceFiles
    parallelLog.C

\*---------------------------------------------------------------------------*/

#ifndef parallelLog_H
#define parallelLog_H

#include <chrono>
#include <memory>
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
    // Private Classes

        //- The buffer of std::cerr: the log's text first, then the error
        class errorStream
        :
            public std::streambuf
        {
            parallelLog& log_;

            std::streambuf* sink_;

            std::streamsize xsputn(const char* s, std::streamsize n)
                override;

            int_type overflow(int_type c) override;

            int sync() override;

        public:

            errorStream(parallelLog& log, std::streambuf* sink)
            :
                log_(log),
                sink_(sink)
            {}

            std::streambuf* sink() const
            {
                return sink_;
            }
        };


    // Private Data

        //- The stream buffer of std::cout replaced (null: a serial run)
        std::streambuf* sink_;

        //- The file descriptor written to (standard output)
        int fd_;

        //- The text not yet written
        std::string text_;

        //- When the last piece was written
        std::chrono::steady_clock::time_point written_;

        //- std::cerr's buffer while this object lives (a parallel run)
        std::unique_ptr<errorStream> error_;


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
        //  writes through this object to the file descriptor fd,
        //  std::cerr after it
        explicit parallelLog(const bool parallel, const int fd = 1);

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
