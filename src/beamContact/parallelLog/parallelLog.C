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

#include <cstring>
#include <iostream>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

int Foam::parallelLog::writeText()
{
    written_ = std::chrono::steady_clock::now();
    if (text_.empty())
    {
        return 0;
    }
    const std::streamsize n = text_.size();
    const bool complete = sink_->sputn(text_.data(), n) == n;
    text_.clear();
    return complete ? 0 : -1;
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
        sink_->pubsync();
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
    const int status = writeText();
    return sink_->pubsync() == 0 ? status : -1;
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

Foam::parallelLog::parallelLog(const bool parallel)
:
    sink_(nullptr),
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
