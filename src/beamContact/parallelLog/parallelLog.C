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

#include "parallelLog.H"

#include <cerrno>
#include <cstring>
#include <unistd.h>
#include <iostream>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

int Foam::parallelLog::writeText()
{
    written_ = std::chrono::steady_clock::now();
    if (text_.empty())
    {
        return 0;
    }
    // Straight to the file descriptor, in one piece: the C library writes
    // a terminal's output in pieces of its buffer (1 kB), each a system
    // call of some 30 us under mpirun (anything written past std::cout,
    // to the C library's stdout, first: its pubsync is fflush)
    sink_->pubsync();
    const char* s = text_.data();
    std::size_t n = text_.size();
    while (n)
    {
        const ssize_t k = ::write(fd_, s, n);
        if (k < 0 && errno == EINTR)
        {
            continue;
        }
        if (k <= 0)
        {
            text_.clear();
            return -1;
        }
        s += k;
        n -= std::size_t(k);
    }
    text_.clear();
    return 0;
}


std::streamsize Foam::parallelLog::xsputn(const char* s, std::streamsize n)
{
    text_.append(s, n);
    if
    (
        std::memchr(s, '\n', n)
     && std::chrono::steady_clock::now() - written_ > std::chrono::seconds(1)
    )
    {
        writeText();
    }
    return n;
}


Foam::parallelLog::int_type Foam::parallelLog::overflow(int_type c)
{
    if (!traits_type::eq_int_type(c, traits_type::eof()))
    {
        const char ch = traits_type::to_char_type(c);
        xsputn(&ch, 1);
    }
    return traits_type::not_eof(c);
}


int Foam::parallelLog::sync()
{
    return writeText();
}


std::streamsize Foam::parallelLog::errorStream::xsputn
(
    const char* s,
    std::streamsize n
)
{
    log_.writeText();
    return sink_->sputn(s, n);
}


Foam::parallelLog::int_type Foam::parallelLog::errorStream::overflow
(
    int_type c
)
{
    log_.writeText();
    return
        traits_type::eq_int_type(c, traits_type::eof())
      ? traits_type::not_eof(c)
      : sink_->sputc(traits_type::to_char_type(c));
}


int Foam::parallelLog::errorStream::sync()
{
    log_.writeText();
    return sink_->pubsync();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::parallelLog::parallelLog(const bool parallel, const int fd)
:
    sink_(nullptr),
    fd_(fd),
    written_(std::chrono::steady_clock::now())
{
    if (parallel)
    {
        std::cout.flush();
        sink_ = std::cout.rdbuf(this);
        error_.reset(new errorStream(*this, std::cerr.rdbuf()));
        std::cerr.rdbuf(error_.get());
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::parallelLog::~parallelLog()
{
    if (sink_)
    {
        sync();
        std::cout.rdbuf(sink_);
        std::cerr.rdbuf(error_->sink());
    }
}


// ************************************************************************* //
